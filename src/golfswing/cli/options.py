"""Options shared by the commands that simulate swings."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from golfswing.actuation.profiles import TorqueProfile, parse_torque_spec, read_torque_csv
from golfswing.actuation.wrist import WristAction, make_wrist_action
from golfswing.api import resolve_params
from golfswing.errors import GolfswingError
from golfswing.params.base import ParameterSet

F = Callable[..., Any]


def compose(*decorators: F) -> F:
    """One decorator applying ``decorators`` in the order written (the first is outermost)."""

    def apply(function: F) -> F:
        for decorator in reversed(decorators):
            function = decorator(function)
        return function

    return apply


def params_options(function: F) -> F:
    """--preset NAME / --params FILE."""
    return compose(
        click.option("--preset", metavar="NAME", help="Shipped preset (see `golfswing presets`)."),
        click.option(
            "--params",
            "params_file",
            metavar="FILE.toml",
            type=click.Path(path_type=Path),
            help="Parameter file, as `golfswing presets show NAME` prints.",
        ),
    )(function)


def load_params_option(preset: str | None, params_file: Path | None, default: str) -> ParameterSet:
    if preset is not None and params_file is not None:
        raise GolfswingError("--preset and --params: give one, not both")
    if params_file is not None:
        return resolve_params(params_file)
    return resolve_params(preset=preset or default)


def wrist_options(function: F) -> F:
    """--wrist and its angles and torque."""
    return compose(
        click.option(
            "--wrist",
            type=click.Choice(["NW", "PW", "AW", "PAW"], case_sensitive=False),
            default="NW",
            show_default=True,
            help="Wrist action.",
        ),
        click.option(
            "--wrist-torque",
            type=float,
            metavar="NM",
            help="T: PW's torque limit, AW's and PAW's positive torque (N m).",
        ),
        click.option(
            "--wrist-torque-slope",
            type=float,
            metavar="NM_PER_S",
            help="Ramp the positive wrist torque up at this rate (N m/s) instead of a step.",
        ),
        click.option("--release-deg", type=float, help="PW/PAW arm release angle theta1^r (deg)."),
        click.option("--onset-deg", type=float, help="AW/PAW arm angle where positive torque starts (deg)."),
        click.option(
            "--termination-deg", type=float, help="AW arm angle where the torque stops (deg); omitted: until impact."
        ),
    )(function)


def wrist_from_options(options: dict[str, Any]) -> WristAction:
    return make_wrist_action(
        options["wrist"],
        wrist_torque_Nm=options["wrist_torque"],
        release_deg=options["release_deg"],
        onset_deg=options["onset_deg"],
        termination_deg=options["termination_deg"],
        wrist_torque_slope_Nm_s=options["wrist_torque_slope"],
    )


def shoulder_options(function: F) -> F:
    """--shoulder-torque SPEC / --shoulder-torque-csv FILE."""
    return compose(
        click.option(
            "--shoulder-torque",
            metavar="SPEC",
            help="110 (N m), ramp:PEAK:RISE_S or trapezoid:PEAK:RISE_S:HOLD_S:END_S; default: the preset's.",
        ),
        click.option(
            "--shoulder-torque-csv",
            type=click.Path(path_type=Path),
            metavar="FILE",
            help="CSV with columns time_s, torque_Nm (linear interpolation).",
        ),
    )(function)


def shoulder_from_options(options: dict[str, Any]) -> TorqueProfile | None:
    spec, table = options["shoulder_torque"], options["shoulder_torque_csv"]
    if spec is not None and table is not None:
        raise GolfswingError("--shoulder-torque and --shoulder-torque-csv: give one, not both")
    if table is not None:
        return read_torque_csv(table)[0]
    if spec is not None:
        return parse_torque_spec(spec)
    return None


def output_options(function: F) -> F:
    """--json, --plot FILE, --csv FILE."""
    return compose(
        click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON."),
        click.option(
            "--plot", "plot_file", type=click.Path(path_type=Path), metavar="FILE.png", help="Write the swing figure."
        ),
        click.option(
            "--csv", "csv_file", type=click.Path(path_type=Path), metavar="FILE.csv", help="Write the time history."
        ),
    )(function)


def _clean(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, float) or hasattr(value, "item"):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def dumps(data: dict[str, Any]) -> str:
    """JSON with numpy scalars made plain and non-finite numbers as null."""
    return json.dumps(_clean(data), indent=2)
