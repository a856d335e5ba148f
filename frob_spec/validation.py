"""What makes a spec wrong whatever tool reads it: the one validation every command runs.

``check``, ``prove``, ``explain``, ``graph``, ``run`` and ``fuzz`` all call
:func:`validate_spec` before they work on a spec, so a spec one of them refuses, all of
them refuse, with the same error (file, line and hint). A spec is refused when

* its task uses a sensor or an effector whose capability its robot lacks (what the
  exploration of the task could see; a part it could not see is still refused by the
  evaluator when that part starts);
* a property is about an effector that does not exist, or one its robot lacks, or
  reads a sensor its robot lacks: such a property holds or fails for no reason the spec
  states (``never_(commanding(BUZZER))`` on a robot without a buzzer is true of every
  run), so it is a mistake, not a proof;
* an assumption is about an event the task never reads (a typo, or an assumption left
  over), when the task could be explored whole.
"""

from __future__ import annotations

from frob_spec.capabilities import Robot, capability_of_effector, capability_of_sensor
from frob_spec.errors import CapabilityError, SpecError
from frob_spec.explore import Requirements, requirements
from frob_spec.node import Node
from frob_spec.properties import Always, Never, Property, Spec
from frob_spec.source import SourceLoc, is_internal
from frob_spec.walk import iter_nodes

__all__ = ["validate_spec"]


def validate_spec(spec: Spec) -> Requirements:
    """Refuse ``spec`` if it is wrong in one of the ways the module docstring lists; what
    its task needs, as exploration found it, otherwise.

    Raises
    ------
    CapabilityError
        The task or a property needs a capability the robot lacks.
    SpecError
        A property names an effector that does not exist, or an assumption is about an
        event the task never reads.
    """
    req = requirements(spec.task)
    if spec.robot is not None:
        _task_capabilities(spec, spec.robot, req)
    for p in spec.properties:
        _property(spec, p, req)
    _assumptions(spec, req)
    return req


def _here(loc: SourceLoc | None, fallback: SourceLoc) -> SourceLoc:
    """``loc`` if it is a line of a spec (not of frob_spec itself), else ``fallback``."""
    if loc is None or loc.line <= 0 or is_internal(loc.file):
        return fallback
    return loc


def _missing(kind: str, cap: str, robot: Robot, spec: Spec) -> tuple[str, str]:
    return (f"spec {spec.name!r} needs {kind} capability {cap}, which its robot "
            f"{robot.name!r} does not have",
            f"give the robot {cap} (robot= at line {spec.loc.line}), or remove the parts of the "
            "spec that use it")


def _task_capabilities(spec: Spec, robot: Robot, req: Requirements) -> None:
    uses: list[tuple[int, str, str, str, SourceLoc]] = []  # (line, kind, cap, what, where)
    for name in req.sensors:
        cap = capability_of_sensor(name)
        if cap is not None and not robot.has(cap):
            at = _here(req.used_at.get(f"sensor:{name}"), spec.loc)
            uses.append((at.line, "sensor", cap, f"it reads {name}", at))
    for e in req.effectors:
        if not robot.has(e.capability):
            at = _here(req.used_at.get(f"effector:{e.name}"), spec.loc)
            uses.append((at.line, "effector", e.capability, f"it writes {e.name}", at))
    if uses:
        _, kind, cap, what, at = min(uses, key=lambda u: (u[0], u[2], u[3]))
        message, hint = _missing(kind, cap, robot, spec)
        raise CapabilityError(f"{message} ({what} here)", at, hint)


def _property(spec: Spec, p: Property, req: Requirements) -> None:
    if not isinstance(p, (Always, Never)):
        return
    written = {e.name for e in req.effectors}
    for n in iter_nodes(p.predicate):
        if not isinstance(n, Node):
            continue
        at = _here(n.loc, p.loc)
        if n.op in ("commanding", "commanded"):
            name = n.data if n.op == "commanding" else n.data[0]
            cap = capability_of_effector(name)
            if cap is None and name not in written:
                raise SpecError(f"the property {p.name!r} is about the effector {name!r}, which "
                                "does not exist", at,
                                "use one of the effectors of frob_spec (WHEELS, HEADING, SPEED, "
                                "BUZZER, CAMERA, GRIPPER, SPEAKER) or one the task writes")
            if cap is not None and spec.robot is not None and not spec.robot.has(cap):
                raise CapabilityError(
                    f"the property {p.name!r} is about the effector {name}, which robot "
                    f"{spec.robot.name!r} does not have (it needs {cap}): it says nothing "
                    "about this spec", at,
                    f"give the robot {cap} (robot= at line {spec.loc.line}), or drop the "
                    "property")
        elif n.op == "sensor":
            cap = capability_of_sensor(n.data)
            if cap is not None and spec.robot is not None and not spec.robot.has(cap):
                raise CapabilityError(
                    f"the property {p.name!r} reads {n.data}, which robot {spec.robot.name!r} "
                    f"cannot sense (it needs {cap})", at,
                    f"give the robot {cap} (robot= at line {spec.loc.line}), or drop the "
                    "property")


def _assumptions(spec: Spec, req: Requirements) -> None:
    if not req.complete:
        return  # what the task reads is not fully known: no assumption is refused for it
    for a in spec.assumptions:
        if a.event not in req.sensors and a.event != "messages":
            known = ", ".join(sorted(req.sensors)) or "none"
            raise SpecError(f"the assumption '{a.describe()}' is about {a.event!r}, which the "
                            f"task {spec.name!r} never reads", a.loc,
                            f"the events and inputs it reads: {known}")
