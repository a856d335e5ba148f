"""Counterexample replay in physics: staging, judging, the outputs and the player.

The counterexamples are real: ``check_spec`` on the deliberately wrong examples (and on
small specs written here), so the replay is tested on what the checker writes.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from checker.check import CheckOptions, check_spec
from frob_spec.loader import load_path
from frob_spec.trace import read_trace
from runtime.counterexample import ReplayError, default_slack, load_counterexample
from runtime.plant import PhysicsPlant
from runtime.player import MAX_FRAMES, _frame_ticks
from runtime.replay import replay_counterexample
from runtime.staging import stage
from runtime.world import world_from_data

ROOT = Path(__file__).resolve().parents[2]
WRONG = {
    "conflict": ("wrong_conflict.py", "goto_with_nudge", "no effector conflict"),
    "deadline": ("wrong_deadline.py", "patrol_20s", "within 20 s"),
    "deadlock": ("wrong_deadlock.py", "courier_waits_forever", "no deadlock"),
    "never": ("wrong_never.py", "announce_early", "never talks while driving"),
}

# A kinematic-only violation: the speech at 1.6 s coincides with the kinematic robot's
# arrival at 0.5 m; the physics robot, limited in acceleration, is still driving then.
TALK_WHEN_IDLE = '''
from typing import Any
from frob_spec import (HEADING, SPEAKER, HeadingControl, Odometry, Robot, Speaker, after, both,
                       commanding, never_, say, spec, task, wait)
from frob_spec.primitives import goto_point

@task
def talk_at(seconds: float) -> Any:
    yield wait(after(seconds))
    yield say("here")

@task
def go_and_stay() -> Any:
    yield goto_point((0.5, 0.0))
    yield wait(after(3.0))

talk = spec(both(go_and_stay(), talk_at(1.6)), name="talk_when_idle",
            robot=Robot("pioneer", [Odometry, HeadingControl, Speaker]),
            properties=[never_(commanding(SPEAKER) & ~commanding(HEADING), "never talks idle")])
'''

# a violation that takes the spec's own events: "go" twice before "stop" keeps it driving
# past its deadline (the robot has no such events; the scenario scripts them)
OWN_EVENTS = '''
from frob_spec import (SPEED, Controller, after, at_most, deadline, lift_t, repeat, sensor_event,
                       spec, wait)
speed = Controller({SPEED: 0.3}, name="speed")
body = wait(sensor_event("go")).then(lambda _: lift_t(speed).till(after(0.05)))
errand = spec(repeat(2, body).till(sensor_event("stop")), name="errand",
              assumptions=[at_most(sensor_event("stop"), 0)], properties=[deadline(0.2, "d")])
'''

TIMELOCK = '''
from frob_spec import forever, pure, spec
spinning = spec(forever(pure(1)), name="spinning")
'''


def counterexample(file: Path, task: str, prop: str, out: Path) -> Path:
    """The counterexample ``check_spec`` writes for ``prop`` of ``task`` (it must be VIOLATED)."""
    module = load_path(file)
    spec = next(s for s in module.specs if s.name == task)
    results = {r.property: r for r in check_spec(spec, module.name, CheckOptions(out=out))}
    r = results[prop]
    assert r.verdict == "VIOLATED" and r.counterexample, (r.verdict, r.reason)
    return Path(r.counterexample)


@pytest.fixture(scope="module")
def wrong_cex(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("check")
    return {kind: counterexample(ROOT / "examples" / f, task, prop, out)
            for kind, (f, task, prop) in WRONG.items()}


def keys(rec: dict[str, Any]) -> set[tuple[str, str, int]]:
    return {(a["task"], a["file"], a["line"]) for a in rec["active"]}


def embedded_data(html: str) -> dict[str, Any]:
    m = re.search(r"^const D = (.*);$", html, re.M)
    assert m is not None
    data: dict[str, Any] = json.loads(m.group(1).replace("<\\/", "</"))
    return data


# ---------------------------------------------------------------------------
# Every deliberately wrong example


@pytest.mark.parametrize("kind", sorted(WRONG))
def test_every_wrong_example_replays_reproduced(kind: str, wrong_cex: dict[str, Path],
                                                tmp_path: Path) -> None:
    cex = load_counterexample(wrong_cex[kind])
    report = replay_counterexample(wrong_cex[kind], out=tmp_path)
    v = report.verdict
    assert v.reproduced, v.reason
    assert v.divergence is None and v.tick is not None and cex.tick is not None
    slack = default_slack(cex.seconds)
    physics = read_trace(tmp_path / "trace.jsonl")
    rec = physics.ticks[v.tick]
    if kind == "conflict":
        want = {c["effector"] for c in cex.trace.ticks[cex.tick]["conflicts"]}
        assert want <= {c["effector"] for c in rec["conflicts"]}
        assert abs(v.tick - cex.tick) * cex.dt <= slack + 1e-9
    elif kind == "deadline":
        assert v.tick == cex.tick and rec["status"] == "running"
    elif kind == "deadlock":
        waiting = keys(cex.trace.ticks[cex.tick])
        assert waiting & keys(rec)
    else:
        assert report.physics.violations[cex.property_name]
        assert abs(v.tick - cex.tick) * cex.dt <= slack + 1e-9
    saved = json.loads((tmp_path / "report.json").read_text())
    assert saved["verdict"] == "REPRODUCED" and saved["physics"]["tick"] == v.tick
    for name in ("trace.jsonl", "scenario.json", "world.json", "trajectory.png", "timeline.png",
                 "player.html"):
        assert (tmp_path / name).stat().st_size > 0


def test_the_written_scenario_and_world_rerun_the_same_trace(wrong_cex: dict[str, Path],
                                                             tmp_path: Path) -> None:
    from runtime.executor import run
    from runtime.world import load_world

    report = replay_counterexample(wrong_cex["deadlock"], out=tmp_path)
    spec = next(s for s in load_path(ROOT / "examples" / "wrong_deadlock.py").specs
                if s.name == "courier_waits_forever")
    again = run(spec, load_world(tmp_path / "world.json"), tmp_path / "scenario.json",
                duration=report.staged.duration, conflict_policy="first", trace=tmp_path / "b")
    assert again.ticks == len(report.physics.trace.ticks)
    assert read_trace(tmp_path / "b").ticks == report.physics.trace.ticks


def test_a_replay_is_deterministic(wrong_cex: dict[str, Path], tmp_path: Path) -> None:
    replay_counterexample(wrong_cex["never"], out=tmp_path / "a")
    replay_counterexample(wrong_cex["never"], out=tmp_path / "b")
    for name in ("report.json", "player.html", "scenario.json", "world.json"):
        assert (tmp_path / "a" / name).read_text().replace(str(tmp_path / "a"), "X") == \
            (tmp_path / "b" / name).read_text().replace(str(tmp_path / "b"), "X")


# ---------------------------------------------------------------------------
# Not reproduced: a kinematic-only violation


def test_a_kinematic_only_violation_is_not_reproduced_and_says_where_the_runs_part(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # a spec file outside the working folder is not imported
    spec_file = tmp_path / "talk_when_idle.py"
    spec_file.write_text(TALK_WHEN_IDLE)
    path = counterexample(spec_file, "talk_when_idle", "never talks idle", tmp_path / "check")
    cex = load_counterexample(path)
    report = replay_counterexample(path, out=tmp_path / "replay")
    v = report.verdict
    assert not v.reproduced and v.divergence is not None
    # the divergence is the first tick whose active tasks or status differ
    physics = read_trace(tmp_path / "replay" / "trace.jsonl")
    first = next(k for k, (a, b) in enumerate(zip(cex.trace.ticks, physics.ticks, strict=False))
                 if keys(a) != keys(b) or a["status"] != b["status"])
    d = v.divergence
    assert d.tick == first
    assert d.physics_pose == tuple(physics.ticks[first]["world"]["pose"])
    assert d.cex_pose is not None
    assert d.cex_pose[:2] == tuple(cex.trace.ticks[first]["inputs"]["position"])
    assert f"tick {first}" in v.reason and "longer in the physics run" in v.reason
    # and the physics run really does not break the property near the counterexample's tick
    assert cex.tick is not None
    near = [k for k in report.physics.violations.get(cex.property_name, [])
            if abs(k - cex.tick) * cex.dt <= default_slack(cex.seconds)]
    assert near == []
    saved = json.loads((tmp_path / "replay" / "report.json").read_text())
    assert saved["verdict"] == "NOT REPRODUCED" and saved["divergence"]["tick"] == first


def test_a_timelock_is_reproduced_by_the_first_tick_raising(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # a spec file outside the working folder is not imported
    spec_file = tmp_path / "loop.py"
    spec_file.write_text(TIMELOCK)
    path = counterexample(spec_file, "spinning", "no timelock", tmp_path / "check")
    report = replay_counterexample(path, out=tmp_path / "replay")
    assert report.verdict.reproduced and report.verdict.tick == 0
    assert "instantaneous" in report.verdict.reason
    t = read_trace(tmp_path / "replay" / "trace.jsonl")  # a complete trace, without ticks
    assert t.ticks == [] and t.end is not None and "instantaneous" in t.end["reason"]


def test_a_counterexample_over_the_specs_own_events_replays_reproduced(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    spec_file = tmp_path / "errand.py"
    spec_file.write_text(OWN_EVENTS)
    path = counterexample(spec_file, "errand", "d", tmp_path / "check")
    report = replay_counterexample(path, out=tmp_path / "replay")
    assert report.verdict.reproduced, report.verdict.reason
    written = json.loads((tmp_path / "replay" / "scenario.json").read_text())
    assert {e["event"] for e in written["events"]} <= {"go", "stop"}
    assert any(e["event"] == "go" for e in written["events"])


def test_an_event_neither_the_robot_nor_the_spec_has_is_refused_with_both_lists(
        wrong_cex: dict[str, Path], tmp_path: Path) -> None:
    def add(header: dict[str, Any]) -> None:
        header["counterexample"]["events"] = {"go": [7]}

    cex = load_counterexample(edited(wrong_cex["never"], tmp_path / "e.cex.jsonl", add))
    with pytest.raises(ReplayError, match="no sensor event a scenario can script") as e:
        stage(cex)
    assert "bumped" in (e.value.hint or "")
    staged = stage(cex, events={"go"})  # a spec that reads sensor_event("go")
    assert [k for k in range(20) if "go" in staged.scenario.inputs_at(k, k * cex.dt)] == [7]


# ---------------------------------------------------------------------------
# Staging readings


def edited(src: Path, dst: Path, change: Any) -> Path:
    """``src`` with its header changed by ``change(header)``, written to ``dst``."""
    lines = src.read_text().splitlines()
    header = json.loads(lines[0])
    change(header)
    dst.write_text("\n".join([json.dumps(header), *lines[1:]]) + "\n")
    return dst


def test_readings_are_placed_at_their_range_and_bearing_or_injected(
        wrong_cex: dict[str, Path], tmp_path: Path) -> None:
    def add(header: dict[str, Any]) -> None:
        header["counterexample"]["readings"] = {
            "50": {"front": 0.7, "targets": [[1.5, 10.0]], "battery": 0.25}}

    cex = load_counterexample(edited(wrong_cex["never"], tmp_path / "r.cex.jsonl", add))
    staged = stage(cex)
    how = {p.sensor: p.how for p in staged.placements}
    assert how == {"front": "obstacle", "targets": "target", "battery": "injected"}
    assert [p.sensor for p in staged.injected] == ["battery"]
    # the one injection is a one-tick override at tick 50
    assert staged.scenario.inputs_at(50, 0.5) == {"battery": 0.25}
    assert staged.scenario.inputs_at(49, 0.49) == {} == staged.scenario.inputs_at(51, 0.51)
    # a robot at the counterexample's pose at tick 50 reads what the counterexample says
    pose = cex.pose(50)
    assert pose is not None
    data = dict(staged.world_data, robot={"x": pose[0], "y": pose[1], "heading": pose[2]})
    inputs = PhysicsPlant(world_from_data(data)).inputs()
    assert math.isclose(inputs["front"], 0.7, abs_tol=1e-6)
    (d, b), = inputs["targets"]  # placed to the micrometre
    assert math.isclose(d, 1.5, abs_tol=1e-5) and math.isclose(b, 10.0, abs_tol=1e-4)
    # and nothing else is within sonar range: the walls are beyond it from the whole path
    assert sorted(inputs["sonars"])[1] == staged.world.robot.sonar_range


def test_a_reading_that_cannot_be_placed_is_injected(wrong_cex: dict[str, Path],
                                                     tmp_path: Path) -> None:
    def add(header: dict[str, Any]) -> None:  # an obstacle 1 cm away would overlap the robot
        header["counterexample"]["readings"] = {"0": {"front": -0.01}, "3": {"front": 9.0}}

    cex = load_counterexample(edited(wrong_cex["never"], tmp_path / "r.cex.jsonl", add))
    staged = stage(cex)
    assert [(p.tick, p.how) for p in staged.placements] == [(0, "injected"), (3, "open floor")]
    assert staged.world.obstacles == ()


def test_events_become_scripted_events_at_their_ticks(wrong_cex: dict[str, Path],
                                                      tmp_path: Path) -> None:
    def add(header: dict[str, Any]) -> None:
        header["counterexample"]["events"] = {"bumped": [7, 40]}

    cex = load_counterexample(edited(wrong_cex["never"], tmp_path / "e.cex.jsonl", add))
    staged = stage(cex)
    ticks = [k for k in range(100) if "bumped" in staged.scenario.inputs_at(k, k * cex.dt)]
    assert ticks == [7, 40]


# ---------------------------------------------------------------------------
# The player


def test_the_player_holds_the_frames_and_the_violation_tick(wrong_cex: dict[str, Path],
                                                            tmp_path: Path) -> None:
    report = replay_counterexample(wrong_cex["deadline"], out=tmp_path)
    html = (tmp_path / "player.html").read_text()
    assert "<script src" not in html and "http://" not in html and "https://" not in html
    data = embedded_data(html)
    n = len(report.physics.trace.ticks)
    assert data["ticks"] == n and data["stride"] == math.ceil(n / MAX_FRAMES) > 1
    frames = data["frames"]
    assert len(frames) <= MAX_FRAMES + len(data["marks"]) + 1
    assert [f["k"] for f in frames] == sorted({f["k"] for f in frames})
    mark = next(m for m in data["marks"] if m["tick"] == report.verdict.tick)
    assert frames[mark["frame"]]["k"] == report.verdict.tick
    pose = report.physics.trace.ticks[report.verdict.tick]["world"]["pose"]
    assert frames[mark["frame"]]["p"] == [round(v, 4) for v in pose]


@given(st.integers(0, 100_000), st.lists(st.integers(-5, 100_005), max_size=5))
def test_frames_are_few_spread_and_keep_the_marked_ticks(n: int, must: list[int]) -> None:
    ticks, stride = _frame_ticks(n, must)
    assert ticks == sorted(set(ticks)) and all(0 <= k < n for k in ticks)
    assert len(ticks) <= MAX_FRAMES + len(must) + 1
    assert {k for k in must if 0 <= k < n} <= set(ticks)
    assert set(range(0, n, stride)) <= set(ticks) and (n == 0 or n - 1 in ticks)
