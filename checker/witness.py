"""Confirming a solver's witness in the reference semantics.

The timed IR over-approximates the evaluator (contracts are windows, data is
untracked), so a satisfying assignment is only a *candidate*. It becomes a
counterexample when the reference evaluator, fed the witness's environment
events at the witness's ticks (with the kinematic robot closing the loop),
shows the same violation; the steps of that run are the counterexample trace.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from frob_spec.errors import FrobError
from frob_spec.evaluator import Evaluator, Step
from frob_spec.kinematic import KinematicRobot
from frob_spec.properties import Spec
from frob_spec.recording import trace_header
from frob_spec.trace import TraceWriter

__all__ = ["Replay", "replay"]


@dataclass
class Replay:
    reproduced: bool
    tick: int | None
    why: str
    steps: list[Step]
    # tick -> the readings of sensors no robot has (bare ``sensor(name)``s) the run read:
    # part of the counterexample's environment, so a replay feeds the same
    filled: dict[int, dict[str, Any]] = field(default_factory=dict)
    timed_out: bool = False  # it gave up at its time limit (more time may tell otherwise)


# What the replay robot reads where the kinematic robot has no sensor of its own: open
# floor, nothing in view, a full battery. A witness that needs other readings is not
# confirmed (UNKNOWN), never assumed.
QUIET_WORLD: dict[str, Any] = {"sonars": (10.0,) * 8, "targets": (), "ball": None, "door": None,
                               "battery": 1.0}

UNSET_READING = 0
"""What a bare ``sensor(name)`` the witness gives no reading for reads: nothing constrains
such a sensor, so any value is an environment; the one used is recorded."""


class _Filled(dict):  # type: ignore[type-arg]
    """One tick's inputs. A sensor none of them has reads the witness's reading nearest
    before this tick (else the first after it, else :data:`UNSET_READING`), and is
    recorded; events are looked up with ``get`` and never filled."""

    def __init__(self, base: dict[str, Any], given: dict[str, list[tuple[int, Any]]],
                 tick: int, filled: dict[int, dict[str, Any]]) -> None:
        super().__init__(base)
        self.given, self.tick, self.filled = given, tick, filled

    def __missing__(self, key: str) -> Any:
        seen = self.given.get(key, [])
        before = [v for k, v in seen if k <= self.tick]
        value = before[-1] if before else seen[0][1] if seen else UNSET_READING
        self.filled.setdefault(self.tick, {})[key] = value
        self[key] = value  # the tick's record shows what was read
        return value


def replay(spec: Spec, events: dict[str, list[int]], ticks: int, dt: float,
           violated: Callable[[Step], bool],
           readings: dict[int, dict[str, Any]] | None = None,
           until: float | None = None) -> Replay:
    """Run ``spec`` for up to ``ticks`` with ``events`` (name -> ticks it occurs at) and
    ``readings`` (tick -> sensor values that override the robot's on that tick); the
    spec's ``always`` / ``never_`` monitors run, so a step's violations can be looked at.
    ``until``: a ``time.perf_counter()`` instant the replay gives up at (not confirmed)."""
    robot = KinematicRobot(dt=dt)
    ev = Evaluator(spec.task, dt=dt, monitors=spec.monitors())
    at: dict[int, dict[str, Any]] = {k: dict(v) for k, v in (readings or {}).items()}
    given: dict[str, list[tuple[int, Any]]] = {}
    for k, values in sorted(at.items()):
        for name, v in values.items():
            given.setdefault(name, []).append((k, v))
    for name, ts in events.items():
        for t in ts:
            at.setdefault(t, {})[name] = True
    fed = robot.inputs()
    steps: list[Step] = []
    filled: dict[int, dict[str, Any]] = {}
    try:
        for k in range(ticks + 1):
            if until is not None and k % 256 == 0 and time.perf_counter() > until:
                return Replay(False, None, f"the replay ran out of time at tick {k}", steps,
                              filled, timed_out=True)
            s = ev.step(_Filled({**QUIET_WORLD, **fed, **at.get(k, {})}, given, k, filled))
            steps.append(s)
            if ev.contract_breaks:  # a run outside what the checker was told to assume
                return Replay(False, None, "the replay broke a declared contract: "
                              f"{ev.contract_breaks[0].describe(dt)}", steps, filled)
            if violated(s):
                return Replay(True, k, "", steps, filled)
            if ev.done:
                break
            fed = robot(s)
    except FrobError as e:
        return Replay(False, None, f"the replay stopped: {e.message}", steps, filled)
    except Exception as e:  # the plant or a spec function choked: no confirmation, no crash
        return Replay(False, None, f"the replay stopped: {type(e).__name__}: {e}", steps,
                      filled)
    return Replay(False, None, f"the reference semantics did not show it within {ticks} ticks",
                  steps, filled)


def write_counterexample(path: Path, spec: Spec, dt: float, steps: list[Step],
                         reason: str, refutes: dict[str, Any] | None = None) -> None:
    """The replayed run in the trace format, written atomically. ``refutes`` goes in the
    header's ``counterexample`` field: the property (``property``, ``kind``), the tick
    it shows at, ``what`` it is, and the ``events`` and ``readings`` the witness needs, so
    ``frob-check replay`` can stage the same environment in the physics world."""
    path.parent.mkdir(parents=True, exist_ok=True)
    header = trace_header(spec, dt)
    if refutes is not None:
        header["counterexample"] = refutes
    with TraceWriter(path, header) as w:
        for s in steps:
            w.write_tick(s.to_record())
        last = steps[-1] if steps else None
        status = "stopped" if last is None or last.status == "running" else last.status
        w.close(status if status in ("done", "failed") else "stopped",
                None if last is None else last.result, reason)
