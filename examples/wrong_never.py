"""A deliberately wrong spec: the robot announces its arrival while it is still driving.

The spec's own ``never_`` property says the speaker is never used while the base
is commanded. ``announce_early`` speaks after a fixed second, in parallel with a
go-to that takes several: ``frob-check check`` refutes the property with a
counterexample at the tick it speaks. ``announce_after`` speaks once the go-to
has ended and is proven.
"""

from __future__ import annotations

from typing import Any

from frob_spec import (
    HEADING,
    SPEAKER,
    SPEED,
    HeadingControl,
    Odometry,
    Robot,
    Speaker,
    after,
    both,
    commanding,
    never_,
    say,
    spec,
    task,
    wait,
)
from frob_spec.primitives import goto_point

ROBOT = Robot("pioneer", [Odometry, HeadingControl, Speaker])
GOAL = (2.0, 0.0)

QUIET_WHILE_DRIVING = never_(commanding(SPEAKER) & (commanding(HEADING) | commanding(SPEED)),
                             "never talks while driving")


@task
def _announce_after(seconds: float) -> Any:
    yield wait(after(seconds))
    yield say("arrived")


@task
def _go_then_announce() -> Any:
    yield goto_point(GOAL)
    yield say("arrived")


announce_early = spec(both(goto_point(GOAL), _announce_after(1.0)), name="announce_early",
                      robot=ROBOT, properties=[QUIET_WHILE_DRIVING],
                      description="says 'arrived' one second into a drive of several")
announce_after = spec(_go_then_announce(), name="announce_after", robot=ROBOT,
                      properties=[QUIET_WHILE_DRIVING],
                      description="says 'arrived' when the go-to has ended")

EXPECTED = {
    ("announce_early", "never talks while driving"): "VIOLATED",
    ("announce_after", "never talks while driving"): "PROVEN",
    ("announce_early", "no effector conflict"): "PROVEN",
    ("announce_early", "no deadlock"): "PROVEN",
    ("announce_early", "no timelock"): "PROVEN",
    ("announce_after", "no effector conflict"): "PROVEN",
    ("announce_after", "no deadlock"): "PROVEN",
    ("announce_after", "no timelock"): "PROVEN",
}
