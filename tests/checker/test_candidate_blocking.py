"""A refuted candidate is blocked by the order of its phases: the chain of neighbours
states exactly what every pair would."""

from __future__ import annotations

import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.check import order_of


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(st.integers(0, 4), min_size=0, max_size=9))
def test_the_chain_is_the_order_of_every_pair(at: list[int]) -> None:
    points = [z3.Int(f"p{i}") for i in range(len(at))]
    pairs = [x < y if vx < vy else (x > y if vx > vy else x == y)
             for i, (x, vx) in enumerate(zip(points, at, strict=True))
             for y, vy in zip(points[i + 1:], at[i + 1:], strict=True)]
    chain = order_of(points, at)
    assert len(chain) == max(0, len(at) - 1)
    s = z3.Solver()
    s.add(z3.And(*chain) != z3.And(*pairs))
    assert s.check() == z3.unsat
    # and the model itself satisfies it
    assert z3.is_true(z3.simplify(z3.substitute(
        z3.And(*chain), *[(p, z3.IntVal(v)) for p, v in zip(points, at, strict=True)])))
