"""Tests of the executor: the tick loop, its endings, recording, and determinism."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import pytest

from frob_spec import (
    HeadingControl,
    Odometry,
    Robot,
    Vision,
    lift_t,
    sensor,
    spec,
    wait,
    when,
)
from frob_spec.errors import CapabilityError, SpecError
from frob_spec.loader import load_path
from frob_spec.trace import read_trace
from runtime.executor import RunResult, run
from runtime.scenario import ScenarioError, parse_scenario
from runtime.world import World, world_from_data

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
EXAMPLES = ROOT / "examples"
sys.path.insert(0, str(HERE))
from _kinematic_plant import KinematicPlant  # noqa: E402

WORLD_DATA: dict[str, Any] = {
    "version": 1, "name": "open floor",
    "room": {"min": [-3.0, -3.0], "max": [3.0, 3.0]},
    "robot": {"x": 0.0, "y": 0.0},
    "doors": [{"name": "lab", "a": [3.0, -1.0], "b": [3.0, 1.0]}],
}


def world() -> World:
    return world_from_data(WORLD_DATA)


def example(file: str, name: str) -> Any:
    return next(s for s in load_path(EXAMPLES / file).specs if s.name == name)


def go(target: Any, **kw: Any) -> RunResult:
    """Run on the physics plant (the default)."""
    return run(target, kw.pop("world", None) or world(), **kw)


def go_kinematic(target: Any, **kw: Any) -> RunResult:
    """Run on the kinematic plant: exact motion, and no walls to stop a runaway."""
    w = world()
    return run(target, w, plant=KinematicPlant(w, dt=kw.get("dt", 0.01)), **kw)


# ---------------------------------------------------------------------------
# Endings


def test_patrol_runs_to_done_and_its_trace_says_so(tmp_path: Path) -> None:
    path = tmp_path / "patrol.jsonl"
    r = go(example("colbert_patrol.py", "patrol"), trace=path)
    assert (r.ending, r.status, r.result) == ("done", "done", "done")
    assert r.trace_path == str(path) and r.steps is None and r.trace is None
    t = read_trace(path)
    assert len(t.ticks) == r.ticks
    assert t.end is not None and t.end["status"] == "done" and t.end["result"] == "done"
    assert t.end["reason"].startswith("done:")
    assert r.duration == pytest.approx(t.ticks[-1]["time"])
    assert t.header["seed"] == 0 and t.header["scenario"] is None
    assert t.header["world"]["name"] == "open floor"
    # back and forth twice along x: the recorded poses reach about -1 m and come back
    xs = [tick["world"]["pose"][0] for tick in t.ticks]
    assert min(xs) == pytest.approx(-1.0, abs=0.05)
    assert abs(xs[-1]) < 0.05


def test_the_duration_limit_stops_a_task_that_never_ends() -> None:
    r = go(example("colbert_patrol.py", "patrol_forever"), duration=3.0)
    assert (r.ending, r.status, r.result) == ("duration", "running", None)
    assert r.ticks == 300 and r.duration == pytest.approx(3.0)
    assert r.trace is not None and r.trace.end is not None
    assert r.trace.end["status"] == "stopped" and r.trace.end["reason"].startswith("duration")


def test_a_failing_task_ends_failed() -> None:
    from frob_spec import TaskException, fail

    class Broken(TaskException):
        """The task's own failure."""

    r = go(fail(Broken("nope")))
    assert r.ending == "failed" and r.status == "failed" and not r.ok
    assert isinstance(r.result, Broken)


def test_leaving_the_world_is_a_fault() -> None:
    drive = lift_t(HeadingControl.set_speed(1.0))  # straight on, never stops
    r = go_kinematic(spec(drive, name="runaway", robot=Robot("r", [HeadingControl])),
                     duration=60)
    assert r.ending == "fault" and "left the world" in r.reason
    # the room ends at x = 3 m: the fault comes within a tick of reaching it at 1 m/s
    assert r.duration == pytest.approx(3.0, abs=0.02)
    assert r.status == "running"


def test_a_conflict_stops_the_run_under_policy_error(tmp_path: Path) -> None:
    target = example("wrong_conflict.py", "goto_with_nudge")
    path = tmp_path / "c.jsonl"
    r = go(target, trace=path)
    assert r.ending == "conflict" and r.conflicts == 1
    assert r.first_conflict is not None and r.first_conflict[0] == r.ticks - 1
    t = read_trace(path)
    assert t.ticks[-1]["conflicts"] and t.end is not None and t.end["status"] == "stopped"
    assert t.end["reason"].startswith("conflict:")


@pytest.mark.parametrize("policy", ["first", "last"])
def test_policies_first_and_last_record_conflicts_and_go_on(policy: Any) -> None:
    target = example("wrong_conflict.py", "goto_with_nudge")
    r = go(target, conflict_policy=policy, duration=1.0)
    assert r.ending == "duration" and r.ticks == 100
    assert r.trace is not None
    conflicted = [t for t in r.trace.ticks if t["conflicts"]]
    assert len(conflicted) == r.conflicts > 1
    wheels = [t["outputs"].get("wheels") for t in conflicted]
    # the nudge (0.1, 0.3) is the second writer: "last" keeps it, "first" does not
    assert all((w == [0.1, 0.3]) == (policy == "last") for w in wheels)


def test_a_missing_capability_is_refused_before_the_first_tick(tmp_path: Path) -> None:
    needs_vision_task = wait(when(sensor("objects") != ()))
    path = tmp_path / "never.jsonl"
    w = world()
    plant = KinematicPlant(w)
    with pytest.raises(CapabilityError, match="Vision"):
        run(spec(needs_vision_task, name="ball_watch", robot=Robot("blind", [Odometry])), w,
            trace=path, plant=plant)
    assert not path.exists() and plant.time == 0.0
    # with the capability the same task starts
    ok = go(spec(needs_vision_task, name="ball_watch", robot=Robot("eye", [Vision])),
            duration=0.05)
    assert ok.ending == "duration"


def test_bad_arguments_are_refused() -> None:
    t = example("colbert_patrol.py", "patrol")
    for kw in ({"dt": 0}, {"dt": float("nan")}, {"duration": -1}, {"conflict_policy": "any"},
               {"seed": 1.5}):
        with pytest.raises(SpecError):
            go(t, **kw)


# ---------------------------------------------------------------------------
# Scenarios


def test_scenario_presses_reach_the_task_and_actions_reach_the_plant() -> None:
    clicks = example("signal_click.py", "double_click")
    scenario = parse_scenario({"version": 1, "events": [
        {"time": 0.10, "event": "lbp"}, {"time": 0.15, "event": "lbp"},
        {"time": 0.50, "event": "lbp"}],
        "actions": [{"time": 0.2, "action": "close_door", "name": "lab"}]})
    w = world()
    plant = KinematicPlant(w)
    r = run(clicks, w, scenario, plant=plant, duration=1.0)
    assert r.steps is not None
    sent = [(s.tick, m) for s in r.steps for m in s.events.get("sent", [])]
    assert sent == [(20, ["click", "DOUBLE"]), (60, ["click", "SINGLE"])]
    assert [(round(t, 6), a, args) for t, a, args in plant.acts] == [
        (0.2, "close_door", {"name": "lab"})]


def test_overrides_replace_the_plant_readings_over_their_interval() -> None:
    scenario = parse_scenario({"version": 1, "overrides": [
        {"sensor": "position", "value": [9.0, 9.0], "from": 0.05, "until": 0.08}]})
    r = go(example("colbert_patrol.py", "patrol_forever"), scenario=scenario, duration=0.1)
    assert r.steps is not None
    overridden = [s.tick for s in r.steps if s.inputs["position"] == (9.0, 9.0)]
    assert overridden == [5, 6, 7]


def test_a_scenario_naming_a_door_the_world_lacks_is_refused(tmp_path: Path) -> None:
    p = tmp_path / "s.toml"
    p.write_text('version = 1\n[[actions]]\ntime = 1\naction = "open_door"\nname = "attic"\n')
    with pytest.raises(ScenarioError, match="attic"):
        go(example("colbert_patrol.py", "patrol"), scenario=p)


# ---------------------------------------------------------------------------
# Recording


def test_the_in_memory_trace_is_what_the_file_holds(tmp_path: Path) -> None:
    target = example("colbert_patrol.py", "patrol_forever")
    mem = go(target, duration=0.5)
    path = tmp_path / "t.jsonl"
    go(target, duration=0.5, trace=path)
    disk = read_trace(path)
    assert mem.trace is not None
    assert mem.trace.header == disk.header
    assert mem.trace.ticks == disk.ticks
    assert mem.trace.end == disk.end
    assert mem.steps is not None and len(mem.steps) == len(disk.ticks) == mem.ticks


def test_keep_steps_false_records_nothing() -> None:
    r = go(example("colbert_patrol.py", "patrol"), keep_steps=False)
    assert r.ending == "done" and r.steps is None and r.trace is None and r.ticks > 0


def test_ctrl_c_inside_the_loop_leaves_no_trace_file(tmp_path: Path) -> None:
    path = tmp_path / "cut.jsonl"
    path.write_text("an older trace\n")

    def interrupt(step: Any, snapshot: Any) -> None:
        if step.tick == 50:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        go(example("colbert_patrol.py", "patrol"), trace=path, live=interrupt)
    assert path.read_text() == "an older trace\n"  # untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cut.jsonl"]  # no .part left


def test_monitor_violations_are_reported_with_their_first_tick() -> None:
    from frob_spec import always

    slow = always(sensor("position")[0] < 0.5, name="stays left of 0.5 m")
    drive = lift_t(HeadingControl.set_speed(1.0))
    target = spec(drive, name="drive", robot=Robot("r", [HeadingControl, Odometry]),
                  properties=[slow])
    r = go_kinematic(target, duration=1.0)
    # at 1 m/s from x = 0 the robot passes 0.5 m at t = 0.5 s
    assert r.violations == {"stays left of 0.5 m": pytest.approx(50, abs=1)}


NOISY_WORLD: dict[str, Any] = {
    **WORLD_DATA, "robot": {"x": 0.0, "y": 0.0, "sonar_noise": 0.02, "odometry_drift": 0.5},
    "obstacles": [{"shape": "circle", "name": "pillar", "x": 2.2, "y": 0.0, "radius": 0.3}],
}

_CHILD = textwrap.dedent("""
    import sys
    from pathlib import Path
    from frob_spec.loader import load_path
    from runtime.executor import run
    from runtime.scenario import parse_scenario
    from runtime.world import world_from_data
    w = world_from_data({world!r})
    target = next(s for s in load_path(Path({spec!r})).specs if s.name == "approach")
    scenario = parse_scenario({{"version": 1, "overrides": [
        {{"sensor": "battery", "value": 0.5, "from": 1.0, "until": 1.5}}],
        "events": [{{"time": 2.5, "event": "stuck"}}]}})
    r = run(target, w, scenario, seed={seed}, duration=15, trace={out!r})
    print(r.ending, r.ticks)
""")


def _child_run(tmp_path: Path, name: str, seed: int, hashseed: str) -> bytes:
    out = tmp_path / f"{name}.jsonl"
    code = _CHILD.format(world=NOISY_WORLD, spec=str(EXAMPLES / "colbert_patrol.py"),
                         out=str(out), seed=seed)
    env = {**os.environ, "PYTHONHASHSEED": hashseed}
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env,
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    return out.read_bytes()


def test_the_same_run_gives_a_byte_identical_trace_in_other_processes(tmp_path: Path) -> None:
    first = _child_run(tmp_path, "a", 7, "1")
    assert _child_run(tmp_path, "b", 7, "2") == first
    trace = read_trace(tmp_path / "a.jsonl")
    assert trace.header["seed"] == 7
    assert [k for k, t in enumerate(trace.ticks) if t["inputs"]["battery"] == 0.5] == list(
        range(100, 150))
    # the scripted stuck event ends the approach (Colbert's stalled-motor check)
    assert trace.end is not None and trace.end["result"] == "stuck"
    assert trace.ticks[-1]["tick"] == 250 and "stuck" in trace.ticks[-1]["events"]


def test_the_seed_is_what_the_noise_depends_on(tmp_path: Path) -> None:
    target = example("colbert_patrol.py", "approach")
    w = world_from_data(NOISY_WORLD)
    a, b, c = (go(target, world=w, seed=seed, duration=1.0) for seed in (7, 7, 8))
    assert a.trace is not None and b.trace is not None and c.trace is not None
    assert a.trace.ticks == b.trace.ticks
    assert [t["inputs"]["sonars"] for t in a.trace.ticks] != [
        t["inputs"]["sonars"] for t in c.trace.ticks]


def test_a_realtime_run_records_the_same_trace() -> None:
    target = example("colbert_patrol.py", "patrol_forever")
    fast = go(target, duration=0.2)
    paced = go(target, duration=0.2, realtime=True)
    assert fast.trace is not None and paced.trace is not None
    assert paced.trace.ticks == fast.trace.ticks and paced.trace.end == fast.trace.end
