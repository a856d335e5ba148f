"""Recording runs of the reference evaluator as traces (see :mod:`frob_spec.trace`).

The header names the spec, its parameters and a content hash of the spec
file, so a trace can later be matched against the spec it came from; each tick
record is :meth:`~frob_spec.evaluator.Step.to_record`. The file is streamed
and appears under its final name only when the run has ended.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from frob_spec.capabilities import Robot
from frob_spec.evaluator import Evaluator, Step
from frob_spec.properties import Spec
from frob_spec.scripted import Plant, Scripted, _event_names
from frob_spec.task import Task, as_task
from frob_spec.trace import TraceWriter, to_json_value

__all__ = ["spec_hash", "trace_header", "record_run"]

TOOL_VERSION = "0.1.0"


def spec_hash(file: str, name: str, params: Mapping[str, Any] | None = None) -> str:
    """SHA-256 of the spec file's bytes, the spec's name and its parameters."""
    h = hashlib.sha256()
    try:
        h.update(Path(file).read_bytes())
    except OSError:
        h.update(file.encode())
    h.update(b"\0" + name.encode() + b"\0")
    h.update(repr(sorted((params or {}).items())).encode())
    return h.hexdigest()


def trace_header(target: Spec | Task, dt: float, robot: Robot | None = None,
                 params: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The header record for a run of ``target``."""
    if isinstance(target, Spec):
        name, loc, module = target.name, target.loc, target.module
        robot = robot or target.robot
        params = {**target.params, **(params or {})}
    else:
        name, loc, module = target.name, target.loc, "<task>"
    params = dict(params or {})
    return {
        "spec": {"module": module, "task": name, "file": loc.file, "line": loc.line},
        "parameters": to_json_value(params),
        "spec_hash": spec_hash(loc.file, name, params),
        "dt": dt,
        "robot": {"name": robot.name if robot else "any",
                  "sensors": robot.sensor_names if robot else [],
                  "effectors": robot.effector_names if robot else []},
        "tool_version": TOOL_VERSION,
    }


def record_run(target: Spec | Task, path: str | os.PathLike[str], *, ticks: int,
               dt: float = 0.01, plant: Plant | None = None,
               plant_inputs: Mapping[str, Any] | None = None, **streams: Any) -> Step:
    """Run ``target`` on scripted inputs (and an optional plant), streaming its trace to
    ``path``; returns the last step. Nothing appears at ``path`` if the run fails."""
    task = target.task if isinstance(target, Spec) else as_task(target)
    robot = target.robot if isinstance(target, Spec) else None
    monitors = target.monitors() if isinstance(target, Spec) else ()
    ev = Evaluator(task, dt=dt, robot=robot, monitors=monitors)
    script = Scripted(streams, _event_names(task))
    fed: dict[str, Any] = dict(plant_inputs or {})
    last: Step | None = None
    with TraceWriter(path, trace_header(target, dt, robot)) as w:
        for k in range(ticks):
            last = ev.step({**fed, **script.at(k, k * dt)})
            w.write_tick(last.to_record())
            if ev.done:
                break
            if plant is not None:
                fed = dict(plant(last))
        if last is None:
            w.close("stopped", None, "no ticks were run")
        elif ev.done:
            w.close(ev.status, last.result, f"the task {ev.status}")
        else:
            w.close("stopped", None, f"tick limit {ticks} reached")
    assert last is not None
    return last
