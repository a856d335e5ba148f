"""TDL's mail delivery task tree (fig. 4, sec. 2.5; FROB version sec. 4.7).

``deliverMail(room)`` looks up the room's coordinates, navigates there, centres
on the door for at most 30 s, then says "Xavier here with your mail." until
the mail is picked up. TDL's ``spawn ... with sequential execution previous``
is plain sequencing in the task monad (``yield``); ``terminate in 0:0:30.0`` is
:func:`~frob_spec.time_limit` (``TIMED_OUT`` when the limit ends it); ``speak
... terminate at monitorPickup completed`` is a race (``|``) of the speaking,
which repeats the announcement and never ends by itself, against
``monitorPickUp`` (a key press on the robot when the mail is taken).

``centerOnDoor(x, y)`` is recursive: ``lookforDoor`` waits for the camera to see
the door (``Vision.door``: its offset in metres left of centre) and reports
the side it is on; off-centre, the robot steps 10 cm to that side (turn a
quarter, move, turn back: TDL's ``move(-10)`` / ``move(10)``) and centres
again. TDL's ``delay expansion`` and "disable execution until previous
execution completed" are what a tail call (``return center_on_door(...)``)
means here: the next level starts only when this one's step has ended. The
result is the number of steps taken. As in FROB, a subtree is built when its
task starts; TDL can expand it ahead of time, which changes when the work is
done but not what the robot does.

TDL exceptions: ``navigate_to_locn`` raises :class:`Blocked` when the robot
bumps into something or gets stuck on the way, ``get_room_coordinates``
raises :class:`UnknownRoom`; both are task exceptions
(:class:`~frob_spec.TaskException`) that ``deliverMail`` does not handle and
its ancestor :func:`mail_round` catches (``try`` / ``except`` around
``yield``), apologising and going on with the next room.
"""

from __future__ import annotations

from typing import Any

from frob_spec import (
    Bumpers,
    HeadingControl,
    Keyboard,
    Odometry,
    Robot,
    Speaker,
    StuckDetection,
    Task,
    TaskException,
    Vision,
    after,
    deadline,
    holds,
    lift,
    mk_task,
    say,
    snapshot_now,
    spec,
    task,
    time_limit,
    wait,
)
from frob_spec.primitives import goto_point, move, turn_to

__all__ = ["ROOMS", "ANNOUNCEMENT", "CENTRE_LIMIT", "DOOR_TOL", "SIDE_STEP", "REPEAT",
           "UnknownRoom", "Blocked", "get_room_coordinates", "navigate_to_locn",
           "look_for_door", "side_step", "center_on_door", "speak", "monitor_pick_up",
           "deliver_mail", "mail_round", "ROBOT"]

ROOMS: dict[int, tuple[float, float]] = {
    5301: (3.0, 0.0),
    5302: (3.0, 2.0),
    5303: (0.0, 2.5),
}
ANNOUNCEMENT = "Xavier here with your mail."
CENTRE_LIMIT = 30.0  # s: TDL's "terminate in 0:0:30.0"
DOOR_TOL = 0.05  # m: centred when the door is at most this far off-centre
SIDE_STEP = 0.1  # m: TDL's move(10)
REPEAT = 5.0  # s between announcements
BLOCKED = "blocked"


class UnknownRoom(TaskException):
    """The room is not in the table of room coordinates."""


class Blocked(TaskException):
    """Navigation to the room stopped: the way is blocked."""


def get_room_coordinates(room: int) -> tuple[float, float]:
    """TDL's ``getRoomCoordinates(room, &x, &y)``: a table look-up."""
    if room not in ROOMS:
        raise UnknownRoom(room)
    return ROOMS[room]


@task
def navigate_to_locn(x: float, y: float) -> Any:
    """Drive to ``(x, y)``; raise :class:`Blocked` on a bump or when stuck."""
    stop = Bumpers.bumped.tag(BLOCKED) | StuckDetection.stuck.tag(BLOCKED)
    r = yield goto_point((x, y)).map(lambda _: "arrived").till(stop)
    if r == BLOCKED:
        raise Blocked(x, y)
    return r


def look_for_door() -> Task:
    """TDL's ``lookforDoor(&whichSide)``: wait until the door is seen; -1 if it is to
    the left, 1 to the right, 0 centred."""
    seen = holds(lift(lambda d: d is not None, Vision.door)).snapshot_(Vision.door)
    return mk_task(None, seen, name="look_for_door").map(_which_side)


def _which_side(offset: float) -> int:
    if abs(offset) <= DOOR_TOL:
        return 0
    return -1 if offset > 0 else 1


@task
def side_step(which_side: int) -> Any:
    """Move ``SIDE_STEP`` to the left (``which_side < 0``) or right, facing the same way."""
    h = yield snapshot_now(Odometry.heading)
    yield turn_to((h + 90.0) % 360.0)
    yield move(-which_side * SIDE_STEP)  # facing left: forward is left
    yield turn_to(h)


@task
def center_on_door(x: float, y: float, steps: int = 0) -> Any:
    """TDL's recursive ``centerOnDoor``; the result is the number of side steps."""
    which_side = yield look_for_door()
    if which_side == 0:
        return steps
    yield side_step(which_side)
    return center_on_door(x, y, steps + 1)


@task
def speak(text: str) -> Any:
    """Say ``text`` every ``REPEAT`` seconds until terminated from outside."""
    while True:
        yield say(text)
        yield wait(after(REPEAT))


def monitor_pick_up() -> Task:
    """TDL's ``monitorPickUp``: completes when the recipient presses a key."""
    return mk_task(None, Keyboard.key, name="monitor_pick_up")


@task
def deliver_mail(room: int) -> Any:
    """TDL's ``deliverMail``; the result is the centring's (side steps, or ``TIMED_OUT``)."""
    x, y = get_room_coordinates(room)
    yield navigate_to_locn(x, y)
    centred = yield time_limit(CENTRE_LIMIT, center_on_door(x, y))
    yield speak(ANNOUNCEMENT) | monitor_pick_up()
    return centred


@task
def mail_round(rooms: tuple[int, ...]) -> Any:
    """Deliver to each room in turn; a failed delivery is apologised for and skipped."""
    results: dict[int, Any] = {}
    for room in rooms:
        try:
            results[room] = yield deliver_mail(room)
        except (Blocked, UnknownRoom) as e:
            yield say(f"Sorry, I cannot deliver to room {room}.")
            results[room] = type(e).__name__
    return results


ROBOT = Robot("xavier", [Odometry, HeadingControl, Vision, Bumpers, StuckDetection, Keyboard,
                         Speaker])

deliver_mail_spec = spec(
    deliver_mail(5301), name="deliver_mail", robot=ROBOT,
    description="navigate to room 5301, centre on its door (at most 30 s), announce the mail "
                "until it is picked up")

center_on_door_spec = spec(
    time_limit(CENTRE_LIMIT, center_on_door(*ROOMS[5301])), name="center_on_door",
    robot=ROBOT, properties=[deadline(CENTRE_LIMIT)],
    description="the centring under its 30 s limit")

mail_round_spec = spec(
    mail_round((5301, 5302)), name="mail_round", robot=ROBOT,
    description="deliver to two rooms, skipping one that cannot be reached")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ("deliver_mail", "no effector conflict"): "PROVEN",
    ("deliver_mail", "no deadlock"): "PROVEN",
    ("deliver_mail", "no timelock"): "PROVEN",
    ("center_on_door", "no effector conflict"): "PROVEN",
    ("center_on_door", "no deadlock"): "PROVEN",
    ("center_on_door", "no timelock"): "PROVEN",
    ("center_on_door", "deadline 30s"): "PROVEN",
    # mail_round names a caught exception by ``type(e).__name__``: the class of an exception
    # ``except ... as e`` caught, never of a stand-in, so the task is replayed
    ("mail_round", "no effector conflict"): "PROVEN",
    ("mail_round", "no deadlock"): "PROVEN",
    ("mail_round", "no timelock"): "PROVEN",
}
