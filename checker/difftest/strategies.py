"""The harness's grammar as hypothesis strategies, and a hunt that shrinks what it finds.

hypothesis is a development dependency: this is the one module of the harness that
imports it. :func:`specs` draws a :class:`~checker.difftest.grammar.SpecTerm` with every
choice made by hypothesis (so it shrinks structurally: smaller numbers are simpler
options); :func:`hunt` runs hypothesis until
the oracle reports a finding, and returns the judgement of the minimal case hypothesis
shrank it to (the spec and its environments shrink together).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from checker.difftest.grammar import SpecTerm, draw_spec
from checker.difftest.oracle import Finding, Judgement, judge

__all__ = ["DataChooser", "specs", "hunt"]


class DataChooser:
    """Choices drawn by hypothesis (``draw`` of a composite strategy or ``st.data()``)."""

    def __init__(self, draw: Callable[[Any], Any]) -> None:
        self.draw = draw

    def int(self, lo: int, hi: int) -> int:
        return int(self.draw(st.integers(lo, hi)))


@st.composite
def specs(draw: Any, size: int = 9) -> SpecTerm:
    """A drawn spec (hypothesis shrinks its choices)."""
    return draw_spec(DataChooser(draw), size)


class _Seeded:
    """Environment choices from hypothesis' data, so environments shrink with the spec."""

    def __init__(self, data: Any) -> None:
        self.data = data

    def int(self, lo: int, hi: int) -> int:
        return int(self.data.draw(st.integers(lo, hi)))


def hunt(max_examples: int = 200, *, wanted: Callable[[Finding], bool] = lambda f: f.soundness,
         size: int = 9, timeout: float = 2.0, seed: int | None = None) -> Judgement | None:
    """Draw specs and environments with hypothesis until the oracle reports a finding that
    ``wanted`` accepts; the judgement of the minimal failing case (None: none found)."""
    found: list[Judgement] = []

    @settings(max_examples=max_examples, deadline=None, database=None,
              derandomize=seed is None, suppress_health_check=list(HealthCheck),
              report_multiple_bugs=False)
    @given(st.data())
    def probe(data: Any) -> None:
        term = data.draw(specs(size))
        j = judge(term, env_chooser=_Seeded(data), timeout=timeout)
        if any(wanted(f) for f in j.findings):
            found.append(j)
            raise AssertionError(j.findings[0].message)

    if seed is not None:
        from hypothesis import seed as with_seed

        probe = with_seed(seed)(probe)
    try:
        probe()
    except AssertionError:
        return found[-1] if found else None
    return None
