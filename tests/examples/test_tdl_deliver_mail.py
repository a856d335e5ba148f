"""TDL's mail delivery (examples/tdl_deliver_mail.py): centring, the 30 s limit, exceptions."""

from __future__ import annotations

import itertools
import math
from typing import Any

import pytest

from examples.tdl_deliver_mail import (
    ANNOUNCEMENT,
    CENTRE_LIMIT,
    DOOR_TOL,
    REPEAT,
    ROOMS,
    SIDE_STEP,
    Blocked,
    deliver_mail,
    mail_round,
)
from frob_spec import TIMED_OUT, Step, Task, run
from frob_spec.kinematic import KinematicRobot

DT = 0.01
ROOM = 5301


class DoorCamera:
    """The kinematic robot plus a camera that sees a door: its offset (metres left of the
    robot's centre line) when it is ahead within 45 degrees and 2 m, else None.

    ``pick_up_after``: the recipient presses a key that many seconds after the first
    announcement."""

    def __init__(self, door: tuple[float, float], pick_up_after: float | None = None) -> None:
        self.robot = KinematicRobot(dt=DT)
        self.door = door
        self.pick_up_after = pick_up_after
        self.first_announcement: int | None = None
        self.tick = 0

    def inputs(self, base: dict[str, Any] | None = None) -> dict[str, Any]:
        r = self.robot
        out = dict(base if base is not None else r.inputs())
        h = math.radians(r.heading)
        dx, dy = self.door[0] - r.x, self.door[1] - r.y
        ahead = dx * math.cos(h) + dy * math.sin(h)
        left = -dx * math.sin(h) + dy * math.cos(h)
        out["door"] = left if 0 < ahead < 2.0 and abs(left) < ahead else None
        if self.first_announcement is not None and self.pick_up_after is not None and \
                self.tick == self.first_announcement + round(self.pick_up_after / DT):
            out["key"] = "taken"
        return out

    def __call__(self, step: Step) -> dict[str, Any]:
        if self.first_announcement is None and step.outputs.get("speaker") == ANNOUNCEMENT:
            self.first_announcement = step.tick
        self.tick = step.tick + 1
        return self.inputs(self.robot(step))


def go(t: Task, cam: DoorCamera, ticks: int = 8000, **streams: Any) -> list[Step]:
    return run(t, ticks=ticks, dt=DT, plant=cam, plant_inputs=cam.inputs(), **streams)


def starts(steps: list[Step], pred: Any) -> list[Step]:
    """The steps at which a leaf satisfying ``pred`` became active."""
    out, prev = [], False
    for s in steps:
        now = any(pred(a.task) for a in s.active)
        if now and not prev:
            out.append(s)
        prev = now
    return out


def announcements(steps: list[Step]) -> list[int]:
    return [s.tick for s in steps if s.outputs.get("speaker") == ANNOUNCEMENT]


# offsets chosen clear of the DOOR_TOL boundary at every look; steps to the right are
# shorter than to the left because turn_to stops within 1 degree, on the same side each time
@pytest.mark.parametrize("offset,side_steps", [(0.0, 0), (0.2, 2), (-0.2, 3), (0.4, 4)])
def test_centres_on_the_door_with_one_step_per_off_centre_look(offset: float,
                                                               side_steps: int) -> None:
    x, y = ROOMS[ROOM]
    cam = DoorCamera((x + 1.0, y + offset), pick_up_after=1.0)
    steps = go(deliver_mail(ROOM), cam)
    last = steps[-1]
    assert last.status == "done" and last.result == side_steps
    looks = [s.inputs["door"] for s in starts(steps, lambda n: n == "look_for_door")]
    assert len(looks) == side_steps + 1  # the recursion: one look per level
    assert all(abs(d) > DOOR_TOL for d in looks[:-1]) and abs(looks[-1]) <= DOOR_TOL
    assert all(abs(b) < abs(a) for a, b in itertools.pairwise(looks))
    moves = [s.active[0].task for s in starts(steps, lambda n: n.startswith("move(")
                                              and n != "move(1)")]
    toward = f"move({SIDE_STEP:g})" if offset > 0 else f"move({-SIDE_STEP:g})"
    assert moves == [toward] * side_steps
    # it got to the room's location and stayed near it while centring
    assert abs(cam.robot.x - x) < 0.06
    assert abs(cam.robot.y - y - offset) < 0.1


def test_the_announcement_repeats_until_the_mail_is_picked_up() -> None:
    x, y = ROOMS[ROOM]
    cam = DoorCamera((x + 1.0, y), pick_up_after=2 * REPEAT + 2.0)
    steps = go(deliver_mail(ROOM), cam)
    said = announcements(steps)
    period = round(REPEAT / DT)
    assert said == [said[0], said[0] + period, said[0] + 2 * period]
    # monitorPickUp completed at the key press, which ended the speaking too
    assert steps[-1].status == "done"
    assert steps[-1].tick == said[0] + round((2 * REPEAT + 2.0) / DT)


def test_the_30_s_limit_cuts_off_a_centring_that_never_converges_and_it_still_speaks() -> None:
    x, y = ROOMS[ROOM]
    cam = DoorCamera((x + 1.0, y), pick_up_after=1.0)
    steps = go(deliver_mail(ROOM), cam, ticks=10000, door=[0.3])  # the door never moves
    last = steps[-1]
    assert last.status == "done" and last.result is TIMED_OUT
    first_look = starts(steps, lambda n: n == "look_for_door")[0].tick
    said = announcements(steps)
    assert said and said[0] == first_look + round(CENTRE_LIMIT / DT)
    # it kept stepping left all along (each step takes a few seconds)
    assert len(starts(steps, lambda n: n == f"move({SIDE_STEP:g})")) >= 8


def test_a_blocked_navigation_raises_blocked_out_of_deliver_mail() -> None:
    x, y = ROOMS[ROOM]
    cam = DoorCamera((x + 1.0, y), pick_up_after=1.0)
    steps = go(deliver_mail(ROOM), cam, bumped=[None] * 150 + [90.0])
    last = steps[-1]
    assert last.status == "failed" and isinstance(last.result, Blocked)
    assert last.tick == 150
    assert not any("speaker" in s.outputs for s in steps)


def test_the_ancestor_handles_blocked_and_goes_on_with_the_next_room() -> None:
    cam = DoorCamera((100.0, 100.0))
    steps = go(mail_round((5301, 5302)), cam, ticks=6000, bumped=[None] * 150 + [0.0],
               door=[0.0], key=lambda t: "taken" if round(t / DT) % 100 == 50 else None)
    last = steps[-1]
    assert last.status == "done" and last.result == {5301: "Blocked", 5302: 0}
    spoken = [s.outputs["speaker"] for s in steps if "speaker" in s.outputs]
    assert spoken == ["Sorry, I cannot deliver to room 5301.", ANNOUNCEMENT]
    assert math.dist((cam.robot.x, cam.robot.y), ROOMS[5302]) < 0.06


def test_an_unknown_room_is_an_exception_too() -> None:
    cam = DoorCamera((100.0, 100.0))
    steps = go(mail_round((9999, 5301)), cam, door=[0.0],
               key=lambda t: "taken" if round(t / DT) % 100 == 50 else None)
    last = steps[-1]
    assert last.result == {9999: "UnknownRoom", 5301: 0}
    assert steps[0].outputs.get("speaker") == "Sorry, I cannot deliver to room 9999."
