"""Drive the explorer in Debian's headless Chromium (Selenium): for the browser test, the redraw
benchmark and the screenshot in the docs.

:func:`running_explorer` starts ``golfswing explore`` on 127.0.0.1 and a free
port in a child process and stops it again; :class:`ExplorerPage` opens it and
works its controls as a person would (typing into the number boxes, clicking
the buttons), reading what the page shows.  Panel draws its widgets inside
shadow roots, so elements are found by their ``gs-...`` CSS classes through
every shadow root.  Selenium comes with the ``test`` extra.
"""

from __future__ import annotations

import contextlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
INSTALL_HINT = (
    "Chromium not found: install Debian's chromium and chromium-driver (apt-get install chromium chromium-driver)"
)
CHROMIUM_FLAGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
)

# every element matching a CSS selector, through all shadow roots
_DEEP_QUERY = """
function deep(root, selector, out) {
  root.querySelectorAll(selector).forEach(e => out.push(e));
  root.querySelectorAll('*').forEach(e => { if (e.shadowRoot) deep(e.shadowRoot, selector, out); });
  return out;
}
"""


def _free_port() -> int:
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@dataclass(frozen=True)
class RunningExplorer:
    """A ``golfswing explore`` child process: where it answers and its process id."""

    url: str
    pid: int


@contextlib.contextmanager
def running_explorer(*args: str) -> Iterator[RunningExplorer]:
    """``golfswing explore --no-browser`` on 127.0.0.1 and a free port for the ``with`` block, stopped after it."""
    port = _free_port()
    command = [sys.executable, "-m", "golfswing", "explore", "--no-browser", "--port", str(port), *args]
    url = f"http://127.0.0.1:{port}/"
    with tempfile.TemporaryFile("w+") as errors:
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=errors, text=True)
        try:
            assert process.stdout is not None
            # the server prints its address once its socket listens (the page is built on the first visit)
            line = process.stdout.readline()
            if url not in line:
                process.wait(timeout=30)
                errors.seek(0)
                raise RuntimeError(f"golfswing explore did not start: {line}{errors.read()}")
            # keep reading, so that nothing the server prints can fill the pipe and stall it
            threading.Thread(target=process.stdout.read, daemon=True).start()
            yield RunningExplorer(url, process.pid)
        finally:
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
            if process.stdout is not None:
                process.stdout.close()


def chromium(download_dir: Path | None = None, window: tuple[int, int] = (1400, 1000)) -> Any:
    """A headless Chromium WebDriver; downloads go to ``download_dir``."""
    if CHROMIUM is None or CHROMEDRIVER is None:
        raise RuntimeError(INSTALL_HINT)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in (*CHROMIUM_FLAGS, f"--window-size={window[0]},{window[1]}"):
        options.add_argument(flag)
    if download_dir is not None:
        options.add_experimental_option(
            "prefs", {"download.default_directory": str(download_dir), "download.prompt_for_download": False}
        )
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    if download_dir is not None:
        driver.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(download_dir)})
    return driver


class ExplorerPage:
    """The explorer open in a browser, worked through its ``gs-...`` classes."""

    def __init__(self, driver: Any, url: str, timeout_s: float = 60.0) -> None:
        self.driver = driver
        self.timeout_s = timeout_s
        driver.set_page_load_timeout(timeout_s)
        driver.get(url)
        self.wait_for(lambda: _is_number(self.text("gs-head-speed")), "the first swing's head speed")

    # -- reading -------------------------------------------------------------
    def elements(self, css_class: str) -> list[Any]:
        return self.driver.execute_script(_DEEP_QUERY + "return deep(document, arguments[0], []);", f".{css_class}")

    def element(self, css_class: str) -> Any:
        found = self.elements(css_class)
        if not found:
            raise LookupError(f"no element of class {css_class!r} on the page")
        return found[0]

    def text(self, css_class: str) -> str:
        """The text of the first element of ``css_class`` (inside its shadow root too); "" if none."""
        return self.driver.execute_script(
            _DEEP_QUERY
            + "const e = deep(document, arguments[0], [])[0];"
            + "if (!e) return '';"
            + "const inner = e.shadowRoot ? Array.from(e.shadowRoot.children)"
            + "  .filter(c => !['STYLE', 'LINK'].includes(c.tagName)).map(c => c.innerText).join(' ') : '';"
            + "return inner + (e.innerText || '');",
            f".{css_class}",
        ).strip()

    def visible_text(self, css_class: str) -> str:
        """Like :meth:`text`, but "" when the element is hidden."""
        element = self.elements(css_class)
        if not element or not self.driver.execute_script("return arguments[0].checkVisibility();", element[0]):
            return ""
        return self.text(css_class)

    def head_speed(self) -> str:
        return self.text("gs-head-speed")

    def error(self, key: str) -> str:
        """The error shown beside control ``key`` ("" when there is none)."""
        return self.visible_text(f"gs-error-{key.replace('.', '-')}")

    def wait_for(self, condition: Callable[[], Any], what: str, timeout_s: float | None = None) -> Any:
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            value = condition()
            if value:
                return value
            if time.monotonic() > deadline:
                raise TimeoutError(f"the explorer page did not show {what} in time")
            time.sleep(0.02)

    # -- working the controls ------------------------------------------------
    def _press(self, element: Any) -> None:
        """Scroll ``element`` to the middle of its scrolling box (the sidebar scrolls on its own), then click it."""
        self.driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", element)
        element.click()

    def _input(self, key: str) -> Any:
        host = self.element(f"gs-control-{key.replace('.', '-')}")
        return host.shadow_root.find_element("css selector", "input")

    def type_into(self, key: str, value: float | str) -> None:
        """Replace the text of control ``key``'s box with ``value`` and press Enter, as a person would."""
        from selenium.webdriver.common.keys import Keys

        box = self._input(key)
        self._press(box)
        old = box.get_attribute("value") or ""
        box.send_keys(Keys.END + Keys.BACKSPACE * len(old) + f"{value}{Keys.ENTER}")

    def choose(self, key: str, label: str) -> None:
        """Click the button labelled ``label`` of button-group control ``key``."""
        host = self.element(f"gs-control-{key.replace('.', '-')}")
        for button in host.shadow_root.find_elements("css selector", "button"):
            if button.text.strip() == label:
                self._press(button)
                return
        raise LookupError(f"control {key!r} has no button {label!r}")

    def click(self, css_class: str) -> None:
        """Click the button of the widget of ``css_class`` (Pin, Unpin, downloads)."""
        host = self.element(css_class)
        self._press(host.shadow_root.find_element("css selector", "button, a"))

    def upload(self, css_class: str, path: Path) -> None:
        """Choose ``path`` in the file picker of the upload widget of ``css_class``."""
        host = self.element(css_class)
        host.shadow_root.find_element("css selector", "input[type=file]").send_keys(str(path))

    def open_card(self, css_class: str) -> None:
        """Unfold a collapsed card by clicking its header."""
        host = self.element(css_class)
        self._press(host.shadow_root.find_element("css selector", ".card-header"))

    def changed_head_speed(self, action: Callable[[], None], what: str) -> str:
        """Do ``action`` and return the head speed once the page shows a new one."""
        before = self.head_speed()
        action()
        return self.wait_for(lambda: (s := self.head_speed()) != before and _is_number(s) and s, what)

    def redraw_ms(self, key: str, value: float) -> float:
        """Milliseconds from typing ``value`` into ``key`` (its change event) until the new swing is drawn.

        Timed in the page: from the box's change event until the status line
        (sent with the numbers and the figures' data, in one message) names
        the new swing and two animation frames have passed (Bokeh paints the
        figures' canvases on the next frame).  ``value`` must differ from the
        box's current value.
        """
        self.driver.execute_script(
            _DEEP_QUERY
            + """
            // the status line names the set-up and its head speed, so it changes with every new swing
            const box = arguments[0], pane = deep(document, '.gs-status', [])[0];
            const cell = () => pane.shadowRoot.textContent;
            const before = cell();
            const timing = {start: null, end: null};
            box.addEventListener('change', () => { timing.start = performance.now(); }, {once: true});
            window.__gsRedraw = new Promise(resolve => {
              const watch = new MutationObserver(() => {
                if (cell() !== before && timing.start !== null) {
                  watch.disconnect();
                  const done = () => { timing.end = performance.now(); resolve(timing.end - timing.start); };
                  requestAnimationFrame(() => requestAnimationFrame(done));
                }
              });
              watch.observe(pane.shadowRoot, {subtree: true, childList: true, characterData: true});
            });
            """,
            self._input(key),
        )
        self.type_into(key, value)
        # one waiting script, not a poll: polling would take the browser's time from what is being timed
        self.driver.set_script_timeout(self.timeout_s)
        done = "arguments[arguments.length - 1]"
        return float(self.driver.execute_async_script(f"window.__gsRedraw.then({done});"))

    def download(self, css_class: str, folder: Path, name: str) -> Path:
        """Click a download button and return the file once the browser has written it."""
        target = folder / name
        if target.exists():
            target.unlink()
        self.click(css_class)
        self.wait_for(lambda: target.is_file() and target.stat().st_size > 0, f"the download {name}")
        return target

    def screenshot(self, path: Path) -> Path:
        self.driver.save_screenshot(str(path))
        return path


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def main(argv: list[str] | None = None) -> None:
    """``python -m golfswing.visualisation.explorer.browser OUT.png [--optimize]``: the screenshots of the docs.

    By default an AW swing over a pinned one (docs/img/explorer.png); with ``--optimize`` the optimal wrist
    torque of the Optimize card over the swing's, its numbers and phases (docs/img/explorer-optimize.png).
    """
    args = sys.argv[1:] if argv is None else argv
    optimize = "--optimize" in args
    names = [a for a in args if a != "--optimize"]
    out = Path(names[0] if names else ("docs/img/explorer-optimize.png" if optimize else "docs/img/explorer.png"))
    with running_explorer() as server:
        driver = chromium(window=(1500, 1400 if optimize else 1150))
        try:
            page = ExplorerPage(driver, server.url)
            if optimize:
                _optimized(page)
            else:
                page.changed_head_speed(lambda: page.choose("action", "AW"), "the AW swing")
                page.changed_head_speed(lambda: page.type_into("onset_deg", 200), "the AW swing")
                page.click("gs-pin")
                page.changed_head_speed(lambda: page.type_into("onset_deg", 230), "the second AW swing")
            time.sleep(1.0)
            page.screenshot(out)
        finally:
            driver.quit()
    print(f"wrote {out}")


def _optimized(page: ExplorerPage) -> None:
    """The optimum on the page, the torques tab open and the Optimize card in view."""
    page.open_card("gs-card-optimize")
    page.click("gs-optimize-run")
    page.wait_for(lambda: page.text("gs-opt-head-speed"), "the optimum", timeout_s=300)
    tabs = page.element("gs-tabs")
    for tab in tabs.shadow_root.find_elements("css selector", ".bk-tab"):
        if tab.text.startswith("Torques"):
            page._press(tab)
    page.driver.execute_script("arguments[0].scrollIntoView({block: 'end'});", page.element("gs-optimize-phases"))


if __name__ == "__main__":
    main()
