"""Tutorial 1: one swing of the rigid double pendulum (Chapter 2).

Run:  python examples/01_reference_swing.py [OUTPUT_DIR]

Simulates the natural-release (NW) swing of Lampsa's driver, prints the impact
summary, and writes the standard figure and the time history.
"""

from _output import output_dir
from golfswing import simulate

folder = output_dir()
swing = simulate(preset="lampsa-driver")  # NW, maximum criterion, G1 = 110 N m from the preset
print(swing.summary())

# The numbers behind the summary are plain attributes ...
print(f"\nv_h = {swing.head_speed:.4f} m/s (dissertation 47.0741), ball at X = {swing.ball_position:.3f} m")
print(f"natural release at arm angle {swing.natural_release.arm_angle_deg:.2f} deg")
print(f"total work {swing.energy.total_work_J:.1f} J, efficiency eta = {swing.energy.efficiency:.3f}")

# ... the histories a DataFrame, the figure one call.
history = swing.to_pandas()
history.to_csv(folder / "nw_history.csv")
swing.plot(str(folder / "nw_swing.png"))
print(f"wrote {folder / 'nw_swing.png'} and {folder / 'nw_history.csv'} ({len(history)} rows)")
