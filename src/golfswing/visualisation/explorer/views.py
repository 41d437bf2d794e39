"""The explorer's figures (Bokeh): stick figure with a time scrubber, histories, torques, energy, shot.

Every figure draws from ColumnDataSources that :class:`SwingViews` refills in
place, so a new swing costs a data update, not a new figure.  A pinned swing
is drawn from its own sources, dashed and grey, over the current one.
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from bokeh.models import ColumnDataSource, FactorRange, HoverTool, Range1d, Span
from bokeh.plotting import figure

if TYPE_CHECKING:
    from golfswing.simulation.result import SwingResult
    from golfswing.visualisation.explorer.shot import ShotView

N_FRAMES = 81  # scrubber positions from the start to impact
DISPLAY_DT_S = 1e-3  # the figures' sampling step: ~330 points a swing, half the cost of the CSV's 0.5 ms
N_STROBE = 14  # stick figures in the stroboscopic view, as the CLI's figure
PIN_COLOR = "#8c8c8c"
ARM_COLOR, CLUB_COLOR, HEAD_COLOR = "#1f3b99", "#222222", "#e07b00"
ENERGY_TERMS = (
    ("shoulder work", "shoulder_work_J"),
    ("wrist work", "wrist_work_J"),
    ("gravity work", "gravity_work_J"),
    ("arm kinetic", "arm_kinetic_J"),
    ("club kinetic", "club_kinetic_J"),
    ("head K4 = m v_h^2/2", "head_kinetic_horizontal_J"),
    ("shaft strain", "strain_energy_J"),
    ("dissipated", "dissipated_J"),
)
EVENT_NAMES = {"natural_release", "release", "wrist_torque_on", "wrist_torque_off"}


@dataclass(frozen=True)
class SwingDrawing:
    """What the figures need of one swing, computed once when it arrives."""

    history: dict[str, np.ndarray]
    frame_times: np.ndarray
    frames: list[np.ndarray]  # link points at each frame time, shoulder first
    strobe: list[np.ndarray]
    events: list[tuple[str, float]]
    ball: tuple[float, float]

    @property
    def largest_tip_deflection_m(self) -> float | None:
        """The flexible shaft's largest tip deflection on the swing (None for a rigid club)."""
        tip = self.history.get("tip_deflection_m")
        return None if tip is None else float(np.max(np.abs(tip)))

    @classmethod
    def of(cls, result: SwingResult) -> SwingDrawing:
        model, n = result.model, result.model.n_dof
        t_end = result.impact.time_s

        def points(t: float) -> np.ndarray:
            return np.asarray(model.link_points(result.state_at(float(t))[:n]), dtype=float)

        frame_times = np.linspace(0.0, t_end, N_FRAMES)
        frames = [points(t) for t in frame_times]
        strobe = [frames[round(k)] for k in np.linspace(0, N_FRAMES - 1, N_STROBE)]
        events = [(e.name, e.time_s) for e in result.events if e.name in EVENT_NAMES and e.time_s <= t_end]
        events.append(("impact", t_end))
        return cls(
            history=result.sample(DISPLAY_DT_S),
            frame_times=frame_times,
            frames=frames,
            strobe=strobe,
            events=events,
            ball=(result.ball_position, result.impact.head_height_m),
        )


def _time_columns(drawing: SwingDrawing | None) -> dict[str, Any]:
    if drawing is None:
        return {k: [] for k in _TIME_KEYS}
    h = drawing.history
    out = {
        "t": h["time_s"],
        "arm_deg": np.degrees(h["arm_angle_rad"]),
        "wrist_deg": np.degrees(h["wrist_angle_rad"]),
        "arm_rate": h["arm_rate_rad_s"],
        "wrist_rate": h["wrist_rate_rad_s"],
        "v_h": h["head_vx_m_s"],
        "speed": h["head_speed_m_s"],
        "shoulder_torque": h["shoulder_torque_Nm"],
        "wrist_torque": h["wrist_torque_Nm"],
        "tip_mm": 1e3 * h["tip_deflection_m"] if "tip_deflection_m" in h else np.full(len(h["time_s"]), np.nan),
    }
    return out


_TIME_KEYS = (
    "t",
    "arm_deg",
    "wrist_deg",
    "arm_rate",
    "wrist_rate",
    "v_h",
    "speed",
    "shoulder_torque",
    "wrist_torque",
    "tip_mm",
)


def _links(frames: list[np.ndarray]) -> tuple[dict[str, list], dict[str, list]]:
    """Arm (shoulder to wrist) and club (wrist onwards) polylines of each frame."""
    arm = {"xs": [f[:2, 0] for f in frames], "ys": [f[:2, 1] for f in frames]}
    club = {"xs": [f[1:, 0] for f in frames], "ys": [f[1:, 1] for f in frames]}
    return arm, club


def _shade(k: int, count: int) -> float:
    return 0.2 + 0.8 * k / max(count - 1, 1)


class SwingViews:
    """The figures and their data sources; ``show``, ``pin`` and ``set_frame`` refill them."""

    def __init__(self) -> None:
        self.current: SwingDrawing | None = None
        self.pinned: SwingDrawing | None = None
        self.series = ColumnDataSource(_time_columns(None))
        self.pinned_series = ColumnDataSource(_time_columns(None))
        self.events = ColumnDataSource({"t": [], "name": []})
        self.strobe_arm = ColumnDataSource({"xs": [], "ys": [], "alpha": []})
        self.strobe_club = ColumnDataSource({"xs": [], "ys": [], "alpha": []})
        self.pinned_strobe = ColumnDataSource({"xs": [], "ys": []})
        self.head_path = ColumnDataSource({"x": [], "y": []})
        self.pinned_path = ColumnDataSource({"x": [], "y": []})
        self.ball = ColumnDataSource({"x": [], "y": []})
        self.frame_arm = ColumnDataSource({"x": [], "y": []})
        self.frame_club = ColumnDataSource({"x": [], "y": []})
        self.energy = ColumnDataSource({"term": [], "value": [], "pinned": []})
        self.shot_path = ColumnDataSource({"x": [], "y": []})
        self.pinned_shot_path = ColumnDataSource({"x": [], "y": []})
        self.optimum = ColumnDataSource({"t": [], "wrist_torque": [], "shoulder_torque": []})  # the optimizer's
        self.cursors: list[Span] = []
        self.y_columns: dict[Any, list[str]] = {}  # time figure -> the columns it draws
        self.stick = self._stick_figure()
        self.time_figures = self._time_figures()
        self.tip_figure = self.time_figures[-1]
        self.energy_figure = self._energy_figure()
        self.shot_figure = self._shot_figure()

    # -- figures -------------------------------------------------------------
    def _stick_figure(self) -> Any:
        fig = figure(
            title="stroboscopic view of the downswing (swing plane)",  # the page adds the scrubber's time
            x_axis_label="X along the target line (m)",
            y_axis_label="Y in the swing plane (m)",
            # ranges set by the server (square, so the swing keeps its shape): the browser computes none
            x_range=Range1d(-2.0, 2.0),
            y_range=Range1d(-2.0, 2.0),
            frame_width=430,
            frame_height=430,
            tools="pan,wheel_zoom,box_zoom,reset,save",
            name="stick_figure",
        )
        fig.multi_line("xs", "ys", source=self.pinned_strobe, color=PIN_COLOR, line_dash="dashed", line_width=1)
        fig.line("x", "y", source=self.pinned_path, color=PIN_COLOR, line_dash="dashed", line_width=1.5)
        fig.multi_line("xs", "ys", source=self.strobe_arm, color=ARM_COLOR, line_alpha="alpha", line_width=2.5)
        fig.multi_line("xs", "ys", source=self.strobe_club, color=CLUB_COLOR, line_alpha="alpha", line_width=1.2)
        fig.line("x", "y", source=self.head_path, color=HEAD_COLOR, line_width=1.5, legend_label="head path")
        fig.line("x", "y", source=self.frame_arm, color="#d62728", line_width=5)
        fig.line("x", "y", source=self.frame_club, color="#d62728", line_width=3)
        fig.scatter("x", "y", source=self.ball, size=11, fill_color="white", line_color="black", legend_label="ball")
        fig.scatter([0.0], [0.0], marker="square", size=7, color="black")
        fig.legend.location = "bottom_right"
        return fig

    def _time_figure(self, title: str, unit: str, lines: list[tuple[str, str, str]], x_range: Any = None) -> Any:
        ranges = {} if x_range is None else {"x_range": x_range}
        fig = figure(
            title=title,
            x_axis_label="time (s)",
            y_axis_label=unit,
            height=230,
            sizing_mode="stretch_width",
            tools="pan,wheel_zoom,box_zoom,reset,save",
            y_range=Range1d(0.0, 1.0),
            **ranges,
        )
        self.y_columns[fig] = [column for column, _, _ in lines]
        for column, label, color in lines:
            fig.line("t", column, source=self.pinned_series, color=color, line_dash="dashed", line_alpha=0.5)
            fig.line("t", column, source=self.series, color=color, line_width=2, legend_label=label)
        fig.vspan(x="t", source=self.events, line_color="#999999", line_dash="dotted")
        cursor = Span(location=0.0, dimension="height", line_color="#d62728", line_width=1)
        fig.add_layout(cursor)
        self.cursors.append(cursor)
        fig.add_tools(HoverTool(tooltips=[("t", "@t{0.0000} s"), ("value", "$y{0.000}")], mode="vline"))
        fig.legend.location = "top_left"
        fig.legend.label_text_font_size = "8pt"
        return fig

    def _time_figures(self) -> list[Any]:
        angles = self._time_figure(
            "angles",
            "deg",
            [("arm_deg", "arm theta1", "#1f77b4"), ("wrist_deg", "wrist theta2", "#ff7f0e")],
            Range1d(0.0, 0.35),
        )
        x_range = angles.x_range
        rates = self._time_figure(
            "angular rates",
            "rad/s",
            [("arm_rate", "arm", "#1f77b4"), ("wrist_rate", "wrist", "#ff7f0e")],
            x_range,
        )
        speed = self._time_figure(
            "club-head speed",
            "m/s",
            [("v_h", "horizontal v_h", "#d62728"), ("speed", "magnitude |v|", "#9467bd")],
            x_range,
        )
        torques = self._time_figure(
            "torques",
            "N m",
            [("shoulder_torque", "shoulder", "#2ca02c"), ("wrist_torque", "wrist (holding while locked)", "#8c564b")],
            x_range,
        )
        torques.line(
            "t", "wrist_torque", source=self.optimum, color="black", line_dash="dotdash", line_width=2,
            legend_label="optimal wrist torque (optimizer)",
        )  # fmt: skip
        self.torques_figure = torques
        tip = self._time_figure("shaft tip deflection", "mm", [("tip_mm", "tip deflection", "#17becf")], x_range)
        return [angles, rates, speed, torques, tip]

    def _energy_figure(self) -> Any:
        terms = [label for label, _ in ENERGY_TERMS]
        fig = figure(
            title="work and energy at impact (J): this swing (bars), pinned (outline)",
            y_range=FactorRange(*reversed(terms)),
            height=300,
            sizing_mode="stretch_width",
            tools="save",
            x_axis_label="J",
        )
        fig.hbar(y="term", right="value", height=0.6, source=self.energy, color="#4c72b0")
        fig.hbar(y="term", right="pinned", height=0.8, source=self.energy, fill_alpha=0, line_color="black")
        fig.add_tools(
            HoverTool(tooltips=[("", "@term"), ("this swing", "@value{0.00} J"), ("pinned", "@pinned{0.00} J")])
        )
        return fig

    def _shot_figure(self) -> Any:
        fig = figure(
            title="ball flight",
            x_axis_label="downrange (m)",
            y_axis_label="height (m)",
            height=260,
            sizing_mode="stretch_width",
            tools="pan,wheel_zoom,reset,save",
            match_aspect=True,
            x_range=Range1d(0, 10),
        )
        fig.line("x", "y", source=self.pinned_shot_path, color=PIN_COLOR, line_dash="dashed")
        fig.line("x", "y", source=self.shot_path, color="#2ca02c", line_width=2)
        return fig

    # -- data ----------------------------------------------------------------
    def show(self, result: SwingResult, drawing: SwingDrawing | None = None) -> None:
        """Draw ``result`` as the current swing (``drawing``: its :class:`SwingDrawing`, if made already)."""
        drawing = drawing if drawing is not None else SwingDrawing.of(result)
        self.current = drawing
        self.series.data = _time_columns(drawing)
        self.events.data = {"t": [t for _, t in drawing.events], "name": [n for n, _ in drawing.events]}
        arm, club = _links(drawing.strobe)
        alpha = [_shade(k, N_STROBE) for k in range(N_STROBE)]
        self.strobe_arm.data = {**arm, "alpha": alpha}
        self.strobe_club.data = {**club, "alpha": alpha}
        h = drawing.history
        self.head_path.data = {"x": h["head_x_m"], "y": h["head_y_m"]}
        self.ball.data = {"x": [drawing.ball[0]], "y": [drawing.ball[1]]}
        self.tip_figure.visible = "tip_deflection_m" in h
        self.energy.data = self._energy_columns(result)
        self.fit_ranges()
        self.set_frame(N_FRAMES - 1)

    def fit_ranges(self) -> None:
        """Ranges that hold the current and the pinned swing (set here, so the browser computes none)."""
        drawings = [d for d in (self.current, self.pinned) if d is not None]
        if not drawings:
            return
        points = np.vstack([np.vstack(d.strobe) for d in drawings])
        paths = np.vstack([np.column_stack([d.history["head_x_m"], d.history["head_y_m"]]) for d in drawings])
        every = np.vstack([points, paths, [[0.0, 0.0]]])
        low, high = every.min(axis=0), every.max(axis=0)
        centre, half = (low + high) / 2, 0.54 * float(np.max(high - low))
        _set_range(self.stick.x_range, centre[0] - half, centre[0] + half)
        _set_range(self.stick.y_range, centre[1] - half, centre[1] + half)
        optimum = self.optimum.data
        t_end = max([float(d.frame_times[-1]) for d in drawings] + [float(t) for t in optimum["t"][-1:]])
        _set_range(self.time_figures[0].x_range, 0.0, 1.02 * t_end)
        for fig, columns in self.y_columns.items():
            values = np.concatenate([_time_columns(d)[c] for d in drawings for c in columns])
            if fig is self.torques_figure:
                values = np.concatenate([values, np.asarray(optimum["wrist_torque"], dtype=float)])
            values = values[np.isfinite(values)]
            if len(values):
                low_y, high_y = float(values.min()), float(values.max())
                pad = 0.06 * (high_y - low_y) or 1.0
                _set_range(fig.y_range, low_y - pad, high_y + pad)

    def _energy_columns(self, result: SwingResult) -> dict[str, list]:
        current = [float(getattr(result.energy, key)) for _, key in ENERGY_TERMS]
        pinned = list(self.energy.data.get("pinned", [])) if self.pinned is not None else []
        return {
            "term": [label for label, _ in ENERGY_TERMS],
            "value": current,
            "pinned": pinned if len(pinned) == len(current) else [0.0] * len(current),
        }

    def pin(self, result: SwingResult | None) -> None:
        """Keep ``result`` on every figure, dashed, until unpinned (None)."""
        if result is None:
            self.pinned = None
            empty = {"xs": [], "ys": []}
            self.pinned_strobe.data = empty
            self.pinned_path.data = {"x": [], "y": []}
            self.pinned_series.data = _time_columns(None)
            self.pinned_shot_path.data = {"x": [], "y": []}
            self.energy.data = {**self.energy.data, "pinned": [0.0] * len(ENERGY_TERMS)}
            self.fit_ranges()
            return
        drawing = self.current if self.current is not None else SwingDrawing.of(result)
        self.pinned = drawing
        self.pinned_strobe.data = {
            "xs": [f[:, 0] for f in drawing.strobe],
            "ys": [f[:, 1] for f in drawing.strobe],
        }
        self.pinned_path.data = {"x": drawing.history["head_x_m"], "y": drawing.history["head_y_m"]}
        self.pinned_series.data = _time_columns(drawing)
        self.pinned_shot_path.data = dict(self.shot_path.data)
        self.energy.data = {**self.energy.data, "pinned": list(self.energy.data["value"])}
        self.fit_ranges()

    def show_optimum(self, time_s: Any, wrist_torque_Nm: Any, shoulder_torque_Nm: Any) -> None:
        """Overlay an optimal torque history on the torques figure (empty arrays: remove it)."""
        self.optimum.data = {"t": time_s, "wrist_torque": wrist_torque_Nm, "shoulder_torque": shoulder_torque_Nm}
        self.fit_ranges()

    def set_frame(self, index: int) -> None:
        """Show the swing at scrubber position ``index`` (0 = start, N_FRAMES - 1 = impact)."""
        if self.current is None:
            return
        index = int(min(max(index, 0), N_FRAMES - 1))
        points = self.current.frames[index]
        self.frame_arm.data = {"x": points[:2, 0], "y": points[:2, 1]}
        self.frame_club.data = {"x": points[1:, 0], "y": points[1:, 1]}
        for cursor in self.cursors:
            cursor.location = float(self.current.frame_times[index])

    def show_shot(self, shot: ShotView | None) -> None:
        """Draw the ball's flight (or clear it when there is none)."""
        if shot is None:
            self.shot_path.data = {"x": [], "y": []}
            return
        self.shot_path.data = {"x": np.asarray(shot.downrange_m), "y": np.asarray(shot.height_m)}
        reach = max(float(np.nanmax(shot.downrange_m)) if len(shot.downrange_m) else 0.0, shot.carry_m, 10.0)
        self.shot_figure.x_range.start, self.shot_figure.x_range.end = 0.0, 1.05 * reach


def _set_range(axis: Range1d, start: float, end: float) -> None:
    """Move a range, and its reset tool's target with it."""
    axis.start, axis.end = start, end
    axis.reset_start, axis.reset_end = start, end


def numbers_table(rows: list[tuple[str, str, str, str | None, str]], heading: str = "this swing") -> str:
    """HTML of the numbers panel: (label, css class, this swing, pinned or None, unit)."""
    pinned = any(r[3] is not None for r in rows)
    head = f"<tr><th></th><th>{html.escape(heading)}</th>" + ("<th>pinned</th>" if pinned else "") + "<th></th></tr>"
    body = []
    for label, css, value, pin, unit in rows:
        cells = f'<td class="gs-value {css}">{html.escape(value)}</td>'
        if pinned:
            cells += f'<td class="gs-pinned {css}-pinned">{html.escape(pin or "")}</td>'
        body.append(f"<tr><th>{html.escape(label)}</th>{cells}<td>{html.escape(unit)}</td></tr>")
    return f'<table class="gs-numbers">{head}{"".join(body)}</table>'
