"""Colbert's interruptible patrol (fig. 2, sec. 2.1; FROB version sec. 4.5).

``patrol2(n)`` patrols ``n`` times like ``patrol``, but other activities may
interrupt it by name and resume it later. Colbert's activity is a
:func:`~frob_spec.named` task with ``restart=True`` (on resume the body starts
again from the top: Colbert's ``goto start``):

* ``onInterrupt: waitfor(sfDonePosition()); suspend`` is the ``on_interrupt``
  handler :func:`finish_forward_motion`: the body is abandoned at once, so the
  handler itself drives the forward move that was under way to its end point
  (kept in the task state when the move began), and a turn is simply dropped;
  when the handler ends the task is suspended and drives nothing.
* Colbert's local ``n`` lives in the task state (``get_state`` / ``set_state``),
  as the paper's FROB section does to "get our hands on this value": the body
  decrements it at the start of each patrol, and ``onResume: n = n + 1`` is the
  ``on_resume`` handler, so a patrol interrupted while ``k`` patrols remain,
  the current one included, makes exactly ``k`` whole patrols once resumed.

The interrupting activity is :func:`supervisor`: the paper's FROB has no
interruption mechanism and suggests signals on an event stream; here the
supervisor waits for key presses (``Keyboard.key``) and calls
``interrupt("patrol2")`` on ``"i"`` and ``resume("patrol2")`` on ``"r"``.
The state also counts whole patrols (``completed``) so a run can be audited.
"""

from __future__ import annotations

import math
from typing import Any

from frob_spec import (
    HeadingControl,
    Keyboard,
    Odometry,
    Robot,
    Task,
    deadline,
    get_state,
    interrupt,
    lift,
    named,
    resume,
    set_state,
    snapshot_now,
    spec,
    task,
    wait,
)
from frob_spec.primitives import distance, move, turn_to

__all__ = ["NAME", "INTERRUPT_KEY", "RESUME_KEY", "initial_state", "patrol2_body",
           "tracked_move", "finish_forward_motion", "patrol2", "supervisor", "supervised_patrol2"]

NAME = "patrol2"
INTERRUPT_KEY = "i"
RESUME_KEY = "r"


def initial_state(n: int) -> dict[str, Any]:
    """``n``: Colbert's counter; ``goal``: the end point of the move under way (or None);
    ``completed``: whole patrols made."""
    return {"n": n, "goal": None, "completed": 0}


def _with(**changes: Any) -> Any:
    return lambda s: {**s, **changes}


def _ahead(p: tuple[float, float], heading: float, dist: float) -> tuple[float, float]:
    """The point ``dist`` ahead of ``p`` on ``heading`` (degrees)."""
    h = math.radians(heading)
    return (p[0] + dist * math.cos(h), p[1] + dist * math.sin(h))


@task
def tracked_move(dist: float) -> Any:
    """``move(dist)``, with its end point in the state while it runs (for sfDonePosition)."""
    goal = yield snapshot_now(lift(_ahead, Odometry.position, Odometry.heading, dist))
    yield set_state(_with(goal=goal))
    yield move(dist)
    yield set_state(_with(goal=None))


@task
def patrol2_body() -> Any:
    """Colbert's ``start:`` ... ``succeed``: patrol while the state's ``n`` is not 0."""
    while (yield get_state())["n"] != 0:
        yield set_state(lambda s: {**s, "n": s["n"] - 1})
        yield turn_to(180)
        yield tracked_move(1.0)
        yield turn_to(0)
        yield tracked_move(1.0)
        yield set_state(lambda s: {**s, "completed": s["completed"] + 1})
    return "succeeded"


@task
def finish_forward_motion() -> Any:
    """Colbert's ``waitfor(sfDonePosition())``: complete the forward move under way, if any."""
    goal = (yield get_state())["goal"]
    if goal is None:
        return None
    p = yield snapshot_now(Odometry.position)
    yield move(distance(p, goal))
    yield set_state(_with(goal=None))


@task
def patrol2(n: int) -> Any:
    """The named, interruptible patrol; the result is ``"succeeded"`` after ``n`` patrols."""
    yield set_state(lambda _: initial_state(n))
    return named(NAME, patrol2_body(), on_interrupt=finish_forward_motion(),
                 on_resume=set_state(lambda s: {**s, "n": s["n"] + 1}), restart=True)


@task
def supervisor() -> Any:
    """Interrupt and resume ``patrol2`` on key presses; runs until the patrol ends it."""
    while True:
        key = yield wait(Keyboard.key)
        if key == INTERRUPT_KEY:
            yield interrupt(NAME)
        elif key == RESUME_KEY:
            yield resume(NAME)


def supervised_patrol2(n: int) -> Task:
    """``patrol2(n)`` alongside its supervisor; ends when the patrol does."""
    return patrol2(n) | supervisor()


patrol2_alone = spec(
    patrol2(3), name="patrol2", robot=Robot("pioneer", [Odometry, HeadingControl]),
    properties=[deadline(35)],
    description="three patrols; nothing interrupts it (about 28 s)")

patrol2_supervised = spec(
    supervised_patrol2(3), name="patrol2_supervised",
    robot=Robot("pioneer", [Odometry, HeadingControl, Keyboard]),
    description="three patrols, interrupted on key 'i' and resumed on key 'r'")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report. The checker
# tracks the task state (its values: a dict whose ``n`` and ``completed`` are any number,
# widened, and whose ``goal`` is an untracked point or None), so the handler's
# ``goal is None`` is a real branch. The deadline needs ``n`` per patrol, which the state's
# values do not keep; the endless suspension after an "i" with no "r" is not replayed
# (a witness cannot yet give a key its value).
EXPECTED = {
    ('patrol2', 'no effector conflict'): 'PROVEN',
    ('patrol2', 'no deadlock'): 'PROVEN',
    ('patrol2', 'no timelock'): 'PROVEN',
    ('patrol2', 'deadline 35s'): 'PROVEN',
    ('patrol2_supervised', 'no effector conflict'): 'PROVEN',
    ('patrol2_supervised', 'no deadlock'): 'UNKNOWN',
    ('patrol2_supervised', 'no timelock'): 'PROVEN',
}
