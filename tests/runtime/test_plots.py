"""Tests of the run pictures: the data each figure is built from, and the PNG files."""

from __future__ import annotations

import sys
from itertools import pairwise
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec.loader import load_path
from frob_spec.trace import Trace
from runtime.executor import run
from runtime.plots import (
    Bar,
    plot_timeline,
    plot_trajectory,
    timeline_bars,
    trajectory_data,
)
from runtime.scenario import parse_scenario
from runtime.world import world_from_data

HERE = Path(__file__).resolve().parent
EXAMPLES = HERE.parents[1] / "examples"
sys.path.insert(0, str(HERE))
from _kinematic_plant import KinematicPlant  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
DT = 0.5

WORLD = world_from_data({
    "version": 1, "name": "plot room",
    "room": {"min": [-3.0, -3.0], "max": [3.0, 3.0]},
    "robot": {"x": 0.0, "y": 0.0},
    "obstacles": [{"shape": "box", "name": "crate", "x": 1.5, "y": 1.5, "width": 0.6,
                   "height": 0.4, "angle": 30},
                  {"shape": "circle", "name": "pillar", "x": -1.5, "y": 1.5, "radius": 0.3}],
    "objects": [{"name": "cup", "x": 2.0, "y": -2.0}],
    "doors": [{"name": "lab", "a": [3.0, -1.0], "b": [3.0, 1.0]}],
    "points": {"home": [0.0, -2.0]},
    "targets": [{"name": "t1", "x": -2.0, "y": -2.0}],
})


def tick(k: int, active: list[tuple[str, str]] = (), outputs: dict[str, Any] | None = None,
         events: dict[str, Any] | None = None, conflicts: list[str] = (),
         world: dict[str, Any] | None = None) -> dict[str, Any]:
    rec = {"tick": k, "time": k * DT, "outputs": outputs or {}, "events": events or {},
           "active": [{"path": f"{b}/{t}", "task": t, "branch": b, "file": "", "line": 0}
                      for b, t in active],
           "conflicts": [{"effector": e, "writers": ["a", "b"], "chosen": None}
                         for e in conflicts]}
    if world is not None:
        rec["world"] = world
    return rec


def trace_of(ticks: list[dict[str, Any]]) -> Trace:
    return Trace({"dt": DT}, ticks, None)


def example_run(file: str, name: str, **kw: Any) -> Any:
    target = next(s for s in load_path(EXAMPLES / file).specs if s.name == name)
    return run(target, WORLD, plant=KinematicPlant(WORLD), **kw)


# ---------------------------------------------------------------------------
# The timeline's data


def test_bars_follow_the_branches_and_split_where_a_task_stops() -> None:
    t = trace_of([
        tick(0, [("0", "turn"), ("1", "beep")], {"heading": 1}),
        tick(1, [("0", "turn"), ("1", "beep")], {"heading": 1, "buzzer": 2}),
        tick(2, [("0", "move")], {"speed": 1}),
        tick(3, [("0", "turn")], {"heading": 1}, events={"stuck": True}),
    ])
    tl = timeline_bars(t)
    assert tl.tasks == [
        Bar("branch 0", "turn", 0.0, 1.0), Bar("branch 1", "beep", 0.0, 1.0),
        Bar("branch 0", "move", 1.0, 1.5), Bar("branch 0", "turn", 1.5, 2.0)]
    assert tl.branch_rows == ["branch 0", "branch 1"]
    assert tl.claims == [Bar("buzzer", "buzzer", 0.5, 1.0), Bar("heading", "heading", 0.0, 1.0),
                         Bar("heading", "heading", 1.5, 2.0), Bar("speed", "speed", 1.0, 1.5)]
    assert tl.events == {"stuck": [1.5]}
    assert tl.end == 2.0


def test_a_conflict_on_shared_resources_marks_every_effector_in_it() -> None:
    tl = timeline_bars(trace_of([tick(0), tick(1, conflicts=["heading+wheels"])]))
    assert sorted((b.row, b.start) for b in tl.conflicts) == [("heading", 0.5), ("wheels", 0.5)]
    assert tl.effector_rows == ["heading", "wheels"]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sets(st.sampled_from(["a", "b", "c"])), min_size=1, max_size=30))
def test_bars_cover_exactly_the_ticks_each_task_is_active(present: list[set[str]]) -> None:
    t = trace_of([tick(k, [("main", name) for name in sorted(now)])
                  for k, now in enumerate(present)])
    tl = timeline_bars(t)
    for name in "abc":
        bars = sorted((b for b in tl.tasks if b.label == name), key=lambda b: b.start)
        for k, now in enumerate(present):
            covering = [b for b in bars if b.start <= k * DT < b.end]
            assert len(covering) == (1 if name in now else 0)
        # two bars of one task never touch: touching runs would be one bar
        assert all(a.end < b.start for a, b in pairwise(bars))


def test_the_timeline_of_a_real_run_shows_patrol_turning_and_moving(tmp_path: Path) -> None:
    r = example_run("colbert_patrol.py", "patrol", trace=tmp_path / "p.jsonl")
    tl = timeline_bars(tmp_path / "p.jsonl")  # read from the file, tick by tick
    assert [b.label for b in tl.tasks] == ["turn_to(180)", "move(1)", "turn_to(0)",
                                           "move(1)"] * 2
    assert tl.end == pytest.approx(r.ticks * 0.01)
    # the tasks follow each other without gaps or overlaps
    assert all(a.end == pytest.approx(b.start) for a, b in pairwise(tl.tasks))


# ---------------------------------------------------------------------------
# The trajectory's data


def test_the_trajectory_is_the_recorded_poses() -> None:
    r = example_run("colbert_patrol.py", "patrol_forever", duration=3.0)
    d = trajectory_data(r.trace)
    poses = [t["world"]["pose"] for t in r.trace.ticks]
    assert d.xs == [p[0] for p in poses] and d.ys == [p[1] for p in poses]
    assert d.start == tuple(poses[0]) and d.end == tuple(poses[-1])


def test_sonar_hits_are_thinned_evenly_in_long_runs() -> None:
    from runtime import plots

    n = 3 * plots.MAX_SONAR_POINTS
    t = trace_of([tick(k, world={"pose": [0, 0, 0], "sonar_hits": [[k, 0.0]]})
                  for k in range(n)])
    hits = trajectory_data(t).sonar_hits
    assert len(hits) <= plots.MAX_SONAR_POINTS
    xs = [h[0] for h in hits]
    gaps = {b - a for a, b in pairwise(xs)}
    assert len(gaps) == 1 and xs[0] == 0  # one stride from the first hit on
    assert xs[-1] >= n - 1 - max(gaps)  # and it reaches the end of the run


# ---------------------------------------------------------------------------
# The files


def _check_png(path: Path) -> tuple[int, ...]:
    import matplotlib.image

    assert path.read_bytes()[:8] == PNG_SIGNATURE
    shape: tuple[int, ...] = matplotlib.image.imread(path).shape
    return shape


def test_both_pictures_are_valid_pngs_written_atomically(tmp_path: Path) -> None:
    scenario = parse_scenario({"version": 1, "events": [{"time": 0.5, "event": "lbp"}]})
    target = next(s for s in load_path(EXAMPLES / "wrong_conflict.py").specs
                  if s.name == "goto_with_nudge")
    r = run(target, WORLD, scenario, plant=KinematicPlant(WORLD), duration=3.0,
            conflict_policy="first")
    traj, tl = tmp_path / "traj.png", tmp_path / "timeline.png"
    plot_trajectory(r.trace, WORLD, traj)
    data = plot_timeline(r.trace, tl)
    h, w, _ = _check_png(traj)
    assert (h, w) == (700, 700)
    assert _check_png(tl)[1] == 1100
    assert data.conflicts and data.events == {"lbp": [0.5]}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["timeline.png", "traj.png"]


def test_a_picture_that_cannot_be_written_leaves_nothing(tmp_path: Path) -> None:
    blocker = tmp_path / "not a folder"
    blocker.write_text("")
    with pytest.raises(OSError):
        plot_timeline(trace_of([tick(0)]), blocker / "t.png")
    assert list(tmp_path.iterdir()) == [blocker]


def test_a_picture_goes_into_a_folder_made_for_it(tmp_path: Path) -> None:
    # as traces and reports do: the folder is made, the file appears whole
    plot_timeline(trace_of([tick(0)]), tmp_path / "new" / "t.png")
    assert [p.name for p in (tmp_path / "new").iterdir()] == ["t.png"]
