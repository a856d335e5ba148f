"""Robot capabilities: the sensor and effector classes a spec is written against.

A spec names capabilities, not hardware: ``gotoPoint`` written against
:class:`Odometry` and :class:`HeadingControl` runs on any robot that declares
both. Each sensor class holds the behaviors and events it provides; each
effector class holds the functions that build controllers for it. A
:class:`Robot` declares what it has, and a spec that needs a missing
capability is refused before it runs.

Effectors claim *resources*: wheel speeds drive both steering and throttle of
the base, so a wheel controller conflicts with a heading controller, while a
heading controller and a speed controller share nothing.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, ClassVar

from frob_spec.behavior import Behavior, BehaviorLike
from frob_spec.errors import CapabilityError
from frob_spec.event import Event
from frob_spec.source import SourceLoc, caller_loc

__all__ = [
    "Effector",
    "Capability",
    "SensorCapability",
    "EffectorCapability",
    "Odometry",
    "StuckDetection",
    "RobotProperties",
    "RangeDetection",
    "Bumpers",
    "Vision",
    "Messages",
    "GripperState",
    "Battery",
    "Keyboard",
    "WheelControl",
    "HeadingControl",
    "Buzzer",
    "Camera",
    "Gripper",
    "Speaker",
    "Robot",
    "ALL_CAPABILITIES",
    "capability_of_sensor",
    "capability_of_effector",
    "event_input_names",
    "none_free_input",
    "holds_none",
    "input_range",
    "WHEELS",
    "HEADING",
    "SPEED",
    "BUZZER",
    "CAMERA",
    "GRIPPER",
    "SPEAKER",
]


@dataclass(frozen=True, slots=True)
class Effector:
    """An output channel of the robot and the actuator resources it drives."""

    name: str
    capability: str
    resources: frozenset[str]

    def __str__(self) -> str:
        return self.name


WHEELS = Effector("wheels", "WheelControl", frozenset({"base.steer", "base.throttle"}))
HEADING = Effector("heading", "HeadingControl", frozenset({"base.steer"}))
SPEED = Effector("speed", "HeadingControl", frozenset({"base.throttle"}))
BUZZER = Effector("buzzer", "Buzzer", frozenset({"buzzer"}))
CAMERA = Effector("camera", "Camera", frozenset({"camera"}))
GRIPPER = Effector("gripper", "Gripper", frozenset({"gripper"}))
SPEAKER = Effector("speaker", "Speaker", frozenset({"speaker"}))

_SENSOR_OWNER: dict[str, str] = {}
_EFFECTOR_OWNER: dict[str, str] = {}


def _s(name: str, owner: str) -> Behavior:
    _SENSOR_OWNER[name] = owner
    return Behavior("sensor", (), name, SourceLoc(__file__, 0))


_EVENT_INPUTS: set[str] = set()


def _e(name: str, owner: str) -> Event:
    _SENSOR_OWNER[name] = owner
    _EVENT_INPUTS.add(name)
    return Event("sensor", (), name, SourceLoc(__file__, 0))


def event_input_names() -> frozenset[str]:
    """The sensor inputs of the capability classes that are events, not behaviors."""
    return frozenset(_EVENT_INPUTS)


for _eff in (WHEELS, HEADING, SPEED, BUZZER, CAMERA, GRIPPER, SPEAKER):
    _EFFECTOR_OWNER[_eff.name] = _eff.capability


# The capability inputs a reading of which may be None or hold a None: Vision's ``ball``
# and ``door`` (None while none is seen) and the ``messages`` (a payload may be None).
_MAY_HOLD_NONE = frozenset({"ball", "door", "messages"})


def none_free_input(name: str) -> bool:
    """Whether every reading of sensor input ``name`` is neither None nor holds a None (in a
    tuple or list, at any depth): true of every capability input but ``ball``, ``door`` and
    ``messages``. The checker relies on it; the evaluator refuses a reading that breaks it."""
    return name in _SENSOR_OWNER and name not in _MAY_HOLD_NONE


# The declared range of the capability inputs that are one real number: ``front`` is a
# range in metres (the sonars read from 0 up to their reach, or infinity without one).
_RANGES: dict[str, tuple[float, float]] = {"front": (0.0, math.inf)}


def input_range(name: str) -> tuple[float, float] | None:
    """The closed range ``(lo, hi)`` every reading of sensor input ``name`` lies in, for
    the inputs that declare one (``front``: ``(0, inf)``), else ``None``. The checker
    relies on it; the evaluator refuses a reading outside it (or not a number)."""
    return _RANGES.get(name)


def holds_none(v: Any) -> bool:
    """Whether ``v`` is None or a tuple or list that holds a None at any depth."""
    if v is None:
        return True
    if type(v) is tuple or type(v) is list:
        return any(x is None or holds_none(x) for x in v)
    return False


def capability_of_sensor(name: str) -> str | None:
    """The capability class name that provides sensor input ``name`` (None: a bare input)."""
    return _SENSOR_OWNER.get(name)


def capability_of_effector(name: str) -> str | None:
    """The capability class name that provides effector ``name``."""
    return _EFFECTOR_OWNER.get(name)


class Capability:
    """Base of the capability classes; never instantiated."""

    kind: ClassVar[str] = ""
    inputs: ClassVar[tuple[str, ...]] = ()
    outputs: ClassVar[tuple[Effector, ...]] = ()


class SensorCapability(Capability):
    kind = "sensor"


class EffectorCapability(Capability):
    kind = "effector"


# -- sensors --------------------------------------------------------------------

class Odometry(SensorCapability):
    """``position`` (x, y) in metres and ``heading`` in degrees, from odometry."""

    inputs = ("position", "heading")
    position = _s("position", "Odometry")
    heading = _s("heading", "Odometry")


class StuckDetection(SensorCapability):
    """``stuck``: occurs when commanded motion does not move the robot."""

    inputs = ("stuck",)
    stuck = _e("stuck", "StuckDetection")


class RobotProperties(SensorCapability):
    """``diameter`` of the robot in metres."""

    inputs = ("diameter",)
    diameter = _s("diameter", "RobotProperties")


class RangeDetection(SensorCapability):
    """``sonars``: a tuple of ranges in metres, one per sonar of the ring;
    ``front``: the smallest range ahead (FROB's ``ObjInFront``)."""

    inputs = ("sonars", "front")
    sonars = _s("sonars", "RangeDetection")
    front = _s("front", "RangeDetection")


class Bumpers(SensorCapability):
    """``bumped``: occurs on contact, with the bumper's bearing in degrees."""

    inputs = ("bumped",)
    bumped = _e("bumped", "Bumpers")


class Vision(SensorCapability):
    """What the camera sees: ``objects`` and ``targets`` (tuples of
    (distance, bearing) pairs), the ``ball`` ((distance, bearing) or None),
    the ``door`` offset (metres left of centre, or None), and the events
    ``lost_target``, ``camera_problem`` and ``at_target``."""

    inputs = ("objects", "targets", "ball", "door", "lost_target", "camera_problem", "at_target")
    objects = _s("objects", "Vision")
    targets = _s("targets", "Vision")
    ball = _s("ball", "Vision")
    door = _s("door", "Vision")
    lost_target = _e("lost_target", "Vision")
    camera_problem = _e("camera_problem", "Vision")
    at_target = _e("at_target", "Vision")


class Messages(SensorCapability):
    """``messages``: occurs when messages arrive from outside, with the tuple of them."""

    inputs = ("messages",)
    messages = _e("messages", "Messages")


class GripperState(SensorCapability):
    """``holding``: whether the gripper holds an object; ``lost_object``: occurs when
    a held object slips out."""

    inputs = ("holding", "lost_object")
    holding = _s("holding", "GripperState")
    lost_object = _e("lost_object", "GripperState")


class Battery(SensorCapability):
    """``level``: battery charge in [0, 1] (PRS's ``battery-level``)."""

    inputs = ("battery",)
    level = _s("battery", "Battery")


class Keyboard(SensorCapability):
    """``lbp``/``rbp``: mouse button presses; ``key``: key presses with the key."""

    inputs = ("lbp", "rbp", "key")
    lbp = _e("lbp", "Keyboard")
    rbp = _e("rbp", "Keyboard")
    key = _e("key", "Keyboard")


# -- effectors -------------------------------------------------------------------

class WheelControl(EffectorCapability):
    """Left and right wheel speeds in m/s."""

    outputs = (WHEELS,)

    @staticmethod
    def set_wheel_speeds(b: BehaviorLike) -> Any:
        """A controller driving the wheels with the (left, right) behavior ``b``."""
        from frob_spec.controller import Controller

        return Controller({WHEELS: b}, loc=caller_loc(), name="set_wheel_speeds")


class HeadingControl(EffectorCapability):
    """A heading loop: desired heading (degrees) with a turn rate (deg/s), and
    forward speed (m/s)."""

    outputs = (HEADING, SPEED)

    @staticmethod
    def set_heading(b: BehaviorLike) -> Any:
        """A controller steering to the (heading, turn rate) behavior ``b``."""
        from frob_spec.controller import Controller

        return Controller({HEADING: b}, loc=caller_loc(), name="set_heading")

    @staticmethod
    def set_speed(b: BehaviorLike) -> Any:
        """A controller driving forward at the speed behavior ``b``."""
        from frob_spec.controller import Controller

        return Controller({SPEED: b}, loc=caller_loc(), name="set_speed")


class Buzzer(EffectorCapability):
    """Beeps: (frequency Hz, duration s) commands."""

    outputs = (BUZZER,)

    @staticmethod
    def set_buzzer(e: Event) -> Any:
        """A controller that beeps at each occurrence of ``e`` with its (frequency, duration)."""
        from frob_spec.controller import Controller

        return Controller({BUZZER: e}, loc=caller_loc(), name="set_buzzer")


class Camera(EffectorCapability):
    """Camera power: True for on."""

    outputs = (CAMERA,)


class Gripper(EffectorCapability):
    """Gripper commands ``"grasp"`` and ``"release"``."""

    outputs = (GRIPPER,)


class Speaker(EffectorCapability):
    """Speech output: the text to say."""

    outputs = (SPEAKER,)


ALL_CAPABILITIES: tuple[type[Capability], ...] = (
    Odometry, StuckDetection, RobotProperties, RangeDetection, Bumpers, Vision, Messages,
    GripperState, Battery, Keyboard, WheelControl, HeadingControl, Buzzer, Camera, Gripper, Speaker,
)
_BY_NAME = {c.__name__: c for c in ALL_CAPABILITIES}


class Robot:
    """A robot: a name and the capability classes it provides.

    >>> from frob_spec import Robot, Odometry, WheelControl
    >>> r = Robot("pioneer", [Odometry, WheelControl])
    >>> r.require({"Odometry"}, {"WheelControl"})
    >>> r.require({"Vision"}, set())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    frob_spec.errors.CapabilityError: the spec needs sensor capability Vision, which robot ...
      hint: run it on a robot that declares Vision, or remove the parts of the spec that use it
    """

    def __init__(self, name: str, capabilities: Iterable[type[Capability] | str]) -> None:
        caps: list[type[Capability]] = []
        for c in capabilities:
            if isinstance(c, str):
                if c not in _BY_NAME:
                    raise CapabilityError(f"unknown capability {c!r}", caller_loc(),
                                          f"known: {', '.join(sorted(_BY_NAME))}")
                caps.append(_BY_NAME[c])
            elif isinstance(c, type) and issubclass(c, Capability):
                caps.append(c)
            else:
                raise CapabilityError(f"not a capability class: {c!r}", caller_loc())
        self.name = name
        self.capabilities = tuple(caps)

    @property
    def sensor_names(self) -> list[str]:
        return sorted(c.__name__ for c in self.capabilities if c.kind == "sensor")

    @property
    def effector_names(self) -> list[str]:
        return sorted(c.__name__ for c in self.capabilities if c.kind == "effector")

    def has(self, capability: str) -> bool:
        return any(c.__name__ == capability for c in self.capabilities)

    def require(self, sensors: Iterable[str], effectors: Iterable[str],
                loc: SourceLoc | None = None) -> None:
        """Raise :class:`CapabilityError` naming the first missing capability."""
        for kind, names in (("sensor", sensors), ("effector", effectors)):
            for n in sorted(names):
                if not self.has(n):
                    raise CapabilityError(
                        f"the spec needs {kind} capability {n}, which robot {self.name!r} "
                        "does not have", loc,
                        f"run it on a robot that declares {n}, or remove the parts of the "
                        "spec that use it")

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, [{', '.join(c.__name__ for c in self.capabilities)}])"


def _everything() -> Robot:
    return Robot("any", ALL_CAPABILITIES)
