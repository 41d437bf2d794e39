"""Tutorial 4: a flexible shaft (Chapter 3): modes, bending at impact, and the stiffness that hardly matters.

Run:  python examples/04_flexible_shaft.py [OUTPUT_DIR]

Prints the driver's bending modes, then swings it with Chapter 3's negative,
neutral and positive wrist torques from alpha = 210 deg, and with shafts of
EI = 20 and 70 N m^2, reporting head speed, ball position and shaft strain energy.
"""

import dataclasses

import pandas as pd

from _output import output_dir
from golfswing import load_preset, simulate
from golfswing.api import shaft_modes
from golfswing.reproduction.ch3 import wrist_action

folder = output_dir()
modes = shaft_modes(preset="driver")
for k, mode in enumerate(modes.to_dict(), start=1):
    print(f"mode {k}: {mode['frequency_hz']:.2f} Hz, tip value {mode['tip_value']:.4f}")

driver = load_preset("driver")
rows = []
for ei in (20.0, driver.shaft.flexural_rigidity_N_m2, 70.0):
    params = driver.replace(shaft=dataclasses.replace(driver.shaft, flexural_rigidity_N_m2=ei))
    for action in ("negative", "neutral", "positive"):
        swing = simulate(params, wrist=wrist_action(action))
        shaft = swing.to_dict()["shaft"]
        rows.append({
            "EI (N m^2)": ei,
            "wrist": action,
            "v_h (m/s)": swing.head_speed,
            "ball position (m)": swing.ball_position,
            "efficiency": swing.energy.efficiency,
            "strain energy change (J)": shaft["strain_energy_change_J"],
            "tip deflection (mm)": 1000 * shaft["tip_deflection_m"],
        })  # fmt: skip
table = pd.DataFrame(rows)
print(table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
table.to_csv(folder / "flexible_shaft.csv", index=False)
swing.plot(str(folder / "flexible_positive_ei70.png"))
