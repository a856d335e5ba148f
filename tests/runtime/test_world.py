"""World files: loading, the round trip through to_json, and every kind of bad input."""

from __future__ import annotations

import copy
import glob
import json
import os
from collections.abc import Callable
from typing import Any

import pytest

from runtime.world import Ball, Circle, WorldError, load_world, world_from_data

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLD_FILES = sorted(glob.glob(os.path.join(ROOT, "worlds", "*.toml")))

BASE: dict[str, Any] = {
    "version": 1,
    "room": {"min": [0.0, 0.0], "max": [4.0, 3.0]},
    "robot": {"x": 1.0, "y": 1.0},
    "obstacles": [
        {"shape": "box", "name": "crate", "x": 3.0, "y": 2.0, "width": 0.5, "height": 0.5,
         "angle": 30.0},
        {"shape": "circle", "name": "pillar", "x": 2.0, "y": 2.5, "radius": 0.2},
    ],
    "objects": [{"name": "can", "x": 2.0, "y": 1.0}],
    "doors": [{"name": "d1", "a": [0.5, 2.5], "b": [1.5, 2.5], "open": True}],
    "points": {"home": [0.5, 0.5]},
    "targets": [{"name": "flag", "x": 3.5, "y": 0.5}],
    "ball": {"x": 1.0, "y": 2.0, "path": [[0.0, 1.0, 2.0], [2.0, 3.0, 2.0]]},
}


def _write(tmp_path: Any, data: dict[str, Any], suffix: str = ".json") -> str:
    path = os.path.join(str(tmp_path), "w" + suffix)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(data, f)
    return path


@pytest.mark.parametrize("path", WORLD_FILES, ids=os.path.basename)
def test_every_shipped_world_loads_and_round_trips(path: str) -> None:
    w = load_world(path)
    assert world_from_data(w.to_json()) == w
    assert json.loads(json.dumps(w.to_json())) == w.to_json()


def test_one_world_per_example() -> None:
    examples = {os.path.splitext(os.path.basename(p))[0]
                for p in glob.glob(os.path.join(ROOT, "examples", "*.py"))
                if not os.path.basename(p).startswith("_")}
    worlds = {os.path.splitext(os.path.basename(p))[0] for p in WORLD_FILES}
    assert examples <= worlds


def test_bench_room() -> None:
    w = load_world(os.path.join(ROOT, "worlds", "bench_room.toml"))
    assert (w.room.min, w.room.max) == ((0.0, 0.0), (10.0, 10.0))
    assert len(w.obstacles) == 20 and len(w.robot.sonar_angles) == 8


def test_json_and_toml_give_the_same_world(tmp_path: Any) -> None:
    toml = os.path.join(str(tmp_path), "w.toml")
    with open(toml, "w", encoding="utf-8") as f:
        f.write('version = 1\n[room]\nmin = [0, 0]\nmax = [4, 3]\n[robot]\nx = 1\ny = 1\n'
                '[[obstacles]]\nshape = "circle"\nname = "p"\nx = 2\ny = 2\nradius = 0.2\n')
    a = load_world(toml)
    b = load_world(_write(tmp_path, {"version": 1, "room": {"min": [0, 0], "max": [4, 3]},
                                     "robot": {"x": 1, "y": 1},
                                     "obstacles": [{"shape": "circle", "name": "p", "x": 2,
                                                    "y": 2, "radius": 0.2}]}))
    assert a == b
    assert a.obstacles == (Circle("p", 2.0, 2.0, 0.2),)


def test_a_key_written_twice_in_a_json_world_is_refused(tmp_path: Any) -> None:
    path = os.path.join(str(tmp_path), "w.json")
    with open(path, "w", encoding="utf-8") as f:
        f.write('{"version": 1, "room": {"min": [0, 0], "max": [4, 3], "max": [9, 9]}, '
                '"robot": {"x": 1, "y": 1}}')
    with pytest.raises(WorldError, match="duplicate key 'max'") as e:
        load_world(path)
    assert path in str(e.value)


def test_values() -> None:
    w = world_from_data(BASE)
    assert w.point("home") == (0.5, 0.5)
    assert w.doors[0].centre == (1.0, 2.5)
    assert w.robot.diameter == 0.4
    with pytest.raises(WorldError, match=r"(?s)points\.nowhere.*known: home"):
        w.point("nowhere")


def test_ball_path_is_linear_between_waypoints_and_held_outside() -> None:
    b = Ball(0.0, 0.0, path=((1.0, 0.0, 0.0), (3.0, 2.0, -2.0)))
    assert b.position_at(0.0) == (0.0, 0.0)
    assert b.position_at(2.0) == (1.0, -1.0)
    assert b.position_at(9.0) == (2.0, -2.0)
    assert Ball(1.0, 2.0).position_at(5.0) == (1.0, 2.0)


Mutation = Callable[[dict[str, Any]], None]

BAD: list[tuple[str, Mutation, str, str]] = [
    ("unknown top key", lambda d: d.update(colour="red"), "(top level)", "unknown key"),
    ("unknown obstacle key", lambda d: d["obstacles"][1].update(colour=1), "obstacles[1]",
     "unknown key.*'colour'"),
    ("unknown robot key", lambda d: d["robot"].update(wheels=3), "robot", "unknown key"),
    ("negative radius", lambda d: d["obstacles"][1].update(radius=-0.1), "obstacles[1].radius",
     "must be > 0"),
    ("negative width", lambda d: d["obstacles"][0].update(width=-1.0), "obstacles[0].width",
     "must be > 0"),
    ("negative robot radius", lambda d: d["robot"].update(radius=-0.2), "robot.radius",
     "must be > 0"),
    ("zero sonar range", lambda d: d["robot"].update(sonar_range=0.0), "robot.sonar_range",
     "must be > 0"),
    ("NaN", lambda d: d["robot"].update(mass=float("nan")), "robot.mass", "not a finite"),
    ("inf", lambda d: d["obstacles"][0].update(x=float("inf")), "obstacles[0].x",
     "not a finite"),
    ("overlapping obstacles", lambda d: d["obstacles"][1].update(x=3.0, y=2.2),
     "obstacles[1]", "overlaps obstacles\\[0\\]"),
    ("obstacle outside", lambda d: d["obstacles"][1].update(y=2.9), "obstacles[1]",
     "outside the room"),
    ("robot inside obstacle", lambda d: d["robot"].update(x=3.0, y=2.0), "robot",
     "inside obstacles\\[0\\]"),
    ("robot outside", lambda d: d["robot"].update(x=-1.0), "robot", "not inside the room"),
    ("robot on object", lambda d: d["objects"][0].update(x=1.1, y=1.1), "objects[0]",
     "overlaps the robot"),
    ("duplicate names", lambda d: d["objects"][0].update(name="pillar"), "objects[0]",
     "duplicate name 'pillar'"),
    ("reserved name", lambda d: d["targets"][0].update(name="robot"), "targets[0]",
     "duplicate name"),
    ("ball going back in time", lambda d: d["ball"].update(path=[[1, 0, 0], [0.5, 1, 1]]),
     "ball.path[1]", "strictly increasing"),
    ("empty room", lambda d: d["room"].update(max=[0.0, 3.0]), "room", "must exceed"),
    ("wrong type", lambda d: d["robot"].update(x="one"), "robot.x", "not of type"),
    ("bad shape", lambda d: d["obstacles"][0].update(shape="triangle"), "obstacles[0]",
     "box .* or a circle"),
    ("zero-length wall", lambda d: d.update(walls=[{"a": [1, 2], "b": [1, 2]}]), "walls[0]",
     "distinct end points"),
    ("object in a closed door", lambda d: (d["doors"][0].update(open=False),
                                            d["objects"][0].update(x=1.0, y=2.48)),
     "objects[0]", "inside doors\\[0\\]"),
]


@pytest.mark.parametrize(("case", "mutate", "entry", "message"), BAD, ids=[b[0] for b in BAD])
def test_bad_world_names_file_and_entry(tmp_path: Any, case: str, mutate: Mutation, entry: str,
                                        message: str) -> None:
    data = copy.deepcopy(BASE)
    mutate(data)
    path = _write(tmp_path, data)
    with pytest.raises(WorldError, match=message) as info:
        load_world(path)
    assert info.value.path == path
    assert info.value.entry == entry
    assert str(info.value).startswith(f"{path}: {entry}: ")


def test_unreadable_and_unparsable_files(tmp_path: Any) -> None:
    with pytest.raises(WorldError, match="cannot read"):
        load_world(os.path.join(str(tmp_path), "missing.toml"))
    bad = os.path.join(str(tmp_path), "bad.toml")
    with open(bad, "w", encoding="utf-8") as f:
        f.write("version = = 1\n")
    with pytest.raises(WorldError, match="not valid TOML"):
        load_world(bad)


def test_touching_bodies_are_not_overlapping() -> None:
    data = copy.deepcopy(BASE)
    # the pillar's rim exactly on the room's north wall and the can touching the pillar
    data["obstacles"][1].update(y=2.8)
    data["objects"][0].update(x=2.0, y=2.55)
    world_from_data(data)
