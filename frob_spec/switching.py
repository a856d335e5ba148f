"""Switching combinators: behaviors whose definition changes at events.

Switch timing, the same for every combinator here: when the event occurs at
tick k, the new value counts **at tick k** (the switch is immediate, like
Yampa's ``switch``, not its delayed ``dSwitch``). A behavior switched in at tick
k is started at k, so its stateful parts count from k.

>>> from frob_spec import sensor_event, step, sample
>>> e = sensor_event("e")
>>> sample(step("a0", e), e=[None, None, "a1", None, "a2"])
['a0', 'a0', 'a1', 'a1', 'a2']
"""

from __future__ import annotations

from typing import Any

from frob_spec.behavior import Behavior, BehaviorLike, as_behavior
from frob_spec.errors import SpecTypeError
from frob_spec.event import Event
from frob_spec.source import caller_loc

__all__ = ["till", "switch", "step", "step_accum", "hold"]


def _event(e: Any, what: str) -> Event:
    if not isinstance(e, Event):
        raise SpecTypeError(f"{what} needs an event, got {type(e).__name__}", caller_loc(),
                            "turn a boolean behavior into an event with when(b)")
    return e


def till(b: BehaviorLike, e: Event) -> Behavior:
    """``b`` until the first occurrence of ``e``, then the behavior ``e`` carries
    (FRP's ``b1 `till` e -=> b2``). Later occurrences are ignored.

    >>> from frob_spec import const, sensor_event, till, sample
    >>> e = sensor_event("e")
    >>> sample(till(const(1), e.tag(const(2)) ), e=[None, 1, None, 1])
    [1, 2, 2, 2]
    """
    loc = caller_loc()
    return Behavior("till", (as_behavior(b, loc), _event(e, "till")), None, loc)


def switch(b: BehaviorLike, e: Event) -> Behavior:
    """``b``, then at every occurrence of ``e`` the (freshly started) behavior it carries.

    >>> from frob_spec import const, local_time, sensor_event, switch, sample
    >>> e = sensor_event("e")
    >>> sample(switch(const(-1.0), e.tag(local_time())), e=[None, 1, None, 1, None], dt=1.0)
    [-1.0, 0.0, 1.0, 0.0, 1.0]
    """
    loc = caller_loc()
    return Behavior("switch", (as_behavior(b, loc), _event(e, "switch")), None, loc)


def step(initial: Any, e: Event) -> Behavior:
    """FRP's ``stepB``: ``initial``, then the value of the latest occurrence of ``e``.

    >>> from frob_spec import sensor_event, step, sample
    >>> sample(step(0, sensor_event("e")), e=[None, 5, None, 7])
    [0, 5, 5, 7]
    """
    loc = caller_loc()
    return Behavior("step", (_event(e, "step"),), initial, loc)


hold = step  # Yampa's name for stepB


def step_accum(initial: Any, e: Event) -> Behavior:
    """FRP's ``stepAccumB``: each occurrence carries a function applied to the value.

    >>> from frob_spec import sensor_event, step_accum, sample
    >>> lbp = sensor_event("lbp")
    >>> sample(step_accum(0, lbp.tag(lambda n: n + 1)), lbp=[None, 1, 1, None])
    [0, 1, 2, 2]
    """
    loc = caller_loc()
    return Behavior("step_accum", (_event(e, "step_accum"),), initial, loc)

