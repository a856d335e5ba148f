"""Lyons' process operators, the knitting problem and the traffic world (sec. 4.2)."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path
from typing import Any

import pytest

from frob_spec import (
    SPEAKER,
    Bumpers,
    Controller,
    Step,
    WheelControl,
    after,
    lift,
    mk_task,
    run,
    sample,
    time,
    wait,
)
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
L = importlib.import_module("lyons")

DT = 0.01


def leaves(s: Step) -> list[str]:
    return [a.task for a in s.active]


# -- the operators -------------------------------------------------------------------------------

def test_sequential_ends_when_q_ends() -> None:
    steps = run(L.sequential(L.forward(0.3), L.spin(0.2)), ticks=100, dt=DT)
    assert steps[-1].tick == 50 and steps[-1].result == "spin"
    assert leaves(steps[29]) == ["forward"] and leaves(steps[30]) == ["spin"]
    assert steps[30].outputs["wheels"] == (-0.2, 0.2)


@pytest.mark.parametrize(("p", "q", "end"), [(0.3, 0.5, 50), (0.5, 0.3, 50), (0.2, 0.2, 20)])
def test_concurrent_ends_when_both_have_ended(p: float, q: float, end: int) -> None:
    steps = run(L.concurrent(lambda _: L.forward(p), lambda obs: L.beeper(obs, q)), ticks=100,
                dt=DT)
    assert steps[-1].tick == end
    assert steps[-1].result == ("forward", "beeper")
    assert all(s.conflicts == () for s in steps)


def test_concurrent_beeper_beeps_only_while_it_sees_motion() -> None:
    steps = run(L.concurrent(lambda _: L.forward(0.3), lambda obs: L.beeper(obs, 0.5)),
                ticks=100, dt=DT)
    beeps = [s.tick for s in steps if "buzzer" in s.outputs]
    # every 0.1 s from the start, while the wheels move (ticks 0-29, seen one tick later)
    assert beeps == [10, 20, 30]


def test_par_obs_observes_the_other_side_one_tick_late() -> None:
    drive = WheelControl.set_wheel_speeds(lift(lambda t: (t, -t), time()))

    def echo(observed: Any) -> Any:
        return mk_task(Controller({SPEAKER: lift(lambda o: o.get("wheels"), observed)}),
                       after(0.1))

    steps = run(L.concurrent(lambda _: mk_task(drive, after(0.1)), echo), ticks=20, dt=DT)
    assert steps[0].outputs["speaker"] is None  # nothing observed yet at the start tick
    for k in range(1, 10):
        assert steps[k].outputs["speaker"] == steps[k - 1].outputs["wheels"]
        assert steps[k].outputs["speaker"] != steps[k].outputs["wheels"]


def test_par_obs_observation_goes_both_ways() -> None:
    def left(observed: Any) -> Any:  # says what it saw on the wheels
        return mk_task(Controller({SPEAKER: lift(lambda o: o.get("wheels"), observed)}),
                       after(0.05))

    def right(observed: Any) -> Any:  # drives (time, whether it saw the speaker)
        return mk_task(WheelControl.set_wheel_speeds(
            lift(lambda t, o: (t, "speaker" in o), time(), observed)), after(0.05))

    steps = run(L.concurrent(left, right), ticks=10, dt=DT)
    assert steps[0].outputs == {"speaker": None, "wheels": (0.0, False)}
    for k in range(1, 5):
        assert steps[k].outputs == {"speaker": steps[k - 1].outputs["wheels"],
                                    "wheels": (pytest.approx(k * DT), True)}


@pytest.mark.parametrize(("front", "chosen", "end"), [(2.0, "forward", 35), (0.5, "spin", 25)])
def test_conditional_picks_q_by_p_s_value(front: float, chosen: str, end: int) -> None:
    steps = run(L.conditional(L.measure(), L.react), ticks=100, dt=DT, front=front)
    assert steps[-1].result == chosen and steps[-1].tick == end
    assert leaves(steps[4]) == ["measure"] and leaves(steps[5]) == [chosen]


@pytest.mark.parametrize(("bump_at", "end", "result"),
                         [(7, 7, "bumped"), (None, 30, "spin"), (30, 30, "spin")])
def test_disabling_ends_when_the_first_ends(bump_at: int | None, end: int, result: str) -> None:
    bumped: list[Any] = [None] * 100
    if bump_at is not None:
        bumped[bump_at] = 90.0
    stop = wait(Bumpers.bumped).map(lambda _: "bumped")
    steps = run(L.disabling(L.spin(0.3), stop), ticks=100, dt=DT, bumped=bumped)
    # a tie goes to the left process
    assert steps[-1].tick == end and steps[-1].result == result


# -- knitting ------------------------------------------------------------------------------------

BATCH = ("sleeve", "sleeve", "body", "collar", "body")


def test_the_supervisor_sees_the_whole_mixed_batch() -> None:
    steps = run(L.knitting(BATCH), ticks=1000, dt=DT)
    assert steps[-1].status == "done"
    assert steps[-1].result == ("body", BATCH)
    said = [s.outputs["speaker"] for s in steps if "speaker" in s.outputs]
    assert said == [f"knitting {k}" for k in BATCH]
    # each piece is announced one tick after the machine starts knitting it
    for s in steps:
        if "speaker" in s.outputs:
            prev = steps[s.tick - 1]
            assert any(lbl.startswith("knit ") for lbl in leaves(prev))
            assert not any(lbl.startswith("knit ") for lbl in leaves(steps[s.tick - 2]))
    assert all(s.conflicts == () for s in steps)


def test_yarn_changes_only_between_kinds() -> None:
    steps = run(L.knitting(BATCH), ticks=1000, dt=DT)
    machine: list[str] = []
    for s in steps:
        for lbl in leaves(s):
            if lbl.startswith(("knit ", "yarn ", "cut")) and (not machine or machine[-1] != lbl):
                machine.append(lbl)
    assert machine == ["yarn sleeve", "knit sleeve", "cut", "knit sleeve", "cut",
                       "yarn body", "knit body", "cut", "yarn collar", "knit collar", "cut",
                       "yarn body", "knit body", "cut"]


def test_the_stop_key_disables_the_batch() -> None:
    key: list[Any] = [None] * 200
    key[60], key[120] = "x", "s"
    steps = run(L.knitting(BATCH), ticks=1000, dt=DT, key=key)
    assert steps[-1].tick == 120 and steps[-1].result == "stopped"


# -- traffic -------------------------------------------------------------------------------------

def test_cars_are_added_one_per_press() -> None:
    dt = 0.5
    key: list[Any] = [None, "a", None, "h", "x", None, "i", None]
    lbp: list[Any] = [None, None, (), None, None, None, None, None]
    rbp: list[Any] = [None, None, None, None, None, (), None, None]
    out = sample(L.cars(), dt=dt, key=key, lbp=lbp, rbp=rbp)
    assert [len(cs) for cs in out] == [0, 1, 2, 3, 3, 4, 5, 5]
    final = out[-1]  # newest first
    assert [(c.kind, c.velocity, c.born) for c in final] == [
        (L.IGNORE, L.SLOW, 3.0),   # key 'i' at 3.0 s: an odd second, slow
        (L.AVOID, L.SLOW, 2.5),    # right button: always slow
        (L.HIT, L.SLOW, 1.5),      # key 'h' at 1.5 s: slow
        (L.HIT, L.FAST, 1.0),      # left button: always fast
        (L.AVOID, L.FAST, 0.5),    # key 'a' at 0.5 s: an even second, fast
    ]


def test_older_cars_keep_moving_across_switches() -> None:
    dt = 0.5
    out = sample(L.cars(), dt=dt, lbp=[None, (), None, (), None, None])
    first = [next(c for c in cs if c.born == 0.5).position[0] for cs in out[1:]]
    assert first == [L.ROAD_START + L.FAST * dt * k for k in range(5)]


def test_key_velocity_is_chosen_by_press_time() -> None:
    assert [L.choose_vel(t) for t in (0.0, 0.99, 1.0, 2.5, 3.2)] == \
        [L.FAST, L.FAST, L.SLOW, L.FAST, L.SLOW]
    out = sample(L.cars(), dt=0.25, key=[None] * 4 + ["h"] + [None] * 3 + ["h"])
    assert [c.velocity for c in out[-1]] == [L.FAST, L.SLOW]  # at 2.0 s, at 1.0 s


def test_traffic_spec_waits_for_three_cars() -> None:
    steps = run(L.traffic.task, ticks=50, dt=DT, lbp=[None, (), (), None, ()])
    assert steps[-1].tick == 4 and steps[-1].result == "three cars"


def test_specs_are_listed() -> None:
    mod = load_path(EXAMPLES / "lyons.py")
    assert [s.name for s in mod.specs] == ["sequential", "concurrent", "conditional",
                                           "disabling", "mixed_batch", "traffic"]
