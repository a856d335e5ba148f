"""Conjunctions and disjunctions of many z3 terms, built without the Python wrapper's checks.

``z3.And(*xs)`` converts and sort-checks every argument in Python, which for the hundreds
of constraints of an encoding, asked for by every property, was a tenth of a soak. When
every argument is already a Boolean term of one context (as the encoding's always are),
:func:`conjunction` hands them to Z3 as one array: the same term, built in C. Anything
else goes through ``z3.And`` / ``z3.Or`` as before.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import z3

__all__ = ["conjunction", "disjunction"]


def _fast(xs: Sequence[Any], mk: Callable[..., Any]) -> z3.BoolRef | None:
    if not xs or not all(type(x) is z3.BoolRef for x in xs):
        return None
    ctx = xs[0].ctx
    if any(x.ctx is not ctx for x in xs):
        return None
    args = (z3.Ast * len(xs))(*[x.as_ast() for x in xs])
    return z3.BoolRef(mk(ctx.ref(), len(xs), args), ctx)


def conjunction(xs: Sequence[Any]) -> z3.BoolRef:
    """``z3.And(*xs)`` (``xs`` not empty)."""
    got = _fast(xs, z3.Z3_mk_and)
    return z3.And(*xs) if got is None else got


def disjunction(xs: Sequence[Any]) -> z3.BoolRef:
    """``z3.Or(*xs)`` (``xs`` not empty)."""
    got = _fast(xs, z3.Z3_mk_or)
    return z3.Or(*xs) if got is None else got
