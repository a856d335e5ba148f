"""Jobs in worker processes with a hard stop: each job has a wall-clock budget and a
memory bound, and a worker past its budget is ended, not waited for.

The stages inside a check bound themselves (the stage alarm, the solver's interrupt, the
replay's deadline), but code that never returns to Python (a solver's C++ that ignores its
interrupt, a huge integer power in a spec) can outlive all of them. Here each job runs in
a process of its own: a job that overruns ``budget`` seconds is killed, one that dies
(a crash, the memory bound) is reported as such, and the other jobs go on.
"""

from __future__ import annotations

import multiprocessing
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

from frob_spec.limits import limit_memory

__all__ = ["Outcome", "run_jobs"]


@dataclass
class Outcome:
    """How one job ended: ``value`` when it returned; otherwise ``error`` (the exception it
    raised, picklable), or ``stopped`` (why it gave no answer: past its budget, or dead)."""

    value: Any = None
    error: BaseException | None = None
    stopped: str | None = None


def _child(conn: Connection, fn: Callable[..., Any], args: tuple[Any, ...]) -> None:
    limit_memory()
    try:
        conn.send(("value", fn(*args)))
    except BaseException as e:  # sent back whole when it pickles, as text when not
        try:
            conn.send(("error", e))
        except Exception:
            conn.send(("crash", "".join(traceback.format_exception_only(e)).strip()))
    finally:
        conn.close()


def run_jobs(fn: Callable[..., Any], jobs: Sequence[tuple[Any, ...]], workers: int,
             budget: Callable[[int], float],
             done: Callable[[int, Outcome], None] | None = None) -> list[Outcome]:
    """``fn(*jobs[i])`` for every ``i``, at most ``workers`` at a time, each in its own
    process, in at most ``budget(i)`` seconds. ``done(i, outcome)`` is called as each ends.
    The outcomes come back in job order."""
    ctx = multiprocessing.get_context("fork")
    out: list[Outcome | None] = [None] * len(jobs)
    todo = list(range(len(jobs)))[::-1]
    running: dict[Connection, tuple[int, Any, float]] = {}  # conn -> (job, process, deadline)

    def finish(i: int, o: Outcome) -> None:
        out[i] = o
        if done is not None:
            done(i, o)

    while todo or running:
        while todo and len(running) < workers:
            i = todo.pop()
            mine, theirs = ctx.Pipe(duplex=False)
            p = ctx.Process(target=_child, args=(theirs, fn, jobs[i]), daemon=True)
            p.start()
            theirs.close()
            running[mine] = (i, p, time.monotonic() + budget(i))
        nearest = min(d for _, _, d in running.values())
        for conn in wait(list(running), timeout=max(0.0, nearest - time.monotonic())):
            assert isinstance(conn, Connection)
            i, p, _ = running.pop(conn)
            try:
                kind, payload = conn.recv()
            except (EOFError, OSError):
                p.join()
                finish(i, Outcome(stopped=f"the worker process died (exit code {p.exitcode}"
                                  "; out of memory, or killed)"))
                continue
            finally:
                conn.close()
            p.join()
            if kind == "value":
                finish(i, Outcome(value=payload))
            elif kind == "error":
                finish(i, Outcome(error=payload))
            else:
                finish(i, Outcome(stopped=f"the worker failed: {payload}"))
        now = time.monotonic()
        for conn, (i, p, deadline) in list(running.items()):
            if deadline <= now:  # past its budget: ended, not waited for
                del running[conn]
                p.kill()
                p.join()
                conn.close()
                finish(i, Outcome(stopped=f"hard stop: the worker ran past its "
                                  f"{budget(i):g} s budget and was ended"))
    return [o if o is not None else Outcome(stopped="never run") for o in out]
