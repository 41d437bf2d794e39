"""Each command's options, checked by what they print and write against the Python call the CLI stands for.

Run in this process (the ``invoke`` fixture) to keep them fast; the shell-level behaviour (exit codes,
one-line errors, nothing written) is tested in test_errors.py with a fresh interpreter.  Every test here
marks the options it covers (tests/test_cli_coverage.py).
"""

from __future__ import annotations

import importlib.metadata
import json
import math
import re
from pathlib import Path

import click
import numpy as np
import pandas as pd
import pytest
from PIL import Image

import golfswing
from golfswing import (
    ActiveWrist,
    NormalizedParams,
    PassiveActiveWrist,
    PassiveWrist,
    Ramp,
    Tolerances,
    WristTorque,
    load_params,
    load_preset,
    preset_names,
    preset_toml,
    scale_golfers,
    simulate,
)
from golfswing.actuation.measured import read_measured_torques
from golfswing.actuation.profiles import read_torque_csv
from golfswing.api import shaft_modes, sweep
from golfswing.cli.options import dumps
from golfswing.errors import ParameterError
from golfswing.params.presets import preset_description
from golfswing.robot.experiments import emulate
from golfswing.robot.plant import HeadDrag


def as_json(result) -> dict:
    """What ``--json`` prints for a result object, parsed (floats round-trip exactly)."""
    return json.loads(dumps(result.to_dict()))


# -- version and presets ----------------------------------------------------------------------------


@pytest.mark.cli("--version")
def test_version_is_the_installed_distributions(invoke):
    done = invoke("--version")
    version = importlib.metadata.version("golfswing")
    assert done.code == 0 and done.stdout == f"golfswing, version {version}\n"
    assert golfswing.__version__ == version  # the package and pyproject.toml say the same


@pytest.mark.cli("presets")
def test_presets_lists_every_preset_with_its_model_and_description(invoke):
    done = invoke("presets")
    lines = done.stdout.splitlines()
    assert done.code == 0 and [line.split()[0] for line in lines] == preset_names()
    for line, name in zip(lines, preset_names()):
        assert line.split()[1] == load_preset(name).model
        assert line.endswith(preset_description(name)) and preset_description(name)


@pytest.mark.cli("presets show", "presets show NAME")
def test_presets_show_prints_the_toml_and_names_the_presets_for_an_unknown_one(invoke, tmp_path):
    done = invoke("presets", "show", "driver")
    assert done.code == 0 and done.stdout == preset_toml("driver")
    path = tmp_path / "driver.toml"
    path.write_text(done.stdout)
    assert load_params(path) == load_preset("driver")
    unknown = invoke("presets", "show", "drivr")
    assert unknown.code == 2 and unknown.stdout == ""
    [line] = unknown.stderr.splitlines()
    assert line.startswith("golfswing: error: preset 'drivr'")
    assert all(name in line for name in preset_names())  # the message says what exists
    missing = invoke("presets", "show")
    assert missing.code == 2 and "NAME" in missing.stderr


# -- simulate and animate: one swing described by the same options ------------------------------------


def _edited_lampsa(folder: Path) -> Path:
    path = folder / "heavier-arm.toml"
    text = preset_toml("lampsa-driver")
    assert "mass_kg = 7.312" in text
    path.write_text(text.replace("mass_kg = 7.312", "mass_kg = 7.6"))
    return path


def _shoulder_table(folder: Path) -> Path:
    path = folder / "shoulder.csv"
    path.write_text("time_s,torque_Nm\n0,20\n0.08,110\n0.2,100\n1.0,100\n")
    return path


def _measured_torques(folder: Path) -> Path:
    path = folder / "measured.csv"
    path.write_text("time_s,shoulder_torque_Nm,wrist_torque_Nm\n0,70,0\n0.25,78,0\n0.3,78,-3\n0.6,78,-6\n")
    return path


def _measured_swing(table: Path):
    shoulder, wrist = read_measured_torques(table)
    return simulate(preset="driver", shoulder=shoulder, wrist=wrist)


FILES = {"{params}": _edited_lampsa, "{shoulder_csv}": _shoulder_table, "{torques_csv}": _measured_torques}

# name -> (the command-line options, the Python call they stand for, given the files written for them)
SWING_CASES = {
    "flexible, vertical": (
        ("--preset", "driver", "--model", "flexible", "--criterion", "vertical"),
        lambda f: simulate(preset="driver", criterion="vertical"),
    ),
    "params file, ramp, rtol": (
        ("--params", "{params}", "--shoulder-torque", "ramp:110:0.110", "--rtol", "1e-8"),
        lambda f: simulate(f["{params}"], shoulder=Ramp(110.0, 0.110), tolerances=Tolerances(1e-8, 1e-8)),
    ),
    "PW": (
        ("--wrist", "PW", "--wrist-torque", "15", "--release-deg", "172"),
        lambda f: simulate(preset="lampsa-driver", wrist=PassiveWrist(172.0, 15.0)),
    ),
    "AW, ramped, terminated": (
        ("--wrist", "aw", "--wrist-torque", "15", "--onset-deg", "200", "--termination-deg", "250",
         "--wrist-torque-slope", "93.7"),
        lambda f: simulate(preset="lampsa-driver", wrist=ActiveWrist(WristTorque(15.0, 93.7), 200.0, 250.0)),
    ),
    "PAW": (
        ("--wrist", "PAW", "--wrist-torque", "12", "--release-deg", "165", "--onset-deg", "205"),
        lambda f: simulate(preset="lampsa-driver", wrist=PassiveActiveWrist(165.0, WristTorque(12.0), 205.0)),
    ),
    "shoulder table": (
        ("--shoulder-torque-csv", "{shoulder_csv}"),
        lambda f: simulate(preset="lampsa-driver", shoulder=read_torque_csv(f["{shoulder_csv}"])[0]),
    ),
    "measured torques, flexible": (
        ("--model", "flexible", "--torques-csv", "{torques_csv}"),
        lambda f: _measured_swing(f["{torques_csv}"]),
    ),
    "normalized golfer": (
        ("--model", "normalized", "--arm-mass-kg", "6", "--arm-length-m", "0.62", "--club-mass-kg", "0.4",
         "--club-length-m", "1.15", "--wrist-torque-ratio", "0.03"),
        lambda f: simulate(NormalizedParams.golfer(6.0, 0.62, 0.4, 1.15, 100.0, 0.03)),
    ),
}  # fmt: skip
DEFAULT_SWINGS = {"rigid": "lampsa-driver", "flexible": "driver", "normalized": "ch4-golfer"}


@pytest.mark.cli(
    "simulate", "simulate --preset", "simulate --params", "simulate --model", "simulate --wrist",
    "simulate --wrist-torque", "simulate --wrist-torque-slope", "simulate --release-deg", "simulate --onset-deg",
    "simulate --termination-deg", "simulate --shoulder-torque", "simulate --shoulder-torque-csv",
    "simulate --torques-csv", "simulate --arm-mass-kg", "simulate --arm-length-m", "simulate --club-mass-kg",
    "simulate --club-length-m", "simulate --wrist-torque-ratio", "simulate --criterion", "simulate --rtol",
    "simulate --json",
    "animate --preset", "animate --params", "animate --model", "animate --wrist", "animate --wrist-torque",
    "animate --wrist-torque-slope", "animate --release-deg", "animate --onset-deg", "animate --termination-deg",
    "animate --shoulder-torque", "animate --shoulder-torque-csv", "animate --torques-csv", "animate --arm-mass-kg",
    "animate --arm-length-m", "animate --club-mass-kg", "animate --club-length-m", "animate --wrist-torque-ratio",
    "animate --criterion", "animate --rtol",
)  # fmt: skip
@pytest.mark.parametrize("case", list(SWING_CASES))
def test_simulate_and_animate_options_give_the_python_calls_swing(case, invoke, tmp_path, monkeypatch):
    options, python_call = SWING_CASES[case]
    files = {key: write(tmp_path) for key, write in FILES.items() if key in options}
    args = [str(files.get(a, a)) for a in options]
    expected = python_call(files)
    done = invoke("simulate", *args, "--json")
    assert done.code == 0, done.stderr
    printed = json.loads(done.stdout)
    assert printed == as_json(expected)  # the whole summary, every number to the last bit
    # the options did something: the swing is not the model's default one
    default = as_json(simulate(preset=DEFAULT_SWINGS[expected.model.name]))
    assert printed["impact"]["head_speed_m_s"] != default["impact"]["head_speed_m_s"]
    # animate builds the same swing from the same options (the drawing itself is tested below)
    drawn = {}

    def record(result, path, frames, fps, deflection_scale):
        drawn["swing"] = result
        return Path(path)

    monkeypatch.setattr("golfswing.cli.animate.animate_swing", record)
    out = tmp_path / "swing.gif"
    done = invoke("animate", *args, "--out", out)
    assert done.code == 0, done.stderr
    assert as_json(drawn["swing"]) == printed
    assert done.stdout == f"wrote {out} (60 frames, v_h at impact {expected.head_speed:.4f} m/s)\n"


@pytest.mark.cli("animate", "animate --out", "animate --frames", "animate --fps", "animate --deflection-scale")
def test_animate_draws_the_frames_at_the_rate_and_bending_asked_for(invoke, tmp_path):
    speed = simulate(preset="driver").head_speed
    pictures = {}
    for scale in ("0", "40"):
        out = tmp_path / f"bend{scale}.gif"
        done = invoke("animate", "--preset", "driver", "--frames", "4", "--fps", "5", "--deflection-scale", scale,
                      "--out", out)  # fmt: skip
        assert done.code == 0, done.stderr
        assert done.stdout == f"wrote {out} (4 frames, v_h at impact {speed:.4f} m/s)\n"
        with Image.open(out) as gif:
            assert gif.format == "GIF" and gif.n_frames == 4
            assert gif.info["duration"] == 200  # ms per frame at 5 frames per second
            gif.seek(3)
            pictures[scale] = np.asarray(gif.convert("L"), dtype=float)
    # the shaft is bent at impact: exaggerated 40 times it is drawn visibly elsewhere than straight
    assert np.mean(np.abs(pictures["40"] - pictures["0"])) > 0.05


@pytest.mark.cli("simulate --plot", "simulate --csv")
def test_simulate_text_summary_plot_and_csv_are_the_swings(invoke, tmp_path):
    plot, csv = tmp_path / "swing.png", tmp_path / "swing.csv"
    done = invoke("simulate", "--wrist", "AW", "--wrist-torque", "15", "--onset-deg", "210", "--plot", plot,
                  "--csv", csv)  # fmt: skip
    assert done.code == 0 and done.stderr == f"wrote {plot}, {csv}\n"
    swing = simulate(preset="lampsa-driver", wrist=ActiveWrist(WristTorque(15.0), 210.0))
    assert done.stdout == swing.summary() + "\n"
    assert f"head speed v_h             {swing.head_speed:.4f} m/s" in done.stdout
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(plot) as image:
        assert min(image.size) > 300
    frame = pd.read_csv(csv, index_col=0)
    expected = swing.to_pandas()
    assert list(frame.columns) == list(expected.columns)
    assert np.allclose(frame.index, expected.index, rtol=1e-15, atol=0)
    numeric = expected.select_dtypes("number").columns
    assert np.allclose(frame[numeric], expected[numeric], rtol=1e-14, atol=1e-300)
    assert frame["head_vx_m_s"].iloc[-1] == pytest.approx(swing.head_speed, rel=1e-15)


# -- sweep ------------------------------------------------------------------------------------------


@pytest.mark.cli("sweep", "sweep --criterion", "sweep --parquet", "sweep --quiet", "sweep --preset")
def test_sweep_text_table_by_the_vertical_criterion_and_its_parquet_grid(invoke, tmp_path, monkeypatch):
    grid_file = tmp_path / "grid.parquet"
    done = invoke("sweep", "--preset", "lampsa-driver", "--action", "PW", "--wrist-torque", "15",
                  "--criterion", "vertical", "--parquet", grid_file, "--quiet")  # fmt: skip
    assert done.code == 0 and done.stderr == ""
    result = sweep(preset="lampsa-driver", actions=["NW", "PW"], torques=[15.0])
    best, nw = result.optimum("PW", "vertical", 15.0), result.optimum("NW", "vertical")
    assert best["release_deg"] == 172.0
    head, columns, row = done.stdout.splitlines()
    assert head == f"PW by the vertical criterion; NW {nw['head_speed_m_s']:.4f} m/s"
    assert columns.split() == ["T", "(N", "m)", "release", "onset", "term.", "v_h", "(m/s)", "gain", "ball", "(m)"]
    assert row.split() == ["15", "172", "-", "-", f"{best['head_speed_m_s']:.4f}",
                           f"{100 * best['gain_over_NW']:+.3f}%", f"{best['ball_position_m']:.4f}"]  # fmt: skip
    # the vertical criterion's optimum, not the maximum one's: a different ball position (Table 2-4)
    assert abs(best["ball_position_m"] - result.optimum("PW", "maximum", 15.0)["ball_position_m"]) > 1e-3
    grid = pd.read_parquet(grid_file)
    pw = result.grid[result.grid["action"] == "PW"].reset_index(drop=True)
    pd.testing.assert_frame_equal(grid, pw, check_exact=True)
    # on a terminal the grid search shows a progress bar (tqdm, after a second) unless --quiet
    asked = []

    def recording(*args, **kwargs):
        asked.append(kwargs["progress"])
        return sweep(*args, **kwargs)

    monkeypatch.setattr("golfswing.api.sweep", recording)
    monkeypatch.setattr("sys.stderr.isatty", lambda: True, raising=False)
    shown = invoke("sweep", "--action", "PW", "--wrist-torque", "15")
    quiet = invoke("sweep", "--action", "PW", "--wrist-torque", "15", "--quiet")
    assert asked == [True, False]
    assert quiet.stderr == "" and quiet.stdout == shown.stdout


@pytest.mark.cli("sweep --params", "sweep --shoulder-torque", "sweep --wrist-torque-slope")
def test_sweep_params_file_shoulder_ramp_and_wrist_slope(invoke, tmp_path):
    path = _edited_lampsa(tmp_path)
    done = invoke("sweep", "--params", path, "--action", "AW", "--wrist-torque", "15", "--shoulder-torque",
                  "ramp:110:0.110", "--wrist-torque-slope", "93.7", "--json")  # fmt: skip
    assert done.code == 0, done.stderr
    printed = json.loads(done.stdout)
    result = sweep(path, actions=["NW", "AW"], torques=[15.0], shoulder="ramp:110:0.110", wrist_slope_Nm_s=93.7)
    best = result.optimum("AW", "maximum", 15.0)
    assert printed["optimum"]["head_speed_m_s"] == float(best["head_speed_m_s"])
    assert printed["optimum"]["onset_deg"] == float(best["onset_deg"])
    assert printed["nw_head_speed_m_s"] == float(result.optimum("NW", "maximum")["head_speed_m_s"])
    assert printed["wrist_action"]["wrist_torque_slope_Nm_s"] == 93.7
    # the re-simulated optimum is the swing of that file, that ramp and that slope
    swing = simulate(
        path,
        wrist=ActiveWrist(WristTorque(15.0, 93.7), float(best["onset_deg"])),
        shoulder=Ramp(110.0, 0.110),
    )
    assert printed["impact"] == as_json(swing)["impact"]
    assert abs(printed["reference_check"]["head_speed_relative_difference"]) < 1e-9  # measured 1e-10
    # and each of the three changed the answer
    plain = sweep(preset="lampsa-driver", actions=["NW", "AW"], torques=[15.0]).optimum("AW", "maximum", 15.0)
    assert abs(float(best["head_speed_m_s"]) - float(plain["head_speed_m_s"])) > 0.1


# -- modes ------------------------------------------------------------------------------------------


@pytest.mark.cli("modes", "modes --n-modes", "modes --params")
def test_modes_table_with_three_modes_and_a_stiffer_shaft_from_a_file(invoke, tmp_path):
    done = invoke("modes", "--n-modes", "3")
    assert done.code == 0, done.stderr
    header, *rows = done.stdout.splitlines()
    assert header.split() == ["mode", "f", "(Hz)", "omega", "(rad/s)", "eps", "(1/m)", "eps", "L", "phi(L)"]
    modes = shaft_modes(preset="driver", n_modes=3).to_dict()
    assert len(rows) == 3
    for row, mode in zip(rows, modes):
        expected = [f"{mode[k]:.4f}" for k in ("frequency_hz", "omega_rad_s")]
        expected += [f"{mode[k]:.5f}" for k in ("eps_per_m", "eps_L", "tip_value")]
        assert row.split() == [str(mode["mode"]), *expected]
    # doubling EI leaves the mode shapes (eps) alone and raises every frequency by sqrt(2) (eq 3-28)
    text = preset_toml("driver")
    assert "flexural_rigidity_N_m2 = 33.78" in text
    path = tmp_path / "stiff.toml"
    path.write_text(text.replace("flexural_rigidity_N_m2 = 33.78", "flexural_rigidity_N_m2 = 67.56"))
    stiff = json.loads(invoke("modes", "--params", path, "--n-modes", "3", "--json").stdout)["modes"]
    for soft, hard in zip(modes, stiff):
        assert hard["frequency_hz"] == pytest.approx(math.sqrt(2) * soft["frequency_hz"], rel=1e-12)
        assert hard["eps_per_m"] == pytest.approx(soft["eps_per_m"], rel=1e-12)


@pytest.mark.cli("modes --preset", "modes --json", "modes --plot")
def test_modes_json_and_plot(invoke, tmp_path):
    plot = tmp_path / "modes.png"
    done = invoke("modes", "--preset", "robot-club", "--json", "--plot", plot)
    assert done.code == 0 and done.stderr == f"wrote {plot}\n"
    printed = json.loads(done.stdout)
    expected = shaft_modes(preset="robot-club")
    assert printed == {"length_m": expected.length_m, "modes": expected.to_dict()}
    assert len(printed["modes"]) == load_preset("robot-club").shaft.n_modes == 2
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# -- scale ------------------------------------------------------------------------------------------


@pytest.mark.cli("scale", "scale --criterion", "scale --rtol", "scale --from", "scale --to")
def test_scale_table_by_the_vertical_criterion_at_a_given_tolerance(invoke):
    done = invoke("scale", "--from", "ch4-golfer", "--to", "6,0.6,0.432,1.11", "--criterion", "vertical",
                  "--rtol", "1e-9")  # fmt: skip
    assert done.code == 0, done.stderr
    report = scale_golfers("ch4-golfer", ["6,0.6,0.432,1.11"], criterion="vertical", tolerances=Tolerances(1e-9, 1e-9))
    assert done.stdout == report.summary() + "\n"
    rows = {line[:26].strip(): line[26:].split() for line in done.stdout.splitlines()[1:]}
    source, target = report.source, report.predictions[0]
    assert rows["head speed v_h (m/s)"] == [f"{source.head_speed:.4f}", f"{target.head_speed:.4f}"]
    assert rows["laws"] == ["solved", "4-13,", "4-14,", "4-15,", "4-16,", "4-17,", "4-18"]
    # the vertical criterion: the shaft is vertical at impact, theta1 + theta2 = 270 deg
    assert source.impact.arm_angle_deg + source.impact.wrist_angle_deg == pytest.approx(270.0, abs=1e-9)
    # eq 4-18: same ratios, arm 6 kg instead of 5 kg: v_h scales as 1 / sqrt(m1)
    assert target.head_speed == pytest.approx(source.head_speed * math.sqrt(5.0 / 6.0), rel=1e-12)
    # --rtol reaches the solver: 1e-9 gives a (slightly) different swing than the default
    default = scale_golfers("ch4-golfer", ["6,0.6,0.432,1.11"], criterion="vertical")
    assert 0 < abs(default.source.head_speed / source.head_speed - 1) < 1e-7


# -- robot ------------------------------------------------------------------------------------------


@pytest.mark.cli("robot", "robot --golfer", "robot --ideal-sensors", "robot --period-ms")
def test_robot_text_summary_of_an_ideal_robot(invoke):
    done = invoke("robot", "--golfer", "h1", "--ideal-sensors", "--period-ms", "4")
    assert done.code == 0, done.stderr
    run = emulate("H1", 4.0, ideal_sensors=True)
    assert done.stdout == run.summary() + "\n"
    assert done.stdout.startswith("golfer H1 (J1h = 0.15 kg m^2) emulated by the robot (J1r = 0.082 kg m^2) at 4 ms")
    assert "ideal sensors" in done.stdout.splitlines()[0]
    # ideal sensors are noise-free: any seed gives the same run
    again = json.loads(invoke("robot", "--golfer", "H1", "--ideal-sensors", "--period-ms", "4", "--seed", "9",
                              "--json").stdout)  # fmt: skip
    assert again["tracking"] == as_json(run)["tracking"]


@pytest.mark.cli("robot --seed", "robot --head-drag-area")
def test_robot_seed_and_head_drag(invoke):
    seeded = json.loads(invoke("robot", "--golfer", "H2", "--period-ms", "4", "--seed", "3", "--json").stdout)
    # the run of that seed (that seeds give different noise is test_robot_experiments' business)
    assert seeded == as_json(emulate("H2", 4.0, seed=3))
    assert seeded["robot"]["seed"] == 3
    dragged = json.loads(invoke("robot", "--golfer", "H2", "--period-ms", "4", "--seed", "3", "--head-drag-area",
                                "0.004", "--json").stdout)  # fmt: skip
    assert dragged == as_json(emulate("H2", 4.0, seed=3, head_drag=HeadDrag(drag_area_m2=0.004)))
    assert dragged["robot"]["head_drag_area_m2"] == 0.004
    # air drag on the robot's head only: the robot's club is slower than without, the golfer's unchanged
    assert dragged["robot_peaks"]["club_absolute_rate_rad_s"] < seeded["robot_peaks"]["club_absolute_rate_rad_s"]
    assert dragged["golfer_peaks"] == seeded["golfer_peaks"]


@pytest.mark.cli("robot --golfer-arm-inertia")
def test_robot_golfer_arm_inertia(invoke):
    done = invoke("robot", "--golfer-arm-mass", "4", "--golfer-arm-inertia", "0.2", "--period-ms", "4", "--json")
    assert done.code == 0, done.stderr
    printed = json.loads(done.stdout)
    assert printed == as_json(emulate(4.0, 4.0, arm_inertia_kg_m2=0.2))
    assert printed["golfer"]["arm_inertia_kg_m2"] == 0.2 and printed["golfer"]["arm_mass_kg"] == 4.0
    # a heavier-feeling arm than the uniform rod's 4 kg * 0.3^2 / 3 = 0.12 kg m^2 swings slower
    uniform = as_json(emulate(4.0, 4.0))
    assert uniform["golfer"]["arm_inertia_kg_m2"] == pytest.approx(0.12, rel=1e-12)
    assert printed["golfer_peaks"]["arm_rate_rad_s"] < uniform["golfer_peaks"]["arm_rate_rad_s"]


def test_help_lists_every_command_with_its_summary(invoke):
    from golfswing.cli.main import cli

    done = invoke("--help")
    assert done.code == 0 and done.stdout.startswith("Usage: golfswing [OPTIONS] COMMAND [ARGS]...")
    assert invoke("-h").stdout == done.stdout
    listed = done.stdout.split("Commands:")[1]
    context = click.Context(cli)
    names = cli.list_commands(context)
    assert [line.split()[0] for line in listed.strip().splitlines() if not line.startswith(" " * 6)] == names
    for name in names:
        line = next(line for line in listed.splitlines() if line.split()[:1] == [name])
        assert cli.get_command(context, name).get_short_help_str(limit=40)[:20] in line


# -- ball -------------------------------------------------------------------------------------------


@pytest.mark.cli(
    "ball", "ball --launch-direction-deg", "ball --spin-axis-deg", "ball --pressure-hpa", "ball --humidity-pct",
    "ball --no-roll", "ball --csv",
)  # fmt: skip
def test_ball_text_csv_aim_curve_humid_air_and_no_roll(invoke, tmp_path):
    from golfswing import Air, ball_flight
    from golfswing.params.shot import Ground

    launch = ("--ball-speed-m-s", "70", "--launch-deg", "12", "--spin-rpm", "2800")
    table = tmp_path / "flight.csv"
    done = invoke("ball", *launch, "--launch-direction-deg", "2", "--spin-axis-deg", "-5", "--pressure-hpa", "990",
                  "--humidity-pct", "60", "--no-roll", "--csv", table)  # fmt: skip
    assert done.code == 0 and done.stderr == f"wrote {table}\n"
    air = Air(pressure_pa=99000.0, relative_humidity=0.6)
    flight = ball_flight(70.0, 12.0, 2800.0, launch_direction_deg=2.0, spin_axis_deg=-5.0, air=air,
                         ground=Ground(roll=False))  # fmt: skip
    assert done.stdout == flight.summary() + "\n"
    printed = {line[:20].strip(): line[20:].split()[0] for line in done.stdout.splitlines()}
    assert printed["total"] == printed["carry"] and printed["bounces"] == "0"  # --no-roll: it stops where it lands
    # moist air at 990 hPa and 15 C: rho = p_d / (R_d T) + p_v / (R_v T), p_v = 60 % of Tetens' saturation
    # pressure (Murray 1967); the code's saturation formula may differ by 0.1 %, i.e. 1e-5 of rho
    saturation = 610.78 * 10 ** (7.5 * 15.0 / (15.0 + 237.3))
    vapour, kelvin = 0.6 * saturation, 288.15
    density = (99000.0 - vapour) / (287.058 * kelvin) + vapour / (461.495 * kelvin)
    assert float(printed["air density"]) == pytest.approx(density, abs=1e-4)
    # aimed 2 deg right, curving left: the lateral at landing is left of the line it was aimed along
    aimed = ball_flight(70.0, 12.0, 2800.0, launch_direction_deg=2.0, air=air, ground=Ground(roll=False))
    assert flight.lateral_m < aimed.lateral_m and aimed.lateral_m > 0
    frame, expected = pd.read_csv(table, index_col=0), flight.to_pandas()
    assert list(frame.columns) == list(expected.columns) and len(frame) == len(expected) > 10
    assert np.allclose(frame.to_numpy(float), expected.to_numpy(float), rtol=1e-14, atol=0, equal_nan=True)


# -- explore ----------------------------------------------------------------------------------------


@pytest.mark.cli("explore", "explore --port", "explore --host", "explore --no-browser", "explore --preset")
def test_explore_serves_where_it_is_told_and_refuses_what_it_cannot(invoke, monkeypatch):
    import socket
    import subprocess
    import sys

    # a real server on the loopback address by name, on a free port: it says where it listens
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = [sys.executable, "-m", "golfswing", "explore", "--host", "localhost", "--port", str(port),
               "--no-browser", "--preset", "driver"]  # fmt: skip
    server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert server.stdout is not None
        assert server.stdout.readline() == f"golfswing explorer: http://localhost:{port}/ (Ctrl-C stops it)\n"
    finally:
        server.terminate()
        server.wait(timeout=30)
    # what it cannot serve is a one-line error before anything listens
    unknown = invoke("explore", "--preset", "drivr", "--no-browser")
    assert unknown.code == 2 and "drivr" in unknown.stderr and len(unknown.stderr.splitlines()) == 1
    bad_port = invoke("explore", "--port", "70000", "--no-browser")
    assert bad_port.code == 2 and "--port 70000: expected a port number" in bad_port.stderr
    # the defaults the help promises: the loopback address, port 5006, a browser tab, the Lampsa driver
    asked = []
    monkeypatch.setattr("golfswing.api.explore", lambda **options: asked.append(options))
    assert invoke("explore").code == 0
    assert asked == [{"port": 5006, "host": "127.0.0.1", "open_browser": True, "preset": "lampsa-driver"}]


# -- study ------------------------------------------------------------------------------------------

QUICK_STUDY = """
[study]
name = "cli-quick"
preset = "lampsa-driver"
design = "random"
samples = 8
seed = 3
chunk_size = 4

[factors.golfer]
arm_mass_kg = { distribution = "truncated", mean = 8.0, sd = 1.2, low = 5.5, high = 11.5 }
shoulder_torque_Nm = { distribution = "lognormal", median = 85.0, sigma = 0.2 }
"""


@pytest.mark.cli("study", "study list", "study show", "study show NAME")
def test_study_list_and_show_print_the_shipped_studies(invoke, tmp_path):
    from golfswing.analysis.study import load_spec, study_names, study_toml

    listed = invoke("study", "list")
    assert listed.code == 0
    assert listed.stdout.splitlines() == [f"{n:<16} {load_spec(n).description}" for n in study_names()]
    name = study_names()[0]
    shown = invoke("study", "show", name)
    assert shown.code == 0 and shown.stdout == study_toml(name)
    path = tmp_path / "mine.toml"
    path.write_text(shown.stdout)
    assert load_spec(path) == load_spec(name)


@pytest.mark.cli(
    "study run", "study run SPEC", "study run --out", "study run --workers", "study run --sample", "study run --json",
    "study run --plot", "study run --quiet",
)  # fmt: skip
def test_study_run_json_plot_and_text_are_the_runs(invoke, tmp_path):
    from golfswing.analysis.study import StudyResult, run_study

    spec = tmp_path / "quick.toml"
    spec.write_text(QUICK_STUDY)
    out, plot = tmp_path / "run", tmp_path / "study.png"
    done = invoke("study", "run", spec, "--out", out, "--workers", "1", "--sample", "6", "--json", "--plot", plot,
                  "--quiet")  # fmt: skip
    assert done.code == 0 and done.stderr == ""
    printed = json.loads(done.stdout)
    assert (printed["swings"], printed["chunks"], printed["failed"], printed["sample_limit"]) == (6, 2, 0, 6)
    assert printed["finished_chunks"] == 2 and printed["computed_swings"] == 6 and printed["reused_chunks"] == 0
    assert printed["engine"]["name"] == "local" and printed["engine"]["workers"] == 1
    assert printed == json.loads((out / "summary.json").read_text())
    # the same rows as the Python call with the same arguments
    rows = StudyResult.load(out).to_pandas()
    pd.testing.assert_frame_equal(rows, run_study(spec, tmp_path / "api", workers=1, sample=6).to_pandas())
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the text summary, with the log on stderr unless --quiet; the rerun reuses both chunks
    again = invoke("study", spec, "--out", out, "--workers", "1", "--sample", "6")
    assert again.code == 0 and again.stderr != ""
    result = StudyResult.load(out)
    first = again.stdout.splitlines()[0]
    assert first == f"study cli-quick: 6 swings in 2 chunks, 0 failed, out {out}" and result.swings == 6
    assert "(2 chunks reused)" in again.stdout
    # the library names its arguments (out_dir, workers); the command says its options instead
    other = invoke("study", spec, "--out", out, "--workers", "1", "--sample", "5")
    assert other.code == 2 and other.stderr.startswith(f"golfswing: error: --out {out}: holds the results of another")
    holds = f"out_dir {out}: holds the results of another study (cli-quick, 6 rows; sample limit 6); give another"
    with pytest.raises(ParameterError, match="^" + re.escape(holds) + " folder or remove it$"):
        run_study(spec, out, workers=1, sample=5)
    both = invoke("study", spec, "--out", tmp_path / "x", "--workers", "1", "--scheduler", "tcp://127.0.0.1:9")
    assert both.code == 2 and both.stderr.startswith("golfswing: error: --workers: for local processes; the Dask")
    with pytest.raises(ParameterError, match=r"^sample: expected a whole number of at least 1, got 0$"):
        run_study(spec, tmp_path / "y", sample=0)


@pytest.mark.cli("study run --scheduler")
def test_study_runs_on_the_dask_scheduler_named(invoke, tmp_path):
    from distributed import LocalCluster

    from golfswing.analysis.study import run_study

    spec = tmp_path / "quick.toml"
    spec.write_text(QUICK_STUDY)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:  # fmt: skip
        done = invoke("study", "run", spec, "--out", tmp_path / "dask", "--scheduler", cluster.scheduler_address,
                      "--sample", "4", "--json")  # fmt: skip
    assert done.code == 0, done.stderr
    printed = json.loads(done.stdout)
    assert printed["engine"]["name"] == "dask" and printed["swings"] == 4
    local = run_study(spec, tmp_path / "local", workers=1, sample=4)
    assert printed["analysis"] == json.loads(dumps(local.to_dict()))["analysis"]
