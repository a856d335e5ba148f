"""Dwell-time contracts of the primitives, checked against runs on the kinematic robot."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import frob_spec
from checker.contracts import (
    TICK_SLACK,
    Contract,
    contract_of,
    from_declared,
    goto_point_contract,
    linear_settling_time,
    move_contract,
    saturated_settling_time,
    step_info_settling_time,
    turn_contract,
    turn_to_contract,
)
from frob_spec.errors import SpecError
from frob_spec.kinematic import KinematicRobot
from frob_spec.primitives import (
    HEADING_TOL,
    POSITION_TOL,
    SPEED,
    TURN_RATE,
    angle_diff,
    goto_point,
    move,
    turn,
    turn_to,
)
from frob_spec.task import Task

DT = 0.01
FAST = settings(max_examples=30, deadline=None)


def measure(t: Task, robot: KinematicRobot, max_s: float = 60.0) -> float:
    """Seconds from the task's start to the tick its status is done."""
    steps = frob_spec.run(t, ticks=round(max_s / DT), dt=DT, plant=robot,
                          plant_inputs=robot.inputs())
    assert steps[-1].status == "done", f"{t} did not end within {max_s} s"
    return steps[-1].time


def within(c: Contract, d: float) -> None:
    assert c.hi is not None
    assert c.lo <= d <= c.hi, f"measured {d:.3f} s outside [{c.lo:.3f}, {c.hi:.3f}]: {c.source}"


headings = st.floats(0.0, 360.0, exclude_max=True)


# --------------------------------------------------------------------------- linear model


@pytest.mark.parametrize(("k", "e_start", "eps"), [
    (100.0, 3.0, 1.0), (100.0, 0.9, 0.5), (2.0, 0.25, 0.025), (2.0, 0.5, 0.02),
    (1.5, 0.333, 0.05), (1.0, 10.0, 0.001),
])
def test_step_info_settling_matches_the_analytic_formula(k: float, e_start: float,
                                                         eps: float) -> None:
    analytic = math.log(e_start / eps) / k
    assert linear_settling_time(k, e_start, eps) == pytest.approx(analytic, rel=1e-12)
    assert step_info_settling_time(k, e_start, eps) == pytest.approx(analytic, rel=0.01)


def test_no_linear_phase_inside_the_tolerance() -> None:
    assert linear_settling_time(2.0, 0.01, 0.02) == 0.0
    assert step_info_settling_time(2.0, 0.01, 0.02) == 0.0


def _simulate_saturated(e0: float, k: float, upper: float, tol: float, lower: float) -> float:
    """Fine-step integration of de/dt = -clamp(k e, lower, upper) until e <= tol."""
    h, e, t = 1e-4, e0, 0.0
    while e > tol:
        e -= h * min(upper, max(lower, k * e))
        t += h
    return t


@pytest.mark.parametrize(("e0", "k", "upper", "tol", "lower"), [
    (1.0, 2.0, 0.5, 0.02, 0.05),   # all three phases
    (0.1, 2.0, 0.5, 0.02, 0.05),   # starts in the linear phase
    (0.3, 2.0, 0.05, 0.02, 0.05),  # floor == limit: a pure slew
    (0.5, 2.0, 0.3, 0.0, 0.05),    # tol 0 is reached only thanks to the floor
])
def test_saturated_settling_is_exact_for_the_continuous_loop(e0: float, k: float, upper: float,
                                                             tol: float, lower: float) -> None:
    t = saturated_settling_time(e0, k, upper, tol, lower)
    assert t == pytest.approx(_simulate_saturated(e0, k, upper, tol, lower), rel=0.01)


def test_saturations_move_the_settling_time_both_ways() -> None:
    linear_only = saturated_settling_time(0.2, 2.0, 10.0, 0.02)
    with_floor = saturated_settling_time(0.2, 2.0, 10.0, 0.02, lower=0.05)
    with_limit = saturated_settling_time(0.2, 2.0, 0.1, 0.02)
    assert linear_only is not None and with_floor is not None and with_limit is not None
    assert linear_only == pytest.approx(math.log(10.0) / 2.0, rel=1e-3)
    assert with_floor < linear_only < with_limit
    assert saturated_settling_time(0.2, 2.0, 0.5, 0.0) is None  # no floor: never reaches 0


# --------------------------------------------------------------------------- turn_to / turn


@FAST
@given(h0=headings, target=headings, rate=st.floats(10.0, 360.0), tol=st.floats(0.2, 5.0))
def test_turn_to_runs_fit_the_contract(h0: float, target: float, rate: float,
                                       tol: float) -> None:
    t = turn_to(target, rate, tol)
    c = contract_of(t)
    assert c is not None and c.derivation == "derived"
    d = measure(t, KinematicRobot(heading=h0, dt=DT))
    within(c, d)
    # knowing the initial error bounds it from below too
    e0 = abs(angle_diff(target, h0))
    within(turn_to_contract(rate, tol, DT, max_error=e0, min_error=e0), d)


@FAST
@given(h0=headings, delta=st.floats(-720.0, 720.0), rate=st.floats(10.0, 360.0),
       tol=st.floats(0.2, 5.0))
def test_turn_runs_fit_the_contract(h0: float, delta: float, rate: float, tol: float) -> None:
    t = turn(delta, rate, tol)
    c = contract_of(t)
    assert c == turn_contract(delta, rate, tol, DT)
    within(c, measure(t, KinematicRobot(heading=h0, dt=DT)))


def test_turn_to_contract_is_tight() -> None:
    c = contract_of(turn_to(0.0))
    assert c is not None and c.hi is not None
    worst = max(measure(turn_to(0.0), KinematicRobot(heading=h, dt=DT))
                for h in range(0, 360, 15))
    assert worst <= c.hi <= 1.3 * worst + 0.1
    assert c.hi - worst <= (TICK_SLACK + 1) * DT
    assert c.lo == DT  # the start heading may already be on target
    assert measure(turn_to(0.0), KinematicRobot(heading=0.0, dt=DT)) == pytest.approx(DT)


def test_turn_contract_knows_its_error() -> None:
    c = contract_of(turn(90.0))
    assert c is not None and c.hi is not None
    d = measure(turn(90.0), KinematicRobot(heading=33.0, dt=DT))
    assert c.lo <= d <= c.hi <= d + (TICK_SLACK + 1) * DT
    assert d - c.lo <= 2 * DT


def test_turn_to_without_a_positive_rate_or_tol_is_unbounded() -> None:
    assert turn_to_contract(0.0, 1.0).hi is None
    assert turn_to_contract(90.0, 0.0).hi is None


# --------------------------------------------------------------------------- move


@FAST
@given(dist=st.floats(-2.0, 2.0), speed=st.floats(0.05, 1.5), tol=st.floats(0.005, 0.1),
       max_speed=st.floats(0.1, 1.5), h0=headings,
       x0=st.floats(-5.0, 5.0), y0=st.floats(-5.0, 5.0))
def test_move_runs_fit_the_contract(dist: float, speed: float, tol: float, max_speed: float,
                                    h0: float, x0: float, y0: float) -> None:
    t = move(dist, speed, tol)
    c = contract_of(t, max_speed=max_speed)
    assert c == move_contract(dist, speed, tol, DT, max_speed)
    within(c, measure(t, KinematicRobot(x0, y0, h0, dt=DT, max_speed=max_speed)))


def test_move_slower_than_the_floor_drives_at_the_floor() -> None:
    t = move(0.3, 0.01)
    c = contract_of(t)
    assert c is not None
    d = measure(t, KinematicRobot(dt=DT))
    within(c, d)
    assert d == pytest.approx((0.3 - POSITION_TOL) / 0.05, abs=2 * DT)


def test_move_contract_is_tight() -> None:
    for dist in (0.1, 0.5, 1.0, 2.0, 3.0):
        for speed in (0.2, 0.5, 1.0):
            c = contract_of(move(dist, speed))
            assert c is not None and c.hi is not None
            d = measure(move(dist, speed), KinematicRobot(dt=DT))
            assert c.lo <= d <= c.hi <= 1.3 * d + 0.1, (dist, speed, d, c)


def test_speed_limit_lengthens_the_move_bound() -> None:
    fast, slow = (contract_of(move(1.5, 1.0), max_speed=m) for m in (1.0, 0.3))
    assert fast is not None and slow is not None
    assert fast.hi is not None and slow.hi is not None
    assert slow.hi > fast.hi + 2.0 and slow.lo > fast.lo
    d_fast = measure(move(1.5, 1.0), KinematicRobot(dt=DT, max_speed=1.0))
    d_slow = measure(move(1.5, 1.0), KinematicRobot(dt=DT, max_speed=0.3))
    within(fast, d_fast)
    within(slow, d_slow)
    # the bound that ignored the limit would be broken by the limited robot
    assert d_slow > fast.hi


def test_move_already_there_ends_on_the_next_tick() -> None:
    c = contract_of(move(0.01))  # within POSITION_TOL
    assert c is not None
    d = measure(move(0.01), KinematicRobot(dt=DT))
    assert d == pytest.approx(DT)
    within(c, d)


# --------------------------------------------------------------------------- goto_point


@FAST
@given(x0=st.floats(-2.0, 2.0), y0=st.floats(-2.0, 2.0), h0=headings,
       px=st.floats(-2.0, 2.0), py=st.floats(-2.0, 2.0),
       speed=st.floats(0.1, 1.0), tol=st.floats(0.03, 0.1))
def test_goto_point_runs_fit_the_contract(x0: float, y0: float, h0: float, px: float,
                                          py: float, speed: float, tol: float) -> None:
    start = math.hypot(px - x0, py - y0)
    t = goto_point((px, py), speed, tol)
    c = contract_of(t, start_distance_bound=start)
    assert c is not None
    within(c, measure(t, KinematicRobot(x0, y0, h0, dt=DT)))


def test_goto_point_contract_is_tight() -> None:
    for dist in (0.2, 0.5, 1.0, 2.0):
        c = goto_point_contract(dist, SPEED, 0.05, DT)
        assert c.hi is not None
        worst = max(measure(goto_point((dist, 0.0)), KinematicRobot(heading=h, dt=DT))
                    for h in range(0, 360, 30))
        assert worst <= c.hi <= 1.3 * worst + 0.1, (dist, worst, c)


def test_goto_point_needs_a_start_distance() -> None:
    c = contract_of(goto_point((1.0, 2.0)))
    assert c is not None and c.hi is None and c.lo == DT
    assert "start distance unknown" in c.source
    bounded = contract_of(goto_point((1.0, 2.0)), start_distance_bound=3.0)
    assert bounded is not None and bounded.hi is not None


def test_goto_point_too_tight_a_tolerance_is_unbounded() -> None:
    # with tol 0.01 the 0.05 m/s floor sweeps the bearing faster than the robot turns
    c = goto_point_contract(1.0, SPEED, 0.01, DT)
    assert c.hi is None and "circle" in c.source


# --------------------------------------------------------------------------- recognition


def test_contract_of_reads_the_primitives_defaults() -> None:
    assert contract_of(turn_to(45.0)) == turn_to_contract(TURN_RATE, HEADING_TOL, DT)
    assert contract_of(move(1.0)) == move_contract(1.0, SPEED, POSITION_TOL, DT)
    assert contract_of(move(1.0, tol=0.1)) == move_contract(1.0, SPEED, 0.1, DT)
    assert contract_of(turn(30.0), dt=0.02) == turn_contract(30.0, TURN_RATE, HEADING_TOL, 0.02)


def test_contract_of_other_tasks_is_none() -> None:
    @frob_spec.task
    def my_move(d: float) -> Task:
        return move(d)

    assert contract_of(my_move(1.0)) is None
    assert contract_of(frob_spec.wait(frob_spec.after(1.0))) is None
    assert contract_of(move(1.0).then(lambda _: move(1.0))) is None


def test_non_constant_arguments_leave_the_bound_open() -> None:
    c = contract_of(move(1.0, speed=frob_spec.sensor("knob")))
    assert c is not None and c.hi is None and "speed" in c.source
    # a turn by an unknown angle is still a turn of at most 180 deg
    knob = contract_of(turn(frob_spec.sensor("knob")))
    assert knob is not None and knob.hi == turn_to_contract(TURN_RATE, HEADING_TOL, DT).hi


def test_bad_call_is_a_spec_error() -> None:
    with pytest.raises(SpecError, match="bad call of move"):
        contract_of(move(1.0, 0.5, 0.02, 99))


def test_contract_json_and_declared() -> None:
    from frob_spec import declared

    c = from_declared(declared(0.5, 3.0, "gripper closes within 3 s (datasheet)"))
    assert c.to_json() == {"lo": 0.5, "hi": 3.0, "derivation": "declared",
                           "source": "gripper closes within 3 s (datasheet)"}
    assert c.contains(1.0) and not c.contains(3.5) and not c.contains(0.1)
    assert from_declared(declared(0.0, None, "waits for an operator")).to_json()["hi"] is None
    with pytest.raises(SpecError, match="below its lo"):
        declared(2.0, 1.0, "hi below lo")
    with pytest.raises(SpecError, match="finite number of seconds"):
        declared(-1.0, 1.0, "negative")
    with pytest.raises(SpecError, match="says why"):
        declared(0.0, 1.0, " ")
    with pytest.raises(SpecError):
        Contract(0.0, 1.0, "x", derivation="guessed")
