"""RAP's move-object with a spawned hand monitor (fig. 3, sec. 2.2; FROB version sec. 4.6).

``move-object(container)`` is the sequence pickup-object, go-to container,
drop-off-object. ``pickup-object`` spawns ``monitor-hand`` (:func:`~frob_spec.spawn`)
and remembers it in RAP's memory (``mem-add``: :func:`~frob_spec.db_set`);
``drop-off-object`` has two methods chosen by their ``context``: if the
remembered monitor is running (:func:`~frob_spec.is_running` of the name read
from :func:`~frob_spec.db`) it terminates it right after letting go, otherwise
it only lets go. The paper's FROB could not spawn a task in one subtask and end
it in another, so it raced the whole sequence against the monitor; spawning
into the :func:`~frob_spec.scope` of ``move_object`` keeps RAP's structure: the
monitor runs exactly while the object is held, and ends with the scope at the
latest.

``on-event (lost-object) :fail``: the monitor raises the
:class:`~frob_spec.TaskException` :class:`LostObject` when the gripper stops
holding the object; it is raised at ``move_object``'s scope, so move-object
fails, and an ancestor handles it (:func:`deliver`, with
:func:`~frob_spec.catch`). Start/finish of pickup and drop-off (lowering and
raising the gripper) are timed waits. The gripper's holding state is
:attr:`GripperState.holding <frob_spec.GripperState>`.
"""

from __future__ import annotations

from typing import Any

from frob_spec import (
    GRIPPER,
    HEADING,
    SPEED,
    Gripper,
    GripperState,
    HeadingControl,
    Odometry,
    Robot,
    Speaker,
    Task,
    TaskException,
    after,
    catch,
    commanding,
    db,
    db_set,
    deadline,
    grasp,
    holds,
    is_running,
    mk_task,
    never_,
    say,
    scope,
    snapshot_now,
    spawn,
    spec,
    task,
    terminate,
    ungrasp,
    wait,
)
from frob_spec.primitives import goto_point

__all__ = ["LostObject", "MONITOR", "MEMORY_KEY", "GRIPPER_TIME", "HOLDING", "monitor_hand",
           "pickup_object", "drop_off_object", "move_object", "deliver", "CONTAINER", "CARRY",
           "short_of", "ROBOT"]

MONITOR = "monitor-hand"
MEMORY_KEY = "monitoring-hand"
GRIPPER_TIME = 0.5  # s to lower or raise the gripper
CONTAINER = (2.0, 0.5)
CARRY = 0.25  # m: a held object rides this far ahead of the robot's centre (its rim + radius)

HOLDING = GripperState.holding


class LostObject(TaskException):
    """The gripper lost the object it was holding (RAP's ``lost-object`` event)."""


def _gripper_motion(name: str) -> Task:
    return mk_task(None, after(GRIPPER_TIME), name=name)


@task
def monitor_hand() -> Any:
    """Watch the gripper; raise :class:`LostObject` as soon as it holds nothing."""
    yield wait(holds(~HOLDING))
    raise LostObject("the gripper lost the object")


@task
def pickup_object() -> Any:
    """start-pickup; grasp; spawn monitor-hand and remember it; finish-pickup."""
    yield _gripper_motion("start-pickup")
    yield grasp()
    yield spawn(MONITOR, monitor_hand())
    yield db_set(MEMORY_KEY, MONITOR)
    yield _gripper_motion("finish-pickup")


@task
def _drop_off_monitored(monitor: str) -> Any:
    """drop-off-object's first method: context (monitor-hand ?task)."""
    yield _gripper_motion("start-drop-off")
    yield ungrasp()
    yield terminate(monitor)  # in the same tick as letting go: the monitor never sees it
    yield db_set(MEMORY_KEY, None)
    yield _gripper_motion("finish-drop-off")
    return "dropped, monitor terminated"


@task
def _drop_off_unmonitored() -> Any:
    """drop-off-object's second method: context (not (monitor-hand ?task))."""
    yield _gripper_motion("start-drop-off")
    yield ungrasp()
    yield _gripper_motion("finish-drop-off")
    return "dropped"


@task
def drop_off_object() -> Any:
    """Choose the method whose context holds: is the remembered monitor running?"""
    monitor = yield snapshot_now(db(MEMORY_KEY))
    if monitor is not None and (yield snapshot_now(is_running(monitor))):
        return _drop_off_monitored(monitor)
    return _drop_off_unmonitored()


def short_of(here: Any, point: tuple[float, float], by: float) -> tuple[Any, Any]:
    """The point ``by`` metres before ``point`` on the way from ``here`` (``point`` itself
    when ``here`` is that close already)."""
    dx, dy = point[0] - here[0], point[1] - here[1]
    d = (dx * dx + dy * dy) ** 0.5
    if d <= by:
        return point
    return (point[0] - dx * by / d, point[1] - dy * by / d)


@task
def _move_object_net(container: tuple[float, float]) -> Any:
    yield pickup_object()
    # the gripper holds the object ahead of the robot: stop short, so the object is over it
    here = yield snapshot_now(Odometry.position)
    yield goto_point(short_of(here, container, CARRY))
    return (yield drop_off_object())


def move_object(container: tuple[float, float]) -> Task:
    """RAP's ``move-object``: fails with :class:`LostObject` if the object is lost."""
    return scope(_move_object_net(container))


@task
def _report_loss(exc: TaskException) -> Any:
    yield say("I lost the object.")
    return "lost"


def deliver(container: tuple[float, float]) -> Task:
    """An ancestor of ``move_object`` that handles the loss of the object."""
    return catch(move_object(container), LostObject, _report_loss)


ROBOT = Robot("pioneer", [Odometry, HeadingControl, Gripper, GripperState, Speaker])

# grasping or letting go while the base is driving would drop or drag the object
GRIP_STANDING = never_(commanding(GRIPPER) & (commanding(HEADING) | commanding(SPEED)),
                       "the gripper acts only while the base stands")

move_object_spec = spec(
    move_object(CONTAINER), name="move_object", robot=ROBOT,
    properties=[deadline(15), GRIP_STANDING],
    description="pick up, carry to the container and drop off, monitoring the hand; "
                "fails with LostObject if the gripper loses the object")

deliver_spec = spec(
    deliver(CONTAINER), name="deliver", robot=ROBOT, properties=[deadline(15), GRIP_STANDING],
    description="move_object, saying so when the object is lost")

drop_off_spec = spec(
    drop_off_object(), name="drop_off_object", robot=ROBOT, properties=[deadline(1.5)],
    description="drop-off-object on its own: no monitor is running, so the second method")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ("move_object", "the gripper acts only while the base stands"): "PROVEN",
    ("deliver", "the gripper acts only while the base stands"): "PROVEN",
    ('move_object', 'no effector conflict'): 'PROVEN',
    ('move_object', 'no deadlock'): 'PROVEN',
    ('move_object', 'no timelock'): 'PROVEN',
    ('move_object', 'deadline 15s'): 'UNKNOWN',
    ('deliver', 'no effector conflict'): 'PROVEN',
    ('deliver', 'no deadlock'): 'PROVEN',
    ('deliver', 'no timelock'): 'PROVEN',
    ('deliver', 'deadline 15s'): 'UNKNOWN',
    ('drop_off_object', 'no effector conflict'): 'PROVEN',
    ('drop_off_object', 'no deadlock'): 'PROVEN',
    ('drop_off_object', 'no timelock'): 'PROVEN',
    ('drop_off_object', 'deadline 1.5s'): 'PROVEN',
}
