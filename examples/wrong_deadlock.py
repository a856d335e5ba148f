"""A deliberately wrong spec: a robot that waits for a message no task sends.

The courier drives to the pick-up point and waits for ``"loaded"`` before it
leaves; the loader task in parallel announces itself but sends ``"ready"``
instead. ``frob-check check`` finds the reached wait that can never end (a
deadlock) and shows it in a counterexample run; the corrected spec, whose
loader sends ``"loaded"``, is proven deadlock-free.
"""

from __future__ import annotations

from typing import Any

from frob_spec import HeadingControl, Odometry, Robot, Speaker, both, receive, say, send, spec, task
from frob_spec.primitives import goto_point

ROBOT = Robot("courier", [Odometry, HeadingControl, Speaker])


@task
def courier() -> Any:
    yield goto_point((1.0, 0.0))
    yield receive("loaded")  # waits until the loader says the box is on board
    yield goto_point((0.0, 0.0))


@task
def loader(message: str) -> Any:
    yield say("loading")
    yield send(message)


wrong = spec(both(courier(), loader("ready")), name="courier_waits_forever", robot=ROBOT,
             description="the loader sends 'ready', the courier waits for 'loaded'")
right = spec(both(courier(), loader("loaded")), name="courier", robot=ROBOT,
             description="the loader sends what the courier waits for")

EXPECTED = {
    ("courier_waits_forever", "no effector conflict"): "PROVEN",
    ("courier_waits_forever", "no deadlock"): "VIOLATED",
    ("courier_waits_forever", "no timelock"): "PROVEN",
    ("courier", "no effector conflict"): "PROVEN",
    ("courier", "no deadlock"): "PROVEN",
    ("courier", "no timelock"): "PROVEN",
}
