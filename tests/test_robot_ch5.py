"""`golfswing reproduce ch5`: every finding of section 5.5 reproduced, files written."""

from __future__ import annotations

import pandas as pd

from golfswing.reproduction import run_chapter


def test_reproduce_ch5_writes_the_report_and_agrees(tmp_path):
    report = run_chapter("ch5", tmp_path)
    bad = [c.quantity for c in report.comparisons if c.within_tolerance is False]
    assert not bad, bad
    text = (tmp_path / "report.md").read_text()
    for number in ("2.86", "1.16", "5.16", "2.3"):
        assert number in text
    for figure in report.figures:
        assert (tmp_path / figure.filename).read_bytes()[:4] == b"\x89PNG"
    tracking = pd.read_csv(tmp_path / "tracking.csv")
    main = tracking[tracking["case"] == "main"]
    assert sorted(set(main["period_ms"])) == [1.0, 4.0, 10.0] and set(main["golfer"]) == {"H1", "H2", "H3"}
    # the ablation: forces sampled at the instant instead of averaged make 4 ms worse
    sampled = tracking[(tracking["case"].str.startswith("forces sampled")) & (tracking["period_ms"] == 4.0)]
    averaged = main[(main["golfer"] == "H3") & (main["period_ms"] == 4.0)]
    assert sampled["alpha_rate_max_over_peak"].iloc[0] > averaged["alpha_rate_max_over_peak"].iloc[0]
