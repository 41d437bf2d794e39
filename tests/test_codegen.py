"""The committed generated modules are exactly what the sympy derivations print today.

Quick check (every run): the hashes of the derivation's sources and of every
generated file equal the committed ``MANIFEST.json`` -- no generated file was
edited by hand and no derivation changed without regenerating.  Slow check:
every file is regenerated (about 15-30 s of sympy) and compared verbatim.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from golfswing.models.derivation import planar_models
from golfswing.models.derivation.codegen import GENERATED_DIR, MANIFEST, MODULE_SUFFIXES, committed_texts, manifest
from golfswing.models.generated import compiled_equations, generate_in_memory, load, load_flexible

REGENERATE = "regenerate with `python -m golfswing.models.derivation`"


def committed_files() -> dict[str, str]:
    return {
        path.name: path.read_text()
        for suffix in MODULE_SUFFIXES
        for path in sorted(GENERATED_DIR.glob(f"*{suffix}.py"))
    }


def test_every_model_has_committed_numba_casadi_and_kernel_modules():
    names = {f"{stem}{suffix}.py" for stem in planar_models() for suffix in MODULE_SUFFIXES}
    assert {"rigid_kernel.py", "flexible_m1_kernel.py"} <= names
    assert names == set(committed_files()), REGENERATE
    for text in committed_files().values():
        assert "GENERATED, DO NOT EDIT" in text.splitlines()[0]


def test_manifest_matches_the_sources_and_the_committed_files():
    recorded = json.loads(MANIFEST.read_text())
    now = manifest(committed_files())
    assert now["sources"] == recorded["sources"], f"the derivation changed: {REGENERATE}"
    assert now["files"] == recorded["files"], f"a generated file was edited: {REGENERATE}"


@pytest.mark.slow
def test_regenerating_gives_the_committed_text():
    texts = committed_texts()
    committed = committed_files()
    assert set(texts) == set(committed), REGENERATE
    for name, text in texts.items():
        assert text == committed[name], f"{name}: {REGENERATE}"
    # the sources' hashes are the quick test's to check (above): on mutmut's copy of the tree they are the hashes
    # of its rewritten sources, and this test, the only one that reads the generator's output, must run there
    assert json.loads(MANIFEST.read_text())["files"] == manifest(texts)["files"], REGENERATE


def test_a_mode_count_without_a_committed_module_is_generated_on_the_fly():
    fresh, committed = generate_in_memory(1), load_flexible(1)
    with compiled_equations():
        assert committed is load("flexible_m1")  # the flexible model always runs compiled
    assert fresh.PARAMETER_NAMES == committed.PARAMETER_NAMES
    rng = np.random.default_rng(3)
    p = rng.uniform(0.1, 1.0, len(fresh.PARAMETER_NAMES))
    q, qd = rng.normal(size=3), rng.normal(size=3)
    out = [(np.empty((3, 3)), np.empty(3)) for _ in range(2)]
    fresh.eom(q, qd, p, *out[0])
    committed.eom(q, qd, p, *out[1])
    assert np.array_equal(out[0][0], out[1][0]) and np.array_equal(out[0][1], out[1][1])


def test_the_kernel_caches_go_when_the_bodies_they_compile_in_change(tmp_path):
    """numba keys a cache to the caller's file: an edit of the generic bodies must not leave stale kernels."""
    from golfswing.models.generated import refresh_kernel_caches

    body, cache = tmp_path / "binding.py", tmp_path / "__pycache__"
    body.write_text("def _rhs(): pass\n")
    cache.mkdir()
    stale = [cache / "rigid_kernel.run-46.py311.nbi", cache / "rigid_kernel.run-46.py311.1.nbc"]
    other = cache / "rigid_eom.solve-12.py311.nbi"
    for path in (*stale, other):
        path.write_text("machine code")
    assert refresh_kernel_caches([body], cache) == sorted(stale)  # no hash yet: made by unknown bodies
    assert other.exists() and not any(path.exists() for path in stale)
    stale[0].write_text("compiled again")
    assert refresh_kernel_caches([body], cache) == []  # the same bodies: kept
    body.write_text("def _rhs(): return 1\n")
    assert refresh_kernel_caches([body], cache) == [stale[0]]


@pytest.mark.parametrize("n_modes", [1, 2, 3])
def test_the_kernels_form_of_the_flexible_solve_is_the_same_equations(n_modes):
    """kernel_solve (forces collected by the rates' products and by trig, for the compiled kernel) against solve.

    The same M q'' = f + B u to rounding, free and with the wrist held, at states far from the swing's
    (rates of 30 rad/s, bent shaft, a torque on every actuator and an extra force on every coordinate).
    """
    from golfswing import load_preset
    from golfswing.models.flexible import FlexibleSwingModel

    equations = load_flexible(n_modes)
    p = FlexibleSwingModel(load_preset("driver"), n_modes).p
    n = 2 + n_modes
    rng = np.random.default_rng(n_modes)
    worst = 0.0
    for _ in range(20):
        q = np.concatenate([rng.uniform(-3.0, 3.0, 2), rng.uniform(-0.05, 0.05, n_modes)])
        qd = np.concatenate([rng.uniform(-30.0, 30.0, 2), rng.uniform(-5.0, 5.0, n_modes)])
        u, extra = rng.uniform(-100.0, 100.0, 2), rng.uniform(-10.0, 10.0, n)
        for held in (np.zeros(n, dtype=bool), np.arange(n) == 1):
            reference = np.concatenate(equations.solve(q, qd, p, u, held, extra))
            kernel = np.concatenate(equations.kernel_solve(q, qd, p, u, held, extra))
            worst = max(worst, float(np.max(np.abs(kernel - reference)) / np.max(np.abs(reference))))
    # measured 2.1e-12 (2 modes) at these extreme states, where solve itself is 4.3e-13 off a 40-digit solve
    assert worst <= 1e-11
