"""The grammar of the differential harness: random specs over the whole DSL, as plain data.

A spec is drawn as a :class:`SpecTerm`: nested tuples ``(op, field, ...)`` for its task,
its task generator functions, its assumptions and its properties. Terms print readably,
shrink structurally (:mod:`checker.difftest.shrink`) and render to a spec module of
ordinary Python (:mod:`checker.difftest.render`), one DSL construct per source line, so
that the cross-check maps every active task to its own phase.

Every choice goes through a :class:`Chooser`: :class:`RandomChooser` (a seed, for the soak)
or the hypothesis chooser of :mod:`checker.difftest.strategies` (for shrinking). Options are
ordered simplest first, so a shrinking chooser (smaller numbers) gives simpler specs.

The sorts: tasks ``T``, events ``E``, behaviors ``B`` (numeric ``n`` or boolean ``b``),
controllers ``C``, generator statements ``S`` and the plain Python expressions ``X`` a user
writes around task results inside generators (arithmetic, ``int()`` / ``float()`` /
``range()``, comparisons, ``is None``, containers, and reads of the value itself:
``isinstance`` / ``type() is`` / ``str()`` / ``repr()`` / f-strings / ``is`` a constant).
A task's result has a type (``num``, ``str``, ``opt`` (num or None), ``to:<t>``
(``TIMED_OUT`` or t), ``pair``, ``list``, ``any``) so that the Python drawn around it runs
in the evaluator without a type error.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, TypeVar

__all__ = [
    "DT", "BOUND", "EVENTS", "SENSORS", "TOPICS", "NAMED", "SPAWNED", "KEYS", "EXCEPTIONS",
    "Term", "SpecTerm", "Chooser", "RandomChooser", "draw_spec", "event_names", "sensor_names",
    "timer_ticks", "VALUES",
]

DT = 0.01
BOUND = 160
"""Ticks every evaluator run is observed for (events are drawn within it)."""

EVENTS: dict[str, str] = {"e1": "num", "e2": "num", "key": "str", "bumped": "num",
                          "stuck": "any", "lost_target": "any", "lost_object": "any"}
"""The environment events a spec may wait for, with the type of their values."""

VALUES: dict[str, tuple[Any, ...]] = {"num": (0, 1, 2, 3), "str": ("a", "q"), "any": (True,)}
"""The values an environment event carries, by its type."""

SENSORS: dict[str, tuple[Any, ...]] = {"x": (0, 1, 2, 3), "front": (0.5, 1.5, 3.0),
                                       "battery": (0.2, 0.9), "heading": (0.0, 90.0),
                                       "diameter": (0.4,), "ball": (None, (1.0, 0.0))}
"""The sensor behaviors a spec may read, with the readings the environment gives them
(``ball``, None while none is seen, is only snapshotted, never computed with)."""

TOPICS = ("t1", "t2")
NAMED = ("n1", "n2")
SPAWNED = ("s1", "s2")
KEYS = ("k1",)
EXCEPTIONS = ("Oops", "Lost")

Term = tuple[Any, ...]

T = TypeVar("T")


class Chooser(Protocol):
    """Where a grammar's choices come from; smaller numbers are simpler."""

    def int(self, lo: int, hi: int) -> int: ...


class RandomChooser:
    """Choices from a seeded :class:`random.Random` (the soak's source)."""

    def __init__(self, seed: int | str) -> None:
        self.rng = random.Random(seed)

    def int(self, lo: int, hi: int) -> int:
        return self.rng.randint(lo, hi)


def _pick(ch: Chooser, options: Sequence[T]) -> T:
    return options[ch.int(0, len(options) - 1)]


def _weighted(ch: Chooser, options: Sequence[tuple[int, T]]) -> T:
    """One option, with the given weights; index 0 (the simplest) is where shrinking goes."""
    total = sum(w for w, _ in options)
    k = ch.int(0, total - 1)
    for w, x in options:
        if k < w:
            return x
        k -= w
    raise AssertionError("unreachable")


def _flag(ch: Chooser, percent: int) -> bool:
    """True with ``percent`` % chance; shrinks to False."""
    return ch.int(0, 99) >= 100 - percent


@dataclass(frozen=True)
class SpecTerm:
    """A generated spec: its task, task functions, assumptions, properties and robot."""

    task: Term
    defs: tuple[Term, ...] = ()
    assumptions: tuple[Term, ...] = ()
    properties: tuple[Term, ...] = ()
    robot: bool = False
    messages: bool = False  # the robot has Messages: messages may also come from outside

    def __repr__(self) -> str:
        parts = [f"task={self.task!r}"]
        if self.defs:
            parts.append(f"defs={self.defs!r}")
        if self.assumptions:
            parts.append(f"assumptions={self.assumptions!r}")
        if self.properties:
            parts.append(f"properties={self.properties!r}")
        if self.robot:
            parts.append("robot=True")
        if self.messages:
            parts.append("messages=True")
        return f"SpecTerm({', '.join(parts)})"


# -- types of task results ------------------------------------------------------------------

def _join(a: str, b: str) -> str:
    if a == b:
        return a
    if {a, b} <= {"num", "opt", "none"}:
        return "opt"
    return "any"


def _refine_none(t: str) -> str:
    """The type in the branch where the value ``is not None``."""
    return "num" if t == "opt" else t


# -- the drawing state --------------------------------------------------------------------------

@dataclass
class _Draw:
    ch: Chooser
    leaves: int = 9  # task leaves left to draw
    # what the task state holds in this spec, fixed by the first state construct drawn:
    # numbers ("num": set_state's add / put, the state behavior) or a dict ("dict": its key
    # put or counted up, read, changed in place), never both (a run would stop with a type
    # error, which no spec a user writes on purpose does)
    state_style: str | None = None
    defs: list[Term] = field(default_factory=list)
    names_used: set[str] = field(default_factory=set)
    gen_depth: int = 0
    # environment events seen only through a filter or once: an assumption on the event
    # need not hold of the waits on them, so the assumptions lean to these
    filtered: set[str] = field(default_factory=set)

    # -- numbers -----------------------------------------------------------------------------
    def ticks(self, lo: int = 1, hi: int = 30) -> int:
        # timers often share a length, so their ends and events tie on one tick
        return _weighted(self.ch, [(3, _pick(self.ch, (5, 10, 20))), (2, self.ch.int(lo, hi))])

    # -- behaviors ----------------------------------------------------------------------------
    def num_b(self, depth: int = 0) -> Term:
        ch = self.ch
        leaves: list[tuple[int, Term]] = [
            (6, ("sens", "x")), (3, ("const", ch.int(0, 3))), (2, ("sens", "front")),
            (1, ("sens", "battery")), (1, ("sens", "heading")), (1, ("sens", "diameter")),
            (1, ("lift0", ch.int(0, 2))), (1, ("time",)), (1, ("ltime",)), (1, ("dbb", "k1")),
            (1, ("statenum",)), (1, ("cmded",)), (1, ("asb", ch.int(0, 2))),
        ]
        if depth >= 2:
            return self._num_leaf(leaves)
        return self._num_b_composite(depth, leaves)

    def _num_leaf(self, leaves: list[tuple[int, Term]]) -> Term:
        leaf = _weighted(self.ch, leaves)
        if leaf == ("statenum",):  # the state as a number: only where it holds numbers
            if self.state_style is None:
                self.state_style = "num"
            if self.state_style != "num":
                return ("const", 0)
        return leaf

    def _num_b_composite(self, depth: int, leaves: list[tuple[int, Term]]) -> Term:
        ch = self.ch
        kind = _weighted(ch, [
            (12, "leaf"), (2, "bin"), (1, "bin2"), (1, "neg"), (1, "abs"), (2, "lift"),
            (1, "lift2"), (1, "lift3"), (1, "lift4"), (1, "ap"), (1, "ifb"), (1, "integral"),
            (1, "deriv"), (1, "delay"), (1, "step"), (1, "stepacc"), (1, "btill"),
            (1, "bswitch"), (1, "rec"), (1, "pairidx")])
        sub = lambda: self.num_b(depth + 1)
        if kind == "leaf":
            return self._num_leaf(leaves)
        if kind == "bin":
            return ("bin", _pick(ch, ("+", "-", "*")), sub(), ch.int(0, 2))
        if kind == "bin2":
            return ("bin2", _pick(ch, ("+", "*")), sub(), sub())
        if kind in ("neg", "abs", "integral", "deriv"):
            return (kind, sub())
        if kind == "lift":
            return ("lift", _pick(ch, ("lift", "lift1")), sub())
        if kind == "lift2":
            return ("lift2", sub(), sub())
        if kind == "lift3":
            return ("lift3", sub(), sub(), sub())
        if kind == "lift4":
            return ("lift4", sub(), sub(), sub(), sub())
        if kind == "ap":
            return ("ap", sub(), sub())
        if kind == "ifb":
            return ("ifb", self.bool_b(depth + 1), sub(), sub())
        if kind == "delay":
            return ("delay", sub(), ch.int(0, 5))
        if kind == "step":
            return ("step", _pick(ch, ("step", "hold")), ch.int(0, 2), self.event("num", 2))
        if kind == "stepacc":
            return ("stepacc", self.event("any", 2))
        if kind in ("btill", "bswitch"):
            return (kind, _pick(ch, ("fn", "method")), sub(), self.event("any", 2), ch.int(0, 3))
        if kind == "rec":
            return ("rec", self.event("any", 2))
        return ("pairidx", sub(), sub())

    def bool_b(self, depth: int = 0) -> Term:
        ch = self.ch
        kind = _weighted(ch, [(8, "cmp"), (1, "true"), (1, "false"), (1, "isrun"), (1, "status"),
                              (2, "cmding"), (1, "band"), (1, "bor"), (1, "bnot")]
                         if depth < 2 else [(8, "cmp"), (1, "true"), (1, "false"), (1, "isrun"),
                                            (2, "cmding")])
        if kind == "cmp":
            return ("cmp", _pick(ch, (">", "<", ">=", "<=", "==", "!=")), self.num_b(depth + 1),
                    ch.int(0, 3))
        if kind in ("true", "false"):
            return (kind,)
        if kind == "isrun":
            return ("isrun", _pick(ch, (*SPAWNED, *NAMED)))
        if kind == "status":
            return ("status", _pick(ch, (*SPAWNED, *NAMED)),
                    _pick(ch, ("running", "done", "suspended", "terminated")))
        if kind == "cmding":
            return ("cmding", _pick(ch, ("WHEELS", "SPEED", "HEADING", "SPEAKER", "BUZZER")))
        if kind == "bnot":
            return ("bnot", self.bool_b(depth + 1))
        return (kind, self.bool_b(depth + 1), self.bool_b(depth + 1))

    # -- events -------------------------------------------------------------------------------
    def event(self, want: str = "any", depth: int = 0) -> Term:
        """An event whose value has type ``want`` (``any``: whatever it is)."""
        return self.event_t(want, depth)[0]

    def event_t(self, want: str = "any", depth: int = 0) -> tuple[Term, str]:
        ch = self.ch
        base: list[tuple[int, str]] = [(8, "ev"), (1, "never"), (3, "after"), (1, "every"),
                                       (2, "when"), (1, "holds"), (2, "msg")]
        if depth < 2:
            base += [(3, "filter"), (2, "emap"), (2, "tag"), (2, "once"), (2, "bar"),
                     (1, "merge"), (1, "mergew"), (1, "snap"), (1, "snap_"), (1, "clk"),
                     (1, "lifte"), (1, "eplus")]
        for _ in range(20):
            kind = _weighted(ch, base)
            got = self._event_kind(kind, want, depth)
            if got is not None:
                return got
        return ("ev", "e1"), "num"

    def _event_kind(self, kind: str, want: str, depth: int) -> tuple[Term, str] | None:
        ch = self.ch

        def ok(ty: str) -> bool:
            return want == "any" or ty == want

        if kind == "ev":
            names = [e for e, ty in EVENTS.items() if ok(ty)]
            if not names:
                return None
            weight = {"e1": 6, "e2": 3, "key": 2}
            name = _weighted(ch, [(weight.get(n, 1), n) for n in names])
            return ("ev", name), EVENTS[name]
        if kind == "never":
            return ("never",), want if want != "any" else "any"
        if kind == "after":
            return (("after", self.ticks()), "any") if ok("any") else None
        if kind == "every":
            return (("every", self.ticks(2, 15)), "num") if ok("num") else None
        if kind in ("when", "holds"):
            return ((kind, self.bool_b(1)), "any") if ok("any") else None
        if kind == "msg":
            return (("msg", _pick(ch, TOPICS)), "num") if ok("num") else None
        if kind == "filter":
            inner, ty = self.event_t(want, depth + 1)
            if inner[0] == "ev":
                self.filtered.add(inner[1])
            return ("filter", inner, self._pred(ty)), ty
        if kind == "emap":
            inner, ty = self.event_t("any", depth + 1)
            f, out = self._efn(ty, want)
            return (("emap", inner, f), out) if f is not None else None
        if kind == "tag":
            inner, _ = self.event_t("any", depth + 1)
            if want == "str":
                return ("tag", inner, repr(_pick(ch, VALUES["str"]))), "str"
            return ("tag", inner, str(ch.int(0, 3))), "num"
        if kind == "once":
            inner, ty = self.event_t(want, depth + 1)
            if inner[0] == "ev":
                self.filtered.add(inner[1])
            return ("once", inner), ty
        if kind == "bar":
            a, ta = self.event_t(want, depth + 1)
            b, tb = self.event_t(want, depth + 1)
            return ("bar", a, b), _join(ta, tb) if ta != tb else ta
        if kind == "merge":
            a, ta = self.event_t(want, depth + 1)
            b, tb = self.event_t(want, depth + 1)
            return ("merge", a, b), ta if ta == tb else "any"
        if kind == "mergew":
            if not ok("num"):
                return None
            a, _ = self.event_t("num", depth + 1)
            b, _ = self.event_t("num", depth + 1)
            return ("mergew", a, b), "num"
        if kind == "snap":
            if not ok("pair"):
                return None
            inner, _ = self.event_t("any", depth + 1)
            return ("snap", inner, self.num_b(1)), "pair"
        if kind == "snap_":
            if not ok("num"):
                return None
            inner, _ = self.event_t("any", depth + 1)
            return ("snap_", inner, self.num_b(1)), "num"
        if kind == "clk":
            return (("clk", self.num_b(1)), "num") if ok("num") else None
        if kind in ("lifte", "eplus"):
            return ((kind, self.num_b(1), self.num_b(1)), "num") if ok("num") else None
        raise AssertionError(kind)

    def _pred(self, ty: str) -> str:
        ch = self.ch
        if ty == "num":
            return _pick(ch, ("lambda v: v > 1", "lambda v: v == 2", "lambda v: v % 2 == 0",
                              "lambda v: v != 0"))
        if ty == "str":
            return _pick(ch, ('lambda k: k == "q"', 'lambda k: k != "q"'))
        return _pick(ch, ("lambda _: True", "lambda v: v is not None"))

    def _efn(self, ty: str, want: str) -> tuple[str | None, str]:
        ch = self.ch
        if ty == "num" and want in ("num", "any"):
            return _pick(ch, ("lambda v: v * 2", "lambda v: v + 1", "lambda v: v % 2")), "num"
        if ty == "str" and want in ("str", "any"):
            return _pick(ch, ("lambda k: k.upper()", "lambda k: k + k")), "str"
        if want in ("num", "any"):
            return "lambda _: 1", "num"
        if want == "str":
            return 'lambda _: "q"', "str"
        return None, "any"

    # -- controllers -----------------------------------------------------------------------------
    def controller(self, depth: int = 0) -> Term:
        ch = self.ch
        kinds: list[tuple[int, str]] = [(6, "wheels"), (3, "speed"), (3, "heading"), (1, "buzzer"),
                                        (1, "none"), (1, "raw")]
        if depth < 1:
            kinds += [(1, "plus"), (1, "subsumes"), (1, "situ"), (1, "vote"), (1, "decl")]
        kind = _weighted(ch, kinds)
        if kind == "wheels":
            return ("wheels", self.num_b(1) if _flag(ch, 30) else None)
        if kind in ("speed", "heading"):
            return (kind, self.num_b(1) if _flag(ch, 40) else None)
        if kind == "buzzer":
            return ("buzzer", self.event("any", 1))
        if kind == "none":
            return ("none",)
        if kind == "raw":
            return ("raw", _pick(ch, ("SPEAKER", "CAMERA", "GRIPPER")))
        if kind == "plus":  # two controllers of disjoint effectors
            return ("plus", ("speed", None), ("heading", self.num_b(1) if _flag(ch, 30) else None))
        if kind == "subsumes":
            return ("subsumes", _pick(ch, ("controller", "value")), self._arbitrable(),
                    self._arbitrable(), self.num_b(1), self.num_b(1))
        if kind == "situ":
            return ("situ", self.bool_b(1), self._arbitrable(), self.bool_b(1), self._arbitrable())
        if kind == "vote":
            return ("vote", self.num_b(1))
        return ("decl", self.controller(depth + 1))

    def _arbitrable(self) -> Term:
        """A controller commanded by behaviors (arbitration refuses event commands)."""
        return _pick(self.ch, (("wheels", None), ("speed", None), ("heading", None)))

    # -- tasks ----------------------------------------------------------------------------------
    def task(self, depth: int = 0) -> tuple[Term, str]:
        """A task and the type of its result."""
        ch = self.ch
        leaf_kinds: list[tuple[int, str]] = [
            (10, "drive"), (8, "wait"), (2, "mk"), (2, "mkc"), (1, "pure"), (2, "snapnow"),
            (2, "cmd"), (3, "send"), (3, "recv"), (1, "getstate"), (1, "setstate"),
            (1, "setkey"), (1, "getkey"), (1, "mutkey"), (1, "snapball"),
            (1, "dbset"), (1, "dbupd"), (2, "signal"), (1, "fail"), (1, "run")]
        comb_kinds: list[tuple[int, str]] = [
            (5, "race"), (4, "both"), (2, "par"), (3, "then"), (3, "limit"), (3, "till"),
            (1, "tillb"), (1, "parobs"), (2, "repeat"), (2, "forever"), (1, "periodic"),
            (1, "scope"), (2, "spawn"), (2, "named"), (1, "catch"), (1, "maintain"),
            (1, "tmap"), (1, "bmap"), (1, "tsnap"), (1, "tsnapb"), (2, "gsnap"), (6, "gen"),
            (6, "pairup")]
        if self.leaves <= 1 or depth >= 4:
            kind = _weighted(ch, leaf_kinds)
        else:
            kind = _weighted(ch, [(w * 3, k) for w, k in leaf_kinds] +
                             [(w * 5, k) for w, k in comb_kinds])
        if any(k == kind for _, k in leaf_kinds):
            self.leaves -= 1
            return self._leaf(kind)
        return self._comb(kind, depth)

    def _state_kind(self, kind: str) -> str:
        """``kind`` as the spec's state style has it (the first one drawn fixes the style)."""
        style = "dict" if kind in ("setkey", "getkey", "mutkey") else "num"
        if self.state_style is None:
            self.state_style = style
        if style == self.state_style:
            return kind
        return {"setkey": "setstate", "getkey": "getstate", "mutkey": "setstate",
                "setstate": "setkey", "getstate": "getkey"}[kind]

    def _leaf(self, kind: str) -> tuple[Term, str]:
        ch = self.ch
        if kind in ("getstate", "setstate", "setkey", "getkey", "mutkey"):
            kind = self._state_kind(kind)
        if kind == "drive":
            return ("drive", self.controller(), self.ticks(),
                    _weighted(ch, [(4, "lift_t"), (1, "as_task"), (1, "method")])), "any"
        if kind == "run":
            return ("run", self.controller()), "none"
        if kind == "wait":
            e, ty = self.event_t("any")
            return ("wait", e), ty
        if kind == "mk":
            e, ty = self.event_t("any")
            return ("mk", self.controller(), e), ty
        if kind == "mkc":  # with a declared contract: [lo, hi] ticks, hi None for no bound
            e, ty = self.event_t("any")
            lo = _pick(ch, (0, 0, self.ticks()))
            hi = None if _flag(ch, 25) else lo + self.ticks()
            return ("mkc", self.controller(), e, lo, hi), ty
        if kind == "pure":
            return ("pure", ch.int(0, 3)), "num"
        if kind == "snapnow":
            return ("snapnow", self.num_b(1)), "num"
        if kind == "cmd":
            return ("cmd", _pick(ch, ("wheels", "speed", "camera", "grasp", "ungrasp", "say",
                                      "beep"))), "none"
        if kind == "send":
            if _flag(ch, 10):  # on a topic read from data
                return ("send_db", _pick(ch, TOPICS), ch.int(0, 3)), "none"
            return ("send", _pick(ch, TOPICS), ch.int(0, 3)), "none"
        if kind == "recv":
            return ("recv", _weighted(ch, [(6, TOPICS[0]), (3, TOPICS[1]), (1, None)])), "num"
        if kind == "getstate":
            return ("getstate",), "opt"
        if kind == "setstate":
            return ("setstate", _pick(ch, ("add", "put")), ch.int(0, 3)), "none"
        if kind == "setkey":  # a dict state: one key put or counted up
            return ("setkey", _pick(ch, ("add", "put")), ch.int(0, 3)), "none"
        if kind == "getkey":
            return ("getkey",), "opt"
        if kind == "mutkey":  # the state changed in place, through what a read gave
            return ("mutkey", ch.int(0, 3)), "none"
        if kind == "snapball":
            return ("snapball",), "optpair"
        if kind == "dbset":
            return ("dbset", "k1", ch.int(0, 3)), "none"
        if kind == "dbupd":
            return ("dbupd", "k1", ch.int(1, 2)), "none"
        if kind == "signal":
            what = _pick(ch, ("interrupt", "resume", "terminate"))
            pool = SPAWNED + NAMED if what == "terminate" else NAMED
            # the name read from data half the time
            return (_pick(ch, ("signal", "signal_db")), what, _pick(ch, pool)), "none"
        if kind == "fail":
            return ("fail", _pick(ch, EXCEPTIONS)), "any"
        raise AssertionError(kind)

    def _comb(self, kind: str, depth: int) -> tuple[Term, str]:
        ch = self.ch
        sub = lambda: self.task(depth + 1)
        if kind == "race":
            (a, ta), (b, tb) = sub(), sub()
            style = _weighted(ch, [(3, "race"), (2, "or"), (1, "race3")])
            if style == "race3":
                c, tc = sub()
                return ("race", "race", (a, b, c)), _join(_join(ta, tb), tc)
            return ("race", style, (a, b)), _join(ta, tb)
        if kind == "both":
            (a, _), (b, _) = sub(), sub()
            return ("both", _pick(ch, ("both", "and")), a, b), "pair"
        if kind == "par":  # N-ary parallel, of one task too
            kids = tuple(sub()[0] for _ in range(_weighted(ch, [(1, 1), (4, 2), (3, 3), (2, 4)])))
            return ("par", kids), "pair" if len(kids) == 2 else "list"
        if kind == "then":
            (a, _), (b, tb) = sub(), sub()
            return ("then", a, b), tb
        if kind == "limit":
            a, ta = sub()
            style = _pick(ch, ("time_limit", "time_limit_", "method"))
            return ("limit", style, self.ticks(), a), ("none" if style == "time_limit_"
                                                       else f"to:{ta}")
        if kind == "till":
            a, _ = sub()
            return ("till", a, self.event("any")), "any"
        if kind == "tillb":
            a, _ = sub()
            return ("tillb", a, _pick(ch, ("any", "wheels", "none"))), "any"
        if kind == "parobs":
            (a, _), (b, _) = sub(), sub()
            return ("parobs", a, b, _pick(ch, ("any", "wheels"))), "pair"
        if kind == "repeat":
            a, _ = sub()
            return ("repeat", ch.int(0, 3), a), "list"
        if kind == "forever":
            a, _ = sub()
            return ("forever", a), "none"
        if kind == "periodic":  # a body longer than the period is cut, one shorter idles
            a, _ = sub()
            return ("periodic", self.ticks(), a), "none"
        if kind == "scope":
            a, ta = sub()
            return ("scope", a), ta
        if kind == "spawn":
            a, _ = sub()
            return ("spawn", _pick(ch, SPAWNED), a), "none"
        if kind == "named":
            a, ta = sub()
            on_int = sub()[0] if _flag(ch, 40) else None
            on_res = sub()[0] if _flag(ch, 30) else None
            return ("named", _pick(ch, NAMED), a, on_int, on_res, _pick(ch, (1, 0))), ta
        if kind == "catch":
            (a, ta), (h, th) = sub(), sub()
            return ("catch", a, _pick(ch, EXCEPTIONS), h), _join(ta, th)
        if kind == "maintain":
            (r, _), (a, ta) = sub(), sub()
            return ("maintain", self.bool_b(1), r, a), ta
        if kind == "tmap":
            a, ta = sub()
            f = _pick(ch, ("lambda _: 1", "lambda v: (v, v)", "lambda v: v"))
            return ("tmap", a, f), {"lambda _: 1": "num", "lambda v: (v, v)": "pair"}.get(f, ta)
        if kind == "bmap":
            a, ta = sub()
            return ("bmap", a, _pick(ch, ("same", "none", "speed"))), ta
        if kind == "tsnap":
            a, _ = sub()
            return ("tsnap", a, self.num_b(1)), "pair"
        if kind == "gsnap":
            return self._gsnap(depth), "num"
        if kind == "tsnapb":  # the reading may be None: the pair's second part
            a, _ = sub()
            return ("tsnapb", a), "pair"
        if kind == "pairup":
            return self._pairup(depth)
        if kind == "gen":
            return self.gen_call(depth)
        raise AssertionError(kind)

    def _gsnap(self, depth: int) -> Term:
        """A reading snapshotted on the tick a condition on it held (the checker bounds it
        by the condition): an event's snapshot waited for, or a task's cut off by it."""
        ch = self.ch
        sensor = _pick(ch, ("x", "front"))
        guard: Term = ("cmp", _pick(ch, (">", "<", ">=", "<=", "==")), ("sens", sensor),
                       ch.int(0, 3))
        if _flag(ch, 30):
            guard = (_pick(ch, ("band", "bor")), guard,
                     ("cmp", _pick(ch, (">", "<", ">=", "<=")), ("sens", sensor), ch.int(0, 3)))
        inner = self.task(depth + 1)[0] if _flag(ch, 50) else None
        return ("gsnap", sensor, guard, inner)

    def _pairup(self, depth: int) -> tuple[Term, str]:
        """A task and a sibling that acts on it by name or topic (interrupt / resume a named
        task, terminate a spawned one, send what the other receives), in either order."""
        ch = self.ch
        sub = lambda: self.task(depth + 1)
        what = _pick(ch, ("named", "spawn", "message", "state"))
        steps: list[Term] = []
        signals: list[Term]
        if what == "named":
            name = _pick(ch, NAMED)
            body = self._observable(depth)  # a signal that lands while it runs shows
            on_int = sub()[0] if _flag(ch, 40) else None
            on_res = sub()[0] if _flag(ch, 25) else None
            target: Term = ("named", name, body, on_int, on_res, _pick(ch, (1, 0)))
            if _flag(ch, 50):  # what follows it shows when a terminate ended it
                target = ("gen_seq", (target, self._observable(depth)))
            # a supervisor: interrupt, resume and terminate in any order, some repeated
            signals = [("signal", _pick(ch, ("interrupt", "resume", "terminate")), name)
                       for _ in range(ch.int(1, 3))]
            if _flag(ch, 50):
                signals = [("signal", "interrupt", name), ("signal", "resume", name)]
            elif _flag(ch, 40):
                signals = [(_pick(ch, ("signal", "signal_db")), "terminate", name)]
        elif what == "spawn":
            name = _pick(ch, SPAWNED)
            body, _ = sub()
            target = ("gen_seq", (("spawn", name, body), sub()[0]))
            signals = [(_pick(ch, ("signal", "signal_db")), "terminate", name)]
        elif what == "state":
            # a write of the task state beside a read that branches on it: which way the
            # read goes shows whether the write came first
            # (most often the write comes first, and the way it sends the read drives)
            put, get = self._state_kind("setstate"), self._state_kind("getstate")
            k = ch.int(0, 3)
            name = f"g{len(self.defs)}"
            write_at = self.ticks(1, 10)
            read_at = write_at + self.ticks(1, 10) if _flag(ch, 70) else self.ticks()
            shows = (("yield", ("drive", self._arbitrable(), self.ticks(), "lift_t")),)
            other = (("yield", self._observable(depth)),) if _flag(ch, 50) else ()
            self.defs.append(("def", name, (
                ("yield", ("drive", ("none",), read_at, "lift_t")),
                ("bind", "v0", (get,)),
                ("if", "v0 is not None", (("if", f"v0 == {k}", shows, other),), other))))
            target = ("call", name, 0)
            signals = [("drive", ("none",), write_at, "lift_t"), (put, "put", k)]
        else:
            topic = _pick(ch, TOPICS)
            waiter = _pick(ch, (("recv", topic), ("wait", ("msg", topic))))
            # what follows it shows the tick it took the message (one already waiting: its
            # start tick)
            target = ("gen_seq", (waiter, self._observable(depth))) if _flag(ch, 50) \
                else waiter
            signals = [("send", topic, ch.int(0, 3))]
            if _flag(ch, 30):
                signals.append(("send", topic, ch.int(0, 3)))
            if _flag(ch, 25):
                # a sender that loops for ever, on the waiter's topic or one nobody hears
                # (then one round stands for all); a second take shows each send counts
                on = topic if _flag(ch, 60) else _pick(ch, [x for x in TOPICS if x != topic])
                signals = [("forever", ("gen_seq", (("drive", ("none",), self.ticks(), "lift_t"),
                                                    ("send", on, ch.int(0, 3)))))]
                if _flag(ch, 50):
                    target = ("gen_seq", (waiter, waiter, self._observable(depth)))
        # the target may start late, so the other side's signal or message can come first
        # (a terminate before the spawn, a message already waiting for the receive)
        # often the first signal or message surely comes first: the target starts late and
        # nothing delays the other side's first step
        first = _flag(ch, 40)
        left = ("gen_seq", (("drive", ("none",), self.ticks(), "lift_t"), target)) \
            if first or _flag(ch, 35) else target
        for i, s in enumerate(signals):
            if not (first and i == 0) and _flag(ch, 70):
                steps.append(("drive", ("none",), self.ticks(), "lift_t"))
            steps.append(s)
        if _flag(ch, 30):
            steps.append(sub()[0])
        right: Term = ("gen_seq", tuple(steps))
        pair = (right, left) if _flag(ch, 30) else (left, right)
        return ("both", "both", *pair), "pair"

    def _observable(self, depth: int) -> Term:
        """A task whose start the run shows (a drive, half the time) or any task."""
        if _flag(self.ch, 50):
            return ("drive", self.controller(), self.ticks(), "lift_t")
        return self.task(depth + 1)[0]

    # -- task generator functions -----------------------------------------------------------------
    def gen_call(self, depth: int) -> tuple[Term, str]:
        """A call of a fresh task generator function (drawn here, kept in ``defs``)."""
        ch = self.ch
        name = f"g{len(self.defs)}"
        index = len(self.defs)
        self.defs.append(("def", name, ()))  # placeholder, so a body may call itself
        self.gen_depth += 1
        body = self.stmts({"n": "num"}, name, depth + 1, top=True)
        self.gen_depth -= 1
        self.defs[index] = ("def", name, body)
        return ("call", name, ch.int(0, 3)), "opt"

    def stmts(self, env: dict[str, str], fname: str, depth: int, top: bool = False,
              in_loop: bool = False) -> tuple[Term, ...]:
        ch = self.ch
        out: list[Term] = []
        count = ch.int(1, 4 if top else 2)
        env = dict(env)
        for _ in range(count):
            s = self.stmt(env, fname, depth, in_loop)
            out.append(s)
        if top:
            nums = [v for v, t in env.items() if t == "num"]
            ending = _weighted(ch, [(4, "none"), (3, "value"), (2, "tail"), (1, "call")])
            if ending == "value" and nums:
                out.append(("return", self.num_expr(env)))
            elif ending == "tail":
                # a tail call of itself: with a counter that runs down, or the same call
                if _flag(ch, 60):
                    out.append(("if", "n > 0", (("tail", fname, "n - 1"),), ()))
                else:
                    out.append(("tail", fname, "n"))
            elif ending == "call" and self.leaves > 0 and self.gen_depth < 2:
                callee, _ = self.gen_call(depth + 1)
                out.append(("tail", callee[1], str(callee[2])))
        return tuple(out)

    def stmt(self, env: dict[str, str], fname: str, depth: int, in_loop: bool) -> Term:
        ch = self.ch
        var = f"v{sum(1 for k in env if k.startswith('v'))}"
        kinds: list[tuple[int, str]] = [(6, "bind"), (4, "yield"), (2, "assign"), (3, "if"),
                                        (1, "container"), (1, "timeout"), (1, "guarded")]
        if depth < 5 and self.leaves > 1:
            kinds += [(1, "for"), (1, "while"), (1, "loop"), (1, "try"), (1, "forin"),
                      (1, "popyield")]
        if in_loop:
            kinds += [(1, "break")]
        kinds += [(1, "raise")]
        kind = _weighted(ch, kinds)
        if kind == "bind":
            t, ty = self.task(depth + 1)
            env[var] = ty
            return ("bind", var, t)
        if kind == "yield":
            return ("yield", self.task(depth + 1)[0])
        if kind == "timeout":  # x = yield time_limit(s, t); if x is TIMED_OUT: ... else: ...
            t, ty = self.task(depth + 1)
            env[var] = f"to:{ty}"
            return ("bind", var, ("limit", "time_limit", self.ticks(), t))
        if kind == "assign":
            w = f"w{sum(1 for k in env if k.startswith('w'))}"
            e = self.num_expr(env)
            env[w] = "num"
            return ("assign", w, e)
        if kind == "container":
            xs = f"xs{sum(1 for k in env if k.startswith('xs'))}"
            nums = [v for v, t in env.items() if t == "num"]
            items = ", ".join([*(_pick(ch, nums) for _ in range(min(2, len(nums)))),
                               str(ch.int(0, 3))])
            style = _pick(ch, ("list", "tuple", "dict"))
            env[xs] = "container"
            return ("assign", xs, {"list": f"[{items}]", "tuple": f"({items},)",
                                   "dict": "{" + ", ".join(f"'k{i}': {x}" for i, x in
                                                           enumerate(items.split(", "))) + "}"
                                   }[style])
        if kind == "guarded":  # a guarded snapshot, then a branch on it the guard may decide
            inner = dict(env, **{var: "num"})
            test = f"{var} {_pick(ch, ('>', '<', '>=', '<=', '=='))} {ch.int(0, 3)}"
            a = self.stmts(inner, fname, depth + 1, in_loop=in_loop)
            b = self.stmts(inner, fname, depth + 1, in_loop=in_loop) if _flag(ch, 60) else ()
            if _flag(ch, 40):  # a wait as long as the reading says (timed by its interval)
                a = (("yield", ("wait", ("afterv", f"{var} / {ch.int(1, 3)} + 0.05"))), *a)
            return ("if", "True", (("bind", var, self._gsnap(depth + 1)), ("if", test, a, b)),
                    ())
        if kind == "if":
            cond, then_env, else_env = self.cond(env)
            a = self.stmts(then_env, fname, depth + 1, in_loop=in_loop)
            b = self.stmts(else_env, fname, depth + 1, in_loop=in_loop) if _flag(ch, 60) else ()
            return ("if", cond, a, b)
        if kind == "for":
            i = f"i{depth}"
            bound = self.small_count(env)
            inner = dict(env, **{i: "num"})
            return ("for", i, bound, self.stmts(inner, fname, depth + 1, in_loop=True))
        if kind == "forin":
            conts = [v for v, t in env.items() if t == "container"]
            if not conts:
                return ("yield", self.task(depth + 1)[0])
            y = f"y{depth}"
            c = _pick(ch, conts)
            return ("forin", y, c, self.stmts(dict(env, **{y: "any"}), fname, depth + 1,
                                              in_loop=True))
        if kind == "while":
            k = f"k{depth}"
            bound = self.small_count(env)
            return ("while", k, bound, self.stmts(dict(env, **{k: "num"}), fname, depth + 1,
                                                  in_loop=True))
        if kind == "popyield":
            # a loop whose yield changes a local before the pause (a pop): with 5 put back,
            # every round after the first leaves the locals as the first did yet yields
            # the other task
            xs = f"xs{sum(1 for k in env if k.startswith('xs'))}"
            env[xs] = "list"
            return ("popyield", xs, self.task(depth + 1)[0], self.task(depth + 1)[0],
                    _pick(ch, (0, 5)))
        if kind == "loop":
            body = self.stmts(dict(env), fname, depth + 1, in_loop=True)
            if not any(s[0] in ("bind", "yield") for s in body):
                # a loop that never yields is plain Python running for ever, in the
                # evaluator as in the checker: no spec to judge
                body = (*body, ("yield", self.task(depth + 1)[0]))
            # half the time it counts in the call's argument, which never comes back to a
            # value it had: the checker widens it (any number) to find the loop's cycle
            return ("loopn" if _flag(ch, 50) else "loop", body)
        if kind == "try":
            body = self.stmts(dict(env), fname, depth + 1, in_loop=in_loop)
            handler = self.stmts(dict(env), fname, depth + 1, in_loop=in_loop)
            if _flag(ch, 25):  # the exception handled raised again, after what the handler does
                handler = (*handler, ("reraise",))
            # ``except Exception`` also catches what the user's code raises of its own (and
            # must not catch a stand-in's refusal: the checker would go down a way no run
            # takes)
            return ("try", body, _pick(ch, (*EXCEPTIONS, "both", "Exception")), handler)
        if kind == "break":
            return ("break",)
        if kind == "raise":
            cond, _, _ = self.cond(env)
            return ("if", cond, (("raise", _pick(ch, EXCEPTIONS)),), ())
        raise AssertionError(kind)

    def num_expr(self, env: dict[str, str]) -> str:
        """Plain Python on tracked or untracked numbers: what a user writes around results."""
        ch = self.ch
        nums = [v for v, t in env.items() if t == "num"]
        conts = [v for v, t in env.items() if t == "container"]
        if not nums:
            return str(ch.int(0, 3))
        v = _pick(ch, nums)
        k = ch.int(1, 3)
        options = [f"{v} + {k}", f"{v} * {k}", f"int({v})", f"int(float({v}) * {k})",
                   f"abs({v} - {k})", f"max({v}, {k})", f"min({v}, {k})", f"{v} % {k + 1}",
                   f"round({v})", f"{v} // {k}"]
        if conts:
            options.append(f"len({_pick(ch, conts)})")
        return _pick(ch, options)

    def small_count(self, env: dict[str, str]) -> str:
        """A loop bound that depends on data: ``range(...)`` of a result, or a constant."""
        ch = self.ch
        nums = [v for v, t in env.items() if t == "num"]
        conts = [v for v, t in env.items() if t == "container"]
        options = [str(ch.int(0, 2))]
        if nums:
            v = _pick(ch, nums)
            options += [f"int({v}) % 3", f"int(float({v})) % 3", f"min(int({v}), 2)"]
        if conts:
            options.append(f"len({_pick(ch, conts)})")
        return _pick(ch, options)

    def cond(self, env: dict[str, str]) -> tuple[str, dict[str, str], dict[str, str]]:
        """A Python condition on what is known, with the types in each branch."""
        ch = self.ch
        typed = [(v, t) for v, t in env.items() if not v.startswith(("i", "y", "k"))]
        if not typed:
            return _pick(ch, ("True", "False")), dict(env), dict(env)
        # a result that may be None or TIMED_OUT is what a user tests first
        v, t = _weighted(ch, [(4 if t == "opt" or t.startswith("to:") else 1, (v, t))
                              for v, t in typed])
        then_env, else_env = dict(env), dict(env)
        if t == "num":
            k = ch.int(0, 3)
            if _flag(ch, 30):
                # what a user asks of the value itself: its class, its text, its identity
                # (of a result the checker stands in for, a read it must refuse)
                # (true of a real number of either type, so the branch is one a run takes)
                # (whether it is a task: never, of a reading, which the checker may answer)
                return _pick(ch, (f"isinstance({v}, (int, float))", f"type({v}) in (int, float)",
                                  f'str({v}) in ("{k}", "{k}.0")', f'f"{{{v}:.0f}}" == "{k}"',
                                  f"{v} is not True", f'repr({v}) != "{k}"',
                                  f"not isinstance({v}, Task)")), then_env, else_env
            return _pick(ch, (f"{v} > {k}", f"{v} == {k}", f"int({v}) != {k}",
                              f"float({v}) >= {k}", f"{v} in (1, 2)", f"bool({v})")), \
                then_env, else_env
        if t == "str":
            return _pick(ch, (f'{v} == "q"', f"len({v}) > 1", f'{v} in ("a",)')), then_env, else_env
        if t == "opt":
            c = _pick(ch, (f"{v} is None", f"{v} is not None"))
            (else_env if c.endswith("is None") else then_env)[v] = "num"
            return c, then_env, else_env
        if t.startswith("to:"):
            inner = t[3:]
            c = _pick(ch, (f"{v} is TIMED_OUT", f"{v} is not TIMED_OUT"))
            (else_env if c.endswith("is TIMED_OUT") else then_env)[v] = _refine_none(inner)
            return c, then_env, else_env
        if t == "container":
            return _pick(ch, (f"len({v}) > 1", f"1 in {v}")), then_env, else_env
        if t == "optpair":
            c = _pick(ch, (f"{v} is None", f"{v} is not None"))
            (else_env if c.endswith("is None") else then_env)[v] = "pair"
            return c, then_env, else_env
        if t == "pair":
            return _pick(ch, (f"len({v}) == 2", f"{v}[0] is None", f"{v}[1] is None")), \
                then_env, else_env
        if t == "list":
            return _pick(ch, (f"len({v}) == 2", f"len({v}) > 0")), then_env, else_env
        return _pick(ch, (f"{v} is None", f"{v} is not None", f"{v} == ()")), then_env, else_env

    # -- assumptions and properties -------------------------------------------------------------
    def assumptions(self, events: Sequence[str]) -> tuple[Term, ...]:
        ch = self.ch
        out: list[Term] = []
        for e in events:
            if e in self.filtered and _flag(ch, 50):
                lo = ch.int(0, 60)
                out.append(("occurs_within", e, lo, lo + ch.int(0, 40)))
            for _ in range(_weighted(ch, [(4, 0), (4, 1), (2, 2)])):
                kind = _pick(ch, ("at_most", "not_before", "min_separation", "occurs_within"))
                if kind == "at_most":
                    out.append(("at_most", e, ch.int(0, 2)))
                elif kind == "not_before":
                    out.append(("not_before", e, self.ticks(0, 60)))
                elif kind == "min_separation":
                    out.append(("min_separation", e, ch.int(1, 30)))
                else:
                    lo = ch.int(0, 60)
                    out.append(("occurs_within", e, lo, lo + ch.int(0, 40)))
        return tuple(_consistent(out))

    def properties(self) -> tuple[Term, ...]:
        ch = self.ch
        out: list[Term] = [("deadline", ch.int(1, BOUND + 20))]
        if _flag(ch, 40):
            out.append(("deadline", self.ticks(1, 60)))
        for i in range(_weighted(ch, [(3, 0), (2, 1), (1, 2)])):
            out.append((_pick(ch, ("always", "never_")), self.bool_b(1), f"p{i}"))
        return tuple(out)


def _consistent(assumptions: list[Term]) -> list[Term]:
    """Drop assumptions that ``spec()`` refuses as contradicting the ones before them."""
    out: list[Term] = []
    for a in assumptions:
        same = [b for b in out if b[1] == a[1]]
        limit = min((b[2] for b in same if b[0] == "at_most"), default=None)
        windows = [b for b in same if b[0] == "occurs_within"]
        if a[0] == "at_most" and windows and (a[2] == 0 or len(windows) > a[2]):
            continue
        if a[0] == "occurs_within" and (limit == 0 or (limit is not None and
                                                        len(windows) + 1 > limit)):
            continue
        earliest = max((b[2] for b in same if b[0] == "not_before"), default=0)
        if a[0] == "occurs_within" and earliest > a[3]:
            continue
        if a[0] == "not_before" and any(a[2] > w[3] for w in windows):
            continue
        out.append(a)
    return out


def _walk(x: Any) -> Any:
    if isinstance(x, tuple):
        yield x
        for y in x:
            yield from _walk(y)


def event_names(term: SpecTerm) -> list[str]:
    """The environment events the spec's terms mention, in a fixed order."""
    found = {t[1] for t in _walk((term.task, term.defs)) if len(t) == 2 and t[0] == "ev"}
    return [e for e in EVENTS if e in found]


def sensor_names(term: SpecTerm) -> list[str]:
    found = {t[1] for t in _walk((term.task, term.defs, term.properties))
             if len(t) == 2 and t[0] == "sens"}
    return [s for s in SENSORS if s in found]


def timer_ticks(term: SpecTerm) -> list[int]:
    """The lengths of the spec's timers, where events are worth placing (ties)."""
    out = set()
    for t in _walk((term.task, term.defs)):
        if t and t[0] in ("after", "every") and len(t) == 2 and isinstance(t[1], int):
            out.add(t[1])
        if t and t[0] == "drive" and len(t) == 4 and isinstance(t[2], int):
            out.add(t[2])
        if t and t[0] == "limit" and len(t) == 4 and isinstance(t[2], int):
            out.add(t[2])
    return sorted(out)


def draw_spec(ch: Chooser, size: int = 9) -> SpecTerm:
    """A random spec: a task over the whole DSL with its generators, assumptions on the
    events it mentions, and properties (deadlines, ``always`` / ``never_`` monitors)."""
    d = _Draw(ch, leaves=size)
    task, _ = d.task()
    term = SpecTerm(task, tuple(d.defs))
    props = d.properties()
    assumptions = d.assumptions(event_names(term))
    robot = _flag(ch, 25)
    return SpecTerm(task, tuple(d.defs), assumptions, props, robot, robot and _flag(ch, 30))
