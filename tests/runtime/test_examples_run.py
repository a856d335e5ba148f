"""Every example of the paper runs in its world and reaches its outcome (issue 4, section 8).

Each test runs one example on the physics plant (seed 0) and checks what it was for from
the trace: where the robot and the objects were (``trace.ticks[k]["world"]``, the plant's
true state at the start of tick ``k``), which tasks were active (``steps[k].active``) and
what the robot commanded and sensed. The snapshot of tick ``k`` is taken before that
tick's step, so it shows the effect of the commands of tick ``k - 1``.
"""

from __future__ import annotations

import functools
import importlib
import math
import sys
from collections.abc import Iterator, Sequence
from itertools import pairwise
from pathlib import Path
from typing import Any

import pymunk
import pytest

from frob_spec.evaluator import Step
from frob_spec.primitives import HEADING_TOL
from frob_spec.properties import Spec
from runtime import RunResult, load_world, parse_scenario, run
from runtime.body import STATIC_CATEGORY
from runtime.plant import PhysicsPlant

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
WORLDS = ROOT / "worlds"
SCENARIOS = ROOT / "scenarios"


if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))  # the examples import their sibling helpers (_drive)


def example_module(file: str) -> Any:
    """The example's module: its constants, and the specs it declares."""
    return importlib.import_module(Path(file).stem)


def example(file: str, name: str) -> Spec:
    module = example_module(file)
    return next(v for v in vars(module).values() if isinstance(v, Spec) and v.name == name)


@functools.cache
def outcome(file: str, name: str, world: str, scenario: str | None = None,
            duration: float = 60.0) -> RunResult:
    """One run, shared by the tests that look at it."""
    scen = None if scenario is None else SCENARIOS / scenario
    return run(example(file, name), load_world(WORLDS / world), scen, duration=duration,
               seed=0)


def steps_of(r: RunResult) -> tuple[Step, ...]:
    assert r.steps is not None
    return r.steps


def worlds_of(r: RunResult) -> list[dict[str, Any]]:
    assert r.trace is not None
    return [t["world"] for t in r.trace.ticks]


def segments(steps: Sequence[Step], marker: str) -> Iterator[tuple[int, int, str]]:
    """(first tick, last tick, task) of each run of ticks with an active task whose path
    contains ``marker`` (a new run begins when that task's path changes)."""
    start, current = 0, None
    for s in steps:
        paths = [a.path for a in s.active if marker in a.path]
        now = paths[0] if paths else None
        if now != current:
            if current is not None:
                yield start, s.tick - 1, current.rsplit("/", 1)[-1]
            start, current = s.tick, now
    if current is not None:
        yield start, steps[-1].tick, current.rsplit("/", 1)[-1]


def segment_distance(p: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    """Distance of point ``p`` from the segment ``a``-``b``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    u = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx
                                                    + (p[1] - a[1]) * dy) / length2))
    return math.hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy)


# ---------------------------------------------------------------------------
# Colbert's approach

APPROACH_TOL = 0.03  # m: the rim-to-surface gap may differ this much from the standoff


def test_approach_stops_at_the_standoff_from_the_can() -> None:
    """The gap is measured rim to surface (robot rim to the can's surface, from the true
    poses), as the sonar's ``front`` range is."""
    m = example_module("colbert_patrol.py")
    r = outcome("colbert_patrol.py", "approach", "colbert_patrol.toml")
    assert r.ending == "done"
    steps, worlds = steps_of(r), worlds_of(r)
    # the result is the front range at the tick the patrol ended: the first under 2 m
    seen = next(s for s in steps if s.inputs["front"] < m.DETECT_RANGE)
    assert r.result == seen.inputs["front"]
    end = worlds[-1]
    x, y, _ = end["pose"]
    cx, cy = end["objects"]["can"]
    can = next(o for o in load_world(WORLDS / "colbert_patrol.toml").objects if o.name == "can")
    robot_radius = load_world(WORLDS / "colbert_patrol.toml").robot.radius
    gap = math.hypot(cx - x, cy - y) - robot_radius - can.radius
    assert 0.0 < gap <= m.STANDOFF + APPROACH_TOL
    assert abs(gap - m.STANDOFF) <= APPROACH_TOL
    # it stopped short of the can: the can was never pushed
    assert all(w["objects"]["can"] == [can.x, can.y] for w in worlds)
    assert max(w["penetration"] for w in worlds) == 0.0


# ---------------------------------------------------------------------------
# Colbert's interruptible patrol

PATROL_WORLD = "colbert_patrol2.toml"
PATROLS = 3  # patrol2_supervised is supervised_patrol2(3)
PATROL_LEG = 1.0  # m: each move of a patrol


def _key_tick(steps: Sequence[Step], key: str) -> int:
    return next(s.tick for s in steps if s.events.get("key") == key)


@pytest.mark.parametrize("keys", [
    "patrol2_interrupt.toml",  # during the first patrol's last move (6 s), resumed at 10 s
    (15.5, 18.0),  # during the second patrol's turn back: the turn is dropped
    (23.0, 24.0),  # during the third patrol's first move
])
def test_patrol2_makes_the_remaining_patrols_after_the_resume(keys: Any) -> None:
    m = example_module("colbert_patrol2.py")
    if isinstance(keys, str):
        r = outcome("colbert_patrol2.py", "patrol2_supervised", PATROL_WORLD, keys, 80.0)
    else:
        scen = parse_scenario({"version": 1, "events": [
            {"time": keys[0], "event": "key", "value": m.INTERRUPT_KEY},
            {"time": keys[1], "event": "key", "value": m.RESUME_KEY}]})
        r = run(example("colbert_patrol2.py", "patrol2_supervised"),
                load_world(WORLDS / PATROL_WORLD), scen, duration=80.0, seed=0)
    assert (r.ending, r.result) == ("done", "succeeded")
    steps, worlds = steps_of(r), worlds_of(r)
    stop, go = _key_tick(steps, m.INTERRUPT_KEY), _key_tick(steps, m.RESUME_KEY)
    legs = list(segments(steps, "patrol2_body"))
    # a patrol starts with its turn_to(180); n counts it down as it starts, so the one
    # under way when interrupted is made again in full after the resume
    started_before = sum(1 for a, _, t in legs if t == "turn_to(180)" and a < stop)
    remaining = PATROLS - started_before + 1
    after = [t for a, _, t in legs if a >= go]
    one_patrol = ["turn_to(180)", "move(1)", "turn_to(0)", "move(1)"]
    assert after == one_patrol * remaining
    # suspended: the handler finishes the forward move under way, then nothing drives
    # until the resume
    handler = [t for t in steps if any("finish_forward_motion" in a.path for a in t.active)]
    assert all(stop <= t.tick < go for t in handler)
    quiet_from = handler[-1].tick + 1 if handler else stop
    assert quiet_from < go
    assert all(not steps[k].outputs for k in range(quiet_from, go))
    # in the world: the body restarts where the robot stands (Colbert's "goto start"), so
    # each patrol after the resume goes 1 m towards -x from there and comes back; sideways,
    # each metre's move may drift by turn_to's heading tolerance
    x0, y0, _ = worlds[go]["pose"]
    far = [w["pose"][0] < x0 - PATROL_LEG + 0.05 for w in worlds[go:]]
    assert sum(1 for a, b in pairwise([False, *far]) if b and not a) == remaining
    x, y, _ = worlds[-1]["pose"]
    assert abs(x - x0) < 0.05
    moves = sum(1 for a, _, t in legs if a >= go and t.startswith("move("))
    assert abs(y - y0) <= moves * PATROL_LEG * math.sin(math.radians(HEADING_TOL))


# ---------------------------------------------------------------------------
# Subsumption


def _clearance(world_file: Path, poses: Sequence[Sequence[float]]) -> float:
    """The least gap between the robot's rim and any wall or obstacle over ``poses``
    (negative: overlapping), by point queries against the world's static shapes."""
    plant = PhysicsPlant(load_world(world_file))
    statics = pymunk.ShapeFilter(mask=STATIC_CATEGORY)
    radius = plant.params.radius
    least = math.inf
    for x, y, *_ in poses:
        hit = plant.space.point_query_nearest((x, y), 10.0, statics)
        assert hit is not None
        least = min(least, hit.distance - radius)
    return least


def test_subsumption_visits_both_pickup_points_and_goes_home_touching_nothing() -> None:
    m = example_module("subsumption.py")
    r = outcome("subsumption.py", "subsumption", "subsumption.toml", duration=120.0)
    assert (r.ending, r.result) == ("done", "home")
    steps, worlds = steps_of(r), worlds_of(r)
    poses = [w["pose"] for w in worlds]

    def first_visit(p: Sequence[float], after: int = 0) -> int:
        return next(k for k in range(after, len(poses))
                    if math.hypot(poses[k][0] - p[0], poses[k][1] - p[1]) < m.VISITED)

    # in order, as pickup [p1, p2] recurses, then home at the end
    k1 = first_visit(m.GOALS[0])
    k2 = first_visit(m.GOALS[1], k1)
    x, y, _ = poses[-1]
    assert k1 < k2 < len(poses) - 1
    assert math.hypot(x - m.HOME[0], y - m.HOME[1]) < m.VISITED
    # touching: no overlap with any static body (the plant's penetration probe), no bumper
    # contact, and a positive rim clearance measured independently of the plant
    assert max(w["penetration"] for w in worlds) == 0.0
    assert not any("bumped" in s.inputs for s in steps)
    assert _clearance(WORLDS / "subsumption.toml", poses) > 0.0


# ---------------------------------------------------------------------------
# The goalkeeper

KEEPER_SETTLE = 1.0  # s: from the start position to the ball-goal line
KEEPER_TOL = 0.1  # m: the keeper's centre from the ball-goal segment after that


def test_goalkeeper_stays_between_the_scripted_ball_and_the_goal() -> None:
    m = example_module("goalkeeper.py")
    world = load_world(WORLDS / "goalkeeper.toml")
    assert world.ball is not None
    end = world.ball.path[-1][0] + 2.0  # the ball's scripted path, and a rest after it
    r = outcome("goalkeeper.py", "goalkeeper", "goalkeeper.toml", duration=end)
    assert r.ending == "duration"
    assert r.trace is not None
    ticks = r.trace.ticks
    settled = [t for t in ticks if t["time"] >= KEEPER_SETTLE]
    assert settled
    off = [segment_distance(t["world"]["pose"], t["world"]["ball"], m.GOAL_CENTER)
           for t in settled]
    assert max(off) <= KEEPER_TOL
    # and it stays in its goal area while doing so
    assert all(math.dist(t["world"]["pose"][:2], m.GOAL_CENTER) <= m.MAX_GOAL for t in ticks)
    # the ball did move: the keeper followed it, not a ball at rest
    balls = {tuple(t["world"]["ball"]) for t in settled}
    assert len(balls) > 100


# ---------------------------------------------------------------------------
# TDL's deliverMail

ROOM = 5301


def test_deliver_mail_centres_on_the_door_and_announces_until_picked_up() -> None:
    m = example_module("tdl_deliver_mail.py")
    world = load_world(WORLDS / "tdl_deliver_mail.toml")
    r = outcome("tdl_deliver_mail.py", "deliver_mail", "tdl_deliver_mail.toml",
                "tdl_recipient.toml", duration=120.0)
    assert r.ending == "done"
    steps, worlds = steps_of(r), worlds_of(r)
    door = next(d for d in world.doors if d.name == str(ROOM))
    cx, cy = door.centre

    def lateral(k: int) -> float:
        x, y, h = worlds[k]["pose"]
        a = math.radians(h)
        return -(cx - x) * math.sin(a) + (cy - y) * math.cos(a)

    # reaches the room: navigation ends within goto_point's 5 cm of its coordinates,
    # with the door in view
    nav = [s.tick for s in steps if any("navigate_to_locn" in a.path for a in s.active)]
    arrived = nav[-1] + 1
    x, y, _ = worlds[arrived]["pose"]
    assert math.dist((x, y), m.ROOMS[ROOM]) < 0.05
    assert steps[arrived].inputs["door"] is not None
    # centres on it: the last look at the door sees it within DOOR_TOL, in the camera's
    # reading and in the true pose alike; the result is the number of side steps
    looks = [s.tick for s in steps if any(a.task == "look_for_door" for a in s.active)]
    last_look = looks[-1]
    assert abs(steps[last_look].inputs["door"]) <= m.DOOR_TOL
    assert abs(lateral(last_look)) <= m.DOOR_TOL
    side_steps = [seg for seg in segments(steps, "side_step") if seg[2].startswith("move(")]
    assert r.result == len(side_steps) >= 1
    # then announces every REPEAT seconds until the key press, and ends on it
    key = next(s.tick for s in steps if "key" in s.events)
    said = [s.tick for s in steps if s.outputs.get("speaker") == m.ANNOUNCEMENT]
    assert said and last_look < said[0] and said[-1] < key == steps[-1].tick
    dt = steps[1].time - steps[0].time
    assert all(abs((b - a) * dt - m.REPEAT) <= dt for a, b in pairwise(said))
    assert (key - said[-1]) * dt <= m.REPEAT + dt
    assert any(a.task == "monitor_pick_up" for a in steps[key - 1].active)


def test_a_mail_round_ends_with_its_results_by_room_in_the_trace(tmp_path: Path) -> None:
    # a fuzz campaign's schedule (keys pressed at 13 s and 14 s, after the first delivery's
    # announcements began, and at 37.7 s): both rooms are delivered to, and the result, a
    # dict keyed by room number, goes into the trace (int keys written as JSON writes them)
    from frob_spec.trace import read_trace

    keys = [(12.99, "0"), (14.32, "6"), (37.7, "2")]
    scen = parse_scenario({"version": 1, "events": [{"time": t, "event": "key", "value": v}
                                                    for t, v in keys]})
    path = tmp_path / "round.jsonl"
    r = run(example("tdl_deliver_mail.py", "mail_round"),
            load_world(WORLDS / "tdl_deliver_mail.toml"), scen, duration=60.0, trace=path)
    assert r.ending == "done"
    assert isinstance(r.result, dict) and set(r.result) == {5301, 5302}
    assert read_trace(path).end["result"] == {str(k): v for k, v in r.result.items()}


# ---------------------------------------------------------------------------
# RAP's move-object

CONTAINER_TOL = 0.1  # m: the object's centre from the container point counts as in it


def _move_object() -> RunResult:
    return outcome("rap_move_object.py", "move_object", "rap_move_object.toml", duration=30.0)


def test_move_object_monitors_the_hand_exactly_while_holding() -> None:
    """``world.held`` at tick ``k + 1`` is the effect of the gripper command of tick ``k``;
    the monitor is spawned in the tick of the grasp and terminated in the tick of the
    release, so it is active at ``k`` exactly when the gripper holds at ``k + 1``."""
    m = example_module("rap_move_object.py")
    r = _move_object()
    assert (r.ending, r.result) == ("done", "dropped, monitor terminated")
    assert r.violations == {}  # the gripper acted only while the base stood
    steps, worlds = steps_of(r), worlds_of(r)
    monitor = [any(a.branch == f"spawn:{m.MONITOR}" for a in s.active) for s in steps]
    held = [w["held"] == "parcel" for w in worlds]
    assert any(monitor)
    assert monitor[:-1] == held[1:]
    assert [s.inputs["holding"] for s in steps] == held


def test_move_object_drops_the_object_in_the_container() -> None:
    m = example_module("rap_move_object.py")
    r = _move_object()
    worlds = worlds_of(r)
    end = worlds[-1]
    assert end["held"] is None
    px, py = end["objects"]["parcel"]
    start = next(o for o in load_world(WORLDS / "rap_move_object.toml").objects
                 if o.name == "parcel")
    assert math.dist((px, py), (start.x, start.y)) > 1.0  # it was carried
    # the example stops short by the carry distance, so the object held ahead of the robot
    # is put down in the container
    assert math.dist((px, py), m.CONTAINER) <= CONTAINER_TOL


# ---------------------------------------------------------------------------
# SIGNAL's click detector


def _reference_clicks(presses: Sequence[int], ticks: int, delta: int) -> list[tuple[int, str]]:
    """The detector's outputs by its own reference step function (signal_click.next_state)."""
    m = example_module("signal_click.py")
    state, out = m.IDLE, []
    for k in range(ticks):
        state = m.next_state(state, k in presses, delta)
        if state[2] is not None:
            out.append((k, state[2]))
    return out


def test_signal_click_tells_a_double_click_from_a_single_one() -> None:
    m = example_module("signal_click.py")
    loop = outcome("signal_click.py", "double_click", "signal_click.toml",
                   "signal_double_click.toml", duration=3.0)
    beeper = outcome("signal_click.py", "click_beeper", "signal_click.toml",
                     "signal_double_click.toml", duration=3.0)
    presses = [s.tick for s in steps_of(loop) if "lbp" in s.events]
    expected = _reference_clicks(presses, loop.ticks, m.DELTA)
    assert [k for _, k in expected] == [m.DOUBLE, m.SINGLE]
    sent = [(s.tick, msg[1]) for s in steps_of(loop) for msg in s.events.get("sent", [])
            if msg[0] == m.TOPIC]
    assert sent == expected
    tone = {m.DOUBLE: 880.0, m.SINGLE: 440.0}
    beeps = [(s.tick, s.outputs["buzzer"][0]) for s in steps_of(beeper) if "buzzer" in s.outputs]
    assert beeps == [(k, tone[c]) for k, c in expected]


# ---------------------------------------------------------------------------
# PRS: the goal's procedures in physics


def test_prs_docks_around_the_crate_and_maintain_freezes_it_on_a_low_battery() -> None:
    m = example_module("prs_goals.py")
    r = outcome("prs_goals.py", "docking", "prs_goals.toml")
    assert (r.ending, r.result, r.conflicts) == ("done", "around", 0)
    x, y, _ = worlds_of(r)[-1]["pose"]
    assert math.dist((x, y), (1.0 + m.DOCK_DISTANCE, 2.0)) < 0.15
    low = outcome("prs_goals.py", "docking", "prs_goals.toml", "prs_low_battery.toml")
    assert (low.ending, low.result) == ("done", "around")
    frozen = [s for s in steps_of(low) if 310 <= s.tick < 600]
    assert all(not {"heading", "speed", "wheels"} & s.outputs.keys() for s in frozen)
    assert any("buzzer" in s.outputs for s in frozen)
    said = [s.outputs["speaker"] for s in steps_of(low) if "speaker" in s.outputs]
    assert said == ["docking"]  # the key s is answered; the key x's answer fails, dropped
    assert 2.9 <= low.duration - r.duration <= 3.1


# ---------------------------------------------------------------------------
# Charon: the rover's modes in physics


def test_charon_rover_follows_four_walls_and_recovers_from_a_bump_where_it_was() -> None:
    m = example_module("charon_modes.py")
    r = outcome("charon_modes.py", "round_the_room", "charon_modes.toml")
    assert (r.ending, r.result, r.conflicts) == ("done", m.CORNERS, 0)
    legs = ["approach"] + ["corner", "follow"] * m.CORNERS
    assert m.submodes_ran(steps_of(r)) == legs
    # every driving submode left by its guard: the front range under NEAR at its end
    ends = [s for prev, s in zip(steps_of(r), steps_of(r)[1:], strict=False)
            if any("/follow:" in a.path or "/approach:" in a.path for a in prev.active)
            and not any("/follow:" in a.path or "/approach:" in a.path for a in s.active)]
    assert len(ends) == 1 + m.CORNERS and all(s.inputs["front"] < m.NEAR for s in ends)
    said = {s.outputs["speaker"] for s in steps_of(r) if "speaker" in s.outputs}
    assert said == {"following a wall"}
    bumped = outcome("charon_modes.py", "round_the_room", "charon_modes.toml",
                     "charon_bump.toml")
    assert (bumped.ending, bumped.result) == ("done", m.CORNERS)
    # the bump in the first follow: recover, then the same submode again (its history)
    assert m.submodes_ran(steps_of(bumped)) == [*legs[:3], "recover", "follow", *legs[3:]]


# ---------------------------------------------------------------------------
# The deliberately wrong examples show their faults in physics


def test_wrong_conflict_stops_on_the_conflict_and_the_arbitrated_one_runs() -> None:
    r = outcome("wrong_conflict.py", "goto_with_nudge", "wrong_conflict.toml")
    assert r.ending == "conflict" and r.first_conflict is not None
    _, c = r.first_conflict
    assert "wheels" in c.effector
    assert any(w.startswith("goto_point") for w in c.writers)
    assert any(w.startswith("set_wheel_speeds") for w in c.writers)
    ok = outcome("wrong_conflict.py", "arbitrated", "wrong_conflict.toml")
    assert ok.ending == "done" and ok.conflicts == 0


def test_wrong_never_talks_while_the_base_drives() -> None:
    r = outcome("wrong_never.py", "announce_early", "wrong_never.toml")
    assert r.ending == "done"
    k = r.violations["never talks while driving"]
    steps, worlds = steps_of(r), worlds_of(r)
    assert "speaker" in steps[k].outputs
    assert {"heading", "speed"} & steps[k].outputs.keys()
    assert worlds[k]["v"] > 0.05  # physically moving when it speaks
    ok = outcome("wrong_never.py", "announce_after", "wrong_never.toml")
    assert ok.ending == "done" and ok.violations == {}


def test_wrong_deadlock_courier_still_waits_at_the_duration_limit() -> None:
    limit = 30.0
    r = outcome("wrong_deadlock.py", "courier_waits_forever", "wrong_deadlock.toml",
                duration=limit)
    assert r.ending == "duration" and r.status == "running"
    steps, worlds = steps_of(r), worlds_of(r)
    assert [a.task for a in steps[-1].active] == ["receive(loaded)"]
    sent = [msg for s in steps for msg in s.events.get("sent", [])]
    assert sent and all("loaded" not in str(msg) for msg in sent)
    x, y, _ = worlds[-1]["pose"]
    assert math.dist((x, y), (1.0, 0.0)) < 0.05  # it reached the pick-up point and stays
    ok = outcome("wrong_deadlock.py", "courier", "wrong_deadlock.toml", duration=limit)
    assert ok.ending == "done"


def test_wrong_deadline_patrol_takes_longer_than_20_seconds() -> None:
    r = outcome("wrong_deadline.py", "patrol_20s", "wrong_deadline.toml")
    assert r.ending == "done"
    assert r.duration > 20.0
    ok = outcome("wrong_deadline.py", "patrol_40s", "wrong_deadline.toml")
    assert ok.ending == "done" and ok.duration <= 40.0
