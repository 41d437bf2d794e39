"""The flexible model from the shell and from files: JSON keys, measured torques, bad input."""

from __future__ import annotations

import json

import pytest
from scipy.integrate import quad

from golfswing import load_preset, simulate
from golfswing.actuation.measured import ProfileWrist, read_measured_torques
from golfswing.actuation.profiles import PiecewiseLinear
from golfswing.errors import ParameterError
from golfswing.params import load_params


def test_simulate_flexible_json_has_the_rigid_blocks_and_a_shaft_block(cli):
    done = cli("simulate", "--model", "flexible", "--preset", "robot-club", "--criterion", "stance-center", "--json")
    assert done.code == 0, done.stderr
    data = json.loads(done.stdout)
    assert {"impact", "energy", "release", "natural_release", "shaft"} <= set(data)
    assert {"tip_deflection_m", "strain_energy_J", "strain_energy_change_J", "modes_hz"} <= set(data["shaft"])
    assert data["impact"]["ball_position_m"] == pytest.approx(0.0, abs=1e-12)  # measured 1e-15 m
    assert abs(data["energy"]["balance_residual_J"]) < 1e-11 * data["energy"]["total_work_J"]  # measured 1.7e-14
    bodies = data["bodies"]
    club = bodies["grip_kinetic_J"] + bodies["shaft_kinetic_J"] + bodies["head_kinetic_J"]
    assert club == pytest.approx(data["energy"]["club_kinetic_J"], rel=1e-12)
    assert bodies["arm_kinetic_J"] == pytest.approx(data["energy"]["arm_kinetic_J"], rel=1e-12)


def _write_measured(path, wrist_values):
    rows = ["time_s,shoulder_torque_Nm,wrist_torque_Nm"]
    rows += [f"{t:.3f},75,{w}" for t, w in zip((0.0, 0.25, 0.30, 0.60), wrist_values)]
    path.write_text("\n".join(rows) + "\n")


def test_measured_torques_zero_wrist_equals_natural_release(tmp_path):
    table = tmp_path / "measured.csv"
    _write_measured(table, (0, 0, 0, 0))
    shoulder, wrist = read_measured_torques(table)
    assert isinstance(shoulder, PiecewiseLinear) and isinstance(wrist, ProfileWrist)
    driver = load_preset("driver")
    # the table's breakpoints restart the integrator, which moves v_h by 3.8e-12 m/s (measured)
    assert simulate(driver, shoulder=shoulder, wrist=wrist).head_speed == pytest.approx(
        simulate(driver).head_speed, abs=1e-10
    )


def test_measured_negative_wrist_torque_slows_the_head(invoke, tmp_path):
    table = tmp_path / "measured.csv"
    _write_measured(table, (0, 0, -4, -8))
    done = invoke("simulate", "--model", "flexible", "--torques-csv", str(table), "--json")
    assert done.code == 0, done.stderr
    data = json.loads(done.stdout)
    assert data["wrist_action"]["action"] == "profile"
    # the retarding torque acts from the natural release on: its work is int G2 beta' dt over the free wrist
    shoulder, wrist = read_measured_torques(table)
    swing = simulate(load_preset("driver"), shoulder=shoulder, wrist=wrist)
    n = swing.model.n_dof
    breaks = [t for t in wrist.breakpoints if swing.release.time_s < t < swing.impact.time_s]
    work, _ = quad(lambda t: wrist.profile(t) * swing.state_at(t)[n + 1], swing.release.time_s, swing.impact.time_s,
                   points=breaks, limit=200)  # fmt: skip
    assert data["energy"]["wrist_work_J"] == pytest.approx(work, rel=1e-8) and work < -1.0  # measured -4.79 J
    # about 1 m/s slower than the driver's NW swing (measured 38.70 against 39.68 m/s)
    assert 0.5 < simulate(load_preset("driver")).head_speed - data["impact"]["head_speed_m_s"] < 1.5


BAD = [
    ("n_modes = 2", "n_modes = 0", "n_modes"),
    ("n_modes = 2", "n_modes = 1.5", "n_modes"),
    ("modal_damping_N_s_m = [0.519, 0.479]", "modal_damping_N_s_m = [0.5, 0.5, 0.5]", "modal_damping_N_s_m"),
    ("modal_damping_N_s_m = [0.519, 0.479]", "modal_damping_N_s_m = [0.5, -1.0]", "modal_damping_N_s_m[1]"),
    ("flexural_rigidity_N_m2 = 33.78", "flexural_rigidity_N_m2 = -33.78", "flexural_rigidity_N_m2"),
    ("mode_amplitudes_m = []", "mode_amplitudes_m = [0.01]", "mode_amplitudes_m"),
    ("stopper = false", "stopper = 1", "stopper"),
    ("radius_m = 0.025", "radius_m = 0.025\ncolour = 3", "colour"),
]


@pytest.mark.parametrize(("old", "new", "culprit"), BAD)
def test_bad_parameter_files_name_the_key_and_file(tmp_path, old, new, culprit):
    from golfswing.params.presets import preset_path

    text = preset_path("driver").read_text()
    assert old in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new))
    with pytest.raises(ParameterError) as info:
        load_params(path)
    message = str(info.value)
    assert culprit in message and str(path) in message and "\n" not in message


def test_bad_parameter_file_on_the_command_line_exits_2(cli, tmp_path):
    from golfswing.params.presets import preset_path

    path = tmp_path / "bad.toml"
    path.write_text(preset_path("driver").read_text().replace("n_modes = 2", "n_modes = 0"))
    done = cli("simulate", "--params", str(path), "--json")
    assert done.code == 2
    assert "n_modes" in done.stderr and len(done.stderr.strip().splitlines()) == 1 and done.stdout == ""


def test_reproduce_ch3_writes_its_report(reproduced):
    report, folder = reproduced("ch3")
    for table in ("ch3_swings", "ch3_subject_fits", "ch3_mode_convergence"):
        assert (folder / f"{table}.csv").is_file()
    assert (folder / "report.md").is_file()
    for figure in report.figures:
        assert (folder / figure.filename).stat().st_size > 1000
    # the identified subjects reproduce every number they were fitted to, on the ordinary simulation path
    fitted = [c for c in report.comparisons if c.role == "fitted"]
    assert len(fitted) == 5 and all(c.within_tolerance for c in fitted)
    # all of them results of the subjects' own (negative) swings: the neutral and positive actions are predicted
    assert not any(word in c.quantity for c in fitted for word in ("neutral", "positive torque"))
    # every other number of theirs is a prediction with a stated tolerance (or a finding that can fail)
    predicted = [c for c in report.comparisons if c.role == "predicted"]
    assert len(predicted) == 30 and all(c.tolerance is not None or c.agrees is not None for c in predicted)
    # fitted rows first, then the predictions, so a reader sees which agreement was earned
    roles = [c.role for c in report.comparisons if c.role]
    assert roles == ["fitted"] * len(fitted) + ["predicted"] * len(predicted)
    # the subject-like driver golfer stays as a labelled extra, shown for orientation only
    extra = [c for c in report.comparisons if c.quantity.startswith("driver (extra)")]
    assert len(extra) == 15 and not any(c.role for c in extra)
    assert sum(bool(c.finding_only) for c in extra) == 9 and all(c.agrees for c in extra if not c.finding_only)
