"""Runtime nodes of the reference evaluator for behaviors and events.

Each node of a started behavior or event becomes one object with a ``get()``
that returns its value at the current tick (events: their value, or
``NO_EVENT``). Values are memoised per tick, so a node shared by several
parents is computed once and a stateful node advances exactly once per tick.
Every child is sampled at every tick, even where the value is not needed (both
branches of ``if_b``, both sides of ``|``), so stateful parts keep time
regardless of which branch is chosen.

The one dispatch table per kind (``_BEHAVIOR_OPS``, ``_EVENT_OPS``) is the
evaluator's back end for the node types of :mod:`frob_spec.behavior` and
:mod:`frob_spec.event`.
"""

from __future__ import annotations

import abc
import numbers
from collections import deque
from collections.abc import Callable
from typing import Any

from frob_spec.behavior import Behavior, as_behavior
from frob_spec.capabilities import holds_none, input_range, none_free_input
from frob_spec.errors import FrobError, SpecError
from frob_spec.event import Event, occurs
from frob_spec.node import NO_EVENT, Node
from frob_spec.source import SourceLoc
from frob_spec.ticks import nearest_tick, ticks_for

__all__ = ["Ctx", "Instantiation"]

_NO = NO_EVENT


class Ctx:
    """What every runtime node reads: the tick, inputs, and the run's shared state."""

    __slots__ = ("tick", "time", "dt", "inputs", "state", "db", "messages", "statuses",
                 "outputs", "sensor_check", "event_inputs")

    def __init__(self, dt: float) -> None:
        self.tick = -1
        self.time = 0.0
        self.dt = dt
        self.inputs: dict[str, Any] = {}
        self.state: Any = None
        self.db: dict[str, Any] = {}
        self.messages: tuple[tuple[str, Any], ...] = ()
        self.statuses: dict[str, str] = {}
        self.outputs: dict[str, Any] = {}
        self.sensor_check: Callable[[str, SourceLoc], None] | None = None
        # names of the event inputs started so far: the scripted backend needs them to
        # read a list as an event stream when the event is only built inside a task body
        self.event_inputs: set[str] = set()


def _user_error(node: Node, exc: Exception) -> SpecError:
    return SpecError(f"a function in this spec raised {type(exc).__name__}: {exc}", node.loc,
                     "check the function lifted or mapped here for the values it receives")


class _R(abc.ABC):
    """Base runtime node: memoised ``get``."""

    __slots__ = ("c", "t", "v")

    def __init__(self, c: Ctx) -> None:
        self.c = c
        self.t = -2
        self.v: Any = None

    def get(self) -> Any:
        c = self.c
        if self.t != c.tick:
            self.t = c.tick
            self.v = self.compute()
        return self.v

    @abc.abstractmethod
    def compute(self) -> Any:
        """This tick's value (called at most once per tick)."""


# -- behaviors ------------------------------------------------------------------------

class _Const:
    __slots__ = ("v",)

    def __init__(self, v: Any) -> None:
        self.v = v

    def get(self) -> Any:
        return self.v


class _Sensor:
    __slots__ = ("c", "name", "node")

    def __init__(self, c: Ctx, name: str, node: Node) -> None:
        self.c, self.name, self.node = c, name, node

    def get(self) -> Any:
        try:
            return self.c.inputs[self.name]
        except KeyError:
            raise FrobError(f"no value for sensor input {self.name!r} at tick {self.c.tick}",
                            self.node.loc,
                            f"give the input {self.name!r} (a list, a function of time, or a "
                            "constant) to the scripted backend, or run on a robot that has it"
                            ) from None


class _NoneFreeSensor(_Sensor):
    """A capability input whose readings never are None nor hold one (the checker relies on
    it: :func:`~frob_spec.capabilities.none_free_input`): a reading that does is refused."""

    __slots__ = ("loc",)

    def __init__(self, c: Ctx, name: str, node: Node, loc: SourceLoc) -> None:
        super().__init__(c, name, node)
        self.loc = loc

    def get(self) -> Any:
        v = _Sensor.get(self)
        if holds_none(v):
            raise _none_reading(self.name, v, self.c.tick, self.loc)
        return v


class _RangedSensor(_NoneFreeSensor):
    """A capability input with a declared range (:func:`~frob_spec.capabilities.input_range`,
    which the checker relies on): a reading that is not a number within it is refused."""

    __slots__ = ("lo", "hi")

    def __init__(self, c: Ctx, name: str, node: Node, loc: SourceLoc,
                 bounds: tuple[float, float]) -> None:
        super().__init__(c, name, node, loc)
        self.lo, self.hi = bounds

    def get(self) -> Any:
        v = _Sensor.get(self)
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or \
                not self.lo <= float(v) <= self.hi:
            raise FrobError(f"sensor input {self.name!r} read {v!r} at tick {self.c.tick}: its "
                            f"readings are numbers in [{self.lo:g}, {self.hi:g}]", self.loc,
                            f"give {self.name!r} a reading in its range (see "
                            "frob_spec.capabilities.input_range)")
        return v


def _none_reading(name: str, v: Any, tick: int, loc: SourceLoc) -> FrobError:
    return FrobError(f"sensor input {name!r} read {v!r} at tick {tick}: its readings are never "
                     "None and hold no None", loc,
                     f"give {name!r} a reading of its kind (numbers, or tuples of them; see "
                     "frob_spec.capabilities)")


class _Time:
    __slots__ = ("c",)

    def __init__(self, c: Ctx) -> None:
        self.c = c

    def get(self) -> Any:
        return self.c.time


class _LocalTime(_R):
    __slots__ = ("n",)

    def __init__(self, c: Ctx) -> None:
        super().__init__(c)
        self.n = -1

    def compute(self) -> Any:
        self.n += 1
        return self.n * self.c.dt


class _Lift1(_R):
    __slots__ = ("f", "a", "node")

    def __init__(self, c: Ctx, f: Callable[[Any], Any], a: Any, node: Node) -> None:
        super().__init__(c)
        self.f, self.a, self.node = f, a, node

    def compute(self) -> Any:
        try:
            return self.f(self.a.get())
        except FrobError:
            raise
        except Exception as e:
            raise _user_error(self.node, e) from e


class _Lift2(_R):
    __slots__ = ("f", "a", "b", "node")

    def __init__(self, c: Ctx, f: Callable[[Any, Any], Any], a: Any, b: Any, node: Node) -> None:
        super().__init__(c)
        self.f, self.a, self.b, self.node = f, a, b, node

    def compute(self) -> Any:
        try:
            return self.f(self.a.get(), self.b.get())
        except FrobError:
            raise
        except Exception as e:
            raise _user_error(self.node, e) from e


class _LiftN(_R):
    __slots__ = ("f", "args", "node")

    def __init__(self, c: Ctx, f: Callable[..., Any], args: list[Any], node: Node) -> None:
        super().__init__(c)
        self.f, self.args, self.node = f, args, node

    def compute(self) -> Any:
        try:
            return self.f(*[a.get() for a in self.args])
        except FrobError:
            raise
        except Exception as e:
            raise _user_error(self.node, e) from e


class _If(_R):
    __slots__ = ("k", "a", "b")

    def __init__(self, c: Ctx, k: Any, a: Any, b: Any) -> None:
        super().__init__(c)
        self.k, self.a, self.b = k, a, b

    def compute(self) -> Any:
        k, a, b = self.k.get(), self.a.get(), self.b.get()
        return a if k else b


class _Integral(_R):
    __slots__ = ("a", "prev", "first")

    def __init__(self, c: Ctx, a: Any, initial: float) -> None:
        super().__init__(c)
        self.a, self.v, self.prev, self.first = a, initial, 0.0, True

    def compute(self) -> Any:
        v = self.v  # the previous tick's value: _R.get assigns after compute
        if self.first:
            self.first = False
        else:
            v = v + self.prev * self.c.dt
        self.prev = self.a.get()
        return v


class _Derivative(_R):
    __slots__ = ("a", "prev")

    def __init__(self, c: Ctx, a: Any) -> None:
        super().__init__(c)
        self.a, self.prev = a, None

    def compute(self) -> Any:
        x = self.a.get()
        d = 0.0 if self.prev is None else (x - self.prev) / self.c.dt
        self.prev = x
        return d


class _Delay(_R):
    __slots__ = ("a", "buf")

    def __init__(self, c: Ctx, a: Any, n: int, initial: Any) -> None:
        super().__init__(c)
        self.a = a
        self.buf: deque[Any] = deque([initial] * n)

    def compute(self) -> Any:
        self.buf.append(self.a.get())
        return self.buf.popleft()


def _as_started(x: Any, inst: Instantiation, node: Node) -> Any:
    """Start the behavior an event carried (plain values are constants)."""
    return Instantiation(inst.c).behavior(as_behavior(x, node.loc))


class _Till(_R):
    __slots__ = ("cur", "e", "inst", "node")

    def __init__(self, c: Ctx, b: Any, e: Any, inst: Instantiation, node: Node) -> None:
        super().__init__(c)
        self.cur, self.e, self.inst, self.node = b, e, inst, node

    def compute(self) -> Any:
        if self.e is not None:
            x = self.e.get()
            if x is not _NO:
                self.cur = _as_started(x, self.inst, self.node)
                self.e = None
        return self.cur.get()


class _Switch(_R):
    __slots__ = ("cur", "e", "inst", "node")

    def __init__(self, c: Ctx, b: Any, e: Any, inst: Instantiation, node: Node) -> None:
        super().__init__(c)
        self.cur, self.e, self.inst, self.node = b, e, inst, node

    def compute(self) -> Any:
        x = self.e.get()
        if x is not _NO:
            self.cur = _as_started(x, self.inst, self.node)
        return self.cur.get()


class _Step(_R):
    __slots__ = ("e",)

    def __init__(self, c: Ctx, e: Any, initial: Any) -> None:
        super().__init__(c)
        self.e, self.v = e, initial

    def compute(self) -> Any:
        x = self.e.get()
        return self.v if x is _NO else x


class _StepAccum(_R):
    __slots__ = ("e", "node")

    def __init__(self, c: Ctx, e: Any, initial: Any, node: Node) -> None:
        super().__init__(c)
        self.e, self.v, self.node = e, initial, node

    def compute(self) -> Any:
        f = self.e.get()
        if f is _NO:
            return self.v
        try:
            return f(self.v)
        except Exception as ex:
            raise _user_error(self.node, ex) from ex


class _State:
    __slots__ = ("c",)

    def __init__(self, c: Ctx) -> None:
        self.c = c

    def get(self) -> Any:
        return self.c.state


class _Db:
    __slots__ = ("c", "key", "default")

    def __init__(self, c: Ctx, key: str, default: Any) -> None:
        self.c, self.key, self.default = c, key, default

    def get(self) -> Any:
        return self.c.db.get(self.key, self.default)


class _Status:
    __slots__ = ("c", "name")

    def __init__(self, c: Ctx, name: str) -> None:
        self.c, self.name = c, name

    def get(self) -> Any:
        return self.c.statuses.get(self.name, "idle")


class _Commanded:
    __slots__ = ("c", "name", "default")

    def __init__(self, c: Ctx, name: str, default: Any) -> None:
        self.c, self.name, self.default = c, name, default

    def get(self) -> Any:
        return self.c.outputs.get(self.name, self.default)


class _Commanding:
    __slots__ = ("c", "name")

    def __init__(self, c: Ctx, name: str) -> None:
        self.c, self.name = c, name

    def get(self) -> bool:
        return self.name in self.c.outputs


class _Fix(_R):
    """A behavior defined in terms of itself; its self-reference sees the last tick."""

    __slots__ = ("body", "prev")

    def __init__(self, c: Ctx, initial: Any) -> None:
        super().__init__(c)
        self.v = self.prev = initial
        self.body: Any = None

    def compute(self) -> Any:
        self.prev = self.v  # still the previous tick's value: _R.get assigns after compute
        return self.body.get()


class _Pre:
    __slots__ = ("fix",)

    def __init__(self, fix: _Fix) -> None:
        self.fix = fix

    def get(self) -> Any:
        f = self.fix
        return f.prev if f.t == f.c.tick else f.v


def _fix(i: Instantiation, b: Node) -> Any:
    self_ref, initial = b.data
    r = _Fix(i.c, initial)
    i.memo[id(self_ref)] = _Pre(r)  # before the body, which refers to it
    r.body = i.behavior(b.args[0])
    return r


class _Observe:
    __slots__ = ("port",)

    def __init__(self, port: Any) -> None:
        self.port = port

    def get(self) -> Any:
        return self.port.observed()


# -- events -------------------------------------------------------------------------------

class _SensorE:
    __slots__ = ("c", "name")

    def __init__(self, c: Ctx, name: str) -> None:
        self.c, self.name = c, name

    def get(self) -> Any:
        v = self.c.inputs.get(self.name, _NO)
        return v if v is not _NO and occurs(v) else _NO


class _NoneFreeSensorE(_SensorE):
    """A capability event whose occurrences hold no None (None itself is no occurrence)."""

    __slots__ = ("loc",)

    def __init__(self, c: Ctx, name: str, loc: SourceLoc) -> None:
        super().__init__(c, name)
        self.loc = loc

    def get(self) -> Any:
        v = _SensorE.get(self)
        if v is not _NO and holds_none(v):
            raise _none_reading(self.name, v, self.c.tick, self.loc)
        return v


class _Never:
    __slots__ = ()

    def get(self) -> Any:
        return _NO


class _MapE(_R):
    __slots__ = ("e", "f", "node")

    def __init__(self, c: Ctx, e: Any, f: Callable[[Any], Any], node: Node) -> None:
        super().__init__(c)
        self.e, self.f, self.node = e, f, node

    def compute(self) -> Any:
        x = self.e.get()
        if x is _NO:
            return _NO
        try:
            return self.f(x)
        except FrobError:
            raise
        except Exception as ex:
            raise _user_error(self.node, ex) from ex


class _MergeE(_R):
    __slots__ = ("es",)

    def __init__(self, c: Ctx, es: list[Any]) -> None:
        super().__init__(c)
        self.es = es

    def compute(self) -> Any:
        out = _NO
        for e in self.es:
            x = e.get()
            if out is _NO:
                out = x
        return out


class _MergeWith(_R):
    __slots__ = ("a", "b", "f", "node")

    def __init__(self, c: Ctx, a: Any, b: Any, f: Callable[[Any, Any], Any], node: Node) -> None:
        super().__init__(c)
        self.a, self.b, self.f, self.node = a, b, f, node

    def compute(self) -> Any:
        x, y = self.a.get(), self.b.get()
        if x is _NO:
            return y
        if y is _NO:
            return x
        try:
            return self.f(x, y)
        except Exception as ex:
            raise _user_error(self.node, ex) from ex


class _Snapshot(_R):
    __slots__ = ("e", "b", "keep")

    def __init__(self, c: Ctx, e: Any, b: Any, keep: bool) -> None:
        super().__init__(c)
        self.e, self.b, self.keep = e, b, keep

    def compute(self) -> Any:
        x, y = self.e.get(), self.b.get()
        if x is _NO:
            return _NO
        return (x, y) if self.keep else y


class _Filter(_R):
    __slots__ = ("e", "p", "node")

    def __init__(self, c: Ctx, e: Any, p: Callable[[Any], bool], node: Node) -> None:
        super().__init__(c)
        self.e, self.p, self.node = e, p, node

    def compute(self) -> Any:
        x = self.e.get()
        if x is _NO:
            return _NO
        try:
            return x if self.p(x) else _NO
        except Exception as ex:
            raise _user_error(self.node, ex) from ex


class _Once(_R):
    __slots__ = ("e", "fired")

    def __init__(self, c: Ctx, e: Any) -> None:
        super().__init__(c)
        self.e, self.fired = e, False

    def compute(self) -> Any:
        x = self.e.get()
        if x is _NO or self.fired:
            return _NO
        self.fired = True
        return x


class _When(_R):
    __slots__ = ("b", "prev")

    def __init__(self, c: Ctx, b: Any) -> None:
        super().__init__(c)
        self.b = b
        self.prev: bool | None = None

    def compute(self) -> Any:
        now = bool(self.b.get())
        prev, self.prev = self.prev, now
        return () if now and prev is False else _NO


class _Holds(_R):
    __slots__ = ("b",)

    def __init__(self, c: Ctx, b: Any) -> None:
        super().__init__(c)
        self.b = b

    def compute(self) -> Any:
        return () if self.b.get() else _NO


class _After(_R):
    __slots__ = ("n", "at")

    def __init__(self, c: Ctx, at: int) -> None:
        super().__init__(c)
        self.n, self.at = -1, at

    def compute(self) -> Any:
        self.n += 1
        return () if self.n == self.at else _NO


class _Every(_R):
    __slots__ = ("n", "period")

    def __init__(self, c: Ctx, period: int) -> None:
        super().__init__(c)
        self.n, self.period = -1, period

    def compute(self) -> Any:
        self.n += 1
        n = self.n
        return n // self.period if n and n % self.period == 0 else _NO


class _ClockSample(_R):
    __slots__ = ("b", "period", "phase")

    def __init__(self, c: Ctx, b: Any, period: int, phase: int) -> None:
        super().__init__(c)
        self.b, self.period, self.phase = b, period, phase

    def compute(self) -> Any:
        x = self.b.get()
        return x if self.c.tick % self.period == self.phase else _NO


class _LiftE(_R):
    __slots__ = ("es", "f", "node")

    def __init__(self, c: Ctx, es: list[Any], f: Callable[..., Any], node: Node) -> None:
        super().__init__(c)
        self.es, self.f, self.node = es, f, node

    def compute(self) -> Any:
        xs = [e.get() for e in self.es]
        if any(x is _NO for x in xs):
            return _NO
        try:
            return self.f(*xs)
        except Exception as ex:
            raise _user_error(self.node, ex) from ex


class _Message(_R):
    __slots__ = ("topic",)

    def __init__(self, c: Ctx, topic: str | None) -> None:
        super().__init__(c)
        self.topic = topic

    def compute(self) -> Any:
        for topic, payload in self.c.messages:
            if self.topic is None or topic == self.topic:
                return payload
        return _NO


# -- instantiation ----------------------------------------------------------------------

class Instantiation:
    """Starts behaviors and events at the current tick, sharing nodes within one start."""

    __slots__ = ("c", "memo", "where")

    def __init__(self, c: Ctx, where: SourceLoc | None = None) -> None:
        self.c = c
        self.memo: dict[int, Any] = {}
        # the innermost spec line being started: the capability classes' shared sensor
        # nodes have no line of their own, so errors about them point here
        self.where = where

    def behavior(self, b: Behavior) -> Any:
        key = id(b)
        r = self.memo.get(key)
        if r is None:
            try:
                make = _BEHAVIOR_OPS[b.op]
            except KeyError:
                raise SpecError(f"not a behavior construct: {b.op!r}", b.loc) from None
            outer = self.where
            if b.loc.line:
                self.where = b.loc
            try:
                r = make(self, b)
            finally:
                self.where = outer
            self.memo[key] = r
        return r

    def event(self, e: Event) -> Any:
        key = id(e)
        r = self.memo.get(key)
        if r is None:
            try:
                make = _EVENT_OPS[e.op]
            except KeyError:
                raise SpecError(f"not an event construct: {e.op!r}", e.loc) from None
            outer = self.where
            if e.loc.line:
                self.where = e.loc
            try:
                r = make(self, e)
            finally:
                self.where = outer
            self.memo[key] = r
        return r

    def any(self, n: Node) -> Any:
        return self.event(n) if isinstance(n, Event) else self.behavior(n)  # type: ignore[arg-type]


def _sensor(i: Instantiation, b: Node) -> Any:
    if i.c.sensor_check is not None:
        i.c.sensor_check(b.data, _used_at(i, b))
    bounds = input_range(b.data)
    if bounds is not None:
        return _RangedSensor(i.c, b.data, b, _used_at(i, b), bounds)
    if none_free_input(b.data):
        return _NoneFreeSensor(i.c, b.data, b, _used_at(i, b))
    return _Sensor(i.c, b.data, b)


def _used_at(i: Instantiation, n: Node) -> SourceLoc:
    """Where a capability's input is used: the spec line (the input's own node has none)."""
    return n.loc if n.loc.line or i.where is None else i.where


def _lift(i: Instantiation, b: Node) -> Any:
    f = b.data[0]
    args = [i.behavior(a) for a in b.args]
    if len(args) == 1:
        return _Lift1(i.c, f, args[0], b)
    if len(args) == 2:
        return _Lift2(i.c, f, args[0], args[1], b)
    return _LiftN(i.c, f, args, b)


_BEHAVIOR_OPS: dict[str, Callable[[Instantiation, Any], Any]] = {
    "const": lambda i, b: _Const(b.data),
    "sensor": _sensor,
    "time": lambda i, b: _Time(i.c),
    "local_time": lambda i, b: _LocalTime(i.c),
    "lift": _lift,
    "if": lambda i, b: _If(i.c, *(i.behavior(a) for a in b.args)),
    "integral": lambda i, b: _Integral(i.c, i.behavior(b.args[0]), b.data),
    "derivative": lambda i, b: _Derivative(i.c, i.behavior(b.args[0])),
    "delay": lambda i, b: _Delay(i.c, i.behavior(b.args[0]), nearest_tick(b.data[0], i.c.dt),
                                 b.data[1]),
    "till": lambda i, b: _Till(i.c, i.behavior(b.args[0]), i.event(b.args[1]), i, b),
    "switch": lambda i, b: _Switch(i.c, i.behavior(b.args[0]), i.event(b.args[1]), i, b),
    "step": lambda i, b: _Step(i.c, i.event(b.args[0]), b.data),
    "step_accum": lambda i, b: _StepAccum(i.c, i.event(b.args[0]), b.data, b),
    "state": lambda i, b: _State(i.c),
    "db": lambda i, b: _Db(i.c, b.data[0], b.data[1]),
    "status": lambda i, b: _Status(i.c, b.data),
    "commanded": lambda i, b: _Commanded(i.c, b.data[0], b.data[1]),
    "commanding": lambda i, b: _Commanding(i.c, b.data),
    "observe": lambda i, b: _Observe(b.data),
    "fix": _fix,
}


def _sensor_e(i: Instantiation, e: Node) -> Any:
    if i.c.sensor_check is not None:
        i.c.sensor_check(e.data, _used_at(i, e))
    i.c.event_inputs.add(e.data)
    if none_free_input(e.data):
        return _NoneFreeSensorE(i.c, e.data, _used_at(i, e))
    return _SensorE(i.c, e.data)


_EVENT_OPS: dict[str, Callable[[Instantiation, Any], Any]] = {
    "sensor": _sensor_e,
    "never": lambda i, e: _Never(),
    "map": lambda i, e: _MapE(i.c, i.event(e.args[0]), e.data[0], e),
    "merge": lambda i, e: _MergeE(i.c, [i.event(a) for a in e.args]),
    "merge_with": lambda i, e: _MergeWith(i.c, i.event(e.args[0]), i.event(e.args[1]), e.data, e),
    "snapshot": lambda i, e: _Snapshot(i.c, i.event(e.args[0]), i.behavior(e.args[1]), e.data),
    "filter": lambda i, e: _Filter(i.c, i.event(e.args[0]), e.data, e),
    "once": lambda i, e: _Once(i.c, i.event(e.args[0])),
    "when": lambda i, e: _When(i.c, i.behavior(e.args[0])),
    "holds": lambda i, e: _Holds(i.c, i.behavior(e.args[0])),
    "after": lambda i, e: _After(i.c, ticks_for(e.data, i.c.dt)),
    "every": lambda i, e: _Every(i.c, ticks_for(e.data, i.c.dt)),
    "clock_sample": lambda i, e: _ClockSample(i.c, i.behavior(e.args[0]), e.data.period,
                                              e.data.phase),
    "lift_e": lambda i, e: _LiftE(i.c, [i.event(a) for a in e.args], e.data, e),
    "message": lambda i, e: _Message(i.c, e.data),
}

BEHAVIOR_OPS = frozenset(_BEHAVIOR_OPS)
EVENT_OPS = frozenset(_EVENT_OPS)
