"""A refuted candidate is blocked by the order of its phases: the chain of neighbours
states exactly what every pair would; and one environment is replayed once."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.check import CheckOptions, order_of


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


def test_candidates_of_one_environment_are_replayed_once(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # goto_point's deadline: its candidates differ in the order of phases, not in what the
    # replay is fed; each is still counted as tried, the run is made once
    import checker.check as check_module
    from frob_spec.loader import load_path

    runs: list[int] = []
    real = check_module.replay

    def counted(*args: Any, **kw: Any) -> Any:
        runs.append(1)
        return real(*args, **kw)

    monkeypatch.setattr(check_module, "replay", counted)
    m = load_path(Path(__file__).parents[2] / "examples" / "goto_point.py")
    sp = next(s for s in m.specs if s.name == "goto_pioneer")
    got = {r.property: r for r in check_module.check_spec(sp, sp.name,
                                                         CheckOptions(out=tmp_path))}
    r = got["deadline 30s"]
    assert r.verdict == "UNKNOWN" and "8 candidate counterexamples tried" in r.reason
    assert len(runs) == 1
