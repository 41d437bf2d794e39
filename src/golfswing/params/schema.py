"""Declarative, validated parameter sections backed by frozen dataclasses.

A parameter section is a frozen dataclass whose fields carry :func:`quantity`
metadata (the key used in files, its unit, the bound it must satisfy).  The
same metadata drives loading from a mapping (TOML), validation with error
messages that name the key and file, and writing back to TOML.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any, Literal, TypeVar

from golfswing.errors import ParameterError

Bound = Literal["any", "positive", "nonnegative"]

T = TypeVar("T")


def quantity(doc: str, *, bound: Bound = "positive", default: float | None = None) -> Any:
    """Declare a numeric field; ``doc`` is shown in presets and errors."""
    metadata = {"doc": doc, "bound": bound}
    if default is None:
        return dataclasses.field(metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def flag(doc: str, *, default: bool) -> Any:
    """Declare a boolean field."""
    return dataclasses.field(default=default, metadata={"doc": doc, "bound": "bool"})


def text(doc: str, *, default: str) -> Any:
    """Declare a string field (for example a torque-profile spec)."""
    return dataclasses.field(default=default, metadata={"doc": doc, "bound": "text"})


def integer(doc: str, *, minimum: int = 1, default: int | None = None) -> Any:
    """Declare a whole-number field of at least ``minimum`` (for example a mode count)."""
    metadata = {"doc": doc, "bound": "integer", "minimum": minimum}
    if default is None:
        return dataclasses.field(metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def numbers(doc: str, *, bound: Bound = "nonnegative", default: tuple[float, ...] = ()) -> Any:
    """Declare a list of numbers (a TOML array), each satisfying ``bound``; stored as a tuple."""
    return dataclasses.field(default=default, metadata={"doc": doc, "bound": f"list:{bound}"})


def _where(source: str | None, section: str) -> str:
    prefix = f"{source}: " if source else ""
    return f"{prefix}[{section}]" if section else prefix.rstrip(": ")


def _fail(where: str, name: str, text: str) -> ParameterError:
    return ParameterError(f"{where} {name}: {text}".strip())


def _check_value(name: str, value: Any, bound: str, where: str, minimum: int = 1) -> Any:
    if bound == "integer":
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise _fail(where, name, f"expected a whole number of at least {minimum}, got {value!r}")
        return value
    if bound.startswith("list:"):
        if not isinstance(value, (list, tuple)):
            raise _fail(where, name, f"expected a list of numbers, got {value!r}")
        return tuple(_check_value(f"{name}[{k}]", v, bound[5:], where) for k, v in enumerate(value))
    if bound == "bool":
        if not isinstance(value, bool):
            raise _fail(where, name, f"expected true or false, got {value!r}")
        return value
    if bound == "text":
        if not isinstance(value, str):
            raise _fail(where, name, f"expected a string, got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _fail(where, name, f"expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise _fail(where, name, f"must be finite, got {value!r}")
    if bound == "positive" and value <= 0.0:
        raise _fail(where, name, f"must be positive, got {value!r}")
    if bound == "nonnegative" and value < 0.0:
        raise _fail(where, name, f"must not be negative, got {value!r}")
    return value


def section_from_mapping(cls: type[T], data: Any, *, section: str, source: str | None = None) -> T:
    """Build section ``cls`` from ``data``, naming ``section`` and ``source`` in errors."""
    where = _where(source, section)
    if not isinstance(data, Mapping):
        raise ParameterError(f"{where}: expected a table of values, got {data!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ParameterError(f"{where} {unknown[0]}: unknown key (expected one of: {', '.join(fields)})")
    values: dict[str, Any] = {}
    for name, field in fields.items():
        if name not in data:
            if field.default is dataclasses.MISSING:
                raise _fail(where, name, f"missing key ({field.metadata['doc']})")
            continue
        values[name] = _check_value(name, data[name], field.metadata["bound"], where, field.metadata.get("minimum", 1))
    try:
        return cls(**values)
    except ParameterError as exc:
        # checks in __post_init__ name their section already; add only the file
        message = str(exc)
        if message.startswith(f"[{section}]"):
            message = message[len(section) + 2 :].lstrip()
        raise ParameterError(f"{where} {message}") from None


def validate_section(obj: Any, section: str = "") -> None:
    """Check the bounds of an already-built section (used in ``__post_init__``)."""
    where = f"[{section}]" if section else ""
    for field in dataclasses.fields(obj):
        value = getattr(obj, field.name)
        _check_value(field.name, value, field.metadata["bound"], where, field.metadata.get("minimum", 1))


def section_to_mapping(obj: Any) -> dict[str, Any]:
    """The section as a plain mapping of file keys to values."""
    return {
        f.name: list(value) if isinstance(value := getattr(obj, f.name), tuple) else value
        for f in dataclasses.fields(obj)
    }


def section_docs(cls: type) -> dict[str, str]:
    """Map of key to its documentation string."""
    return {f.name: f.metadata["doc"] for f in dataclasses.fields(cls)}
