"""Declared contracts: the author's own bound on how long a primitive task runs.

The checker derives a dwell-time window for the motion primitives (``turn_to``,
``move`` ...) from their closed loops. For a controller of the author's own, whose end
depends on what the checker does not track (a reading crossing a threshold, a gripper's
force), the author may declare one::

    to_wall = mk_task(HeadingControl.set_speed(0.2), when(RangeDetection.front < 0.3),
                      contract=declared(0.0, 20.0, "the wall is at most 4 m ahead"))

The checker then *trusts* it: it considers only runs in which the task, once started,
ends by itself no sooner than ``lo`` and no later than ``hi`` seconds (``hi=None``: no
upper bound is claimed). Every run is held against it: the evaluator records each
:class:`ContractBreak` it sees (:attr:`frob_spec.evaluator.Evaluator.contract_breaks`),
the cross-check of a recorded run raises a ``contract`` alarm, and a counterexample is
confirmed only by a run that keeps every declared contract. A proof says nothing of a
run that breaks a declared contract (the contract may rule out all of it).

A task ended from outside (``till``, ``time_limit``, a lost race) before ``lo`` keeps
its contract: only its own end is bounded.

>>> d = declared(0.5, 3.0, "closes within 3 s")
>>> d.window(0.01)
(50, 300)
>>> str(d)
'declared 0.5-3 s: closes within 3 s'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from frob_spec.errors import SpecError, refuse_untracked
from frob_spec.source import SourceLoc, caller_loc
from frob_spec.ticks import first_tick_at_or_after, last_tick_at_or_before

__all__ = ["Declared", "declared", "ContractBreak"]


@dataclass(frozen=True)
class Declared:
    """A declared dwell window: the task ends by itself within ``[lo, hi]`` seconds of
    its start (``hi`` None: no upper bound). Build one with :func:`declared`."""

    lo: float
    hi: float | None
    why: str

    def window(self, dt: float) -> tuple[int, int | None]:
        """The window in whole ticks of ``dt``: every duration in ``[lo, hi]`` seconds
        lies in it. The checker assumes it and the evaluator holds runs to it, so both
        round the same way (here, and only here)."""
        lo = max(1, last_tick_at_or_before(self.lo, dt))
        hi = None if self.hi is None else max(lo, first_tick_at_or_after(self.hi, dt))
        return lo, hi

    def __str__(self) -> str:
        hi = "inf" if self.hi is None else f"{self.hi:g}"
        return f"declared {self.lo:g}-{hi} s: {self.why}"


def _seconds(x: Any, what: str, loc: SourceLoc) -> float:
    refuse_untracked(x, f"a declared contract's {what}", loc)
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) or x < 0:
        raise SpecError(f"a declared contract's {what} is a finite number of seconds >= 0, "
                        f"got {x!r}", loc)
    return float(x)


def declared(lo: float, hi: float | None, why: str) -> Declared:
    """The author's claim that a task ends by itself within ``lo`` to ``hi`` seconds of its
    start, and why (a datasheet, a measurement): ``mk_task(..., contract=declared(...))``.

    >>> declared(2.0, 1.0, "backwards")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    frob_spec.errors.SpecError: <doctest ...>:1: a declared contract's hi (1.0 s) is below ...
    """
    loc = caller_loc()
    low = _seconds(lo, "lo", loc)
    high = None if hi is None else _seconds(hi, "hi", loc)
    if high is not None and high < low:
        raise SpecError(f"a declared contract's hi ({hi!r} s) is below its lo ({lo!r} s)", loc)
    if not isinstance(why, str) or not why.strip():
        raise SpecError("a declared contract says why it holds (a datasheet, a measurement), "
                        f"got {why!r}", loc, "declared(0.5, 3.0, 'closes within 3 s (datasheet)')")
    return Declared(low, high, why.strip())


@dataclass(frozen=True)
class ContractBreak:
    """A run of a task with a declared contract that broke it, from tick ``started``:
    ``how`` is ``"long"`` (it had not ended by itself ``ticks`` ticks after its start, the
    end of its window, and was still active then) or ``"short"`` (it ended by itself
    ``ticks`` ticks after its start, before its window)."""

    task: str
    loc: SourceLoc
    started: int
    ticks: int
    how: str
    contract: Declared

    @property
    def tick(self) -> int:
        """The first tick the run is outside the contract."""
        return self.started + self.ticks

    def describe(self, dt: float) -> str:
        where = f"{self.loc.file.rsplit('/', 1)[-1]}:{self.loc.line}"
        did = "had not ended" if self.how == "long" else "ended by itself"
        return (f"{self.task} ({where}) {did} {self.ticks * dt:g} s after its start at "
                f"{self.started * dt:g} s, outside its contract ({self.contract})")
