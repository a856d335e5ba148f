"""frob_spec: robot tasks in a FROB-style functional reactive DSL, and their one semantics.

Behaviors and events (sec. 3.1 of the FROB paper), robot capabilities and
controllers, the task monad (sec. 3.2) with the constructs of the other
languages of sec. 2, arbitration (sec. 4.3, 4.4), properties and assumptions,
and the reference evaluator every other part of the project builds on.
"""

from frob_spec.arbitration import Situation, Stimulus, situation, subsumes, vote, with_priority
from frob_spec.behavior import (
    Behavior,
    ap,
    as_behavior,
    const,
    delay,
    derivative,
    false_b,
    if_b,
    integral,
    lift,
    lift0,
    lift1,
    lift2,
    lift3,
    lift4,
    local_time,
    pair,
    recursive,
    sensor,
    time,
    true_b,
)
from frob_spec.capabilities import (
    BUZZER,
    CAMERA,
    GRIPPER,
    HEADING,
    SPEAKER,
    SPEED,
    WHEELS,
    Battery,
    Bumpers,
    Buzzer,
    Camera,
    Effector,
    Gripper,
    GripperState,
    HeadingControl,
    Keyboard,
    Messages,
    Odometry,
    RangeDetection,
    Robot,
    RobotProperties,
    Speaker,
    StuckDetection,
    Vision,
    WheelControl,
)
from frob_spec.clock import Clock
from frob_spec.contract import ContractBreak, Declared, declared
from frob_spec.controller import Controller, controller, no_command
from frob_spec.do import task
from frob_spec.errors import (
    CapabilityError,
    ClockError,
    EffectorDeclarationError,
    FrobError,
    InstantaneousLoopError,
    SpecError,
    SpecTypeError,
    SymbolicBranchError,
    TraceError,
)
from frob_spec.evaluator import ActiveTask, Conflict, ConflictError, Evaluator, Step
from frob_spec.event import (
    Event,
    after,
    every,
    holds,
    lift_e,
    merge,
    merge_with,
    message,
    never,
    sensor_event,
    when,
)
from frob_spec.explore import Requirements, requirements
from frob_spec.node import NO_EVENT
from frob_spec.properties import (
    Spec,
    always,
    at_most,
    commanded,
    commanding,
    deadline,
    min_separation,
    never_,
    not_before,
    occurs_within,
    spec,
)
from frob_spec.scripted import Scripted, run, sample
from frob_spec.switching import hold, step, step_accum, switch, till
from frob_spec.task import (
    TIMED_OUT,
    Task,
    TaskException,
    as_task,
    beep,
    both,
    camera,
    catch,
    command,
    db,
    db_set,
    db_update,
    fail,
    forever,
    get_state,
    grasp,
    interrupt,
    is_running,
    lift_t,
    maintain,
    mk_task,
    named,
    par_obs,
    parallel,
    periodic,
    pure,
    race,
    receive,
    repeat,
    resume,
    say,
    scope,
    send,
    set_state,
    snapshot_now,
    spawn,
    state,
    status,
    terminate,
    time_limit,
    time_limit_,
    ungrasp,
    wait,
)

__version__ = "0.1.0"

__all__ = [
    # behaviors (sec. 3.1)
    "Behavior", "as_behavior", "const", "lift0", "lift", "lift1", "lift2", "lift3", "lift4", "ap",
    "if_b", "pair", "recursive", "sensor", "time", "local_time", "integral", "derivative", "delay",
    "true_b", "false_b",
    # events
    "Event", "NO_EVENT", "sensor_event", "never", "when", "holds", "after", "every", "merge",
    "merge_with", "lift_e", "message", "Clock",
    # switching
    "till", "switch", "step", "step_accum", "hold",
    # capabilities and controllers (sec. 3.2)
    "Effector", "Robot", "Odometry", "StuckDetection", "RobotProperties", "RangeDetection",
    "Bumpers", "Vision", "Messages", "GripperState", "Battery", "Keyboard", "WheelControl",
    "HeadingControl",
    "Buzzer", "Camera", "Gripper", "Speaker", "WHEELS", "HEADING", "SPEED", "BUZZER", "CAMERA",
    "GRIPPER", "SPEAKER", "Controller", "controller", "no_command",
    # tasks (sec. 3.2, 4, and the constructs of sec. 2)
    "Task", "task", "as_task", "mk_task", "lift_t", "wait", "pure", "snapshot_now", "time_limit",
    "time_limit_", "TIMED_OUT", "race", "both", "parallel", "par_obs", "repeat", "forever",
    "periodic", "get_state", "set_state", "state", "send", "receive", "named", "interrupt",
    "resume", "status", "is_running", "spawn", "terminate", "scope", "fail", "catch",
    "TaskException", "db", "db_set", "db_update", "maintain", "command", "camera", "grasp",
    "ungrasp", "say", "beep", "declared", "Declared", "ContractBreak",
    # arbitration (sec. 4.3, 4.4)
    "Stimulus", "with_priority", "subsumes", "Situation", "situation", "vote",
    # properties and assumptions
    "Spec", "spec", "deadline", "always", "never_", "commanded", "commanding", "at_most",
    "not_before", "min_separation", "occurs_within",
    # the reference semantics
    "Evaluator", "Step", "ActiveTask", "Conflict", "ConflictError", "Scripted", "sample", "run",
    "Requirements", "requirements",
    # errors
    "FrobError", "SpecError", "SpecTypeError", "ClockError", "CapabilityError",
    "EffectorDeclarationError", "SymbolicBranchError", "InstantaneousLoopError", "TraceError",
    "__version__",
]
