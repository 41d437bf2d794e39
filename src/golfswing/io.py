"""Output files written all at once, so an error or an interrupt never leaves half a file.

Every writer of the package goes through :func:`atomic_write`: the content is
written to a hidden temporary file beside the target and moved onto it only
when whole (``os.replace`` is atomic on one file system).  The process keeps a
list of the files it finished (:func:`written_files`), so an interrupted
command can say what it kept (:func:`kept_summary`).  A path that cannot be
written is an :class:`~golfswing.errors.OutputError` naming it; the CLI checks
its output options with :func:`output_path` and :func:`writable_folder` before
a command runs.
"""

from __future__ import annotations

import os
import signal
import tempfile
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from golfswing.errors import OutputError

_written: list[Path] = []


def output_path(path: object, what: str = "output file") -> Path:
    """``path`` as a Path if a file can be written there, else OutputError naming ``what`` and the path.

    Nothing is left behind: the nearest existing folder above the file must be
    a folder a file (or a sub-folder) can be made in, tried with a temporary
    entry that is removed at once (the folders below it are made when the file
    is written), and the path itself must not be a folder.
    """
    if not isinstance(path, (str, os.PathLike)) or str(path) == "":
        raise OutputError(f"{what}: expected a file path, got {path!r}")
    target = Path(path)
    if target.is_dir():
        raise OutputError(f"{what} {target}: is a folder, not a file")
    writable_folder(target.parent, what, target)
    return target


def writable_folder(folder: object, what: str = "output folder", shown: Path | None = None) -> Path:
    """``folder`` as a Path if it exists as a writable folder or can be created, else OutputError."""
    if not isinstance(folder, (str, os.PathLike)) or str(folder) == "":
        raise OutputError(f"{what}: expected a folder path, got {folder!r}")
    folder = Path(folder)
    named = shown if shown is not None else folder
    probe = folder
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if probe.exists() and not probe.is_dir():
        raise OutputError(f"{what} {named}: cannot create folder {folder} ({probe} is a file)")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise OutputError(f"{what} {named}: cannot write into {probe} (permission denied)")
    try:  # the permission bits do not tell everything (root, read-only and virtual file systems): try it
        with _interrupt_deferred():  # a Ctrl-C between making the trial entry and removing it would leave it
            if probe == folder:
                fd, trial = tempfile.mkstemp(prefix=".golfswing-probe-", dir=probe)
                os.close(fd)
                os.unlink(trial)
            else:
                os.rmdir(tempfile.mkdtemp(prefix=".golfswing-probe-", dir=probe))
    except OSError as exc:
        raise OutputError(f"{what} {named}: cannot write into {probe} ({exc.strerror or exc})") from None
    return folder


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` then move the finished file onto ``path``.

    On any exception (KeyboardInterrupt included) the temporary file is removed
    and ``path`` is left as it was; a folder that cannot be made or a file that
    cannot be written is an OutputError naming the path.
    """
    path = output_path(path)
    tmp_path: Path | None = None
    moving = False
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with _interrupt_deferred():  # a Ctrl-C between making the file and naming it would leave it behind
            fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
            tmp_path = Path(tmp)
        os.close(fd)
        write(tmp_path)
        os.chmod(tmp_path, 0o666 & ~_umask())  # mkstemp makes the file private; give it the usual mode
        moving = True
        os.replace(tmp_path, path)
    except OutputError:
        raise
    except OSError as exc:
        raise OutputError(f"{path}: cannot write ({exc.strerror or exc})") from None
    finally:
        if tmp_path is not None:
            _settle(tmp_path, path, moving)
    return path


def _settle(tmp_path: Path, path: Path, moving: bool) -> None:
    """Remove the temporary file never moved onto ``path``, or count ``path`` once it was (whole, even when
    Ctrl-C arrived just after the move), with SIGINT held meanwhile.

    A Ctrl-C can still land while the hold is being set up, before the work: then the work is done again and
    the interrupt raised after it.  Seen in CI (one run of many): a file moved into place but not counted.
    """
    interrupted: KeyboardInterrupt | None = None
    counted = False
    while True:
        try:
            with _interrupt_deferred():
                if tmp_path.exists():
                    tmp_path.unlink()
                elif moving and not counted:
                    _written.append(path)
                    counted = True
            break
        except KeyboardInterrupt as exc:
            interrupted = exc
    if interrupted is not None:
        raise interrupted


@contextmanager
def _interrupt_deferred() -> Iterator[None]:
    """Hold a SIGINT that arrives inside the block and raise it again at the block's end, under the previous
    handler, whatever it is (Python's KeyboardInterrupt, the default's termination, or ignored).

    Only the main thread may set signal handlers (and only it receives KeyboardInterrupt), and a handler not set
    from Python (None) cannot be put back: there this does nothing.  Seen in CI (one run of many): a Ctrl-C sent
    the moment the temporary file appeared left it behind.
    """
    previous = signal.getsignal(signal.SIGINT)
    if threading.current_thread() is not threading.main_thread() or previous is None:
        yield
        return
    held: list[int] = []
    signal.signal(signal.SIGINT, lambda number, frame: held.append(number))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if held:
            signal.raise_signal(signal.SIGINT)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically."""
    return atomic_write(path, lambda tmp: tmp.write_text(text))


def written_files() -> list[Path]:
    """The files this process has finished writing through :func:`atomic_write`, in order."""
    return list(_written)


def kept_summary(limit: int = 4) -> str:
    """What an interrupted run kept: "nothing written", one file, or the folders and how many files each."""
    files = list(dict.fromkeys(_written))
    if not files:
        return "nothing written"
    if len(files) == 1:
        return f"kept {files[0]} (whole)"
    folders: dict[Path, int] = {}
    for file in files:
        folders[file.parent] = folders.get(file.parent, 0) + 1
    shown = [f"{folder} ({count})" for folder, count in list(folders.items())[:limit]]
    more = f" and {len(folders) - limit} more folders" if len(folders) > limit else ""
    return f"kept {len(files)} whole files written before it: {', '.join(shown)}{more}"


def _umask() -> int:
    """The process's file-creation mask (reading it means setting it, so set it back)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask
