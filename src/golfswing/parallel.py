"""Local worker processes that stop cleanly: Ctrl-C goes to the parent, which ends the pool.

Shared by every command that fans work out over this machine's cores (a
study's chunks, the report's chapters).  Workers ignore SIGINT; the parent
notices Ctrl-C between waits (:func:`deferred_interrupt`) and stops the pool at
once (:func:`stop_pool`), so no worker is left running and no exit hook
prints a traceback.
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager


def available_cores() -> int:
    """The cores this process may run on (its CPU affinity where the platform tells it)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def ignore_interrupt() -> None:
    """Pool initializer: worker processes leave Ctrl-C to the parent, which stops them."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextmanager
def deferred_interrupt() -> Iterator[Callable[[], bool]]:
    """Ctrl-C sets a flag the pool loop checks between waits instead of interrupting the pool's own bookkeeping.

    A KeyboardInterrupt raised inside ``submit`` or ``wait`` leaves the executor half-updated, and its exit hook
    then prints a traceback at interpreter shutdown.  Off the main thread signals cannot be caught, so nothing changes.
    """
    if threading.current_thread() is not threading.main_thread():
        yield lambda: False
        return
    caught = threading.Event()
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.set())
    try:
        yield caught.is_set
    finally:
        signal.signal(signal.SIGINT, previous)


def stop_pool(pool: object) -> None:
    """Shut a process pool down now: queued work cancelled, running workers ended."""
    from concurrent.futures import process as futures_process

    processes = dict(getattr(pool, "_processes", None) or {})
    # the pool's manager thread, taken before shutdown(), which forgets it (Python 3.11 sets it to None
    # whether or not it waits, so a later shutdown(wait=True) joins nothing)
    thread = getattr(pool, "_executor_manager_thread", None)
    pool.shutdown(wait=False, cancel_futures=True)  # type: ignore[attr-defined]
    for process in processes.values():
        if process.is_alive():
            process.terminate()
    for process in processes.values():
        process.join(timeout=5)
    if thread is not None:
        # join it (it ends once its workers have): left running, it closes its wake-up pipe while the
        # interpreter's exit hook (concurrent.futures.process._python_exit) writes to it, a traceback after
        # Ctrl-C; and forget that pipe, so the hook does not write to it once closed
        thread.join(timeout=5)
        futures_process._threads_wakeups.pop(thread, None)  # type: ignore[attr-defined]
