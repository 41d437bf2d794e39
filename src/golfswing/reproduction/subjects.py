"""Chapter 3's golfers, subjects A and B, identified from the few numbers the text prints about them.

The dissertation drives its flexible model with each subject's *simplified*
shoulder and wrist torques (Figure 3-5), which it draws but does not print.
What the text does print about each subject (section 3.4, 3.5) is enough to
pin down a small torque model, and the rest is then a prediction:

* **fitted** (``role = "fitted"`` rows of ``data/ch3.toml``): only the
  subject's own, negative-torque swing: its length (325 ms for A, 435 ms for
  B, to impact), its head speed (implied by the printed positive-torque speed
  and gain: 40.40 / 1.137 and 32.18 / 1.120 m/s) and, for A, the +1.06 J of
  strain energy it absorbs (B's negative action prints no number);
* **predicted** (``role = "predicted"``): everything else, the strain energy
  the neutral action releases (-0.40 / -0.45 J) included, run by
  :mod:`golfswing.reproduction.ch3` from the shipped presets.

The torque model (docs/subjects.md):

* shoulder: piecewise linear, ``T0`` at the start of the downswing rising to
  ``P`` at ``RISE_SHARE * end``, held to ``(RISE_SHARE + HOLD_SHARE) * end``,
  falling to 0 at ``end`` (the proportions of Chapter 5's trapezoid, which the
  dissertation uses for its emulated golfers); the shaft starts bent as that
  initial load holds it (``preload_shaft``).  ``T0`` is not fitted: no fitted
  number pins it (the neutral release did, and it is a prediction), so it is
  the ``driver`` preset's 75 N m, and both subjects start from that preset's
  state, the shaft bent 0.50 J, as they take its arm, club and start angles;
* wrist: held until the natural release, free, then from alpha = 210 deg the
  subject's negative torque rises linearly to ``-N`` over the rise time of the
  positive action (0 -> 8 N m at 93.7 N m/s, 85 ms): the mirror image of the
  positive action with the subject's own size.  ``N`` is fitted for A (its
  +1.06 J); B's is not printed, so B takes the project's default mirror image,
  ``N = 8 N m`` (REFERENCE.md).

A fits ``P, e, N`` to three numbers, B ``P, e`` to two: both exactly determined.
Arm, club, plane and start angles are the ``driver`` preset's (docs/flexible-model.md).

``python -m golfswing.reproduction.subjects --write`` runs the fits and writes
the presets ``subject-a``, ``subject-b`` and the fit record
``data/ch3-subjects.toml`` (parameters, standard errors, correlations,
elasticities, targets); ``--check`` refits and compares with what is shipped.
"""

from __future__ import annotations

import argparse
import sys
import time
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from golfswing.actuation.wrist import ActiveWrist, WristTorque
from golfswing.analysis.identification import FreeParameter, Identification, Target, identify
from golfswing.api import simulate
from golfswing.errors import GolfswingError, ParameterError
from golfswing.io import atomic_write_text
from golfswing.params.flexible import FlexibleParams
from golfswing.params.presets import load_preset, preset_path
from golfswing.reproduction.ch3 import ONSET_DEG, PEAK_NM, SLOPE_NM_S, wrist_action
from golfswing.reproduction.dissertation import ChapterData, load_chapter_data
from golfswing.simulation.integrate import IntegrationFailed
from golfswing.simulation.result import SwingResult

BASE_PRESET = "driver"
#: Chapter 5's trapezoid (0.148 s rise, 0.05 s hold, ends at 0.346 s) as shares of its length
RISE_SHARE = 0.148 / 0.346
HOLD_SHARE = 0.05 / 0.346
#: the negative action rises over the positive action's rise time (8 N m at 93.7 N m/s)
NEGATIVE_RISE_S = PEAK_NM / SLOPE_NM_S
#: B's negative torque is not identified by any printed number: REFERENCE.md's mirror image
DEFAULT_NEGATIVE_PEAK_NM = PEAK_NM
#: T0 of both subjects, not identified by a fitted number: the base preset's constant shoulder torque, so the
#: subjects start from its state (the shaft preloaded to 0.50 J) as they take its arm, club and start angles
INITIAL_SHOULDER_TORQUE_NM = 75.0
#: why a parameter is fixed rather than fitted (the presets' headers say it)
FIXED_BECAUSE = {
    "shoulder_initial_Nm": "the driver preset's; no fitted number pins it",
    "negative_wrist_peak_Nm": "REFERENCE.md's mirror image; no printed number sizes it",
}
RECORD = "ch3-subjects.toml"
FAILURES: tuple[type[Exception], ...] = (GolfswingError, IntegrationFailed)


@dataclass(frozen=True)
class SubjectTorques:
    """A subject's simplified torques: the shoulder's piecewise-linear profile and the negative wrist torque."""

    shoulder_initial_Nm: float  # T0, at t = 0
    shoulder_peak_Nm: float  # P
    shoulder_end_s: float  # the shoulder torque is 0 from here on
    negative_wrist_peak_Nm: float  # N > 0: the subject's wrist torque falls to -N from alpha = 210 deg

    @property
    def shoulder_knots(self) -> tuple[tuple[float, float], ...]:
        """(time s, torque N m) of the shoulder profile."""
        end, peak = self.shoulder_end_s, self.shoulder_peak_Nm
        return (
            (0.0, self.shoulder_initial_Nm),
            (RISE_SHARE * end, peak),
            ((RISE_SHARE + HOLD_SHARE) * end, peak),
            (end, 0.0),
        )

    def shoulder_spec(self) -> str:
        """The profile as a ``table:`` torque spec (what the preset's ``shoulder_torque`` holds)."""
        return "table:" + ",".join(f"{t:.10g}={tau:.10g}" for t, tau in self.shoulder_knots)

    def negative_action(self) -> ActiveWrist:
        """The subject's own wrist action: from alpha = 210 deg a linear fall to -N over NEGATIVE_RISE_S."""
        n = self.negative_wrist_peak_Nm
        return ActiveWrist(WristTorque(-n, n / NEGATIVE_RISE_S), onset_deg=ONSET_DEG)

    def action(self, name: str) -> ActiveWrist:
        """Chapter 3's ``negative`` (the subject's own), ``neutral`` or ``positive`` action."""
        return self.negative_action() if name == "negative" else wrist_action(name)

    def params(self, base: FlexibleParams) -> FlexibleParams:
        """``base`` driven by this shoulder torque, the shaft preloaded by its initial value."""
        return base.with_changes(
            setup={"shoulder_torque": self.shoulder_spec(), "preload_shaft": True, "mode_amplitudes_m": ()}
        )


#: the parameters a fit may move, with their bounds
PARAMETERS = {
    "shoulder_initial_Nm": FreeParameter("shoulder_initial_Nm", "N m", 0.0, 300.0),
    "shoulder_peak_Nm": FreeParameter("shoulder_peak_Nm", "N m", 5.0, 400.0),
    "shoulder_end_s": FreeParameter("shoulder_end_s", "s", 0.1, 0.8),
    "negative_wrist_peak_Nm": FreeParameter("negative_wrist_peak_Nm", "N m", 0.0, 150.0),
}


@dataclass(frozen=True)
class SubjectDesign:
    """What is fitted for one subject: free parameters, their start, fixed values and the targets' result keys."""

    name: str  # "A" or "B"
    preset: str
    handicap: int
    free: tuple[str, ...]
    start: tuple[float, ...]
    fixed: Mapping[str, float]
    targets: tuple[str, ...]  # result keys of data/ch3.toml's fitted rows

    @property
    def prefix(self) -> str:
        return f"subject_{self.name.lower()}_"

    def torques(self, x: Sequence[float]) -> SubjectTorques:
        values = {**self.fixed, **dict(zip(self.free, (float(v) for v in x)))}
        return SubjectTorques(**values)


def _targets(prefix: str, *extra: str) -> tuple[str, ...]:
    """The own (negative) swing's numbers: duration, head speed and any ``extra`` (A's absorbed strain energy)."""
    return (f"{prefix}downswing_ms", f"{prefix}head_speed_negative_m_s", *(f"{prefix}{key}" for key in extra))


SUBJECTS: dict[str, SubjectDesign] = {
    "A": SubjectDesign(
        "A",
        "subject-a",
        10,
        ("shoulder_peak_Nm", "shoulder_end_s", "negative_wrist_peak_Nm"),
        (150.0, 0.30, 40.0),
        {"shoulder_initial_Nm": INITIAL_SHOULDER_TORQUE_NM},
        _targets("subject_a_", "strain_energy_change_negative_J"),
    ),
    "B": SubjectDesign(
        "B",
        "subject-b",
        28,
        ("shoulder_peak_Nm", "shoulder_end_s"),
        (50.0, 0.45),
        {"shoulder_initial_Nm": INITIAL_SHOULDER_TORQUE_NM, "negative_wrist_peak_Nm": DEFAULT_NEGATIVE_PEAK_NM},
        _targets("subject_b_"),
    ),
}


# -- what the dissertation prints (read from data/ch3.toml) ---------------------------------------
def implied_negative_head_speeds(data: ChapterData | None = None) -> dict[str, float]:
    """v_h of each subject's negative swing implied by the printed positive speed and gain (m/s)."""
    data = data or load_chapter_data("ch3")
    out = {}
    for design in SUBJECTS.values():
        p = design.prefix
        positive = float(data.dissertation(f"{p}head_speed_positive_m_s"))
        gain = float(data.dissertation(f"{p}gain_positive_vs_negative_pct"))
        out[f"{p}head_speed_negative_implied_m_s"] = positive / (1.0 + gain / 100.0)
    return out


def targets(design: SubjectDesign) -> tuple[Target, ...]:
    """The subject's fitted numbers: the rows of data/ch3.toml with role = "fitted", their precision as sigma."""
    data = load_chapter_data("ch3")
    laws = implied_negative_head_speeds(data)
    out = []
    for key in design.targets:
        row = next((r for r in data.rows if r.result == key and r.role == "fitted"), None)
        if row is None or row.abs_tolerance is None:
            raise ParameterError(f"data/ch3.toml: no fitted row with an abs_tolerance compares {key!r}")
        out.append(Target(key, row.unit, row.value(laws), row.abs_tolerance))
    return tuple(out)


# -- the swings -----------------------------------------------------------------------------------
def subject_swings(
    params: FlexibleParams, torques: SubjectTorques, actions: Sequence[str] = ("negative", "neutral", "positive")
) -> dict[str, SwingResult]:
    """The subject's swings with Chapter 3's actions (maximum criterion)."""
    return {name: simulate(params, wrist=torques.action(name)) for name in actions}


def fitted_numbers(swings: Mapping[str, SwingResult], prefix: str) -> dict[str, float]:
    """The quantities the fit matches, under data/ch3.toml's result keys: all of the own (negative) swing."""
    negative = swings["negative"]
    return {
        f"{prefix}downswing_ms": 1000 * negative.impact.time_s,
        f"{prefix}head_speed_negative_m_s": negative.head_speed,
        f"{prefix}strain_energy_change_negative_J": negative.extras["shaft"]["strain_energy_change_J"],
    }


def _model(design: SubjectDesign, base: FlexibleParams):
    def model(x: NDArray[np.float64]) -> NDArray[np.float64]:
        torques = design.torques(x)
        numbers = fitted_numbers(subject_swings(torques.params(base), torques, ("negative",)), design.prefix)
        return np.array([numbers[key] for key in design.targets])

    return model


@dataclass(frozen=True)
class SubjectFit:
    """One subject's identification and the torques and preset it gives."""

    design: SubjectDesign
    identification: Identification
    torques: SubjectTorques
    params: FlexibleParams

    def to_dict(self) -> dict[str, Any]:
        return {
            "subject": self.design.name,
            "preset": self.design.preset,
            "fixed": dict(self.design.fixed),
            **self.identification.to_dict(),
        }

    def summary(self) -> str:
        return f"subject {self.design.name} ({self.design.preset})\n{self.identification.summary()}"


def fit_subject(name: str, start: Sequence[float] | None = None) -> SubjectFit:
    """Identify subject ``name`` ("A" or "B") from its fitted numbers, from ``start`` (default: the design's)."""
    if name not in SUBJECTS:
        raise ParameterError(f"subject {name!r}: unknown (expected one of {', '.join(SUBJECTS)})")
    design = SUBJECTS[name]
    base = load_preset(BASE_PRESET)
    assert isinstance(base, FlexibleParams)
    identification = identify(
        _model(design, base),
        [PARAMETERS[key] for key in design.free],
        targets(design),
        design.start if start is None else start,
        failures=FAILURES,
    )
    torques = design.torques(identification.values)
    return SubjectFit(design, identification, torques, torques.params(base))


# -- shipped presets and the fit record -----------------------------------------------------------
@cache
def fit_record() -> dict[str, Any]:
    """data/ch3-subjects.toml: each subject's fitted parameters, their uncertainty and the targets."""
    path = resources.files("golfswing.reproduction").joinpath("data", RECORD)
    return tomllib.loads(path.read_text(encoding="utf-8"))


def shipped_torques(name: str) -> SubjectTorques:
    """Subject ``name``'s torques as shipped (the fit record)."""
    return SubjectTorques(**fit_record()["subject"][name]["torques"])


def shipped_subject(name: str) -> tuple[FlexibleParams, SubjectTorques]:
    """The shipped preset of subject ``name`` and its torques (its negative action is not a preset key)."""
    params = load_preset(SUBJECTS[name].preset)
    assert isinstance(params, FlexibleParams)
    return params, shipped_torques(name)


def _preset_text(fit: SubjectFit) -> str:
    d, ident = fit.design, fit.identification
    t = fit.torques
    fitted = ", ".join(f"{tg.name.removeprefix(d.prefix)} = {tg.value:.4g} {tg.unit}" for tg in ident.targets)
    fitted_torques = "shoulder and negative wrist torques" if "negative_wrist_peak_Nm" in d.free else "shoulder torque"
    description = (
        f"Subject {d.name} of Chapter 3 (handicap {d.handicap}) identified from the text: "
        f"{fitted_torques} fitted to {fitted}; everything else predicted (docs/subjects.md)"
    )
    header = [
        f"# Subject {d.name} of Chapter 3, written by `python -m golfswing.reproduction.subjects --write`.",
        "# Fitted (scipy.optimize.least_squares, data/ch3.toml's role = 'fitted' rows):",
        *(f"#   {tg.name} = {tg.value:.6g} {tg.unit} (sigma {tg.sigma:g})" for tg in ident.targets),
        "# Fitted parameters (value +- standard error):",
        *(
            f"#   {p.name} = {v:.6g} +- {s:.2g} {p.unit}"
            for p, v, s in zip(ident.parameters, ident.values, ident.standard_errors)
        ),
        *(f"#   {key} = {value:g} (fixed, not fitted: {FIXED_BECAUSE[key]})" for key, value in d.fixed.items()),
        "# The subject's own (negative) wrist action is not a preset key: from alpha = 210 deg the wrist torque",
        f"# falls linearly to -{t.negative_wrist_peak_Nm:.6g} N m over {NEGATIVE_RISE_S * 1000:.1f} ms, i.e.",
        f"#   golfswing simulate --preset {d.preset} --wrist AW --wrist-torque -{t.negative_wrist_peak_Nm:.6g} "
        f"--onset-deg 210 --wrist-torque-slope {t.negative_wrist_peak_Nm / NEGATIVE_RISE_S:.6g}",
        "# Arm, club, plane, start angles and, through the initial shoulder torque, the initial shaft bending",
        "# are the driver preset's (docs/flexible-model.md, docs/subjects.md).",
    ]
    return "\n".join(header) + "\n" + fit.params.to_toml(description=description)


def _record_text(fits: Sequence[SubjectFit]) -> str:
    import tomli_w

    record: dict[str, Any] = {"subject": {}}
    for fit in fits:
        entry = fit.to_dict()
        entry.pop("subject")
        for key, digits in (("correlation", 6), ("elasticities", 4)):  # readable, and plenty for a linear estimate
            entry[key] = [[round(value, digits) + 0.0 for value in row] for row in entry[key]]
        entry["torques"] = {
            "shoulder_initial_Nm": fit.torques.shoulder_initial_Nm,
            "shoulder_peak_Nm": fit.torques.shoulder_peak_Nm,
            "shoulder_end_s": fit.torques.shoulder_end_s,
            "negative_wrist_peak_Nm": fit.torques.negative_wrist_peak_Nm,
        }
        record["subject"][fit.design.name] = entry
    header = (
        "# Chapter 3's subjects A and B as identified by golfswing.reproduction.subjects (docs/subjects.md).\n"
        "# Written by `python -m golfswing.reproduction.subjects --write`; do not edit by hand.\n"
        "# standard_error: the parameters' spread if the fitted numbers are known to their sigma (linearised).\n"
        "# elasticities[target][parameter] = d ln target / d ln parameter; correlation in the parameters' order.\n"
    )
    return header + tomli_w.dumps(record)


def write(fits: Sequence[SubjectFit]) -> list[Path]:
    """Write the presets and the fit record into the package (the source tree of an editable install)."""
    written = []
    for fit in fits:
        path = preset_path(BASE_PRESET).with_name(f"{fit.design.preset}.toml")
        written.append(atomic_write_text(path, _preset_text(fit)))
    record = Path(str(resources.files("golfswing.reproduction").joinpath("data", RECORD)))
    written.append(atomic_write_text(record, _record_text(fits)))
    fit_record.cache_clear()
    return written


def differences_from_shipped(fit: SubjectFit) -> dict[str, float]:
    """Each fitted parameter's difference from the shipped value, in its standard errors."""
    shipped = shipped_torques(fit.design.name)
    se = fit.identification.standard_errors
    return {
        key: (value - getattr(shipped, key)) / s
        for key, value, s in zip(fit.design.free, fit.identification.values, se)
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m golfswing.reproduction.subjects", description=__doc__.split(".")[0]
    )
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", action="store_true", help="fit both subjects and write presets and record")
    group.add_argument("--check", action="store_true", help="refit and compare with the shipped values")
    args = parser.parse_args(argv)
    fits = []
    for name in SUBJECTS:
        started = time.perf_counter()
        fit = fit_subject(name)
        print(f"{fit.summary()}\n({time.perf_counter() - started:.1f} s)\n")
        if not fit.identification.reproduces_targets:
            print(f"subject {name}: the fit does not reproduce its targets", file=sys.stderr)
            return 2
        fits.append(fit)
    if args.write:
        for path in write(fits):
            print(f"wrote {path}")
        return 0
    worst = max(abs(v) for fit in fits for v in differences_from_shipped(fit).values())
    print(f"largest difference from the shipped parameters: {worst:.3g} standard errors")
    return 0 if worst < 1e-3 else 1


if __name__ == "__main__":
    sys.exit(main())


__all__ = [
    "SUBJECTS",
    "SubjectDesign",
    "SubjectFit",
    "SubjectTorques",
    "fit_subject",
    "implied_negative_head_speeds",
    "shipped_subject",
    "subject_swings",
    "targets",
]
