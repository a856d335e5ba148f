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


def test_limits_of_several_contexts_end_each_its_own() -> None:
    short, long_ = z3.Context(), z3.Context()
    s1, s2 = z3.Solver(ctx=short), z3.Solver(ctx=long_)
    s1.add(_hard(short))
    x = z3.Int("x", long_)
    s2.add(x > 1)
    with interrupt_after(long_, 30), interrupt_after(short, 0.1):
        assert s1.check() == z3.unknown  # its own limit passed
        assert s2.check() == z3.sat  # the other's has not: not interrupted


def test_a_forked_process_has_limits_of_its_own() -> None:
    import multiprocessing

    parent = z3.Context()
    with interrupt_after(parent, 5):  # the parent's watchdog thread is started here
        assert z3.Solver(ctx=parent).check() == z3.sat
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(1) as pool:
        assert pool.apply(_interrupted_in_child) == "unknown"


def _interrupted_in_child() -> str:
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    s.add(_hard(ctx))
    with interrupt_after(ctx, 0.1):
        return str(s.check())
