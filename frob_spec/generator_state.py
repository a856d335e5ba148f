"""When a paused task generator's state is what its locals say.

A generator paused at a ``yield`` is at one code position with its locals; when it comes
back to the same position with equal locals, what it can do from there is what it could
do the first time. Both the explorer (:mod:`frob_spec.explore`, which stops a replay
there) and the checker's lowering (``checker.lower``, which closes a loop there) rely on
it, so the rule lives here: it holds only where nothing else carries state across a
``yield`` — no ``for`` loop's iterator, ``yield from``, or ``with`` block on the stack.
"""

from __future__ import annotations

import dis
import functools
from collections.abc import Callable
from typing import Any

__all__ = ["locals_are_the_state", "state_key", "NotComparable"]

_HIDDEN_STATE = frozenset({"FOR_ITER", "SEND", "GET_YIELD_FROM_ITER", "BEFORE_WITH",
                           "SETUP_WITH", "GET_ITER"})


@functools.cache
def locals_are_the_state(code: Any) -> bool:
    """Whether a generator's locals are all its state: no ``for`` loop, ``yield from`` or
    ``with`` keeps an iterator or a context manager on its stack, out of sight."""
    return not any(ins.opname in _HIDDEN_STATE for ins in dis.get_instructions(code))


def state_key(gen: Any, freeze: Callable[[Any], Any]) -> Any:
    """The paused generator's code position and its locals, each made comparable by
    ``freeze`` (which raises to say a value cannot be compared); ``None`` where the state
    is not its locals, or a local cannot be compared."""
    frame = gen.gi_frame
    if frame is None or not locals_are_the_state(frame.f_code):
        return None
    try:
        return (frame.f_lasti, tuple(sorted((k, freeze(v)) for k, v in frame.f_locals.items())))
    except NotComparable:
        return None


class NotComparable(Exception):
    """Raised by a ``freeze`` for a value it cannot compare."""
