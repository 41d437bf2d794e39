"""Numeric code generated from the sympy derivation (never edit by hand).

``load(n_modes)`` returns the module for that many shaft modes: the committed
``flexible_eom_m{N}`` when it exists, otherwise one generated now and kept in
memory for the rest of the process (a few seconds of sympy and numba per new
mode count).
"""

from __future__ import annotations

import importlib
import types
from functools import cache


@cache
def load(n_modes: int) -> types.ModuleType:
    """The generated module for ``n_modes`` modes."""
    try:
        return importlib.import_module(f"golfswing.models.generated.flexible_eom_m{n_modes}")
    except ModuleNotFoundError:
        return generate_in_memory(n_modes)


def generate_in_memory(n_modes: int) -> types.ModuleType:
    """Derive, print and compile the module for ``n_modes`` now, without writing a file."""
    from golfswing.models.derivation.codegen import generate, module_name

    module = types.ModuleType(module_name(n_modes))
    module.__file__ = f"<generated {module_name(n_modes)}>"
    text = generate(n_modes).replace("@numba.njit(cache=True)", "@numba.njit")  # no file to cache against
    exec(compile(text, module.__file__, "exec"), module.__dict__)
    return module
