"""Reading a checker's counterexample for replay: the ``*.cex.jsonl`` trace, checked.

A counterexample is data from disk, so :func:`load_counterexample` trusts nothing in it
that the replay relies on (the kind, the tick, the events and readings, the robot's
path) before :mod:`runtime.staging` builds a world and scenario from it;
:func:`load_spec` finds the spec it refutes and says whether that spec has changed
since. Times in ticks are the counterexample's ``dt``.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from frob_spec import limits
from frob_spec.errors import FrobError, SpecError
from frob_spec.import_policy import load_named_spec
from frob_spec.loader import find_spec
from frob_spec.properties import Spec
from frob_spec.recording import spec_hash
from frob_spec.stdio import shown_name
from frob_spec.ticks import last_tick_at_or_before
from frob_spec.trace import Trace, read_trace

__all__ = [
    "KINDS",
    "MAX_SECONDS",
    "MAX_COORD",
    "Pose",
    "TaskKey",
    "ReplayError",
    "Counterexample",
    "load_counterexample",
    "load_spec",
    "default_slack",
    "active_tasks",
]

KINDS = ("conflict", "deadlock", "timelock", "deadline", "always", "never")
"""The kinds of property a counterexample can refute."""

MAX_SECONDS = 3600.0
"""A counterexample longer than this (ticks x dt) is refused: no witness needs an hour."""

MAX_COORD = limits.MAX_COORD
"""Metres: positions and readings beyond this are refused as corrupt, not staged (the
limit of world files, :data:`frob_spec.limits.MAX_COORD`)."""


class ReplayError(FrobError, ValueError):
    """A counterexample cannot be replayed as given; the message names the file and what
    is wrong with it."""


def _fail(path: str, message: str, hint: str | None = None) -> ReplayError:
    return ReplayError(f"{path}: {message}", None, hint)


Pose = tuple[float, float, float]
"""A robot's ``(x, y, heading)``: metres and degrees."""

TaskKey = tuple[str, str, int]
"""An active task as a trace record names it: ``(task, file, line)``."""


@dataclass(frozen=True)
class Counterexample:
    """A checked counterexample trace.

    Attributes
    ----------
    path:
        The file.
    trace:
        Its header, ticks and end record.
    property_name, kind, tick, what:
        What it refutes, the kind of property, the tick it shows at (``None`` for a
        timelock on the first tick) and the violation for a person.
    events:
        Environment events the witness needs: name -> ticks.
    readings:
        Sensor readings the witness needs: tick -> {sensor: value}.
    """

    path: str
    trace: Trace
    property_name: str
    kind: str
    tick: int | None
    what: str
    events: Mapping[str, tuple[int, ...]]
    readings: Mapping[int, Mapping[str, Any]]

    @property
    def dt(self) -> float:
        return float(self.trace.header["dt"])

    @property
    def spec_ref(self) -> Mapping[str, Any]:
        """The header's ``spec``: module, task, file and line."""
        return self.trace.header["spec"]  # type: ignore[no-any-return]

    @property
    def seconds(self) -> float:
        """The time of the violation (0 for a timelock on the first tick)."""
        return (self.tick or 0) * self.dt

    def pose(self, tick: int) -> Pose | None:
        """The kinematic robot's pose ``(x, y, heading)`` at ``tick`` of the trace."""
        if not 0 <= tick < len(self.trace.ticks):
            return None
        return _input_pose(self.trace.ticks[tick])

    def deadlock_wait(self) -> tuple[TaskKey, int, int] | None:
        """For a deadlock: the waiting task, the tick it was reached and how many ticks
        it was waiting at the counterexample's tick; ``None`` for any other kind."""
        if self.kind != "deadlock" or self.tick is None:
            return None
        ticks = self.trace.ticks
        at = ticks[self.tick]["active"]
        if not at:
            return None
        named = [a for a in at if f"{a['task']} (line {a['line']})" in self.what]
        a = (named or at)[-1]  # the innermost, where the checker names none
        key = (str(a["task"]), str(a["file"]), int(a["line"]))
        k = self.tick
        while k > 0 and key in active_tasks(ticks[k - 1]):
            k -= 1
        return key, k, self.tick - k + 1


def active_tasks(rec: Mapping[str, Any]) -> set[TaskKey]:
    """The tasks active in a trace's tick record."""
    return {(str(a["task"]), str(a["file"]), int(a["line"])) for a in rec["active"]}


def _input_pose(rec: Mapping[str, Any]) -> Pose | None:
    inputs = rec.get("inputs", {})
    p, h = inputs.get("position"), inputs.get("heading")
    if not (isinstance(p, list) and len(p) == 2 and all(_is_num(v) for v in p) and _is_num(h)):
        return None
    return (float(p[0]), float(p[1]), float(h))


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _bounded(v: Any, limit: float) -> bool:
    """Whether every number in ``v`` is finite and at most ``limit`` in size."""
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return True
    if isinstance(v, int | float):
        return math.isfinite(v) and abs(v) <= limit
    if isinstance(v, list | tuple):
        return all(_bounded(x, limit) for x in v)
    if isinstance(v, dict):
        return all(_bounded(x, limit) for x in v.values())
    return True


def load_counterexample(path: str | os.PathLike[str]) -> Counterexample:
    """Read a counterexample trace and check what the replay relies on.

    Raises
    ------
    TraceError
        The file is not a (complete, version-1, schema-valid) trace; named with its line.
    ReplayError
        It is a trace but no counterexample (no ``counterexample`` header field), or the
        field does not fit the trace: an unknown kind, a tick the trace does not hold,
        readings at ticks it does not hold, huge or non-finite values, an absurd length.
    """
    trace = read_trace(path)  # "-": standard input
    name = shown_name(os.fspath(path))
    cex = trace.header.get("counterexample")
    if cex is None:
        raise _fail(name, "this trace is not a counterexample; use `frob-check crosscheck` "
                    "for run traces", "counterexamples are the *.cex.jsonl files "
                    "`frob-check check` writes for a VIOLATED property")
    n = len(trace.ticks)
    if n and trace.ticks[0]["tick"] != 0:  # its ticks are indexed from the run's start
        raise _fail(name, f"the trace starts at tick {trace.ticks[0]['tick']}, not 0: a "
                    "counterexample runs from the start")
    dt = float(trace.header["dt"])  # within frob_spec.limits: read_trace checked it
    if n * dt > MAX_SECONDS:
        raise _fail(name, f"dt = {dt!r} s over {n} ticks is no counterexample this tool wrote "
                    f"(a counterexample is at most {MAX_SECONDS:g} s long)")
    kind = cex["kind"]
    if kind not in KINDS:
        raise _fail(name, f"counterexample.kind {kind!r} is not one of {', '.join(KINDS)}")
    tick = cex["tick"]
    if tick is None and kind != "timelock":
        raise _fail(name, f"counterexample.tick is null, but only a timelock has no tick "
                    f"(this one is a {kind})")
    if tick is not None and tick >= n:
        raise _fail(name, f"counterexample.tick {tick} is not a tick of the trace "
                    f"(it holds ticks 0..{n - 1})", "the header and the ticks do not belong "
                    "together: re-run `frob-check check` to get a fresh counterexample")
    limit = last_tick_at_or_before(MAX_SECONDS, dt)
    events: dict[str, tuple[int, ...]] = {}
    for ev, ticks in sorted(cex["events"].items()):
        bad = [t for t in ticks if t > limit]
        if bad:
            raise _fail(name, f"counterexample.events[{ev!r}] has tick {bad[0]}, beyond any "
                        f"run this tool replays ({MAX_SECONDS:g} s)")
        events[ev] = tuple(sorted(set(ticks)))
    readings: dict[int, dict[str, Any]] = {}
    for key, values in sorted(cex["readings"].items()):
        if not key.isdigit() or int(key) >= n:
            raise _fail(name, f"counterexample.readings has key {key!r}, which is not a tick "
                        f"of the trace (0..{n - 1})")
        for sensor, v in values.items():
            if not _bounded(v, MAX_COORD):
                raise _fail(name, f"counterexample.readings[{key!r}][{sensor!r}] = {v!r} is "
                            f"not a finite value of at most {MAX_COORD:g}")
        readings[int(key)] = dict(sorted(values.items()))
    for rec in trace.ticks:
        pose = _input_pose(rec)
        if pose is not None and not _bounded(list(pose), MAX_COORD):
            raise _fail(name, f"tick {rec['tick']}: the robot's pose {list(pose)} is beyond "
                        f"{MAX_COORD:g} m (or not finite): not a path to stage")
    return Counterexample(name, trace, str(cex["property"]), kind, tick, str(cex["what"]),
                          events, readings)


def load_spec(cex: Counterexample, spec_file: str | None = None) -> tuple[Spec, bool]:
    """The spec the counterexample refutes, loaded from its file (or from ``spec_file``,
    the one the user gave instead), and whether the spec has changed since (its hash
    differs from the header's ``spec_hash``). The file the header names is imported only
    inside the project root (:mod:`frob_spec.import_policy`).

    Raises
    ------
    ReplayError
        The spec file is missing or declares no spec of that name.
    ImportRefused
        The header names a spec file outside the project root.
    SpecError
        The spec file fails to load.
    """
    ref = cex.spec_ref
    file, task = str(ref["file"]), str(ref["task"])
    if spec_file is not None:
        file = spec_file
    elif not os.path.isfile(file):
        raise _fail(cex.path, f"its spec file {file} is missing",
                    "replay it where the spec is (or give it with --spec FILE), or check the "
                    "spec again")
    module = load_named_spec(file, cex.path, given=spec_file)
    try:
        s = find_spec(module, task)
    except SpecError as e:
        raise _fail(cex.path, f"its spec {task!r} is not in {file} any more",
                    f"{e.hint}; check the spec again") from None
    return s, spec_hash(s.loc.file, s.name, s.params) != cex.trace.header["spec_hash"]


def default_slack(seconds: float) -> float:
    """How far from the counterexample's time the physics may show the violation:
    half a second, or a tenth of the time, whichever is more.

    >>> default_slack(1.0), default_slack(20.0)
    (0.5, 2.0)
    """
    return max(0.5, 0.1 * seconds)
