"""Lyons' process operators, the mixed-batch knitting problem and the traffic world (sec. 4.2).

The table of sec. 4.2, each operator a small function:

=================  ======================  =====================  ======================
Lyons              FROB                    here                   ends
=================  ======================  =====================  ======================
``P ; Q``          ``do {P; Q}``           :func:`sequential`     when Q ends
``P | Q``          ``P ||| Q``             :func:`concurrent`     when both have ended
``P <v> @: Q_v``   ``do {v <- P; Q v}``    :func:`conditional`    when ``Q v`` ends
``P # Q``          ``P |.| Q``             :func:`disabling`      when the first ends
=================  ======================  =====================  ======================

``concurrent`` is :func:`~frob_spec.par_obs`: each side is a function of the
other's output behavior (its effector commands, one tick delayed), which
replaces the ports connecting Lyons' processes.

The paper's FROB code for the knitting problem is missing from its text, so
this is one reading of it: a knitting machine (the robot's wheel drive moving
the carriage) knits a *mixed batch*, pieces of several kinds, each at its own
carriage speed and length, with a cut after each piece. The next piece depends
on the last one: changing to another kind of piece needs a yarn change first
(the conditional operator, ``v <- piece; rest v``). A supervisor runs
concurrently and sees nothing but the carriage commands it observes through
``|||``: it recognises each piece by its speed, announces it, and ends once it
has seen the whole batch. An operator's stop key disables the lot (``#``).

The traffic world models the environment, not a task: ``cars`` is a behavior of
the list of cars on the road, each car a behavior of its position. It starts
empty (``nilZ``) and ``switch``-es to a longer list at every key press (the key
chooses the type, the press time, read with ``snapshot`` of ``time()``, the
velocity), left button press (a fast car that hits) or right button press (a
slow car that avoids), merged with ``|``. Since a switched-in behavior starts
afresh, the list it switches to is rebuilt from the description of every car so
far (accumulated with ``step_accum``), and each car's position is a function
of global time and its birth time, so switching does not move the older cars.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from frob_spec import (
    Behavior,
    Bumpers,
    Buzzer,
    Event,
    Keyboard,
    RangeDetection,
    Robot,
    Speaker,
    Task,
    WheelControl,
    after,
    const,
    every,
    holds,
    lift,
    lift_t,
    mk_task,
    par_obs,
    pure,
    race,
    say,
    spec,
    step_accum,
    switch,
    task,
    time,
    wait,
)

__all__ = [
    # the operators
    "sequential",
    "concurrent",
    "conditional",
    "disabling",
    # small processes for the operator specs
    "forward",
    "spin",
    "beeper",
    "measure",
    "react",
    # knitting
    "PIECES",
    "CUT",
    "YARN_SPEED",
    "kind_of",
    "knit",
    "cut",
    "change_yarn",
    "piece",
    "knit_batch",
    "supervisor",
    "knitting",
    # traffic
    "AVOID",
    "HIT",
    "IGNORE",
    "FAST",
    "SLOW",
    "KEY_TYPES",
    "Car",
    "choose_vel",
    "car",
    "new_cars",
    "cars",
    # specs
    "sequential_demo",
    "concurrent_demo",
    "conditional_demo",
    "disabling_demo",
    "mixed_batch",
    "traffic",
]


# -- the operators -------------------------------------------------------------------------------

@task
def sequential(p: Task, q: Task) -> Any:
    """``P ; Q`` = ``do {P; Q}``: Q starts when P ends; the result is Q's."""
    yield p
    return q


def concurrent(f: Callable[[Behavior], Task], g: Callable[[Behavior], Task]) -> Task:
    """``P | Q`` = ``P ||| Q``: both run, each observing the other's output; the result
    is the pair of results, once both have ended."""
    return par_obs(f, g)


@task
def conditional(p: Task, q: Callable[[Any], Task]) -> Any:
    """``P <v> @: Q_v`` = ``do {v <- P; Q v}``: P's result chooses the task that follows."""
    v = yield p
    return q(v)


def disabling(p: Task, q: Task) -> Task:
    """``P # Q`` = ``P |.| Q``: the first to end ends both, with its result."""
    return race(p, q)


# -- small processes -----------------------------------------------------------------------------

def forward(seconds: float) -> Task:
    """Drive forwards for ``seconds``; the result is ``"forward"``."""
    return mk_task(WheelControl.set_wheel_speeds((0.2, 0.2)), after(seconds).tag("forward"),
                   name="forward")


def spin(seconds: float) -> Task:
    """Turn on the spot for ``seconds``; the result is ``"spin"``."""
    return mk_task(WheelControl.set_wheel_speeds((-0.2, 0.2)), after(seconds).tag("spin"),
                   name="spin")


def beeper(observed: Behavior, seconds: float) -> Task:
    """Beep every 0.1 s while the observed process commands the wheels to move."""
    moving = lift(lambda o: o.get("wheels") not in (None, (0.0, 0.0)), observed)
    beeps = every(0.1).snapshot_(moving).filter(bool).tag((880.0, 0.05))
    return mk_task(Buzzer.set_buzzer(beeps), after(seconds).tag("beeper"), name="beeper")


def measure() -> Task:
    """Look ahead for 0.05 s; the result is the front range in metres."""
    return mk_task(None, after(0.05).snapshot_(RangeDetection.front), name="measure")


def react(front: float) -> Task:
    """With room ahead go forwards, else turn away."""
    return forward(0.3) if front > 1.0 else spin(0.2)


# -- the mixed-batch knitting problem ------------------------------------------------------------

PIECES: dict[str, tuple[float, float]] = {  # kind -> (carriage speed m/s, knitting time s)
    "sleeve": (0.2, 0.3),
    "body": (0.4, 0.5),
    "collar": (0.1, 0.2),
}
CUT = 0.05  # s: the carriage stands still while a finished piece is cut off
YARN_SPEED = -0.3  # m/s: the carriage runs back to the yarn feeders for a change
YARN_TIME = 0.1  # s


def kind_of(commands: dict[str, Any]) -> str | None:
    """The kind of piece an observed carriage command knits (None: not knitting)."""
    wheels = commands.get("wheels")
    for kind, (speed, _) in PIECES.items():
        if wheels == (speed, speed):
            return kind
    return None


def knit(kind: str) -> Task:
    speed, seconds = PIECES[kind]
    return mk_task(WheelControl.set_wheel_speeds((speed, speed)), after(seconds).tag(kind),
                   name=f"knit {kind}")


def cut(kind: str) -> Task:
    return mk_task(WheelControl.set_wheel_speeds((0.0, 0.0)), after(CUT).tag(kind), name="cut")


def change_yarn(kind: str) -> Task:
    return mk_task(WheelControl.set_wheel_speeds((YARN_SPEED, YARN_SPEED)),
                   after(YARN_TIME).tag(kind), name=f"yarn {kind}")


def piece(yarn: str | None, kind: str) -> Task:
    """One piece: a yarn change if the machine holds another yarn, knitting, the cut.
    The result is the kind, i.e. the yarn the machine now holds."""
    body = sequential(knit(kind), cut(kind))
    return body if yarn == kind else sequential(change_yarn(kind), body)


def knit_batch(kinds: Sequence[str], yarn: str | None = None) -> Task:
    """The machine's process: ``v <- piece; rest v`` down the batch; the result is the
    yarn left on the machine."""
    if not kinds:
        return pure(yarn)
    return conditional(piece(yarn, kinds[0]), lambda v: knit_batch(kinds[1:], v))


@task
def supervisor(observed: Behavior, n: int) -> Any:
    """Watch the carriage through ``|||``: recognise ``n`` pieces by their speed,
    announce each, wait for its cut; the result is the kinds seen, in order."""
    kind = lift(kind_of, observed)
    cutting = lift(lambda o: o.get("wheels") == (0.0, 0.0), observed)
    seen: list[str] = []
    for _ in range(n):
        knitting_now = holds(lift(lambda x: x is not None, kind))
        k = yield mk_task(None, knitting_now.snapshot_(kind), name="watch for a piece")
        yield say(f"knitting {k}")
        yield mk_task(None, holds(cutting), name="watch for the cut")
        seen.append(k)
    return tuple(seen)


def knitting(batch: Sequence[str], stop_key: str = "s") -> Task:
    """``(machine ||| supervisor) # stop``: the result is (final yarn, kinds seen), or
    ``"stopped"`` if the stop key came first."""
    kinds = tuple(batch)
    work = concurrent(lambda _: knit_batch(kinds), lambda obs: supervisor(obs, len(kinds)))
    stop = wait(Keyboard.key.filter(lambda k: k == stop_key)).map(lambda _: "stopped")
    return disabling(work, stop)


# -- the traffic world ---------------------------------------------------------------------------

AVOID, HIT, IGNORE = "Avoid", "Hit", "Ignore"
FAST, SLOW = 2.0, 0.5  # m/s
KEY_TYPES = {"a": AVOID, "h": HIT, "i": IGNORE}
ROAD_START = -10.0  # m: where cars enter, driving in +x
LANES = {AVOID: 2.0, HIT: 0.0, IGNORE: -2.0}  # y of each type's lane; the robot is at y = 0


@dataclass(frozen=True)
class Car:
    """A car at one instant: its type, velocity, the time it entered, its position."""

    kind: str
    velocity: float
    born: float
    position: tuple[float, float]


def choose_vel(t: float) -> float:
    """``chooseVel``: the velocity for a car entering at time ``t`` (fast in even seconds)."""
    return FAST if int(t) % 2 == 0 else SLOW


def _at(kind: str, velocity: float, born: float, now: float) -> Car:
    x = ROAD_START + velocity * (now - born)
    return Car(kind, velocity, born, (x, LANES[kind]))


def car(kind: str, velocity: float, born: float) -> Behavior:
    """``car type vel``: the behavior of one car entering at time ``born``."""
    return lift(lambda now: _at(kind, velocity, born, now), time())


def new_cars() -> Event:
    """Every press that adds a car, carrying (type, velocity, press time)."""
    keyed = Keyboard.key.filter(lambda k: k in KEY_TYPES).snapshot(time()).map(
        lambda kt: (KEY_TYPES[kt[0]], choose_vel(kt[1]), kt[1]))
    left = Keyboard.lbp.snapshot_(time()).map(lambda t: (HIT, FAST, t))
    right = Keyboard.rbp.snapshot_(time()).map(lambda t: (AVOID, SLOW, t))
    return keyed | left | right


def _road(described: tuple[tuple[str, float, float], ...]) -> Behavior:
    return lift(lambda *cs: tuple(cs), *(car(*d) for d in described))


def cars() -> Behavior:
    """``nilZ `switch` (key ... .|. lbp -=> ... .|. rbp -=> ...)``: newest car first."""
    added = new_cars()
    described = step_accum((), added.map(lambda d: lambda ds: (d, *ds)))
    return switch(const(()), added.snapshot_(described).map(_road))


# -- specs ---------------------------------------------------------------------------------------

_BASE = Robot("base", [WheelControl, Buzzer, RangeDetection, Bumpers])

sequential_demo = spec(sequential(forward(0.3), spin(0.2)), name="sequential", robot=_BASE)
concurrent_demo = spec(concurrent(lambda _: forward(0.3), lambda obs: beeper(obs, 0.5)),
                       name="concurrent", robot=_BASE)
conditional_demo = spec(conditional(measure(), react), name="conditional", robot=_BASE)
disabling_demo = spec(disabling(lift_t(WheelControl.set_wheel_speeds((0.2, 0.2))),
                                wait(Bumpers.bumped).map(lambda _: "bumped")),
                      name="disabling", robot=_BASE)
mixed_batch = spec(knitting(("sleeve", "sleeve", "body", "collar", "body")),
                   name="mixed_batch", robot=Robot("knitter", [WheelControl, Speaker, Keyboard]))
traffic = spec(mk_task(None, holds(lift(len, cars()) >= 3).tag("three cars"), name="traffic"),
               name="traffic", robot=Robot("traffic-world", [Keyboard]),
               description="wait until three cars are on the road")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('sequential', 'no effector conflict'): 'PROVEN',
    ('sequential', 'no deadlock'): 'PROVEN',
    ('sequential', 'no timelock'): 'PROVEN',
    ('concurrent', 'no effector conflict'): 'PROVEN',
    ('concurrent', 'no deadlock'): 'PROVEN',
    ('concurrent', 'no timelock'): 'PROVEN',
    ('conditional', 'no effector conflict'): 'PROVEN',
    ('conditional', 'no deadlock'): 'PROVEN',
    ('conditional', 'no timelock'): 'PROVEN',
    ('disabling', 'no effector conflict'): 'PROVEN',
    ('disabling', 'no deadlock'): 'PROVEN',
    ('disabling', 'no timelock'): 'PROVEN',
    # the supervisor says ``f"knitting {k}"`` of a kind it saw, a text the checker cannot
    # make of a stand-in (a stand-in is never read as one value); and it waits on conditions
    # over what it observes of the machine, which may never hold
    ('mixed_batch', 'no effector conflict'): 'UNKNOWN',
    ('mixed_batch', 'no deadlock'): 'UNKNOWN',
    ('mixed_batch', 'no timelock'): 'UNKNOWN',
    ('traffic', 'no effector conflict'): 'PROVEN',
    ('traffic', 'no deadlock'): 'PROVEN',
    ('traffic', 'no timelock'): 'PROVEN',
}
