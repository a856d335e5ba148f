"""The exceptions a spec author can meet, all under one base class.

Each also inherits the builtin it refines (``ValueError``, ``TypeError``, ...), so
callers that already catch the builtin keep working, and each carries the spec
file and line it was raised for, so the CLI can print it without a traceback.
"""

from __future__ import annotations

from typing import Any

from frob_spec.source import SourceLoc

__all__ = [
    "FrobError",
    "SpecError",
    "SpecTypeError",
    "ClockError",
    "CapabilityError",
    "EffectorDeclarationError",
    "SymbolicBranchError",
    "InstantaneousLoopError",
    "TraceError",
    "Untracked",
    "UntrackedValueError",
    "refuse_untracked",
    "refusal_made",
    "refusals_made",
]


class FrobError(Exception):
    """Base class of every error this project raises on purpose.

    Parameters
    ----------
    message:
        What was wrong.
    loc:
        Where, in the spec (file and line); ``None`` when not tied to a spec line.
    hint:
        What to write or do instead.
    """

    def __init__(self, message: str, loc: SourceLoc | None = None, hint: str | None = None) -> None:
        self.message = message
        self.loc = loc
        self.hint = hint
        super().__init__(self.render())

    def render(self) -> str:
        """The message as a person reads it: ``file:line: message`` and the hint."""
        where = f"{self.loc}: " if self.loc is not None else ""
        text = f"{where}{self.message}"
        if self.hint:
            text += f"\n  hint: {self.hint}"
        return text

    def __str__(self) -> str:
        return self.render()


class SpecError(FrobError, ValueError):
    """A spec is malformed: a construct used wrongly, a bad parameter."""


class SpecTypeError(FrobError, TypeError):
    """A spec passes the wrong kind of thing (a non-callable to ``lift``, a
    non-task yielded from a task generator)."""


class ClockError(SpecError):
    """Events of two different clocks were combined pointwise."""


class CapabilityError(SpecError):
    """A spec needs a sensor or effector that the robot does not have."""


class EffectorDeclarationError(SpecError):
    """A controller writes an effector, or reads a sensor, it did not declare."""


class SymbolicBranchError(FrobError, TypeError):
    """Python ``if``/``while``/``and``/``or`` was used on a symbolic behavior."""


class InstantaneousLoopError(SpecError):
    """A chain of instantaneous tasks did not settle within the per-tick bound."""


class TraceError(FrobError, ValueError):
    """A trace file is malformed: wrong version, bad record, truncated."""


class Untracked:
    """Base of the checker's stand-ins for values it does not track (a task's result, a
    snapshot, a message, while the lowering replays a task generator). Only the checker
    makes them; a run never meets one."""

    __slots__ = ()

    def is_a_task(self, asker: Any) -> bool:
        """``isinstance(self, Task)``, asked from frame ``asker``."""
        return False


# every refusal a stand-in (or the lowering) makes in this process, counted where it is
# made: the user's code may catch one (``except Exception``) and go on down a way no run
# takes, so the lowering asks the count (frob_spec.explore.refusals), not only whether one
# reached it
_REFUSED = [0]


def refusal_made() -> None:
    """Count a refusal (see :data:`_REFUSED`)."""
    _REFUSED[0] += 1


def refusals_made() -> int:
    """How many refusals have been made in this process."""
    return _REFUSED[0]


class UntrackedValueError(FrobError, ValueError):
    """A parameter that must be a concrete number (a timer's seconds, a count) is a value
    the checker does not track: the spec is well formed, the checker cannot lower it. Each
    one made is a refusal (:func:`refusals_made`): a spec whose code catches it (soak seed
    330034: ``except Exception`` around ``wait(after(x))``) goes on down a way no run
    takes, which the lowering must not follow."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        refusal_made()


def refuse_untracked(x: Any, what: str, loc: SourceLoc | None) -> None:
    """Raise :class:`UntrackedValueError` when ``x`` is a checker's stand-in: a parameter
    read from data is not a malformed spec, and no stand-in may pick a value."""
    if isinstance(x, Untracked):
        raise UntrackedValueError(
            f"{what} depends on a value the checker does not track", loc,
            "the run uses the value; for a verdict, give a constant here (or bound the task "
            "with time_limit(...) or till(...))")
