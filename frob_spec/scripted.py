"""The scripted backend: drive the evaluator from lists or functions of time.

Tests and doctests read like the paper's stream diagrams::

    >>> from frob_spec import sensor_event, step_accum, sample
    >>> lbp = sensor_event("lbp")
    >>> sample(step_accum(0, lbp.tag(lambda n: n + 1)), lbp=[None, 1, None, 1, 1])
    [0, 1, 1, 2, 3]

A stream is a list (one value per tick), a function of time in seconds, or a
constant (anything else, tuples included: a tuple is one value). For a
behavior input a list holds its last value once it runs out;
for an event input ``None`` means "no occurrence" and a list that runs out
stops occurring.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from typing import Any

from frob_spec._signals import Ctx, Instantiation
from frob_spec.behavior import Behavior
from frob_spec.capabilities import event_input_names
from frob_spec.errors import SpecError
from frob_spec.evaluator import Evaluator, Step
from frob_spec.event import Event
from frob_spec.walk import iter_nodes

__all__ = ["Scripted", "sample", "run", "Plant"]

Plant = Callable[[Step], Mapping[str, Any]]


def _event_names(*roots: Any) -> set[str]:
    return {n.data for n in iter_nodes(*roots) if n.op == "sensor" and isinstance(n, Event)}


class Scripted:
    """Inputs per tick from scripted streams.

    Parameters
    ----------
    streams:
        Input name to stream (list, function of time, or constant).
    events:
        The names that are event inputs (the others are behaviors).
    """

    def __init__(self, streams: Mapping[str, Any], events: set[str] | None = None) -> None:
        self.streams = dict(streams)
        self.events = set(event_input_names()) | set(events or ())
        for k, s in self.streams.items():
            if k in self.events and not (isinstance(s, list) or callable(s)):
                raise SpecError(f"event input {k!r} needs a list or a function of time, "
                                f"got {s!r}")

    def length(self) -> int | None:
        """The longest list stream (None if there is none)."""
        lens = [len(s) for s in self.streams.values() if isinstance(s, list)]
        return max(lens) if lens else None

    def at(self, tick: int, time: float) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, s in self.streams.items():
            is_event = k in self.events
            if isinstance(s, list):
                if tick < len(s):
                    v = s[tick]
                elif is_event or not s:
                    continue
                else:
                    v = s[-1]
            elif callable(s):
                v = s(time)
            else:
                v = s
            if is_event and v is None:
                continue
            out[k] = v
        return out


def sample(node: Behavior | Event, ticks: int | None = None, dt: float = 1.0,
           **streams: Any) -> list[Any]:
    """Sample a behavior or event, started at tick 0, on scripted inputs.

    Returns one value per tick; for an event, ``_`` (``NO_EVENT``) where it does
    not occur. ``ticks`` defaults to the longest list stream.
    """
    if not isinstance(node, (Behavior, Event)):
        raise SpecError(f"sample() takes a behavior or an event, got {type(node).__name__}")
    script = Scripted(streams, _event_names(node))
    n = ticks if ticks is not None else script.length()
    if n is None:
        raise SpecError("sample() needs ticks=N when no input is a list")
    ctx = Ctx(float(dt))
    r = Instantiation(ctx).any(node)
    out = []
    for k in range(n):
        ctx.tick = k
        ctx.time = k * ctx.dt
        ctx.inputs = script.at(k, ctx.time)
        msgs = ctx.inputs.get("messages") or ()
        ctx.messages = tuple((m, None) if isinstance(m, str) else (m[0], m[1]) for m in msgs)
        out.append(r.get())
    return out


def run(task: Any, ticks: int | None = None, dt: float = 0.01, plant: Plant | None = None,
        plant_inputs: Mapping[str, Any] | None = None, evaluator: Evaluator | None = None,
        **streams: Any) -> list[Step]:
    """Run a task on scripted inputs until it ends or ``ticks`` run out.

    ``plant``, if given, is called after every step with it and returns inputs
    for the next tick (a simulated robot closing the loop); ``plant_inputs``
    are its inputs for tick 0. Scripted streams override the plant's inputs.
    """
    ev = evaluator or Evaluator(task, dt=dt)
    script = Scripted(streams, _event_names(ev.task))
    n = ticks if ticks is not None else script.length()
    if n is None:
        raise SpecError("run() needs ticks=N when no input is a list")
    fed: dict[str, Any] = dict(plant_inputs or {})
    steps: list[Step] = []
    for k in range(n):
        script.events |= ev.ctx.event_inputs  # events first built inside task bodies
        inputs = {**fed, **script.at(k, k * ev.ctx.dt)}
        s = ev.step(inputs)
        steps.append(s)
        if ev.done:
            break
        if plant is not None:
            fed = dict(plant(s))
    return steps


def iter_inputs(script: Scripted, dt: float) -> Iterator[dict[str, Any]]:
    """Inputs for tick 0, 1, ... forever."""
    k = 0
    while True:
        yield script.at(k, k * dt)
        k += 1

