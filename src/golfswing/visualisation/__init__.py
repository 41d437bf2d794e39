"""Figures of swings and studies (matplotlib, no display needed)."""

from __future__ import annotations

from typing import Any

__all__ = ["plot_swing", "stick_figure"]


def __getattr__(name: str) -> Any:
    # matplotlib loads with the first figure, not with every import of a submodule (the CLI's start-up)
    if name in __all__:
        from golfswing.visualisation import swing

        return getattr(swing, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
