"""PRS (sec. 2.4): beliefs, a goal achieved by procedures tried one after another by their
context, procedures that events invoke, and ``maintain``.

The elements of a PRS system, and what stands for each here:

* the **database of beliefs**, updated as events come: ``db``. A monitor (:func:`perceive`)
  takes a belief from the front sonar when the robot starts (``path_clear``) and records
  every bump as it comes (``bumps``);
* a **goal** with its **library of procedures** (knowledge areas), each with a *context*,
  a test on the beliefs: :func:`achieve` tries them one after another; a procedure whose
  context does not hold is skipped, one that fails (raises :class:`ProcedureFailed`) gives
  way to the next, and the goal fails (:class:`GoalFailed`) when all of them have;
* a procedure **invoked by an event** pursues no goal and its success or failure is not
  analysed: :func:`on_key` answers a key press by saying what the robot believes, and any
  failure of that answer is caught and dropped;
* ``maintain battery-level 0.2``: whenever the level falls under 0.2 the goal is frozen,
  :func:`recharge` runs (it waits, beeping, for the level to come back), and the goal goes
  on where it was (:func:`~frob_spec.maintain`).

The goal is ``docked``: reach the dock 2 m ahead. ``straight_in`` (context: the path was
clear) drives there, and fails if it bumps into something on the way; ``around`` (context:
always) goes round whatever is ahead by a side step. In ``worlds/prs_goals.toml`` a crate
stands 1.2 m ahead, so ``straight_in``'s context does not hold and ``around`` docks.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from frob_spec import (
    Battery,
    Behavior,
    Bumpers,
    Buzzer,
    HeadingControl,
    Keyboard,
    Odometry,
    RangeDetection,
    Robot,
    Speaker,
    Task,
    TaskException,
    after,
    beep,
    catch,
    db,
    db_set,
    db_update,
    deadline,
    fail,
    forever,
    holds,
    maintain,
    parallel,
    pure,
    race,
    say,
    snapshot_now,
    spec,
    task,
    true_b,
    wait,
)
from frob_spec.primitives import move, turn

__all__ = ["ProcedureFailed", "GoalFailed", "Procedure", "achieve", "straight_in", "around",
           "perceive", "on_key", "recharge", "dock", "ROBOT", "LOW_BATTERY", "DOCK_DISTANCE"]

DOCK_DISTANCE = 2.0  # m ahead of the start
CLEAR = 2.5  # m: a front range beyond this makes the belief that the path is clear
LOW_BATTERY = 0.2  # PRS's ``maintain battery-level 0.2``
CHARGED = 0.5  # the level recharge waits for


class ProcedureFailed(TaskException):
    """A procedure could not do what it set out to do."""


class GoalFailed(TaskException):
    """Every procedure of the goal's library failed or did not apply."""


@dataclass(frozen=True)
class Procedure:
    """A knowledge area: a name, a context (a test on the beliefs) and a body."""

    name: str
    context: Callable[[], Behavior]
    body: Callable[[], Task]


@task
def achieve(goal: str, library: Sequence[Procedure]) -> Any:
    """PRS's ``achieve``: try the procedures of ``library`` one after another, each only
    if its context holds now; the first that ends achieves the goal (a belief), one that
    fails gives way to the next. The result is the name of the procedure that worked."""
    for p in library:
        applies = yield snapshot_now(p.context())
        if not applies:
            continue
        try:
            yield p.body()
        except ProcedureFailed:
            continue
        yield db_set(goal, True)
        return p.name
    yield fail(GoalFailed(goal))


def _unless_bumped(t: Task) -> Task:
    """``t``, failing as soon as the robot bumps into something."""
    return race(t, wait(Bumpers.bumped).then(lambda _: fail(ProcedureFailed("bumped"))))


def straight_in() -> Task:
    """Drive straight to the dock."""
    return _unless_bumped(move(DOCK_DISTANCE))


@task
def _side_step() -> Any:
    yield turn(90)
    yield move(0.8)
    yield turn(-90)
    yield move(DOCK_DISTANCE)
    yield turn(-90)
    yield move(0.8)
    return "around"


def around() -> Task:
    """Go round what is ahead: a side step of 0.8 m, ahead, and back in line."""
    return _unless_bumped(_side_step())


LIBRARY = (
    Procedure("straight_in", lambda: db("path_clear", False), straight_in),
    Procedure("around", true_b, around),
)


@task
def perceive() -> Any:
    """The beliefs, as events come: whether the path ahead looked clear at the start, and
    every bump (with its bearing) since."""
    front = yield snapshot_now(RangeDetection.front)
    yield db_set("path_clear", front > CLEAR)
    yield forever(wait(Bumpers.bumped).then(
        lambda bearing: db_update("bumps", lambda n: n + 1, default=0)))


@task
def _answer(key: Any) -> Any:
    if key != "s":
        yield fail(ProcedureFailed("no answer to that key"))
    yield say("docking")


def on_key() -> Task:
    """An event-invoked procedure: the key ``s`` asks for the robot's state, and it says
    it; its success or failure is not analysed (any other key fails, and that failure is
    caught and dropped)."""
    return forever(wait(Keyboard.key).then(
        lambda key: catch(_answer(key), TaskException, lambda _: pure(None))))


def recharge() -> Task:
    """Stop and wait, beeping every 2 s, until the battery is back to ``CHARGED``."""
    return race(wait(holds(Battery.level >= CHARGED)),
                forever(beep(880.0, 0.1).then(lambda _: wait(after(2.0)))))


def dock() -> Task:
    """The robot's day: achieve ``docked``, maintaining the battery, beside the monitors."""
    goal = maintain(Battery.level >= LOW_BATTERY, recharge(), achieve("docked", LIBRARY))
    # the monitors first: the beliefs of the start are taken before the goal reads them
    return race(parallel(perceive(), on_key()), goal)


ROBOT = Robot("prs_robot", [Odometry, HeadingControl, RangeDetection, Bumpers, Battery,
                            Buzzer, Speaker, Keyboard])

docking = spec(dock(), name="docking", robot=ROBOT)
# without the battery to maintain, the goal's worst case is its procedures' one after another
docking_on_mains = spec(race(parallel(perceive(), on_key()), achieve("docked", LIBRARY)),
                        name="docking_on_mains", robot=ROBOT,
                        properties=[deadline(40.0, "docked or given up within 40 s")])

EXPECTED = {
    ('docking', 'no effector conflict'): 'PROVEN',
    ('docking', 'no deadlock'): 'PROVEN',
    ('docking', 'no timelock'): 'PROVEN',
    ('docking_on_mains', 'no effector conflict'): 'PROVEN',
    ('docking_on_mains', 'no deadlock'): 'PROVEN',
    ('docking_on_mains', 'no timelock'): 'PROVEN',
    ('docking_on_mains', 'docked or given up within 40 s'): 'PROVEN',
}
