"""Colbert's patrol and approach activities (fig. 1, sec. 2.1; FROB version sec. 4.5).

``patrol(n)`` drives back and forth ``n`` times between two points 1 m apart
(``n = -1``: forever): Colbert's ``while (n != 0)`` loop becomes a Python
``while`` in a task generator, and its built-in ``turnto`` / ``move`` are the
primitives :func:`~frob_spec.primitives.turn_to` and
:func:`~frob_spec.primitives.move` (millimetres become metres).

``approach()`` patrols until an object is in front closer than 2 m, or for at
most 30 s, then moves to within 20 cm of it. Colbert starts ``patrol`` with
``timeout 300`` and polls ``ObjInFront`` in a ``checking`` loop; FROB instead
constrains the never-ending patrol with a terminating event (``till``) and a
time limit (``time_limit``), and the object's distance at the moment it was
seen is the result (``snapshotT_``: :meth:`~frob_spec.Task.snapshot`). The
paper's FROB version uses 30 s where Colbert's uses 300; this follows the FROB
version. Colbert's ``sfStalledMotor`` check becomes ``till`` on
``StuckDetection.stuck`` around the whole approach, and Colbert's ``suspend
patrol`` is the abortion of the patrol when the race against the event ends.
Results: the snapshot distance on success, ``TIMED_OUT`` when no object came
within 2 m in time (Colbert's ``fail`` on ``timedout(patrol)``), ``STUCK`` when
the robot got stuck (Colbert's ``fail`` on a stalled motor).
"""

from __future__ import annotations

from typing import Any

from frob_spec import (
    TIMED_OUT,
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    StuckDetection,
    Task,
    at_most,
    deadline,
    holds,
    spec,
    task,
    time_limit,
)
from frob_spec.primitives import move, turn_to

__all__ = ["DETECT_RANGE", "STANDOFF", "PATROL_LIMIT", "STUCK", "patrol", "approach",
           "approach_body", "ROBOT"]

DETECT_RANGE = 2.0  # m: an object closer than this in front ends the patrol
STANDOFF = 0.2  # m: how far from the object the approach stops
PATROL_LIMIT = 30.0  # s: FROB's version (Colbert's says 300)
STUCK = "stuck"


@task
def patrol(n: int) -> Any:
    """Back and forth ``n`` times between the start and a point 1 m behind it."""
    while n != 0:
        n -= 1
        yield turn_to(180)
        yield move(1.0)
        yield turn_to(0)
        yield move(1.0)
    return "done"


@task
def approach_body() -> Any:
    """Patrol until an object is close (or time is up), then drive up to it."""
    seen = patrol(-1).till(holds(RangeDetection.front < DETECT_RANGE)) \
        .snapshot(RangeDetection.front).map(lambda r: r[1])
    x = yield time_limit(PATROL_LIMIT, seen)
    if x is TIMED_OUT:
        return TIMED_OUT
    yield move(x - STANDOFF)
    return x


def approach() -> Task:
    """Colbert's ``approach``: the whole activity ends with ``STUCK`` if the robot is stuck."""
    return approach_body().till(StuckDetection.stuck.tag(STUCK))


ROBOT = Robot("pioneer", [Odometry, HeadingControl, RangeDetection, StuckDetection])

patrol_twice = spec(
    patrol(2), name="patrol", robot=Robot("pioneer", [Odometry, HeadingControl]),
    properties=[deadline(25)],
    description="back and forth twice between two points 1 m apart (about 19 s)")

patrol_forever = spec(
    patrol(-1), name="patrol_forever", robot=Robot("pioneer", [Odometry, HeadingControl]),
    description="patrol(-1): never ends by itself")

approach_spec = spec(
    approach(), name="approach", robot=ROBOT,
    properties=[deadline(PATROL_LIMIT + 10, name="approach ends within 40 s")],
    assumptions=[at_most(StuckDetection.stuck, 1)],
    description="patrol for at most 30 s or until an object is within 2 m, then move to "
                "within 20 cm of it; fail if stuck")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('patrol', 'no effector conflict'): 'PROVEN',
    ('patrol', 'no deadlock'): 'PROVEN',
    ('patrol', 'no timelock'): 'PROVEN',
    ('patrol', 'deadline 25s'): 'PROVEN',
    ('patrol_forever', 'no effector conflict'): 'PROVEN',
    ('patrol_forever', 'no deadlock'): 'PROVEN',
    ('patrol_forever', 'no timelock'): 'PROVEN',
    ('approach', 'no effector conflict'): 'PROVEN',
    ('approach', 'no deadlock'): 'PROVEN',
    ('approach', 'no timelock'): 'PROVEN',
    ('approach', 'approach ends within 40 s'): 'PROVEN',
}
