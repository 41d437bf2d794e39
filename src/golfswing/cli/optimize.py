"""``golfswing optimize``: the best wrist (and shoulder) torque history, verified by re-simulation."""

from __future__ import annotations

import re
from typing import Any

import click

from golfswing.cli.options import dumps, output_file_option, params_options
from golfswing.errors import OptimizationError, ParameterError
from golfswing.models import MODEL_TYPES


@click.command("optimize")
@params_options
@click.option(
    "--model",
    type=click.Choice(sorted(MODEL_TYPES)),
    default=None,
    help="Model family (alone: its default preset); refuse parameters of another one (flexible: head speed only).",
)
@click.option(
    "--modes",
    "n_modes",
    type=click.IntRange(1, 3),
    default=None,
    metavar="M",
    help="Flexible model: solve with M shaft modes (default: the parameters').",
)
@click.option(
    "--kinetic-energy",
    type=click.Choice(["second-order", "full"]),
    default=None,
    help="Flexible model: the dissertation's second-order kinetic energy or the full one, whose mass matrix stays "
    "positive definite however far the shaft bends (default: the parameters' [shaft] full_kinetic_energy).",
)
@click.option(
    "--wrist-torque-max",
    "wrist_torque_max",
    type=float,
    default=15.0,
    show_default=True,
    metavar="NM",
    help="T: |wrist torque| <= T whenever applied; the locked wrist's holding torque >= -T (N m).",
)
@click.option(
    "--criterion",
    type=click.Choice(["maximum", "vertical", "stance-center"]),
    default="maximum",
    show_default=True,
    help="Impact: maximum v_h (d v_h/dt = 0, eq 2-5), the shaft vertical (eq 2-9), or the head at X = 0 below "
    "the shoulder (stance-center, Chapter 5; not with --ball-position-m).",
)
@click.option(
    "--objective",
    type=click.Choice(["head-speed", "min-wrist-effort", "carry"]),
    default="head-speed",
    show_default=True,
    help="Maximize v_h at impact, minimize the integral of the wrist torque squared (needs the target), or "
    "maximize the ball's carry (--json adds the shot).",
)
@click.option(
    "--target-head-speed-m-s", type=float, metavar="M_S", help="min-wrist-effort: v_h at impact at least this (m/s)."
)
@click.option("--ball-position-m", type=float, metavar="M", help="Impact with the head at this X (m), eq 2-8.")
@click.option("--shoulder-torque", metavar="SPEC", help="Shoulder torque profile (default: the preset's).")
@click.option(
    "--shoulder-torque-max",
    type=float,
    metavar="NM",
    help="Make the shoulder torque a control with |G1| <= this (N m) instead of the preset's profile.",
)
@click.option(
    "--shoulder-power-max-W", "shoulder_power_max_w", type=float, metavar="W", help="And G1 theta1' <= this (W)."
)
@click.option(
    "--mesh-tolerance",
    type=float,
    default=1e-5,
    show_default=True,
    help="Refine the mesh until the objective changes by less than this, relative.",
)
@click.option("--no-baseline", is_flag=True, help="Skip the Chapter 2 grid searches (the PAW warm start too).")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON.")
@output_file_option("--csv", "csv_file", metavar="FILE.csv", help="Write the optimal state and torque history.")
@output_file_option(
    "--plot",
    "plot_file",
    metavar="FILE.png",
    help="Torque and wrist angle against arm angle, the best grid pattern overlaid.",
    figure=True,
)
def optimize_command(**options: Any) -> None:
    """Find the best wrist (and shoulder) torque history by optimal control, verified by re-simulation.

    CasADi + IPOPT (Radau collocation), the Chapter 2 grid beside it; docs/optimal-control.md.
    """
    from golfswing.api import optimize
    from golfswing.cli.options import load_params_option
    from golfswing.models import registry

    model = options["model"]
    default = "lampsa-driver" if model is None else registry.default_preset(model)
    params = load_params_option(options["preset"], options["params_file"], default=default)
    if model is not None and model != params.model:
        raise click.UsageError(f"--model {model}: the parameters are for the {params.model!r} model")
    try:
        result = optimize(
            params,
            wrist_torque_max_Nm=options["wrist_torque_max"],
            criterion=options["criterion"],
            objective=options["objective"],
            target_head_speed_m_s=options["target_head_speed_m_s"],
            ball_position_m=options["ball_position_m"],
            shoulder=options["shoulder_torque"],
            shoulder_torque_max_Nm=options["shoulder_torque_max"],
            shoulder_power_max_W=options["shoulder_power_max_w"],
            mesh_tolerance=options["mesh_tolerance"],
            baseline=not options["no_baseline"],
            n_modes=options["n_modes"],
            kinetic_energy=options["kinetic_energy"],
        )
    except (ParameterError, OptimizationError) as exc:
        raise type(exc)(_option_named(str(exc))) from None
    written = []
    if options["csv_file"] is not None:
        from golfswing.analysis.optimize import write_csv

        written.append(str(write_csv(result, options["csv_file"])))
    if options["plot_file"] is not None:
        result.plot(options["plot_file"])
        written.append(str(options["plot_file"]))
    click.echo(dumps(result.to_dict()) if options["as_json"] else result.summary())
    if written:
        click.echo(f"wrote {', '.join(written)}", err=True)


#: The API's argument names as this command's options: the library's messages name its arguments
OPTION_OF = {
    "wrist_torque_max_Nm": "--wrist-torque-max",
    "target_head_speed_m_s": "--target-head-speed-m-s",
    "ball_position_m": "--ball-position-m",
    "shoulder_torque_max_Nm": "--shoulder-torque-max",
    "shoulder_power_max_W": "--shoulder-power-max-W",
    "mesh_tolerance": "--mesh-tolerance",
    "n_modes": "--modes",
    "kinetic_energy": "--kinetic-energy",
}
#: arguments spelled as plain words, renamed only where a message starts with one or names an objective
WORD_OPTIONS = ("objective", "criterion", "model")


def _option_named(message: str) -> str:
    """The library's message with this command's option names: 'optimize: wrist_torque_max_Nm: -1 N m is ...' ->
    '--wrist-torque-max: -1 N m is ...', 'objective carry: ...' -> '--objective carry: ...'."""
    for argument, option in OPTION_OF.items():
        message = re.sub(rf"\b{argument}\b", option, message)
    message = re.sub(r"\bobjective (head-speed|min-wrist-effort|carry)\b", r"--objective \1", message)
    for word in WORD_OPTIONS:
        message = re.sub(rf"^{word}\b", f"--{word}", message)
    return message.removeprefix("optimize: ") if message.startswith("optimize: --") else message


def register(group: click.Group) -> None:
    group.add_command(optimize_command)
