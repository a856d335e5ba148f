"""RAP's move-object (examples/rap_move_object.py): the spawned hand monitor and lost objects."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from examples.rap_move_object import (
    CARRY,
    CONTAINER,
    GRIPPER_TIME,
    MEMORY_KEY,
    MONITOR,
    LostObject,
    deliver,
    drop_off_object,
    move_object,
)
from frob_spec import Evaluator, Step, Task, run
from frob_spec.kinematic import KinematicRobot

GRIP_TICKS = round(GRIPPER_TIME / 0.01)


@dataclass
class Carry:
    """The kinematic robot, and the object: carried while held, left where it was let go."""

    robot: KinematicRobot = field(default_factory=KinematicRobot)
    drop_at: float | None = None  # s: the object slips out of the gripper then
    obj: tuple[float, float] = (0.0, 0.0)
    held: list[bool] = field(default_factory=list)

    def __call__(self, step: Step) -> dict[str, object]:
        if self.drop_at is not None and step.time >= self.drop_at:
            self.robot.holding = False
        inputs = self.robot(step)
        if self.robot.holding:  # held CARRY ahead of the robot's centre, as the gripper does
            h = math.radians(self.robot.heading)
            self.obj = (self.robot.x + CARRY * math.cos(h), self.robot.y + CARRY * math.sin(h))
        self.held.append(self.robot.holding)
        return inputs


def go(t: Task, carry: Carry) -> tuple[list[Step], Evaluator]:
    ev = Evaluator(t, dt=0.01)
    steps = run(t, ticks=3000, plant=carry, plant_inputs=carry.robot.inputs(), evaluator=ev)
    return steps, ev


def monitor_active(s: Step) -> bool:
    return any(a.branch == f"spawn:{MONITOR}" for a in s.active)


def gripper(steps: list[Step]) -> list[tuple[int, str]]:
    return [(s.tick, s.outputs["gripper"]) for s in steps if "gripper" in s.outputs]


def test_the_monitor_runs_exactly_while_the_object_is_held() -> None:
    carry = Carry()
    steps, ev = go(move_object(CONTAINER), carry)
    last = steps[-1]
    assert last.status == "done" and last.result == "dropped, monitor terminated"
    (g, grasp_cmd), (u, release_cmd) = gripper(steps)
    assert (grasp_cmd, release_cmd) == ("grasp", "release")
    assert g == GRIP_TICKS  # after start-pickup
    # active from the grasp tick until (not including) the tick the gripper lets go
    assert [monitor_active(s) for s in steps] == [g <= s.tick < u for s in steps]
    # ... which is exactly when the gripper holds the object (after each tick's commands;
    # the plant does not run after the last tick)
    assert [monitor_active(s) for s in steps[:-1]] == carry.held
    assert ev.ctx.statuses[MONITOR] == "terminated"
    assert ev.ctx.db[MEMORY_KEY] is None


def test_the_object_ends_up_dropped_at_the_container() -> None:
    carry = Carry()
    steps, _ = go(move_object(CONTAINER), carry)
    assert not carry.robot.holding
    assert math.hypot(carry.obj[0] - CONTAINER[0], carry.obj[1] - CONTAINER[1]) < 0.05
    # let go only after start-drop-off, and finish-drop-off came last
    names = [a.task for s in steps for a in s.active if a.branch == "main"]
    order = [n for i, n in enumerate(names) if i == 0 or names[i - 1] != n]
    assert [n.split("(")[0] for n in order] == ["start-pickup", "finish-pickup", "goto_point",
                                                "start-drop-off", "finish-drop-off"]


def test_losing_the_object_fails_move_object_with_lost_object() -> None:
    carry = Carry(drop_at=2.0)  # on the way to the container
    steps, ev = go(move_object(CONTAINER), carry)
    last = steps[-1]
    assert last.status == "failed" and isinstance(last.result, LostObject)
    # the monitor saw it on the next tick, and the move to the container stopped there
    assert last.tick == round(2.0 / 0.01) + 1
    assert ev.ctx.statuses[MONITOR] == "failed"
    assert math.hypot(carry.robot.x - CONTAINER[0], carry.robot.y - CONTAINER[1]) > 0.5
    assert [cmd for _, cmd in gripper(steps)] == ["grasp"]


def test_an_ancestor_handles_the_loss() -> None:
    carry = Carry(drop_at=2.0)
    steps, _ = go(deliver(CONTAINER), carry)
    last = steps[-1]
    assert last.status == "done" and last.result == "lost"
    assert last.outputs["speaker"] == "I lost the object."
    assert all("speaker" not in s.outputs for s in steps[:-1])


def test_deliver_without_a_loss_is_move_object() -> None:
    steps, _ = go(deliver(CONTAINER), Carry())
    assert steps[-1].result == "dropped, monitor terminated"
    assert all("speaker" not in s.outputs for s in steps)


def test_drop_off_without_a_running_monitor_takes_the_second_method() -> None:
    for memory in ({}, {MEMORY_KEY: MONITOR}):  # nothing remembered; remembered but not running
        robot = KinematicRobot()
        robot.holding = True
        ev = Evaluator(drop_off_object(), dt=0.01, db=memory)
        steps = run(ev.task, ticks=500, plant=robot, plant_inputs=robot.inputs(), evaluator=ev)
        assert steps[-1].result == "dropped"
        assert [s.outputs["gripper"] for s in steps if "gripper" in s.outputs] == ["release"]
        assert not robot.holding
        assert ev.ctx.db.get(MEMORY_KEY) == memory.get(MEMORY_KEY)  # untouched
