"""The obligation's inlining of its definitions is z3's substitution, made once per list."""

from __future__ import annotations

import pytest
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.obligation import _Substitution

NAMES = [f"d{i}" for i in range(5)]


def _term(draw: st.DrawFn, ctx: z3.Context, depth: int) -> z3.BoolRef:
    x, y = z3.Int("x", ctx), z3.Int("y", ctx)
    if depth == 0 or draw(st.booleans()):
        leaf = draw(st.sampled_from(["name", "le", "eq", "true"]))
        if leaf == "name":
            return z3.Bool(draw(st.sampled_from(NAMES)), ctx)
        k = z3.IntVal(draw(st.integers(-3, 3)), ctx)
        return {"le": x + k <= y, "eq": x == k, "true": z3.BoolVal(True, ctx)}[leaf]
    op = draw(st.sampled_from(["and", "or", "not"]))
    if op == "not":
        return z3.Not(_term(draw, ctx, depth - 1))
    args = [_term(draw, ctx, depth - 1) for _ in range(draw(st.integers(1, 3)))]
    return z3.And(*args) if op == "and" else z3.Or(*args)


@st.composite
def _case(draw: st.DrawFn) -> tuple[list[tuple[z3.ExprRef, z3.ExprRef]], list[z3.BoolRef]]:
    ctx = z3.Context()
    names = draw(st.lists(st.sampled_from(NAMES), unique=True, max_size=len(NAMES)))
    pairs: list[tuple[z3.ExprRef, z3.ExprRef]] = [
        (z3.Bool(n, ctx), _term(draw, ctx, 2)) for n in names]
    terms = [_term(draw, ctx, 3) for _ in range(draw(st.integers(1, 4)))]
    return pairs, terms


@settings(max_examples=150, deadline=None, derandomize=True)
@given(_case())
def test_it_gives_what_z3_substitute_gives(case: tuple[list[tuple[z3.ExprRef, z3.ExprRef]],
                                                       list[z3.BoolRef]]) -> None:
    pairs, terms = case
    inline = _Substitution(pairs)
    for t in terms:
        want = z3.substitute(t, *pairs) if pairs else t
        assert inline(t).eq(want), (t, pairs)


def test_a_pair_of_two_sorts_is_refused() -> None:
    with pytest.raises(ValueError, match="another sort"):
        _Substitution([(z3.Bool("a"), z3.Int("b"))])
