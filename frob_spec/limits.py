"""Bounds on work: the limits every reader and stage holds, and a time guard for stages.

Each limit is a constant here, with the reason for its value, and each is enforced where
the value enters (the world, scenario and trace readers, the evaluator, the executor),
so nothing downstream meets a value that makes it hang or fill memory: a file that
breaks one is refused with its file, its field and the limit.

:func:`time_limit` bounds a stage that runs the user's Python (importing a spec module,
lowering a task generator, exploring it) by wall-clock time: a loop that never gives
control back ends as :class:`StageTimeout`, naming the stage.

>>> import time
>>> try:
...     with time_limit(0.05, stage="waiting"):
...         while True:
...             time.sleep(0.01)
... except StageTimeout as e:
...     print(e.message)
waiting ran out of time (0.05 s)
"""

from __future__ import annotations

import gc
import math
import os
import resource
import signal
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any

from frob_spec.errors import FrobError
from frob_spec.source import SourceLoc

__all__ = [
    "MIN_DT",
    "WORKER_MEMORY",
    "limit_memory",
    "MAX_DT",
    "MAX_RUN_TICKS",
    "MAX_SCENARIO_SECONDS",
    "MAX_JSON_DEPTH",
    "MAX_ITEMS",
    "MAX_OVERRIDES",
    "MAX_COORD",
    "MIN_SIZE",
    "MIN_MASS",
    "MAX_MASS",
    "MAX_DEGREES",
    "MAX_WHEEL_SPEED",
    "MAX_WHEEL_ACCEL",
    "MAX_SONARS",
    "MAX_OBJECTS",
    "IMPORT_SECONDS",
    "EXPLORE_SECONDS",
    "LOWERING_SECONDS",
    "dt_problem",
    "StageTimeout",
    "time_limit",
]

# --------------------------------------------------------------------------- time

MIN_DT = 1e-3
"""Seconds: the shortest tick. 1 kHz is the fastest loop a mobile robot's controller runs,
and every stage's work grows with the ticks a second holds (the lowering's windows, the
witness replay, the cross-check): at 1e-9 s a cross-check never ends."""

MAX_DT = 1.0
"""Seconds: the longest tick. A robot that looks at its sensors less than once a second does
not react, and the cross-check allows one tick of slack at every phase boundary."""

MAX_RUN_TICKS = 100_000
"""Ticks a physics run lasts at most (1,000 s at the default 0.01 s, three times the default
duration). A run is kept in memory for its cross-check at about 6 KB a tick with the
default eight sonars (11 KB with :data:`MAX_SONARS`): 100,000 ticks are 0.6 to 1.1 GB."""

MAX_SCENARIO_SECONDS = MAX_RUN_TICKS * MAX_DT
"""Seconds: no run lasts longer, so a scripted time beyond it is a mistake (and one near
1e308 s has no tick number at all)."""

# --------------------------------------------------------------------------- files

MAX_JSON_DEPTH = 100
"""How deeply the values of a JSON (or TOML) file the tool reads may nest. A trace record
nests about six levels, a world four; the readers walk values recursively, and 100 keeps
them far from Python's recursion limit (1,000), where a deeper file would crash them."""

MAX_ITEMS = 10_000
"""Entries in one list of a world or scenario file (obstacles, walls, events, waypoints):
each is checked at load and many are looked at every tick; no room or script needs more."""

MAX_OVERRIDES = 1_000
"""Sensor overrides in a scenario: every tick of a run looks at each of them."""

# --------------------------------------------------------------------------- worlds

MAX_COORD = 1e4
"""Metres: positions, lengths and sensor ranges beyond 10 km are refused as corrupt; pymunk
works in floats, and a world's bounding boxes must stay finite."""

MIN_SIZE = 1e-3
"""Metres: the smallest radius, width or thickness of a body. pymunk lets bodies overlap by
its collision slop (0.5 mm, ``runtime.plant.COLLISION_SLOP``), so a thinner body is not
solid, and a zero-sized one has no moment of inertia (pymunk asserts)."""

MIN_MASS = 1e-3
"""Kilograms: a gram. pymunk's solver turns the ratio of the heaviest body to the lightest
into force; far beyond these bounds the state becomes NaN."""

MAX_MASS = 1e4
"""Kilograms: ten tonnes (see :data:`MIN_MASS`)."""

MAX_DEGREES = 360.0
"""Degrees: headings and angles are given within one turn either way."""

MAX_WHEEL_SPEED = 10.0
"""m/s (36 km/h). Each tick takes ``ceil(speed * dt / MAX_SUBSTEP_TRAVEL)`` physics
substeps (``runtime.plant``): 20 at this speed and the default tick, 1e302 at 1e300 m/s."""

MAX_WHEEL_ACCEL = 100.0
"""m/s^2 (about 10 g): the drive's force limit is mass times this."""

MAX_SONARS = 32
"""Sonars on the ring (a Pioneer has 16, a B21 24). Each is a ray cast every tick, and a
reading and a hit point in every tick record of the trace: 32 keep a default run (300 s)
in memory near 340 MB, where 100,000 wrote a 1.5 GB trace for 3 s simulated."""

MAX_OBJECTS = 100
"""Movable objects: each is a body the physics steps at every substep, and a position in
every tick record of the trace."""

# --------------------------------------------------------------------------- stages

IMPORT_SECONDS = 10.0
"""Seconds an import of a spec module may take. A spec module builds values, in
milliseconds; the libraries that take seconds to import (z3, numpy, python-control) are
imported by the tool before it (a spec's own first import of one of them may take a
second or two)."""

LOWERING_SECONDS = 60.0
"""Seconds ``explain`` and ``graph`` may lower a spec in (``check`` gives its lowering
``--timeout``): a task generator that never yields ends as a timeout, not a hang."""

EXPLORE_SECONDS = 10.0
"""Seconds :func:`frob_spec.explore.requirements` may explore a task for a listing: a task
function that loops without yielding would otherwise never let it finish."""


def dt_problem(dt: object) -> str | None:
    """What is wrong with ``dt`` as a tick, or ``None``: the one rule every entrance asks.

    >>> dt_problem(0.01) is None, dt_problem(0.0001)
    (True, 'dt = 0.0001 s is outside [0.001, 1] s')
    """
    if isinstance(dt, bool) or not isinstance(dt, int | float) or not math.isfinite(dt):
        return f"dt must be a number of seconds, not {dt!r}"
    if not MIN_DT <= dt <= MAX_DT:
        return f"dt = {dt:g} s is outside [{MIN_DT:g}, {MAX_DT:g}] s"
    return None


# --------------------------------------------------------------------------- time guard


class StageTimeout(FrobError, TimeoutError):
    """A stage ran out of its time.

    Attributes
    ----------
    stage:
        What was running (``"lowering"``, ``"importing examples/x.py"``).
    seconds:
        Its time limit.
    where:
        The innermost frame of the user's code it was in when time ran out, as
        ``(file, line)``, or ``None``.
    """

    def __init__(self, stage: str, seconds: float, loc: SourceLoc | None = None,
                 hint: str | None = None, where: tuple[str, int] | None = None) -> None:
        self.stage = stage
        self.seconds = seconds
        self.where = where
        super().__init__(f"{stage} ran out of time ({seconds:g} s)", loc, hint)


class _Expired(BaseException):
    """Raised by the alarm into the running code. A BaseException, so that the user's
    ``except Exception`` cannot swallow it; :func:`time_limit` turns it into
    :class:`StageTimeout` at its own boundary."""

    def __init__(self, token: object) -> None:
        super().__init__()
        self.token = token


class _Guard:
    """The process's active limits (a stack, innermost last) and the SIGALRM handler that
    was there before the first of them (a test runner's own timer, say)."""

    def __init__(self) -> None:
        self.stack: list[tuple[float, object]] = []  # (deadline on time.monotonic, token)
        self.previous: Any = None
        self.previous_deadline: float | None = None
        self.hook: Any = None  # sys.unraisablehook before the first limit

    def unraisable(self, args: Any) -> None:
        """An alarm that landed where Python can only report it (a callback run from C
        the checks below did not recognise) is not an error: it fires again in 50 ms.
        Anything else goes to the hook that was there."""
        if isinstance(args.exc_value, _Expired):
            return
        (self.hook or sys.__unraisablehook__)(args)

    def arm(self) -> None:
        """Set the timer to the nearest deadline (or the previous owner's)."""
        deadlines = [d for d, _ in self.stack]
        if self.previous_deadline is not None:
            deadlines.append(self.previous_deadline)
        if not deadlines:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            return
        left = max(1e-4, min(deadlines) - time.monotonic())
        # after the first expiry it fires again every 50 ms: code that swallows even a
        # BaseException is interrupted again until it gives control back
        signal.setitimer(signal.ITIMER_REAL, left, 0.05)

    def fire(self, signum: int, frame: FrameType | None) -> None:
        now = time.monotonic()
        for deadline, token in self.stack:  # the outermost expired limit wins
            if deadline <= now:
                if _unsafe_to_raise(frame):
                    # raised inside the solver's bindings it would leave a half-made
                    # object; inside a finaliser or a collector's callback it would be
                    # lost to sys.unraisablehook: the timer fires again in 50 ms, by
                    # when it is back in other code
                    return
                raise _Expired(token)
        if self.previous_deadline is not None and self.previous_deadline <= now:
            handler, self.previous_deadline = self.previous, None
            self.arm()
            if callable(handler):
                handler(signum, frame)
            elif handler == signal.SIG_DFL:  # the default ends the process: so be it
                signal.signal(signal.SIGALRM, signal.SIG_DFL)
                os.kill(os.getpid(), signal.SIGALRM)
            return
        self.arm()  # early (a timer rounding): wait again


WORKER_MEMORY = 4 * 2**30
"""Bytes of address space a worker process (a check, a soak job) may take: a runaway spec
or solver ends with a MemoryError in its worker, not by filling the machine."""


def limit_memory(nbytes: int = WORKER_MEMORY) -> None:
    """Bound this process's address space to ``nbytes`` (never above a bound already set);
    for worker processes only (the bound is for the whole process, for good)."""
    try:
        _soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        want = nbytes if hard == resource.RLIM_INFINITY else min(nbytes, hard)
        resource.setrlimit(resource.RLIMIT_AS, (want, hard))
    except (ValueError, OSError):
        pass  # a platform without the bound: the time limits still hold


_GUARD = _Guard()

_SOLVER_DIRS = tuple(f"{os.sep}{name}{os.sep}" for name in ("z3", "cvc5"))


def _unsafe_to_raise(frame: FrameType | None, depth: int = 32) -> bool:
    """Whether the code that ``frame`` runs is where an exception would be lost or harmful:
    a garbage collection under way (its callbacks, the finalisers and weakref callbacks it
    runs), a ``__del__`` or weakref callback at any time, or a solver's Python bindings."""
    if _COLLECTING:
        return True
    callbacks = {getattr(getattr(cb, "__func__", cb), "__code__", None) for cb in gc.callbacks}
    while frame is not None and depth > 0:
        code = frame.f_code
        if (code.co_name == "__del__" or code in callbacks
                or code.co_filename.endswith(_WEAKREF)
                or any(d in code.co_filename for d in _SOLVER_DIRS)):
            return True
        frame, depth = frame.f_back, depth - 1
    return False


_WEAKREF = f"{os.sep}weakref.py"  # the standard library's weakref callbacks live there
_COLLECTING: list[str] = []  # non-empty while a garbage collection runs


def _collection(phase: str, info: dict[str, int]) -> None:
    """Mark a collection's span; the first callback, so every other one lies inside it."""
    if phase == "start":
        _COLLECTING.append(phase)
    elif _COLLECTING:
        _COLLECTING.pop()


gc.callbacks.insert(0, _collection)


def _usable() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def time_limit(seconds: float | None, *, stage: str, loc: SourceLoc | None = None,
               hint: str | None = None) -> Iterator[None]:
    """Run the ``with`` block for at most ``seconds`` of wall-clock time.

    Parameters
    ----------
    seconds:
        The limit; ``None`` or infinity: none.
    stage:
        What the block does, for the message (``"lowering"``).
    loc, hint:
        Where and what to do, for the :class:`StageTimeout`.

    Raises
    ------
    StageTimeout
        When the time ran out; ``where`` holds the innermost line of user code (a frame
        outside the tool's own packages) it was running.

    Notes
    -----
    The guard is ``SIGALRM``: it interrupts Python code between two bytecodes, so a loop
    in Python (``while True: pass``) ends, but one call into C that never returns (a
    solver, a huge integer power) ends only when it returns. It works in the main thread
    of a process with ``signal.setitimer`` (POSIX); elsewhere the block runs unbounded.
    Limits nest (the nearest deadline fires first, and the outermost expired limit owns
    the timeout), and a ``SIGALRM`` timer already set by someone else is kept and fired.
    """
    if seconds is None or math.isinf(seconds) or not _usable():
        yield
        return
    if not seconds > 0:
        raise ValueError(f"a time limit must be positive, not {seconds!r}")
    token = object()
    outermost = not _GUARD.stack
    if outermost:
        old_left, _ = signal.getitimer(signal.ITIMER_REAL)
        previous = signal.signal(signal.SIGALRM, _GUARD.fire)
        # None: a handler installed from C, which cannot be put back: the default then
        _GUARD.previous = signal.SIG_DFL if previous is None else previous
        _GUARD.previous_deadline = time.monotonic() + old_left if old_left > 0 else None
        _GUARD.hook = sys.unraisablehook
        sys.unraisablehook = _GUARD.unraisable
    deadline = time.monotonic() + seconds
    _GUARD.stack.append((deadline, token))
    try:
        _GUARD.arm()
        yield
    except BaseException as e:
        # the alarm, or an error it caused where it landed (inside a ctypes call into the
        # solver it comes back as that call's ArgumentError)
        expired = _expired_in(e)
        _GUARD.stack = [x for x in _GUARD.stack if x[1] is not token]  # no second alarm
        if isinstance(e, StageTimeout):
            raise
        if expired is None:
            # ctypes reports an exception raised while it converts arguments as its own
            # ArgumentError, with no chain: an error out of a block past its deadline is
            # taken for the alarm (at worst an honest timeout)
            if not (isinstance(e, Exception) and time.monotonic() >= deadline):
                raise
            raise StageTimeout(stage, seconds, loc, hint, _user_line(e)) from None
        if expired.token is not token:
            raise expired from None
        raise StageTimeout(stage, seconds, loc, hint, _user_line(expired)) from None
    finally:
        try:
            _GUARD.stack = [x for x in _GUARD.stack if x[1] is not token]
            if outermost:
                signal.setitimer(signal.ITIMER_REAL, 0.0)
        finally:
            if outermost:
                signal.signal(signal.SIGALRM, _GUARD.previous)
                if sys.unraisablehook == _GUARD.unraisable and _GUARD.hook is not None:
                    sys.unraisablehook = _GUARD.hook
                _GUARD.hook = None
                if _GUARD.previous_deadline is not None:  # the other owner's timer goes on
                    left = max(1e-4, _GUARD.previous_deadline - time.monotonic())
                    signal.setitimer(signal.ITIMER_REAL, left)
                _GUARD.previous, _GUARD.previous_deadline = None, None
            else:
                _GUARD.arm()


def _expired_in(e: BaseException) -> _Expired | None:
    """The alarm ``e`` is, or was raised while handling (its chain of causes), if any."""
    seen: set[int] = set()
    x: BaseException | None = e
    while x is not None and id(x) not in seen:
        if isinstance(x, _Expired):
            return x
        if isinstance(x, StageTimeout):  # an inner limit's, already turned into its timeout
            return None
        seen.add(id(x))
        x = x.__cause__ if x.__cause__ is not None else (
            None if x.__suppress_context__ else x.__context__)
    return None


def _user_line(e: BaseException) -> tuple[str, int] | None:
    """The innermost frame of ``e``'s traceback in the user's code: outside this project's
    packages, the standard library and installed packages."""
    import sysconfig

    ours = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    skip = tuple(os.path.join(ours, p) + os.sep for p in ("frob_spec", "checker", "runtime"))
    skip += tuple(os.path.abspath(sysconfig.get_paths()[k]) + os.sep
                  for k in ("stdlib", "platstdlib", "purelib", "platlib"))
    found = None
    tb = e.__traceback__
    while tb is not None:
        name = tb.tb_frame.f_code.co_filename
        if not name.startswith("<") and not os.path.abspath(name).startswith(skip):
            found = (name, tb.tb_lineno)
        tb = tb.tb_next
    return found
