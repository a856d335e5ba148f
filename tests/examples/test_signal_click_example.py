"""SIGNAL's click detector (sec. 2.6, 4.8): boundaries, and a property against a reference."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec import NO_EVENT, run, sample
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
C = importlib.import_module("signal_click")

D = C.DELTA


def reference(presses: list[bool], delta: int) -> dict[int, str]:
    """The detector in plain Python: {tick: output}."""
    out: dict[int, str] = {}
    opened: int | None = None
    seen = False
    for k, pressed in enumerate(presses):
        if opened is None:
            if pressed:
                opened, seen = k, False
        else:
            seen = seen or pressed
            if k == opened + delta:
                out[k] = "DOUBLE" if seen else "SINGLE"
                opened = None
    return out


def lbp_stream(ticks: int, presses: set[int]) -> list[Any]:
    return [() if k in presses else None for k in range(ticks)]


def by_task(ticks: int, presses: set[int], delta: int = D) -> dict[int, str]:
    steps = run(C.click_loop(delta), ticks=ticks, dt=C.DT, lbp=lbp_stream(ticks, presses))
    out = {}
    for s in steps:
        for topic, payload in s.events.get("sent", []):
            assert topic == C.TOPIC
            out[s.tick] = payload
    return out


def by_event(ticks: int, presses: set[int], delta: int = D) -> dict[int, str]:
    values = sample(C.clicks(delta), dt=C.DT, lbp=lbp_stream(ticks, presses))
    return {k: v for k, v in enumerate(values) if v is not NO_EVENT}


DETECTORS = [by_task, by_event]


@pytest.mark.parametrize("detect", DETECTORS)
@pytest.mark.parametrize(("second", "want"), [
    (None, {5 + D: "SINGLE"}),
    (5 + 1, {5 + D: "DOUBLE"}),
    (5 + D - 1, {5 + D: "DOUBLE"}),                     # just under the boundary
    (5 + D, {5 + D: "DOUBLE"}),                         # exactly at it
    (5 + D + 1, {5 + D: "SINGLE", 6 + 2 * D: "SINGLE"}),  # just over: it opens a new window
])
def test_the_delta_boundary(detect: Any, second: int | None, want: dict[int, str]) -> None:
    presses = {5} if second is None else {5, second}
    assert detect(60, presses) == want


@pytest.mark.parametrize("detect", DETECTORS)
def test_presses_inside_the_window_are_absorbed(detect: Any) -> None:
    # a triple click is one double; the next press after the window starts afresh
    assert detect(80, {3, 5, 8, 13, 20}) == {3 + D: "DOUBLE", 20 + D: "SINGLE"}


@pytest.mark.parametrize("detect", DETECTORS)
def test_delta_is_a_parameter(detect: Any) -> None:
    assert detect(40, {2, 6}, delta=3) == {5: "SINGLE", 9: "SINGLE"}
    assert detect(40, {2, 5}, delta=3) == {5: "DOUBLE"}


@settings(max_examples=60, deadline=None)
@given(presses=st.sets(st.integers(1, 119), max_size=25), delta=st.integers(1, 15))
def test_both_versions_match_the_reference(presses: set[int], delta: int) -> None:
    ticks = 120
    want = reference([k in presses for k in range(ticks)], delta)
    assert by_event(ticks, presses, delta) == want
    assert by_task(ticks, presses, delta) == want


def test_the_beeper_spec_beeps_high_for_double() -> None:
    lbp = lbp_stream(60, {5, 7, 30})
    steps = run(C.click_beeper.task, ticks=60, dt=C.DT, lbp=lbp)
    beeps = {s.tick: s.outputs["buzzer"][0] for s in steps if "buzzer" in s.outputs}
    assert beeps == {5 + D: 880.0, 30 + D: 440.0}


def test_specs_are_listed() -> None:
    mod = load_path(EXAMPLES / "signal_click.py")
    assert [s.name for s in mod.specs] == ["double_click", "click_beeper"]
    assert all(s.robot is not None and s.robot.has("Keyboard") for s in mod.specs)
