"""The task state as the checker tracks it: the values ``set_state`` may write.

A run has one task state, None at its start: ``set_state(f)`` replaces it by ``f(s)`` and
``get_state()`` reads it. The lowering tracks it *flow-insensitively*: a ``get_state`` may
read any value some ``set_state`` of the run may write (and None while no ``set_state``
surely ran before it). Those values are found by applying every writer the lowering met to
every value known so far, until nothing new turns up (:func:`closure`); the lowering is then
done again with them, until its writers and the values agree (``checker.lowering``).

Finitely many values stand for all: when more than :data:`MAX_VALUES` are known, values
that differ only in numbers are joined, each such number becoming a stand-in for any number
(a counter kept in the state). A stand-in covers what it stands for, so a value it covers
is nothing new. What the checker cannot hold this way raises :class:`Untrackable`, and the
lowering falls back to a stand-in for any value, as for every untracked value: a state that
is not plain data (an object, a task), a writer that changes the state it is given in place
or branches on a value of a replay it closes over, a value nested deeper than
:data:`MAX_DEPTH`, values that do not settle within :data:`MAX_ROUNDS` rounds. A writer
that branches on a stand-in in the state it is given is applied each way the branch can go.

What a ``get_state`` hands the task is a copy (:func:`frozen`) whose dicts and lists refuse
to be changed in place: the run's state would change with them, which no ``set_state`` says.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable
from typing import Any

from frob_spec.explore import Unknown
from frob_spec.explore import _Abandon as _Refused
from frob_spec.limits import StageTimeout

__all__ = ["MAX_VALUES", "MAX_DEPTH", "MAX_ROUNDS", "MAX_WAYS", "Untrackable", "WriterBranched",
           "WriterFails", "FrozenDict", "FrozenList", "Writer", "shape", "frozen", "closure",
           "writer_running", "apply", "mutations"]

MAX_VALUES = 12
MAX_DEPTH = 8
MAX_ROUNDS = 32

# (the writer function, whether the state it is given may still be None: no set_state
# surely ran before it)
Writer = tuple[Callable[[Any], Any], bool, Any]
"""A ``set_state``'s function, whether the state it is given may still be None (no
``set_state`` surely ran before it), and where it is (a ``SourceLoc``)."""


class Untrackable(Exception):
    """The task state cannot be tracked as plain values: it stays untracked."""


class WriterFails(Exception):
    """A writer raises on a value the state may hold when it runs: a run may stop there
    with the error, which no property's proof may leave out."""

    def __init__(self, message: str, loc: Any) -> None:
        super().__init__(message)
        self.message, self.loc = message, loc


_MUTATIONS = [0]


def mutations() -> int:
    """How many times a task tried to change a value it read from the state in place (in
    this process): the run's state would change with it, so the lowering that saw one
    cannot track the state."""
    return _MUTATIONS[0]


def _mutated() -> Exception:
    _MUTATIONS[0] += 1
    return _Refused()  # counted: a task that catches it is still refused


class FrozenDict(dict):  # type: ignore[type-arg]
    """A dict read from the task state: reading it is a dict's, changing it refuses."""

    def _refuse(self, *_: Any, **__: Any) -> Any:
        raise _mutated()

    __setitem__ = __delitem__ = __ior__ = _refuse
    clear = pop = popitem = setdefault = update = _refuse  # type: ignore[assignment]


class FrozenList(list):  # type: ignore[type-arg]
    """A list read from the task state: reading it is a list's, changing it refuses."""

    def _refuse(self, *_: Any, **__: Any) -> Any:
        raise _mutated()

    __setitem__ = __delitem__ = __iadd__ = __imul__ = _refuse  # type: ignore[assignment]
    append = extend = insert = pop = remove = clear = sort = reverse = _refuse  # type: ignore


def shape(v: Any, depth: int = 0) -> Hashable:
    """A hashable image of state value ``v`` that two values share iff they are the same
    value to the checker (a stand-in is one by what it may stand for)."""
    if depth > MAX_DEPTH:
        raise Untrackable(f"a value nested deeper than {MAX_DEPTH}")
    if isinstance(v, Unknown):
        return ("?", v.never_a_task, v.none_free)
    if v is None or isinstance(v, (bool, int, float, str, bytes)):
        return (type(v).__name__, repr(v))  # repr: nan is one value, 1 and 1.0 two
    if isinstance(v, tuple):
        return ("t", tuple(shape(x, depth + 1) for x in v))
    if isinstance(v, list):
        return ("l", tuple(shape(x, depth + 1) for x in v))
    if isinstance(v, dict):
        items = [(shape(k, depth + 1), shape(x, depth + 1)) for k, x in v.items()]
        return ("d", tuple(sorted(items, key=repr)))
    raise Untrackable(f"a {type(v).__name__} is not plain data")


def frozen(v: Any, fresh: Callable[[Unknown], Unknown]) -> Any:
    """A copy of ``v`` for a task to read: dicts and lists that refuse changes, and each
    stand-in replaced by ``fresh(stand_in)`` (one that belongs to the reader)."""
    if isinstance(v, Unknown):
        return fresh(v)
    if isinstance(v, tuple):
        return tuple(frozen(x, fresh) for x in v)
    if isinstance(v, list):
        return FrozenList(frozen(x, fresh) for x in v)
    if isinstance(v, dict):
        return FrozenDict((k, frozen(x, fresh)) for k, x in v.items())
    return v


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _covers(x: Any, v: Any) -> bool:
    """Whether value ``x`` (with stand-ins) stands for value ``v`` too."""
    if isinstance(x, Unknown):
        if not x.never_a_task:
            return True  # any value at all
        if isinstance(v, Unknown):
            return v.never_a_task and (v.none_free or not x.none_free)
        return _plain(v) and (not x.none_free or not _holds_none(v))
    if isinstance(v, Unknown):
        return False
    if (isinstance(x, tuple) and isinstance(v, tuple)) or \
            (isinstance(x, list) and isinstance(v, list)):
        return len(x) == len(v) and all(_covers(a, b) for a, b in zip(x, v, strict=True))
    if isinstance(x, dict) and isinstance(v, dict):
        return x.keys() == v.keys() and all(_covers(x[k], v[k]) for k in x)
    return type(x) is type(v) and shape(x) == shape(v)


def _plain(v: Any) -> bool:
    if isinstance(v, Unknown):
        return v.never_a_task
    if v is None or isinstance(v, (bool, int, float, str, bytes)):
        return True
    if isinstance(v, (tuple, list)):
        return all(_plain(x) for x in v)
    if isinstance(v, dict):
        return all(_plain(k) and _plain(x) for k, x in v.items())
    return False


def _holds_none(v: Any) -> bool:
    if isinstance(v, Unknown):
        return not v.none_free
    if isinstance(v, (tuple, list)):
        return any(_holds_none(x) for x in v)
    if isinstance(v, dict):
        return any(_holds_none(x) for x in v.values())
    return v is None


def _skeleton(v: Any, leaves: bool) -> Hashable:
    """The shape with every number and data stand-in made one (``leaves``: every value that
    is no tuple, list or dict): values of one skeleton join."""
    if _number(v) or (isinstance(v, Unknown) and v.never_a_task and v.none_free):
        return "#"
    if isinstance(v, (tuple, list)):
        return (type(v).__name__, tuple(_skeleton(x, leaves) for x in v))
    if isinstance(v, dict):
        return ("d", tuple(sorted(((shape(k), _skeleton(x, leaves)) for k, x in v.items()),
                                  key=repr)))
    return "#" if leaves else shape(v)


def _join(a: Any, b: Any, data: Callable[[bool], Unknown]) -> Any:
    """``a`` and ``b`` (one skeleton) as one value: leaves that differ become ``data(f)``, a
    stand-in for any plain data (``f``: that holds no None, as neither leaf does)."""
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        joined = [_join(x, y, data) for x, y in zip(a, b, strict=True)]
        return tuple(joined) if isinstance(a, tuple) else joined
    if isinstance(a, dict) and isinstance(b, dict):
        return {k: _join(a[k], b[k], data) for k in a}
    if _covers(a, b):
        return a
    if _covers(b, a):
        return b
    return data(not _holds_none(a) and not _holds_none(b))


def _pruned(values: list[Any]) -> list[Any]:
    """``values`` without those another one covers (it stands for them: nothing is lost, and
    a read forks fewer ways)."""
    out: list[Any] = []
    for i, v in enumerate(values):
        if not any(j != i and _covers(x, v) and not (_covers(v, x) and j > i)
                   for j, x in enumerate(values)):
            out.append(v)
    return out


def _widen(values: list[Any], data: Callable[[bool], Unknown]) -> list[Any]:
    """At most :data:`MAX_VALUES` values standing for ``values``: those that differ only in
    numbers joined first, then those that differ only in their leaves."""
    for leaves in (False, True):
        if len(values) <= MAX_VALUES:
            return values
        groups: dict[Hashable, Any] = {}
        for v in values:
            k = _skeleton(v, leaves)
            groups[k] = v if k not in groups else _join(groups[k], v, data)
        values = _pruned(list(groups.values()))
    if len(values) > MAX_VALUES:
        raise Untrackable(f"more than {MAX_VALUES} values of different structure")
    return values


class WriterBranched(Exception):
    """A writer branched on a stand-in (its value is one of several)."""


class _Forks:
    """The decider of the stand-ins a writer is given: each way its branches on them can go
    is one application (a prefix of decisions to follow, then False)."""

    # a division by a stand-in that may be 0 is one way the writer goes, raising (a counter
    # widened to any number may be 0 in the run: frob_spec.explore._divisor)
    forks_on_zero = True

    def __init__(self, prefix: list[bool]) -> None:
        self.prefix, self.taken = prefix, []  # type: list[bool], list[bool]

    def decide(self) -> bool:
        i = len(self.taken)
        d = self.prefix[i] if i < len(self.prefix) else False
        self.taken.append(d)
        return d

    def forks(self) -> list[list[bool]]:
        return [[*self.taken[:i], True] for i in range(len(self.prefix), len(self.taken))]


MAX_WAYS = 32
"""Ways one application of a writer may branch on the stand-ins it is given."""

_RUNNING = [False]


def writer_running() -> bool:
    """Whether a writer is being applied: the stand-ins of replays it closes over may not
    branch then (their deciders raise :class:`WriterBranched`)."""
    return _RUNNING[0]


def _thaw(v: Any) -> Any:
    if isinstance(v, tuple):
        return tuple(_thaw(x) for x in v)
    if isinstance(v, list):
        return [_thaw(x) for x in v]
    if isinstance(v, dict):
        return {k: _thaw(x) for k, x in v.items()}
    return v


def _holds_stand_in(v: Any, depth: int = 0) -> bool:
    if isinstance(v, Unknown):
        return True
    if depth > MAX_DEPTH:
        return True
    if isinstance(v, (tuple, list)):
        return any(_holds_stand_in(x, depth + 1) for x in v)
    if isinstance(v, dict):
        return any(_holds_stand_in(x, depth + 1) for x in v.values())
    return False


def _closes_over_stand_in(f: Any, depth: int = 0) -> bool:
    """Whether function ``f`` (or a function it closes over) closes over a stand-in, or has
    one as a default."""
    if depth > 3:
        return True
    cells = [c.cell_contents for c in getattr(f, "__closure__", None) or ()
             if _filled(c)]
    values = [*cells, *(getattr(f, "__defaults__", None) or ()),
              *(getattr(f, "__kwdefaults__", None) or {}).values()]
    return any(_holds_stand_in(v) or (callable(v) and _closes_over_stand_in(v, depth + 1))
               for v in values)


def _filled(cell: Any) -> bool:
    try:
        cell.cell_contents  # noqa: B018 (an empty cell raises)
    except ValueError:
        return False
    return True


def _shown(v: Any, limit: int = 80) -> str:
    text = repr(v)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _bound_to(dec: _Forks) -> Callable[[Unknown], Unknown]:
    return lambda u: Unknown(dec, u.never_a_task, u.none_free)


def apply(f: Callable[[Any], Any], s: Any, loc: Any) -> list[Any]:
    """What writer ``f`` makes of ``s``, each way its branches on stand-ins in ``s`` go."""
    out: list[Any] = []
    pending: list[list[bool]] = [[]]
    runs = 0
    while pending:
        runs += 1
        if runs > MAX_WAYS:
            raise Untrackable(f"a writer of the state branches more than {MAX_WAYS} ways")
        dec = _Forks(pending.pop())
        out.append(_apply_once(f, frozen(s, _bound_to(dec)), loc))
        pending.extend(dec.forks())
    return out


def _apply_once(f: Callable[[Any], Any], given: Any, loc: Any) -> Any:
    _RUNNING[0] = True
    try:
        v = f(given)
    except (WriterBranched, _Refused) as e:
        raise Untrackable("a writer of the state computes with a value of another task the "
                          "checker does not track, or changes the state in place") from e
    except StageTimeout:
        raise
    except Exception as e:
        # of plain values, the run computes the same and stops there with the error; of a
        # stand-in, the error may be the stand-in's (no ``<<`` on it) or the run's (a
        # division by a counter that reaches 0): a run may stop there all the same, which no
        # proof may leave out (left untracked, the writer would never be applied again)
        if _holds_stand_in(given) or _closes_over_stand_in(f):
            raise WriterFails(f"the function given to set_state raises {type(e).__name__} "
                              f"({e}) on a value the checker does not track, which the state "
                              f"may hold when it runs: {_shown(given)}", loc) from e
        raise WriterFails(f"the function given to set_state raises {type(e).__name__} ({e}) "
                          f"on a value the state may hold when it runs: {_shown(given)}",
                          loc) from e
    finally:
        _RUNNING[0] = False
    shape(v)  # refuses what is not plain data
    return _thaw(v)


def closure(states: Iterable[Any], writers: Iterable[Writer],
            data: Callable[[bool], Unknown]) -> list[Any]:
    """The values the state may hold: ``states`` and what ``writers`` make of them (or of
    None, for a writer that may run first), again and again until nothing new turns up.
    ``data(none_free)`` makes the stand-in of widened leaves (numbers that kept changing)."""
    known = list(states)
    ws = list(writers)
    for _ in range(MAX_ROUNDS):
        new: list[Any] = []
        for f, none_in, loc in ws:
            for s in ([None] if none_in else []) + known:
                for v in apply(f, s, loc):
                    if not any(_covers(x, v) for x in known + new):
                        new.append(v)
        if not new:
            return known
        known = _widen(_pruned(known + new), data)
    raise Untrackable(f"the values do not settle within {MAX_ROUNDS} rounds")
