"""A hard time limit for one z3 call.

z3's own ``timeout`` parameter is a soft limit: it is looked at between search steps, and
some stages (preprocessing, optimisation) can run far past it. :func:`interrupt_after`
interrupts the context from a timer thread when the limit passes (``Z3_interrupt`` is
safe to call from another thread), so the call returns ``unknown`` ("canceled") and the
property is UNKNOWN on a timeout, as it should be.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

import z3

__all__ = ["interrupt_after", "GRACE"]

GRACE = 0.5  # seconds past the soft limit before the context is interrupted


@contextmanager
def interrupt_after(ctx: z3.Context, seconds: float) -> Iterator[None]:
    """Interrupt every z3 call in ``ctx`` still running ``seconds`` (+ :data:`GRACE`) from
    now."""
    timer = threading.Timer(max(0.0, seconds) + GRACE, ctx.interrupt)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
