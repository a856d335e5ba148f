"""conjunction / disjunction are z3.And / z3.Or, whatever they are given."""

from __future__ import annotations

import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.terms import conjunction, disjunction

_CTX = z3.Context()
_OTHER = z3.Context()


def _atom(i: int, kind: str) -> object:
    if kind == "python":
        return bool(i % 2)  # a Python bool: z3 coerces it
    ctx = _OTHER if kind == "other" else _CTX
    x = z3.Int(f"x{i % 3}", ctx)
    return [x > i, z3.Bool(f"b{i % 4}", ctx), z3.Not(x == i), z3.BoolVal(i % 2 == 0, ctx)][i % 4]


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.integers(0, 20), st.sampled_from(["z3"] * 6 + ["python"])),
                min_size=1, max_size=12))
def test_they_build_what_z3_builds(atoms: list[tuple[int, str]]) -> None:
    xs = [_atom(i, k) for i, k in atoms]
    if all(isinstance(x, bool) for x in xs):
        xs[0] = z3.BoolVal(xs[0], _CTX)
    assert conjunction(xs).eq(z3.And(*xs))
    assert disjunction(xs).eq(z3.Or(*xs))


def test_terms_of_two_contexts_are_refused_as_z3_refuses_them() -> None:
    xs = [_atom(1, "z3"), _atom(2, "other")]
    for mine, theirs in ((conjunction, z3.And), (disjunction, z3.Or)):
        try:
            theirs(*xs)
        except z3.Z3Exception as e:
            want = str(e)
        else:
            raise AssertionError("z3 mixed two contexts")
        try:
            mine(xs)
        except z3.Z3Exception as e:
            assert str(e) == want
        else:
            raise AssertionError("two contexts mixed")
