"""Seconds to ticks: each rounding rule against its exact definition, and one home for them."""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec.ticks import (
    first_tick_at_or_after,
    last_tick_at_or_before,
    nearest_tick,
    tick_at,
    ticks_for,
)

ROOT = Path(__file__).resolve().parents[1]
DTS = ["0.001", "0.005", "0.01", "0.02", "0.05", "0.1", "0.25", "0.5", "1"]

# a time with up to four decimals (as specs write them) and a tick length, exactly and as floats
times = st.tuples(st.integers(0, 10_000_000), st.sampled_from(DTS))


def _exact(n: int, dt: str) -> tuple[Fraction, Fraction, float, float]:
    s, d = Fraction(n, 10_000), Fraction(dt)
    return s, d, float(s), float(d)


@settings(max_examples=400, derandomize=True, deadline=None)
@given(times)
def test_first_and_last_tick_are_the_exact_ones(t: tuple[int, str]) -> None:
    s, d, fs, fd = _exact(*t)
    first = first_tick_at_or_after(fs, fd)
    assert first * d >= s and (first == 0 or (first - 1) * d < s)
    last = last_tick_at_or_before(fs, fd)
    assert last * d <= s < (last + 1) * d
    assert ticks_for(fs, fd) == max(1, first)


@settings(max_examples=400, derandomize=True, deadline=None)
@given(times)
def test_the_nearest_tick_rounds_halves_up(t: tuple[int, str]) -> None:
    s, d, fs, fd = _exact(*t)
    k = nearest_tick(fs, fd)
    assert abs(k * d - s) <= d / 2
    assert abs(k * d - s) < d / 2 or k * d > s  # a tie goes to the later tick


@settings(max_examples=400, derandomize=True, deadline=None)
@given(times)
def test_a_time_is_at_a_tick_exactly_when_it_is_a_whole_number_of_ticks(t: tuple[int, str]) -> None:
    s, d, fs, fd = _exact(*t)
    assert tick_at(fs, fd) == (s / d if (s / d).denominator == 1 else None)
    k = int(s // d)
    assert tick_at(k * fd, fd) == k  # the time a recorder writes, k * dt in floats


def test_no_second_copy_of_the_seconds_to_ticks_rule() -> None:
    """Every part rounds seconds to ticks through frob_spec.ticks: a floor, ceil, round or
    int of a quotient by a tick length, or a tolerance literal next to one, anywhere else is
    a copy of the rule that can drift from it (two epsilons once did)."""
    by_dt = re.compile(r"\b(math\.floor|math\.ceil|round|int)\([^()]*/\s*[\w.]*\bdt\b")
    eps = re.compile(r"\b1e-(6|9)\b")
    found = []
    for folder in ("frob_spec", "checker", "runtime"):
        for f in sorted((ROOT / folder).rglob("*.py")):
            if f.relative_to(ROOT).as_posix() == "frob_spec/ticks.py":
                continue
            for n, line in enumerate(f.read_text().splitlines(), 1):
                if by_dt.search(line) or (eps.search(line) and "dt" in line):
                    found.append(f"{f.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not found, "\n".join(found)
