"""Named tasks (Colbert): exact when nothing interrupts them, over-approximated when
something may."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from checker.check import CheckOptions, check_spec
from frob_spec import (
    CAMERA,
    Controller,
    WheelControl,
    after,
    both,
    deadline,
    interrupt,
    lift_t,
    named,
    resume,
    spec,
    wait,
)

W = WheelControl.set_wheel_speeds((0.2, 0.2))
CAM = Controller({CAMERA: True})


def results(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


def test_an_uninterrupted_named_task_is_its_body(tmp_path: Path) -> None:
    t = named("patrol", lift_t(W).till(after(1)))
    r = results(t, tmp_path, properties=[deadline(1, "d")])
    assert r["d"].verdict == "PROVEN" and r["d"].details["worst_case_seconds"] == 1.0


def test_an_interrupted_named_task_beside_a_disjoint_writer_is_proven(tmp_path: Path) -> None:
    t = both(named("patrol", lift_t(W).till(after(2)), on_interrupt=lift_t(W).till(after(0.5))),
             wait(after(1)).then(lambda _: interrupt("patrol"))
             .then(lambda _: lift_t(CAM).till(after(1))).then(lambda _: resume("patrol")))
    r = results(t, tmp_path)
    assert r["no effector conflict"].verdict == "PROVEN"
    # it may stay suspended if no resume came after the interrupt: never claimed free of it
    assert r["no deadlock"].verdict != "PROVEN"


def test_a_rival_of_an_interrupted_task_is_never_proven_safe(tmp_path: Path) -> None:
    # the rival drives only while the task is suspended: safe, but over-approximated
    t = both(named("patrol", lift_t(W).till(after(2))),
             wait(after(1)).then(lambda _: interrupt("patrol"))
             .then(lambda _: lift_t(W).till(after(0.5))).then(lambda _: resume("patrol")))
    assert results(t, tmp_path)["no effector conflict"].verdict != "PROVEN"


def test_maintain_over_approximates_its_freezes(tmp_path: Path) -> None:
    from frob_spec import Battery, HeadingControl, maintain

    charge = lift_t(CAM).till(after(1))  # the restoring task: the camera only, for the test
    body = lift_t(HeadingControl.set_speed(0.2)).till(after(2))
    t = maintain(Battery.level > 0.2, charge, body)
    r = results(t, tmp_path, properties=[deadline(5, "d")])
    assert r["no effector conflict"].verdict == "PROVEN"
    assert r["d"].verdict != "PROVEN"  # how often the battery runs low is not bounded
    rival = both(t, lift_t(CAM).till(after(0.5)))  # the restoring task may use the camera
    assert results(rival, tmp_path)["no effector conflict"].verdict != "PROVEN"
