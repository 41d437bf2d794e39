"""stop_pool ends a process pool's workers and its manager thread at once, and leaves no exit hook behind."""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import process as futures_process

from golfswing.parallel import ignore_interrupt, stop_pool


def test_stop_pool_ends_the_workers_and_the_manager_thread_and_forgets_its_wakeup_pipe():
    """Python 3.11's shutdown() forgets the manager thread, so it has to be taken first: measured in CI, the
    exit hook then wrote to the thread's closed wake-up pipe after a Ctrl-C and printed a traceback."""
    pool = ProcessPoolExecutor(max_workers=2, initializer=ignore_interrupt)
    futures = [pool.submit(time.sleep, 30.0) for _ in range(4)]
    while not all(p.is_alive() for p in (pool._processes or {}).values()) or len(pool._processes or {}) < 2:
        time.sleep(0.01)
    thread = pool._executor_manager_thread
    processes = list(pool._processes.values())
    started = time.perf_counter()
    stop_pool(pool)
    assert time.perf_counter() - started < 10.0  # not the 30 s of the running tasks
    assert not any(p.is_alive() for p in processes)
    assert thread is not None and not thread.is_alive()
    assert thread not in futures_process._threads_wakeups
    assert all(f.done() for f in futures)
