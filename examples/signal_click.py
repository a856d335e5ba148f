"""SIGNAL's single / double click detector (sec. 2.6, and its FROB version in sec. 4.8).

The outputs SINGLE and DOUBLE occur ``DELTA`` ticks after a mouse press that
opens a window; DOUBLE if another press came during the window, else SINGLE.
Timing, the same in both versions here and in the tests' reference: a press
at tick p while no window is open opens one; the window is ticks p+1 .. p+DELTA
(a second press exactly at p+DELTA still makes a DOUBLE); the output occurs at
tick p+DELTA; further presses inside the window are absorbed; a press at
p+DELTA+1 opens the next window.

Two renderings:

* :func:`click_loop`, a task loop: wait for a press (``Keyboard.lbp``); then run
  the window timer and a race "another press, or the window ends" side by side
  (``both``), so the task ends exactly at the window's end knowing whether a
  second press came; send the result as a ``"click"`` message (an output signal
  another task can ``receive``). The window is ``delta * dt`` seconds for a run
  at tick length ``dt`` (:func:`~frob_spec.after` counts whole ticks).
  A press at the run's very first tick is not seen: a task's event counts from
  the tick after its start.
* :func:`clicks`, a pure event definition in SIGNAL's data-flow style: the
  state ``(ticks left, second press seen, output)`` is a :func:`~frob_spec.step_accum`
  over an event that occurs every tick (``holds(true)``) carrying whether the
  button was pressed, the counterpart of SIGNAL's ``N := DELTA when CLICK
  default ZN-1``, ``ZN := N $1``. It counts ticks, so it does not depend on dt.
  The FROB version of sec. 4.8 walks the input stream with two mutually
  recursive functions (``loopOut`` waiting, ``loopIn n seen`` counting down);
  the state here is exactly ``loopIn``'s arguments.
"""

from __future__ import annotations

from typing import Any

from frob_spec import (
    Buzzer,
    Event,
    Keyboard,
    Robot,
    Task,
    after,
    both,
    holds,
    lift,
    lift_t,
    merge,
    race,
    send,
    spec,
    step_accum,
    task,
    true_b,
    wait,
)

__all__ = [
    "DELTA",
    "DT",
    "SINGLE",
    "DOUBLE",
    "TOPIC",
    "IDLE",
    "next_state",
    "window",
    "click_loop",
    "clicks",
    "click_tones",
    "double_click",
    "click_beeper",
]

DELTA = 10  # ticks
DT = 0.01  # s: the tick length the task version's window is measured in
SINGLE, DOUBLE = "SINGLE", "DOUBLE"
TOPIC = "click"
IDLE: tuple[int | None, bool, str | None] = (None, False, None)


def next_state(s: tuple[int | None, bool, str | None], pressed: bool,
               delta: int = DELTA) -> tuple[int | None, bool, str | None]:
    """One tick of the detector: (ticks left in the window, second press seen, output)."""
    left, seen, _ = s
    if left is None:
        return (delta, False, None) if pressed else IDLE
    left, seen = left - 1, seen or pressed
    if left == 0:
        return (None, False, DOUBLE if seen else SINGLE)
    return (left, seen, None)


def window(delta: int = DELTA, dt: float = DT) -> Task:
    """The window after a press: ends ``delta`` ticks later with whether another press
    came in it (a press at the last tick wins the tie: ``race`` favours the left)."""
    seconds = delta * dt
    again = race(wait(Keyboard.lbp).map(lambda _: True),
                 wait(after(seconds)).map(lambda _: False))
    return both(wait(after(seconds)), again).map(lambda r: r[1])


@task
def click_loop(delta: int = DELTA, dt: float = DT) -> Any:
    """The detector as a task loop; it sends SINGLE or DOUBLE on topic ``"click"``."""
    while True:
        yield wait(Keyboard.lbp)
        again = yield window(delta, dt)
        yield send(TOPIC, DOUBLE if again else SINGLE)


def clicks(delta: int = DELTA) -> Event:
    """The detector as an event: occurs ``delta`` ticks after a window opens, with
    SINGLE or DOUBLE."""
    every_tick = holds(true_b())
    pressed = merge(Keyboard.lbp.tag(True), every_tick.tag(False))  # the press wins a tie
    state = step_accum(IDLE, pressed.map(lambda p: lambda s: next_state(s, p, delta)))
    out = state[2]
    return holds(lift(lambda o: o is not None, out)).snapshot_(out)


def click_tones(delta: int = DELTA) -> Any:
    """A controller beeping low for a single click and high for a double one."""
    return Buzzer.set_buzzer(clicks(delta).map(lambda k: (880.0 if k == DOUBLE else 440.0, 0.1)))


double_click = spec(click_loop(), name="double_click", robot=Robot("mouse", [Keyboard]),
                    description="the task loop; SINGLE / DOUBLE sent on topic 'click'")
click_beeper = spec(lift_t(click_tones()), name="click_beeper",
                    robot=Robot("mouse-with-buzzer", [Keyboard, Buzzer]),
                    description="the event definition driving the buzzer")

# The verdicts `frob-check check` gives this spec (tests/checker checks them);
# UNKNOWN says the checker cannot decide yet, with its reason in the report.
EXPECTED = {
    ('double_click', 'no effector conflict'): 'PROVEN',
    ('double_click', 'no deadlock'): 'PROVEN',
    ('double_click', 'no timelock'): 'PROVEN',
    ('click_beeper', 'no effector conflict'): 'PROVEN',
    ('click_beeper', 'no deadlock'): 'PROVEN',
    ('click_beeper', 'no timelock'): 'PROVEN',
}
