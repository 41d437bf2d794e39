"""The explorer's redraw latency in a real browser, beside the swing's bare compute time.

Starts ``golfswing explore`` on 127.0.0.1, opens it in headless Chromium and
changes a number box ``--repeat`` times per case:

- rigid: the AW onset on the lampsa-driver preset (budget 200 ms);
- flexible: the shaft's EI on the driver preset (budget 1 s);
- rigid+opt: the rigid case again while the page's Optimize job (``golfswing.optimize``
  for lampsa-driver, T = 15 N m, on its worker thread) is running; a redraw counts
  only when the job was running both when it was typed and when it was drawn (the
  job is started again whenever it finishes).

Each redraw is timed in the page, from the box's change event until the
page shows the new swing and two animation frames have passed (Bokeh paints
the figures on the next frame): server compute, both websocket hops and the
browser's update.  The baseline, run side by side in this process, is the same
swing's bare cost (``Setup.simulate`` plus the drawing's sampling), and the
same round trip on a minimal Panel page (one number box, one line of 300
points, one number): what any Panel page costs on this machine at this load.
The machine's load is printed, since the 2 cores are shared; the CPU the
server and the browser spend per redraw is printed too.

    .venv/bin/python benchmarks/bench_explorer.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable

from golfswing.visualisation.explorer.app import free_port
from golfswing.visualisation.explorer.browser import ExplorerPage, chromium, running_explorer
from golfswing.visualisation.explorer.state import Setup
from golfswing.visualisation.explorer.views import SwingDrawing

BUDGET_MS = {"rigid": 200.0, "flexible": 1000.0, "rigid+opt": 200.0}
CASES = ("rigid", "flexible", "rigid+opt")


def tree_cpu_s(root_pids: list[int]) -> float:
    """CPU seconds (user + system) used so far by these processes and all their descendants (Linux /proc)."""
    parents: dict[int, int] = {}
    times: dict[int, float] = {}
    tick = os.sysconf("SC_CLK_TCK")
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as handle:
                fields = handle.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(entry)] = int(fields[1])
        times[int(entry)] = (int(fields[11]) + int(fields[12])) / tick
    total = 0.0
    for pid, cpu in times.items():
        walk = pid
        while walk > 1 and walk not in root_pids:
            walk = parents.get(walk, 1)
        if walk in root_pids:
            total += cpu
    return total


def bare_ms(make: Callable[[int], Setup], repeat: int) -> list[float]:
    """The swing and its drawing computed in this process (the floor of any redraw)."""
    SwingDrawing.of(make(0).simulate())  # warm-up: kernels loaded
    times = []
    for k in range(repeat):
        start = time.perf_counter()
        SwingDrawing.of(make(k).simulate())
        times.append(1e3 * (time.perf_counter() - start))
    return times


def report(case: str, bare: list[float], page: list[float], cpu_ms: float, minimal: list[float]) -> None:
    median = statistics.median(page)
    p90 = sorted(page)[max(0, round(0.9 * len(page)) - 1)]
    print(
        f"{case:9s} redraw median {median:6.1f} ms, p90 {p90:6.1f}, max {max(page):6.1f} (budget "
        f"{BUDGET_MS[case]:4.0f}: {'met' if p90 <= BUDGET_MS[case] else 'NOT met'} at p90) | bare compute "
        f"{statistics.median(bare):6.1f} ms | minimal Panel page {statistics.median(minimal):5.1f} ms | "
        f"explorer / minimal {median / statistics.median(minimal):4.1f} | CPU per redraw {cpu_ms:5.0f} ms"
    )


def minimal_page_ms(repeat: int) -> list[float]:
    """Redraws of a minimal Panel page served from this process, timed like the explorer's."""
    import threading

    import numpy as np
    import panel as pn
    from bokeh.models import ColumnDataSource
    from bokeh.plotting import figure

    def page() -> pn.Column:
        box = pn.widgets.FloatInput(name="x", value=1.0, css_classes=["gs-control-onset_deg"])
        source = ColumnDataSource({"x": np.arange(300.0), "y": np.zeros(300)})
        plot = figure(height=300, sizing_mode="stretch_width")
        plot.line("x", "y", source=source)
        number = pn.pane.HTML(
            "<table><tr><td class='gs-head-speed'>1</td></tr></table>", css_classes=["gs-numbers-pane", "gs-status"]
        )

        def redraw(event: object) -> None:
            value = float(event.new)  # type: ignore[attr-defined]
            source.data = {"x": np.arange(300.0), "y": np.sin(np.arange(300.0) * value / 30.0)}
            number.object = f"<table><tr><td class='gs-head-speed'>{2 * value}</td></tr></table>"

        box.param.watch(redraw, "value")
        return pn.Column(box, number, plot)

    port = free_port()
    server = pn.serve(
        {"/": page},
        port=port,
        address="127.0.0.1",
        show=False,
        start=False,
        verbose=False,
        websocket_origin=[f"127.0.0.1:{port}"],
    )
    server.start()
    threading.Thread(target=server.io_loop.start, daemon=True).start()
    driver = chromium()
    try:
        minimal = ExplorerPage(driver, f"http://127.0.0.1:{port}/", timeout_s=120)
        minimal.redraw_ms("onset_deg", 199)
        return [minimal.redraw_ms("onset_deg", 200 + k) for k in range(repeat)]
    finally:
        driver.quit()
        server.io_loop.add_callback(server.stop)


def measured_redraws(page: ExplorerPage, pids: list[int], key: str, values: list[float]) -> tuple[list[float], float]:
    """Redraw times of ``values`` typed into ``key``, and the CPU the server and browser spent per redraw (ms)."""
    page.redraw_ms(key, values[0] - 1)  # the first redraw of a kind also loads code in the browser
    cpu_before = tree_cpu_s(pids)
    times = [page.redraw_ms(key, value) for value in values]
    return times, 1e3 * (tree_cpu_s(pids) - cpu_before) / len(values)


def redraws_during_optimization(page: ExplorerPage, key: str, first: float, count: int) -> tuple[list[float], int]:
    """``count`` redraw times of new values typed into ``key`` (from ``first`` up, one apart) while the Optimize
    job runs, and how many jobs were started for them."""

    def running() -> bool:
        return page.text("gs-optimize-status").startswith("optimizing:")

    page.open_card("gs-card-optimize")
    times: list[float] = []
    jobs = 0
    value = first
    while len(times) < count:
        if not running():
            page.wait_for(lambda: not _run_disabled(page), "the Optimize button", 300)
            page.click("gs-optimize-run")
            jobs += 1
            page.wait_for(lambda: running() and "IPOPT" in page.text("gs-optimize-status"), "the job's IPOPT", 300)
        elapsed = page.redraw_ms(key, value)  # a new value each time: an unchanged box sends no change event
        value += 1.0
        if running():  # the job was running from before the change until after the drawing
            times.append(elapsed)
    return times, jobs


def _run_disabled(page: ExplorerPage) -> bool:
    host = page.element("gs-optimize-run")
    return bool(page.driver.execute_script("return arguments[0].shadowRoot.querySelector('button').disabled;", host))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10, help="changes per case (default 10)")
    args = parser.parse_args()
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} cores")

    def rigid(k: int) -> Setup:
        return Setup.from_preset("lampsa-driver", action="AW").with_value("onset_deg", 200.0 + k)

    def flexible(k: int) -> Setup:
        return Setup.from_preset("driver").with_value("shaft.flexural_rigidity_N_m2", 30.0 + k)

    bare = {"rigid": bare_ms(rigid, args.repeat), "flexible": bare_ms(flexible, args.repeat)}
    bare["rigid+opt"] = bare["rigid"]
    minimal = minimal_page_ms(args.repeat)
    results: dict[str, tuple[list[float], float]] = {}
    with running_explorer() as server:
        driver = chromium()
        try:
            page = ExplorerPage(driver, server.url, timeout_s=120)
            pids = [server.pid, driver.service.process.pid]
            page.changed_head_speed(lambda: page.choose("action", "AW"), "the AW swing")
            onsets = [200.0 + k for k in range(args.repeat)]
            results["rigid"] = measured_redraws(page, pids, "onset_deg", onsets)
            cpu_before = tree_cpu_s(pids)
            during, jobs = redraws_during_optimization(page, "onset_deg", 240.0, args.repeat)
            results["rigid+opt"] = (during, 1e3 * (tree_cpu_s(pids) - cpu_before) / len(during))
            print(f"rigid+opt: {len(during)} redraws during {jobs} optimizations")
            page.changed_head_speed(lambda: page.choose("action", "NW"), "the NW swing")
            page.changed_head_speed(lambda: page.choose("model", "flexible"), "the flexible swing")
            stiffness = [30.0 + k for k in range(args.repeat)]
            results["flexible"] = measured_redraws(page, pids, "shaft.flexural_rigidity_N_m2", stiffness)
        finally:
            driver.quit()
    for case in CASES:
        report(case, bare[case], *results[case], minimal)
    print(f"load average after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("CPU per redraw: the explorer's server and the browser's processes together (typing included).")


if __name__ == "__main__":
    main()
