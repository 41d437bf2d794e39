"""Torque profiles (actuation/profiles.py) from Python: values at and between the corners, the corners the
integrator restarts at, the JSON blocks and every refusal's exact message (mutation testing, docs/testing.md,
found these unchecked). Pure Python, no swing is simulated."""

from __future__ import annotations

import math

import numpy as np
import pytest

from golfswing.actuation.profiles import (
    Constant,
    FunctionProfile,
    PiecewiseLinear,
    Ramp,
    TableEnded,
    Trapezoid,
    as_torque_profile,
    parse_torque_csv,
    parse_torque_spec,
    read_torque_csv,
)
from golfswing.errors import ActuationError, ParameterError


def _message(call, *args, error=ActuationError, **kwargs) -> str:
    with pytest.raises(error) as caught:
        call(*args, **kwargs)
    return str(caught.value)


def test_constant_and_ramp_values_corners_and_blocks():
    constant = Constant(95.0)
    assert constant(-1.0) == constant(0.3) == 95.0
    assert constant.breakpoints == ()
    assert constant.describe() == {"kind": "constant", "torque_Nm": 95.0}

    ramp = Ramp(110.0, 0.2)
    # zero before the start, linear on the rise, the peak at and after its end
    assert [ramp(t) for t in (-0.1, 0.0, 0.05, 0.2, 0.5)] == pytest.approx([0.0, 0.0, 27.5, 110.0, 110.0], abs=1e-12)
    assert ramp.breakpoints == (0.2,)
    assert ramp.describe() == {"kind": "ramp", "peak_Nm": 110.0, "rise_s": 0.2}
    assert _message(Ramp, 110.0, 0.0) == "ramp rise time: must be positive, got 0.0 s"


def test_trapezoid_values_corners_and_refusals():
    trapezoid = Trapezoid(10.0, 0.1, 0.2, 0.5)
    times = (-0.1, 0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
    expected = (0.0, 0.0, 5.0, 10.0, 10.0, 10.0, 5.0, 0.0, 0.0)
    assert [trapezoid(t) for t in times] == pytest.approx(expected, abs=1e-12)
    assert trapezoid.breakpoints == pytest.approx((0.1, 0.3, 0.5), abs=1e-15)
    # at the corners of its top the torque is the peak exactly, not the ramps' rounding of it (110 * 0.148 /
    # 0.148 is not 110 in binary): the integrator restarts at the corners and evaluates them first
    corners = Trapezoid(110.0, 0.148, 0.05, 0.346)
    assert corners(0.148) == 110.0 and corners(0.148 + 0.05) == 110.0
    assert Trapezoid(10.0, 0.1, 0.0, 0.5).breakpoints == (0.1, 0.5)  # no hold: one corner, listed once
    assert trapezoid.describe() == {"kind": "trapezoid", "peak_Nm": 10.0, "rise_s": 0.1, "hold_s": 0.2, "end_s": 0.5}
    # a negative peak falls the same way
    assert Trapezoid(-4.0, 0.1, 0.0, 0.3)(0.2) == pytest.approx(-2.0, abs=1e-12)

    assert _message(Trapezoid, 10.0, 0.0, 0.1, 0.5) == "trapezoid rise time: must be positive, got 0.0 s"
    # a negative hold is refused by the field's range before the hold check (which is unreachable)
    assert _message(Trapezoid, 10.0, 0.1, -0.1, 0.5) == (
        "Trapezoid hold_s: -0.1 s is outside the plausible range 0..60 s (check the value and its unit)"
    )
    # the end must lie strictly after rise + hold
    assert _message(Trapezoid, 10.0, 0.25, 0.25, 0.5) == (
        "trapezoid end time: must exceed rise + hold = 0.5 s, got 0.5 s"
    )


def test_table_interpolates_refuses_outside_and_holds_when_told():
    table = PiecewiseLinear([0.0, 0.1, 0.3], np.array([0.0, 50.0, 10.0]), source="swing.csv:torque_Nm")
    assert table.times_s == (0.0, 0.1, 0.3) and table.torques_Nm == (0.0, 50.0, 10.0)
    assert all(type(v) is float for v in table.times_s + table.torques_Nm)
    assert [table(t) for t in (0.0, 0.05, 0.1, 0.2, 0.3)] == pytest.approx([0.0, 25.0, 50.0, 30.0, 10.0], abs=1e-12)
    assert table.breakpoints == (0.0, 0.1, 0.3)
    assert table.describe() == {
        "kind": "table",
        "source": "swing.csv:torque_Nm",
        "rows": 3,
        "time_span_s": [0.0, 0.3],
        "hold": False,
    }
    after = _message(table, 0.35, error=TableEnded)
    assert after == (
        "swing.csv:torque_Nm: the torque table ends at 0.3 s but the swing needs t = 0.35 s before impact; "
        "extend the table, or hold its end values (hold=True)"
    )
    before = _message(table, -0.01, error=TableEnded)
    assert before.startswith("swing.csv:torque_Nm: the torque table starts at 0 s but the swing needs t = -0.01 s")

    held = PiecewiseLinear((0.0, 0.1, 0.3), (0.0, 50.0, 10.0), hold=True)
    assert (held(-1.0), held(5.0)) == (0.0, 10.0)
    assert held.describe()["hold"] is True and held.describe()["source"] == "table"


def test_table_refusals_name_the_table():
    assert _message(PiecewiseLinear, (0.0, 0.1), (1.0,), source="t") == "t: needs at least two (time, torque) rows"
    assert _message(PiecewiseLinear, (0.0,), (1.0,), source="t") == "t: needs at least two (time, torque) rows"
    assert _message(PiecewiseLinear, (0.0, 0.1, 0.1), (1.0, 2.0, 3.0), source="t") == "t: times must increase strictly"
    # the rows' range checks raise the ParameterError of golfswing.validation (ActuationError's base)
    assert _message(PiecewiseLinear, (0.0, 0.1), (1.0, 2000.0), source="t", error=ParameterError) == (
        "t: torque: 2000 N m is outside the plausible range -1000..1000 N m (check the value and its unit)"
    )
    assert _message(PiecewiseLinear, (0.0, 61.0), (1.0, 2.0), source="t", error=ParameterError) == (
        "t: time_s: 61 s is outside the plausible range -60..60 s (check the value and its unit)"
    )
    # a ragged list is not a table: refused by name, not by numpy
    assert _message(PiecewiseLinear, [[0.0, 0.1], [0.2]], [0.0, 1.0, 2.0]) == (
        "PiecewiseLinear times_s: expected a list of numbers, got [[0.0, 0.1], [0.2]]"
    )
    # the bounds themselves are plausible
    PiecewiseLinear((-60.0, 60.0), (-1000.0, 1000.0))


def test_function_profile_checks_its_breakpoints_and_values():
    profile = FunctionProfile(lambda t: 3 * t, breakpoints=[0.1, np.float64(0.2)], name="line")
    assert profile.breakpoints == (0.1, 0.2) and all(type(b) is float for b in profile.breakpoints)
    assert FunctionProfile(lambda t: 1.0, breakpoints=np.array([[0.1], [0.2]])).breakpoints == (0.1, 0.2)
    value = profile(0.5)
    assert value == 1.5 and type(value) is float
    assert FunctionProfile(lambda t: np.float32(2.5))(0.0) == 2.5
    assert profile.describe() == {"kind": "function", "name": "line"}
    assert FunctionProfile(lambda t: 1.0).describe() == {"kind": "function", "name": "function"}

    refusal = "torque function 'f': breakpoints must be finite times in s"
    for bad in ((math.nan,), (math.inf,), ("0.1",), 0.1, [[0.1], 0.2]):
        assert _message(FunctionProfile, lambda t: 1.0, breakpoints=bad, name="f") == refusal
    assert _message(FunctionProfile, lambda t: 1.0, breakpoints=(61.0,), name="f", error=ParameterError) == (
        "FunctionProfile f breakpoints: 61 s is outside the plausible range 0..60 s (check the value and its unit)"
    )
    for returned in (None, "x", math.nan, math.inf):
        bad_value = FunctionProfile(lambda t, r=returned: r, name="f")
        assert _message(bad_value, 0.25) == f"torque function 'f': returned {returned!r} at t = 0.25 s, not finite N m"


def test_specs_and_their_messages():
    assert parse_torque_spec(" Ramp : 110 : 0.11 ") == Ramp(110.0, 0.11)
    assert parse_torque_spec("trapezoid:10:0.1:0.2:0.5") == Trapezoid(10.0, 0.1, 0.2, 0.5)
    assert parse_torque_spec("-20") == Constant(-20.0)
    table = parse_torque_spec("table:0=0, 0.1=50,0.3=10")
    assert (table.times_s, table.torques_Nm, table.hold) == ((0.0, 0.1, 0.3), (0.0, 50.0, 10.0), True)
    assert table.source == "shoulder torque 'table:0=0, 0.1=50,0.3=10'"

    expected = {
        "table:": "shoulder torque 'table:': expected table:TIME_s=TORQUE_Nm,TIME_s=TORQUE_Nm,...",
        "table:0=1:2": "shoulder torque 'table:0=1:2': expected table:TIME_s=TORQUE_Nm,TIME_s=TORQUE_Nm,...",
        "table:0=1, 0.5": "shoulder torque 'table:0=1, 0.5': knot '0.5' is not TIME_s=TORQUE_Nm",
        "table:0=1,x=2": "shoulder torque 'table:0=1,x=2': knot time 'x' is not a number",
        "table:0=1,1=y": "shoulder torque 'table:0=1,1=y': knot torque 'y' is not a number",
        "table:0=1,1=inf": "shoulder torque 'table:0=1,1=inf': knot torque must be finite",
        "table:0=1=2,1=1": "shoulder torque 'table:0=1=2,1=1': knot torque '1=2' is not a number",
        "ramp:110": "shoulder torque 'ramp:110': expected ramp:PEAK_Nm:RISE_s",
        "ramp:abc:0.1": "shoulder torque 'ramp:abc:0.1': peak 'abc' is not a number",
        "ramp:110:nan": "shoulder torque 'ramp:110:nan': rise time must be finite",
        "trapezoid:1:2": "shoulder torque 'trapezoid:1:2': expected trapezoid:PEAK_Nm:RISE_s:HOLD_s:END_s",
        "trapezoid:1:0.1:0.1:z": "shoulder torque 'trapezoid:1:0.1:0.1:z': end 'z' is not a number",
        "trapezoid:1:0.1:q:1": "shoulder torque 'trapezoid:1:0.1:q:1': hold 'q' is not a number",
        "trapezoid:1:q:0.1:1": "shoulder torque 'trapezoid:1:q:0.1:1': rise 'q' is not a number",
        "trapezoid:q:0.1:0.1:1": "shoulder torque 'trapezoid:q:0.1:0.1:1': peak 'q' is not a number",
        "110:5": "shoulder torque '110:5': expected a number, ramp:... or trapezoid:...",
        "fast": "shoulder torque 'fast': constant torque 'fast' is not a number",
        # a refusal of the profile itself gains the spec in front
        "ramp:110:0": "shoulder torque 'ramp:110:0': ramp rise time: must be positive, got 0.0 s",
    }
    for spec, message in expected.items():
        assert _message(parse_torque_spec, spec) == message, spec


def test_csv_tables(tmp_path):
    text = "\ufefftime_s, shoulder_Nm ,wrist_Nm\n0,0,1\n\n , \n0.1,50,2\n0.3,10,3\n"
    path = tmp_path / "swing.csv"
    path.write_text(text, encoding="utf-8")
    shoulder, wrist = read_torque_csv(path, ("time_s", "shoulder_Nm", "wrist_Nm"), hold=True)
    assert shoulder.times_s == wrist.times_s == (0.0, 0.1, 0.3)
    assert (shoulder.torques_Nm, wrist.torques_Nm) == ((0.0, 50.0, 10.0), (1.0, 2.0, 3.0))
    assert (shoulder.source, wrist.source) == ("swing.csv:shoulder_Nm", "swing.csv:wrist_Nm")
    assert shoulder.hold and wrist.hold
    (default,) = read_torque_csv(str(path), ("time_s", "wrist_Nm"))
    assert default.hold is False and default.torques_Nm == (1.0, 2.0, 3.0)
    (plain,) = parse_torque_csv("time_s,torque_Nm\n0,1\n1,2\n", "dir/up.csv")
    assert plain.source == "up.csv:torque_Nm" and plain(0.5) == 1.5 and plain.hold is False
    # text with the byte-order mark (an upload's) reads as without it
    (marked,) = parse_torque_csv("\ufefftime_s,torque_Nm\n0,1\n1,2\n", "up.csv", hold=True)
    assert marked.torques_Nm == (1.0, 2.0) and marked.hold is True

    assert _message(read_torque_csv, 3) == "torque table: expected a path, got 3"
    assert _message(read_torque_csv, tmp_path / "none.csv") == (
        f"{tmp_path / 'none.csv'}: cannot read torque table (No such file or directory)"
    )
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"\xff\xfe\x00time")
    assert _message(read_torque_csv, binary) == f"{binary}: not a UTF-8 text file (expected a CSV torque table)"

    def refusal(csv_text: str, columns=("time_s", "torque_Nm")) -> str:
        return _message(parse_torque_csv, csv_text, "t.csv", columns)

    assert refusal("") == "t.csv: empty torque table"
    assert refusal("time_s,torque\n0,1\n") == "t.csv: missing column 'torque_Nm' (header: time_s, torque)"
    assert refusal("time_s,torque_Nm,torque_Nm\n0,1,1\n1,2,2\n") == (
        "t.csv: column 'torque_Nm' appears more than once in the header"
    )
    assert refusal("time_s,torque_Nm\n0,1\n1,x\n") == "t.csv: line 3: expected numbers in time_s, torque_Nm"
    assert refusal("time_s,torque_Nm\n0,1\n1\n") == "t.csv: line 3: expected numbers in time_s, torque_Nm"
    assert refusal("time_s,torque_Nm\n0,1\n") == "t.csv: needs at least two rows of data"
    assert refusal("time_s,torque_Nm\n0,1\n1,inf\n") == "t.csv: times and torques must be finite numbers"
    assert refusal('time_s,torque_Nm\n"0,1\n', ("time_s",)).startswith("t.csv:")
    assert refusal("time_s,torque_Nm\n0," + "1" * 200_000 + "\n") == (
        "t.csv: not a readable CSV file (field larger than field limit (131072))"
    )


def test_as_torque_profile_accepts_profiles_specs_and_numbers_only():
    assert as_torque_profile("ramp:110:0.11") == Ramp(110.0, 0.11)
    assert as_torque_profile(np.float64(80.0)) == Constant(80.0)
    assert as_torque_profile(7) == Constant(7.0) and type(as_torque_profile(7).torque_Nm) is float
    ramp = Ramp(1.0, 0.1)
    assert as_torque_profile(ramp) is ramp
    assert _message(as_torque_profile, math.inf, "wrist torque") == "wrist torque: must be finite, got inf"
    assert _message(as_torque_profile, math.nan) == "shoulder torque: must be finite, got nan"
    assert _message(as_torque_profile, Ramp).startswith("shoulder torque: <class ")  # the class, not a profile
    assert _message(as_torque_profile, abs) == (
        "shoulder torque: <built-in function abs> is a plain function; wrap it as "
        "FunctionProfile(function, breakpoints=(...)) so the integrator knows where it is not smooth"
    )
    assert _message(as_torque_profile, True, "arm") == (
        "arm: expected a torque profile (Constant, Ramp, Trapezoid, PiecewiseLinear, FunctionProfile), "
        "a spec such as '110' or 'ramp:110:0.11', or a number of N m, got True"
    )
