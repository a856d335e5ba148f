"""Controllers (FROB's ``RController``): what a task writes to the effectors.

A :class:`Controller` maps effectors to the behaviors (or, for impulse-like
effectors such as the buzzer, events) that command them. Which sensors it reads
is derived from those expressions, so it is statically inspectable. The
:func:`controller` decorator additionally checks a declaration: a controller
function that writes an effector or reads a sensor it did not declare is an
error at the line where it is called.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Mapping
from typing import Any, TypeVar

from frob_spec.behavior import Behavior, as_behavior
from frob_spec.capabilities import (
    Capability,
    Effector,
    EffectorCapability,
    SensorCapability,
    capability_of_sensor,
)
from frob_spec.errors import EffectorDeclarationError, SpecError, SpecTypeError
from frob_spec.event import Event
from frob_spec.source import SourceLoc, caller_loc
from frob_spec.walk import sensor_inputs

__all__ = ["Controller", "controller", "no_command"]

F = TypeVar("F", bound=Callable[..., "Controller"])


class Controller:
    """Effector commands: ``{effector: behavior or event}``.

    Combine controllers for different effectors with ``+``; two controllers
    for one effector cannot be added (that is exactly an effector conflict):
    arbitrate them with :func:`~frob_spec.arbitration.subsumes`,
    situation controllers or :func:`~frob_spec.arbitration.vote`.
    """

    __slots__ = ("writes", "loc", "name")

    def __init__(self, writes: Mapping[Effector, Any], loc: SourceLoc | None = None,
                 name: str | None = None) -> None:
        self.loc = loc or caller_loc()
        ws: dict[Effector, Behavior | Event] = {}
        for eff, cmd in writes.items():
            if not isinstance(eff, Effector):
                raise SpecTypeError(f"controller keys are effectors, got {eff!r}", self.loc)
            ws[eff] = cmd if isinstance(cmd, Event) else as_behavior(cmd, self.loc)
        self.writes = ws
        self.name = name or "controller"

    @property
    def effectors(self) -> frozenset[Effector]:
        return frozenset(self.writes)

    def sensors(self) -> set[str]:
        """Sensor inputs read by this controller's commands."""
        return sensor_inputs(*self.writes.values())

    def __add__(self, other: Controller) -> Controller:
        if not isinstance(other, Controller):
            return NotImplemented
        loc = caller_loc()
        for a in self.writes:
            for b in other.writes:
                if a.resources & b.resources:
                    what = a.name if a == b else f"{a.name} and {b.name}"
                    raise SpecError(
                        f"both controllers write {what} (they drive the same actuator)", loc,
                        "arbitrate them with subsumes(...), situation controllers (+ on "
                        "Situation) or vote(...)")
        return Controller({**self.writes, **other.writes}, loc, f"{self.name}+{other.name}")

    def __repr__(self) -> str:
        return f"Controller({self.name}: {', '.join(sorted(e.name for e in self.writes))})"


def no_command() -> Controller:
    """The controller that commands nothing (FROB's ``noCommand``)."""
    return Controller({}, caller_loc(), "no_command")


def _cap_names(caps: Iterable[type[Capability]], kind: type[Capability]) -> set[str]:
    out = set()
    for c in caps:
        if not (isinstance(c, type) and issubclass(c, kind)):
            raise SpecTypeError(f"{c!r} is not a {kind.__name__[:-10].lower()} capability class",
                                caller_loc())
        out.add(c.__name__)
    return out


def controller(reads: Iterable[type[Capability]] = (),
               writes: Iterable[type[Capability]] = ()) -> Callable[[F], F]:
    """Declare what a controller function reads and writes; checked at each call.

    >>> from frob_spec import controller, HeadingControl, Odometry, WheelControl
    >>> @controller(reads=[Odometry], writes=[HeadingControl])
    ... def hold_heading():
    ...     return HeadingControl.set_heading((Odometry.heading, 10.0))
    >>> sorted(e.name for e in hold_heading().effectors)
    ['heading']
    >>> @controller(reads=[Odometry], writes=[HeadingControl])
    ... def sneaky():
    ...     return WheelControl.set_wheel_speeds((1.0, 1.0))
    >>> sneaky()  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    frob_spec.errors.EffectorDeclarationError: ...: controller 'sneaky' writes wheels ...
      hint: add WheelControl to writes=[...] of @controller, or remove the command
    """
    read_names = _cap_names(reads, SensorCapability)
    write_names = _cap_names(writes, EffectorCapability)

    def deco(fn: F) -> F:
        @functools.wraps(fn)
        def wrapper(*args: Any, **kwargs: Any) -> Controller:
            loc = caller_loc()
            c = fn(*args, **kwargs)
            if not isinstance(c, Controller):
                raise SpecTypeError(
                    f"controller {fn.__name__!r} returned {type(c).__name__}, not a Controller",
                    loc, "build it with an effector function, e.g. WheelControl.set_wheel_speeds")
            for eff in c.writes:
                if eff.capability not in write_names:
                    raise EffectorDeclarationError(
                        f"controller {fn.__name__!r} writes {eff.name} ({eff.capability}), "
                        "which it did not declare", loc,
                        f"add {eff.capability} to writes=[...] of @controller, or remove the "
                        "command")
            for s in sorted(c.sensors()):
                owner = capability_of_sensor(s)
                if owner is not None and owner not in read_names:
                    raise EffectorDeclarationError(
                        f"controller {fn.__name__!r} reads {s} ({owner}), which it did not "
                        "declare", loc, f"add {owner} to reads=[...] of @controller")
            c.name = fn.__name__
            return c

        wrapper.declared_reads = frozenset(read_names)  # type: ignore[attr-defined]
        wrapper.declared_writes = frozenset(write_names)  # type: ignore[attr-defined]
        return wrapper  # type: ignore[return-value]

    return deco
