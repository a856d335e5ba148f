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


# how control leaves an instruction other than by falling through to the next one
_GOES_ON = frozenset({"JUMP_FORWARD", "JUMP_BACKWARD", "JUMP_BACKWARD_NO_INTERRUPT",
                      "JUMP_ABSOLUTE", "JUMP"})
_STOPS = frozenset({"RETURN_VALUE", "RETURN_CONST", "RERAISE", "RAISE_VARARGS"})


@functools.cache
def locals_are_the_state(code: Any) -> bool:
    """Whether a generator's locals are all its state: no ``for`` loop, ``yield from`` or
    ``with`` keeps an iterator or a context manager on its stack, out of sight, and no
    ``yield`` is inside an ``except`` block (the exception being handled, which a bare
    ``raise`` raises again, is on the stack too)."""
    ins = list(dis.get_instructions(code))
    if any(i.opname in _HIDDEN_STATE for i in ins):
        return False
    return not _yields_while_handling(ins)


def _yields_while_handling(ins: list[dis.Instruction]) -> bool:
    """Whether a ``yield`` can be reached from the start of an exception handler before it
    is done (``POP_EXCEPT``): the instructions are walked from every handler's first one
    along jumps and fall-through. Anything unforeseen counts as yes."""
    at = {i.offset: n for n, i in enumerate(ins)}
    todo = [n for n, i in enumerate(ins) if i.opname == "PUSH_EXC_INFO"]
    seen: set[int] = set()
    while todo:
        n = todo.pop()
        if n in seen:
            continue
        seen.add(n)
        i = ins[n]
        if i.opname in ("YIELD_VALUE", "SEND"):
            return True
        if i.opname == "POP_EXCEPT" or i.opname in _STOPS:
            continue
        if i.opcode in dis.hasjrel or i.opcode in dis.hasjabs:
            target = at.get(i.argval)
            if target is None:
                return True  # a jump this walk cannot follow
            todo.append(target)
            if i.opname in _GOES_ON:
                continue
        if n + 1 < len(ins):
            todo.append(n + 1)
    return False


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
