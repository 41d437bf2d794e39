"""The explorer's logic without a browser: set-ups, exports, uploads, error placement, the jobs, the shot hook."""

from __future__ import annotations

import json
import threading
import tomllib
from typing import ClassVar

import numpy as np
import pytest

from golfswing import GolfswingError, ParameterError, load_preset, make_wrist_action, preset_toml, simulate
from golfswing.analysis.optimal_progress import OptimizationProgress
from golfswing.errors import SwingError
from golfswing.params import params_from_mapping
from golfswing.visualisation.explorer.jobs import OptimizeJob, OptimumView, SweepJob
from golfswing.visualisation.explorer.optimize_card import OptimizeCard, rigid_only_note
from golfswing.visualisation.explorer.shot import ShotView, find_shot_function, numbers_of, shot_of
from golfswing.visualisation.explorer.state import (
    MAX_UPLOAD_BYTES,
    MEASURED,
    WRIST_OPTIONS,
    Setup,
    culprit,
    parameter_controls,
    parse_params_upload,
    parse_torque_upload,
)


def keys_of(setup: Setup) -> list[str]:
    return [*setup.values, *WRIST_OPTIONS, "action", "criterion", "rtol", "model"]


def test_every_parameter_becomes_a_control_of_its_kind():
    controls = {c.key: c for c in parameter_controls(load_preset("driver"))}
    assert controls["shaft.flexural_rigidity_N_m2"].kind == "float"
    assert controls["shaft.n_modes"].kind == "int"
    assert controls["shaft.centrifugal_stiffening"].kind == "bool"
    assert controls["shaft.modal_damping_N_s_m"].kind == "numbers"
    assert controls["setup.shoulder_torque"].kind == "text"
    assert "EI" in controls["shaft.flexural_rigidity_N_m2"].doc


def test_the_setup_simulates_what_the_api_simulates():
    setup = Setup.from_preset("lampsa-driver").with_value("action", "AW").with_value("onset_deg", 200.0)
    setup = setup.with_value("club.head_mass_kg", 0.21)
    expected = simulate(
        load_preset("lampsa-driver").with_changes(club={"head_mass_kg": 0.21}),
        wrist=make_wrist_action("AW", wrist_torque_Nm=15.0, onset_deg=200.0),
    )
    assert setup.simulate().head_speed == expected.head_speed
    # the controls an action does not read are not passed on (the CLI would refuse them)
    assert setup.wrist_controls == ("wrist_torque_Nm", "onset_deg", "termination_deg", "wrist_torque_slope_Nm_s")


def test_list_controls_take_comma_separated_numbers():
    setup = Setup.from_preset("driver").with_value("shaft.modal_damping_N_s_m", "0.3, 0.2")
    assert setup.params().shaft.modal_damping_N_s_m == (0.3, 0.2)
    with pytest.raises(ParameterError, match=r"\[shaft\] modal_damping_N_s_m"):
        setup.with_value("shaft.modal_damping_N_s_m", "0.3, lots").params()


def test_exported_toml_round_trips_through_the_cli(cli, tmp_path):
    setup = Setup.from_preset("lampsa-driver", action="PAW").with_value("release_deg", 170.0)
    setup = setup.with_value("arm.mass_kg", 7.0).with_value("setup.shoulder_torque", "ramp:110:0.05")
    path = tmp_path / "explorer-setup.toml"
    path.write_text(setup.to_toml(str(path)))
    assert params_from_mapping(tomllib.loads(path.read_text())) == setup.params()
    header = path.read_text().splitlines()[1].removeprefix("#").split()
    assert header[:2] == ["golfswing", "simulate"]
    done = cli(*header[1:], "--json")
    assert done.code == 0, done.stderr
    assert json.loads(done.stdout)["impact"]["head_speed_m_s"] == pytest.approx(setup.simulate().head_speed, rel=1e-12)


def test_errors_sit_beside_the_control_that_caused_them():
    setup = Setup.from_preset("lampsa-driver")
    keys = keys_of(setup)
    bad_head = setup.with_value("club.head_mass_kg", 1.0)
    with pytest.raises(ParameterError) as caught:
        bad_head.simulate()
    assert culprit(caught.value, "arm.mass_kg", keys) == "club.head_mass_kg"  # the message names it
    no_onset = setup.with_value("action", "AW").with_value("onset_deg", None)
    with pytest.raises(GolfswingError) as caught:
        no_onset.simulate()
    assert str(caught.value) == "onset_deg: required by wrist action AW"
    assert culprit(caught.value, "action", keys) == "onset_deg"
    weak = setup.with_value("action", "PW").with_value("wrist_torque_Nm", 1.0)
    with pytest.raises(SwingError) as caught:
        weak.simulate()
    assert culprit(caught.value, "wrist_torque_Nm", keys) == "wrist_torque_Nm"  # the change that broke it
    with pytest.raises(GolfswingError) as caught:
        setup.with_value("setup.shoulder_torque", "lots").simulate()
    assert culprit(caught.value, None, keys) == "setup.shoulder_torque"


def test_uploads_are_parsed_size_limited_and_never_run():
    params = parse_params_upload(preset_toml("driver").encode(), "mine.toml")
    assert params == load_preset("driver")
    with pytest.raises(ParameterError, match=r"mine\.toml: \d+ kB is more than an upload may be"):
        parse_params_upload(b"#" * (MAX_UPLOAD_BYTES + 1), "mine.toml")
    with pytest.raises(ParameterError, match=r"mine\.toml: not valid TOML"):
        parse_params_upload(b"import os; os.remove('x')", "mine.toml")
    with pytest.raises(ParameterError, match="not a UTF-8 text file"):
        parse_params_upload(b"\xff\xfe\x00", "mine.toml")


def test_torque_tables_become_profiles():
    measured = parse_torque_upload(
        b"time_s,shoulder_torque_Nm,wrist_torque_Nm\n0,100,0\n0.2,120,5\n0.5,120,5\n", "robot.csv"
    )
    assert measured.wrist is not None and measured.cli_option == "--torques-csv"
    assert measured.shoulder(0.1) == pytest.approx(110.0)
    setup = Setup.from_preset("lampsa-driver", action=MEASURED, torque_table=measured)
    result = setup.simulate()
    assert result.wrist.describe()["action"] == "profile"
    assert setup.cli_args()[2:4] == ["--torques-csv", "robot.csv"]
    shoulder = parse_torque_upload(b"time_s,torque_Nm\n0,90\n1,90\n", "g1.csv")
    assert shoulder.wrist is None and shoulder.shoulder(0.3) == 90.0
    with pytest.raises(GolfswingError, match=r"g1\.csv: line 2: expected numbers"):
        parse_torque_upload(b"time_s,torque_Nm\n=SYSTEM('ls'),1\n1,2\n", "g1.csv")


def test_the_sweep_job_reports_progress_and_finds_the_chapter_2_optimum():
    seen: list[float] = []
    done = threading.Event()
    answer: dict[str, object] = {}

    def finished(optima, error):
        answer.update(optima=optima, error=error)
        done.set()

    job = SweepJob(load_preset("lampsa-driver"), ["PW"], [10.0, 15.0], None, lambda f, m: seen.append(f), finished)
    job.start()
    assert done.wait(300), "the sweep did not finish"
    assert answer["error"] is None
    optima = answer["optima"]
    row = optima[(optima["wrist_torque_Nm"] == 15.0) & (optima["criterion"] == "maximum")].iloc[0]
    assert int(row["release_deg"]) == 172  # as `golfswing sweep` (Table 2-3's PW optimum at T = 15 N m)
    assert set(optima["action"]) == {"PW"}
    assert seen == sorted(seen) and seen[0] == 0.0 and seen[-1] == 1.0 and len(seen) == 3


def test_the_sweep_job_says_why_it_cannot_run():
    done = threading.Event()
    answer: dict[str, object] = {}
    job = SweepJob(
        load_preset("driver"), ["PW"], [15.0], None, lambda f, m: None, lambda o, e: (answer.update(e=e), done.set())
    )
    job.start()
    assert done.wait(60)
    assert "need the rigid model" in str(answer["e"])


def run_optimize_job(
    params, torque: float = 15.0, criterion: str = "maximum", cancel_at: str | None = None, timeout_s: float = 300
):
    """Run an OptimizeJob to its end: (view, error, progress messages); ``cancel_at``: cancel at the first such one."""
    seen: list[tuple[float, str]] = []
    done = threading.Event()
    answer: dict[str, object] = {}

    def progress(fraction: float, message: str) -> None:
        assert not done.is_set(), "progress after the end"
        seen.append((fraction, message))
        if cancel_at is not None and cancel_at in message:
            job.cancel()

    def finished(view, error):
        answer.update(view=view, error=error)
        done.set()

    job = OptimizeJob(params, torque, criterion, None, progress, finished, label="test", min_interval_s=0.0)
    job.start()
    assert done.wait(timeout_s), "the optimization did not finish"
    job.join(10)
    assert not job.running
    return answer["view"], answer["error"], seen


class PageStub:
    """What the Optimize card uses of the page: its set-up, error panes, views and event loop (run at once)."""

    def __init__(self, setup: Setup) -> None:
        import panel as pn

        self.setup = setup
        self.calls: list[tuple[str, tuple]] = []
        self.errors: list[dict] = []
        self.overlays: list[tuple] = []
        self.views = self
        self._error_pane = lambda key: pn.pane.Alert("")
        self._show_errors = self.errors.append
        self._show_numbers = lambda: self.calls.append(("_show_numbers", ()))
        self.show_optimum = lambda *arrays: self.overlays.append(arrays)

    def _later(self, function):
        def call(*args):
            self.calls.append((function.__name__, args))
            function(*args)

        return call


def run_card(setup: Setup, timeout_s: float = 300) -> tuple[OptimizeCard, PageStub]:
    page = PageStub(setup)
    card = OptimizeCard(page)  # type: ignore[arg-type]
    card.sync(setup)
    card._on_run(None)
    if card.job is not None:
        card.job.join(timeout_s)
        assert not card.job.running, "the optimization did not finish"
    return card, page


@pytest.fixture(scope="module")
def optimized_card():
    return run_card(Setup.from_preset("lampsa-driver"))


def test_the_optimize_card_shows_its_progress_and_a_verified_optimum(optimized_card):
    card, page = optimized_card
    view = card.optimum
    assert isinstance(view, OptimumView) and page.errors == [{}]
    progress = [args for name, args in page.calls if name == "_progress"]
    fractions = [f for f, _ in progress]
    assert fractions == sorted(fractions) and fractions[0] == 0.0 and fractions[-1] == 1.0
    messages = " | ".join(m for _, m in progress)
    for stage in ("grid searches", "start 1/4", "mesh 2", "IPOPT iteration", "re-simulating"):
        assert stage in messages
    assert [name for name, _ in page.calls][-2:] == ["_done", "_show_numbers"]
    assert card.status.object.startswith("optimization done") and not card.run.disabled and card.cancel.disabled
    # the optimum is never worse than the Chapter 2 patterns, and the ordinary path agrees with it
    assert view.grid_head_speed_m_s is not None and view.head_speed_m_s >= view.grid_head_speed_m_s
    assert view.gain == pytest.approx(view.head_speed_m_s / view.grid_head_speed_m_s - 1.0, rel=1e-12)
    assert view.resimulated_head_speed_m_s == pytest.approx(view.head_speed_m_s, rel=1e-4)
    assert view.summary["wrist_torque_max_Nm"] == 15.0  # the page's wrist torque, the card's box being blank
    # the torque history drawn: locked first, then |G2| <= T up to impact
    ((time_s, wrist, _),) = page.overlays
    free = time_s > view.phases[0]["end_time_s"] + 1e-9
    assert view.phases[0]["kind"] == "locked" and len(view.phases) >= 2
    assert np.abs(wrist[free]).max() <= 15.0 * (1 + 1e-6)
    assert time_s[-1] == pytest.approx(view.summary["optimum"]["impact_time_s"], rel=1e-4)
    assert card.phases.object.count("<tr>") == len(view.phases) and "to impact" in card.phases.object
    numbers = card.numbers_html()
    for css in ("gs-opt-head-speed", "gs-opt-resimulated", "gs-opt-grid", "gs-opt-gain"):
        assert css in numbers
    assert f"{view.head_speed_m_s:.4f}" in numbers and f"{100 * view.gain:+.3f}" in numbers


def test_the_optimize_card_solves_for_carry_as_golfswing_optimize_does():
    setup = Setup.from_preset("lampsa-driver")
    page = PageStub(setup)
    card = OptimizeCard(page)  # type: ignore[arg-type]
    card.objective.value = "carry"
    card._on_run(None)
    card.job.join(300)
    view = card.optimum
    assert page.errors == [{}] and isinstance(view, OptimumView) and view.objective == "carry"
    assert view.summary["objective"] == "carry" and "for carry" in view.label
    # the page's answer is the library's for the same set-up
    from golfswing import optimize

    library = optimize(setup.params(), wrist_torque_max_Nm=15.0, objective="carry").to_dict()
    assert view.carry_m == pytest.approx(library["shot"]["carry_m"], rel=1e-9)
    assert view.grid_carry_m == pytest.approx(library["carry_baseline"]["best_grid_carry_m"], rel=1e-9)
    # the carry optimum carries at least as far as the best Chapter 2 swing by carry and the head-speed optimum
    # (to the surrogate's stated 0.2 m), and the table's value agrees with the re-simulated shot within it
    assert view.carry_m >= view.grid_carry_m - 0.2 and view.carry_m >= view.head_speed_optimum_carry_m - 0.2
    assert abs(view.carry_m - view.surrogate_carry_m) <= 0.2
    numbers = card.numbers_html()
    for css in ("gs-opt-carry", "gs-opt-grid-carry", "gs-opt-carry-gain", "gs-opt-carry-of-speed", "gs-opt-head-speed"):
        assert css in numbers
    assert f"{view.carry_m:.2f}" in numbers and f"({view.grid_carry_action})" in numbers


def test_the_optimize_card_names_a_model_the_optimizer_does_not_solve():
    # the normalized model has no optimal-control problem at all (the flexible one is being written: issue 11.5)
    card, page = run_card(Setup.from_preset("ch4-golfer"), timeout_s=60)
    assert card.note.visible and "rigid model only" in card.note.object
    (message,) = page.errors[-1].values()
    assert "normalized model" in message and "\n" not in message and card.optimum is None
    assert "rigid model only" in rigid_only_note("flexible") and rigid_only_note("rigid") == ""


def test_an_optimizer_that_does_not_converge_leaves_its_one_line_message_under_the_card(monkeypatch):
    import golfswing.api
    from golfswing.errors import OptimizationError

    message = "IPOPT did not converge on the refined mesh of 128 intervals (Restoration_Failed)"

    def fails(params, **options):
        options["progress"](OptimizationProgress("start", "first mesh", 0.15))
        raise OptimizationError(message)

    monkeypatch.setattr(golfswing.api, "optimize", fails)
    card, page = run_card(Setup.from_preset("lampsa-driver"), timeout_s=60)
    assert page.errors[-1] == {"optimize": message} and card.optimum is None
    assert not card.run.disabled and not card.progress.visible  # ready for the next run


def test_the_optimize_job_cancels_within_an_iteration():
    view, error, seen = run_optimize_job(load_preset("lampsa-driver"), cancel_at="IPOPT iteration 2")
    assert view is None and error == "optimization cancelled"
    assert "IPOPT iteration 2" in seen[-1][1]  # nothing ran on after the cancel


def test_the_optimize_job_says_why_it_cannot_run():
    view, error, _ = run_optimize_job(load_preset("lampsa-driver"), criterion="sideways", timeout_s=60)
    assert view is None and "criterion" in str(error) and "\n" not in str(error)


class FakeShot:
    """A stand-in answer with the attributes the hook reads (no physics: the hook's wiring only)."""

    carry_m = 201.5
    downrange_m = (0.0, 100.0, 201.5)
    height_m = (0.0, 30.0, 0.0)
    numbers: ClassVar[dict[str, tuple[float, str]]] = {"ball speed": (70.0, "m/s")}


def test_the_shot_hook_reads_any_answer_with_carry_and_path():
    assert find_shot_function(lambda r, loft: FakeShot()) is not None
    result = simulate(preset="lampsa-driver")
    shot = shot_of(lambda r, loft: FakeShot(), result, 10.5)
    assert isinstance(shot, ShotView) and shot.carry_m == 201.5
    np.testing.assert_array_equal(shot.height_m, [0.0, 30.0, 0.0])
    assert list(numbers_of(shot)) == ["carry", "ball speed"]
    assert shot_of(None, result, None) is None


def test_the_server_is_private_unless_told_otherwise():
    from golfswing.visualisation.explorer.app import exposure_warning, is_loopback, serve

    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.0.2.7")
    assert exposure_warning("127.0.0.1", 5006) is None
    assert "anyone who can reach this machine on port 5006" in exposure_warning("0.0.0.0", 5006)
    server = serve(port=0, open_browser=False, start=False)
    try:
        assert server.address == "127.0.0.1" and server.port > 0
    finally:
        server.stop()


def test_bad_explore_options_are_one_line_errors(cli):
    done = cli("explore", "--no-browser", "--port", "70000")
    assert (
        done.code == 2
        and done.stderr.strip() == "golfswing: error: --port 70000: expected a port number from 1 to 65535"
    )
    done = cli("explore", "--no-browser", "--preset", "nope")
    assert done.code == 2 and done.stderr.startswith("golfswing: error: preset 'nope': no such preset")
