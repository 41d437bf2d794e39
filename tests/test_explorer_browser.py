"""The swing explorer in a real (headless) Chromium, worked as a person would.

One ``golfswing explore`` on 127.0.0.1 and a free port serves every test of
this module (stopped at the end); the tests share one page and run in order,
each saying what state it leaves.  Numbers are checked against what
``golfswing simulate`` prints for the same inputs.  Without Chromium the
tests are skipped with a message saying how to install it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import pytest

from golfswing import preset_toml
from golfswing.visualisation.explorer.browser import (
    CHROMEDRIVER,
    CHROMIUM,
    INSTALL_HINT,
    ExplorerPage,
    chromium,
    running_explorer,
)

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(CHROMIUM is None or CHROMEDRIVER is None, reason=INSTALL_HINT),
]


def significant(value: float, digits: int = 4) -> float:
    return float(f"{value:.{digits - 1}e}")


@pytest.fixture(scope="module")
def downloads(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("downloads")


@pytest.fixture(scope="module")
def page(downloads: Path):
    with running_explorer() as server:
        driver = chromium(download_dir=downloads)
        try:
            yield ExplorerPage(driver, server.url, timeout_s=90)
        finally:
            driver.quit()


def cli_head_speed(cli, *args: str) -> float:
    done = cli("simulate", *args, "--json")
    assert done.code == 0, done.stderr
    return json.loads(done.stdout)["impact"]["head_speed_m_s"]


def test_the_page_loads_with_the_swing_the_cli_gives(page: ExplorerPage, cli):
    assert "golfswing explorer" in page.driver.title
    assert significant(float(page.head_speed())) == significant(cli_head_speed(cli, "--preset", "lampsa-driver"))
    # the shot model of issue 10 gives the carry beside the head speed
    from golfswing import simulate
    from golfswing.simulation.shot import simulate_shot

    carry = simulate_shot(simulate(preset="lampsa-driver")).carry_m
    assert page.wait_for(lambda: page.text("gs-shot-carry"), "the carry") == f"{carry:.1f}"
    # nothing is fetched from anywhere but the local server
    sources = page.driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name);")
    assert sources and all(s.startswith("http://127.0.0.1:") for s in sources), sources


def test_wrist_action_and_onset_change_the_head_speed_to_the_cli_value(page: ExplorerPage, cli):
    nw = page.head_speed()
    aw = page.changed_head_speed(lambda: page.choose("action", "AW"), "the AW swing")
    onset = page.changed_head_speed(lambda: page.type_into("onset_deg", 200), "the swing with onset 200 deg")
    assert len({nw, aw, onset}) == 3
    expected = cli_head_speed(cli, "--wrist", "AW", "--wrist-torque", "15", "--onset-deg", "200")
    assert significant(float(onset)) == significant(expected)


def test_the_exported_toml_round_trips_through_params(page: ExplorerPage, downloads: Path, cli, tmp_path):
    toml = page.download("gs-download-toml", downloads, "explorer-setup.toml")
    command = toml.read_text().splitlines()[1].removeprefix("#").split()
    assert command[:2] == ["golfswing", "simulate"] and "--onset-deg" in command
    (tmp_path / "explorer-setup.toml").write_text(toml.read_text())
    done = cli(*command[1:], "--json", cwd=tmp_path)
    assert done.code == 0, done.stderr
    assert significant(json.loads(done.stdout)["impact"]["head_speed_m_s"]) == significant(float(page.head_speed()))


def test_the_csv_export_is_the_time_history(page: ExplorerPage, downloads: Path):
    frame = pd.read_csv(page.download("gs-download-csv", downloads, "swing-history.csv"))
    assert {"time_s", "arm_angle_rad", "head_vx_m_s", "head_speed_m_s", "wrist_torque_Nm"} <= set(frame.columns)
    assert frame["time_s"].iloc[-1] == pytest.approx(float(page.text("gs-impact-time")), abs=1e-5)
    assert frame["head_vx_m_s"].iloc[-1] == pytest.approx(float(page.head_speed()), abs=1e-4)


def test_compare_mode_pins_one_swing_and_shows_the_next_beside_it(page: ExplorerPage):
    before = page.head_speed()
    page.click("gs-pin")
    page.wait_for(lambda: page.text("gs-head-speed-pinned") == before, "the pinned head speed")
    after = page.changed_head_speed(lambda: page.type_into("onset_deg", 230), "the swing with onset 230 deg")
    assert page.text("gs-head-speed-pinned") == before != after
    page.click("gs-unpin")
    page.wait_for(lambda: not page.elements("gs-head-speed-pinned"), "the numbers without a pinned swing")


def test_an_impossible_setup_shows_the_cli_message_beside_its_control(page: ExplorerPage, cli):
    page.changed_head_speed(lambda: page.choose("action", "PW"), "the PW swing")
    page.type_into("wrist_torque_Nm", 1)
    shown = page.wait_for(lambda: page.error("wrist_torque_Nm"), "the error beside the wrist torque")
    done = cli("simulate", "--wrist", "PW", "--wrist-torque", "1", "--release-deg", "172")
    assert done.code == 2
    assert shown == done.stderr.strip().removeprefix("golfswing: error: ")
    assert page.head_speed() == "no impact"
    # the app keeps running: a torque that holds the wrist brings the swing back
    page.type_into("wrist_torque_Nm", 15)
    page.wait_for(lambda: page.head_speed() not in ("no impact", ""), "a swing again")
    assert page.error("wrist_torque_Nm") == ""
    expected = cli_head_speed(cli, "--wrist", "PW", "--wrist-torque", "15", "--release-deg", "172")
    assert significant(float(page.head_speed())) == significant(expected)


def test_an_uploaded_parameter_file_drives_the_swing(page: ExplorerPage, cli, tmp_path):
    text = preset_toml("driver").replace("flexural_rigidity_N_m2 = 33.78", "flexural_rigidity_N_m2 = 50.0")
    path = tmp_path / "stiffer.toml"
    path.write_text(text)
    page.changed_head_speed(lambda: page.choose("action", "NW"), "the NW swing")
    page.changed_head_speed(lambda: page.upload("gs-upload-params", path), "the uploaded club's swing")
    assert significant(float(page.head_speed())) == significant(cli_head_speed(cli, "--params", str(path)))
    assert page.text("gs-tip") != ""  # the flexible shaft's own number
    bad = tmp_path / "bad.toml"
    bad.write_text("[arm]\nmass_kg = -1\n")
    page.upload("gs-upload-params", bad)
    message = page.wait_for(lambda: page.error("params_upload"), "the upload's error")
    assert message.startswith("bad.toml: ")


def test_a_sweep_runs_in_the_background_and_its_optimum_can_be_used(page: ExplorerPage, cli):
    page.choose("model", "rigid")
    page.wait_for(lambda: "lampsa-driver · rigid" in page.text("gs-status"), "the rigid preset")
    page.open_card("gs-card-sweep")
    page.choose("sweep_actions", "AW")  # leave PW only
    page.choose("sweep_actions", "PAW")
    page.type_into("sweep_torques", "15")
    page.click("gs-sweep-run")
    page.wait_for(lambda: "sweep done" in page.text("gs-sweep-status"), "the end of the sweep", timeout_s=300)
    assert "172" in page.text("gs-sweep-table")
    speed = page.changed_head_speed(lambda: page.click("gs-sweep-apply"), "the optimum's swing")
    expected = cli_head_speed(cli, "--wrist", "PW", "--wrist-torque", "15", "--release-deg", "172")
    assert significant(float(speed)) == significant(expected)
    assert not math.isnan(float(speed))


def test_an_optimization_runs_in_the_background_and_shows_the_cli_optimum(page: ExplorerPage, cli):
    page.choose("model", "rigid")
    page.wait_for(lambda: "lampsa-driver · rigid" in page.text("gs-status"), "the rigid preset")
    page.open_card("gs-card-optimize")
    statuses: list[str] = []

    def optimum() -> str:
        statuses.append(page.text("gs-optimize-status"))
        return page.text("gs-opt-head-speed")

    page.click("gs-optimize-run")
    shown = page.wait_for(optimum, "the optimum's head speed", timeout_s=300)
    assert any(s.startswith("optimizing:") for s in statuses), statuses  # its progress was shown
    done = cli("optimize", "--preset", "lampsa-driver", "--wrist-torque-max", "15", "--json")
    assert done.code == 0, done.stderr
    expected = json.loads(done.stdout)
    assert significant(float(shown)) == significant(expected["optimum"]["head_speed_m_s"])
    resimulated = expected["verification"]["resimulated_head_speed_m_s"]
    assert significant(float(page.text("gs-opt-resimulated"))) == significant(resimulated)
    assert significant(float(page.text("gs-opt-grid"))) == significant(expected["baseline"]["best_grid_head_speed_m_s"])
    assert "locked" in page.text("gs-optimize-phases") and "impact" in page.text("gs-optimize-phases")
