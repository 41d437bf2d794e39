"""Tutorial 2: what do the four wrist actions do to head speed and ball position?

Run:  python examples/02_wrist_actions.py [OUTPUT_DIR]

NW releases naturally; PW holds the wrist cocked until a later arm angle with
at most T = 15 N m; AW adds +15 N m from an onset angle; PAW does both.
Both impact criteria are shown: maximum v_h (eq 2-5) and vertical shaft (eq 2-9).
"""

import pandas as pd

from _output import output_dir
from golfswing import ActiveWrist, NaturalRelease, PassiveActiveWrist, PassiveWrist, WristTorque, simulate

folder = output_dir()
actions = {
    "NW": NaturalRelease(),
    "PW (release 172 deg)": PassiveWrist(release_deg=172.0, torque_limit_Nm=15.0),
    "AW (onset 210 deg)": ActiveWrist(WristTorque(15.0), onset_deg=210.0),
    "PAW (release 172, onset 212 deg)": PassiveActiveWrist(172.0, WristTorque(15.0), onset_deg=212.0),
}
rows = []
reference = None
for name, wrist in actions.items():
    for criterion in ("maximum", "vertical"):
        swing = simulate(preset="lampsa-driver", wrist=wrist, criterion=criterion)
        if reference is None:
            reference = swing.head_speed
        rows.append({
            "wrist action": name,
            "criterion": criterion,
            "v_h (m/s)": swing.head_speed,
            "gain over NW (%)": 100 * (swing.head_speed / reference - 1),
            "ball position (m)": swing.ball_position,
            "wrist work (J)": swing.energy.wrist_work_J,
            "efficiency": swing.energy.efficiency,
        })  # fmt: skip
table = pd.DataFrame(rows)
print(table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
table.to_csv(folder / "wrist_actions.csv", index=False)
