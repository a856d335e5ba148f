"""Behaviors: values that vary over time, sampled once per tick.

A :class:`Behavior` is an inert expression (see :mod:`frob_spec.node`); the
reference evaluator samples it. Python operators build new behaviors, so
``heading - target`` is a behavior, and comparisons give boolean behaviors.
Plain Python values are lifted automatically wherever a behavior is expected.

A behavior is *started* by the task or switch that uses it: stateful
combinators (:func:`integral`, :func:`derivative`, :func:`delay`,
:func:`local_time`, and the switches) count from that start, as in FRP.

>>> from frob_spec import const, lift, sensor, sample
>>> x = sensor("x")
>>> sample(x * 2 + 1, x=[0, 1, 2])
[1, 3, 5]
>>> sample(lift(max, x, const(1)), x=[0, 1, 2])
[1, 1, 2]
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import Any

from frob_spec.errors import SpecError, SpecTypeError, SymbolicBranchError, refuse_untracked
from frob_spec.node import Node
from frob_spec.source import SourceLoc, caller_loc

__all__ = [
    "Behavior",
    "BehaviorLike",
    "as_behavior",
    "const",
    "lift0",
    "lift",
    "lift1",
    "lift2",
    "lift3",
    "lift4",
    "ap",
    "if_b",
    "pair",
    "sensor",
    "time",
    "local_time",
    "integral",
    "derivative",
    "delay",
    "true_b",
    "false_b",
    "recursive",
]

BehaviorLike = Any  # a Behavior, or a plain value lifted to a constant one


class Behavior(Node):
    """A time-varying value.

    Build behaviors with the functions of this module and with operators:
    arithmetic (``+ - * / // % ** -x abs(x)``), comparisons (``< <= > >= == !=``
    give boolean behaviors), logic on boolean behaviors (``& | ~``) and indexing
    (``b[0]``, ``b.attr`` via :meth:`field`).
    """

    __slots__ = ()

    # -- arithmetic ---------------------------------------------------------
    def __add__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.add, "+", self, o)

    def __radd__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.add, "+", o, self)

    def __sub__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.sub, "-", self, o)

    def __rsub__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.sub, "-", o, self)

    def __mul__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.mul, "*", self, o)

    def __rmul__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.mul, "*", o, self)

    def __truediv__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.truediv, "/", self, o)

    def __rtruediv__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.truediv, "/", o, self)

    def __floordiv__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.floordiv, "//", self, o)

    def __mod__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.mod, "%", self, o)

    def __pow__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.pow, "**", self, o)

    def __neg__(self) -> Behavior:
        return _op1(operator.neg, "neg", self)

    def __abs__(self) -> Behavior:
        return _op1(abs, "abs", self)

    # -- comparisons give boolean behaviors ----------------------------------
    def __lt__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.lt, "<", self, o)

    def __le__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.le, "<=", self, o)

    def __gt__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.gt, ">", self, o)

    def __ge__(self, o: BehaviorLike) -> Behavior:
        return _op2(operator.ge, ">=", self, o)

    def __eq__(self, o: object) -> Behavior:  # type: ignore[override]
        return _op2(operator.eq, "==", self, o)

    def __ne__(self, o: object) -> Behavior:  # type: ignore[override]
        return _op2(operator.ne, "!=", self, o)

    __hash__ = Node.__hash__

    # -- boolean logic ---------------------------------------------------------
    def __and__(self, o: BehaviorLike) -> Behavior:
        return _op2(_and, "&", self, o)

    def __rand__(self, o: BehaviorLike) -> Behavior:
        return _op2(_and, "&", o, self)

    def __or__(self, o: BehaviorLike) -> Behavior:
        return _op2(_or, "|", self, o)

    def __ror__(self, o: BehaviorLike) -> Behavior:
        return _op2(_or, "|", o, self)

    def __invert__(self) -> Behavior:
        return _op1(operator.not_, "~", self)

    # -- structure ---------------------------------------------------------------
    def __getitem__(self, key: Any) -> Behavior:
        return Behavior("lift", (self,), (operator.itemgetter(key), f"[{key!r}]"), caller_loc())

    def field(self, name: str) -> Behavior:
        """The behavior of attribute ``name`` of each value."""
        return Behavior("lift", (self,), (operator.attrgetter(name), f".{name}"), caller_loc())

    def map(self, f: Callable[[Any], Any]) -> Behavior:
        """``lift1(f, self)``."""
        return lift(f, self)

    def ap(self, b: BehaviorLike) -> Behavior:
        """FRP's ``$*``: apply a behavior of functions to a behavior of arguments."""
        return ap(self, b)

    def till(self, e: Any) -> Behavior:
        """See :func:`frob_spec.switching.till`."""
        from frob_spec.switching import till

        return till(self, e)

    def switch(self, e: Any) -> Behavior:
        """See :func:`frob_spec.switching.switch`."""
        from frob_spec.switching import switch

        return switch(self, e)

    # -- refuse Python control flow on symbolic values --------------------------
    def __bool__(self) -> bool:
        raise SymbolicBranchError(
            "a behavior has no single truth value: it varies over time, so Python "
            "'if', 'while', 'and', 'or' and 'not' cannot branch on it",
            caller_loc(),
            "use if_b(cond, then, else) for a behavior, when(cond) for an event, or "
            "take a value inside a task with 'x = yield snapshot_now(b)' and branch on x",
        )

    def __iter__(self) -> Any:
        raise SpecTypeError(
            "a behavior cannot be iterated or unpacked",
            caller_loc(),
            "index it instead: b[0], b[1]",
        )

    def __repr__(self) -> str:
        return f"Behavior({describe(self)})"


def describe(b: Node) -> str:
    """A short human-readable rendering of a node's head (not recursive)."""
    if b.op == "const":
        return repr(b.data)
    if b.op == "sensor":
        return str(b.data)
    if b.op == "lift":
        return str(b.data[1])
    return b.op


def _and(a: Any, b: Any) -> bool:
    return bool(a) and bool(b)


def _or(a: Any, b: Any) -> bool:
    return bool(a) or bool(b)


def as_behavior(x: BehaviorLike, loc: SourceLoc | None = None) -> Behavior:
    """``x`` itself if it is a behavior, else the constant behavior of ``x``."""
    if isinstance(x, Behavior):
        return x
    if isinstance(x, Node):
        raise SpecTypeError(
            f"expected a behavior, got {type(x).__name__} ({x.op})",
            loc or caller_loc(),
            "an event is not a behavior: use step(initial, event) to hold its last value",
        )
    if isinstance(x, tuple) and any(isinstance(v, Node) for v in x):
        # (heading, 10.0) with a behavior inside is the tuple behavior, not a constant
        loc = loc or caller_loc()
        return Behavior("lift", tuple(as_behavior(v, loc) for v in x), (_tuple, "tuple"), loc)
    return Behavior("const", (), x, loc or caller_loc())


def _tuple(*xs: Any) -> tuple[Any, ...]:
    return xs


def _op1(f: Callable[[Any], Any], name: str, a: BehaviorLike) -> Behavior:
    loc = caller_loc()
    return Behavior("lift", (as_behavior(a, loc),), (f, name), loc)


def _op2(f: Callable[[Any, Any], Any], name: str, a: BehaviorLike, b: BehaviorLike) -> Behavior:
    loc = caller_loc()
    return Behavior("lift", (as_behavior(a, loc), as_behavior(b, loc)), (f, name), loc)


def const(x: Any) -> Behavior:
    """The behavior that is ``x`` at every tick (FRP's ``lift0``).

    >>> from frob_spec import const, sample
    >>> sample(const(7), ticks=3)
    [7, 7, 7]
    """
    if isinstance(x, Node):
        raise SpecTypeError("const() takes a plain value, not a node", caller_loc())
    return Behavior("const", (), x, caller_loc())


lift0 = const


def lift(f: Callable[..., Any], *bs: BehaviorLike) -> Behavior:
    """Apply ``f`` pointwise to behaviors (FRP's ``lift1 .. liftN``).

    >>> from frob_spec import lift, sensor, sample
    >>> sample(lift(lambda a, b: a * b, sensor("a"), sensor("b")), a=[1, 2, 3], b=[4, 5, 6])
    [4, 10, 18]
    """
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(
            f"lift needs a function, got {type(f).__name__} {f!r}",
            loc,
            "pass a function, e.g. lift(math.hypot, x, y); for a constant use const(value)",
        )
    name = getattr(f, "__name__", type(f).__name__)
    return Behavior("lift", tuple(as_behavior(b, loc) for b in bs), (f, name), loc)


def lift1(f: Callable[[Any], Any], a: BehaviorLike) -> Behavior:
    """``lift(f, a)``."""
    return lift(f, a)


def lift2(f: Callable[[Any, Any], Any], a: BehaviorLike, b: BehaviorLike) -> Behavior:
    """``lift(f, a, b)``."""
    return lift(f, a, b)


def lift3(f: Callable[[Any, Any, Any], Any], a: BehaviorLike, b: BehaviorLike,
          c: BehaviorLike) -> Behavior:
    """``lift(f, a, b, c)``; equal to ``ap(lift2(curried f, a, b), c)``."""
    return lift(f, a, b, c)


def lift4(f: Callable[[Any, Any, Any, Any], Any], a: BehaviorLike, b: BehaviorLike,
          c: BehaviorLike, d: BehaviorLike) -> Behavior:
    """``lift(f, a, b, c, d)``."""
    return lift(f, a, b, c, d)


def _apply(f: Callable[[Any], Any], x: Any) -> Any:
    return f(x)


def ap(bf: BehaviorLike, b: BehaviorLike) -> Behavior:
    """FRP's ``$*``: at every tick apply the function ``bf`` holds to ``b``'s value.

    >>> from functools import partial
    >>> from frob_spec import ap, lift, sensor, sample
    >>> add3 = lambda x, y, z: x + y + z
    >>> curried = lift(lambda x, y: partial(add3, x, y), sensor("a"), sensor("b"))
    >>> sample(ap(curried, sensor("c")), a=[1, 1], b=[10, 20], c=[100, 200])
    [111, 221]
    """
    loc = caller_loc()
    return Behavior("lift", (as_behavior(bf, loc), as_behavior(b, loc)), (_apply, "$*"), loc)


def if_b(cond: BehaviorLike, then: BehaviorLike, else_: BehaviorLike) -> Behavior:
    """Pointwise conditional (FRP's ``ifZ``): ``then`` where ``cond`` holds, else ``else_``.

    Both branches are sampled at every tick, so stateful behaviors inside them
    keep time whichever branch is chosen.

    >>> from frob_spec import if_b, sensor, sample
    >>> x = sensor("x")
    >>> sample(if_b(x > 1, x, 0), x=[0, 1, 2, 3])
    [0, 0, 2, 3]
    """
    loc = caller_loc()
    return Behavior("if", (as_behavior(cond, loc), as_behavior(then, loc), as_behavior(else_, loc)),
                    None, loc)


def pair(a: BehaviorLike, b: BehaviorLike) -> Behavior:
    """The behavior of pairs ``(a, b)`` (FROB's ``pairZ``)."""
    return lift(_pair, a, b)


def _pair(a: Any, b: Any) -> tuple[Any, Any]:
    return (a, b)


def sensor(name: str) -> Behavior:
    """The behavior of the sensor input ``name`` (read from the robot each tick).

    Prefer the capability classes (``Odometry.heading`` ...), which also say
    which capability the spec needs; a bare name is for scripted tests.
    """
    if not isinstance(name, str) or not name:
        raise SpecError(f"a sensor needs a non-empty name, got {name!r}", caller_loc())
    return Behavior("sensor", (), name, caller_loc())


def time() -> Behavior:
    """Global time in seconds: ``tick * dt`` of the run.

    >>> from frob_spec import time, sample
    >>> sample(time(), ticks=3, dt=0.5)
    [0.0, 0.5, 1.0]
    """
    return Behavior("time", (), None, caller_loc())


def local_time() -> Behavior:
    """Seconds since this behavior was started (by its task or switch).

    It advances only while its task is active: a suspended task's clock stops.

    >>> from frob_spec import local_time, sample
    >>> sample(local_time(), ticks=3, dt=0.5)
    [0.0, 0.5, 1.0]
    """
    return Behavior("local_time", (), None, caller_loc())


def integral(b: BehaviorLike, initial: float = 0.0) -> Behavior:
    """Forward-Euler integral of ``b`` since start: ``initial + sum(b[j] * dt, j < k)``.

    >>> from frob_spec import integral, sample
    >>> sample(integral(2.0), ticks=4, dt=0.5)
    [0.0, 1.0, 2.0, 3.0]
    """
    loc = caller_loc()
    return Behavior("integral", (as_behavior(b, loc),), float(initial), loc)


def derivative(b: BehaviorLike) -> Behavior:
    """Backward difference ``(b[k] - b[k-1]) / dt``; 0 at the start tick.

    >>> from frob_spec import derivative, sensor, sample
    >>> sample(derivative(sensor("x")), x=[0, 1, 3, 6])
    [0.0, 1.0, 2.0, 3.0]
    """
    loc = caller_loc()
    return Behavior("derivative", (as_behavior(b, loc),), None, loc)


def delay(b: BehaviorLike, seconds: float, initial: Any = None) -> Behavior:
    """``b`` as it was ``seconds`` ago (rounded to whole ticks); ``initial`` before that.

    >>> from frob_spec import delay, sensor, sample
    >>> sample(delay(sensor("x"), 2, initial=0), x=[1, 2, 3, 4])
    [0, 0, 1, 2]
    """
    loc = caller_loc()
    refuse_untracked(seconds, "delay's seconds", loc)
    if not isinstance(seconds, (int, float)) or isinstance(seconds, bool) or seconds < 0 \
            or seconds != seconds or seconds == float("inf"):
        raise SpecError(f"delay needs a non-negative number of seconds, got {seconds!r}", loc)
    return Behavior("delay", (as_behavior(b, loc),), (float(seconds), initial), loc)


def recursive(f: Callable[[Behavior], BehaviorLike], initial: Any) -> Behavior:
    """A behavior defined in terms of itself (Haskell's lazy ``let b = ... b ...``).

    ``f`` receives the behavior being defined and returns its definition; inside
    it, the self-reference has the value of the previous tick (``initial`` at
    the start), which keeps the definition causal.

    >>> from frob_spec import recursive, sensor_event, sample
    >>> lbp = sensor_event("lbp")
    >>> flip = {"red": "yellow", "yellow": "green", "green": "red"}
    >>> color = recursive(lambda c: c.switch(lbp.snapshot_(c).map(flip.get)), "red")
    >>> sample(color, lbp=[None, 1, None, 1, 1])
    ['red', 'yellow', 'yellow', 'green', 'red']
    """
    loc = caller_loc()
    if not callable(f):
        raise SpecTypeError(f"recursive() needs a function of the behavior, got {f!r}", loc)
    self_ref = Behavior("self", (), None, loc)
    body = as_behavior(f(self_ref), loc)
    return Behavior("fix", (body,), (self_ref, initial), loc)


def true_b() -> Behavior:
    """The constant ``True`` behavior (FROB's ``trueZ``)."""
    return Behavior("const", (), True, caller_loc())


def false_b() -> Behavior:
    """The constant ``False`` behavior."""
    return Behavior("const", (), False, caller_loc())
