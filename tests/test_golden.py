"""Golden values: every model family and preset recomputed and compared with tests/data/golden.json.

The tolerances per quantity type are :data:`golfswing.reproduction.golden.TOLERANCES` (a few
times what the numerics achieve, measured by ``--measure``; docs/testing.md).  A failure lists
every number that moved.  Regenerate the file only for an intended change of physics:
``python -m golfswing.reproduction.golden --write``.
"""

from __future__ import annotations

import copy
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from golfswing.errors import ParameterError
from golfswing.params import preset_names, registered_models
from golfswing.reproduction import golden

GOLDEN_PATH = Path(__file__).parent / "data" / "golden.json"


@pytest.fixture(scope="module")
def recorded() -> dict:
    return golden.load(GOLDEN_PATH)


@pytest.fixture(scope="module")
def now() -> dict[str, golden.Case]:
    return golden.compute()


def test_every_golden_value_is_reproduced(recorded, now):
    moved = golden.compare(recorded, now)
    assert not moved, golden.report_moved(moved)


def test_the_golden_file_covers_every_shipped_preset_model_family_and_kind(recorded):
    cases = recorded["cases"].values()
    presets = {case["preset"] for case in cases}
    assert set(preset_names()) - presets == set(), "presets without golden values"
    assert set(registered_models()) - {case["family"] for case in cases} == set(), "model families without"
    assert set(golden.KINDS) - {case["kind"] for case in cases} == set(), "kinds of result without"
    # every swing preset has a swing of its own, not only a mention in a robot or modes case
    swung = {case["preset"] for case in cases if case["kind"] == "swing"}
    assert set(preset_names()) - swung == set()


def test_every_golden_quantity_has_a_stated_tolerance_and_is_finite(recorded):
    used = set()
    for name, case in recorded["cases"].items():
        assert case["values"], f"{name}: no values"
        for quantity, value in case["values"].items():
            used.add(golden.quantity_type(case["kind"], quantity))
            assert isinstance(value, float) and math.isfinite(value), f"{name} {quantity} = {value!r}"
    assert used == set(golden.TOLERANCES), "a tolerance type no quantity uses"
    # the residuals are invariants checked elsewhere, not golden values
    quantities = {q for case in recorded["cases"].values() for q in case["values"]}
    assert not {q for q in quantities if "residual" in q}


def test_the_file_is_sorted_and_holds_every_float_in_full():
    text = GOLDEN_PATH.read_text()
    document = json.loads(text)
    assert json.dumps(document, sort_keys=True, indent=1, allow_nan=False) + "\n" == text
    assert document["command"] == "python -m golfswing.reproduction.golden --write"


def test_a_failure_names_every_moved_number_missing_and_new(recorded, now):
    tampered = copy.deepcopy(recorded)
    speed = tampered["cases"]["rigid/NW/maximum"]["values"]
    speed["head_speed_m_s"] *= 1 + 1e-6
    tip = tampered["cases"]["flexible/driver/NW"]["values"]
    tip["tip_deflection_m"] *= 1 - 1e-5
    tampered["cases"]["robot/H3/4ms"]["values"]["tracking_beta_rad_max"] += 1e-6
    del tampered["cases"]["modes/driver"]["values"]["mode_2_frequency_hz"]
    tampered["cases"]["sweep/AW/T15/maximum"]["values"]["gone_m"] = 1.0
    del tampered["cases"]["rigid/PW/vertical"]
    moved = {(m.case, m.quantity): m for m in golden.compare(tampered, now)}
    assert set(moved) == {
        ("rigid/NW/maximum", "head_speed_m_s"),
        ("flexible/driver/NW", "tip_deflection_m"),
        ("robot/H3/4ms", "tracking_beta_rad_max"),
        ("modes/driver", "mode_2_frequency_hz"),
        ("sweep/AW/T15/maximum", "gone_m"),
        ("rigid/PW/vertical", golden.WHOLE_CASE),
    }
    change = moved[("rigid/NW/maximum", "head_speed_m_s")]
    assert change.relative_change == pytest.approx(-1e-6 / (1 + 1e-6), rel=1e-3)
    text = golden.report_moved(list(moved.values()))
    assert text.startswith("6 golden value(s) moved:")
    line = next(x for x in text.splitlines() if "head_speed_m_s" in x)
    assert "rigid/NW/maximum" in line and repr(speed["head_speed_m_s"]) in line
    assert repr(now["rigid/NW/maximum"].values["head_speed_m_s"]) in line and "-1.000e-06" in line
    assert "mode_2_frequency_hz: new" in text and "gone_m: missing now" in text


def test_tolerances_hold_against_tighter_numerics_and_a_nudged_robot(recorded):
    """The golden numbers are converged within their tolerances: recomputed with 100x tighter
    integrator tolerances, and with the robot's start 1e-11 deg off, none moves."""
    tight = golden.compute(golden.Settings().tightened(100.0))
    moved = golden.compare(recorded, tight)
    assert not moved, golden.report_moved(moved)
    robot_only = golden.compute(golden.Settings(robot_start_offset_deg=1e-11), groups=(golden.robot_cases,))
    moved = [m for m in golden.compare(recorded, robot_only) if m.quantity != golden.WHOLE_CASE]
    assert not moved, golden.report_moved(moved)
    # the nudge is seen (the robot's arm angle moves with it), so the probe probes something
    key = "robot_impact_arm_angle_deg"
    assert robot_only["robot/H1/1ms"].values[key] != recorded["cases"]["robot/H1/1ms"]["values"][key]


def test_tolerance_arithmetic():
    t = golden.Tolerance(1e-8, 1e-12, "")
    assert t.allows(1.0, 1.0 + 0.9e-8) and not t.allows(1.0, 1.0 + 1.1e-8)
    assert t.allows(0.0, 0.9e-12) and not t.allows(0.0, 1.1e-12)
    assert golden.Tolerance(0.0, 0.0, "").allows(3.0, 3.0) and not golden.Tolerance(0.0, 0.0, "").allows(3.0, 3.0001)
    with pytest.raises(KeyError, match="no tolerance type"):
        golden.quantity_type("swing", "something_new")


def test_a_partial_write_replaces_only_the_named_cases_and_keeps_the_rest_bit_for_bit(recorded, tmp_path):
    def case(name: str, shift: float) -> golden.Case:
        entry = copy.deepcopy(recorded["cases"][name])
        entry["values"] = {q: v + shift for q, v in entry["values"].items()}
        return golden.Case(name, **entry)

    # "today's" numbers: every case a little off the recorded ones, as after a change of numerics
    now = {name: case(name, 1e-15) for name in recorded["cases"]}
    now["flexible/subject-a/new"] = case("flexible/subject-a/ch3-neutral", 1.0)
    merged = golden.merge(recorded, now, ("flexible/subject-",))
    assert set(merged) == set(recorded["cases"]) | {"flexible/subject-a/new"}
    for name, entry in recorded["cases"].items():
        expected = now[name].values if name.startswith("flexible/subject-") else entry["values"]
        assert merged[name].values == expected, name
    path = golden.write(tmp_path / "golden.json", merged)
    assert golden.load(path)["cases"]["rigid/NW/maximum"] == recorded["cases"]["rigid/NW/maximum"]
    with pytest.raises(ParameterError, match=r"^prefix 'nope': no golden case starts with it$"):
        golden.merge(recorded, now, ("nope",))


@pytest.mark.slow
def test_the_command_checks_writes_and_reports(tmp_path, recorded, capsys):
    tampered = copy.deepcopy(recorded)
    tampered["cases"]["rigid/NW/maximum"]["values"]["ball_position_m"] += 1e-6
    tampered["cases"]["normalized/ch4-golfer/maximum"]["values"]["efficiency"] *= 1.001
    path = tmp_path / "golden.json"
    path.write_text(json.dumps(tampered))
    command = [sys.executable, "-m", "golfswing.reproduction.golden"]
    done = subprocess.run([*command, "--check", str(path)], capture_output=True, text=True, timeout=600)
    assert done.returncode == 1, done.stderr
    assert done.stdout.splitlines()[0] == "2 golden value(s) moved:"
    assert "rigid/NW/maximum: ball_position_m" in done.stdout
    assert "normalized/ch4-golfer/maximum: efficiency" in done.stdout and "relative change -9.990e-04" in done.stdout
    written = tmp_path / "sub" / "written.json"
    assert golden.main(["--write", str(written)]) == 0
    assert golden.main(["--check", str(written)]) == 0
    n_values = sum(len(case["values"]) for case in recorded["cases"].values())
    last = capsys.readouterr().out.splitlines()[-1]
    assert last.startswith(f"all {n_values} golden values of {len(recorded['cases'])} cases within tolerance")
    assert set(golden.load(written)["cases"]) == set(recorded["cases"])
    assert golden.main(["--check", str(tmp_path / "none.json")]) == 2
    error = capsys.readouterr().err
    assert error.startswith("error: golden file ")
    assert error.rstrip().endswith("not found (write it with python -m golfswing.reproduction.golden --write)")


def test_every_preset_with_a_face_table_has_a_golden_shot():
    import tomllib

    from golfswing.params.presets import preset_path

    faced = {name for name in preset_names() if "face" in tomllib.loads(preset_path(name).read_text())}
    assert faced, "no preset has a [face] table: the check would be empty"
    assert faced - set(golden.SHOT_PRESETS) == set()
