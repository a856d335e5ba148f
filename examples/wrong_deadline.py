"""A deliberately wrong spec: Colbert's patrol cannot meet a 20 s deadline.

Three patrols of 4 m of driving and four half turns take about 28 s on the
robot; ``frob-check check`` computes the worst case from the controllers'
contracts, refutes the 20 s deadline with a counterexample run, and proves the
correct 40 s one.
"""

from __future__ import annotations

from typing import Any

from frob_spec import HeadingControl, Odometry, Robot, deadline, spec, task
from frob_spec.primitives import move, turn_to

ROBOT = Robot("pioneer", [Odometry, HeadingControl])


@task
def patrol(n: int) -> Any:
    """Back and forth ``n`` times between two points 1 m apart."""
    for _ in range(n):
        yield turn_to(180)
        yield move(1.0)
        yield turn_to(0)
        yield move(1.0)


too_tight = spec(patrol(3), name="patrol_20s", robot=ROBOT,
                 properties=[deadline(20, "within 20 s")])
enough = spec(patrol(3), name="patrol_40s", robot=ROBOT,
              properties=[deadline(40, "within 40 s")])

EXPECTED = {
    ("patrol_20s", "within 20 s"): "VIOLATED",
    ("patrol_20s", "no effector conflict"): "PROVEN",
    ("patrol_40s", "no effector conflict"): "PROVEN",
    ("patrol_40s", "within 40 s"): "PROVEN",
    ("patrol_20s", "no deadlock"): "PROVEN",
    ("patrol_20s", "no timelock"): "PROVEN",
    ("patrol_40s", "no deadlock"): "PROVEN",
    ("patrol_40s", "no timelock"): "PROVEN",
}
