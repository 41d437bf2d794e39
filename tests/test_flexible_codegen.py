"""The committed generated modules are exactly what the sympy derivation prints today."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from golfswing.models.derivation.codegen import COMMITTED_MODES, GENERATED_DIR, generate, module_name
from golfswing.models.generated import generate_in_memory, load


@pytest.mark.parametrize("n_modes", COMMITTED_MODES)
def test_regenerating_gives_the_committed_text(n_modes):
    committed = Path(GENERATED_DIR / f"{module_name(n_modes)}.py").read_text()
    assert generate(n_modes) == committed, "regenerate with `python -m golfswing.models.derivation`"


def test_a_mode_count_without_a_committed_module_is_generated_on_the_fly():
    fresh, committed = generate_in_memory(1), load(1)
    assert fresh.PARAMETER_NAMES == committed.PARAMETER_NAMES
    rng = np.random.default_rng(3)
    p = rng.uniform(0.1, 1.0, len(fresh.PARAMETER_NAMES))
    q, qd = rng.normal(size=3), rng.normal(size=3)
    out = [(np.empty((3, 3)), np.empty(3)) for _ in range(2)]
    fresh.eom(q, qd, p, *out[0])
    committed.eom(q, qd, p, *out[1])
    assert np.array_equal(out[0][0], out[1][0]) and np.array_equal(out[0][1], out[1][1])
