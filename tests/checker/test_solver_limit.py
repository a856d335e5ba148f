"""The hard limit of a z3 call: a call past its limit is interrupted and answers unknown."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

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


def test_the_limit_says_whether_it_fired() -> None:
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    s.add(_hard(ctx))
    with interrupt_after(ctx, 0.1) as limit:
        s.check()
    assert limit.fired
    quick = z3.Context()
    with interrupt_after(quick, 5) as limit:
        assert z3.Solver(ctx=quick).check() == z3.sat
    assert not limit.fired


def test_an_interrupt_between_calls_drops_what_is_added_next() -> None:
    # the z3 behaviour the limit guards against: an assertion added after a stray
    # interrupt is dropped, and the check answers sat of a formula it never saw
    ctx = z3.Context()
    s = z3.SimpleSolver(ctx=ctx)
    x = z3.Int("x", ctx)
    ctx.interrupt()
    s.add(z3.And(x > 1, x < 0))
    assert s.check() == z3.sat and len(s.assertions()) == 0


def test_a_certificate_re_check_interrupted_between_its_parts_is_no_answer(
        monkeypatch: Any) -> None:
    """Under load the watchdog fired while a certificate's next part was added: the part
    was dropped and the re-check said "satisfiable" of an unsat certificate (a PROVEN lost
    at random). Whatever an interrupted context answers is inconclusive."""
    import contextlib

    import checker.certificate as certificate
    from checker.solver_limit import Limit

    text = ("(declare-fun x () Int)\n"
            "(assert (or (and (> x 1) (< x 0)) (and (> x 2) (< x 1))))\n")
    assert certificate.solve_unsat(text, 5.0) == (True, "unsat")

    @contextlib.contextmanager
    def fired_at_once(ctx: z3.Context, seconds: float) -> Iterator[Limit]:
        limit = Limit()
        limit.fired = True
        ctx.interrupt()  # as if it had landed between two calls
        yield limit

    monkeypatch.setattr(certificate, "interrupt_after", fired_at_once)
    ok, said = certificate.solve_unsat(text, 5.0)
    assert not ok and "inconclusive" in said and "satisfiable" not in said
