"""Charon (sec. 2.7): agents with hierarchical modes, entry and exit points, a shared
variable, and continuous flows.

Two agents run at once and talk only through a shared variable:

* the **rover** goes round its room from wall to wall. Its top mode ``explore`` has the
  submodes ``approach`` (drive to the wall ahead), ``corner`` (turn left a quarter) and
  ``follow`` (drive to the next wall), and leaves by its regular exit after ``CORNERS``
  walls have been followed. Each driving submode's *flow* is continuous: the speed is a
  function of the front range, ``GAIN * (front - NEAR)`` between ``CREEP`` and
  ``TOP_SPEED``, so the rover slows as the wall comes near; the guard of its exit
  transition is ``front < NEAR``.
  ``explore``'s *invariant* bounds how long it may stay (``INVARIANT`` seconds: a time
  limit; past it the result is ``TIMED_OUT``).
* the driving submodes (``approach``, ``follow``) form a group with a **default exit**
  that applies to each of them (Charon's group transition, for exceptions): a bump. It
  leads to ``recover`` (back off), and ``explore`` is entered again at its **history
  entry**: in the submode it left, with the walls it had followed (the rover's local
  state). A second bump gives up (``GaveUp``). A corner turns in place and has no such
  exit.
* every mode writes its name into the **shared variable** ``mode`` on entry (``db``);
  the **announcer** agent reads it every ``PERIOD`` seconds and says so when the rover
  follows a wall.

In ``worlds/charon_modes.toml`` the rover starts in the middle of a 4 m square room and
follows its four walls; ``scenarios/charon_bump.toml`` bumps it on the second wall, and it
recovers and goes on where it was.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from frob_spec import (
    Bumpers,
    HeadingControl,
    Odometry,
    RangeDetection,
    Robot,
    Speaker,
    Task,
    TaskException,
    after,
    db,
    db_set,
    deadline,
    fail,
    lift,
    lift_t,
    mk_task,
    periodic,
    race,
    say,
    snapshot_now,
    spec,
    task,
    time_limit,
    wait,
    when,
)
from frob_spec.primitives import move, turn

__all__ = ["NEAR", "TOP_SPEED", "GAIN", "CREEP", "INVARIANT", "CORNERS", "PERIOD", "Bumped",
           "GaveUp", "flow", "approach", "corner", "follow", "recover", "explore", "announcer",
           "rover", "submodes_ran", "ROBOT"]

NEAR = 0.5  # m: the front range at which a driving submode's exit guard holds
TOP_SPEED = 0.4  # m/s
GAIN = 0.8  # 1/s: the speed per metre of front range beyond NEAR
CREEP = 0.05  # m/s: the least speed of the flow
INVARIANT = 90.0  # s: the longest explore may stay (its invariant)
CORNERS = 4  # walls to follow
PERIOD = 2.0  # s between two announcements
BRAKE = 0.3  # s standing still before backing off (0.4 m/s stops in 0.1 s at 4 m/s^2)


class Bumped(TaskException):
    """The default exit of ``explore``: the rover touched something."""


class GaveUp(TaskException):
    """A second bump: the rover stops exploring."""


def flow() -> Any:
    """The driving submodes' flow: the speed falls with the front range, to CREEP at NEAR
    (a flow that fell to zero there would never reach its guard)."""
    return lift(lambda front: max(CREEP, min(TOP_SPEED, GAIN * (front - NEAR))),
                RangeDetection.front)


def _enter(mode: str) -> Task:
    """A mode's entry point: it writes its name into the shared variable."""
    return db_set("mode", mode)


def _drive() -> Task:
    """Drive along the flow until the exit guard holds."""
    return mk_task(HeadingControl.set_speed(flow()), when(RangeDetection.front < NEAR))


@task
def approach() -> Any:
    yield _enter("approach")
    yield _drive()


@task
def corner() -> Any:
    yield _enter("corner")
    yield turn(90)


@task
def follow() -> Any:
    yield _enter("follow")
    yield _drive()


@task
def recover() -> Any:
    """Brake, then back off 0.2 m. The braking is not for show: a primitive's contract is
    derived for a robot that starts it at rest, and backing off at once from 0.4 m/s
    forward takes the physics robot longer than the contract of move(-0.2) allows."""
    yield _enter("recover")
    yield lift_t(HeadingControl.set_speed(0.0)).till(after(BRAKE))
    yield move(-0.2)


def _exits_on_bump(t: Task) -> Task:
    """The driving group's default exit: a bump leaves whichever of its submodes runs."""
    return race(t, wait(Bumpers.bumped).then(lambda bearing: fail(Bumped(bearing))))


@task
def explore(corners: int) -> Any:
    """The hierarchical mode; ``history`` and ``followed`` are what its history entry
    restores after a recovery."""
    history, followed, bumps = "approach", 0, 0
    submodes = {"approach": approach, "corner": corner, "follow": follow}
    after_it = {"approach": "corner", "corner": "follow", "follow": "corner"}
    while followed < corners:
        try:
            mode = submodes[history]()
            yield mode if history == "corner" else _exits_on_bump(mode)
        except Bumped:
            bumps += 1
            if bumps > 1:
                yield fail(GaveUp("bumped twice"))
            yield recover()
            continue  # the history entry: the same submode again
        followed += history == "follow"
        history = after_it[history]
    yield _enter("done")
    return followed


@task
def _announce() -> Any:
    mode = yield snapshot_now(db("mode", "starting"))
    if mode == "follow":
        yield say("following a wall")


def announcer() -> Task:
    """The second agent: every PERIOD seconds it reads the shared variable, and says so
    when the rover follows a wall."""
    return periodic(PERIOD, _announce())


def submodes_ran(steps: Sequence[Any]) -> list[str]:
    """The submodes of ``explore`` that ran in a run's steps, in order, one entry per stay
    (what the tests and a reader of a trace look at)."""
    out: list[str] = []
    prev = None
    for s in steps:
        now = next((p for a in s.active for p in ("approach", "corner", "follow", "recover")
                    if f"/{p}:" in a.path), None)
        if now is not None and now != prev:
            out.append(now)
        prev = now
    return out


def rover(corners: int = CORNERS) -> Task:
    """Both agents; the rover first, so the shared variable is written before it is read.
    ``explore``'s invariant bounds its stay: INVARIANT seconds (a time limit)."""
    return race(time_limit(INVARIANT, explore(corners)), announcer())


ROBOT = Robot("charon_rover", [Odometry, HeadingControl, RangeDetection, Bumpers, Speaker])

round_the_room = spec(rover(), name="round_the_room", robot=ROBOT,
                      properties=[deadline(120.0, "round the room within 2 minutes")])

EXPECTED = {
    ('round_the_room', 'no effector conflict'): 'PROVEN',
    ('round_the_room', 'no deadlock'): 'PROVEN',
    ('round_the_room', 'no timelock'): 'PROVEN',
    ('round_the_room', 'round the room within 2 minutes'): 'PROVEN',
}
