"""Study specs: validation like presets, round trips, seeded deterministic designs, the per-row evaluator."""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pandas as pd
import pytest

from golfswing.analysis.study import Design, apply_factors, evaluate_chunk, load_spec, spec_from_mapping, study_names
from golfswing.analysis.study.evaluate import evaluate_row
from golfswing.errors import ParameterError
from golfswing.models import FlexibleSwingModel, RigidDoublePendulum
from golfswing.params import load_preset
from golfswing.reproduction.dissertation import load_chapter_data

RIGID_GRID = """
[study]
name = "tiny"
preset = "lampsa-driver"
design = "grid"
chunk_size = 4

[factors.golfer]
shoulder_torque_Nm = { values = [90.0, 110.0] }

[factors.arm]
mass_kg = { start = 6.0, stop = 8.0, step = 1.0 }
"""

RANDOM = """
[study]
name = "pop"
preset = "lampsa-driver"
design = "random"
samples = 7
seed = 3
chunk_size = 5

[factors.golfer]
arm_mass_kg = { distribution = "truncated", mean = 8.0, sd = 1.2, low = 6.0, high = 10.0 }
shoulder_torque_Nm = { distribution = "lognormal", median = 85.0, sigma = 0.2 }

[factors.club]
head_mass_kg = { values = [0.195, 0.205] }
"""


def spec_of(text: str):
    return spec_from_mapping(tomllib.loads(text), source="spec.toml")


def with_line(text: str, section: str, line: str) -> str:
    return text.replace(f"[{section}]\n", f"[{section}]\n{line}\n", 1)


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        (with_line(RIGID_GRID, "study", "wind_m_s = 3"), ("study.wind_m_s", "unknown key")),
        (RIGID_GRID + "\n[extra]\n", ("extra", "unknown key")),
        (RIGID_GRID.replace("[factors.arm]", "[factors.arms]"), ("factors.arms.mass_kg", "unknown section")),
        (RIGID_GRID.replace("mass_kg = {", "weight_kg = {"), ("factors.arm.weight_kg", "unknown key of [arm]")),
        (RIGID_GRID.replace("shoulder_torque_Nm = {", "strength = {"), ("factors.golfer.strength", "golfer")),
        (RANDOM.replace('"lognormal"', '"cauchy"'), ("shoulder_torque_Nm.distribution", "cauchy")),
        (RANDOM.replace("median = 85.0, ", ""), ("shoulder_torque_Nm.median", "missing")),
        (RANDOM.replace("sd = 1.2", "sd = -1.2"), ("arm_mass_kg.sd", "positive")),
        (RANDOM.replace("sigma = 0.2", "sigma = 0.0"), ("shoulder_torque_Nm.sigma", "positive")),
        (RANDOM.replace("high = 10.0", "high = 5.0"), ("arm_mass_kg.high", "exceed low")),
        (RANDOM.replace("sigma = 0.2", "sigma = 0.2, mean = 3.0"), ("shoulder_torque_Nm.mean", "unknown key")),
        (RIGID_GRID.replace("step = 1.0", "step = 0.0"), ("mass_kg.step", "positive")),
        (RIGID_GRID.replace("stop = 8.0", "stop = 5.0"), ("mass_kg.stop", "below start")),
        (RIGID_GRID.replace("[90.0, 110.0]", "[]"), ("shoulder_torque_Nm.values", "non-empty")),
        (RIGID_GRID.replace("[90.0, 110.0]", '[90.0, "strong"]'), ("shoulder_torque_Nm.values[1]", "number")),
        (RIGID_GRID.split("[factors.golfer]")[0], ("factors", "empty design")),
        (RIGID_GRID.replace('design = "grid"', 'design = "grid"\nsamples = 3'), ("study.samples", "random")),
        (RANDOM.replace('design = "random"', 'design = "grid"').replace("samples = 7\n", ""),
         ("arm_mass_kg", "random")),
        (RANDOM.replace("samples = 7\n", ""), ("study.samples", "missing")),
        (RANDOM.replace("samples = 7", "samples = 0"), ("study.samples", "at least 1")),
        (RIGID_GRID.replace('design = "grid"', 'design = "random"\nsamples = 3'), ("factors", "distribution")),
        (RIGID_GRID.replace('design = "grid"', 'design = "latin"'), ("study.design", "latin")),
        (with_line(RIGID_GRID, "study", 'model = "flexible"'), ("study.model", "rigid")),
        (with_line(RIGID_GRID, "study", 'outputs = ["head_speed", "shaft"]'), ("study.outputs", "flexible")),
        (RIGID_GRID + '\n[analysis]\nbest_of = "arm.mass_kg"\nobjective = "carry_m"\n',
         ("analysis.objective", "carry_m")),
        (RIGID_GRID + '\n[analysis]\nbest_of = "arm.mass_kg"\nalso = ["spin"]\n', ("analysis.also[0]", "spin")),
        (with_line(RIGID_GRID, "study", 'outputs = ["spin"]'), ("study.outputs[0]", "spin")),
        (with_line(RIGID_GRID, "study", 'backend = "gpu"'), ("study.backend", "gpu")),
        (with_line(RIGID_GRID, "study", "chunk_size = 0").replace("chunk_size = 4\n", ""),
         ("study.chunk_size", "at least 1")),
        (RIGID_GRID.replace('preset = "lampsa-driver"', 'preset = "nope"'), ("study.preset", "no such preset")),
        (RIGID_GRID + '\n[wrist]\naction = "AW"\n', ("wrist", "onset")),
        (RIGID_GRID + '\n[wrist]\naction = "NW"\nrelease_deg = 170\n', ("wrist", "release", "NW")),
        (RIGID_GRID + '\n[wrist]\naction = "sweep"\n', ("wrist.wrist_torque_Nm", "positive")),
        (RIGID_GRID + '\n[wrist]\naction = "sweep"\nwrist_torque_Nm = 15\nactions = ["XW"]\n',
         ("wrist.actions[0]", "XW")),
        (RIGID_GRID + '\n[wrist]\naction = "sweep"\nwrist_torque_Nm = 15\nonset_deg = 200\n',
         ("wrist.onset_deg", "sweep")),
        (RIGID_GRID + '\n[analysis]\nbest_of = "golfer.arm_mass_kg"\n', ("analysis.best_of", "not a list")),
        (RIGID_GRID + '\n[analysis]\nobjective = "head_speed_m_s"\n', ("analysis.best_of", "missing")),
    ],
)  # fmt: skip
def test_bad_specs_name_the_key(text, fragments):
    with pytest.raises(ParameterError) as info:
        spec_of(text)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("spec.toml: ")
    for fragment in fragments:
        assert fragment in message, message


def test_a_params_file_is_read_relative_to_the_spec_and_kept_as_a_file(tmp_path):
    from golfswing.params import preset_toml

    (tmp_path / "mine.toml").write_text(preset_toml("lampsa-driver").replace("mass_kg = 0.394", "mass_kg = 0.41"))
    text = RIGID_GRID.replace('preset = "lampsa-driver"', 'params = "mine.toml"')
    spec = spec_from_mapping(tomllib.loads(text), source=str(tmp_path / "tiny.toml"))
    assert spec.base_is_file and spec.base == str(tmp_path / "mine.toml")
    assert spec.base_params().club.mass_kg == 0.41
    assert spec.to_mapping()["study"]["params"] == spec.base


def test_the_knee_is_where_the_curve_first_reaches_its_threshold():
    from golfswing.analysis.study.summarize import _knee

    x, y = np.array([0.0, 1.0, 2.0, 3.0]), np.array([0.0, 1.0, 2.0, 4.0])
    assert [_knee(x, y, threshold) for threshold in (-1.0, 0.5, 2.0, 3.0)] == [0.0, 0.5, 2.0, 2.5]


def test_sweep_needs_a_model_with_the_chapter2_grid():
    text = RIGID_GRID.replace('preset = "lampsa-driver"', 'preset = "ch4-golfer"')
    text = text.replace("[factors.arm]\nmass_kg = { start = 6.0, stop = 8.0, step = 1.0 }", "")
    with pytest.raises(ParameterError, match=r"wrist.action: the Chapter 2 sweep"):
        spec_of(text + '\n[wrist]\naction = "sweep"\nwrist_torque_Nm = 15\n')


def test_cli_bad_spec_is_one_line_exit_2(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(RANDOM.replace('"lognormal"', '"cauchy"'))
    done = cli("study", str(path), "--out", str(tmp_path / "out"))
    assert done.code == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr
    assert "factors.golfer.shoulder_torque_Nm.distribution" in lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("name", ["shaft-fitting", "wrist-strategy"])
def test_shown_study_reads_back_to_the_same_spec(cli, tmp_path, name):
    done = cli("study", "show", name)
    assert done.code == 0
    path = tmp_path / f"{name}.toml"
    path.write_text(done.stdout)
    assert load_spec(path) == load_spec(name)
    shipped = load_spec(name)
    assert spec_from_mapping(tomllib.loads(shipped.to_toml())) == shipped


def test_shipped_studies_are_as_the_issue_asks():
    assert {"shaft-fitting", "wrist-strategy"} <= set(study_names())
    shaft = load_spec("shaft-fitting")
    assert shaft.model == "flexible" and shaft.samples >= 1000
    assert {f.name for f in shaft.random_factors} == {
        "golfer.arm_mass_kg",
        "golfer.arm_length_m",
        "golfer.shoulder_torque_Nm",
    }
    ei = next(f for f in shaft.factors if f.name == "shaft.flexural_rigidity_N_m2")
    assert ei.values[0] == 20.0 and ei.values[-1] == 70.0
    wrist = load_spec("wrist-strategy")
    assert wrist.wrist.is_sweep and "PAW" in wrist.wrist.actions


def test_grid_rows_are_the_full_factorial_last_factor_fastest():
    design = Design(spec_of(RIGID_GRID))
    rows = design.rows(0, design.n_rows)
    assert design.n_rows == 6
    assert list(rows["golfer.shoulder_torque_Nm"]) == [90.0] * 3 + [110.0] * 3
    assert list(rows["arm.mass_kg"]) == [6.0, 7.0, 8.0] * 2
    assert [c.size for c in design.chunks()] == [4, 2]


def test_a_pool_whose_workers_keep_dying_gives_up_after_its_retries(monkeypatch):
    from concurrent.futures import Future
    from concurrent.futures.process import BrokenProcessPool

    from golfswing.analysis.study import run as study_run

    pools = []

    class DyingPool:  # every chunk's worker dies: the pool is broken at once
        def __init__(self, max_workers: int, initializer: object) -> None:
            pools.append(max_workers)

        def submit(self, *_: object) -> Future:
            future: Future = Future()
            future.set_exception(BrokenProcessPool("a worker died"))
            return future

        def shutdown(self, wait: bool = True, cancel_futures: bool = False) -> None:
            pass

    monkeypatch.setattr("concurrent.futures.ProcessPoolExecutor", DyingPool)
    spec = spec_of(RIGID_GRID)
    with pytest.raises(
        study_run.StudyIncomplete, match=r"^2 chunks not evaluated: worker processes died 3 times; rerun to resume$"
    ):
        list(study_run._local_results(spec, Design(spec).chunks(), workers=2, retries=2))
    assert pools == [2, 2, 2]  # the first pool and one per retry


def test_a_registered_backend_is_chosen_by_its_priority_or_by_name(monkeypatch):
    from golfswing.actuation.wrist import NaturalRelease
    from golfswing.analysis.study import evaluate as ev

    monkeypatch.setattr(ev, "_BACKENDS", dict(ev._BACKENDS))  # the shipped ones, left as they were
    params, wrist = load_preset("lampsa-driver"), NaturalRelease()
    assert ev.select_backend(params, wrist, "maximum", ("head_speed",), "auto").name == "chapter2-kernel"
    mine = ev.SwingBackend("mine", lambda *_: True, ev._reference_evaluate, priority=99)
    ev.register_backend(mine)
    assert ev.backend_names() == ["mine", "flexible-kernel", "chapter2-kernel", "reference"]
    assert ev.select_backend(params, wrist, "maximum", ("head_speed",), "auto") is mine
    assert ev.select_backend(params, wrist, "maximum", ("head_speed",), "reference").name == "reference"


def test_rows_do_not_depend_on_chunking_or_sampling():
    spec = spec_of(RANDOM)
    design = Design(spec)
    whole = pd.DataFrame(design.rows(0, design.n_rows))
    for size in (1, 3, 5, 14):
        chunked = Design(spec_of(RANDOM.replace("chunk_size = 5", f"chunk_size = {size}")))
        parts = [pd.DataFrame(chunked.rows(c.start, c.stop)) for c in chunked.chunks()]
        pd.testing.assert_frame_equal(pd.concat(parts, ignore_index=True), whole)
    sampled = Design(spec.sampled(3))
    assert sampled.n_rows == 3 * 2
    head = pd.DataFrame(sampled.rows(0, sampled.n_rows))
    pd.testing.assert_frame_equal(head, whole.iloc[:6])
    grid = Design(spec_of(RIGID_GRID).sampled(3))
    picked = pd.DataFrame(grid.rows(0, grid.n_rows))
    full = pd.DataFrame(Design(spec_of(RIGID_GRID)).rows(0, 6)).set_index("row")
    pd.testing.assert_frame_equal(picked.set_index("row"), full.loc[picked["row"]])
    assert list(picked["row"]) == [0, 2, 4]


def test_seed_changes_the_draws_and_chunk_keys_follow_the_spec():
    a, b = Design(spec_of(RANDOM)), Design(spec_of(RANDOM.replace("seed = 3", "seed = 4")))
    assert not np.array_equal(a.rows(0, 14)["golfer.arm_mass_kg"], b.rows(0, 14)["golfer.arm_mass_kg"])
    assert [c.key for c in a.chunks()] == [c.key for c in Design(spec_of(RANDOM)).chunks()]
    assert a.chunks()[0].key != b.chunks()[0].key
    assert Design(spec_of(RANDOM).sampled(3)).chunks()[0].key != a.chunks()[0].key


def test_distributions_have_their_moments_and_bounds():
    text = """
[study]
name = "moments"
preset = "lampsa-driver"
design = "random"
samples = 4000
seed = 11

[factors.golfer]
arm_mass_kg = { distribution = "truncated", mean = 8.0, sd = 1.0, low = 7.0, high = 12.0 }
arm_length_m = { distribution = "uniform", low = 0.5, high = 0.7 }
shoulder_torque_Nm = { distribution = "lognormal", median = 85.0, sigma = 0.2 }

[factors.club]
mass_kg = { distribution = "normal", mean = 0.4, sd = 0.01 }
"""
    design = Design(spec_of(text))
    rows = design.rows(0, design.n_rows)
    n = design.n_rows
    mass = rows["golfer.arm_mass_kg"]
    assert mass.min() >= 7.0 and mass.max() <= 12.0
    # a normal(8, 1) cut at 7 (one SD below) and 12 has mean 8 + phi(-1)/(1 - Phi(-1)) = 8.2876
    assert abs(mass.mean() - 8.2876) < 4 * 0.8 / math.sqrt(n)
    length = rows["golfer.arm_length_m"]
    assert length.min() >= 0.5 and length.max() <= 0.7 and abs(length.mean() - 0.6) < 4 * 0.0577 / math.sqrt(n)
    log_torque = np.log(rows["golfer.shoulder_torque_Nm"])
    assert abs(np.median(rows["golfer.shoulder_torque_Nm"]) - 85.0) < 1.5
    assert abs(log_torque.std() - 0.2) < 0.01
    club = rows["club.mass_kg"]
    assert abs(club.mean() - 0.4) < 4 * 0.01 / math.sqrt(n) and abs(club.std() - 0.01) < 5e-4


def test_golfer_factors_rescale_the_arm_as_a_body_of_the_same_shape(lampsa):
    changed = apply_factors(lampsa, {"golfer.arm_mass_kg": 2 * 7.312, "golfer.arm_length_m": 0.615 / 2})
    assert changed.arm.mass_kg == pytest.approx(2 * 7.312)
    assert changed.arm.inertia_about_shoulder_kg_m2 == pytest.approx(1.15 * 2 / 4)
    assert changed.arm.com_from_shoulder_m == pytest.approx(0.326 / 2)
    assert apply_factors(lampsa, {"golfer.shoulder_torque_Nm": 90.0}).setup.shoulder_torque == "90.0"
    ramp = lampsa.with_changes(setup={"shoulder_torque": "ramp:110:0.11"})
    assert apply_factors(ramp, {"golfer.shoulder_torque_Nm": 95.0}).setup.shoulder_torque == "ramp:95.0:0.11"


def test_failing_rows_keep_their_values_and_error():
    text = RIGID_GRID.replace("{ start = 6.0, stop = 8.0, step = 1.0 }", "{ values = [7.312, -1.0] }")
    spec = spec_of(text)
    design = Design(spec)
    frame = pd.concat([evaluate_chunk(spec, c) for c in design.chunks()], ignore_index=True)
    bad = frame[frame["error"] != ""]
    assert list(bad["arm.mass_kg"]) == [-1.0, -1.0]
    assert bad["error"].str.contains("ParameterError").all() and bad["error"].str.contains("mass_kg").all()
    assert bad["head_speed_m_s"].isna().all()
    good = frame[frame["error"] == ""]
    assert len(good) == 2 and np.isfinite(good["head_speed_m_s"]).all()


def test_chapter2_kernel_agrees_with_the_reference_solver():
    spec = spec_of(RIGID_GRID)
    forced = spec_of(with_line(RIGID_GRID, "study", 'backend = "reference"'))
    design = Design(spec)
    fast = pd.concat([evaluate_chunk(spec, c) for c in design.chunks()], ignore_index=True)
    slow = pd.concat([evaluate_chunk(forced, c) for c in design.chunks()], ignore_index=True)
    assert set(fast["backend"]) == {"chapter2-kernel"} and set(slow["backend"]) == {"reference"}
    assert np.allclose(fast["head_speed_m_s"], slow["head_speed_m_s"], rtol=1e-8, atol=0)
    assert np.allclose(fast["ball_position_m"], slow["ball_position_m"], rtol=0, atol=1e-8)
    for column in ("total_work_J", "arm_kinetic_J", "club_kinetic_J", "efficiency"):
        assert np.allclose(fast[column], slow[column], rtol=1e-7), column
    assert np.abs(fast["balance_residual_J"]).max() < 1e-6


def test_sweep_row_picks_paw_and_gains_what_chapter2_reports():
    text = RIGID_GRID.replace("[90.0, 110.0]", "[110.0]").replace("{ start = 6.0, stop = 8.0, step = 1.0 }", "")
    text = text.replace("[factors.arm]\nmass_kg = ", "")
    spec = spec_of(text + '\n[wrist]\naction = "sweep"\nwrist_torque_Nm = 15.0\nactions = ["PW", "AW", "PAW"]\n')
    out = evaluate_row(spec, load_preset("lampsa-driver"), {"golfer.shoulder_torque_Nm": 110.0})
    assert out["wrist_action"] == "PAW"
    # Chapter 2 at T = 15 N m: PW 1.4 %, AW 5.6 %, PAW 6.9 % over NW; PAW's v_h from the chapter's data file
    assert out["sweep_PW_gain_over_NW"] == pytest.approx(0.014, abs=0.002)
    assert out["sweep_AW_gain_over_NW"] == pytest.approx(0.056, abs=0.002)
    assert out["sweep_PAW_gain_over_NW"] == pytest.approx(0.069, abs=0.002)
    assert out["head_speed_m_s"] == pytest.approx(out["sweep_PAW_head_speed_m_s"], rel=1e-6)  # re-simulated
    paw = float(load_chapter_data("ch2").dissertation("PAW_head_speed_m_s"))  # m/s
    assert out["head_speed_m_s"] == pytest.approx(paw, rel=2e-3)


def test_rigid_equivalent_has_the_flexible_clubs_kinetic_energy():
    flexible = load_preset("driver")
    model = FlexibleSwingModel(flexible)
    rigid = RigidDoublePendulum(flexible.rigid_equivalent())
    for q, qd in (((1.7, -1.4), (3.0, -2.0)), ((3.2, -0.5), (12.0, 25.0))):
        flex_energy = sum(model.kinetic_energies(np.array([*q, 0.0, 0.0]), np.array([*qd, 0.0, 0.0])).values())
        rigid_energy = sum(rigid.kinetic_energies(np.array(q), np.array(qd)).values())
        assert flex_energy == pytest.approx(rigid_energy, rel=1e-12)
        flex_head = model.head_position(np.array([*q, 0.0, 0.0]))
        assert np.allclose(flex_head, rigid.head_position(np.array(q)), atol=1e-12)


def test_a_flexible_sweep_row_whose_impact_is_not_forward_fails_with_the_reason():
    # The Chapter 2 sweep on the driver's rigid equivalent picks PAW (release 166 deg); on the flexible shaft
    # the late release sets it ringing and the maximum criterion finds an early root with the head going back.
    text = """
[study]
name = "flex-sweep"
preset = "driver"
design = "grid"
[wrist]
action = "sweep"
wrist_torque_Nm = 8.0
actions = ["PAW"]
[factors.shaft]
flexural_rigidity_N_m2 = { values = [33.78] }
"""
    spec = spec_of(text)
    frame = evaluate_chunk(spec, Design(spec).chunks()[0])
    assert frame.loc[0, "error"].startswith("ImpactNotReached: not a forward impact")
    assert np.isnan(frame.loc[0, "head_speed_m_s"])


def test_carry_is_the_shot_of_the_swing():
    from golfswing import simulate
    from golfswing.simulation.shot import simulate_shot

    spec = spec_of(with_line(RIGID_GRID, "study", 'outputs = ["head_speed", "carry"]'))
    frame = evaluate_chunk(spec, Design(spec).chunks()[0])
    assert set(frame["backend"]) == {"reference"}  # the Chapter 2 kernel gives no shot
    params = apply_factors(load_preset("lampsa-driver"), {"golfer.shoulder_torque_Nm": 90.0, "arm.mass_kg": 6.0})
    assert frame.loc[0, "carry_m"] == pytest.approx(simulate_shot(simulate(params)).carry_m, rel=1e-12)
    assert (frame["carry_m"] > 100).all()
