"""Intervals of untracked numbers: every float result of an operation on values inside
lies inside the operation's interval, and a stand-in that carries one computes and
compares as its values would."""

from __future__ import annotations

import math
import operator
from collections.abc import Callable
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from frob_spec.explore import Unknown
from frob_spec.interval import Interval, number_interval

finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
ends = st.one_of(finite, st.just(math.inf), st.just(-math.inf))


@st.composite
def interval_and_point(draw: Any) -> tuple[Interval, float]:
    """An interval (ends possibly infinite) and a finite value in it."""
    a, b = sorted((draw(ends), draw(ends)))
    lo, hi = max(a, -1e6), min(b, 1e6)
    if lo > hi:
        lo, hi = hi, lo
    x = draw(st.floats(min_value=lo, max_value=hi, allow_nan=False))
    return Interval(a, b) if a <= x <= b else Interval(min(a, x), max(b, x)), x


OPS: list[tuple[str, Callable[[Any, Any], Any]]] = [
    ("+", operator.add), ("-", operator.sub), ("*", operator.mul), ("/", operator.truediv)]


@pytest.mark.parametrize("name,op", OPS)
@given(interval_and_point(), interval_and_point())
def test_a_result_of_values_inside_lies_in_the_result_interval(
        name: str, op: Callable[[Any, Any], Any], a: tuple[Interval, float],
        b: tuple[Interval, float]) -> None:
    (i, x), (j, y) = a, b
    got = op(i, j)
    if got is None:  # nothing known (a divisor that may be 0, 0 * inf)
        return
    try:
        r = op(x, y)
    except ZeroDivisionError:
        pytest.fail(f"{i} {name} {j} gave {got} although {y} divides by zero")
    if math.isnan(r):
        return
    assert got.contains(r), (i, name, j, x, y, r, got)


@given(interval_and_point())
def test_negation_and_abs_hold_every_value(a: tuple[Interval, float]) -> None:
    i, x = a
    assert (-i).contains(-x)
    assert abs(i).contains(abs(x))
    assert abs(i).lo >= 0.0


@pytest.mark.parametrize("name,op", [("<", operator.lt), ("<=", operator.le),
                                     ("==", operator.eq)])
@given(interval_and_point(), interval_and_point())
def test_a_decided_comparison_is_the_comparison_of_every_value(
        name: str, op: Callable[[Any, Any], Any], a: tuple[Interval, float],
        b: tuple[Interval, float]) -> None:
    (i, x), (j, y) = a, b
    decided = {"<": i.lt, "<=": i.le, "==": i.eq}[name](j)
    if decided is not None:
        assert decided == op(x, y)


class _Refuse:
    def decide(self) -> bool:
        raise AssertionError("a decided comparison must not fork")


class _Yes:
    def decide(self) -> bool:
        return True


@given(interval_and_point(), finite, st.sampled_from(["+", "-", "*", "r-", "neg", "abs"]))
def test_a_bounded_stand_in_carries_the_interval_through_arithmetic(
        a: tuple[Interval, float], c: float, how: str) -> None:
    i, x = a
    u = Unknown(_Yes(), bounds=i)
    got, real = {"+": (u + c, x + c), "-": (u - c, x - c), "*": (u * c, x * c),
                 "r-": (c - u, c - x), "neg": (-u, -x), "abs": (abs(u), abs(x))}[how]
    assert isinstance(got, Unknown)
    if got.bounds is not None and not math.isnan(real):
        assert got.bounds.contains(real)


def test_a_comparison_the_bounds_decide_is_answered_without_a_fork() -> None:
    u = Unknown(_Refuse(), bounds=Interval(0.0, 2.0))
    assert (u < 3) is True and (u > 2.5) is False and (u >= 0) is True
    assert (u == 5) is False and (u != 5) is True
    assert min(u, 5) is u  # builtins that compare follow
    undecided = u < 1
    assert isinstance(undecided, Unknown)  # inside the interval: a fork, as before
    with pytest.raises(AssertionError, match="must not fork"):
        bool(undecided)


def test_a_stand_in_without_bounds_compares_as_before() -> None:
    u = Unknown(_Yes())
    assert isinstance(u < 3, Unknown) and (u - 1).bounds is None
    # one operand bounded, the other not: nothing is known of the result
    assert (Unknown(_Yes(), bounds=Interval(0, 1)) + u).bounds is None


def test_a_bool_or_a_huge_int_is_no_number_interval() -> None:
    assert number_interval(True) is None and number_interval("1") is None
    assert number_interval(2 ** 60) is None
    assert number_interval(3) == Interval(3.0, 3.0)
    with pytest.raises(ValueError):
        Interval(1.0, 0.0)
