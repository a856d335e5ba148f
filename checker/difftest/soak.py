"""One job of a differential soak: draw the spec of a seed, judge it, shrink what it finds.

:func:`soak_one` is a pure function of a :class:`SoakJob` (plain data) giving a
:class:`SoakOutcome` (plain data), so the campaign's back ends
(:func:`checker.campaign.backend`: this process, worker processes, Ray) run it as they run
a fuzz run. It never raises: a spec whose judging raises, or runs past the job's wall
limit, is an outcome with ``error`` set (itself a finding), so one bad spec cannot stop a
soak. In a worker process a watchdog also ends the process if the job outlives twice its
limit in code that does not return to Python (the soak then retries the job alone).
"""

from __future__ import annotations

import os
import signal
import tempfile
import threading
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from checker.difftest.environment import Env
from checker.difftest.grammar import RandomChooser, SpecTerm, draw_spec
from checker.difftest.oracle import Judgement, judge
from checker.difftest.render import render
from checker.difftest.shrink import shrink
from frob_spec.limits import WORKER_MEMORY, limit_memory

__all__ = ["SoakJob", "SoakOutcome", "soak_one", "spec_of", "MEMORY_LIMIT"]

MEMORY_LIMIT = WORKER_MEMORY
"""Bytes of address space a soak worker process may use (a runaway solver is stopped)."""


@dataclass(frozen=True)
class SoakJob:
    seed: int
    size: int = 8
    timeout: float = 0.5  # seconds per property of the check
    wall: float = 30.0  # seconds for the whole job (judging; shrinking has its own)
    inside: int = 2
    outside: int = 1
    shrink: float = 0.0  # seconds to shrink a finding in (0: do not)
    term: SpecTerm | None = None  # judge this spec, not the seed's draw (a frozen finding)


@dataclass(frozen=True)
class SoakOutcome:
    seed: int
    seconds: float
    verdicts: dict[str, str] = field(default_factory=dict)
    signatures: tuple[str, ...] = ()
    error: str | None = None
    judgement: dict[str, Any] | None = None  # the whole judgement, when it found something
    shrunk: dict[str, Any] | None = None  # the shrunk spec's judgement
    runs: int = 0
    skipped: bool = False  # too big to judge

    @property
    def finding(self) -> bool:
        return bool(self.signatures) or self.error is not None


def spec_of(seed: int, size: int = 8) -> SpecTerm:
    """The spec term of a soak seed (the same in every process)."""
    return draw_spec(RandomChooser(f"spec:{seed}"), size)


class _Hung(BaseException):
    """The job ran past its wall limit (a BaseException: nothing inside may catch it)."""


def _on_alarm(signum: int, frame: Any) -> None:
    raise _Hung


_limited = False


def _limit_memory() -> None:
    global _limited
    if not _limited:
        _limited = True
        limit_memory(MEMORY_LIMIT)


class _Limit:
    """A wall-clock limit: SIGALRM in the main thread, and (in a worker process) a
    watchdog that ends the process if the job outlives twice the limit."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds
        self.main = threading.current_thread() is threading.main_thread()
        self.watchdog: threading.Timer | None = None

    def __enter__(self) -> _Limit:
        if self.main:
            self.old = signal.signal(signal.SIGALRM, _on_alarm)
            signal.setitimer(signal.ITIMER_REAL, self.seconds)
        import multiprocessing

        if multiprocessing.parent_process() is not None or os.environ.get("RAY_WORKER_MODE"):
            self.watchdog = threading.Timer(2 * self.seconds + 5, os._exit, (70,))
            self.watchdog.daemon = True
            self.watchdog.start()
        return self

    def __exit__(self, *_: Any) -> None:
        if self.main:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self.old)
        if self.watchdog is not None:
            self.watchdog.cancel()


def soak_one(job: SoakJob) -> SoakOutcome:
    """Judge the spec of ``job.seed``; never raises."""
    import multiprocessing

    if multiprocessing.parent_process() is not None:
        _limit_memory()
    t0 = time.perf_counter()
    term: SpecTerm | None = None
    try:
        with tempfile.TemporaryDirectory(prefix="difftest-") as d, _Limit(job.wall):
            term = job.term if job.term is not None else spec_of(job.seed, job.size)
            j = judge(term, Path(d), env_chooser=RandomChooser(f"env:{job.seed}"),
                      inside_runs=job.inside, outside_runs=job.outside, timeout=job.timeout)
    except _Hung:
        return SoakOutcome(job.seed, time.perf_counter() - t0,
                           error=f"hung: judging took more than {job.wall:g} s",
                           judgement=_bare(term))
    except BaseException as e:  # MemoryError, a crash of the harness itself
        if isinstance(e, KeyboardInterrupt):
            raise
        return SoakOutcome(job.seed, time.perf_counter() - t0,
                           error="crash: " + traceback.format_exc(limit=8), judgement=_bare(term))
    signatures = tuple(sorted({f.signature() for f in j.findings}))
    if not signatures:
        return SoakOutcome(job.seed, time.perf_counter() - t0, j.verdicts, runs=j.runs,
                           skipped=j.skipped)
    shrunk = _shrink(j, job) if job.shrink > 0 else None
    return SoakOutcome(job.seed, time.perf_counter() - t0, j.verdicts, signatures, None,
                       j.to_json(), shrunk, j.runs)


def _bare(term: SpecTerm | None) -> dict[str, Any] | None:
    return None if term is None else {"term": repr(term), "source": render(term)}


def _shrink(j: Judgement, job: SoakJob) -> dict[str, Any] | None:
    """The judgement of the smallest spec that still fails as ``j``'s first finding does
    (its environments kept as they are)."""
    want = j.findings[0].signature()
    envs: list[Env] = j.envs
    try:
        with tempfile.TemporaryDirectory(prefix="difftest-shrink-") as d, \
                _Limit(job.shrink + job.wall):
            folder = Path(d)

            def fails(t: SpecTerm) -> bool:
                got = judge(t, folder, envs=envs, timeout=job.timeout)
                return any(f.signature() == want for f in got.findings)

            small = shrink(j.term, fails, budget=job.shrink)
            return judge(small, folder, envs=envs, timeout=job.timeout).to_json()
    except _Hung:
        return None
    except Exception:
        return {"error": traceback.format_exc(limit=6)}
