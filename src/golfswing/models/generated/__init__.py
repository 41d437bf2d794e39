"""Numeric code generated from the sympy derivations (never edit by hand).

For every model description ``<name>`` (see :mod:`golfswing.models.derivation`)
three modules are committed: ``<name>_eom`` (numba functions),
``<name>_casadi`` (CasADi expressions) and ``<name>_kernel`` (the compiled
engine's entry points for the model).  :func:`load` gives the first as plain
Python (or compiled, inside :func:`compiled_equations`), :func:`load_casadi` the second,
:func:`load_kernel` the third; :func:`load_flexible` returns the flexible-shaft module for any
number of modes, generating the ones without a committed module on the fly
and keeping them in memory for the rest of the process (a few seconds of
sympy and numba per new mode count).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import threading
import types
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from pathlib import Path
from typing import Any

#: The form :func:`load` gives the models' reference path, per thread: "python" (the default) or "numba".
_reference_form = threading.local()


@contextmanager
def compiled_equations() -> Iterator[None]:
    """Models built inside call the numba-compiled form of their generated functions.

    By default the reference path runs the rigid-body models' generated text as
    plain Python (its ``numba.njit`` decorators made no-ops): one swing costs
    ~15 ms more than compiled, while importing numba and loading its cached
    machine code costs about 0.5 s, so a single swing from the shell or a few
    hundred in a session are faster this way.  A server or loop that simulates
    thousands of rigid swings on the reference path may opt in here (for the
    calling thread; the explorer's worker does).  The two
    forms agree to a few ulps (floating-point contraction); the compiled
    kernels (:mod:`golfswing.simulation.fast_rigid`) always use numba, and so
    does the flexible model.
    """
    before = getattr(_reference_form, "form", "python")
    _reference_form.form = "numba"
    try:
        yield
    finally:
        _reference_form.form = before


def load(name: str) -> types.ModuleType:
    """The generated module of model ``name`` (``rigid``, ...) in the current form."""
    compiled = getattr(_reference_form, "form", "python") == "numba"
    return _load_numba(name) if compiled else _load_plain(name)


@cache
def _load_numba(name: str) -> types.ModuleType:
    return importlib.import_module(f"{__name__}.{name}_eom")


class _NoNumba:
    """Stands in for numba in a plain-Python module: ``numba.njit(...)`` leaves a function as it is."""

    @staticmethod
    def njit(*args: Any, **options: Any) -> Any:
        if len(args) == 1 and callable(args[0]) and not options:
            return args[0]
        return lambda function: function


@cache
def _load_plain(name: str) -> types.ModuleType:
    spec = importlib.util.find_spec(f"{__name__}.{name}_eom")
    if spec is None or spec.origin is None:
        raise ModuleNotFoundError(f"no generated module for {name!r}")
    text = Path(spec.origin).read_text()
    if "\nimport numba\n" not in text:
        raise ImportError(f"{spec.origin}: not a generated numba module")
    module = types.ModuleType(f"{__name__}.{name}_plain")
    module.__file__ = spec.origin
    module.__dict__["numba"] = _NoNumba
    exec(compile(text.replace("\nimport numba\n", "\n", 1), spec.origin, "exec"), module.__dict__)
    return module


@cache
def load_casadi(name: str) -> types.ModuleType:
    """The CasADi module of model ``name``."""
    return importlib.import_module(f"{__name__}.{name}_casadi")


@cache
def load_kernel(name: str) -> types.ModuleType:
    """The compiled engine's entry points (``rhs``, ``event``, ``run``) bound to model ``name``.

    Raises ModuleNotFoundError for a model without a committed kernel module (a flexible
    mode count generated on the fly).
    """
    _refresh_kernel_caches()
    return importlib.import_module(f"{__name__}.{name}_kernel")


#: The hand-written numba sources (relative to the package) the kernel modules compile into themselves.
KERNEL_BODIES = ("simulation/flexible_binding.py", "simulation/engine/dop853.py")


@cache
def _refresh_kernel_caches() -> None:
    package = Path(__file__).resolve().parent.parent.parent
    refresh_kernel_caches([package / name for name in KERNEL_BODIES], Path(__file__).resolve().parent / "__pycache__")


def refresh_kernel_caches(sources: list[Path], cache_dir: Path) -> list[Path]:
    """Drop numba's caches of the ``*_kernel`` modules in ``cache_dir`` when ``sources`` changed since they were made.

    numba keys a cache to the compiled function's own file only, so an edit of the generic bodies or
    of the engine would otherwise leave the kernels' old machine code in use.  A hash of the sources
    is kept beside the caches (``kernel-bodies.sha256``); returns the files removed.
    """
    digest = hashlib.sha256(b"".join(path.read_bytes() for path in sources)).hexdigest()
    stamp = cache_dir / "kernel-bodies.sha256"
    try:
        if stamp.read_text() == digest:
            return []
    except OSError:
        pass
    removed = []
    for path in sorted(cache_dir.glob("*_kernel.*.nb[ic]")):
        path.unlink(missing_ok=True)
        removed.append(path)
    try:
        cache_dir.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # a read-only installation: numba cannot cache there either
        pass
    return removed


def flexible_module_stem(n_modes: int, full: bool = False) -> str:
    """Name of the flexible model's generated modules for ``n_modes`` modes (``flexible_m2`` -> ``flexible_m2_eom``;
    the full kinetic energy's ``flexible_full_m2``).  Here, not in the derivation, so that loading a committed
    module does not import sympy."""
    return f"flexible_{'full_' if full else ''}m{n_modes}"


@cache
def load_flexible(n_modes: int, full: bool = False) -> types.ModuleType:
    """The numba module of the flexible-shaft model with ``n_modes`` modes (``full``: every order of the
    kinetic energy)."""
    try:
        return _load_numba(flexible_module_stem(n_modes, full))
    except ModuleNotFoundError:
        return generate_in_memory(n_modes, full)


def generate_in_memory(n_modes: int, full: bool = False) -> types.ModuleType:
    """Derive, print and compile the flexible-shaft module for ``n_modes`` now, without writing a file."""
    from golfswing.models.derivation.codegen import numba_module, numba_module_name
    from golfswing.models.derivation.flexible import derive_modes

    name = numba_module_name(flexible_module_stem(n_modes, full))
    module = types.ModuleType(name)
    module.__file__ = f"<generated {name}>"
    text = numba_module(derive_modes(n_modes, full))
    text = text.replace("numba.njit(cache=True, ", "numba.njit(").replace(
        "numba.njit(cache=True)", "numba.njit"
    )  # no file
    exec(compile(text, module.__file__, "exec"), module.__dict__)
    return module


def clear_numba_cache() -> list[Path]:
    """Delete numba's cached machine code of the whole package (after the generated modules changed).

    numba keys a function's cache to its own source file only, so a compiled caller (the Chapter 2
    kernel) would otherwise keep the old equations it inlined.
    """
    root = Path(__file__).resolve().parent.parent.parent
    removed = []
    for path in sorted(root.glob("**/__pycache__/*.nb[ic]")):
        path.unlink()
        removed.append(path)
    return removed
