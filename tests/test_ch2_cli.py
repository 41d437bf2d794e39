"""``golfswing sweep`` and ``golfswing reproduce ch2``: outputs, errors, interruption."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from golfswing.analysis.sweeps import Chapter2Sweep
from golfswing.cli.main import main
from golfswing.reproduction import ch2


def test_sweep_json_carries_the_optimum_and_the_simulate_impact_block(cli):
    done = cli("sweep", "--action", "PW", "--wrist-torque", "15", "--json")
    assert done.code == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["action"] == "PW" and out["criterion"] == "maximum"
    assert out["optimum"]["release_deg"] == 172.0
    assert out["optimum"]["gain_over_NW"] == pytest.approx(0.014, abs=0.001)
    simulated = json.loads(
        cli("simulate", "--wrist", "PW", "--wrist-torque", "15", "--release-deg", "172", "--json").stdout
    )
    assert out["impact"].keys() == simulated["impact"].keys()
    assert out["impact"]["head_speed_m_s"] == pytest.approx(simulated["impact"]["head_speed_m_s"], rel=1e-12)
    assert out["impact"]["head_speed_m_s"] == pytest.approx(out["optimum"]["head_speed_m_s"], rel=1e-8)
    assert out["energy"].keys() == simulated["energy"].keys()


def test_sweep_several_torques_and_grid_csv(tmp_path, capsys):
    target = tmp_path / "grid.csv"
    with pytest.raises(SystemExit) as stop:
        main(
            ["sweep", "--action", "PAW", "--wrist-torque", "5", "--wrist-torque", "10", "--json", "--csv", str(target)]
        )
    assert stop.value.code == 0
    out = json.loads(capsys.readouterr().out)
    assert [o["wrist_torque_Nm"] for o in out["optima"]] == [5.0, 10.0]
    for entry in out["optima"]:
        assert {"release_deg", "onset_deg"} <= entry["optimum"].keys()
        assert "impact" in entry
    grid = pd.read_csv(target)
    assert set(grid["action"]) == {"PAW"}
    assert set(grid["criterion"]) == {"maximum", "vertical"}


@pytest.mark.parametrize(
    ("args", "culprit"),
    [
        (["sweep", "--action", "XW"], "--action"),
        (["sweep", "--action", "AW", "--wrist-torque", "0"], "--wrist-torque"),
        (["sweep", "--action", "AW", "--shoulder-torque", "trapezoid:10:0.1:0.05:0.3"], "constant or a ramp"),
    ],
)
def test_sweep_bad_input_is_one_line_exit_2(cli, args, culprit):
    done = cli(*args)
    assert done.code == 2
    assert culprit in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


def test_ctrl_c_stops_cleanly_and_writes_nothing(tmp_path, monkeypatch, capsys):
    calls = {"n": 0}
    original = Chapter2Sweep.sweep_aw_onset

    def interrupted(self, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 20:
            raise KeyboardInterrupt
        return original(self, *args, **kwargs)

    monkeypatch.setattr(Chapter2Sweep, "sweep_aw_onset", interrupted)
    target = tmp_path / "grid.csv"
    with pytest.raises(SystemExit) as stop:
        main(["sweep", "--action", "AW", "--wrist-torque", "15", "--csv", str(target), "--quiet"])
    assert stop.value.code == 130
    assert "interrupted" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_reproduce_ch2_writes_every_figure_and_table(tmp_path):
    variant = "SMA +10 %"
    report = ch2.run(tmp_path, torques=(10.0, 15.0), variants=[variant])
    report.write(tmp_path)
    for figure in report.figures:
        assert (tmp_path / figure.filename).stat().st_size > 1000
    assert {f.filename.split("_")[0] for f in report.figures} == {f"fig2-{k}" for k in (2, 3, 5, 6, 7, 8)}
    for name in report.tables:
        assert (tmp_path / f"{name}.csv").exists() and (tmp_path / f"{name}.md").exists()
    for name in ("table_2_2_energy", "table_2_3_criteria_energy_difference", "table_2_4_criteria_difference"):
        assert name in report.tables
    text = (tmp_path / "report.md").read_text()
    for number in ("47.0741", "50.3454", "431.5", "0.0279"):
        assert number in text
    by_name = {c.quantity: c for c in report.comparisons}
    assert by_name["PAW v_h at 15 N m"].within_tolerance
    assert by_name["AW activation advanced to 180 deg"].within_tolerance
    assert (tmp_path / "ch2_sweep_grid.parquet").exists()
