"""The declarative parameter sections (params/schema.py) on a small section with one field of every kind:
loading, the checks at their boundaries, the exact messages naming file, section and key, and writing back
(mutation testing, docs/testing.md, found these unchecked). Pure Python, no swing is simulated."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import pytest

from golfswing.errors import ParameterError
from golfswing.params.schema import (
    choice,
    flag,
    integer,
    numbers,
    quantity,
    section_docs,
    section_from_mapping,
    section_keys,
    section_to_mapping,
    text,
    torque_spec,
    validate_section,
)


def _declare_probe() -> type:
    """The section, declared when a test runs (the declarations are what is tested)."""

    @dataclass(frozen=True)
    class Probe:
        """One field of every kind the schema declares."""

        length_m: float = quantity("a length", plausible=(0.1, 2.0), note="probe")
        offset_m: float = quantity("an offset", bound="nonnegative", default=0.0)
        angle_deg: float = quantity("an angle", bound="any", default=-5.0, plausible=(-90.0, 90.0))
        locked: bool = flag("a flag", default=True)
        label: str = text("a label", default="probe")
        torque: str = torque_spec("a torque", default="110")
        criterion: str = choice("a criterion", ("maximum", "vertical"), default="maximum")
        modes: int = integer("a count", minimum=2, default=3)
        times_s: tuple[float, ...] = numbers("some times", default=(0.1,), plausible=(0.0, 1.0))
        ratios: tuple[float, ...] = numbers("some ratios", bound="positive", default=())

        def __post_init__(self) -> None:
            validate_section(self, "probe")
            if self.offset_m > self.length_m:
                raise ParameterError(f"[probe] offset_m: must not exceed length_m = {self.length_m!r} m")

    return Probe


Probe: type = _declare_probe()


@pytest.fixture(autouse=True)
def _declared_in_each_test():
    """Each test declares the section afresh, so that the declaring functions run inside it."""
    global Probe
    Probe = _declare_probe()


def _refusal(data: object, source: str | None = "p.toml", section: str = "probe") -> str:
    with pytest.raises(ParameterError) as caught:
        section_from_mapping(Probe, data, section=section, source=source)
    return str(caught.value)


def test_a_section_loads_checks_and_writes_back():
    probe = section_from_mapping(
        Probe,
        {"length_m": 1, "torque": 95, "times_s": [0, 0.5], "modes": 2, "ratios": (2,), "angle_deg": 90},
        section="probe",
        source="p.toml",
    )
    assert probe.length_m == 1.0 and type(probe.length_m) is float  # an int becomes a float
    assert probe.torque == "95"  # a number of N m is stored as its spec
    assert probe.times_s == (0.0, 0.5) and probe.ratios == (2.0,)
    assert (probe.offset_m, probe.angle_deg, probe.locked, probe.label, probe.modes) == (0.0, 90.0, True, "probe", 2)
    assert section_to_mapping(probe) == {
        "length_m": 1.0,
        "offset_m": 0.0,
        "angle_deg": 90.0,
        "locked": True,
        "label": "probe",
        "torque": "95",
        "criterion": "maximum",
        "modes": 2,
        "times_s": [0.0, 0.5],
        "ratios": [2.0],
    }
    assert section_from_mapping(Probe, section_to_mapping(probe), section="probe") == probe
    assert section_keys(Probe)[:3] == ["length_m", "offset_m", "angle_deg"] and len(section_keys(Probe)) == 10
    assert section_docs(Probe)["length_m"] == "a length" and section_docs(Probe)["ratios"] == "some ratios"
    # a float torque keeps its repr, a spec string stays as written
    assert Probe(length_m=1.0, torque=95.5).torque == "95.5"
    assert Probe(length_m=1.0, torque="ramp:110:0.11").torque == "ramp:110:0.11"
    # the plausible range is inclusive at both ends
    assert Probe(length_m=0.1).length_m == 0.1 and Probe(length_m=2.0, angle_deg=-90.0).angle_deg == -90.0


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ([1.0], "p.toml: [probe]: expected a table of values, got [1.0]"),
        (
            {"length_m": 1.0, "width": 2},
            "p.toml: [probe] width: unknown key (expected one of: length_m, offset_m, "
            "angle_deg, locked, label, torque, criterion, modes, times_s, ratios)",
        ),
        ({}, "p.toml: [probe] length_m: missing key (a length)"),
        ({"length_m": "1"}, "p.toml: [probe] length_m: expected a number, got '1'"),
        ({"length_m": True}, "p.toml: [probe] length_m: expected a number, got True"),
        ({"length_m": float("inf")}, "p.toml: [probe] length_m: must be finite, got inf"),
        ({"length_m": 0.0}, "p.toml: [probe] length_m: must be positive, got 0.0"),
        ({"length_m": 1.0, "offset_m": -1e-9}, "p.toml: [probe] offset_m: must not be negative, got -1e-09"),
        (
            {"length_m": 3.0},
            "p.toml: [probe] length_m: 3 m is outside the plausible range 0.1..2 m (check the value and its unit)",
        ),
        (
            {"length_m": 1.0, "angle_deg": -91},
            "p.toml: [probe] angle_deg: -91 deg is outside the plausible range "
            "-90..90 deg (check the value and its unit)",
        ),
        ({"length_m": 1.0, "locked": 1}, "p.toml: [probe] locked: expected true or false, got 1"),
        ({"length_m": 1.0, "label": 3}, "p.toml: [probe] label: expected a string, got 3"),
        (
            {"length_m": 1.0, "criterion": "Vertical"},
            "p.toml: [probe] criterion: expected one of maximum, vertical, got 'Vertical'",
        ),
        ({"length_m": 1.0, "criterion": 1}, "p.toml: [probe] criterion: expected one of maximum, vertical, got 1"),
        ({"length_m": 1.0, "modes": 1}, "p.toml: [probe] modes: expected a whole number of at least 2, got 1"),
        ({"length_m": 1.0, "modes": 2.0}, "p.toml: [probe] modes: expected a whole number of at least 2, got 2.0"),
        ({"length_m": 1.0, "modes": True}, "p.toml: [probe] modes: expected a whole number of at least 2, got True"),
        ({"length_m": 1.0, "times_s": 0.1}, "p.toml: [probe] times_s: expected a list of numbers, got 0.1"),
        ({"length_m": 1.0, "times_s": [0.1, -0.1]}, "p.toml: [probe] times_s[1]: must not be negative, got -0.1"),
        (
            {"length_m": 1.0, "times_s": [0.1, 2]},
            "p.toml: [probe] times_s[1]: 2 s is outside the plausible range 0..1 s (check the value and its unit)",
        ),
        ({"length_m": 1.0, "ratios": [0]}, "p.toml: [probe] ratios[0]: must be positive, got 0.0"),
        (
            {"length_m": 1.0, "torque": True},
            "p.toml: [probe] torque: expected a torque spec (a number of N m or a "
            "string such as 'ramp:110:0.11'), got True",
        ),
        (
            {"length_m": 1.0, "torque": [1]},
            "p.toml: [probe] torque: expected a torque spec (a number of N m or a "
            "string such as 'ramp:110:0.11'), got [1]",
        ),
        (
            {"length_m": 1.0, "torque": "ramp:1"},
            "p.toml: [probe] torque: shoulder torque 'ramp:1': expected ramp:PEAK_Nm:RISE_s",
        ),
        # a refusal of __post_init__ names its section already: the file goes in front, the section once
        ({"length_m": 1.0, "offset_m": 1.5}, "p.toml: [probe] offset_m: must not exceed length_m = 1.0 m"),
    ],
)
def test_refusals_name_file_section_and_key(data, message):
    assert _refusal(data) == message


def test_where_without_file_or_section():
    assert _refusal({}, source=None) == "[probe] length_m: missing key (a length)"
    assert _refusal({}, source=None, section="") == "length_m: missing key (a length)"
    assert _refusal([], source="p.toml", section="") == "p.toml: expected a table of values, got []"
    assert _refusal({"length_m": 1.0, "offset_m": 1.5}, source=None) == (
        "[probe] offset_m: must not exceed length_m = 1.0 m"
    )
    # a section name that merely starts the same is not stripped
    assert _refusal({"length_m": 1.0, "offset_m": 1.5}, section="pro") == (
        "p.toml: [pro] [probe] offset_m: must not exceed length_m = 1.0 m"
    )
    with pytest.raises(ParameterError) as caught:
        Probe(length_m=-1.0)
    assert str(caught.value) == "[probe] length_m: must be positive, got -1.0"


def test_declarations_carry_their_metadata():
    fields = {f.name: f for f in dataclasses.fields(Probe)}
    assert fields["length_m"].default is dataclasses.MISSING and fields["offset_m"].default == 0.0
    assert fields["length_m"].metadata["plausible"].note == "probe"
    assert (fields["length_m"].metadata["plausible"].low, fields["length_m"].metadata["plausible"].high) == (0.1, 2.0)
    assert fields["offset_m"].metadata["plausible"] is None
    assert fields["modes"].metadata == {"doc": "a count", "bound": "integer", "minimum": 2}
    assert fields["times_s"].metadata["bound"] == "list:nonnegative" and fields["ratios"].metadata["bound"] == (
        "list:positive"
    )
    assert {name: fields[name].metadata["bound"] for name in ("locked", "label", "torque", "criterion")} == {
        "locked": "bool",
        "label": "text",
        "torque": "torque",
        "criterion": "choice",
    }
    assert fields["criterion"].metadata["choices"] == ("maximum", "vertical")

    @dataclass(frozen=True)
    class Count:
        n: int = integer("n")

        def __post_init__(self) -> None:
            validate_section(self, "count")

    assert dataclasses.fields(Count)[0].default is dataclasses.MISSING
    assert Count(1).n == 1  # the default minimum is 1
    with pytest.raises(ParameterError, match=r"^\[count\] n: expected a whole number of at least 1, got 0$"):
        Count(0)


def test_notes_default_to_empty_and_a_section_checked_without_a_name():
    fields = {f.name: f for f in dataclasses.fields(Probe)}
    assert fields["angle_deg"].metadata["plausible"].note == "" and fields["times_s"].metadata["plausible"].note == ""
    assert numbers("n", plausible=(0.0, 1.0), note="a source").metadata["plausible"].note == "a source"

    @dataclass(frozen=True)
    class Bare:
        length_m: float = quantity("a length", plausible=(0.1, 2.0))

        def __post_init__(self) -> None:
            validate_section(self)

    with pytest.raises(ParameterError) as caught:
        Bare(-1.0)
    assert str(caught.value) == "length_m: must be positive, got -1.0"
    # a file name without a section: the colon after it is the message's
    assert _refusal([], source="X", section="") == "X: expected a table of values, got []"
