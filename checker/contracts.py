"""Dwell-time contracts: how long each primitive motion task can run.

Continuous motion enters the checker only through these bounds. A
:class:`Contract` says a task, once started, ends no sooner than ``lo`` and no
later than ``hi`` seconds (``hi=None``: no bound is known). Derived contracts
come from the closed loop the primitives of :mod:`frob_spec.primitives` run in
(today :class:`frob_spec.kinematic.KinematicRobot`); declared ones come from the
spec's author (:func:`frob_spec.declared`, :func:`from_declared`).

The derivation, for a loop that drives an error ``e`` to a tolerance:

* the controller is a P-loop of gain ``k`` on ``e`` whose command is clamped to
  ``[lower, upper]``, so ``de/dt = -clamp(k e, lower, upper)``;
* saturated phase: at ``upper`` while ``e > upper / k`` (a straight slew);
* linear phase: ``de/dt = -k e``, the first-order closed loop ``k / (s + k)``,
  from ``upper / k`` down to ``max(tol, lower / k)``. Its settling time is taken
  from :func:`control.step_info` with the threshold set to ``tol / e_switch``
  and cross-checked against the analytic ``ln(e_switch / tol) / k``;
* floor phase: at ``lower`` from ``lower / k`` to ``tol`` (the floor makes the
  end faster than the linear model would be, the upper limit makes the start
  slower; the sum of the phases is exact for the continuous loop).

Acceleration phase (optional; a plant whose speed cannot jump, such as the
physics robot of :mod:`runtime`): with ``accel`` (m/s^2) and ``turn_accel``
(deg/s^2) given, the plant changes its speed / turn rate by at most that much
per second; without them (the default) the plant follows every command at once,
as the kinematic robot does.

* ``move`` and ``goto_point``'s drive: the plant reaches the commanded speed
  within ``upper / accel`` of the start; from then on it follows the speed law,
  whose own slowing down ``k * upper`` must not exceed ``accel`` (otherwise no
  bound). The remaining error is then at most the initial one, so
  ``upper / accel`` is added to ``hi``.
* the heading loop of such a plant brakes at ``turn_accel / 2``:
  ``w = min(rate, k e, sqrt(turn_accel * e))``. Spinning up costs at most
  ``rate / turn_accel``; the braking curve costs at most ``rate / turn_accel``
  more (``integral of max(0, 1/sqrt(turn_accel e) - 1/rate) de``), so
  ``2 rate / turn_accel`` is added to ``hi``. ``goto_point``'s align phase uses
  the braked rate ``min(rate, sqrt(turn_accel e))`` in place of ``rate``.

Lower bounds are unchanged: a plant that is slower to start is not faster.

Every derived contract is for a plant that starts the primitive **at rest** (after a
stop, a turn in place, or another primitive that ended at its goal). One started while
the robot still moves, such as a ``move(-0.2)`` right after driving forward at 0.4 m/s,
must first cancel that speed, and the physics robot can then take longer (or, moving the
right way fast, less) than the contract says: the cross-check of such a run raises a
``contract`` alarm, and the proofs do not cover it from there. Brake first (a short
``set_speed(0)``), as ``examples/charon_modes.py`` does before it backs off.

The evaluator samples the loop every ``dt`` with the command held over the tick
(forward Euler). The clamped command is monotone in ``e`` and ``k dt <= 1``, so
the sampled error never lags the continuous one; the task ends on the first
tick the condition holds, which is at most one tick after the continuous time,
plus one tick when the condition is a strict inequality met with equality.
Hence :data:`TICK_SLACK` ticks are added to every derived ``hi``. Lower bounds
use the largest speed the loop can command, minus one tick for rounding, and
are never below one tick: a task's terminating condition is looked at only
from the tick after it starts.

>>> c = turn_to_contract(rate=90.0, tol=1.0)
>>> round(c.lo, 2), round(c.hi, 3)
(0.01, 2.009)
"""

from __future__ import annotations

import functools
import inspect
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from frob_spec import primitives
from frob_spec.contract import Declared
from frob_spec.do import TaskFunction
from frob_spec.errors import SpecError
from frob_spec.interval import Interval
from frob_spec.primitives import TURN_RATE
from frob_spec.task import Task

if TYPE_CHECKING:
    import control

__all__ = [
    "PLANT_ACCEL",
    "PLANT_TURN_ACCEL",
    "Contract",
    "from_declared",
    "contract_of",
    "turn_to_contract",
    "turn_contract",
    "move_contract",
    "move_contract_over",
    "goto_point_contract",
    "preload",
    "first_order_loop",
    "linear_settling_time",
    "step_info_settling_time",
    "saturated_settling_time",
    "TICK_SLACK",
    "MOVE_GAIN",
    "GOTO_GAIN",
    "MIN_SPEED",
    "GOTO_DRIVE_ANGLE",
]

# The acceleration limits of the physics runtime's default robot (wheels that gain at most
# 4 m/s^2, radius 0.2 m; runtime.controllers.contract_limits, kept equal by a test). The
# checker derives its contracts with them, so a proof covers the robot the spec runs on,
# not only the kinematic robot that follows every command at once.
PLANT_ACCEL = 4.0  # m/s^2
PLANT_TURN_ACCEL = math.degrees(4.0 / 0.2)  # deg/s^2

TICK_SLACK = 2  # ticks added to every derived upper bound (see the module docstring)

# The constants of the primitives' control laws (literals in frob_spec/primitives.py;
# the contract tests run the primitives, so a change there shows up as a failure here).
MOVE_GAIN = 2.0  # 1/s: move's speed = 2.0 * remaining distance
GOTO_GAIN = 1.5  # 1/s: goto_point's speed = 1.5 * distance to the point
MIN_SPEED = 0.05  # m/s: the floor of both speed laws
GOTO_DRIVE_ANGLE = 45.0  # deg: goto_point drives only while its heading error is at most this


@dataclass(frozen=True)
class Contract:
    """A dwell-time bound: the task ends within ``[lo, hi]`` seconds of its start.

    Parameters
    ----------
    lo:
        Least duration, seconds (at least one tick for a task that takes time).
    hi:
        Greatest duration, seconds; ``None`` when no bound is known.
    source:
        One line saying where the bound comes from.
    derivation:
        ``"derived"`` (from a closed-loop model) or ``"declared"`` (by the author).
    """

    lo: float
    hi: float | None
    source: str
    derivation: str = "derived"

    def __post_init__(self) -> None:
        if self.derivation not in ("derived", "declared"):
            raise SpecError(f"contract derivation must be 'derived' or 'declared', "
                            f"got {self.derivation!r}")
        if not (math.isfinite(self.lo) and self.lo >= 0.0):
            raise SpecError(f"contract lower bound must be a finite number >= 0, got {self.lo!r}")
        if self.hi is not None and not (math.isfinite(self.hi) and self.hi >= self.lo):
            raise SpecError(f"contract upper bound must be finite and >= lo={self.lo:g}, "
                            f"got {self.hi!r}", hint="use hi=None for 'no bound'")

    @property
    def bounded(self) -> bool:
        """Whether the task is known to end (``hi`` is not ``None``)."""
        return self.hi is not None

    def contains(self, duration: float) -> bool:
        """Whether a measured duration (seconds) satisfies the contract."""
        return self.lo <= duration and (self.hi is None or duration <= self.hi)

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict (``hi`` is ``null`` when unbounded)."""
        return {"lo": self.lo, "hi": self.hi, "source": self.source,
                "derivation": self.derivation}


def from_declared(d: Declared) -> Contract:
    """The contract an author declared (:func:`frob_spec.declared`) in this module's terms:
    the checker trusts it, and runs are checked against it.

    >>> from frob_spec import declared
    >>> from_declared(declared(1.0, 5.0, "arm settles within 5 s (datasheet)")).derivation
    'declared'
    """
    return Contract(d.lo, d.hi, d.why, "declared")


# --------------------------------------------------------------------------- linear loop


def _control() -> Any:
    """python-control, imported where a contract is first derived: importing it (with
    scipy.signal and matplotlib) takes seconds, which no command that derives none should
    pay (``--help``, ``--version``, ``list``)."""
    import control as ct

    return ct


def preload() -> None:
    """Import what deriving a contract needs now: a process about to fork workers that
    derive contracts does it once for them all (each would pay the seconds again)."""
    _control()


def first_order_loop(k: float) -> control.TransferFunction:
    """The linear part of a saturated P-loop: ``k / (s + k)``, an integrator under gain ``k``."""
    if not k > 0:
        raise ValueError(f"loop gain must be > 0, got {k!r}")
    return _control().TransferFunction([k], [1.0, k])


def linear_settling_time(k: float, e_start: float, eps: float) -> float:
    """Time for ``de/dt = -k e`` to go from ``e_start`` to ``eps``: ``ln(e_start/eps)/k``."""
    if e_start <= eps:
        return 0.0
    return math.log(e_start / eps) / k


@functools.lru_cache(maxsize=256)
def step_info_settling_time(k: float, e_start: float, eps: float) -> float:
    """Settling time of :func:`first_order_loop` from ``e_start`` into ``eps``, by ``step_info``.

    The error of a step response is ``1 - y``, so settling an error ``e_start``
    into ``eps`` is settling the unit step within ``eps / e_start``. ``step_info``
    reports the first grid time after the last sample outside the band, so the
    answer is at most one grid step (``t / 2000``, or ``3 / (k 20000)`` for a
    very short settle) above the exact one.
    """
    if e_start <= eps:
        return 0.0
    t_exact = linear_settling_time(k, e_start, eps)
    # step_info also measures the rise time, so the grid must reach 90 % (t = ln 10 / k)
    end = max(2.0 * t_exact, 3.0 / k)
    n = min(20_001, max(4001, math.ceil(end / (t_exact / 2000.0)) + 1))
    grid = np.linspace(0.0, end, n)
    info = _control().step_info(first_order_loop(k), T=grid,
                                SettlingTimeThreshold=eps / e_start)
    return float(info["SettlingTime"])


def _linear_phase(k: float, e_start: float, eps: float) -> float:
    analytic = linear_settling_time(k, e_start, eps)
    if analytic == 0.0:
        return 0.0
    numeric = step_info_settling_time(k, e_start, eps)
    grid_step = max(2.0 * analytic, 3.0 / k) / 20_000
    if abs(numeric - analytic) > 0.01 * analytic + grid_step:  # model and formula must agree
        raise ArithmeticError(f"step_info settling {numeric:g} s disagrees with "
                              f"ln(e/eps)/k = {analytic:g} s")
    return max(numeric, analytic)


@dataclass(frozen=True)
class _Phases:
    slew: float
    linear: float
    floor: float

    @property
    def total(self) -> float:
        return self.slew + self.linear + self.floor


def saturated_settling_time(e0: float, k: float, upper: float, tol: float,
                            lower: float = 0.0) -> float | None:
    """Time for ``de/dt = -clamp(k e, lower, upper)`` to bring ``e0`` to ``tol``.

    ``None`` when it never gets there (``tol <= 0`` with no floor).

    >>> round(saturated_settling_time(1.0, 2.0, 0.5, 0.02, lower=0.05), 2)
    2.75
    """
    p = _phases(e0, k, upper, tol, lower)
    return None if p is None else p.total


def _phases(e0: float, k: float, upper: float, tol: float, lower: float,
            cross_check: bool = True) -> _Phases | None:
    if not (k > 0 and upper > 0 and 0 <= lower <= upper):
        raise ValueError(f"need k > 0 and 0 <= lower <= upper > 0, got k={k}, "
                         f"lower={lower}, upper={upper}")
    e = e0
    slew = linear = floor = 0.0
    e_sat, e_floor = upper / k, lower / k
    if e > max(e_sat, tol):
        slew = (e - max(e_sat, tol)) / upper
        e = max(e_sat, tol)
    if e > max(e_floor, tol):
        if max(e_floor, tol) <= 0:
            return None
        if cross_check:
            linear = _linear_phase(k, e, max(e_floor, tol))
        else:
            linear = linear_settling_time(k, e, max(e_floor, tol))
        e = max(e_floor, tol)
    if e > tol:
        if lower <= 0:
            return None
        floor = (e - tol) / lower
    return _Phases(slew, linear, floor)


def _fmt(x: float) -> str:
    return f"{x:g}"


# --------------------------------------------------------------------------- primitives


def turn_to_contract(rate: float, tol: float, dt: float = 0.01, max_error: float = 180.0,
                     min_error: float = 0.0, name: str = "turn_to", *,
                     turn_accel: float | None = None) -> Contract:
    """Contract of ``turn_to`` at ``rate`` deg/s to within ``tol`` deg.

    The heading loop of the plant is a P-loop of gain ``1/dt`` saturated at
    ``rate``. ``max_error`` bounds the initial heading error (180 deg when the
    start heading is unknown); ``min_error`` (0 when unknown) gives the lower
    bound: the error shrinks by at most ``rate`` deg/s. ``turn_accel`` (deg/s^2):
    the plant's angular acceleration limit (see the module docstring).
    """
    k = 1.0 / dt
    e_max = min(abs(float(max_error)), 180.0)
    e_min = min(abs(float(min_error)), e_max)
    lo = max(dt, (e_min - tol) / rate - dt) if rate > 0 else dt
    head = f"{name}: P-loop k={_fmt(k)}/s saturated at {_fmt(rate)} deg/s"
    if not rate > 0:
        return Contract(dt, None, f"{head}: a rate <= 0 never turns")
    if not tol > 0:
        return Contract(dt, None, f"{head}: |error| < {_fmt(tol)} deg never holds")
    p = _phases(e_max, k, rate, tol, 0.0)
    assert p is not None  # tol > 0: the linear phase ends
    spin = _spin_cost(rate, turn_accel)
    if spin is None:
        return Contract(dt, None, f"{head}: turn acceleration must be > 0")
    hi = max(dt, p.total + spin + TICK_SLACK * dt)
    extra = f" + {spin:.2f} s spin-up and braking" if spin else ""
    return Contract(lo, hi, f"{head}: worst initial error {_fmt(e_max)} deg -> "
                            f"{p.slew:.2f} s slew + {p.linear:.2f} s settle{extra} + "
                            f"{TICK_SLACK} ticks")


def _spin_cost(rate: float, turn_accel: float | None) -> float | None:
    """What spinning up to ``rate`` and braking at ``turn_accel / 2`` add (None: bad limit)."""
    if turn_accel is None:
        return 0.0
    if not turn_accel > 0:
        return None
    return 2.0 * rate / turn_accel


def _ramp_cost(k: float, upper: float, accel: float | None) -> float | None:
    """What reaching speed ``upper`` at ``accel`` adds; None when the plant cannot follow
    the speed law's own deceleration ``k * upper``."""
    if accel is None:
        return 0.0
    if not accel > 0 or k * upper > accel:
        return None
    return upper / accel


def turn_contract(delta: float, rate: float, tol: float, dt: float = 0.01, *,
                  turn_accel: float | None = None) -> Contract:
    """Contract of ``turn(delta)``: the initial error is ``delta`` wrapped into [-180, 180)."""
    e0 = abs(primitives.angle_diff(float(delta), 0.0))
    return turn_to_contract(rate, tol, dt, max_error=e0, min_error=e0,
                            name=f"turn({_fmt(float(delta))})", turn_accel=turn_accel)


def _speeds(speed: float, max_speed: float) -> tuple[float, float]:
    """(upper, lower) speed limits of the primitives' speed laws after the plant's clamp."""
    # max(MIN_SPEED, min(speed, k d)): a speed below the floor still drives at the floor.
    return min(max_speed, max(MIN_SPEED, speed)), min(max_speed, MIN_SPEED)


def move_contract(dist: float, speed: float, tol: float, dt: float = 0.01,
                  max_speed: float = 1.0, *, accel: float | None = None) -> Contract:
    """Contract of ``move(dist, speed, tol)`` on a plant clamping speed to ``max_speed``.

    The remaining distance follows a P-loop of gain 2/s saturated above at
    ``min(speed, max_speed)`` and below at 0.05 m/s. ``accel`` (m/s^2): the
    plant's acceleration limit (see the module docstring).
    """
    goal = abs(float(dist))
    head = f"move({_fmt(float(dist))}): P-loop k={_fmt(MOVE_GAIN)}/s"
    if not max_speed > 0:
        return Contract(dt, None, f"{head}: the plant's max speed {_fmt(max_speed)} never moves")
    upper, lower = _speeds(speed, max_speed)
    head += f" saturated in [{_fmt(lower)}, {_fmt(upper)}] m/s"
    lo = max(dt, (goal - tol) / upper - dt)
    p = _phases(goal, MOVE_GAIN, upper, tol, lower)
    if p is None:  # unreachable with lower > 0; kept for a zero floor
        return Contract(dt, None, f"{head}: never within tol {_fmt(tol)} m")
    ramp = _ramp_cost(MOVE_GAIN, upper, accel)
    if ramp is None:
        return Contract(dt, None, f"{head}: the plant's acceleration {accel!r} m/s^2 cannot "
                                  f"follow the speed law's slowing down")
    hi = max(dt, p.total + ramp + TICK_SLACK * dt)
    extra = f" + {ramp:.2f} s speeding up" if ramp else ""
    return Contract(lo, hi, f"{head}: {_fmt(goal)} m -> {p.slew:.2f} s slew + "
                            f"{p.linear:.2f} s settle + {p.floor:.2f} s at the floor{extra} + "
                            f"{TICK_SLACK} ticks")


def move_contract_over(goal: Interval, speed: float, tol: float, dt: float = 0.01,
                       max_speed: float = 1.0, *, accel: float | None = None) -> Contract:
    """Contract of ``move(dist, speed, tol)`` for every ``abs(dist)`` in ``goal`` (``goal.lo
    >= 0``): the least duration is the shortest move's, the greatest the longest's (both
    grow with the distance, which the tests hold)."""
    short = move_contract(goal.lo, speed, tol, dt, max_speed, accel=accel)
    long = move_contract(goal.hi, speed, tol, dt, max_speed, accel=accel)
    head = f"move(|dist| in [{_fmt(goal.lo)}, {_fmt(goal.hi)}])"
    return Contract(short.lo, long.hi, f"{head}: the longest is {long.source}")


def _upper_integral(f: Callable[[float], float], a: float, b: float, n: int = 200) -> float:
    """Right Riemann sum of an increasing ``f`` on [a, b]: an upper bound of its integral."""
    h = (b - a) / n
    return sum(f(a + (i + 1) * h) for i in range(n)) * h


def goto_point_contract(distance_bound: float | None, speed: float, tol: float,
                        dt: float = 0.01, max_speed: float = 1.0, rate: float = TURN_RATE,
                        max_error: float = 180.0, *, accel: float | None = None,
                        turn_accel: float | None = None) -> Contract:
    """Contract of ``goto_point(p, speed, tol)`` started at most ``distance_bound`` m from ``p``.

    Phases: turn on the spot until the heading error is at most 45 deg (speed 0);
    then align while driving: moving at ``v`` with error ``e`` at distance ``d``
    turns the bearing at ``v sin(e) / d`` rad/s, at most ``g sin(e)`` with ``g``
    the largest ``v / d`` the speed law allows before the end, so the error
    falls at least as fast as ``de/dt = -(rate - g sin e)`` (no progress is
    counted while it falls to ``e1``); then drive with the error below ``e1``,
    i.e. the distance P-loop of gain 1.5/s with every speed scaled by
    ``cos(e1)``. ``e1`` is chosen to make the bound least. ``hi`` is ``None``
    without a start distance bound, or when the turn rate cannot out-turn the
    bearing drift (the robot could circle the point). ``accel`` and
    ``turn_accel``: the plant's acceleration limits (see the module docstring).
    """
    head = f"goto_point: steer at {_fmt(rate)} deg/s, drive within {_fmt(GOTO_DRIVE_ANGLE)} deg"
    if distance_bound is None:
        return Contract(dt, None, f"{head}: start distance unknown, no bound on the time")
    if not (tol > 0 and max_speed > 0 and rate > 0):
        return Contract(dt, None, f"{head}: tol, max speed and rate must be > 0 to end")
    upper, lower = _speeds(speed, max_speed)

    def vcap(d: float) -> float:
        return min(upper, max(lower, GOTO_GAIN * d))

    # largest bearing rate per unit sin(e), over the distances before the end (d >= tol);
    # the bearing moves a little more than v dt sin(e) / d in one tick, hence d - v dt.
    worst = 0.0
    for d in (tol, max(tol, lower / GOTO_GAIN), max(tol, upper / GOTO_GAIN)):
        if d - vcap(d) * dt <= 0:
            return Contract(dt, None, f"{head}: tol {_fmt(tol)} m is within one tick's travel")
        worst = max(worst, vcap(d) / (d - vcap(d) * dt))
    g = math.degrees(worst)
    drive = math.radians(GOTO_DRIVE_ANGLE)
    if rate <= g * math.sin(drive):
        return Contract(dt, None, f"{head}: bearing drift up to {g * math.sin(drive):.0f} deg/s "
                                  f"is not below the turn rate; the robot may circle the point")
    turn = max(0.0, min(abs(max_error), 180.0) - GOTO_DRIVE_ANGLE) / rate
    spin = _spin_cost(rate, turn_accel)
    ramp = _ramp_cost(GOTO_GAIN, upper, accel)
    if spin is None or ramp is None:
        return Contract(dt, None, f"{head}: the plant's acceleration limits cannot follow "
                                  f"the loops")

    def braked(e: float) -> float:  # deg/s: the heading loop's rate at error e (rad)
        if turn_accel is None:
            return rate
        return min(rate, math.sqrt(turn_accel * math.degrees(e)))

    rate_per_rad = math.degrees(1.0)
    best: tuple[float, float, float, _Phases] | None = None
    e1_min = math.radians(2.0 * (rate + g) * dt)  # the sampled loop's own jitter
    for i in range(1, 45):
        e1 = max(e1_min, math.radians(float(i)))
        if e1 >= drive:
            break
        if braked(e1) <= g * math.sin(e1):  # braking near e1 could not out-turn the drift
            continue
        align = _upper_integral(lambda e: rate_per_rad / (braked(e) - g * math.sin(e)), e1,
                                drive)
        c = math.cos(e1)
        # the search uses the formula; the chosen e1 is cross-checked with step_info below
        p = _phases(float(distance_bound), GOTO_GAIN * c, upper * c, tol, lower * c, False)
        assert p is not None  # lower > 0
        if best is None or align + p.total < best[0] + best[3].total:
            best = (align, e1, c, p)
    if best is None:
        return Contract(dt, None, f"{head}: the braked heading loop cannot out-turn the "
                                  f"bearing drift")
    align, e1, c, _ = best
    p = _phases(float(distance_bound), GOTO_GAIN * c, upper * c, tol, lower * c)
    assert p is not None
    # one tick more than the other loops: the switch to driving is itself sampled
    hi = turn + align + p.total + spin + ramp + (TICK_SLACK + 1) * dt
    extra = f" + {spin + ramp:.2f} s accelerating" if spin or ramp else ""
    return Contract(dt, hi, f"{head}: start within {_fmt(float(distance_bound))} m -> "
                            f"{turn:.2f} s turn + {align:.2f} s align to "
                            f"{math.degrees(e1):.0f} deg + {p.total:.2f} s drive{extra} + "
                            f"{TICK_SLACK + 1} ticks")


# --------------------------------------------------------------------------- recognition


def _fn(tf: Callable[..., Task]) -> Callable[..., Any]:
    return cast(TaskFunction, tf).fn


def _num(x: Any) -> float | None:
    """``x`` as a float if it is a plain number (a behavior or a tuple is not)."""
    if isinstance(x, bool) or not isinstance(x, (int, float, np.integer, np.floating)):
        return None
    v = float(x)
    return v if math.isfinite(v) else None


def contract_of(t: Task, dt: float = 0.01, *, max_speed: float = 1.0,
                start_distance_bound: float | None = None, accel: float | None = None,
                turn_accel: float | None = None) -> Contract | None:
    """The derived contract of a call of a primitive (turn_to, turn, move, goto_point).

    Arguments the call leaves out take the primitive's defaults. ``None`` for
    any other task. ``max_speed`` is the plant's speed clamp;
    ``start_distance_bound`` bounds how far from its point a ``goto_point``
    starts (without it, its time is unbounded). ``accel`` (m/s^2) and
    ``turn_accel`` (deg/s^2) are the plant's acceleration limits (``None``: it
    follows commands at once, as the kinematic robot does).

    >>> from frob_spec.primitives import move
    >>> c = contract_of(move(1.0))
    >>> round(c.lo, 2), round(c.hi, 2)
    (1.95, 2.77)
    """
    if not isinstance(t, Task) or t.op != "do":
        return None
    fn, args, kwargs = t.data[0], t.data[1], t.data[2]
    kinds = {_fn(primitives.turn_to): "turn_to", _fn(primitives.turn): "turn",
             _fn(primitives.move): "move", _fn(primitives.goto_point): "goto_point"}
    kind = next((v for f, v in kinds.items() if f is fn), None)
    if kind is None:
        return None
    try:
        bound = inspect.signature(fn).bind(*args, **kwargs)
    except TypeError as exc:
        raise SpecError(f"bad call of {kind}: {exc}", t.loc) from None
    bound.apply_defaults()
    a = bound.arguments
    nums = {k: _num(v) for k, v in a.items()}
    # the size a bounded stand-in gives (a snapshot under a guard: checker.bounds)
    sized = {k: i for k in ("dist", "delta") if k in a and nums[k] is None
             and (i := getattr(a[k], "bounds", None)) is not None and i.bounded}
    unknown = [k for k in a if nums[k] is None and k not in ("heading", "point", "delta")
               and k not in sized]
    if unknown:
        return Contract(dt, None, f"{kind}: {', '.join(unknown)} not a constant number, "
                                  f"no bound on the time")
    if kind == "turn_to":  # the start heading is unknown: any error up to 180 deg
        return turn_to_contract(cast(float, nums["rate"]), cast(float, nums["tol"]), dt,
                                turn_accel=turn_accel)
    if kind == "turn":
        if "delta" in sized and sized["delta"].lo > -180.0 and sized["delta"].hi < 180.0:
            e = abs(sized["delta"])  # no wrap-around within (-180, 180)
            return turn_to_contract(cast(float, nums["rate"]), cast(float, nums["tol"]), dt,
                                    max_error=e.hi, min_error=e.lo,
                                    name=f"turn(delta in [{_fmt(sized['delta'].lo)}, "
                                         f"{_fmt(sized['delta'].hi)}])",
                                    turn_accel=turn_accel)
        if nums["delta"] is None:  # relative to an unknown heading by an unknown angle
            return turn_to_contract(cast(float, nums["rate"]), cast(float, nums["tol"]), dt,
                                    name="turn", turn_accel=turn_accel)
        return turn_contract(nums["delta"], cast(float, nums["rate"]),
                             cast(float, nums["tol"]), dt, turn_accel=turn_accel)
    if kind == "move" and "dist" in sized:
        return move_contract_over(abs(sized["dist"]), cast(float, nums["speed"]),
                                  cast(float, nums["tol"]), dt, max_speed, accel=accel)
    if kind == "move":
        return move_contract(cast(float, nums["dist"]), cast(float, nums["speed"]),
                             cast(float, nums["tol"]), dt, max_speed, accel=accel)
    return goto_point_contract(start_distance_bound, cast(float, nums["speed"]),
                               cast(float, nums["tol"]), dt, max_speed, accel=accel,
                               turn_accel=turn_accel)
