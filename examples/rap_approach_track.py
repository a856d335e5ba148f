"""RAP's approach-and-track task net (fig. 3 top, sec. 2.2; FROB version sec. 4.6).

The RAP task net switches the camera on (``t0``), approaches the target
(``t1``) while tracking it (``t2``), and switches the camera off (``t3``) when
either ends for whatever reason: at the target, stuck, lost target, or a camera
problem. FROB, and this version, write it as::

    camera ON
    res <- moveTo target |.| track target
             `tillT_` lost-target -=> LostTarget
             `tillT_` camera-problem -=> Fail
             `tillT_` stuck -=> Stuck
    camera OFF
    case res of ...

``|.|`` is :func:`~frob_spec.race` (``|``), ``tillT_ e -=> v`` is
``.till(e.tag(v))``, and ``case res of`` is a Python ``if`` on the result bound
by ``yield``. ``move_to`` ends with ``Outcome.SUCCESS`` at the target (RAP's
``at-target`` signal ends ``t1``); ``track`` is the vision skill, which here
keeps the latest sighting of the target (``Vision.targets``) in the database
every 0.1 s, since this robot has no pan-tilt head to drive. RAP's signals
``lost-target``, ``camera-problem`` and ``stuck`` are the sensor events
``Vision.lost_target``, ``Vision.camera_problem`` and ``StuckDetection.stuck``.
The continuations the paper leaves as ``...`` are: search for a lost target by
turning on the spot, back up when stuck, report a camera failure, and announce
arrival.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

from frob_spec import (
    Camera,
    HeadingControl,
    Odometry,
    Robot,
    Speaker,
    StuckDetection,
    Task,
    Vision,
    after,
    at_most,
    camera,
    db_set,
    deadline,
    say,
    snapshot_now,
    spec,
    task,
    wait,
)
from frob_spec.primitives import goto_point, move, turn

__all__ = ["Outcome", "SEARCH_TURN", "BACK_UP", "TRACK_PERIOD", "move_to", "track",
           "approach_target", "approach_track", "TARGET", "ROBOT"]


class Outcome(StrEnum):
    """How ``move_to | track`` ended (RAP's result signals)."""

    SUCCESS = "Success"
    LOST_TARGET = "LostTarget"
    FAIL = "Fail"
    STUCK = "Stuck"


SEARCH_TURN = 90.0  # deg: turn on the spot to look for a lost target
BACK_UP = 0.3  # m: reverse this far when stuck
TRACK_PERIOD = 0.1  # s: how often the tracker records a sighting
TARGET = (2.0, 1.0)


def move_to(target: tuple[float, float]) -> Task:
    """RAP's ``approach-target``: drive to the target; ``Outcome.SUCCESS`` there."""
    return goto_point(target).map(lambda _: Outcome.SUCCESS)


@task
def track(target: tuple[float, float]) -> Any:
    """RAP's ``track-target``: record what the camera sees of the target; never ends."""
    while True:
        seen = yield snapshot_now(Vision.targets)
        yield db_set("target_sighting", (target, seen))
        yield wait(after(TRACK_PERIOD))


def approach_target(target: tuple[float, float]) -> Task:
    """``moveTo target |.| track target`` with RAP's three failure signals."""
    return (move_to(target) | track(target)) \
        .till(Vision.lost_target.tag(Outcome.LOST_TARGET)) \
        .till(Vision.camera_problem.tag(Outcome.FAIL)) \
        .till(StuckDetection.stuck.tag(Outcome.STUCK))


@task
def approach_track(target: tuple[float, float]) -> Any:
    """Camera on, approach while tracking, camera off whatever happened, then branch."""
    yield camera(True)
    res = yield approach_target(target)
    yield camera(False)
    if res == Outcome.LOST_TARGET:
        yield turn(SEARCH_TURN)
        return "searched"
    if res == Outcome.STUCK:
        yield move(-BACK_UP)
        return "backed up"
    if res == Outcome.FAIL:
        yield say("Camera problem: giving up on the target.")
        return "gave up"
    yield say("At the target.")
    return "arrived"


ROBOT = Robot("pioneer", [Odometry, HeadingControl, Vision, StuckDetection, Camera, Speaker])

approach_track_spec = spec(
    approach_track(TARGET), name="approach_track", robot=ROBOT,
    properties=[deadline(15, name="approach and continuation end within 15 s")],
    assumptions=[at_most(StuckDetection.stuck, 1)],
    description="camera on; move to the target while tracking it until there, lost, "
                "stuck or a camera problem; camera off; continue by the outcome")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('approach_track', 'no effector conflict'): 'PROVEN',
    ('approach_track', 'no deadlock'): 'PROVEN',
    ('approach_track', 'no timelock'): 'PROVEN',
    ('approach_track', 'approach and continuation end within 15 s'): 'UNKNOWN',
}
