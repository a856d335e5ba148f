"""The physics plant: no tunnelling, sensors against geometry, gripper, events, determinism."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.plant import PhysicsPlant, PlantActionError
from runtime.world import World, world_from_data


def _world(robot: dict[str, Any] | None = None, **parts: Any) -> World:
    data: dict[str, Any] = {"version": 1, "room": {"min": [0.0, 0.0], "max": [4.0, 3.0]},
                            "robot": {"x": 2.0, "y": 1.5, **(robot or {})}}
    data.update(parts)
    return world_from_data(data)


def _drive(plant: PhysicsPlant, outputs: dict[str, Any], seconds: float) -> list[dict[str, Any]]:
    seen = []
    for _ in range(round(seconds / plant.dt)):
        plant.apply(outputs)
        plant.advance()
        seen.append(plant.inputs())
    return seen


PILLARS = [{"shape": "circle", "name": "pillar", "x": 3.0, "y": 0.8, "radius": 0.25},
           {"shape": "box", "name": "crate", "x": 1.0, "y": 2.2, "width": 0.6, "height": 0.4,
            "angle": 20.0}]

wheel = st.floats(-1.5, 1.5)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(wheel, wheel, st.integers(5, 120)), min_size=1, max_size=8),
       st.floats(0.0, 359.0))
def test_never_enters_a_wall_or_obstacle_by_more_than_a_centimetre(
        commands: list[tuple[float, float, int]], heading: float) -> None:
    plant = PhysicsPlant(_world({"heading": heading}, obstacles=PILLARS))
    for left, right, ticks in commands:
        for _ in range(ticks):
            plant.apply({"wheels": (left, right)})
            plant.advance()
            assert plant.fault() is None
    assert plant.max_penetration <= 0.01


def test_full_speed_into_a_wall_slides_and_stops_at_it() -> None:
    plant = PhysicsPlant(_world({"heading": 10.0}))
    _drive(plant, {"wheels": (1.0, 1.0)}, 4.0)
    x = plant.snapshot()["pose"][0]
    assert plant.max_penetration <= 0.01
    assert 4.0 - 0.2 - 0.01 <= x <= 4.0 - 0.2 + 0.001


@pytest.mark.parametrize("heading", [0.0, 90.0, 180.0, 270.0, 30.0])
def test_sonar_ranges_match_the_distance_to_the_walls(heading: float) -> None:
    plant = PhysicsPlant(_world({"heading": heading, "sonar_range": 10.0}))
    ranges = plant.inputs()["sonars"]
    for angle, r in zip(plant.params.sonar_angles, ranges, strict=True):
        a = math.radians(heading + angle)
        c, s = math.cos(a), math.sin(a)
        # ray from (2, 1.5) to the room's boundary, less the robot's radius
        t = min(((4.0 - 2.0) / c if c > 1e-12 else math.inf),
                ((0.0 - 2.0) / c if c < -1e-12 else math.inf),
                ((3.0 - 1.5) / s if s > 1e-12 else math.inf),
                ((0.0 - 1.5) / s if s < -1e-12 else math.inf))
        assert r == pytest.approx(t - 0.2, abs=1e-9)
    front = plant.inputs()["front"]
    assert front == ranges[plant.params.sonar_angles.index(0.0)]


def test_sonar_range_cap_and_noise_are_seeded() -> None:
    w = _world({"sonar_range": 0.5, "sonar_noise": 0.05})
    a, b, c = (PhysicsPlant(w, seed=s).inputs()["sonars"] for s in (1, 1, 2))
    assert a == b and a != c
    assert all(0.0 <= r <= 0.5 for r in a)


def test_sonar_sees_obstacles_and_objects_but_not_the_robot() -> None:
    w = _world({"heading": 0.0}, objects=[{"name": "can", "x": 3.0, "y": 1.5, "radius": 0.05}])
    assert PhysicsPlant(w).inputs()["front"] == pytest.approx(3.0 - 0.05 - 2.0 - 0.2)


def test_camera_sees_in_view_and_range_sorted_and_not_through_obstacles() -> None:
    objects = [{"name": "near", "x": 3.0, "y": 1.5}, {"name": "far", "x": 3.8, "y": 1.9},
               {"name": "behind", "x": 1.0, "y": 1.5}, {"name": "hidden", "x": 3.8, "y": 0.6}]
    wall = [{"shape": "box", "name": "screen", "x": 3.0, "y": 1.0, "width": 0.1, "height": 0.3}]
    plant = PhysicsPlant(_world({"heading": 0.0, "camera_fov": 90.0}, objects=objects,
                                obstacles=wall))
    seen = plant.inputs()["objects"]
    assert [round(d, 6) for d, _ in seen] == [1.0, round(math.hypot(1.8, 0.4), 6)]
    assert seen[1][1] == pytest.approx(math.degrees(math.atan2(0.4, 1.8)))
    plant.apply({"camera": False})
    plant.advance()
    assert plant.inputs()["objects"] == ()


def test_ball_follows_its_path_and_doors_give_an_offset() -> None:
    w = _world({"heading": 0.0},
               ball={"x": 3.0, "y": 1.5, "path": [[0.0, 3.0, 1.5], [1.0, 3.0, 2.5]]},
               doors=[{"name": "d", "a": [3.5, 1.0], "b": [3.5, 2.2], "open": True}])
    plant = PhysicsPlant(w)
    d0, b0 = plant.inputs()["ball"]
    assert (d0, b0) == pytest.approx((1.0, 0.0))
    assert plant.inputs()["door"] == pytest.approx(0.1)  # door centre 0.1 m left
    _drive(plant, {}, 1.0)
    assert plant.snapshot()["ball"] == pytest.approx([3.0, 2.5])
    assert plant.inputs()["ball"] is None  # 45 degrees off, outside the 60-degree view


def test_gripper_attaches_the_nearest_object_in_reach_and_lets_it_go() -> None:
    objects = [{"name": "near", "x": 2.27, "y": 1.5}, {"name": "side", "x": 2.0, "y": 1.78},
               {"name": "far", "x": 3.5, "y": 1.5}]
    plant = PhysicsPlant(_world({"heading": 0.0}, objects=objects))
    plant.apply({"gripper": "grasp"})
    plant.advance()
    assert plant.inputs()["holding"] is True
    assert plant.snapshot()["held"] == "near"
    _drive(plant, {"wheels": (0.3, 0.3)}, 1.0)
    x = plant.snapshot()["pose"][0]
    assert plant.snapshot()["objects"]["near"][0] == pytest.approx(x + 0.25)
    plant.apply({"gripper": "release"})
    plant.advance()
    assert plant.inputs()["holding"] is False and plant.snapshot()["held"] is None
    assert plant.outputs_log == [(0.0, "gripper", "grasp"), (1.01, "gripper", "release")]


def test_gripper_grasps_nothing_out_of_reach() -> None:
    plant = PhysicsPlant(_world({"heading": 0.0}, objects=[{"name": "far", "x": 3.0, "y": 1.5}]))
    plant.apply({"gripper": "grasp"})
    plant.advance()
    assert plant.inputs()["holding"] is False


def test_removing_the_held_object_is_a_lost_object_event() -> None:
    plant = PhysicsPlant(_world({"heading": 0.0}, objects=[{"name": "o", "x": 2.27, "y": 1.5}]))
    plant.apply({"gripper": "grasp"})
    plant.advance()
    plant.act("remove", name="o")
    inputs = plant.inputs()
    assert inputs["lost_object"] is True and inputs["holding"] is False
    plant.advance()
    assert "lost_object" not in plant.inputs()


def test_stuck_once_when_driving_into_a_wall() -> None:
    plant = PhysicsPlant(_world({"x": 3.7, "heading": 0.0}))
    seen = _drive(plant, {"wheels": (0.5, 0.5)}, 3.0)
    ticks = [k for k, i in enumerate(seen) if "stuck" in i]
    assert len(ticks) == 1 and ticks[0] > 0
    free = PhysicsPlant(_world({"heading": 180.0}))
    assert not any("stuck" in i for i in _drive(free, {"wheels": (0.3, 0.3)}, 3.0))


def test_scripted_stick_makes_the_robot_stuck() -> None:
    plant = PhysicsPlant(_world({"heading": 90.0}))
    plant.act("stick", on=True)
    seen = _drive(plant, {"speed": 0.5, "heading": (90.0, 90.0)}, 1.5)
    assert any("stuck" in i for i in seen)
    assert plant.snapshot()["pose"][:2] == pytest.approx([2.0, 1.5])


def test_bumped_gives_the_bearing_of_the_contact() -> None:
    plant = PhysicsPlant(_world({"x": 3.5, "heading": 90.0}))
    seen = _drive(plant, {"wheels": (-0.4, 0.4)}, 0.2)  # turn on the spot: no contact
    assert not any("bumped" in i for i in seen)
    seen = _drive(plant, {"heading": (0.0, 90.0), "speed": 0.0}, 2.0)
    seen += _drive(plant, {"heading": (0.0, 90.0), "speed": 0.4}, 2.0)
    bumps = [i["bumped"] for i in seen if "bumped" in i]
    assert len(bumps) == 1 and abs(bumps[0]) < 10.0


def test_doors_close_and_open() -> None:
    w = _world({"heading": 0.0, "sonar_range": 10.0},
               doors=[{"name": "d", "a": [3.0, 0.0], "b": [3.0, 3.0], "open": True}])
    plant = PhysicsPlant(w)
    assert plant.inputs()["front"] == pytest.approx(1.8)
    plant.act("close_door", name="d")
    assert plant.inputs()["front"] == pytest.approx(1.0 - 0.2 - 0.025)
    plant.act("open_door", name="d")
    assert plant.inputs()["front"] == pytest.approx(1.8)
    with pytest.raises(PlantActionError, match="no door"):
        plant.act("open_door", name="nope")


def test_camera_failure_is_an_event_and_blinds_the_camera() -> None:
    plant = PhysicsPlant(_world({"heading": 0.0}, targets=[{"name": "t", "x": 3.0, "y": 1.5}]))
    assert len(plant.inputs()["targets"]) == 1
    plant.act("camera_fail", on=True)
    inputs = plant.inputs()
    assert inputs["camera_problem"] is True and inputs["targets"] == ()
    plant.advance()
    assert "camera_problem" not in plant.inputs()


def _commands(seed: int) -> list[dict[str, Any]]:
    import random
    rng = random.Random(seed)
    return [{"wheels": (rng.uniform(-1, 1), rng.uniform(-1, 1))} for _ in range(300)]


def test_same_world_seed_and_commands_give_identical_snapshots() -> None:
    w = _world({"sonar_noise": 0.02, "odometry_drift": 0.5}, obstacles=PILLARS,
               objects=[{"name": "can", "x": 2.6, "y": 1.5}])
    runs = []
    for _ in range(2):
        plant = PhysicsPlant(w, seed=3)
        trace = []
        for c in _commands(5):
            plant.apply(c)
            plant.advance()
            trace.append((plant.snapshot(), plant.inputs()))
        runs.append(trace)
    assert runs[0] == runs[1]
    other = PhysicsPlant(w, seed=4)
    for c in _commands(5):
        other.apply(c)
        other.advance()
    assert other.inputs()["sonars"] != runs[0][-1][1]["sonars"]


def test_odometry_drift_accumulates_only_when_set() -> None:
    exact = PhysicsPlant(_world({"heading": 0.0, "x": 0.5}))
    drifting = PhysicsPlant(_world({"heading": 0.0, "x": 0.5, "odometry_drift": 2.0}), seed=1)
    for p in (exact, drifting):
        _drive(p, {"wheels": (0.5, 0.5)}, 4.0)
    true = exact.snapshot()["pose"]
    assert exact.inputs()["position"] == pytest.approx(tuple(true[:2]))
    assert drifting.inputs()["heading"] != pytest.approx(drifting.snapshot()["pose"][2])


def test_fault_when_the_robot_leaves_the_world() -> None:
    plant = PhysicsPlant(_world())
    plant.robot.body.position = (10.0, 10.0)
    plant.advance()
    assert plant.fault() == "robot left the world"
