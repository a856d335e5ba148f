"""Arbitration: combining controllers for one effector into a single writer.

Three mechanisms from the paper, each producing one :class:`Controller`, so an
arbitrated combination counts as *one* writer of every effector it drives:

* priorities and :func:`subsumes` (subsumption, sec. 4.3): the stimulus with
  the higher priority at each tick commands;
* situation controllers (sec. 4.4, FROB's ``.+.``, here ``+`` on
  :class:`Situation`): the first whose situation holds commands;
* :func:`vote`: the candidate command with the most (weighted) votes.

>>> from frob_spec import WheelControl, sample, sensor, subsumes, with_priority
>>> fwd = with_priority(WheelControl.set_wheel_speeds((1, 1)), 1)
>>> back = with_priority(WheelControl.set_wheel_speeds((-1, -1)), sensor("p"))
>>> wheels = subsumes(back, fwd).controller.writes[WheelControl.set_wheel_speeds((0, 0))
...     .effectors.__iter__().__next__()]
>>> sample(wheels, p=[0, 2, 0])
[(1, 1), (-1, -1), (1, 1)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from frob_spec.behavior import Behavior, BehaviorLike, as_behavior, const, if_b, lift
from frob_spec.capabilities import Effector
from frob_spec.controller import Controller
from frob_spec.errors import SpecError, SpecTypeError
from frob_spec.event import Event
from frob_spec.source import caller_loc

__all__ = ["Stimulus", "with_priority", "subsumes", "Situation", "situation", "vote"]


def _behaviors(c: Controller, what: str) -> dict[Effector, Behavior]:
    out: dict[Effector, Behavior] = {}
    for eff, cmd in c.writes.items():
        if isinstance(cmd, Event):
            raise SpecError(f"{what} arbitrates behaviors; {eff.name} is commanded by an event",
                            caller_loc(), "hold the event's value with step(initial, e)")
        out[eff] = cmd
    return out


@dataclass(frozen=True)
class Stimulus:
    """A controller with a priority behavior (FROB's ``Stimulus``)."""

    controller: Controller
    priority: Behavior

    @property
    def value(self) -> Controller:
        """The controller with the priority stripped off (FROB's ``valueB``)."""
        return self.controller


def with_priority(c: Controller, priority: BehaviorLike) -> Stimulus:
    """FROB's ``withPriorityB``: attach a (possibly varying) priority."""
    loc = caller_loc()
    if not isinstance(c, Controller):
        raise SpecTypeError(f"with_priority needs a Controller, got {type(c).__name__}", loc)
    return Stimulus(c, as_behavior(priority, loc))


def _merge(k: Behavior, a: Controller, b: Controller, name: str, what: str) -> Controller:
    wa, wb = _behaviors(a, what), _behaviors(b, what)
    none = const(None)
    writes = {eff: if_b(k, wa.get(eff, none), wb.get(eff, none)) for eff in {*wa, *wb}}
    return Controller(writes, caller_loc(), name)


def subsumes(x: Stimulus, y: Stimulus) -> Stimulus:
    """FROB's ``subsumes``: ``x`` where its priority is at least ``y``'s, else ``y``.

    An effector that only the losing side drives gets ``None`` (no command).
    """
    loc = caller_loc()
    for s in (x, y):
        if not isinstance(s, Stimulus):
            raise SpecTypeError(f"subsumes takes stimuli (with_priority(...)), got "
                                f"{type(s).__name__}", loc)
    k = x.priority >= y.priority
    c = _merge(k, x.controller, y.controller, f"{x.controller.name}>{y.controller.name}",
               "subsumes")
    return Stimulus(c, if_b(k, x.priority, y.priority))


@dataclass(frozen=True)
class Situation:
    """A situation controller (FROB's ``SC``): a condition and a controller."""

    condition: Behavior
    controller: Controller

    def __add__(self, other: Situation) -> Situation:
        """FROB's ``.+.``: ``(r1 || r2, ifB r1 c1 c2)``."""
        if not isinstance(other, Situation):
            return NotImplemented
        c = _merge(self.condition, self.controller, other.controller,
                   f"{self.controller.name}|{other.controller.name}", "a situation controller")
        return Situation(self.condition | other.condition, c)


def situation(condition: BehaviorLike, c: Controller) -> Situation:
    """Pair a boolean behavior with the controller that should act when it holds."""
    loc = caller_loc()
    if not isinstance(c, Controller):
        raise SpecTypeError(f"situation needs a Controller, got {type(c).__name__}", loc)
    return Situation(as_behavior(condition, loc), c)


def _tally(candidates: tuple[Any, ...], *ballots: Sequence[float]) -> Any:
    scores = [0.0] * len(candidates)
    for ballot in ballots:
        if len(ballot) != len(candidates):
            raise SpecError(f"a voter gave {len(ballot)} votes for {len(candidates)} candidates")
        for i, w in enumerate(ballot):
            scores[i] += float(w)
    best = max(range(len(candidates)), key=lambda i: (scores[i], -i))
    return candidates[best]


def vote(effector: Effector, candidates: Sequence[Any], voters: Sequence[BehaviorLike],
         name: str = "vote") -> Controller:
    """Voting (sec. 4.4): each voter is a behavior of weights, one per candidate
    command; the candidate with the highest total commands ``effector`` (ties: the
    first candidate).

    >>> from frob_spec import WHEELS, sample, sensor, vote
    >>> c = vote(WHEELS, [(1, 1), (0, 1)], [sensor("a"), sensor("b")])
    >>> sample(c.writes[WHEELS], a=[(1, 0), (0, 1)], b=[(0, 0.5), (0, 1)])
    [(1, 1), (0, 1)]
    """
    loc = caller_loc()
    if not isinstance(effector, Effector):
        raise SpecTypeError(f"vote needs an effector first, got {effector!r}", loc)
    cands = tuple(candidates)
    if not cands:
        raise SpecError("vote needs at least one candidate command", loc)
    if not voters:
        raise SpecError("vote needs at least one voter", loc)
    tally = lift(lambda *bs: _tally(cands, *bs), *voters)
    return Controller({effector: tally}, loc, name)
