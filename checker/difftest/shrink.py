"""Shrinking a failing drawn spec to a small one that still fails the same way.

Greedy and structural: a subterm is replaced by one of its own subterms of the same sort
(a task by a task inside it, an event by an event inside it ...) or by the simplest term
of its sort; a statement, a race's branch, an assumption or a property is dropped; a
number is made smaller. A candidate is kept when ``fails`` still holds for it. This is
what the soak uses on a seed's finding; the tests shrink with hypothesis instead
(:mod:`checker.difftest.strategies`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from dataclasses import replace
from typing import Any

from checker.difftest.grammar import SpecTerm, Term

__all__ = ["shrink", "SORTS"]

_TASKS = ("drive", "run", "mk", "mkc", "wait", "pure", "snapnow", "cmd", "send", "recv", "getstate",
          "setstate", "setkey", "getkey", "mutkey", "snapball", "tsnapb", "gsnap",
          "dbset", "dbupd", "signal", "signal_db", "send_db", "fail", "race", "both",
          "par", "then", "limit", "till", "tillb", "parobs", "repeat", "forever", "periodic",
          "scope", "spawn", "named", "catch", "maintain", "tmap", "bmap", "tsnap", "call",
          "gen_seq")
_EVENTS = ("ev", "never", "after", "afterv", "every", "when", "holds", "msg", "filter", "emap",
           "tag", "once", "bar", "merge", "mergew", "snap", "snap_", "clk", "lifte", "eplus")
_NUMS = ("sens", "const", "lift0", "asb", "time", "ltime", "dbb", "statenum", "cmded", "bin",
         "bin2", "neg", "abs", "lift", "lift2", "lift3", "lift4", "ap", "ifb", "integral",
         "deriv", "delay", "step", "stepacc", "btill", "bswitch", "rec", "pairidx")
_BOOLS = ("cmp", "true", "false", "isrun", "status", "cmding", "band", "bor", "bnot")
_CTLS = ("wheels", "speed", "heading", "buzzer", "none", "raw", "plus", "subsumes", "situ",
         "vote", "decl")
_STMTS = ("bind", "yield", "assign", "if", "for", "forin", "while", "loop", "loopn", "break",
          "try", "raise", "reraise", "return", "tail", "popyield")

SORTS: dict[str, str] = {
    **dict.fromkeys(_TASKS, "T"), **dict.fromkeys(_EVENTS, "E"), **dict.fromkeys(_NUMS, "n"),
    **dict.fromkeys(_BOOLS, "b"), **dict.fromkeys(_CTLS, "C"), **dict.fromkeys(_STMTS, "S")}
"""The sort of each term's op (what it may be replaced by)."""

_SIMPLEST: dict[str, tuple[Term, ...]] = {
    "T": (("pure", 0), ("drive", ("none",), 5, "lift_t"), ("wait", ("after", 5))),
    "E": (("after", 5), ("ev", "e1")),
    "n": (("const", 0), ("sens", "x")),
    "b": (("true",),),
    "C": (("none",), ("wheels", None)),
}


def _sort(x: Any) -> str | None:
    if isinstance(x, tuple) and x and isinstance(x[0], str):
        return SORTS.get(x[0])
    return None


def _is_block(x: Any) -> bool:
    """A tuple of statements (a generator body, a branch, a loop's body)."""
    return isinstance(x, tuple) and bool(x) and all(_sort(s) == "S" for s in x)


def _inside(x: Any, sort: str) -> Iterator[Term]:
    """The subterms of ``x`` of ``sort``, nearest first."""
    frontier = [y for y in x[1:] if isinstance(y, tuple)] if isinstance(x, tuple) else []
    while frontier:
        nxt: list[Any] = []
        for y in frontier:
            if _sort(y) == sort:
                yield y
            if isinstance(y, tuple):
                nxt += [z for z in (y[1:] if _sort(y) else y) if isinstance(z, tuple)]
        frontier = nxt


def _candidates(x: Any) -> Iterator[Any]:
    """Smaller versions of ``x`` (not of its parts)."""
    s = _sort(x)
    if s in _SIMPLEST:
        yield from (y for y in _SIMPLEST[s] if y != x)
        yield from _inside(x, s)
    if s == "S":
        op = x[0]
        if op == "if":  # one branch in its place is a block: the caller splices blocks
            yield ("yield", ("pure", 0))
        if op in ("for", "forin", "while") and x[-1]:
            yield ("if", "True", x[-1], ())
        if op in ("loop", "loopn"):
            yield ("if", "True", x[1], ())
        if op == "loopn":
            yield ("loop", x[1])
        if op == "try":
            yield ("if", "True", x[1], ())
    if _is_block(x):
        for i in range(len(x)):
            yield x[:i] + x[i + 1:]
            st = x[i]
            if st[0] == "if":
                yield x[:i] + st[2] + x[i + 1:]
                yield x[:i] + st[3] + x[i + 1:]
    if isinstance(x, tuple) and x and x[0] == "mkc":  # the same task, no contract
        yield ("mk", x[1], x[2])
    if isinstance(x, tuple) and x and x[0] in ("race", "par", "gen_seq"):
        kids = x[-1]
        if isinstance(kids, tuple) and len(kids) > (2 if x[0] == "race" else 1):
            for i in range(len(kids)):
                yield (*x[:-1], kids[:i] + kids[i + 1:])
    if isinstance(x, int) and not isinstance(x, bool) and x > 1:
        yield x // 2
        yield x - 1


def _dropping(xs: tuple[Any, ...]) -> Iterator[tuple[Any, ...]]:
    """``xs`` (the assumptions, the properties) with one item left out."""
    for i in range(len(xs)):
        yield xs[:i] + xs[i + 1:]


def _places(x: Any, path: tuple[int, ...] = ()) -> Iterator[tuple[tuple[int, ...], Any]]:
    """Every (path, subterm) of ``x``, outermost first."""
    yield path, x
    if isinstance(x, tuple):
        for i, y in enumerate(x):
            if isinstance(y, (tuple, int)) and not isinstance(y, bool):
                yield from _places(y, (*path, i))


def _put(x: Any, path: tuple[int, ...], y: Any) -> Any:
    if not path:
        return y
    i = path[0]
    return (*x[:i], _put(x[i], path[1:], y), *x[i + 1:])


def _as_tuple(t: SpecTerm) -> tuple[Any, ...]:
    return (t.task, t.defs, t.assumptions, t.properties)


def _from_tuple(x: tuple[Any, ...], like: SpecTerm) -> SpecTerm:
    return _prune(replace(like, task=x[0], defs=x[1], assumptions=x[2], properties=x[3]))


def _prune(t: SpecTerm) -> SpecTerm:
    """Drop the task functions no call reaches any more."""
    defs = {d[1]: d for d in t.defs}
    seen: set[str] = set()
    todo = [t.task]
    while todo:
        x = todo.pop()
        if isinstance(x, tuple):
            if x and x[0] in ("call", "tail") and isinstance(x[1], str) and x[1] in defs \
                    and x[1] not in seen:
                seen.add(x[1])
                todo.append(defs[x[1]])
            todo.extend(y for y in x if isinstance(y, tuple))
    return replace(t, defs=tuple(d for d in t.defs if d[1] in seen))


def shrink(term: SpecTerm, fails: Callable[[SpecTerm], bool], budget: float = 60.0,
           max_tries: int = 400) -> SpecTerm:
    """The smallest term found (greedily, within ``budget`` seconds and ``max_tries`` calls
    of ``fails``) for which ``fails`` holds; ``term`` itself if nothing smaller does."""
    until = time.perf_counter() + budget
    tries = 0
    best = _prune(term)
    if best.robot and fails(replace(best, robot=False, messages=False)):
        best = replace(best, robot=False, messages=False)
    improved = True
    while improved and time.perf_counter() < until and tries < max_tries:
        improved = False
        x = _as_tuple(best)
        for path, sub in list(_places(x)):
            if len(path) < 1:
                continue
            cands = _dropping(sub) if path in ((2,), (3,)) else _candidates(sub)
            for cand in cands:
                if time.perf_counter() >= until or tries >= max_tries:
                    return best
                new = _from_tuple(_put(x, path, cand), best)
                if new == best:
                    continue
                tries += 1
                if fails(new):
                    best = new
                    improved = True
                    break
            if improved:
                break
    return best
