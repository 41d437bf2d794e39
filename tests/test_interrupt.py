"""Ctrl-C leaves nothing half-written and says what was kept (issue 14, item 4).

Each test starts a real ``golfswing`` process, sends it SIGINT while it is computing or writing its
files, and checks: exit code 130, no temporary (hidden) file left, every file on disk whole and
named by the message, nothing else claimed.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from golfswing import io

CLI = [sys.executable, "-c", "from golfswing.cli.main import main; main()"]
TIMEOUT_S = 300.0


def start(args: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen([*CLI, *args], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for(condition, proc: subprocess.Popen, what: str) -> None:
    """Poll ``condition`` every 2 ms until it holds; fail if the process ends first."""
    deadline = time.monotonic() + TIMEOUT_S
    while not condition():
        if proc.poll() is not None:
            pytest.fail(f"the command ended (exit {proc.returncode}) before {what}: {proc.stderr.read()}")
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.002)


def interrupt(proc: subprocess.Popen) -> str:
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    line = [x for x in err.splitlines() if x.startswith("golfswing: interrupted")]
    assert len(line) == 1, err
    return line[0]


def files_under(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if p.is_file())


def check_kept(message: str, folder: Path) -> list[Path]:
    """No temporary file is left, and the message accounts for exactly the files on disk."""
    files = files_under(folder)
    assert [p for p in files if p.name.startswith(".")] == [], "a temporary file was left behind"
    assert message.endswith("no partial file left")
    if not files:
        assert "nothing written" in message
    elif len(files) == 1:
        assert f"kept {files[0].relative_to(folder)} (whole)" in message
    else:
        count = int(re.search(r"kept (\d+) whole files", message).group(1))
        assert count == len(files), message
    return files


def anything_in(folder: Path):
    return lambda: any(p.is_file() for p in folder.rglob("*"))


def test_interrupted_robot_while_writing(tmp_path):
    proc = start(
        ["robot", "--golfer", "H3", "--period-ms", "4", "--plot", "out/h3.png", "--csv", "out/h3.csv"], tmp_path
    )
    out = tmp_path / "out"
    wait_for(anything_in(out), proc, "the first file (or its temporary file) appeared")
    message = interrupt(proc)
    files = check_kept(message, out)
    for file in files:  # whatever was kept is whole
        if file.suffix == ".png":
            assert file.read_bytes()[-8:-4] == b"IEND"
        else:
            assert file.read_text().endswith("\n")


def test_interrupted_sweep_while_computing(tmp_path):
    torques = [arg for t in range(1, 41) for arg in ("--wrist-torque", str(t))]
    args = ["sweep", "--action", "PAW", *torques, "--csv", "grid.csv", "--parquet", "grid.parquet", "--quiet"]
    proc = start(args, tmp_path)
    # start-up (numpy, pandas, numba, the cached kernel) takes about 2 s of CPU, this sweep about 12 s more;
    # it writes only at the end, so at 4 s it is computing
    wait_for(lambda: cpu_seconds(proc) > 4.0, proc, "the sweep had computed for a while")
    message = interrupt(proc)
    assert check_kept(message, tmp_path) == []
    assert "interrupted; nothing written" in message


def cpu_seconds(proc: subprocess.Popen) -> float:
    """User + system CPU time of the process so far (s), from /proc."""
    try:
        fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


@pytest.mark.slow
def test_interrupted_reproduce_keeps_whole_files_only(tmp_path):
    out = tmp_path / "report"
    proc = start(["reproduce", "ch4", "--out", str(out), "--quiet"], tmp_path)
    finished = lambda: len([p for p in files_under(out) if not p.name.startswith(".")]) >= 2  # noqa: E731
    wait_for(finished, proc, "the chapter had written two files")
    message = interrupt(proc)
    files = check_kept(message, out)
    assert len(files) >= 2 and f"{out} ({len(files)})" in message
    assert not (out / "chapter.json").exists()  # the chapter was cut short: its report is not claimed


def test_kept_summary_counts_whole_files(tmp_path, monkeypatch):
    monkeypatch.setattr(io, "_written", [])
    assert io.kept_summary() == "nothing written"
    io.atomic_write_text(tmp_path / "a.txt", "a")
    assert io.kept_summary() == f"kept {tmp_path / 'a.txt'} (whole)"
    io.atomic_write_text(tmp_path / "sub" / "b.txt", "b")
    io.atomic_write_text(tmp_path / "sub" / "c.txt", "c")
    assert io.kept_summary() == f"kept 3 whole files written before it: {tmp_path} (1), {tmp_path / 'sub'} (2)"


def test_an_interrupt_inside_a_writer_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    monkeypatch.setattr(io, "_written", [])
    target = tmp_path / "table.csv"
    target.write_text("old\n")

    def half_then_ctrl_c(tmp: Path) -> None:
        tmp.write_text("half a ta")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        io.atomic_write(target, half_then_ctrl_c)
    assert target.read_text() == "old\n"
    assert files_under(tmp_path) == [target]
    assert io.written_files() == []


def _ctrl_c_inside_mkstemp(handler: Any, monkeypatch: pytest.MonkeyPatch, request: pytest.FixtureRequest) -> None:
    """``handler`` for SIGINT until the test ends, and tempfile.mkstemp sending SIGINT once it has made its file."""
    import tempfile

    previous = signal.signal(signal.SIGINT, handler)
    request.addfinalizer(lambda: signal.signal(signal.SIGINT, previous))
    monkeypatch.setattr(io, "_written", [])
    made = tempfile.mkstemp

    def make_then_ctrl_c(*args: Any, **kwargs: Any) -> Any:
        made_file = made(*args, **kwargs)
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)  # a handler not held runs here, inside mkstemp
        return made_file

    monkeypatch.setattr(tempfile, "mkstemp", make_then_ctrl_c)


def test_ctrl_c_the_moment_the_temporary_file_is_made_leaves_nothing(tmp_path, monkeypatch, request):
    """SIGINT delivered inside mkstemp, after it made the file and before it returned its name (what
    test_interrupted_robot_while_writing once hit in CI), in the folder's trial write or the file's own: the
    interrupt still comes, once the file is named, and the file is removed."""
    # Python's own handler, as in the command-line process (in CI an earlier test had left another in place)
    _ctrl_c_inside_mkstemp(signal.default_int_handler, monkeypatch, request)
    with pytest.raises(KeyboardInterrupt):
        io.writable_folder(tmp_path)
    assert files_under(tmp_path) == []
    monkeypatch.setattr(io, "output_path", lambda path, what="output file": Path(path))  # past the trial write
    with pytest.raises(KeyboardInterrupt):
        io.atomic_write_text(tmp_path / "a.txt", "a")
    assert files_under(tmp_path) == [] and io.written_files() == []
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the handler is put back


def test_a_held_ctrl_c_goes_to_whatever_handler_was_in_place(tmp_path, monkeypatch, request):
    """Held inside mkstemp and raised again at the block's end under the previous handler: ignored it stays
    ignored (the file is written), and under the default action it ends a child process by SIGINT (before, the
    held signal was dropped and the process went on).  The default action runs no cleanup, held or not; the
    command line has Python's handler, which does."""
    _ctrl_c_inside_mkstemp(signal.SIG_IGN, monkeypatch, request)
    monkeypatch.setattr(io, "output_path", lambda path, what="output file": Path(path))
    io.atomic_write_text(tmp_path / "a.txt", "a")
    assert (tmp_path / "a.txt").read_text() == "a" and files_under(tmp_path) == [tmp_path / "a.txt"]
    assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    child = (
        "import os, signal, tempfile\n"
        "from golfswing import io\n"
        "signal.signal(signal.SIGINT, signal.SIG_DFL)\n"
        "made = tempfile.mkstemp\n"
        "def make(*a, **k):\n"
        "    f = made(*a, **k)\n"
        "    os.kill(os.getpid(), signal.SIGINT)\n"
        "    return f\n"
        "tempfile.mkstemp = make\n"
        f"io.atomic_write_text({str(tmp_path / 'b' / 'b.txt')!r}, 'b')\n"
        "print('not reached')\n"
    )
    run = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=60)
    assert run.returncode == -signal.SIGINT and "not reached" not in run.stdout


@pytest.mark.parametrize("moved", [True, False])
def test_ctrl_c_while_the_cleanup_sets_up_its_hold_still_counts_or_removes_the_file(tmp_path, monkeypatch, moved):
    """A Ctrl-C that lands as the cleanup starts holding SIGINT, before its work (what
    test_interrupted_reproduce_keeps_whole_files_only once hit in CI: a file moved into place, not counted):
    the moved file is counted once, the unmoved temporary removed, and the interrupt still comes."""
    from contextlib import contextmanager

    monkeypatch.setattr(io, "_written", [])
    monkeypatch.setattr(io, "output_path", lambda path, what="output file": Path(path))
    held = io._interrupt_deferred
    entries = []

    @contextmanager
    def interrupted_on_the_cleanups_first_entry():
        entries.append(1)
        if len(entries) == 2:  # the first is mkstemp's, the second the cleanup's
            raise KeyboardInterrupt
        with held():
            yield

    monkeypatch.setattr(io, "_interrupt_deferred", interrupted_on_the_cleanups_first_entry)
    target = tmp_path / "a.txt"

    def write(tmp: Path) -> None:
        tmp.write_text("a")
        if not moved:
            raise RuntimeError("the writer failed")

    with pytest.raises(KeyboardInterrupt):
        io.atomic_write(target, write)
    assert len(entries) == 3  # the cleanup ran again
    if moved:
        assert files_under(tmp_path) == [target] and io.written_files() == [target]
    else:
        assert files_under(tmp_path) == [] and io.written_files() == []


def test_ctrl_c_inside_an_extension_import_is_an_interrupt(monkeypatch, capsys):
    # what the run above once hit: matplotlib's Agg backend failing to initialise under Ctrl-C
    from golfswing.cli import main as cli_main

    def broken_import(*args, **kwargs):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as interrupt:
            raise ImportError("initialization failed") from interrupt

    monkeypatch.setattr(io, "_written", [])
    monkeypatch.setattr(cli_main.cli, "main", broken_import)
    with pytest.raises(SystemExit) as stop:
        cli_main.main(["presets"])
    assert stop.value.code == 130
    assert capsys.readouterr().err == "golfswing: interrupted; nothing written; no partial file left\n"
