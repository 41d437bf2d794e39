"""The explorer page (Panel): controls on the left, the swing, its numbers and its figures on the right.

One :class:`Explorer` per browser session.  A control change updates the
session's :class:`~golfswing.visualisation.explorer.state.Setup`; the swing is
computed on a worker thread (the newest change wins, older ones are dropped)
and drawn on the session's event loop, so the page never waits on the
integrator.  Errors are shown beside the control that caused them, with the
text the CLI prints.
"""

from __future__ import annotations

import contextlib
import html
import io
import ipaddress
import logging
import re
import socket
import sys
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import partial
from typing import TYPE_CHECKING, Any

import panel as pn

from golfswing.errors import GolfswingError, ParameterError
from golfswing.models.generated import compiled_equations
from golfswing.params import load_preset
from golfswing.visualisation.explorer import DEFAULT_PORT
from golfswing.visualisation.explorer.jobs import CANCELLED, SweepJob
from golfswing.visualisation.explorer.optimize_card import OptimizeCard
from golfswing.visualisation.explorer.shot import ShotFunction, ShotView, find_shot_function, numbers_of, shot_of
from golfswing.visualisation.explorer.state import (
    CRITERIA,
    DEFAULT_PRESET,
    MEASURED,
    PARAMS_UPLOAD,
    TORQUE_TABLE,
    WRIST_ACTIONS,
    WRIST_OPTIONS,
    ParameterControl,
    Setup,
    culprit,
    parameter_controls,
    parse_params_upload,
    parse_torque_upload,
    preset_choices,
)
from golfswing.visualisation.explorer.views import N_FRAMES, SwingDrawing, SwingViews, numbers_table

if TYPE_CHECKING:
    from golfswing.simulation.result import SwingResult

log = logging.getLogger("golfswing.explorer")

WEBSOCKET_MAX_BYTES = 8 * 1024 * 1024  # uploads are refused above 256 kB; this only bounds what the socket takes
SECTION_TITLES = {
    "arm": "Golfer: arm",
    "club": "Club",
    "grip": "Club: grip",
    "shaft": "Club: shaft (EI, modes)",
    "head": "Club: head",
    "wrist": "Wrist joint",
    "face": "Club: face (loft, COR: for the shot)",
    "setup": "Set-up: plane, start",
}
GOLFER_KEYS = ("setup.shoulder_torque", "setup.shoulder_torque_Nm")  # shown with the golfer's arm
OPEN_SECTIONS = ("arm", "club", "shaft")
WRIST_LABELS = {
    "wrist_torque_Nm": "wrist torque T (N m)",
    "wrist_torque_slope_Nm_s": "torque slope (N m/s, blank: step)",
    "release_deg": "release arm angle theta1^r (deg)",
    "onset_deg": "onset arm angle theta1^o (deg)",
    "termination_deg": "termination arm angle (deg, blank: until impact)",
}
ACTION_HELP = {
    "NW": "NW: the wrist is free from the natural release on.",
    "PW": "PW: hold the wrist past natural release until theta1^r, holding torque no lower than -T.",
    "AW": "AW: natural release, then +T from theta1^o (until the termination angle or impact).",
    "PAW": "PAW: hold until theta1^r, then +T from theta1^o (default: at release) until impact.",
    MEASURED: "measured: the uploaded wrist torque acts from the natural release on.",
}
STICK_TITLE = "stroboscopic view of the downswing (swing plane)"
CSS = """
.gs-numbers { border-collapse: collapse; font-size: 14px; }
.gs-numbers th { text-align: left; font-weight: normal; padding: 2px 10px 2px 0; color: #444; }
.gs-numbers td { padding: 2px 8px; font-variant-numeric: tabular-nums; text-align: right; }
.gs-numbers .gs-head-speed { font-weight: bold; font-size: 18px; }
.gs-opt-label { margin: 12px 0 2px 0; font-weight: bold; }
"""


def _step(value: Any) -> float:
    """A spinner step of about a tenth of the value's leading digit."""
    import math

    if not isinstance(value, float) or value == 0.0 or not math.isfinite(value):
        return 0.1
    return float(10.0 ** (math.floor(math.log10(abs(value))) - 1))


@dataclass(frozen=True)
class Shown:
    """A swing on the page: the set-up that made it, the result, its drawing and its shot."""

    setup: Setup
    result: SwingResult
    drawing: SwingDrawing
    shot: ShotView | None


class Explorer:
    """One session's page: its controls, its swing, its pinned swing and its jobs."""

    def __init__(self, shot: ShotFunction | None = None, preset: str = "lampsa-driver") -> None:
        self.doc = pn.state.curdoc
        self.shot_function = find_shot_function(shot)
        self.views = SwingViews()
        self.setup = Setup.from_preset(preset)
        self.shown: Shown | None = None  # the swing on the page (the last that reached impact)
        self.pinned: Shown | None = None
        self.last_changed: str | None = None
        self.generation = 0
        self.drawn_generation = 0
        self.quiet = False  # set while the page itself moves controls
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="golfswing-explorer")
        self.sweep_job: SweepJob | None = None
        self.widgets: dict[str, Any] = {}
        self.errors: dict[str, pn.pane.Alert] = {}
        self._build_fixed_controls()
        self.optimizer = OptimizeCard(self)
        self.parameter_box = pn.Column(sizing_mode="stretch_width")
        self._build_parameter_controls()
        self.template = self._layout()
        self._sync_visibility()
        self.recompute()

    # -- controls ------------------------------------------------------------
    def _error_pane(self, key: str) -> pn.pane.Alert:
        pane = pn.pane.Alert(
            "", alert_type="danger", visible=False, css_classes=["gs-error", f"gs-error-{css_name(key)}"]
        )
        pane.margin = (0, 10, 8, 10)
        self.errors[key] = pane
        return pane

    def _control(self, key: str, widget: Any) -> pn.Column:
        """A widget that changes ``key``, with its error line under it."""
        widget.css_classes = [*widget.css_classes, "gs-control", f"gs-control-{css_name(key)}"]
        self.widgets[key] = widget
        widget.param.watch(partial(self._on_control, key), "value")
        return pn.Column(widget, self._error_pane(key), sizing_mode="stretch_width", margin=0)

    def _build_fixed_controls(self) -> None:
        self.model_select = pn.widgets.RadioButtonGroup(
            name="model", options=list(DEFAULT_PRESET), value=self.setup.model, button_type="primary"
        )
        self.model_select.param.watch(self._on_model, "value")
        choices = preset_choices()
        self.preset_select = pn.widgets.Select(name="preset", options=choices, value=_preset_name(self.setup))
        self.preset_select.param.watch(self._on_preset, "value")
        self.params_upload = pn.widgets.FileInput(
            accept=".toml", name="parameter file", css_classes=["gs-upload", "gs-upload-params"]
        )
        self.params_upload.param.watch(self._on_params_upload, "value")
        self.torque_upload = pn.widgets.FileInput(
            accept=".csv", name="torque table", css_classes=["gs-upload", "gs-upload-torques"]
        )
        self.torque_upload.param.watch(self._on_torque_upload, "value")
        self.torque_note = pn.pane.Markdown("", margin=(0, 10))
        self.drop_table = pn.widgets.Button(name="remove the torque table", visible=False, button_type="light")
        self.drop_table.on_click(self._on_drop_table)
        self.action_select = pn.widgets.RadioButtonGroup(
            name="wrist action", options=list(WRIST_ACTIONS), value=self.setup.action, button_type="primary"
        )
        self.action_help = pn.pane.Markdown(ACTION_HELP[self.setup.action], margin=(0, 10))
        self.wrist_rows: dict[str, pn.Column] = {}
        for key in WRIST_OPTIONS:
            widget = pn.widgets.FloatInput(name=WRIST_LABELS[key], value=self.setup.wrist.get(key), step=1.0)
            self.wrist_rows[key] = self._control(key, widget)
        self.action_row = self._control("action", self.action_select)
        self.normalized_note = pn.pane.Markdown(
            "The Chapter 4 model's wrist: locked until natural release, then G2 = k G1 (`[setup] wrist_torque_ratio`).",
            visible=False,
        )
        self.criterion_row = self._control(
            "criterion", pn.widgets.Select(name="impact criterion", options=list(CRITERIA), value="maximum")
        )
        self.rtol_row = self._control(
            "rtol", pn.widgets.FloatInput(name="integrator rtol (= atol)", value=self.setup.rtol, format="0.0e+0")
        )
        self.pin_button = pn.widgets.Button(name="Pin this swing", button_type="primary", css_classes=["gs-pin"])
        self.pin_button.on_click(self._on_pin)
        self.unpin_button = pn.widgets.Button(name="Unpin", disabled=True, css_classes=["gs-unpin"])
        self.unpin_button.on_click(self._on_unpin)
        self.toml_download = _download(self._toml_file, "explorer-setup.toml", "Set-up as TOML (for --params)", "toml")
        self.csv_download = _download(self._csv_file, "swing-history.csv", "Time history as CSV", "csv")
        self.player = pn.widgets.Player(
            name="time",
            start=0,
            end=N_FRAMES - 1,
            value=N_FRAMES - 1,
            interval=40,
            loop_policy="once",
            show_loop_controls=False,
            sizing_mode="stretch_width",
        )
        self.player.param.watch(self._on_frame, "value")
        self.numbers = pn.pane.HTML("", css_classes=["gs-numbers-pane"], stylesheets=[CSS])
        self.status = pn.pane.Markdown("", css_classes=["gs-status"], margin=(0, 10))
        self.problem = pn.pane.Alert("", alert_type="danger", visible=False, css_classes=["gs-problem"])
        self.shot_note = pn.pane.Markdown("")
        self._build_sweep_controls()

    def _build_sweep_controls(self) -> None:
        self.sweep_actions = pn.widgets.CheckButtonGroup(
            name="actions",
            options=["PW", "AW", "PAW"],
            value=["PW", "AW", "PAW"],
            css_classes=["gs-control-sweep_actions"],
        )
        self.sweep_torques = pn.widgets.TextInput(
            name="wrist torques T (N m)", value="5, 10, 15, 20, 25, 30", css_classes=["gs-control-sweep_torques"]
        )
        self.sweep_run = pn.widgets.Button(
            name="Run the Chapter 2 sweep", button_type="primary", css_classes=["gs-sweep-run"]
        )
        self.sweep_run.on_click(self._on_sweep)
        self.sweep_cancel = pn.widgets.Button(name="Cancel", disabled=True)
        self.sweep_cancel.on_click(lambda event: self.sweep_job and self.sweep_job.cancel())
        self.sweep_progress = pn.indicators.Progress(value=0, max=100, visible=False, sizing_mode="stretch_width")
        self.sweep_status = pn.pane.Markdown("", css_classes=["gs-sweep-status"])
        self.sweep_error = self._error_pane("sweep")
        self.sweep_table = pn.pane.DataFrame(
            None, index=False, visible=False, sizing_mode="stretch_width", css_classes=["gs-sweep-table"]
        )
        self.sweep_pick = pn.widgets.Select(
            name="use an optimum's wrist timing", options={}, visible=False, css_classes=["gs-sweep-pick"]
        )
        self.sweep_apply = pn.widgets.Button(name="Use it", visible=False, css_classes=["gs-sweep-apply"])
        self.sweep_apply.on_click(self._on_sweep_apply)

    def _parameter_widget(self, control: ParameterControl) -> Any:
        label = f"{control.name}"
        common = {"name": label, "description": control.doc, "sizing_mode": "stretch_width"}
        if control.kind == "float":
            return pn.widgets.FloatInput(value=control.value, step=_step(control.value), **common)
        if control.kind == "int":
            return pn.widgets.IntInput(value=control.value, step=1, **common)
        if control.kind == "bool":
            return pn.widgets.Checkbox(value=control.value, name=label)
        if control.kind == "numbers":
            return pn.widgets.TextInput(value=", ".join(f"{v:g}" for v in control.value), **common)
        return pn.widgets.TextInput(value=control.value, **common)

    def _build_parameter_controls(self) -> None:
        """One card per parameter section, rebuilt whenever the parameter set's keys change."""
        for key in [k for k in self.widgets if "." in k]:
            del self.widgets[key]
            self.errors.pop(key, None)
        cards: dict[str, list[Any]] = {}
        golfer: list[Any] = []
        for control in parameter_controls(self.setup.base):
            row = self._control(control.key, self._parameter_widget(control))
            if control.key in GOLFER_KEYS:
                golfer.append(row)
            else:
                cards.setdefault(control.section, []).append(row)
        golfer += [
            pn.pane.Markdown("Measured torques (CSV: time_s, shoulder_torque_Nm, wrist_torque_Nm) or a shoulder "
                             "torque (time_s, torque_Nm), at most 256 kB:", margin=(0, 10)),
            self.torque_upload,
            self._error_pane(TORQUE_TABLE),
            self.torque_note,
            self.drop_table,
        ]  # fmt: skip
        boxes = []
        for section, rows in cards.items():
            extra = golfer if section == "arm" else []
            title = SECTION_TITLES.get(section, section)
            if section == "arm":
                title = "Golfer: arm and shoulder torque"
            boxes.append(
                pn.Card(*rows, *extra, title=title, collapsed=section not in OPEN_SECTIONS, sizing_mode="stretch_width")
            )
        self.parameter_box.objects = boxes

    def _layout(self) -> Any:
        wrist_card = pn.Card(
            self.action_row,
            self.action_help,
            *self.wrist_rows.values(),
            self.normalized_note,
            title="Wrist action",
            sizing_mode="stretch_width",
        )
        swing_card = pn.Card(self.criterion_row, self.rtol_row, title="Impact and integrator", collapsed=True)
        sweep_card = pn.Card(
            pn.pane.Markdown("The grid searches of Chapter 2 (rigid model) for the best wrist timing."),
            self.sweep_actions,
            self.sweep_torques,
            pn.Row(self.sweep_run, self.sweep_cancel),
            self.sweep_progress,
            self.sweep_status,
            self.sweep_error,
            self.sweep_table,
            self.sweep_pick,
            self.sweep_apply,
            title="Sweep: best wrist timing",
            collapsed=True,
            css_classes=["gs-card-sweep"],
            sizing_mode="stretch_width",
        )
        sidebar = [
            pn.Column(
                self._error_wrapped("model", self.model_select),
                self.preset_select,
                pn.pane.Markdown("Or upload a parameter file (TOML, as `golfswing presets show` prints):"),
                self.params_upload,
                self._error_pane(PARAMS_UPLOAD),
                sizing_mode="stretch_width",
            ),
            wrist_card,
            self.parameter_box,
            swing_card,
            sweep_card,
            self.optimizer.card(),
        ]
        if self.shot_function is not None:
            shot_tab = pn.Column(self.views.shot_figure, self.shot_note, sizing_mode="stretch_width")
        else:
            self.shot_note.object = (
                "No ball-flight model is installed yet, so there is no shot view and no carry. The explorer shows "
                "them as soon as a shot function is available (see `golfswing.visualisation.explorer.shot`)."
            )
            shot_tab = pn.Column(self.shot_note)
        left = pn.Column(
            self.numbers,
            pn.Row(self.pin_button, self.unpin_button),
            pn.pane.Markdown("**Export** (downloads; the server writes nothing):"),
            self.toml_download,
            self.csv_download,
            width=400,
        )
        right = pn.Column(self.views.stick, self.player, sizing_mode="stretch_width")
        angles, rates, speed, torques, tip = self.views.time_figures
        # dynamic: the browser holds and repaints only the open tab's figures, which keeps redraws quick
        tabs = pn.Tabs(
            ("Head speed", speed),
            ("Angles and rates", pn.Column(angles, rates, sizing_mode="stretch_width")),
            ("Torques and shaft", pn.Column(torques, tip, sizing_mode="stretch_width")),
            ("Energy", self.views.energy_figure),
            ("Shot", shot_tab),
            sizing_mode="stretch_width",
            dynamic=True,
            css_classes=["gs-tabs"],
        )
        main = [pn.Column(self.status, self.problem, pn.Row(left, right, sizing_mode="stretch_width"), tabs)]
        return pn.template.BootstrapTemplate(
            title="golfswing explorer", sidebar=sidebar, main=main, sidebar_width=400, header_background="#1f3b99"
        )

    def _error_wrapped(self, key: str, widget: Any) -> pn.Column:
        """A widget with its own handler (not :meth:`_on_control`), with its error line under it."""
        widget.css_classes = [*widget.css_classes, "gs-control", f"gs-control-{css_name(key)}"]
        self.widgets[key] = widget
        return pn.Column(widget, self._error_pane(key), sizing_mode="stretch_width", margin=0)

    def _sync_visibility(self) -> None:
        setup = self.setup
        actions = list(WRIST_ACTIONS) + ([MEASURED] if setup.torque_table and setup.torque_table.wrist else [])
        # set only what differs: a new option list resets the buttons in the browser, which would answer back
        self.quiet = True
        try:
            if list(self.action_select.options) != actions:
                self.action_select.options = actions
            if self.action_select.value != setup.action:
                self.action_select.value = setup.action
        finally:
            self.quiet = False
        normalized = setup.model == "normalized"
        self.action_row.visible = not normalized
        self.action_help.visible = not normalized
        self.action_help.object = ACTION_HELP.get(setup.action, "")
        self.normalized_note.visible = normalized
        for key, row in self.wrist_rows.items():
            row.visible = key in setup.wrist_controls
        self.optimizer.sync(setup)

    # -- events --------------------------------------------------------------
    def _on_control(self, key: str, event: Any) -> None:
        if self.quiet:
            return
        self.last_changed = key
        try:
            self.setup = self.setup.with_value(key, event.new)
        except KeyError:
            return
        self._sync_visibility()
        self.recompute()

    def _reset_to(self, setup: Setup) -> None:
        """A new parameter set (model, preset, upload): new parameter controls, the wrist kept."""
        self.setup = setup
        self.quiet = True
        try:
            self.model_select.value = setup.model
            name = _preset_name(setup)
            if name is not None:
                self.preset_select.value = name
        finally:
            self.quiet = False
        self._build_parameter_controls()
        self._sync_visibility()
        self.recompute()

    def _keep(self) -> dict[str, Any]:
        s = self.setup
        return {"action": s.action, "wrist": s.wrist, "criterion": s.criterion, "rtol": s.rtol}

    def _on_model(self, event: Any) -> None:
        if self.quiet:
            return
        self.last_changed = "model"
        self._reset_to(Setup.from_preset(DEFAULT_PRESET[event.new], **self._keep()))

    def _on_preset(self, event: Any) -> None:
        if self.quiet or event.new is None:
            return
        self.last_changed = "model"
        self._reset_to(Setup.from_preset(event.new, **self._keep(), torque_table=self.setup.torque_table))

    def _read_upload(self, key: str, widget: Any, parse: Callable[[bytes, str], Any]) -> tuple[Any, str] | None:
        """The parsed upload of ``widget`` and its file name; None (its error shown under it) if it does not parse."""
        if not widget.value:
            return None
        filename = widget.filename or "upload"
        self.last_changed = key
        try:
            parsed = parse(widget.value, filename)
        except GolfswingError as exc:
            self._show_errors({key: str(exc)})
            return None
        self._show_errors({})
        return parsed, filename

    def _on_params_upload(self, event: Any) -> None:
        upload = self._read_upload(PARAMS_UPLOAD, self.params_upload, parse_params_upload)
        if upload is not None:
            params, filename = upload
            source = f"upload {filename}"
            self._reset_to(Setup.from_params(params, source, **self._keep(), torque_table=self.setup.torque_table))

    def _on_torque_upload(self, event: Any) -> None:
        upload = self._read_upload(TORQUE_TABLE, self.torque_upload, parse_torque_upload)
        if upload is None:
            return
        table, filename = upload
        action = MEASURED if table.wrist is not None else (self.setup.action if self.setup.action != MEASURED else "NW")
        self.setup = self.setup.replace(torque_table=table, action=action)
        kind = "shoulder and wrist torques" if table.wrist is not None else "shoulder torque"
        self.torque_note.object = f"Using **{filename}** ({kind}) instead of the shoulder torque above."
        self.drop_table.visible = True
        self._sync_visibility()
        self.recompute()

    def _on_drop_table(self, event: Any) -> None:
        action = "NW" if self.setup.action == MEASURED else self.setup.action
        self.setup = self.setup.replace(torque_table=None, action=action)
        self.torque_note.object = ""
        self.drop_table.visible = False
        self.last_changed = TORQUE_TABLE
        self._sync_visibility()
        self.recompute()

    def _on_frame(self, event: Any) -> None:
        self.views.set_frame(int(event.new))
        if self.views.current is not None:
            self.views.stick.title.text = f"{STICK_TITLE}, t = {self.views.current.frame_times[int(event.new)]:.4f} s"

    def _on_pin(self, event: Any) -> None:
        if self.shown is None:
            return
        self.pinned = self.shown
        self.views.pin(self.shown.result)
        self.unpin_button.disabled = False
        self._show_numbers()

    def _on_unpin(self, event: Any) -> None:
        self.pinned = None
        self.views.pin(None)
        self.unpin_button.disabled = True
        self._show_numbers()

    # -- the swing -----------------------------------------------------------
    def recompute(self) -> None:
        """Simulate the controls' swing on the worker; the newest request wins."""
        self.generation += 1
        request = (self.generation, self.setup, self.last_changed, time.perf_counter())
        self.executor.submit(self._compute, *request)
        # say so only when a swing is slow: a status change costs the browser a layout
        self.doc.add_timeout_callback(partial(self._still_computing, self.generation), 300)

    def _still_computing(self, generation: int) -> None:
        if generation == self.generation and self.drawn_generation < generation:
            self.status.object = "computing..."

    def _compute(self, generation: int, setup: Setup, changed: str | None, t0: float) -> None:
        if generation != self.generation:
            return  # a newer change is queued
        shown: Shown | None = None
        error: tuple[str, str | None] | None = None  # the message and the control it belongs to
        try:
            with compiled_equations():  # thousands of swings a session: numba's load pays off at once
                result = setup.simulate()
            shown = Shown(setup, result, SwingDrawing.of(result), self._shot(result))
        except GolfswingError as exc:
            error = (str(exc), culprit(exc, changed, self.errors))
        except Exception as exc:  # a failure of ours: say so in the page and keep serving
            log.exception("explorer: the swing failed")
            error = (f"internal error ({type(exc).__name__}: {exc}); please report it", changed)
        elapsed = time.perf_counter() - t0
        self.doc.add_next_tick_callback(partial(self._apply, generation, shown, error, elapsed))

    def _shot(self, result: SwingResult) -> ShotView | None:
        """The swing's shot; a shot model that fails leaves the swing shown, with the reason in the Shot tab."""
        try:
            shot = shot_of(self.shot_function, result, None)  # the loft is the club's ([face] loft_deg)
        except Exception as exc:  # the shot model is someone else's: its failure must not hide the swing
            if not isinstance(exc, GolfswingError):
                log.exception("explorer: the shot failed")
            self._later(self._shot_failed)(str(exc))
            return None
        return shot

    def _shot_failed(self, message: str) -> None:
        self.shot_note.object = f"No shot for this swing: {message}"

    def _apply(
        self, generation: int, shown: Shown | None, error: tuple[str, str | None] | None, elapsed_s: float
    ) -> None:
        if generation != self.generation:
            return
        self.drawn_generation = generation
        with pn.io.hold(self.doc):  # one message to the browser, not one per change
            if shown is None:
                self._draw_failure(*(error or ("no swing", None)))
            else:
                self._draw(shown, elapsed_s)

    def _draw_failure(self, message: str, culprit_key: str | None) -> None:
        self._show_errors({culprit_key: message} if culprit_key in self.errors else {})
        self.problem.object = f"**No swing to impact:** {message}"
        self.problem.visible = True
        self.status.object = "showing the last swing that reached impact"
        self._show_numbers(failed=True)

    def _draw(self, shown: Shown, elapsed_s: float) -> None:
        self._show_errors({})
        self.problem.visible = False
        self.shown = shown
        setup, result = shown.setup, shown.result
        self.views.show(result, shown.drawing)
        self.views.show_shot(shown.shot)
        if shown.shot is not None and self.shot_note.object:
            self.shot_note.object = ""
        if self.player.value != N_FRAMES - 1:
            self.player.value = N_FRAMES - 1
        self.views.stick.title.text = f"{STICK_TITLE}, t = {result.impact.time_s:.4f} s (impact)"
        self._show_numbers()
        self.status.object = (
            f"{setup.source} · {setup.model} · {_label(setup)} · "
            f"v_h = {result.head_speed:.4f} m/s · computed in {1e3 * elapsed_s:.0f} ms"
        )
        self.doc.title = f"golfswing explorer: v_h {result.head_speed:.4f} m/s"

    def _show_errors(self, messages: dict[str | None, str]) -> None:
        for key, pane in self.errors.items():
            message = messages.get(key)
            if pane.visible != (message is not None) or (message is not None and pane.object != message):
                pane.object = message or ""
                pane.visible = message is not None

    def _show_numbers(self, failed: bool = False) -> None:
        current = None if failed else self.shown
        pinned = self.pinned
        rows: list[tuple[str, str, str, str | None, str]] = []
        for label, css, unit, value in _number_rows():
            blank = "no impact" if css == "gs-head-speed" else ""
            now = value(current) if current is not None else blank
            pin = None if pinned is None else value(pinned)
            if now or pin:
                rows.append((label, css, now, pin, unit))
        shot_numbers = numbers_of(current.shot if current else None) or numbers_of(pinned.shot if pinned else None)
        for name, (_, unit) in shot_numbers.items():
            now = _shot_number(current.shot if current else None, name)
            pin = None if pinned is None else _shot_number(pinned.shot, name)
            rows.append((name, f"gs-shot-{name.replace(' ', '-')}", now, pin, unit))
        title = "" if pinned is None else f"<p>pinned (dashed): {html.escape(_label(pinned.setup))}</p>"
        command = ""
        if self.shown is not None:  # in the same pane as the numbers: one layout in the browser, not two
            command = (
                '<p class="gs-command">The same swing from the shell, with the TOML below:<br>'
                f"<code>{_unbroken(self.shown.setup.cli_command())}</code></p>"
            )
        self.numbers.object = title + numbers_table(rows) + self.optimizer.numbers_html() + command

    # -- exports -------------------------------------------------------------
    def _toml_file(self) -> io.BytesIO:
        """The set-up of the swing on show (the last one that reached impact)."""
        setup = self.shown.setup if self.shown is not None else self.setup
        return io.BytesIO(setup.to_toml(self.toml_download.filename).encode())

    def _csv_file(self) -> io.StringIO:
        if self.shown is None:
            return io.StringIO("")
        return io.StringIO(self.shown.result.to_pandas().to_csv())

    # -- the sweep -----------------------------------------------------------
    def _on_sweep(self, event: Any) -> None:
        if self.sweep_job is not None and self.sweep_job.running:
            return
        self._show_errors({})
        try:
            params = self.setup.params()
            torques = _torques(self.sweep_torques.value)
            if not self.sweep_actions.value:
                raise ParameterError("sweep: choose at least one wrist action")
        except GolfswingError as exc:
            self._show_errors({"sweep": str(exc)})
            return
        self.sweep_progress.value, self.sweep_progress.visible = 0, True
        self.sweep_run.disabled, self.sweep_cancel.disabled = True, False
        self.sweep_job = SweepJob(
            params=params,
            actions=list(self.sweep_actions.value),
            torques=torques,
            shoulder=self.setup.shoulder(),
            on_progress=self._later(self._sweep_progress),
            on_done=self._later(self._sweep_done),
        )
        self.sweep_job.start()

    def _later(self, function: Callable[..., None]) -> Callable[..., None]:
        """``function`` called on this session's event loop, from any thread."""
        return lambda *args: self.doc.add_next_tick_callback(partial(function, *args))

    def _sweep_progress(self, fraction: float, message: str) -> None:
        self.sweep_progress.value = round(100 * fraction)
        self.sweep_status.object = f"sweeping: {message}" if fraction < 1 else "sweeping: collecting the optima"

    def _sweep_done(self, optima: Any, error: str | None) -> None:
        self.sweep_run.disabled, self.sweep_cancel.disabled = False, True
        self.sweep_progress.visible = False
        if error is not None or optima is None:
            if error and error.startswith(f"sweep {CANCELLED}"):
                self.sweep_status.object = error
            else:
                self.sweep_status.object = ""
                self._show_errors({"sweep": error or "sweep failed"})
            return
        self.sweep_table.object = optima.round(4)
        self.sweep_table.visible = True
        picks = {}
        for k, row in optima.iterrows():
            timing = ", ".join(
                f"{name} {row[col]:g}"
                for name, col in (("release", "release_deg"), ("onset", "onset_deg"), ("end", "termination_deg"))
                if row[col] == row[col]  # not NaN
            )
            picks[f"{row['action']} T={row['wrist_torque_Nm']:g} {row['criterion']}: {timing}"] = k
        self.sweep_optima = optima
        self.sweep_pick.options = picks
        self.sweep_pick.visible = self.sweep_apply.visible = bool(picks)
        self.sweep_status.object = f"sweep done: {len(optima)} optima"

    def _on_sweep_apply(self, event: Any) -> None:
        row = self.sweep_optima.loc[self.sweep_pick.value]
        values: dict[str, Any] = {"wrist_torque_Nm": float(row["wrist_torque_Nm"])}
        for key in ("release_deg", "onset_deg", "termination_deg"):
            values[key] = None if row[key] != row[key] else float(row[key])
        setup = self.setup.replace(action=str(row["action"]), wrist={**self.setup.wrist, **values})
        setup = setup.replace(criterion=str(row["criterion"]))
        self.setup = setup
        self.quiet = True
        try:
            for key, value in values.items():
                self.widgets[key].value = value
            self.widgets["criterion"].value = setup.criterion
        finally:
            self.quiet = False
        self.last_changed = "action"
        self._sync_visibility()
        self.recompute()

    def close(self) -> None:
        if self.sweep_job is not None:
            self.sweep_job.cancel()
        self.optimizer.close()
        self.executor.shutdown(wait=False, cancel_futures=True)


def _download(callback: Callable[[], Any], filename: str, label: str, kind: str) -> Any:
    """A download button whose file ``callback`` makes in memory when clicked."""
    return pn.widgets.FileDownload(
        callback=callback, filename=filename, label=label, button_type="success", css_classes=[f"gs-download-{kind}"]
    )


def css_name(key: str) -> str:
    """The CSS class suffix of a control key (``club.mass_kg`` -> ``club-mass_kg``)."""
    return key.replace(".", "-")


def _unbroken(command: str) -> str:
    """HTML of a shell command that wraps between options only (never inside ``--wrist-torque``)."""
    parts = re.split(r" (?=--)", command)
    return " ".join(f'<span style="white-space: nowrap">{html.escape(part)}</span>' for part in parts)


def _preset_name(setup: Setup) -> str | None:
    return setup.source.removeprefix("preset ") if setup.source.startswith("preset ") else None


def _label(setup: Setup) -> str:
    if setup.model == "normalized":
        return "Chapter 4 wrist"
    parts = [setup.action]
    for key in setup.wrist_controls:
        value = setup.wrist.get(key)
        if value is not None:
            parts.append(f"{WRIST_OPTIONS[key].removeprefix('--')} {value:g}")
    return " ".join(parts)


def _torques(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.replace(";", ",").split(",") if v.strip()]
    except ValueError:
        raise ParameterError(f"sweep torques {text!r}: expected numbers separated by commas") from None
    if not values:
        raise ParameterError("sweep torques: give at least one wrist torque (N m)")
    return values


def _fmt(value: float | None, spec: str) -> str:
    return "" if value is None else format(value, spec)


def _number_rows() -> list[tuple[str, str, str, Callable[[Shown], str]]]:
    """(label, css class, unit, value of a swing) of every row of the numbers panel."""

    def release(shown: Shown) -> float | None:
        return None if shown.result.release is None else shown.result.release.arm_angle_deg

    def natural(shown: Shown) -> float | None:
        event = shown.result.natural_release
        return None if event is None else event.arm_angle_deg

    def tip(shown: Shown) -> float | None:
        tip_m = shown.drawing.largest_tip_deflection_m
        return None if tip_m is None else 1e3 * tip_m

    return [
        ("head speed v_h", "gs-head-speed", "m/s", lambda s: f"{s.result.head_speed:.4f}"),
        ("ball position X", "gs-ball-position", "m", lambda s: f"{s.result.ball_position:.4f}"),
        ("impact time", "gs-impact-time", "s", lambda s: f"{s.result.impact.time_s:.5f}"),
        ("efficiency K4/E", "gs-efficiency", "", lambda s: f"{s.result.energy.efficiency:.4f}"),
        ("total work E", "gs-total-work", "J", lambda s: f"{s.result.energy.total_work_J:.2f}"),
        ("natural release arm angle", "gs-natural-release", "deg", lambda s: _fmt(natural(s), ".2f")),
        ("release arm angle", "gs-release", "deg", lambda s: _fmt(release(s), ".2f")),
        ("largest tip deflection", "gs-tip", "mm", lambda s: _fmt(tip(s), ".1f")),
    ]


def _shot_number(shot: ShotView | None, name: str) -> str:
    numbers = numbers_of(shot)
    return "" if name not in numbers else f"{numbers[name][0]:.1f}"


# -- serving ---------------------------------------------------------------
def build_app(shot: ShotFunction | None = None, preset: str = "lampsa-driver") -> Any:
    """The page of one browser session (a Panel template); what :func:`serve` hands each visitor."""
    explorer = Explorer(shot=shot, preset=preset)
    pn.state.on_session_destroyed(lambda context: explorer.close())
    return explorer.template


def _warm_up() -> None:
    """Load the compiled kernels and pandas once, so the first swing of each model is as quick as the rest."""
    for name in ("lampsa-driver", "driver"):
        with contextlib.suppress(GolfswingError):  # the shipped presets reach impact
            result = Setup.from_preset(name).simulate()
            result.to_pandas()
            shot_of(find_shot_function(), result, None)


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def exposure_warning(host: str, port: int) -> str | None:
    """What ``golfswing explore --host`` prints when the page is open to other machines (None on loopback)."""
    if is_loopback(host):
        return None
    return (
        f"golfswing: warning: serving on {host}: anyone who can reach this machine on port {port} can use the "
        "explorer (it runs swings on your computer); bind 127.0.0.1 to keep it private"
    )


def free_port(host: str = "127.0.0.1") -> int:
    """A port nobody listens on at ``host`` now."""
    with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET) as probe:
        probe.bind((host, 0))
        return int(probe.getsockname()[1])


def serve(
    port: int = DEFAULT_PORT,
    host: str = "127.0.0.1",
    open_browser: bool = True,
    shot: ShotFunction | None = None,
    preset: str = "lampsa-driver",
    start: bool = True,
) -> Any:
    """Serve the explorer at ``http://host:port/`` until interrupted (``start=False``: return the server).

    Binds the loopback address unless ``host`` says otherwise, and then warns
    that anyone who can reach the machine can use the page.  ``port=0`` picks
    a free port.  ``shot`` is the ball-flight hook (:mod:`.shot`).  The
    server writes no files: exports are downloads in the browser.
    """
    load_preset(preset)  # a bad name fails here, naming the choices
    if port == 0:
        port = free_port(host if host != "0.0.0.0" else "127.0.0.1")
    if not (0 < port < 65536):
        raise ParameterError(f"port {port}: expected a port number from 1 to 65535")
    loopback = is_loopback(host)
    warning = exposure_warning(host, port)
    if warning is not None:
        print(warning, file=sys.stderr)
    origins = [f"{name}:{port}" for name in ("127.0.0.1", "localhost")] if loopback else ["*"]
    if loopback and host not in ("127.0.0.1", "localhost"):
        origins.append(f"{host}:{port}" if ":" not in host else f"[{host}]:{port}")
    threading.Thread(target=_warm_up, name="golfswing-explorer-warm-up", daemon=True).start()

    def page() -> Any:
        return build_app(shot, preset)

    url = f"http://{host if ':' not in host else f'[{host}]'}:{port}/"
    try:
        server = pn.serve(
            {"/": page},
            port=port,
            address=host,
            websocket_origin=origins,
            show=False,
            start=False,
            title="golfswing explorer",
            verbose=False,
            websocket_max_message_size=WEBSOCKET_MAX_BYTES,
        )
    except OSError as exc:
        raise ParameterError(f"port {port}: cannot listen on {host} ({exc.strerror})") from None
    print(f"golfswing explorer: {url} (Ctrl-C stops it)", flush=True)
    if not start:
        return server
    if open_browser:
        server.io_loop.add_callback(server.show, "/")
    server.start()
    try:
        server.io_loop.start()
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
    return server
