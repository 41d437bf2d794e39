"""Tutorial 5: the swing robot emulating a light-armed golfer (Chapter 5).

Run:  python examples/05_swing_robot.py [OUTPUT_DIR]

The robot's arm (J1r = 0.082 kg m^2) is not golfer H3's (2 kg arm, J1h = 0.06 kg m^2).
The impedance controller makes it swing the club as H3 would; how well depends on the
control period.  We run 1 ms and 10 ms and compare the tracking of the arm rate.
"""

from _output import output_dir
from golfswing.robot import emulate

folder = output_dir()
for period_ms in (1.0, 10.0):
    run = emulate("H3", period_ms=period_ms)
    arm = run.tracking["alpha_rate_rad_s"]
    share = 100 * arm["max_over_golfer_peak"]
    peak = run.golfer_peaks["arm_rate_rad_s"]
    print(
        f"{period_ms:4.0f} ms: arm-rate error rms {arm['rms']:.3f} rad/s, max {arm['max']:.3f} rad/s "
        f"({share:.1f} % of the golfer's peak {peak:.2f} rad/s)"
    )
    run.plot(str(folder / f"robot_h3_{period_ms:g}ms.png"))
    run.to_pandas().to_csv(folder / f"robot_h3_{period_ms:g}ms.csv")
