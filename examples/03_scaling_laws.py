"""Tutorial 3: one solved golfer predicts every golfer with the same ratios (Chapter 4).

Run:  python examples/03_scaling_laws.py [OUTPUT_DIR]

Golfers B1 and B3 have the same arm length and club length ratio k1 and the
same mass ratio k2 but arms of 5 and 7 kg; eq 4-18 says v_h scales as
sqrt(m1 ratio).  We predict B3 from B1 and check by solving B3 directly.
"""

from _output import output_dir
from golfswing.analysis.scaling import predict_swing, relative_differences
from golfswing.params.normalized import NormalizedParams
from golfswing.simulation.normalized import simulate_normalized

folder = output_dir()
b1 = NormalizedParams.golfer(5.0, 0.60, 0.36, 1.11)
b3 = NormalizedParams.golfer(7.0, 0.60, 0.36 * 7.0 / 5.0, 1.11)  # same k2 = m2/m1
solved_b1 = simulate_normalized(b1)
predicted_b3 = predict_swing(solved_b1, b3)
solved_b3 = simulate_normalized(b3)
print(f"B1 solved:    v_h = {solved_b1.head_speed:.6f} m/s at t = {solved_b1.impact.time_s:.6f} s")
print(f"B3 predicted: v_h = {predicted_b3.impact.head_speed_m_s:.6f} m/s at t = {predicted_b3.impact.time_s:.6f} s")
print(f"B3 solved:    v_h = {solved_b3.head_speed:.6f} m/s at t = {solved_b3.impact.time_s:.6f} s")
print(f"eq 4-18: v_B1 / v_B3 = {solved_b1.head_speed / solved_b3.head_speed:.6f}, sqrt(7/5) = {(7 / 5) ** 0.5:.6f}")
worst = max(abs(v) for v in relative_differences(predicted_b3.impact, solved_b3.impact).values())
print(f"largest relative difference, prediction vs solve: {worst:.1e}")
(folder / "scaling.txt").write_text(f"{worst:.3e}\n")
