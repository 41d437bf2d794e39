"""Motion capture to the model: realistic C3D/TRC files of simulated swings with known torques.

Each file is a golfswing swing (Lampsa driver on a 57 deg plane, shoulder ramp
0 -> 110 N m over 110 ms, natural release) placed in a lab (Z up, turned 30 deg),
after a still address and a backswing, followed by a follow-through; Vicon
Plug-in Gait labels in millimetres, Gaussian noise, occlusion gaps, the arm and
club swaying out of the plane by up to 15 mm.  Tolerances below are stated per
quantity; docs/motion-capture.md lists the errors measured at each noise level.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from golfswing import load_preset, simulate
from golfswing.analysis.capture import analyse_capture, read_markers, write_c3d, write_trc
from golfswing.analysis.capture.filtering import lowpass, residual_analysis
from golfswing.analysis.capture.inverse import de_leva_arms, joint_torques
from golfswing.analysis.capture.markers import MarkerData
from golfswing.analysis.capture.synthetic import synthetic_recording
from golfswing.cli.main import main
from golfswing.errors import CaptureError
from golfswing.models import build_model

INCLINATION_DEG = 57.0
GAPS = (("CLUB_HEAD", 0.6, 0.012), ("LWRB", 1.25, 0.016))  # backswing and downswing, both under 20 ms


@pytest.fixture(scope="module")
def params():
    return load_preset("lampsa-driver").with_changes(setup={"plane_inclination_deg": INCLINATION_DEG})


@pytest.fixture(scope="module")
def swing(params):
    return simulate(params, shoulder="ramp:110:0.110")


def _record(swing, tmp_path: Path, name: str, **options) -> tuple[Path, object]:
    data, truth = synthetic_recording(swing, **options)
    path = tmp_path / name
    (write_c3d if name.endswith(".c3d") else write_trc)(path, data)
    return path, truth


def _errors(result, truth, swing) -> dict[str, float]:
    d = result.downswing
    recording = d.time_s + d.top_recording_s
    inside = (recording >= truth.top_recording_s) & (recording <= truth.impact_recording_s)
    angles = np.degrees(d.angles_rad[inside] - truth.angles_at(recording[inside]))
    history = swing.history
    t = recording[inside] - truth.top_recording_s
    shoulder = np.interp(t, history["time_s"], history["shoulder_torque_Nm"])
    wrist = np.interp(t, history["time_s"], history["wrist_torque_Nm"])
    return {
        "arm_deg": float(np.sqrt(np.mean(angles[:, 0] ** 2))),
        "wrist_deg": float(np.sqrt(np.mean(angles[:, 1] ** 2))),
        "shoulder_Nm": float(np.sqrt(np.mean((result.inverse.shoulder_torque_Nm[inside] - shoulder) ** 2))),
        "wrist_Nm": float(np.sqrt(np.mean((result.inverse.wrist_torque_Nm[inside] - wrist) ** 2))),
    }


@pytest.mark.parametrize(("rate_hz", "noise_mm"), [(250.0, 1.0), (500.0, 3.0)])
def test_pipeline_recovers_plane_angles_and_torques(swing, params, tmp_path, rate_hz, noise_mm):
    path, truth = _record(swing, tmp_path, "swing.c3d", rate_hz=rate_hz, noise_mm=noise_mm, gaps=GAPS, seed=3)
    result = analyse_capture(path, params=params)
    d = result.to_dict()
    assert d["units"] == "mm" and d["frame_rate_hz"] == rate_hz and d["markers"]["name"] == "plug-in-gait"
    assert {g["marker"] for g in d["gaps"]} == {"CLUB_HEAD", "LWRB"}
    # plane: the sway tilts the best fit by about 0.3 deg; its RMS is the sway's, within 2 mm
    assert abs(d["plane"]["inclination_deg"] - INCLINATION_DEG) < 0.5
    assert abs(d["plane"]["rms_out_of_plane_m"] - truth.out_of_plane_rms_m) < 2e-3
    # the downswing: top within 10 ms; impact = lowest head point, 2.7 ms before the maximum of v_h
    lowest = swing.history["time_s"][np.argmin(swing.history["head_y_m"])] + truth.top_recording_s
    assert abs(d["top"]["recording_time_s"] - truth.top_recording_s) < 0.010
    assert abs(d["impact"]["recording_time_s"] - lowest) < 1e-3
    assert d["impact"]["rule"] == "lowest head point"
    errors = _errors(result, truth, swing)
    assert errors["arm_deg"] < 0.2 and errors["wrist_deg"] < 0.3, errors
    # torques: RMS within 6 % of the shoulder's 110 N m and 10 % of the wrist's 20.6 N m peak
    assert errors["shoulder_Nm"] < 6.6 and errors["wrist_Nm"] < 2.1, errors
    assert abs(d["torques"]["peak_shoulder_Nm"] - 110.0) < 0.12 * 110.0
    assert abs(d["torques"]["natural_release"]["arm_angle_deg"] - swing.natural_release.arm_angle_deg) < 2.0
    assert abs(d["impact"]["head_speed_m_s"] - swing.head_speed) < 0.01 * swing.head_speed
    # replay: the inverse torques simulated forward follow the recording
    assert d["replay"]["rms_angle_error_deg"] < 0.5
    assert abs(d["replay"]["head_speed_difference_m_s"]) < 0.01 * swing.head_speed
    # work: the shoulder's agrees with the simulation's energy balance
    assert d["torques"]["shoulder_work_J"] == pytest.approx(swing.energy.shoulder_work_J, rel=0.03)


def test_planar_swing_gives_the_plane_exactly(swing, params, tmp_path):
    path, _ = _record(swing, tmp_path, "planar.c3d", noise_mm=0.0, out_of_plane_mm=0.0)
    d = analyse_capture(path, params=params, replay=False).to_dict()
    assert abs(d["plane"]["inclination_deg"] - INCLINATION_DEG) < 0.01
    assert d["plane"]["rms_out_of_plane_m"] < 1e-4
    target = d["plane"]["target_axis"]
    assert target == pytest.approx([math.cos(math.radians(30)), math.sin(math.radians(30)), 0.0], abs=1e-4)
    # the impact block is the recording's last downswing sample, the lowest head point: the swing's state there
    # (measured: arm angle 0.16 deg, wrist angle 0.19 deg, ball position 8.3 mm off, rates 1.3e-4 and 4.0e-4)
    h, impact = swing.history, d["impact"]
    k = int(np.argmin(h["head_y_m"]))
    assert abs(impact["arm_angle_deg"] - math.degrees(h["arm_angle_rad"][k])) < 0.5
    assert abs(impact["wrist_angle_deg"] - math.degrees(h["wrist_angle_rad"][k])) < 0.5
    assert abs(impact["ball_position_m"] - h["head_x_m"][k]) < 0.02
    assert impact["arm_rate_rad_s"] == pytest.approx(h["arm_rate_rad_s"][k], rel=2e-3)
    assert impact["wrist_rate_rad_s"] == pytest.approx(h["wrist_rate_rad_s"][k], rel=2e-3)


def test_trc_of_the_same_swing_gives_the_same_answer(swing, params, tmp_path):
    data, _ = synthetic_recording(swing, noise_mm=2.0, gaps=GAPS, seed=5)
    write_c3d(tmp_path / "swing.c3d", data)
    write_trc(tmp_path / "swing.trc", data)
    a = analyse_capture(tmp_path / "swing.c3d", params=params).to_dict()
    b = analyse_capture(tmp_path / "swing.trc", params=params).to_dict()
    # the TRC's text rounds the coordinates; about 10x what that moves each number (measured with this seed:
    # 1.5e-8 deg, 2.5e-10 m, 1.8e-8 s, 3.7e-7 m/s, 1.8e-5 and 4.9e-6 N m, 2.5e-6 deg, 1.0e-7 m/s)
    for block, key, tolerance in (
        ("plane", "inclination_deg", 2e-7),
        ("plane", "rms_out_of_plane_m", 3e-9),
        ("impact", "time_s", 2e-7),
        ("impact", "head_speed_m_s", 4e-6),
        ("torques", "peak_shoulder_Nm", 2e-4),
        ("torques", "peak_wrist_Nm", 5e-5),
        ("replay", "rms_angle_error_deg", 3e-5),
        ("replay", "head_speed_m_s", 1e-6),
    ):
        assert a[block][key] == pytest.approx(b[block][key], abs=tolerance), (block, key)


def test_the_replay_tables_name_their_columns_and_end_with_the_recording():
    from golfswing.actuation.profiles import TableEnded
    from golfswing.analysis.capture.replay import torque_tables

    shoulder, wrist = torque_tables(np.array([0.0, 0.1, 0.2]), np.array([10.0, 30.0, 20.0]), np.array([0.0, 4.0, 2.0]))
    assert (shoulder(0.05), wrist.profile(0.15)) == pytest.approx((20.0, 3.0), abs=1e-12)
    for table, column in ((shoulder, "shoulder_torque_Nm"), (wrist.profile, "wrist_torque_Nm")):
        with pytest.raises(TableEnded, match=rf"^capture:{column}: the torque table ends at 0.2 s but the swing"):
            table(0.25)
    held, _ = torque_tables(np.array([0.0, 0.1]), np.array([1.0, 2.0]), np.array([0.0, 0.0]), hold=True)
    assert held(5.0) == 2.0


def test_inverse_dynamics_of_the_exact_motion_gives_the_simulated_torques(swing):
    """M(q) q'' - f(q, q') on the simulation's own states returns its torques (holding torque while locked)."""
    h = swing.history
    for k in range(0, len(h["time_s"]), 37):
        q = np.array([h["arm_angle_rad"][k], h["wrist_angle_rad"][k]])
        qd = np.array([h["arm_rate_rad_s"][k], h["wrist_rate_rad_s"][k]])
        qdd = np.array([h["arm_acc_rad_s2"][k], h["wrist_acc_rad_s2"][k]])
        shoulder, wrist = joint_torques(swing.model, q, qd, qdd)
        assert shoulder == pytest.approx(h["shoulder_torque_Nm"][k], abs=1e-11)  # N m; measured 1.4e-14
        assert wrist == pytest.approx(h["wrist_torque_Nm"][k], abs=1e-11)


def test_de_leva_arms_match_lampsa_for_a_lampsa_sized_man():
    """Both arms of a 74 kg, 1.80 m man after de Leva (1996) against Lampsa's arm (Table 2-1)."""
    arm = de_leva_arms(74.0, 1.80)
    assert arm["mass_kg"] == pytest.approx(7.312, rel=0.01)  # 2 x (2.71 + 1.62 + 0.61) % of body mass
    # de Leva's arms are shorter (0.569 m at 1.80 m) and lighter at the hand than Lampsa's (0.615 m): 0.87 kg m^2
    # against Lampsa's 1.15; the parallel-axis sum of the three segments, by hand, is 0.868 kg m^2
    assert arm["inertia_about_shoulder_kg_m2"] == pytest.approx(0.868, rel=1e-3)  # to the hand sum's 3 digits
    assert 0.5 < arm["com_from_shoulder_m"] / arm["length_m"] < 0.6
    scaled = de_leva_arms(74.0, 1.90)
    assert scaled["length_m"] / arm["length_m"] == pytest.approx(1.90 / 1.80, rel=1e-14)
    assert de_leva_arms(60.0, 1.70, "female")["mass_kg"] < arm["mass_kg"]


def test_butterworth_is_zero_lag_and_3db_at_its_cutoff():
    rate = 250.0
    t = np.arange(2000) / rate
    for frequency in (6.0, 15.0):
        out = lowpass(np.sin(2 * math.pi * frequency * t), rate, frequency)[500:-500]
        wave = np.sin(2 * math.pi * frequency * t)[500:-500]
        gain = np.sqrt(np.mean(out**2) / np.mean(wave**2))
        assert gain == pytest.approx(1 / math.sqrt(2), abs=0.01)
        assert np.corrcoef(out, wave)[0, 1] > 0.9999  # no phase lag


def test_residual_analysis_estimates_the_noise_and_cuts_between_signal_and_noise():
    rate = 250.0
    t = np.arange(1000) / rate
    signal = 0.1 * np.sin(2 * math.pi * 2.0 * t) + 0.03 * np.sin(2 * math.pi * 5.0 * t)
    noisy = signal + np.random.default_rng(1).normal(0.0, 1e-3, t.shape)
    analysis = residual_analysis(noisy, rate)
    assert analysis.noise_rms == pytest.approx(1e-3, rel=0.15)
    assert 5.0 < analysis.cutoff_hz < 25.0


def test_subject_prefixed_labels_and_the_qualisys_map_are_found(swing, params, tmp_path):
    data, _ = synthetic_recording(swing, noise_mm=0.5, marker_map="qualisys-sports")
    prefixed = MarkerData(tuple(f"Golfer:{label}" for label in data.labels), data.positions_m, 250.0, "m", "x")
    write_trc(tmp_path / "q.trc", prefixed, units="m")
    result = analyse_capture(tmp_path / "q.trc", params=params, replay=False)
    assert result.marker_map.name == "qualisys-sports"
    assert read_markers(tmp_path / "q.trc").units == "m"


def _cli(args: list[str], capsys) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exit_info:
        main(args)
    out, err = capsys.readouterr()
    return int(exit_info.value.code), out, err


def test_cli_json_csv_plot_and_torques(swing, tmp_path, capsys):
    path, _ = _record(swing, tmp_path, "swing.c3d", noise_mm=2.0)
    code, out, err = _cli(
        [
            "capture", str(path), "--json", "--csv", str(tmp_path / "a.csv"), "--plot", str(tmp_path / "a.png"),
            "--torques-csv", str(tmp_path / "tau.csv"),
        ],
        capsys,
    )  # fmt: skip
    assert code == 0, err
    d = json.loads(out)
    for block, key in (
        ("plane", "inclination_deg"),
        ("plane", "rms_out_of_plane_m"),
        ("impact", "time_s"),
        ("impact", "head_speed_m_s"),
        ("torques", "peak_shoulder_Nm"),
        ("torques", "peak_wrist_Nm"),
        ("replay", "rms_angle_error_deg"),
        ("replay", "head_speed_m_s"),
    ):
        assert isinstance(d[block][key], float), (block, key)
    header = (tmp_path / "a.csv").read_text().splitlines()[0].split(",")
    assert {"time_s", "arm_angle_rad", "wrist_rate_rad_s", "shoulder_torque_Nm", "wrist_power_W"} <= set(header)
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "tau.csv").read_text().startswith("time_s,shoulder_torque_Nm,wrist_torque_Nm")


def _unknown_units_c3d(path: Path) -> None:
    import ezc3d

    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [250.0]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = ("LSHO",)
    c3d.add_parameter("POINT", "UNITS", "in")
    c3d["data"]["points"] = np.ones((4, 1, 10))
    c3d.write(str(path))


@pytest.mark.parametrize("case", ["long-gap", "missing-marker", "empty-frame", "unknown-units", "bad-extension"])
def test_bad_recordings_give_one_line_naming_the_culprit(swing, tmp_path, capsys, case):
    data, _ = synthetic_recording(swing, noise_mm=1.0)
    path, named = tmp_path / "bad.c3d", "CLUB_HEAD"
    if case == "long-gap":  # 40 ms > the 20 ms filled
        data, _ = synthetic_recording(swing, noise_mm=1.0, gaps=(("CLUB_HEAD", 1.2, 0.04),))
        write_c3d(path, data)
    elif case == "missing-marker":
        keep = [i for i, label in enumerate(data.labels) if label != "CLUB_HEAD"]
        labels = tuple(data.labels[i] for i in keep)
        write_c3d(path, MarkerData(labels, data.positions_m[:, keep], 250.0, "m", "x"))
        path_args = ["--markers", "plug-in-gait"]
    elif case == "empty-frame":
        positions = data.positions_m.copy()
        positions[100] = np.nan
        path, named = tmp_path / "bad.trc", "frame 101"
        write_trc(path, MarkerData(data.labels, positions, 250.0, "m", "x"))
    elif case == "unknown-units":
        _unknown_units_c3d(path)
        named = "'in'"
    else:
        path, named = tmp_path / "bad.mot", "bad.mot"
        path.write_text("x")
    args = ["capture", str(path), *(path_args if case == "missing-marker" else [])]
    code, out, err = _cli(args, capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert named in err and (str(path) in err or case == "missing-marker"), err
    assert out == ""


def test_marker_map_errors_name_the_role(swing, tmp_path):
    data, _ = synthetic_recording(swing, noise_mm=1.0)
    write_c3d(tmp_path / "s.c3d", data)
    bad = tmp_path / "map.toml"
    bad.write_text('[markers]\nshoulder = "LSHO"\nwrist = ["LWRA"]\ngrip = "CLUB_GRIP"\n')
    with pytest.raises(CaptureError, match="head: missing"):
        analyse_capture(tmp_path / "s.c3d", markers=bad)
    bad.write_text('[markers]\nshoulder = "LSHO"\nwrist = "NOPE"\ngrip = "CLUB_GRIP"\nhead = "CLUB_HEAD"\n')
    with pytest.raises(CaptureError, match="'NOPE' \\(wrist"):
        analyse_capture(tmp_path / "s.c3d", markers=bad)


def test_flexible_parameters_are_refused(swing, tmp_path, capsys):
    data, _ = synthetic_recording(swing, noise_mm=1.0)
    write_c3d(tmp_path / "s.c3d", data)
    code, _, err = _cli(["capture", str(tmp_path / "s.c3d"), "--preset", "driver"], capsys)
    assert code == 2 and "rigid" in err


def test_body_segment_scaling_changes_the_torques_not_the_angles(swing, tmp_path):
    data, _ = synthetic_recording(swing, noise_mm=1.0)
    write_c3d(tmp_path / "s.c3d", data)
    base = analyse_capture(tmp_path / "s.c3d", replay=False)
    heavy = analyse_capture(tmp_path / "s.c3d", body_mass_kg=95.0, height_m=1.85, replay=False)
    assert np.array_equal(base.downswing.angles_rad, heavy.downswing.angles_rad)
    assert heavy.params.arm.mass_kg == pytest.approx(de_leva_arms(95.0, 1.85)["mass_kg"])
    assert heavy.inverse.peak_shoulder_Nm != pytest.approx(base.inverse.peak_shoulder_Nm, rel=0.01)


@pytest.mark.slow
def test_robot_emulates_the_captured_golfer(swing, tmp_path, capsys):
    path, _ = _record(swing, tmp_path, "swing.c3d", noise_mm=2.0)
    code, out, err = _cli(["robot", "--from-capture", str(path), "--json"], capsys)
    assert code == 0, err
    d = json.loads(out)
    assert d["capture"]["kind"] == "table"
    assert d["golfer"]["arm_inertia_kg_m2"] > 0
    assert d["tracking"]["alpha_rate_rad_s"]["max_over_golfer_peak"] < 0.05
    assert d["robot"]["stop_reason"].startswith("impact")


def test_recovery_through_the_model_of_the_file(swing, params, tmp_path):
    """The model used is the recorded one: its setup is the fitted plane and the top's angles."""
    path, _ = _record(swing, tmp_path, "swing.c3d", noise_mm=1.0)
    result = analyse_capture(path, params=params)
    setup = result.params.setup
    assert setup.plane_inclination_deg == pytest.approx(result.plane.inclination_deg)
    assert setup.arm_angle_deg == pytest.approx(math.degrees(swing.initial_state[0]), abs=1.0)
    assert build_model(result.params).g0 == pytest.approx(9.81 * math.sin(math.radians(setup.plane_inclination_deg)))


def test_an_unknown_name_of_the_capture_package_is_an_attribute_error_naming_it():
    import golfswing.analysis.capture as capture

    with pytest.raises(AttributeError, match=r"^module 'golfswing.analysis.capture' has no attribute 'nothing'$"):
        capture.nothing  # noqa: B018


def test_three_points_are_enough_for_a_plane_and_lie_in_it():
    from golfswing.analysis.capture.plane import fit_plane

    # shoulder, wrist and head span the plane y = z, inclined 45 deg from the vertical up (0, 0, 1)
    roles = {"shoulder": np.zeros((1, 3)), "wrist": np.array([[1.0, 0.0, 0.0]]), "head": np.array([[0.0, 1.0, 1.0]])}
    plane = fit_plane(roles, np.array([0.0, 0.0, 1.0]), np.array([[-1.0, 0.0, 0.0]]))
    assert plane.normal == pytest.approx(np.array([0.0, -1.0, 1.0]) / math.sqrt(2.0), abs=1e-12)
    assert plane.inclination_deg == pytest.approx(45.0, abs=1e-9) and plane.rms_out_of_plane_m < 1e-12
