"""Recording a run as a trace, and reading it back."""

from __future__ import annotations

from pathlib import Path

import pytest

from frob_spec import HeadingControl, Odometry, Robot, SpecError, mk_task, sensor_event, spec
from frob_spec.kinematic import KinematicRobot
from frob_spec.primitives import move
from frob_spec.recording import record_run
from frob_spec.trace import read_trace


def test_a_recorded_run_reads_back_tick_for_tick(tmp_path: Path) -> None:
    s = spec(move(0.3), name="short move", robot=Robot("r", [Odometry, HeadingControl]))
    robot = KinematicRobot(dt=0.01)
    last = record_run(s, tmp_path / "run.jsonl", ticks=2000, plant=robot,
                      plant_inputs=robot.inputs())
    tr = read_trace(tmp_path / "run.jsonl")
    assert tr.complete and tr.end is not None
    assert tr.end["status"] == "done" == last.status
    assert len(tr.ticks) == last.tick + 1
    assert tr.header["spec"]["task"] == "short move"
    assert tr.header["spec"]["line"] == 17
    assert len(tr.header["spec_hash"]) == 64
    assert tr.ticks[0]["outputs"]["speed"] > 0
    assert tr.ticks[0]["active"][0]["task"] == "move(0.3)"
    assert abs(tr.ticks[-1]["inputs"]["position"][0] - 0.3) < 0.03


def test_same_run_gives_byte_identical_traces(tmp_path: Path) -> None:
    stop = sensor_event("stop")
    t = mk_task(HeadingControl.set_speed(0.2), stop.tag("stopped"))
    for name in ("a.jsonl", "b.jsonl"):
        record_run(t, tmp_path / name, ticks=50, stop=[None] * 20 + [1])
    assert (tmp_path / "a.jsonl").read_bytes() == (tmp_path / "b.jsonl").read_bytes()
    assert read_trace(tmp_path / "a.jsonl").end["result"] == "stopped"  # type: ignore[index]


def test_a_failing_run_leaves_no_trace(tmp_path: Path) -> None:
    t = mk_task(HeadingControl.set_speed(Odometry.heading / 0), sensor_event("never"))
    with pytest.raises(SpecError, match="ZeroDivisionError"):
        record_run(t, tmp_path / "bad.jsonl", ticks=10, heading=1.0)
    assert list(tmp_path.iterdir()) == []
