"""The pymunk physics runtime that executes frob_spec tasks on a simulated differential-drive
robot.

A run, as a library call::

    from runtime import load_world, run
    result = run(spec, load_world("worlds/colbert_patrol.toml"), duration=60)
    result.ending, result.result, result.trace   # the trace, kept in memory

The parts, one concept per module: :mod:`runtime.world` (world files),
:mod:`runtime.plant` (the pymunk world with the robot, its sensors and effectors),
:mod:`runtime.controllers` (the heading and speed loops and their models),
:mod:`runtime.scenario` (scripted events, overrides and world actions),
:mod:`runtime.executor` (the fixed-dt loop over the reference evaluator, recording the
trace), :mod:`runtime.plots` (pictures of a run), :mod:`runtime.counterexample` (a
checker's counterexample, read and checked), :mod:`runtime.staging` (the world and
scenario that replay it), :mod:`runtime.replay` (that replay run and judged in physics)
and :mod:`runtime.player` (a self-contained HTML page stepping through a run).
"""

from runtime.counterexample import Counterexample, ReplayError, load_counterexample
from runtime.executor import ENDINGS, Ending, RunResult, run
from runtime.plant import PhysicsPlant, PlantActionError
from runtime.player import write_player
from runtime.plots import (
    Bar,
    Timeline,
    Trajectory,
    plot_timeline,
    plot_trajectory,
    timeline_bars,
    trajectory_data,
)
from runtime.replay import ReplayReport, Verdict, replay_counterexample
from runtime.scenario import Scenario, ScenarioError, load_scenario, parse_scenario
from runtime.world import World, WorldError, load_world, world_from_data

__all__ = [
    # worlds and the plant
    "World", "WorldError", "load_world", "world_from_data", "PhysicsPlant", "PlantActionError",
    # scenarios
    "Scenario", "ScenarioError", "load_scenario", "parse_scenario",
    # running
    "run", "RunResult", "Ending", "ENDINGS",
    # pictures
    "plot_trajectory", "plot_timeline", "trajectory_data", "timeline_bars", "Trajectory",
    "Timeline", "Bar", "write_player",
    # counterexample replay
    "replay_counterexample", "load_counterexample", "Counterexample", "ReplayReport", "Verdict",
    "ReplayError",
]
