"""Figures of swings and studies (matplotlib, no display needed)."""

from golfswing.visualisation.swing import plot_swing, stick_figure

__all__ = ["plot_swing", "stick_figure"]
