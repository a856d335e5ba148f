"""State predicates of ``always`` / ``never_`` properties, as Z3 formulas at one tick.

A predicate is a boolean behavior over the observable state. The checker knows
exactly which phases are active at a tick, so it decides
:func:`~frob_spec.properties.commanding` from the encoding: no active phase that
may write the effector means it is not written. Everything it does not track is
*free*: a sensor reading is any real number, and a value it cannot see into
(a lifted Python function of a free value, a task's status, the database, an
effector's written value) is any value at all. Free parts make a proof hold for
every value they could take, so a PROVEN stays sound; a model the solver finds
is only a candidate, which the reference semantics must reproduce before it is
called VIOLATED.

Translated exactly: constants, ``+ - * neg abs`` on numbers, the comparisons,
``& | ~``, ``if_b``, ``commanding(e)``, and ``commanded(e, d)`` when nothing
can write ``e`` (it is then ``d``).
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import z3

from checker.encode import Active, Encoding
from frob_spec.behavior import Behavior
from frob_spec.capabilities import input_range

__all__ = ["Translation", "translate", "active_at"]

_FREE = object()  # a value the checker does not track

_ARITH: dict[str, Callable[[Any, Any], Any]] = {"+": operator.add, "-": operator.sub,
                                               "*": operator.mul}
_CMP: dict[str, Callable[[Any, Any], Any]] = {"<": operator.lt, "<=": operator.le,
                                             ">": operator.gt, ">=": operator.ge,
                                             "==": operator.eq, "!=": operator.ne}


@dataclass
class Translation:
    """The formula of a predicate at tick ``at``, and the free readings it introduced."""

    formula: z3.BoolRef
    sensors: dict[str, z3.ArithRef] = field(default_factory=dict)  # name -> its reading
    free: list[str] = field(default_factory=list)  # what was taken as any value, for reasons
    # each reading within its declared range (frob_spec.capabilities.input_range, which the
    # evaluator holds every reading to): no witness asks for a reading no run can have
    ranges: list[z3.BoolRef] = field(default_factory=list)


def active_at(a: Active, at: z3.ArithRef) -> z3.BoolRef:
    """The occurrence claims its effectors on tick ``at``."""
    if a.stop is None:
        return a.start <= at
    return z3.And(a.start <= at, at < a.stop)


class _Tr:
    def __init__(self, enc: Encoding, at: z3.ArithRef, tag: str) -> None:
        self.enc, self.at, self.tag = enc, at, tag
        self.out = Translation(z3.BoolVal(True))
        self.n = 0

    def fresh_bool(self, why: str) -> z3.BoolRef:
        self.n += 1
        self.out.free.append(why)
        return z3.Bool(f"{self.tag}!free{self.n}")

    def writers(self, effector: str) -> list[Active]:
        return [a for a in self.enc.actives if effector in a.item.effectors]

    def value(self, b: Any) -> Any:
        """A Python constant, a z3 Bool / Real expression, or _FREE."""
        if not isinstance(b, Behavior):
            return _FREE
        op = b.op
        if op == "const":
            x = b.data
            return x if isinstance(x, (bool, int, float, str, type(None))) else _FREE
        if op == "sensor":
            name = str(b.data)
            if name not in self.out.sensors:
                v = self.out.sensors[name] = z3.Real(f"{self.tag}!{name}")
                declared = input_range(name)
                if declared is not None:
                    lo, hi = declared
                    self.out.ranges += [v >= lo] if math.isinf(hi) else [v >= lo, v <= hi]
            return self.out.sensors[name]
        if op == "commanding":
            ws = self.writers(str(b.data))
            if not ws:
                return False
            # a writer that is active may or may not write on this tick (an event
            # controller writes only when its event occurs): any value, unless none is active
            return z3.And(z3.Or(*[active_at(a, self.at) for a in ws]),
                          self.fresh_bool(f"whether {b.data} is written"))
        if op == "commanded":
            name, default = b.data
            if not self.writers(name):
                return default if isinstance(default, (bool, int, float, str, type(None))) \
                    else _FREE
            self.out.free.append(f"the value written to {name}")
            return _FREE
        if op == "if":
            c, x, y = (self.value(a) for a in b.args)
            return self.ite(c, x, y)
        if op == "lift":
            return self.lift(b)
        self.out.free.append(f"{op} behaviors")
        return _FREE

    def ite(self, c: Any, x: Any, y: Any) -> Any:
        if isinstance(c, bool):
            return x if c else y
        cb = self.boolean(c)
        if cb is None:
            return _FREE
        if isinstance(x, bool) or isinstance(y, bool) or z3.is_bool(_z(x)) or z3.is_bool(_z(y)):
            bx, by = self.boolean(x), self.boolean(y)
            return _FREE if bx is None or by is None else z3.If(cb, bx, by)
        rx, ry = _real(x), _real(y)
        return _FREE if rx is None or ry is None else z3.If(cb, rx, ry)

    def boolean(self, v: Any) -> z3.BoolRef | None:
        if isinstance(v, bool):
            return z3.BoolVal(v)
        if isinstance(v, z3.BoolRef):
            return v
        return None

    def lift(self, b: Behavior) -> Any:
        fn, name = b.data
        args = [self.value(a) for a in b.args]
        if all(not isinstance(a, z3.ExprRef) and a is not _FREE for a in args):
            try:
                return fn(*args)  # a function of constants is a constant
            except Exception:
                return _FREE
        if name in ("&", "|", "~"):
            bs = [self.boolean(a) if a is not _FREE else self.fresh_bool(f"an operand of {name}")
                  for a in args]
            if any(x is None for x in bs):
                return _FREE
            if name == "~":
                return z3.Not(bs[0])
            return z3.And(bs[0], bs[1]) if name == "&" else z3.Or(bs[0], bs[1])
        if name in _ARITH or name in ("neg", "abs"):
            got = [_real(a) for a in args]
            rs = [r for r in got if r is not None]
            if len(rs) != len(got):
                return _FREE
            if name == "neg":
                return -rs[0]
            if name == "abs":
                return z3.If(rs[0] >= 0, rs[0], -rs[0])
            return _ARITH[name](rs[0], rs[1])
        if name in _CMP:
            x, y = args
            if name in ("==", "!=") and (isinstance(x, (bool, z3.BoolRef))
                                         and isinstance(y, (bool, z3.BoolRef))):
                bx, by = self.boolean(x), self.boolean(y)
                assert bx is not None and by is not None
                return bx == by if name == "==" else bx != by
            rx, ry = _real(x), _real(y)
            if rx is None or ry is None:
                return _FREE
            return _CMP[name](rx, ry)
        self.out.free.append(f"the function {name}")
        return _FREE


def _z(x: Any) -> Any:
    return x if isinstance(x, z3.ExprRef) else None


def _real(x: Any) -> z3.ArithRef | None:
    if isinstance(x, bool) or x is _FREE or x is None or isinstance(x, str):
        return None
    if isinstance(x, (int, float)):
        return z3.RealVal(x)
    if isinstance(x, z3.ArithRef):
        return x
    return None


def translate(predicate: Behavior, enc: Encoding, at: z3.ArithRef, tag: str) -> Translation:
    """``predicate`` at tick ``at`` of alternative ``enc``; free parts become fresh variables."""
    tr = _Tr(enc, at, tag)
    v = tr.value(predicate)
    if v is _FREE:
        f = tr.fresh_bool("the predicate as a whole")
    else:
        got = tr.boolean(v)
        if got is None:
            got = tr.fresh_bool("a predicate that is not boolean")
        f = got
    tr.out.formula = f
    return tr.out
