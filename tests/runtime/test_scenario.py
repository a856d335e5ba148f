"""Tests of scenario files: scheduling at ticks, and every way a file can be bad."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import given
from hypothesis import strategies as st

from frob_spec import after, sensor_event, wait
from frob_spec.capabilities import event_input_names
from frob_spec.errors import FrobError
from runtime.scenario import (
    ScenarioError,
    load_scenario,
    load_schema,
    parse_scenario,
    round_to_tick,
    scriptable_events,
)

GOOD_TOML = """\
version = 1
description = "a double click, a blocked view, a closing door"

[[events]]
time = 0.5
event = "lbp"

[[events]]
time = 0.55
event = "lbp"
value = 2

[[events]]
time = 0.5
event = "messages"
value = ["hello", ["deliver", "room 3"]]

[[overrides]]
sensor = "front"
value = 0.3
from = 2.0
until = 3.0

[[overrides]]
sensor = "position"
value = [1.0, 2.0]
from = 4.0

[[actions]]
time = 1.0
action = "close_door"
name = "lab"

[[actions]]
time = 1.0
action = "place"
name = "cup"
x = 1
y = 2.5
"""


@dataclass
class _Named:
    name: str


class _World:
    doors = (_Named("office"), _Named("lab"))
    objects = (_Named("cup"),)
    targets = (_Named("flag"),)


def write(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_a_toml_file_schedules_events_overrides_and_actions(tmp_path: Path) -> None:
    s = load_scenario(write(tmp_path, GOOD_TOML), dt=0.01, world=_World())
    assert s.description.startswith("a double click")
    assert s.inputs_at(50, 0.5) == {"lbp": True, "messages": ("hello", ("deliver", "room 3"))}
    assert s.inputs_at(55, 0.55) == {"lbp": 2}
    assert s.inputs_at(49, 0.49) == {}
    assert s.inputs_at(199, 1.99) == {}
    assert s.inputs_at(200, 2.0) == {"front": 0.3}
    assert s.inputs_at(299, 2.99) == {"front": 0.3}
    assert s.inputs_at(300, 3.0) == {}
    # lists become tuples, and an override without until lasts to the end
    assert s.inputs_at(10**6, 10**4) == {"position": (1.0, 2.0)}
    assert [a.describe() for a in s.actions_at(100, 1.0)] == [
        "close_door(name='lab')", "place(name='cup', x=1.0, y=2.5)"]
    assert s.actions_at(100, 1.0)[1].kwargs == {"name": "cup", "x": 1.0, "y": 2.5}
    assert s.actions_at(101, 1.01) == ()


def test_the_same_file_as_json_means_the_same(tmp_path: Path) -> None:
    import tomllib

    data = tomllib.loads(GOOD_TOML)
    a = load_scenario(write(tmp_path, GOOD_TOML))
    b = load_scenario(write(tmp_path, json.dumps(data), "s.json"))
    for k in (0, 50, 55, 100, 200, 250, 300, 400):
        assert a.inputs_at(k, k * 0.01) == b.inputs_at(k, k * 0.01)
        assert a.actions_at(k, k * 0.01) == b.actions_at(k, k * 0.01)


def test_messages_at_one_tick_are_concatenated_in_file_order() -> None:
    s = parse_scenario({"version": 1, "events": [
        {"time": 1.0, "event": "messages", "value": ["a"]},
        {"time": 1.001, "event": "messages", "value": [["b", 2]]}]}, dt=0.01)
    assert s.inputs_at(100, 1.0) == {"messages": ("a", ("b", 2))}


def test_rescheduling_at_another_dt_moves_the_ticks() -> None:
    s = parse_scenario({"version": 1, "events": [{"time": 0.5, "event": "rbp"}]}, dt=0.01)
    coarse = s.with_dt(0.1)
    assert coarse.inputs_at(5, 0.5) == {"rbp": True}
    assert coarse.inputs_at(50, 5.0) == {}
    assert s.with_dt(0.01) is s


@given(st.floats(min_value=0, max_value=1e4, allow_nan=False),
       st.sampled_from([0.001, 0.01, 0.02, 0.05, 0.1]))
def test_an_event_occurs_at_exactly_one_tick_the_nearest(t: float, dt: float) -> None:
    s = parse_scenario({"version": 1, "events": [{"time": t, "event": "stuck"}]}, dt=dt)
    k = round_to_tick(t, dt)
    assert abs(k * dt - t) <= dt / 2 + 1e-9 * max(1.0, t)
    for j in (k - 1, k, k + 1):
        assert (s.inputs_at(j, j * dt) == {"stuck": True}) == (j == k)
    assert s.last_tick == k


@given(st.floats(min_value=0, max_value=100, allow_nan=False),
       st.floats(min_value=0.01, max_value=100, allow_nan=False))
def test_an_override_holds_over_its_half_open_interval(start: float, length: float) -> None:
    dt = 0.01
    s = parse_scenario({"version": 1, "overrides": [
        {"sensor": "battery", "value": 0.1, "from": start, "until": start + length}]}, dt=dt)
    lo, hi = round_to_tick(start, dt), round_to_tick(start + length, dt)
    for k in {lo - 1, lo, hi - 1, hi}:
        assert ("battery" in s.inputs_at(k, k * dt)) == (lo <= k < hi)


def test_the_schema_is_valid_and_accepts_the_example(tmp_path: Path) -> None:
    import tomllib

    schema = load_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(tomllib.loads(GOOD_TOML), schema)


# ---------------------------------------------------------------------------
# Bad input: each names the file and the entry


BAD: list[tuple[str, dict[str, Any], str]] = [
    ("unknown top-level key", {"version": 1, "event": []}, "unknown key 'event'"),
    ("missing version", {"events": []}, "version None"),
    ("unknown entry key", {"version": 1, "events": [{"time": 1, "event": "lbp", "at": 2}]},
     "events[0]: unknown key 'at'"),
    ("unknown event", {"version": 1, "events": [{"time": 1, "event": "camera_problm"}]},
     "events[0]: unknown sensor event 'camera_problm'"),
    ("a behaviour as an event", {"version": 1, "events": [{"time": 1, "event": "front"}]},
     "events[0]: unknown sensor event 'front'"),
    ("an event as an override", {"version": 1, "overrides": [
        {"sensor": "stuck", "value": True, "from": 1}]},
     "overrides[0]: unknown sensor behaviour 'stuck'"),
    ("negative time", {"version": 1, "events": [{"time": -0.5, "event": "lbp"}]},
     "events[0]"),
    ("NaN time", {"version": 1, "actions": [{"time": math.nan, "action": "stick", "on": True}]},
     "actions[0]: time must be a finite number"),
    ("infinite value", {"version": 1, "overrides": [
        {"sensor": "front", "value": math.inf, "from": 0}]}, "overrides[0]: the value inf"),
    ("empty interval", {"version": 1, "overrides": [
        {"sensor": "front", "value": 1.0, "from": 2, "until": 2}]}, "overrides[0]: the interval"),
    ("overlapping overrides", {"version": 1, "overrides": [
        {"sensor": "front", "value": 1.0, "from": 2, "until": 3},
        {"sensor": "front", "value": 2.0, "from": 2.5}]}, "overrides[1]: overrides 'front'"),
    ("unknown action", {"version": 1, "actions": [{"time": 1, "action": "fly"}]},
     "actions[0]"),
    ("missing argument", {"version": 1, "actions": [
        {"time": 1, "action": "place", "name": "cup", "x": 1}]}, "actions[0]"),
    ("argument of another action", {"version": 1, "actions": [
        {"time": 1, "action": "open_door", "name": "lab", "on": True}]},
     "actions[0]: unknown key 'on' for open_door"),
    ("twice at one tick", {"version": 1, "events": [
        {"time": 1.0, "event": "lbp"}, {"time": 1.004, "event": "lbp"}]},
     "events[1]: a second 'lbp' at tick 100"),
    ("bad message", {"version": 1, "events": [
        {"time": 1, "event": "messages", "value": [[1, 2, 3]]}]}, "events[0]: a message is"),
]


@pytest.mark.parametrize(("data", "expected"), [(d, e) for _, d, e in BAD],
                         ids=[n for n, _, _ in BAD])
def test_bad_entries_are_refused_naming_file_and_entry(tmp_path: Path, data: dict[str, Any],
                                                       expected: str) -> None:
    path = tmp_path / "bad.json"
    # json.dumps writes NaN and Infinity, which Python's json reads back
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    text = str(info.value)
    assert str(path) in text
    assert expected in text
    assert isinstance(info.value, FrobError) and isinstance(info.value, ValueError)


def test_a_toml_error_points_at_the_entry_line(tmp_path: Path) -> None:
    text = 'version = 1\n\n[[events]]\ntime = 1\nevent = "lbp"\n\n[[events]]\ntime = 2\n' \
           'event = "nope"\n'
    p = write(tmp_path, text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    assert info.value.loc is not None and info.value.loc.line == 7


def test_unknown_world_names_are_refused(tmp_path: Path) -> None:
    p = write(tmp_path, 'version = 1\n[[actions]]\ntime = 1\naction = "open_door"\n'
                        'name = "garage"\n')
    load_scenario(p)  # fine without a world to check against
    with pytest.raises(ScenarioError, match=r"door 'garage'.*\n.*lab, office"):
        load_scenario(p, world=_World())
    moved = parse_scenario({"version": 1, "actions": [
        {"time": 1, "action": "place", "name": "flag", "x": 0, "y": 0},
        {"time": 2, "action": "remove", "name": "cup"}]})
    moved.check_world(_World())  # objects and targets may be moved and removed
    with pytest.raises(ScenarioError, match=r"object 'lab'.*\n.*cup, flag"):
        parse_scenario({"version": 1, "actions": [
            {"time": 1, "action": "remove", "name": "lab"}]}).check_world(_World())


def test_files_that_cannot_be_read_or_parsed(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "missing.toml")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_scenario(write(tmp_path, "version = = 1"))
    with pytest.raises(ScenarioError, match="duplicate key"):
        load_scenario(write(tmp_path, '{"version": 1, "version": 1}', "d.json"))
    with pytest.raises(ScenarioError, match=r"\.toml or \.json"):
        load_scenario(write(tmp_path, "version = 1", "s.yaml"))


def test_every_capability_event_can_be_scripted() -> None:
    names = sorted(event_input_names() - {"messages"})
    s = parse_scenario({"version": 1, "events": [
        {"time": 0.01 * (i + 1), "event": n} for i, n in enumerate(names)]}, dt=0.01)
    assert [next(iter(s.inputs_at(i + 1, 0))) for i in range(len(names))] == names


def test_the_specs_own_events_can_be_scripted_for_it_and_only_for_it() -> None:
    task = wait(sensor_event("go")).then(lambda _: wait(sensor_event("front")).till(after(1)))
    names = scriptable_events(task)
    assert "go" in names and "bumped" in names
    assert "front" not in names  # a sensor behaviour, held by an override, not an event
    data = {"version": 1, "events": [{"time": 0.02, "event": "go", "value": 3}]}
    with pytest.raises(ScenarioError, match="unknown sensor event 'go'") as e:
        parse_scenario(data, dt=0.01)
    assert "reads as sensor_event(name): none" in (e.value.hint or "")
    s = parse_scenario(data, dt=0.01, events=names)
    assert [s.inputs_at(k, 0) for k in range(4)] == [{}, {}, {"go": 3}, {}]
    with pytest.raises(ScenarioError) as e:
        parse_scenario({"version": 1, "events": [{"time": 0.02, "event": "og"}]}, dt=0.01,
                       events=names)
    assert "sensor_event(name): go" in (e.value.hint or "")


# ---------------------------------------------------------------------------
# The scenarios shipped in scenarios/: each with its example, world and outcome

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = {
    "signal_double_click.toml": ("signal_click.py", "double_click", "signal_click.toml", None),
    "patrol2_interrupt.toml": ("colbert_patrol2.py", "patrol2_supervised",
                               "colbert_patrol2.toml", "succeeded"),
    "rap_camera_failure.toml": ("rap_approach_track.py", "approach_track",
                                "rap_approach_track.toml", "gave up"),
    "rap_lost_target.toml": ("rap_approach_track.py", "approach_track",
                             "rap_approach_track.toml", "searched"),
    "approach_stuck.toml": ("colbert_patrol.py", "approach", "colbert_patrol.toml", "stuck"),
    "tdl_recipient.toml": ("tdl_deliver_mail.py", "deliver_mail", "tdl_deliver_mail.toml", 2),
    "prs_low_battery.toml": ("prs_goals.py", "docking", "prs_goals.toml", "around"),
    "charon_bump.toml": ("charon_modes.py", "round_the_room", "charon_modes.toml", 4),
}


def test_every_shipped_scenario_is_listed_here() -> None:
    assert sorted(p.name for p in (ROOT / "scenarios").glob("*")) == sorted(SHIPPED)


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_the_shipped_scenarios_load_against_their_worlds(name: str) -> None:
    from runtime.world import load_world

    _, _, world, _ = SHIPPED[name]
    s = load_scenario(ROOT / "scenarios" / name, world=load_world(ROOT / "worlds" / world))
    assert s.events or s.actions or s.overrides


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_the_shipped_scenarios_give_their_outcomes(name: str) -> None:
    from frob_spec.loader import load_path
    from runtime.executor import run

    file, spec_name, world, expected = SHIPPED[name]
    target = next(s for s in load_path(ROOT / "examples" / file).specs if s.name == spec_name)
    r = run(target, ROOT / "worlds" / world, ROOT / "scenarios" / name, duration=120)
    assert r.steps is not None
    if name == "signal_double_click.toml":
        sent = [(s.tick, m) for s in r.steps for m in s.events.get("sent", [])]
        assert sent == [(60, ["click", "DOUBLE"]), (160, ["click", "SINGLE"])]
        return
    assert (r.ending, r.result) == ("done", expected)
    if name == "patrol2_interrupt.toml":
        # suspended between the key presses at 6 s and 10 s (after finishing the move under
        # way): nothing is commanded then; after the resume the patrol starts over and
        # makes the patrols that remained, the interrupted one included: all three
        idle = [s.tick for s in r.steps[:-1] if not s.outputs]
        assert idle and min(idle) > 600 and max(idle) < 1000
        starts = [s.tick for prev, s in pairwise(r.steps) if s.active and prev.active
                  and s.active[0].task == "turn_to(180)" != prev.active[0].task]
        assert len([k for k in starts if k >= 1000]) == 3
