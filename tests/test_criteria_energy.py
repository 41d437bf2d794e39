"""Impact criteria and the energy summary (analysis/criteria.py, analysis/energy.py) on states and numbers
chosen here: each criterion's residual against the kinematics it names, the look-up's refusal, and the
energy block's balance (mutation testing, docs/testing.md). No swing is integrated."""

from __future__ import annotations

import math

import numpy as np
import pytest

from golfswing.analysis.criteria import CRITERIA, Criterion, get_criterion
from golfswing.analysis.energy import EnergySummary
from golfswing.errors import GolfswingError
from golfswing.models import build_model, default_preset
from golfswing.params import load_preset


def test_each_residual_is_the_kinematics_it_names():
    model = build_model(load_preset(default_preset("rigid")))
    q, qd = np.array([4.0, 0.9]), np.array([20.0, 15.0])
    qdd, _ = model.accelerations(q, qd, 110.0, 0.0, False)
    residual = {name: get_criterion(name).residual(model, q, qd, qdd) for name in CRITERIA}
    assert residual["maximum"] == model.head_acceleration(q, qd, qdd)[0]
    # vertical: the club's absolute angle is 270 deg at the root
    assert residual["vertical"] == pytest.approx(q[0] + q[1] - 1.5 * math.pi, abs=1e-12)
    assert residual["stance-center"] == model.head_position(q)[0]
    assert len({round(v, 6) for v in residual.values()}) == 3  # three different quantities at this state
    # a shaft pointing straight down (face-on) is the vertical criterion's root
    down = np.array([1.5 * math.pi - 0.3, 0.3])
    assert get_criterion("vertical").residual(model, down, qd, qdd) == pytest.approx(0.0, abs=1e-12)
    # the maximum of v_h is where its rate falls through zero, the other two are crossed rising
    assert [CRITERIA[name].direction for name in ("maximum", "vertical", "stance-center")] == [-1, 1, 1]


def test_criterion_look_up():
    custom = Criterion("vertical", -1, "mine")
    assert get_criterion(custom) is custom
    assert get_criterion("stance-center") is CRITERIA["stance-center"]
    with pytest.raises(GolfswingError) as caught:
        get_criterion("highest")
    assert str(caught.value) == "criterion 'highest': unknown (expected one of: maximum, vertical, stance-center)"


def test_energy_block_balances():
    summary = EnergySummary(
        shoulder_work_J=100.0,
        wrist_work_J=-10.0,
        gravity_work_J=5.0,
        arm_kinetic_J=30.0,
        club_kinetic_J=60.0,
        head_kinetic_horizontal_J=38.0,
        initial_kinetic_J=2.0,
        strain_energy_J=1.5,
        strain_energy_change_J=1.0,
        dissipated_J=4.0,
    )
    assert summary.to_dict() == {
        "total_work_J": 95.0,
        "shoulder_work_J": 100.0,
        "wrist_work_J": -10.0,
        "gravity_work_J": 5.0,
        "arm_kinetic_J": 30.0,
        "club_kinetic_J": 60.0,
        "head_kinetic_horizontal_J": 38.0,
        "efficiency": 0.4,
        "dissipated_J": 4.0,
        # 95 of work, 88 gained as kinetic energy, 1 stored, 4 dissipated: 2 unaccounted for
        "balance_residual_J": 2.0,
    }
    assert summary.kinetic_J == 90.0
