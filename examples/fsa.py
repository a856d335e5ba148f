"""Finite state automata as tasks: the FSA of fig. 6 (sec. 4.1), in two forms.

The paper's task::

    t = do t1
           t2 `tillT_` stuck -=> handleStuck
           x <- t3 `tillT_` stuck -=> handleStuck
           if x == 0 then t else t6
      where handleStuck = do t4
                             y <- t5
                             if y then t else t6

A node of the automaton is a task, a transition is the end of one. The task
generator ``t`` follows the code line by line: ``yield`` runs a node and binds
its result; ``stuck -=> handleStuck`` is ``StuckDetection.stuck.tag(handle_stuck(..))``,
so a node ended by ``stuck`` has the *task* ``handleStuck`` as its result, and
the generator continues with it as a tail call (``return x``), the transition
to the handleStuck node. Loops back to ``t`` are tail calls too (``return t()``),
so the automaton runs in constant space. The alternative form, ``x <- do {t2; t3}
`tillT_` stuck -=> handleStuck``, puts one termination on the composite node
``t2_t3``; the two forms behave identically.

The nodes are small concrete tasks on a wheeled robot: ``t1`` settles, ``t2``
advances, ``t3`` scans for targets (its result, the number seen, chooses the
branch), ``t4`` backs off, ``t5`` checks whether the way ahead is free (its
result chooses the branch), ``t6`` finishes. Finally ``find_and_go`` is the
paper's ``do (x, y) <- findObject; goto (x, y)``: a result instantiating the
next task.
"""

from __future__ import annotations

import math
from typing import Any

from frob_spec import (
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    StuckDetection,
    Task,
    Vision,
    WheelControl,
    after,
    at_most,
    holds,
    lift,
    mk_task,
    spec,
    task,
    time_limit,
)
from frob_spec.primitives import angle_diff, goto_point

__all__ = [
    "NODES",
    "FREE_AHEAD",
    "VIEW",
    "t1",
    "t2",
    "t3",
    "t4",
    "t5",
    "t6",
    "t",
    "handle_stuck",
    "t2_t3",
    "t_alt",
    "handle_stuck_alt",
    "in_view",
    "find_object",
    "find_and_go",
    "fsa",
    "fsa_alt",
    "fsa_time_limited",
    "find_goto",
]

NODES = ("t1", "t2", "t3", "t4", "t5", "t6")
FREE_AHEAD = 0.5  # m: t5 finds the way free when the front range is longer
VIEW = 20.0  # deg: an object this close to straight ahead is in view


def _wheels(left: float, right: float) -> Any:
    return WheelControl.set_wheel_speeds((left, right))


def t1() -> Task:
    """Settle: stand still for 0.05 s."""
    return mk_task(_wheels(0.0, 0.0), after(0.05), name="t1")


def t2() -> Task:
    """Advance for 0.2 s."""
    return mk_task(_wheels(0.2, 0.2), after(0.2), name="t2")


def t3() -> Task:
    """Scan (turn slowly) for up to 0.2 s; the result is the number of targets seen."""
    n = lift(len, Vision.targets)
    return mk_task(_wheels(-0.1, 0.1), holds(n > 0).snapshot_(n) | after(0.2).tag(0), name="t3")


def t4() -> Task:
    """Back off for 0.1 s."""
    return mk_task(_wheels(-0.2, -0.2), after(0.1), name="t4")


def t5() -> Task:
    """Stand still 0.05 s, then tell whether the way ahead is free."""
    return mk_task(_wheels(0.0, 0.0), after(0.05).snapshot_(RangeDetection.front > FREE_AHEAD),
                   name="t5")


def t6() -> Task:
    """Finish: stop for 0.05 s; the automaton's result."""
    return mk_task(_wheels(0.0, 0.0), after(0.05).tag("finished"), name="t6")


# -- the first form: one termination per node ------------------------------------------------

@task
def t() -> Any:
    """Fig. 6, line by line."""
    yield t1()
    r = yield t2().till(StuckDetection.stuck.tag(handle_stuck(t)))
    if isinstance(r, Task):  # ended by stuck: take the transition to handleStuck
        return r
    x = yield t3().till(StuckDetection.stuck.tag(handle_stuck(t)))
    if isinstance(x, Task):
        return x
    if x == 0:
        return t()
    return t6()


@task
def handle_stuck(again: Any) -> Any:
    """``handleStuck``: back off; if the way is free start over (``again()``), else finish."""
    yield t4()
    y = yield t5()
    if y:
        return again()
    return t6()


# -- the second form: one termination on the composite node ----------------------------------

@task
def t2_t3() -> Any:
    """``do {t2; t3}``."""
    yield t2()
    return t3()


@task
def t_alt() -> Any:
    """``x <- do {t2; t3} `tillT_` stuck -=> handleStuck``."""
    yield t1()
    x = yield t2_t3().till(StuckDetection.stuck.tag(handle_stuck_alt()))
    if isinstance(x, Task):
        return x
    if x == 0:
        return t_alt()
    return t6()


def handle_stuck_alt() -> Task:
    """``handleStuck`` of the second form (it starts over with ``t_alt``)."""
    return handle_stuck(t_alt)


# -- a result instantiating the next task --------------------------------------------------

def in_view(position: Any, heading: float, objects: Any) -> tuple[float, float] | None:
    """The world position of the nearest object within ``VIEW`` degrees ahead, if any."""
    seen = [(d, b) for d, b in objects if abs(angle_diff(b, 0.0)) <= VIEW]
    if not seen:
        return None
    d, b = min(seen)
    a = math.radians(heading + b)
    return (position[0] + d * math.cos(a), position[1] + d * math.sin(a))


def find_object() -> Task:
    """Turn on the spot until an object is in view; the result is its (x, y)."""
    spot = lift(in_view, Odometry.position, Odometry.heading, Vision.objects)
    spin = HeadingControl.set_heading(lift(lambda h: ((h + 30.0) % 360.0, 60.0),
                                           Odometry.heading)) + HeadingControl.set_speed(0.0)
    found = lift(lambda s: s is not None, spot)
    return mk_task(spin, holds(found).snapshot_(spot), name="find_object")


@task
def find_and_go() -> Any:
    """``do (x, y) <- findObject; goto (x, y)``."""
    x, y = yield find_object()
    return goto_point((x, y))


_WHEELED = Robot("fsa-bot", [StuckDetection, Vision, RangeDetection, WheelControl])

fsa = spec(t(), name="fsa", robot=_WHEELED, description="fig. 6, one termination per node")
fsa_alt = spec(t_alt(), name="fsa_alt", robot=_WHEELED,
               description="fig. 6 with do {t2; t3} `tillT_` stuck")
fsa_time_limited = spec(time_limit(2.0, t()), name="fsa_time_limited", robot=_WHEELED,
                        assumptions=[at_most(StuckDetection.stuck, 3)],
                        description="a time limit on the composite node ends whichever node "
                                    "is active")
find_goto = spec(find_and_go(), name="find_goto",
                 robot=Robot("seeker", [Odometry, Vision, HeadingControl]),
                 description="do (x, y) <- findObject; goto (x, y)")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    # ``isinstance(x, Task)`` on a result the checker stands in for (a reading's snapshot)
    # has no answer it may give: a stand-in is never read as one value, so these are UNKNOWN
    # until the checker tracks which results can be tasks
    ('fsa', 'no effector conflict'): 'PROVEN',
    ('fsa', 'no deadlock'): 'PROVEN',
    ('fsa', 'no timelock'): 'PROVEN',
    ('fsa_alt', 'no effector conflict'): 'PROVEN',
    ('fsa_alt', 'no deadlock'): 'PROVEN',
    ('fsa_alt', 'no timelock'): 'PROVEN',
    ('fsa_time_limited', 'no effector conflict'): 'PROVEN',
    ('fsa_time_limited', 'no deadlock'): 'PROVEN',
    ('fsa_time_limited', 'no timelock'): 'PROVEN',
    ('find_goto', 'no effector conflict'): 'UNKNOWN',
    ('find_goto', 'no deadlock'): 'UNKNOWN',
    ('find_goto', 'no timelock'): 'UNKNOWN',
}
