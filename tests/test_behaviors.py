"""Behaviors of sec. 3.1: lifting, application, operators, time and the stateful ones."""

from __future__ import annotations

import math
import operator
from functools import partial
from typing import Any

import pytest

from frob_spec import (
    ap,
    const,
    delay,
    derivative,
    false_b,
    if_b,
    integral,
    lift,
    lift0,
    lift1,
    lift2,
    lift3,
    lift4,
    local_time,
    pair,
    sample,
    sensor,
    time,
    true_b,
)

X = [3, -1, 4, 1, -5]
Y = [2, 7, 1, 8, 2]
x, y = sensor("x"), sensor("y")


def test_const_and_lift0() -> None:
    assert sample(const("c"), ticks=3) == ["c"] * 3
    assert sample(lift0(2.5), ticks=2) == [2.5, 2.5]
    assert sample(true_b(), ticks=2) == [True, True] and sample(false_b(), ticks=1) == [False]


def test_lift1_to_lift4() -> None:
    assert sample(lift1(abs, x), x=X) == [abs(v) for v in X]
    assert sample(lift2(max, x, y), x=X, y=Y) == [max(a, b) for a, b in zip(X, Y, strict=True)]
    f3 = lambda a, b, c: a * 100 + b * 10 + c
    assert sample(lift3(f3, x, y, 1), x=X, y=Y) == [f3(a, b, 1) for a, b in zip(X, Y,
                                                                              strict=True)]
    f4 = lambda a, b, c, d: (a, b, c, d)
    assert sample(lift4(f4, x, y, x, 0), x=X, y=Y) == [(a, b, a, 0)
                                                      for a, b in zip(X, Y, strict=True)]
    assert sample(lift(lambda: 9), ticks=2) == [9, 9]  # lift of no behaviors is a constant
    assert sample(x.map(str), x=X) == [str(v) for v in X]


def test_ap_and_lift3_equals_lift2_ap() -> None:
    # lift3 f b1 b2 b3 == lift2 f' b1 b2 $* b3, with f' a b = \c -> f a b c
    f = lambda a, b, c: a - 2 * b + 3 * c
    z = sensor("z")
    Z = [0, 5, -2, 9, 1]
    curried = lift2(lambda a, b: partial(f, a, b), x, y)
    assert sample(ap(curried, z), x=X, y=Y, z=Z) == sample(lift3(f, x, y, z), x=X, y=Y, z=Z)
    assert sample(curried.ap(z), x=X, y=Y, z=Z) == [f(*t) for t in zip(X, Y, Z, strict=True)]
    # a behavior of functions that changes over time
    fs = sensor("fs")
    assert sample(ap(fs, x), fs=[abs, str, abs], x=[-1, 2, -3]) == [1, "2", 3]


@pytest.mark.parametrize("op", [operator.add, operator.sub, operator.mul, operator.truediv,
                                operator.floordiv, operator.mod, operator.pow])
def test_arithmetic(op: Any) -> None:
    xs, ys = [3, 8, 2], [2, 3, 5]
    assert sample(op(x, y), x=xs, y=ys) == [op(a, b) for a, b in zip(xs, ys, strict=True)]
    if op not in (operator.floordiv, operator.mod, operator.pow):
        # plain values lift on either side
        assert sample(op(10, y), y=ys) == [op(10, b) for b in ys]
        assert sample(op(x, 10), x=xs) == [op(a, 10) for a in xs]


def test_unary() -> None:
    assert sample(-x, x=X) == [-v for v in X]
    assert sample(abs(x), x=X) == [abs(v) for v in X]


@pytest.mark.parametrize("op", [operator.lt, operator.le, operator.gt, operator.ge,
                                operator.eq, operator.ne])
def test_comparisons(op: Any) -> None:
    xs, ys = [1, 2, 3], [2, 2, 2]
    assert sample(op(x, y), x=xs, y=ys) == [op(a, b) for a, b in zip(xs, ys, strict=True)]
    assert sample(op(x, 2), x=xs) == [op(a, 2) for a in xs]


def test_logic() -> None:
    p, q = sensor("p"), sensor("q")
    P, Q = [True, True, False, False], [True, False, True, False]
    assert sample(p & q, p=P, q=Q) == [True, False, False, False]
    assert sample(p | q, p=P, q=Q) == [True, True, True, False]
    assert sample(~p, p=P) == [False, False, True, True]
    assert sample((x > 0) & (y > 1), x=X, y=Y) == [a > 0 and b > 1 for a, b in zip(X, Y,
                                                                                   strict=True)]


def test_structure() -> None:
    pos = sensor("pos")
    assert sample(pos[1], pos=[(1, 2), (3, 4)]) == [2, 4]
    assert sample(pair(x, y), x=[1], y=[2]) == [(1, 2)]
    assert sample(if_b(x > 0, x, y), x=X, y=Y) == [a if a > 0 else b for a, b in zip(X, Y,
                                                                                     strict=True)]


def test_time_and_local_time() -> None:
    assert sample(time(), ticks=4, dt=0.25) == [0.0, 0.25, 0.5, 0.75]
    assert sample(local_time(), ticks=3, dt=0.5) == [0.0, 0.5, 1.0]


def test_integral() -> None:
    # forward Euler: initial + sum of b[j] * dt for j < k
    got = sample(integral(x, initial=1.0), x=[1, 2, 3, 4], dt=0.5)
    assert got == [1.0, 1.5, 2.5, 4.0]
    assert sample(integral(time()), ticks=4, dt=1.0) == [0.0, 0.0, 1.0, 3.0]


def test_derivative() -> None:
    assert sample(derivative(x), x=[1, 4, 4, 0], dt=0.5) == [0.0, 6.0, 0.0, -8.0]


@pytest.mark.parametrize(("seconds", "want"), [(0, [1, 2, 3, 4]), (1, [0, 1, 2, 3]),
                                               (2, [0, 0, 1, 2]), (5, [0, 0, 0, 0])])
def test_delay(seconds: float, want: list[int]) -> None:
    assert sample(delay(x, seconds, initial=0), x=[1, 2, 3, 4]) == want


def test_delay_rounds_to_whole_ticks() -> None:
    assert sample(delay(x, 0.2, initial=0), x=[1, 2, 3], dt=0.1) == [0, 0, 1]


def test_shared_node_is_computed_once_per_tick() -> None:
    # a stateful node shared by two parents advances once per tick, not twice
    t = local_time()
    assert sample(t + t, ticks=3) == [0.0, 2.0, 4.0]


def test_stateful_parts_keep_time_in_both_branches_of_if() -> None:
    got = sample(if_b(x > 0, local_time(), -1.0), x=[0, 0, 1])
    assert got == [-1.0, -1.0, 2.0]


def test_behavior_list_holds_last_value() -> None:
    assert sample(x, ticks=4, x=[1, 2]) == [1, 2, 2, 2]
    assert sample(x, ticks=3, x=lambda t: t * 10) == [0.0, 10.0, 20.0]
    assert sample(x + 1, ticks=2, x=math.pi) == [math.pi + 1] * 2


def test_tuple_with_a_behavior_inside_is_a_tuple_behavior() -> None:
    # as in HeadingControl.set_heading((Odometry.heading, 10.0))
    assert sample(if_b(x > 0, (x, 1), (0, 0)), x=[2, -1]) == [(2, 1), (0, 0)]
    assert sample(if_b(x > 0, (1, 2), (0, 0)), x=[2]) == [(1, 2)]  # plain tuples stay constants
