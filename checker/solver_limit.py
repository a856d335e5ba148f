"""A hard time limit for one z3 call.

z3's own ``timeout`` parameter is a soft limit: it is looked at between search steps, and
some stages (preprocessing, optimisation) can run far past it. :func:`interrupt_after`
interrupts the context from another thread when the limit passes (``Z3_interrupt`` is
safe to call from another thread), so the call returns ``unknown`` ("canceled") and the
property is UNKNOWN on a timeout, as it should be.

An interrupt that lands between calls (while an assertion is added, or just after a check
returned) cancels what runs in the context then: an assertion half added, so that the next
check answers ``sat`` of a formula it never saw whole (a certificate "satisfiable" under
load, that a fresh solver finds unsat). So the :class:`Limit` says whether it fired, and
whatever was answered in an interrupted context is not an answer: the caller takes it
for ``unknown`` and does not use that context again.

One watchdog thread per process serves every limit: a thread started per solve cost
0.4 ms each, 2% of a soak that solves thousands of small formulas. A process made by
``fork`` starts its own watchdog on its first limit (the parent's thread is not in it).
"""

from __future__ import annotations

import heapq
import itertools
import os
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import z3

__all__ = ["interrupt_after", "Limit", "GRACE"]

GRACE = 0.5  # seconds past the soft limit before the context is interrupted


class Limit:
    """One armed limit: ``fired`` once the watchdog has interrupted its context."""

    __slots__ = ("fired",)

    def __init__(self) -> None:
        self.fired = False


class _Watchdog:
    """Interrupts contexts whose limits have passed, from one daemon thread."""

    def __init__(self) -> None:
        self.pid = os.getpid()
        self.cond = threading.Condition()
        self.heap: list[tuple[float, int]] = []  # (time.monotonic() deadline, token)
        self.armed: dict[int, tuple[z3.Context, Limit]] = {}
        self.tokens = itertools.count()
        self.thread = threading.Thread(target=self._run, name="z3-watchdog", daemon=True)
        self.thread.start()

    def arm(self, ctx: z3.Context, seconds: float, limit: Limit) -> int:
        with self.cond:
            token = next(self.tokens)
            self.armed[token] = (ctx, limit)
            heapq.heappush(self.heap, (time.monotonic() + seconds, token))
            self.cond.notify()
            return token

    def disarm(self, token: int) -> None:
        with self.cond:
            self.armed.pop(token, None)

    def _run(self) -> None:
        while True:
            with self.cond:
                while self.heap and self.heap[0][1] not in self.armed:
                    heapq.heappop(self.heap)  # disarmed: forget it
                if not self.heap:
                    self.cond.wait()
                    continue
                deadline, token = self.heap[0]
                left = deadline - time.monotonic()
                if left > 0:
                    self.cond.wait(left)
                    continue
                heapq.heappop(self.heap)
                # under the lock: once disarm returns, its context is never interrupted
                ctx, limit = self.armed.pop(token)
                limit.fired = True
                ctx.interrupt()


_WATCHDOG: _Watchdog | None = None
_START = threading.Lock()


def _watchdog() -> _Watchdog:
    global _WATCHDOG
    w = _WATCHDOG
    if w is None or w.pid != os.getpid():
        with _START:
            if _WATCHDOG is None or _WATCHDOG.pid != os.getpid():
                _WATCHDOG = _Watchdog()
            w = _WATCHDOG
    return w


def _forked() -> None:
    # the child has no watchdog thread, and the parent's lock may have been held
    global _WATCHDOG, _START
    _WATCHDOG = None
    _START = threading.Lock()


os.register_at_fork(after_in_child=_forked)


@contextmanager
def interrupt_after(ctx: z3.Context, seconds: float) -> Iterator[Limit]:
    """Interrupt every z3 call in ``ctx`` still running ``seconds`` (+ :data:`GRACE`) from
    now. The :class:`Limit` it gives says, after the block, whether it did: then nothing
    answered in ``ctx`` counts, and ``ctx`` is not to be used again."""
    w = _watchdog()
    limit = Limit()
    token = w.arm(ctx, max(0.0, seconds) + GRACE, limit)
    try:
        yield limit
    finally:
        w.disarm(token)
