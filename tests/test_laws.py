"""Property tests: the task monad laws under the evaluator, and laws of events and switches.

Tasks are compared by what the evaluator does with them: the outputs, status,
result and conflicting effectors at every tick, on random small task terms and
random scripted event streams.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from functools import partial
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec import (
    NO_EVENT,
    TIMED_OUT,
    HeadingControl,
    Task,
    both,
    const,
    merge_with,
    mk_task,
    parallel,
    pure,
    race,
    run,
    sample,
    sensor_event,
    step_accum,
    till,
    time_limit,
    wait,
)

TICKS = 12
DT = 0.01
EVENTS = ("e0", "e1", "e2")
EV = {name: sensor_event(name) for name in EVENTS}

# -- random task terms ------------------------------------------------------------------------
# A term is a tuple tree; build(term, arg) makes the task, so a term can also stand for a
# function from a result to a task (its "pure" leaves may use the argument).

leaves = st.one_of(
    st.tuples(st.just("wait"), st.sampled_from(EVENTS), st.integers(0, 3)),
    st.tuples(st.just("drive"), st.sampled_from(EVENTS), st.integers(0, 3)),
    st.tuples(st.just("pure"), st.integers(0, 3)),
    st.tuples(st.just("pure_arg")),
)


def _extend(inner: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    return st.one_of(
        st.tuples(st.just("limit"), st.integers(1, 6), inner),
        st.tuples(st.just("race"), inner, inner),
        st.tuples(st.just("seq"), inner, inner),
    )


terms = st.recursive(leaves, _extend, max_leaves=5)
streams = st.fixed_dictionaries(
    {name: st.lists(st.one_of(st.none(), st.integers(0, 9)), min_size=TICKS, max_size=TICKS)
     for name in EVENTS})


def build(term: tuple[Any, ...], arg: Any = None) -> Task:
    kind = term[0]
    if kind == "wait":
        return wait(EV[term[1]]).map(partial(_tagged, term[2]))
    if kind == "drive":
        return mk_task(HeadingControl.set_speed(term[2]), EV[term[1]])
    if kind == "pure":
        return pure(term[1])
    if kind == "pure_arg":
        return pure(("arg", arg))
    if kind == "limit":
        return time_limit(term[1] * DT, build(term[2], arg))
    if kind == "race":
        return race(build(term[1], arg), build(term[2], arg))
    # seq: the second part sees the first one's result
    return build(term[1], arg).then(partial(_second, term[2]))


def _tagged(tag: int, v: Any) -> tuple[int, Any]:
    return (tag, v)


def _second(term: tuple[Any, ...], r: Any) -> Task:
    return build(term, r).map(partial(_tagged, r))


def fn(term: tuple[Any, ...]) -> Callable[[Any], Task]:
    return lambda a: build(term, a)


def trace(t: Task, ev: dict[str, Any]) -> list[tuple[Any, ...]]:
    steps = run(t, ticks=TICKS, dt=DT, **ev)
    return [(s.tick, s.outputs, s.status, s.result, tuple(c.effector for c in s.conflicts))
            for s in steps]


LAW = settings(max_examples=80, deadline=None)


@LAW
@given(a=st.integers(0, 5), f=terms, ev=streams)
def test_left_identity(a: int, f: tuple[Any, ...], ev: dict[str, Any]) -> None:
    assert trace(pure(a).then(fn(f)), ev) == trace(fn(f)(a), ev)


@LAW
@given(m=terms, ev=streams)
def test_right_identity(m: tuple[Any, ...], ev: dict[str, Any]) -> None:
    assert trace(build(m).then(pure), ev) == trace(build(m), ev)


@LAW
@given(m=terms, f=terms, g=terms, ev=streams)
def test_associativity(m: tuple[Any, ...], f: tuple[Any, ...], g: tuple[Any, ...],
                       ev: dict[str, Any]) -> None:
    lhs = build(m).then(fn(f)).then(fn(g))
    rhs = build(m).then(lambda x: fn(f)(x).then(fn(g)))
    assert trace(lhs, ev) == trace(rhs, ev)


@LAW
@given(m=terms, ev=streams)
def test_map_is_then_pure(m: tuple[Any, ...], ev: dict[str, Any]) -> None:
    assert trace(build(m).map(repr), ev) == trace(build(m).then(lambda x: pure(repr(x))), ev)


@LAW
@given(m=terms, ev=streams)
def test_determinism(m: tuple[Any, ...], ev: dict[str, Any]) -> None:
    a = [s.to_record() for s in run(build(m), ticks=TICKS, dt=DT, **ev)]
    b = [s.to_record() for s in run(build(m), ticks=TICKS, dt=DT, **ev)]
    assert a == b


@LAW
@given(a=terms, b=terms, c=terms, ev=streams)
def test_parallel_is_nested_both_flattened(a: tuple[Any, ...], b: tuple[Any, ...],
                                           c: tuple[Any, ...], ev: dict[str, Any]) -> None:
    flat = parallel(build(a), build(b), build(c))
    nested = both(build(a), both(build(b), build(c))).map(lambda r: (r[0], *r[1]))
    assert trace(flat, ev) == trace(nested, ev)


@LAW
@given(m=terms, ev=streams)
def test_parallel_of_one_is_the_task_with_its_result_in_a_tuple(m: tuple[Any, ...],
                                                                ev: dict[str, Any]) -> None:
    assert trace(parallel(build(m)), ev) == trace(build(m).map(lambda r: (r,)), ev)


# -- events and switches ----------------------------------------------------------------------

def _nev(xs: list[Any]) -> list[Any]:
    return [NO_EVENT if x is None else x for x in xs]


@settings(max_examples=100, deadline=None)
@given(ev=streams)
def test_merge_leftmost_priority(ev: dict[str, Any]) -> None:
    a, b, c = (ev[n] for n in EVENTS)
    got = sample(EV["e0"].map(lambda v: ("a", v)) | EV["e1"].map(lambda v: ("b", v))
                 | EV["e2"].map(lambda v: ("c", v)), **ev)
    want = [("a", x) if x is not None else ("b", y) if y is not None
            else ("c", z) if z is not None else None for x, y, z in zip(a, b, c, strict=True)]
    assert got == _nev(want)
    both = sample(merge_with(lambda x, y: x * 10 + y, EV["e0"], EV["e1"]), e0=a, e1=b)
    assert both == _nev([x * 10 + y if x is not None and y is not None else
                         (x if x is not None else y) for x, y in zip(a, b, strict=True)])


@settings(max_examples=100, deadline=None)
@given(ev=streams)
def test_till_switches_exactly_once(ev: dict[str, Any]) -> None:
    xs = ev["e0"]
    got = sample(till(const(-1), EV["e0"].map(const)), e0=xs)
    first = next((k for k, x in enumerate(xs) if x is not None), None)
    if first is None:
        assert got == [-1] * TICKS
    else:
        assert got == [-1] * first + [xs[first]] * (TICKS - first)


@settings(max_examples=100, deadline=None)
@given(init=st.integers(-5, 5), ev=streams)
def test_step_accum_is_a_fold(init: int, ev: dict[str, Any]) -> None:
    xs = ev["e0"]
    g = lambda acc, v: (acc * 3 + v) % 101
    b = step_accum(init, EV["e0"].map(lambda v: lambda acc: g(acc, v)))
    want = list(itertools.accumulate(xs, lambda acc, v: acc if v is None else g(acc, v),
                                     initial=init))[1:]
    assert sample(b, e0=xs) == want


@settings(max_examples=150, deadline=None)
@given(duration=st.integers(1, 12), limit=st.integers(1, 12),
       dt=st.sampled_from([0.01, 0.05, 0.1, 1.0]))
def test_time_limit_value_iff_strictly_before(duration: int, limit: int, dt: float) -> None:
    # the task ends at tick `duration`; the limit is `limit` ticks of dt
    e = [None] * duration + ["v"]
    steps = run(time_limit(limit * dt, wait(EV["e0"])), ticks=20, dt=dt, e0=e)
    last = steps[-1]
    assert last.status == "done"
    if duration < limit:
        assert (last.tick, last.result) == (duration, "v")
    else:
        assert (last.tick, last.result) == (limit, TIMED_OUT)
