"""Figure of the shaft's bending-mode shapes."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure

from golfswing.visualisation.style import new_figure

if TYPE_CHECKING:
    from golfswing.models.shaft_modes import ShaftModes


def plot_modes(modes: ShaftModes) -> Figure:
    """phi_i(x) from the clamp (x = 0) to the head (x = a3), normalized as eq 3-30."""
    fig = new_figure(7.0, 4.5)
    ax = fig.add_subplot()
    x = np.linspace(0.0, modes.length_m, 201)
    for i, shape in enumerate(modes.shapes(x)):
        ax.plot(x, shape, label=f"mode {i + 1}: {modes.frequency_hz[i]:.2f} Hz")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.set_xlabel("x along the shaft from the grip (m)")
    ax.set_ylabel("phi_i(x) (rho int phi^2 = m3)")
    ax.legend(fontsize=8)
    ax.set_title("shaft bending modes, clamped at the grip, head as tip body")
    return fig
