"""Random worlds, scenarios and seeds for falsification campaigns (runtime/randomize.py):
every schedule meets the assumptions it was drawn under, every world is a valid world
that keeps the robot free, and the same campaign seed and run index give the same draws."""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec.loader import load_path
from frob_spec.properties import (
    Assumption,
    AtMost,
    MinSeparation,
    NotBefore,
    OccursWithin,
    at_most,
    min_separation,
    not_before,
    occurs_within,
)
from frob_spec.source import SourceLoc
from runtime.randomize import (
    AssumptionsUnsatisfiable,
    Jitter,
    environment_events,
    random_scenario,
    random_schedule,
    random_seed,
    random_world,
    rng_for,
    schedule_breaks,
    spec_words,
)
from runtime.scenario import ScenarioError, parse_scenario
from runtime.world import World, load_world, world_from_data

ROOT = Path(__file__).resolve().parents[2]
WORLDS = sorted((ROOT / "worlds").glob("*.toml"))
LOC = SourceLoc("<test>", 1)
DT = 0.01


def _holds(a: Assumption, ticks: list[int], dt: float) -> bool:
    """The assumption read straight from its definition (times are tick * dt)."""
    times = sorted(t * dt for t in ticks)
    eps = 1e-9
    if isinstance(a, AtMost):
        return len(times) <= a.times
    if isinstance(a, NotBefore):
        return all(t >= a.seconds - eps for t in times)
    if isinstance(a, MinSeparation):
        return all(b - t >= a.seconds - eps for t, b in itertools.pairwise(times))
    if isinstance(a, OccursWithin):
        return any(a.lo - eps <= t <= a.hi + eps for t in times)
    raise AssertionError(a)


# seconds on a coarse grid (and off it), so windows and separations interact
_secs = st.one_of(st.integers(0, 40).map(lambda k: k / 4), st.floats(0.0, 10.0))


@st.composite
def assumption_sets(draw: st.DrawFn) -> list[Assumption]:
    out: list[Assumption] = []
    for _ in range(draw(st.integers(0, 5))):
        kind = draw(st.sampled_from(["at_most", "not_before", "min_separation", "occurs_within"]))
        if kind == "at_most":
            out.append(AtMost("stuck", LOC, draw(st.integers(0, 4))))
        elif kind == "not_before":
            out.append(NotBefore("stuck", LOC, draw(_secs)))
        elif kind == "min_separation":
            out.append(MinSeparation("stuck", LOC, max(0.01, draw(_secs))))
        else:
            lo = draw(_secs)
            out.append(OccursWithin("stuck", LOC, lo, lo + draw(_secs)))
    return out


@settings(max_examples=300, deadline=None)
@given(assumption_sets(), st.integers(0, 2**32), st.integers(50, 2000))
def test_every_schedule_meets_every_assumption(assumptions: list[Assumption], seed: int,
                                               horizon: int) -> None:
    rng = rng_for(seed, 0, "scenario")
    try:
        ticks = random_schedule("stuck", assumptions, rng, dt=DT, horizon=horizon)
    except AssumptionsUnsatisfiable:
        # refused only when no schedule exists: then the earliest greedy one fails too,
        # and at the very least the assumptions must constrain the count or the windows
        assert any(isinstance(a, OccursWithin) for a in assumptions)
        return
    assert ticks == sorted(set(ticks)) and all(t >= 1 for t in ticks)  # tick 0 is unseen
    for a in assumptions:
        assert _holds(a, ticks, DT), (a.describe(), ticks)
    assert schedule_breaks("stuck", ticks, assumptions, DT) is None
    window_ticks = [t for t in ticks if any(isinstance(a, OccursWithin)
                                            and a.lo - 1e-9 <= t * DT <= a.hi + 1e-9
                                            for a in assumptions)]
    assert all(t <= horizon for t in ticks if t not in window_ticks)


def test_an_unconstrained_event_occurs_freely_and_sometimes() -> None:
    counts = {len(random_schedule("lbp", [], rng_for(0, i, "scenario"), dt=DT, horizon=1000,
                                  free=3)) for i in range(60)}
    assert counts == {0, 1, 2, 3}


def test_an_occurs_within_window_is_always_hit_and_at_most_zero_means_never() -> None:
    within = [occurs_within("stuck", 2.0, 2.5)]
    never = [at_most("stuck", 0)]
    for i in range(30):
        ticks = random_schedule("stuck", within, rng_for(1, i, "s"), dt=DT, horizon=100)
        assert any(200 <= t <= 250 for t in ticks)
        assert random_schedule("stuck", never, rng_for(1, i, "s"), dt=DT, horizon=5000) == []


def test_assumptions_no_schedule_can_meet_are_refused_with_what_they_say() -> None:
    # two windows 1 s apart, occurrences at least 5 s apart, at most... any number: the
    # windows cannot both be hit
    bad = [occurs_within("stuck", 1.0, 1.0), occurs_within("stuck", 2.0, 2.0),
           min_separation("stuck", 5.0)]
    with pytest.raises(AssumptionsUnsatisfiable, match="occurrences of stuck are at least 5 s"):
        random_schedule("stuck", bad, rng_for(0, 0, "s"), dt=DT, horizon=1000)


def test_schedule_breaks_names_the_broken_assumption() -> None:
    a = [not_before("stuck", 1.0), min_separation("stuck", 0.5)]
    assert schedule_breaks("stuck", [100, 150], a, DT) is None
    assert schedule_breaks("stuck", [99], a, DT) == "stuck does not occur before 1 s"
    assert schedule_breaks("stuck", [100, 149], a, DT) == \
        "occurrences of stuck are at least 0.5 s apart"
    assert schedule_breaks("bumped", [1], a, DT) is None  # not about bumped


# --------------------------------------------------------------------------- worlds


def _free(w: World) -> None:
    """The robot is inside the room, clear of every object (the parser checks walls and
    obstacles), and objects are clear of each other."""
    r = w.robot
    assert w.room.contains(r.x, r.y, r.radius)
    for o in w.objects:
        assert math.hypot(o.x - r.x, o.y - r.y) >= o.radius + r.radius
    for i, a in enumerate(w.objects):
        for b in w.objects[i + 1:]:
            assert math.hypot(a.x - b.x, a.y - b.y) >= a.radius + b.radius


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: p.name)
def test_random_worlds_are_valid_worlds_near_the_original(path: Path) -> None:
    base = load_world(path)
    j = Jitter()
    moved = 0
    for i in range(8):
        w = random_world(base, rng_for(7, i, "world"), j, source="w.json")
        again = world_from_data(w.to_json(), "w.json")  # what a written world file loads to
        assert again == w
        _free(w)
        assert abs(w.robot.x - base.robot.x) <= j.robot_xy + 1e-9
        assert abs(w.robot.y - base.robot.y) <= j.robot_xy + 1e-9
        turn = (w.robot.heading - base.robot.heading + 180.0) % 360.0 - 180.0
        assert abs(turn) <= j.robot_heading + 1e-6
        assert base.robot.sonar_noise <= w.robot.sonar_noise <= base.robot.sonar_noise \
            + j.sonar_noise + 1e-9
        for a, b in zip(base.obstacles + base.objects + base.targets,  # type: ignore[operator]
                        w.obstacles + w.objects + w.targets, strict=True):
            assert a.name == b.name
            assert abs(a.x - b.x) <= j.body_xy + 1e-9 and abs(a.y - b.y) <= j.body_xy + 1e-9
        assert (w.walls, w.doors, w.points, w.room) == (base.walls, base.doors, base.points,
                                                        base.room)
        moved += (w.robot.x, w.robot.y) != (base.robot.x, base.robot.y)
    assert moved > 0


def test_a_world_with_no_room_to_move_falls_back_to_itself() -> None:
    # the object touches the robot: almost every draw overlaps them
    tight: dict[str, Any] = {"version": 1, "room": {"min": [0, 0], "max": [1, 1]},
                             "robot": {"x": 0.5, "y": 0.5},
                             "objects": [{"name": "a", "x": 0.75, "y": 0.5}]}
    base = world_from_data(tight)
    w = random_world(base, rng_for(0, 0, "world"), Jitter(body_xy=0.0, robot_xy=0.05,
                                                          attempts=0))
    assert w == base
    for i in range(20):
        _free(random_world(base, rng_for(0, i, "world")))


def test_the_same_campaign_seed_and_index_give_the_same_draws() -> None:
    base = load_world(ROOT / "worlds" / "rap_approach_track.toml")
    spec = next(s for s in load_path(ROOT / "examples" / "rap_approach_track.py").specs
                if s.name == "approach_track")

    def draws(seed: int, i: int) -> tuple[Any, ...]:
        return (random_world(base, rng_for(seed, i, "world")).to_json(),
                random_scenario(spec, rng_for(seed, i, "scenario"), dt=DT, duration=30),
                random_seed(rng_for(seed, i, "seed")))

    assert draws(3, 5) == draws(3, 5)
    assert draws(3, 5) != draws(3, 6) and draws(3, 5) != draws(4, 5)


def test_the_specs_own_events_are_drawn_too_and_make_valid_scenarios() -> None:
    from frob_spec import at_most, sensor_event, spec, wait

    s = spec(wait(sensor_event("go")).then(lambda _: wait(sensor_event("stop"))), name="s",
             assumptions=[at_most(sensor_event("stop"), 1)])
    assert environment_events(s) == ["go", "stop"]
    seen: set[str] = set()
    for i in range(10):
        data = random_scenario(s, rng_for(0, i, "scenario"), dt=DT, duration=5)
        if data["events"]:  # not a scenario of the robot alone
            with pytest.raises(ScenarioError, match="unknown sensor event"):
                parse_scenario(data, dt=DT)
        scen = parse_scenario(data, dt=DT, events=environment_events(s))
        assert sum(e.event == "stop" for e in scen.events) <= 1
        seen |= {e.event for e in scen.events}
    assert seen == {"go", "stop"}


def test_random_scenarios_are_valid_scenarios_of_the_events_the_task_reads() -> None:
    spec = next(s for s in load_path(ROOT / "examples" / "rap_approach_track.py").specs
                if s.name == "approach_track")
    events = environment_events(spec)
    assert events == ["camera_problem", "lost_target", "stuck"]
    seen: set[str] = set()
    for i in range(20):
        data = random_scenario(spec, rng_for(0, i, "scenario"), dt=DT, duration=20)
        s = parse_scenario(data, dt=DT)
        for e in s.events:
            assert e.event in events and 0 < e.time <= 20
        stuck = [round(e.time / DT) for e in s.events if e.event == "stuck"]
        assert schedule_breaks("stuck", stuck, spec.assumptions, DT) is None
        seen |= {e.event for e in s.events}
    assert seen == set(events)


def test_key_presses_are_often_the_keys_the_spec_itself_names() -> None:
    # patrol2's supervisor interrupts on "i" and resumes on "r": a draw from the alphabet
    # alone would almost never take those branches
    spec = next(s for s in load_path(ROOT / "examples" / "colbert_patrol2.py").specs
                if s.name == "patrol2_supervised")
    words = spec_words(spec)
    assert {"i", "r"} <= set(words)
    assert not any("\n" in w for w in words)  # no docstrings
    keys = [e["value"] for i in range(40)
            for e in random_scenario(spec, rng_for(0, i, "scenario"), dt=DT,
                                     duration=60)["events"] if e["event"] == "key"]
    assert keys.count("i") + keys.count("r") >= len(keys) / 10
