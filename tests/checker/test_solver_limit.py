"""The hard limit of a z3 call: a call past its limit is interrupted and answers unknown."""

from __future__ import annotations

import time

import z3

from checker.solver_limit import interrupt_after


def _hard(ctx: z3.Context) -> z3.BoolRef:
    # Fermat's cubes: no solution exists and z3 cannot show it
    x, y, w = (z3.Int(n, ctx) for n in "xyw")
    return z3.And(x > 0, y > 0, w > 0, x * x * x + y * y * y == w * w * w)


def test_an_interrupted_check_answers_unknown() -> None:
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)  # no soft timeout at all: only the interrupt can end it
    s.add(_hard(ctx))
    t0 = time.perf_counter()
    with interrupt_after(ctx, 0.2):
        r = s.check()
    assert r == z3.unknown
    assert time.perf_counter() - t0 < 60  # it ended (generous: the machine may be loaded)


def test_a_quick_check_is_not_interrupted_later() -> None:
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    x = z3.Int("x", ctx)
    s.add(x > 1)
    with interrupt_after(ctx, 0.05):
        assert s.check() == z3.sat
    time.sleep(0.7)  # past the limit: the cancelled timer must not interrupt what follows
    s.add(x < 5)
    assert s.check() == z3.sat
