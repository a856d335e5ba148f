"""A deliberately wrong spec: a second wheel controller in parallel with a go-to.

``goto_point`` drives the base through HeadingControl (steering and throttle);
the "nudge" branch writes the wheel speeds of the same base at the same time.
FROB's type system cannot see this; ``frob-check check`` refutes conflict
freedom with a counterexample at the first tick, and the arbitrated variant
(the two combined by ``subsumes`` into one writer) is proven free of conflicts.
"""

from __future__ import annotations

from frob_spec import (
    HeadingControl,
    Odometry,
    Robot,
    WheelControl,
    after,
    lift_t,
    race,
    spec,
    subsumes,
    with_priority,
)
from frob_spec.primitives import goto_point

ROBOT = Robot("pioneer", [Odometry, HeadingControl, WheelControl])

nudge = lift_t(WheelControl.set_wheel_speeds((0.1, 0.3))).till(after(2.0))
move_to = goto_point((2.0, 0.0))

conflicting = spec(race(move_to, nudge), name="goto_with_nudge", robot=ROBOT,
                   description="goto_point and a wheel controller in parallel: a conflict")

# the same two wishes, arbitrated: one writer of the wheels (the nudge wins while it lasts)
arbitrated_controller = subsumes(
    with_priority(WheelControl.set_wheel_speeds((0.1, 0.3)), 1.0),
    with_priority(WheelControl.set_wheel_speeds((0.3, 0.3)), 0.0)).controller
arbitrated = spec(lift_t(arbitrated_controller).till(after(2.0)), name="arbitrated", robot=ROBOT,
                  description="the wheel commands combined by subsumes: one writer")

EXPECTED = {
    ("goto_with_nudge", "no effector conflict"): "VIOLATED",
    ("arbitrated", "no effector conflict"): "PROVEN",
    ("goto_with_nudge", "no deadlock"): "PROVEN",
    ("goto_with_nudge", "no timelock"): "PROVEN",
    ("arbitrated", "no deadlock"): "PROVEN",
    ("arbitrated", "no timelock"): "PROVEN",
}
