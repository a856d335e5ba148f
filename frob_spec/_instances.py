"""Running task instances: the task half of the reference evaluator.

A started task is an instance in a tree that mirrors the task term. Each tick
the evaluator walks the *active* tree twice: ``check`` (top-down: an outer
termination is looked at before anything inside it) and ``collect`` (the
effector commands of the active primitives). Tasks not started, finished or
frozen are not in the walk, so the cost of a tick follows the active part of
the spec, not its size.

Completion flows upward through ``child_done`` / ``child_raised``; a
successor is started at once, so chains of instantaneous tasks settle within
the tick (bounded by the evaluator). The one dispatch table ``TASK_OPS`` maps
each task op of :mod:`frob_spec.task` to its instance class.
"""

from __future__ import annotations

import abc
import contextlib
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any

from frob_spec._signals import Ctx, Instantiation
from frob_spec.behavior import Behavior
from frob_spec.contract import ContractBreak
from frob_spec.controller import Controller
from frob_spec.errors import FrobError, SpecError, SpecTypeError
from frob_spec.event import Event, after
from frob_spec.node import NO_EVENT
from frob_spec.source import SourceLoc, attribute_to, is_internal
from frob_spec.task import TIMED_OUT, Task, TaskException, as_task

if TYPE_CHECKING:
    from frob_spec.evaluator import Evaluator

__all__ = ["Inst", "Root", "TASK_OPS", "start_instance", "parallel", "show_branch"]

_NO = NO_EVENT

Write = tuple[Any, Any, "Inst"]  # (effector, value, writer)

# Where an instance sits among the parallel constructs above it: one
# (parallel instance serial, child) pair per level.
Branch = tuple[tuple[int, int | str], ...]


def parallel(a: Branch, b: Branch) -> bool:
    """Whether two instances are in different children of one running parallel construct
    (and so may write at the same tick); otherwise one came after the other."""
    for (pa, ca), (pb, cb) in zip(a, b, strict=False):
        if pa != pb:
            return False
        if ca != cb:
            return True
    return False


def show_branch(b: Branch) -> str:
    """``0.1``: the children taken from the root; ``main`` at the root."""
    return ".".join(str(c) for _, c in b if c != "body") or "main"


class Parent(abc.ABC):
    """What an instance reports to when it ends."""

    @abc.abstractmethod
    def child_done(self, child: Inst, value: Any) -> None:
        """``child`` ended with ``value``."""

    @abc.abstractmethod
    def child_raised(self, child: Inst, exc: TaskException) -> None:
        """``child`` raised ``exc``."""


class Inst(Parent):
    """One running task."""

    __slots__ = ("ev", "parent", "node", "branch", "started", "done", "depth", "xform", "label",
                 "port")

    def __init__(self, ev: Evaluator, parent: Parent, node: Task, branch: Branch,
                 depth: int, xform: Callable[[Controller], Controller] | None) -> None:
        self.ev = ev
        self.parent = parent
        self.node = node
        self.branch = branch
        self.started = ev.ctx.tick
        self.done = False
        self.depth = depth
        self.xform = xform
        self.label = node.name
        self.port: Port | None = None

    # lifecycle ------------------------------------------------------------------------
    def start(self) -> None:
        """Begin at the current tick; may end at once (instantaneous tasks)."""

    def check(self) -> None:
        """Look at this tick's terminating events (never on the start tick)."""

    def children(self) -> Iterator[Inst]:
        return iter(())

    def collect(self, out: list[Write]) -> None:
        for ch in self.children():
            ch.collect(out)

    def abort(self) -> None:
        """Stop now, without a result (an outer termination won)."""
        if self.done:
            return
        self.done = True
        self.ev.changed()
        for ch in list(self.children()):
            ch.abort()

    def finish(self, value: Any) -> None:
        if self.done:
            return
        if self.started == self.ev.ctx.tick:
            self.ev.count_instant(self.node)  # bounds chains of instantaneous tasks
        self.done = True
        self.ev.changed()
        self.parent.child_done(self, value)

    def raise_(self, exc: TaskException) -> None:
        if self.done:
            return
        if self.started == self.ev.ctx.tick:
            self.ev.count_instant(self.node)
        self.done = True
        self.ev.changed()
        for ch in list(self.children()):
            ch.abort()
        self.parent.child_raised(self, exc)

    # children ---------------------------------------------------------------------------
    def child_done(self, child: Inst, value: Any) -> None:
        # only kinds that start children override this; reaching it is an evaluator bug
        raise AssertionError(f"{type(self).__name__} has no children, yet one ended")

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.raise_(exc)

    def spawn_child(self, t: Any, branch: Branch | None = None,
                    parent: Parent | None = None) -> Inst:
        """Create and start a child instance of task ``t``."""
        return start_instance(self.ev, parent or self, as_task(t, self.node.loc),
                              self.branch if branch is None else branch, self.depth + 1,
                              self.xform)

    def active(self, path: tuple[str, ...], out: list[tuple[tuple[str, ...], Inst]]) -> None:
        """Append (path, leaf) for each active leaf below this instance."""
        here = (*path, self.path_label())
        kids = list(self.children())
        if not kids:
            out.append((here, self))
        for ch in kids:
            ch.active(here, out)

    def path_label(self) -> str:
        return self.label

    def loc(self) -> SourceLoc:
        return self.node.loc


def start_instance(ev: Evaluator, parent: Parent, t: Task, branch: Branch,
                   depth: int, xform: Callable[[Controller], Controller] | None) -> Inst:
    cls = TASK_OPS.get(t.op)
    if cls is None:
        raise SpecError(f"not a task construct: {t.op!r}", t.loc)
    if depth > ev.max_depth:
        raise _too_deep(f"more than {ev.max_depth}", t)
    inst = cls(ev, parent, t, branch, depth, xform)
    ev.changed()
    try:
        inst.start()
    except RecursionError:
        # Python's stack can run out before max_depth (each level takes a few frames)
        raise _too_deep(f"{depth} or more", t) from None
    except SpecError as e:
        if isinstance(e.__cause__, RecursionError):  # wrapped by a task generator's handler
            raise _too_deep(f"{depth} or more", t) from None
        raise
    return inst


def _too_deep(how: str, t: Task) -> SpecError:
    return SpecError(
        f"tasks are nested {how} deep: unbounded recursion?", t.loc,
        "end a recursive task generator with 'return loop()' (a tail call, constant depth) "
        "instead of 'yield loop()'")


class Port:
    """The observable output of a subtree, one tick delayed (``par_obs``, ``till_b``)."""

    __slots__ = ("ctx", "tick", "now", "prev")

    def __init__(self, ctx: Ctx) -> None:
        self.ctx = ctx
        self.tick = -1
        self.now: dict[str, Any] = {}
        self.prev: dict[str, Any] = {}

    def record(self, tick: int, writes: list[Write]) -> None:
        if tick != self.tick:
            self.prev = self.now if self.tick == tick - 1 else {}
            self.tick = tick
        self.now = {eff.name: v for eff, v, _ in writes}

    def observed(self) -> dict[str, Any]:
        return self.prev if self.tick == self.ctx.tick else self.now


def _observe(port: Port) -> Behavior:
    return Behavior("observe", (), port, SourceLoc(__file__, 0))


# -- primitive and instantaneous tasks --------------------------------------------------------

class PrimInst(Inst):
    """``mk_task``: a controller and a terminating event."""

    __slots__ = ("outs", "until", "window", "broke")

    def start(self) -> None:
        c, e = self.node.args[:2]
        # a declared contract: the window its own end must fall in, to hold the run to it
        self.window = self.node.args[2].window(self.ev.ctx.dt) if len(self.node.args) > 2 \
            else None
        self.broke = False
        if c is not None and self.xform is not None:
            c = self.xform(c)
            if not isinstance(c, Controller):
                raise SpecTypeError("the function given to bmap must return a Controller",
                                    self.node.loc)
        if c is not None:
            self.ev.check_effectors(c.writes, self.node.loc)
        inst = Instantiation(self.ev.ctx, self.node.loc)
        self.outs = [] if c is None else [(eff, inst.any(cmd), isinstance(cmd, Event))
                                          for eff, cmd in c.writes.items()]
        self.until = inst.event(e)
        self.until.get()  # start the event now; occurrences at the start tick do not count

    def check(self) -> None:
        if self.started == self.ev.ctx.tick:
            return
        v = self.until.get()
        if self.window is not None and not self.broke:
            ran = self.ev.ctx.tick - self.started
            lo, hi = self.window
            if v is not _NO and ran < lo:
                self._broken(ran, "short")
            elif v is _NO and hi is not None and ran >= hi:  # active on a tick it must not be
                self._broken(ran, "long")
        if v is not _NO:
            self.finish(v)

    def _broken(self, ran: int, how: str) -> None:
        self.broke = True
        self.ev.contract_breaks.append(ContractBreak(self.label, self.node.loc, self.started,
                                                     ran, how, self.node.args[2]))

    def collect(self, out: list[Write]) -> None:
        for eff, r, is_event in self.outs:
            v = r.get()
            if is_event and v is _NO:
                continue
            out.append((eff, v, self))


class _Instant(Inst):
    __slots__ = ()

    def start(self) -> None:
        self.finish(self.value())

    def value(self) -> Any:
        return None


class ReturnInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        return self.node.data


class SnapshotNowInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        return Instantiation(self.ev.ctx).behavior(self.node.args[0]).get()


class GetStateInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        return self.ev.ctx.state


class SetStateInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        ctx = self.ev.ctx
        try:
            ctx.state = self.node.data(ctx.state)
        except FrobError:
            raise
        except Exception as e:
            raise SpecError(f"the function given to set_state raised {type(e).__name__}: {e}",
                            self.node.loc) from e
        return None


class DbSetInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        key, f = self.node.data
        db = self.ev.ctx.db
        try:
            db[key] = f(db.get(key))
        except Exception as e:
            raise SpecError(f"updating database entry {key!r} raised {type(e).__name__}: {e}",
                            self.node.loc) from e
        return None


class SendInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        self.ev.outbox.append(self.node.data)
        return None


class CommandInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        eff, v = self.node.data
        self.ev.check_effectors((eff,), self.node.loc)
        self.ev.impulses.append((eff, v, self))
        return None


class InterruptInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        target = self.ev.named.get(self.node.data)
        if target is not None:
            target.interrupt()
        return None


class ResumeInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        target = self.ev.named.get(self.node.data)
        if target is not None:
            target.resume()
        return None


class TerminateInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        name = self.node.data
        sp = self.ev.spawned.get(name)
        if sp is not None:
            scope, inst = sp
            scope.drop(name, inst, "terminated")
        else:
            target = self.ev.named.get(name)
            if target is not None:
                target.finish(None)
        return None


class FailInst(Inst):
    __slots__ = ()

    def start(self) -> None:
        self.raise_(self.node.data)


# -- sequencing -------------------------------------------------------------------------------

class DoInst(Inst):
    """A task generator (do-notation) or a task function called at start."""

    __slots__ = ("gen", "child", "sync", "pending", "fn_name", "def_loc")

    def start(self) -> None:
        fn, args, kwargs, name, is_gen, def_loc = self.node.data
        self.fn_name, self.def_loc = name, def_loc
        self.child: Inst | None = None
        self.sync = False
        self.pending: tuple[bool, Any] | None = None
        self.gen = None
        try:
            with attribute_to(self.attribution()):
                made = fn(*args, **kwargs)
        except (FrobError, TaskException) as e:
            if isinstance(e, TaskException):
                self.raise_(e)
                return
            raise
        except Exception as e:
            raise SpecError(f"task {name} raised {type(e).__name__}: {e}", self.node.loc) from e
        if is_gen:
            self.gen = made
            self.advance(False, None)
        else:
            self.become(made)

    def become(self, t: Any) -> None:
        """Tail position: this instance's result is ``t``'s."""
        t = as_task(t, self.node.loc, "a task returned by a task function")
        if self.adopt(t):
            self.advance(False, None)
            return
        self.gen = None
        self.run_child(t)
        self.drain()

    def adopt(self, t: Task) -> bool:
        """A generator in tail position runs in this instance, keeping the depth constant."""
        if not (t.op == "do" and t.data[4]):
            return False
        fn, args, kwargs, name, _, def_loc = t.data
        self.node, self.fn_name, self.def_loc, self.label = t, name, def_loc, name
        try:
            with attribute_to(self.attribution()):
                self.gen = fn(*args, **kwargs)
        except Exception as e:
            raise SpecError(f"task {name} raised {type(e).__name__}: {e}", t.loc) from e
        self.ev.count_instant(t)
        return True

    def attribution(self) -> SourceLoc | None:
        """For frob_spec's own task generators, the spec line that asked for the task."""
        return self.node.loc if is_internal(self.def_loc.file) else None

    def yield_loc(self) -> SourceLoc:
        frame = getattr(self.gen, "gi_frame", None)
        if frame is not None:
            return SourceLoc(frame.f_code.co_filename, frame.f_lineno)
        return self.def_loc

    def run_child(self, t: Task) -> None:
        self.sync = True
        try:
            self.child = self.spawn_child(t)
        finally:
            self.sync = False

    def drain(self) -> None:
        """If the child ended during its own start, hand its result on."""
        if self.pending is not None and not self.done:
            raised, v = self.pending
            self.pending = None
            self.child = None
            if self.gen is None:
                if raised:
                    self.raise_(v)
                else:
                    self.finish(v)
            else:
                self.advance(raised, v)

    def advance(self, raised: bool, value: Any) -> None:
        gen = self.gen
        while not self.done:
            try:
                with attribute_to(self.attribution()):
                    y = gen.throw(value) if raised else gen.send(value)  # type: ignore[union-attr]
            except StopIteration as stop:
                if isinstance(stop.value, Task) and self.adopt(stop.value):
                    gen, raised, value = self.gen, False, None  # a loop, not a recursion
                    continue
                if isinstance(stop.value, Task):
                    self.become(stop.value)
                else:
                    self.finish(stop.value)
                return
            except TaskException as e:
                self.gen = None
                self.raise_(e)
                return
            except FrobError:
                raise
            except Exception as e:
                raise SpecError(f"task {self.fn_name} raised {type(e).__name__}: {e}",
                                self.yield_loc()) from e
            if not isinstance(y, Task):
                loc = self.yield_loc()
                hint = "yield a task (mk_task, lift_t(...).till(e), pure(v), another @task call)"
                if isinstance(y, Controller):
                    hint = ("a controller is not a task: yield lift_t(c).till(event) or "
                            "mk_task(c, e)")
                elif isinstance(y, (Behavior, Event)):
                    hint = ("a behavior or event is not a task: to read a value yield "
                            "snapshot_now(b); to wait for an event yield wait(e)")
                raise SpecTypeError(
                    f"task {self.fn_name} yielded {type(y).__name__} {y!r:.60}, not a task",
                    loc, hint)
            self.run_child(y)
            if self.pending is None:
                return  # the child is running; resume when it ends
            raised, value = self.pending
            self.pending = None
            self.child = None

    def child_done(self, child: Inst, value: Any) -> None:
        if child is not self.child and not self.sync:
            return
        if self.sync:
            self.pending = (False, value)
            return
        self.child = None
        if self.gen is None:
            self.finish(value)
        else:
            self.advance(False, value)

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        if self.sync:
            self.pending = (True, exc)
            return
        self.child = None
        if self.gen is None:
            self.raise_(exc)
        else:
            self.advance(True, exc)

    def check(self) -> None:
        if self.child is not None:
            self.child.check()

    def children(self) -> Iterator[Inst]:
        if self.child is not None and not self.child.done:
            yield self.child

    def abort(self) -> None:
        if not self.done and self.gen is not None:
            # a generator aborting itself is already unwinding: close() refuses, harmlessly
            with contextlib.suppress(ValueError):
                self.gen.close()
        super().abort()

    def path_label(self) -> str:
        if not self.node.data[4]:
            return ""  # a plain task function: its task (the child) names itself
        loc = self.yield_loc()
        return f"{self.fn_name}:{loc.line}"


class ThenInst(Inst):
    """``t.then(k)``: bind."""

    __slots__ = ("child", "second", "sync", "pending")

    def start(self) -> None:
        self.second = False
        self.pending: tuple[bool, Any] | None = None
        self.sync = True
        self.child: Inst | None = self.spawn_child(self.node.args[0])
        self.sync = False
        self.settle()

    def settle(self) -> None:
        while self.pending is not None and not self.done:
            raised, v = self.pending
            self.pending = None
            if raised:
                self.raise_(v)
            elif self.second:
                self.finish(v)
            else:
                self.second = True
                try:
                    nxt = self.node.data(v)
                except TaskException as e:
                    self.raise_(e)
                    return
                except FrobError:
                    raise
                except Exception as e:
                    raise SpecError(f"the function given to then() raised {type(e).__name__}: {e}",
                                    self.node.loc) from e
                self.sync = True
                self.child = self.spawn_child(as_task(nxt, self.node.loc,
                                                      "a task from then()'s function"))
                self.sync = False

    def child_done(self, child: Inst, value: Any) -> None:
        self.pending = (False, value)
        if not self.sync:
            self.settle()

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.pending = (True, exc)
        if not self.sync:
            self.settle()

    def check(self) -> None:
        if self.child is not None:
            self.child.check()

    def children(self) -> Iterator[Inst]:
        if self.child is not None and not self.child.done:
            yield self.child


class _Loop(Inst):
    """``repeat`` and ``forever``: restart the body each time it ends."""

    __slots__ = ("child", "count", "results", "sync", "pending")

    def start(self) -> None:
        self.count = 0
        self.results: list[Any] = []
        self.sync = False
        self.pending = False
        self.child: Inst | None = None
        self.loop()

    def limit(self) -> int | None:
        return None

    def loop(self) -> None:
        while not self.done:
            n = self.limit()
            if n is not None and self.count >= n:
                self.finish(self.results)
                return
            self.pending = False
            self.sync = True
            self.child = self.spawn_child(self.node.args[0])
            self.sync = False
            if not self.pending:
                return

    def child_done(self, child: Inst, value: Any) -> None:
        self.count += 1
        if self.limit() is not None:
            self.results.append(value)
        self.child = None
        if self.sync:
            self.pending = True
        else:
            self.loop()

    def check(self) -> None:
        if self.child is not None:
            self.child.check()

    def children(self) -> Iterator[Inst]:
        if self.child is not None and not self.child.done:
            yield self.child

    def path_label(self) -> str:
        return f"{self.node.op}#{self.count + 1}"


class RepeatInst(_Loop):
    __slots__ = ()

    def limit(self) -> int | None:
        return int(self.node.data)


class ForeverInst(_Loop):
    __slots__ = ()


# -- wrappers ---------------------------------------------------------------------------------

class _Wrap(Inst):
    """One child; subclasses decide how its end is reported."""

    __slots__ = ("child",)

    def start(self) -> None:
        self.child: Inst | None = None
        self.before_child()
        if not self.done:
            ch = self.spawn_child(self.node.args[0])
            if self.child is None:  # a catch handler may already have taken its place
                self.child = ch

    def before_child(self) -> None:
        """Set up what the wrapper needs before its child starts (nothing by default)."""

    def check(self) -> None:
        if self.child is not None and not self.child.done:
            self.child.check()

    def children(self) -> Iterator[Inst]:
        if self.child is not None and not self.child.done:
            yield self.child

    def child_done(self, child: Inst, value: Any) -> None:
        self.finish(self.result(value))

    def result(self, value: Any) -> Any:
        return value

    def path_label(self) -> str:
        return ""


class MapInst(_Wrap):
    __slots__ = ()

    def result(self, value: Any) -> Any:
        try:
            return self.node.data(value)
        except FrobError:
            raise
        except Exception as e:
            raise SpecError(f"the function given to map() raised {type(e).__name__}: {e}",
                            self.node.loc) from e


class BmapInst(_Wrap):
    __slots__ = ()

    def before_child(self) -> None:
        f, outer = self.node.data, self.xform
        self.xform = f if outer is None else (lambda c: outer(f(c)))


class TillInst(_Wrap):
    """``t.till(e)``: the added event wins over anything inside at the same tick."""

    __slots__ = ("until",)

    def before_child(self) -> None:
        self.until = Instantiation(self.ev.ctx).event(self.node.args[1])
        self.until.get()

    def check(self) -> None:
        if self.started != self.ev.ctx.tick:
            v = self.until.get()
            if v is not _NO:
                if self.child is not None:
                    self.child.abort()
                self.finish(v)
                return
        super().check()


class TillBInst(TillInst):
    """``t.till_b(f)``: ``f`` sees the task's own output behavior."""

    __slots__ = ()

    def before_child(self) -> None:
        self.port = Port(self.ev.ctx)
        try:
            e = self.node.data(_observe(self.port))
        except FrobError:
            raise
        except Exception as ex:
            raise SpecError(f"the function given to till_b raised {type(ex).__name__}: {ex}",
                            self.node.loc) from ex
        if not isinstance(e, Event):
            raise SpecTypeError("the function given to till_b must return an event", self.node.loc)
        self.until = Instantiation(self.ev.ctx).event(e)
        self.until.get()

    def collect(self, out: list[Write]) -> None:
        sub: list[Write] = []
        super().collect(sub)
        assert self.port is not None
        self.port.record(self.ev.ctx.tick, sub)
        out.extend(sub)


class TimeLimitInst(TillInst):
    """``time_limit``: ``TIMED_OUT`` (or ``None``) when the limit comes first."""

    __slots__ = ()

    def before_child(self) -> None:
        self.until = Instantiation(self.ev.ctx).event(after(self.node.data[0]))
        self.until.get()

    def check(self) -> None:
        if self.started != self.ev.ctx.tick and self.until.get() is not _NO:
            if self.child is not None:
                self.child.abort()
            self.finish(None if self.node.data[1] else TIMED_OUT)
            return
        _Wrap.check(self)

    def result(self, value: Any) -> Any:
        return None if self.node.data[1] else value


class SnapshotInst(_Wrap):
    __slots__ = ("b",)

    def before_child(self) -> None:
        self.b = Instantiation(self.ev.ctx).behavior(self.node.args[1])
        self.b.get()

    def check(self) -> None:
        self.b.get()
        super().check()

    def result(self, value: Any) -> Any:
        return (value, self.b.get())


class CatchInst(_Wrap):
    __slots__ = ("handling",)

    def before_child(self) -> None:
        self.handling = False

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        types, handler = self.node.data
        if self.handling or not isinstance(exc, types):
            self.raise_(exc)
            return
        self.handling = True
        try:
            t = handler(exc)
        except FrobError:
            raise
        except Exception as e:
            raise SpecError(f"the handler given to catch() raised {type(e).__name__}: {e}",
                            self.node.loc) from e
        self.child = self.spawn_child(as_task(t, self.node.loc, "a task from catch()'s handler"))


# -- parallel ---------------------------------------------------------------------------------

class RaceInst(Inst):
    """``|.|``: the first to end ends both; the left is looked at first."""

    __slots__ = ("kids",)

    def start(self) -> None:
        self.kids: list[Inst] = []
        sid = self.ev.serial()
        for i, t in enumerate(self.node.args):
            if self.done:
                break
            self.kids.append(self.spawn_child(t, (*self.branch, (sid, i))))

    def check(self) -> None:
        for ch in list(self.kids):
            if self.done:
                return
            if not ch.done:
                ch.check()

    def children(self) -> Iterator[Inst]:
        return (ch for ch in self.kids if not ch.done)

    def child_done(self, child: Inst, value: Any) -> None:
        for ch in self.kids:
            if ch is not child:
                ch.abort()
        self.finish(value)

    def path_label(self) -> str:
        return "race"


class BothInst(Inst):
    """All run until all end (``both``, ``parallel``); the result is the tuple of results."""

    __slots__ = ("kids", "results", "count")

    def start(self) -> None:
        self.kids: list[Inst] = []
        self.results: dict[int, Any] = {}
        self.start_kids(list(self.node.args))

    def start_kids(self, tasks: list[Any]) -> None:
        self.count = len(tasks)
        sid = self.ev.serial()
        for i, t in enumerate(tasks):
            if self.done:
                return
            self.kids.append(self.spawn_child(t, (*self.branch, (sid, i))))
        self.maybe_finish()

    def maybe_finish(self) -> None:
        if len(self.results) == self.count and not self.done:
            self.finish(tuple(self.results[i] for i in range(self.count)))

    def check(self) -> None:
        for ch in list(self.kids):
            if self.done:
                return
            if not ch.done:
                ch.check()

    def children(self) -> Iterator[Inst]:
        return (ch for ch in self.kids if not ch.done)

    def child_done(self, child: Inst, value: Any) -> None:
        self.results[len(self.kids) if child not in self.kids else self.kids.index(child)] = value
        if len(self.kids) == self.count:  # one that ends as it starts waits for the rest
            self.maybe_finish()

    def path_label(self) -> str:
        return "both"


class ParObsInst(BothInst):
    """``|||``: each side gets the other's output behavior (one tick delayed)."""

    __slots__ = ("ports",)

    def start(self) -> None:
        self.kids = []
        self.results = {}
        self.ports = (Port(self.ev.ctx), Port(self.ev.ctx))
        f, g = self.node.data
        tasks = []
        for h, observed in ((f, self.ports[1]), (g, self.ports[0])):
            try:
                tasks.append(h(_observe(observed)))
            except FrobError:
                raise
            except Exception as e:
                raise SpecError(f"a function given to par_obs raised {type(e).__name__}: {e}",
                                self.node.loc) from e
        self.start_kids(tasks)

    def collect(self, out: list[Write]) -> None:
        tick = self.ev.ctx.tick
        for i, ch in enumerate(self.kids):
            sub: list[Write] = []
            if not ch.done:
                ch.collect(sub)
            self.ports[i].record(tick, sub)
            out.extend(sub)

    def path_label(self) -> str:
        return "par_obs"


# -- named tasks, spawning, scopes, maintain --------------------------------------------------

class NamedInst(Inst):
    """A task that can be interrupted and resumed by name."""

    __slots__ = ("name", "body", "handler", "frozen", "mode", "starting", "abandon")

    def start(self) -> None:
        self.name, restart = self.node.data
        self.mode = "restart" if restart else "continue"
        self.label = self.name
        if self.name in self.ev.named:
            raise SpecError(f"a task named {self.name!r} is already running", self.node.loc,
                            "give concurrent named tasks distinct names")
        self.ev.named[self.name] = self
        self.handler: Inst | None = None
        self.frozen = False
        self.set_status("running")
        self.body: Inst | None = None
        # the body may interrupt its own task while it starts, before spawn_child gives it
        # back: that interrupt stops it as any other does (it was left running beside the
        # handler, never checked: soak seed 15419)
        self.starting, self.abandon = True, False
        body = self.spawn_child(self.node.args[0])
        self.starting = False
        if self.abandon:
            self.abandon = False
            if not body.done:
                body.abort()
        elif self.body is None and not self.done:
            self.body = body

    def set_status(self, s: str) -> None:
        self.ev.ctx.statuses[self.name] = s

    def interrupt(self) -> None:
        if self.done or self.ev.ctx.statuses.get(self.name) != "running":
            return
        if self.body is not None or self.starting:
            if self.mode == "restart":
                if self.body is not None:
                    self.body.abort()
                self.body = None
                self.abandon = self.starting  # the body starting now: abandoned once it has
            else:
                self.frozen = True
        self.ev.changed()
        self.set_status("interrupted")
        self.run_handler(self.node.args[1], "suspended")

    def resume(self) -> None:
        if self.done or self.ev.ctx.statuses.get(self.name) != "suspended":
            return
        self.set_status("resuming")
        self.run_handler(self.node.args[2], "running")

    def run_handler(self, t: Task | None, after: str) -> None:
        if t is None:
            self.handler_done(after)
            return
        self.handler = _HandlerParent(self, after).start(t)

    def handler_done(self, after: str) -> None:
        self.handler = None
        self.ev.changed()
        self.set_status(after)
        if after == "running":
            if self.body is None and not (self.starting and self.mode == "continue"):
                self.body = self.spawn_child(self.node.args[0])
            else:  # (one still starting, frozen while it does, goes on)
                self.frozen = False

    def check(self) -> None:
        if self.handler is not None:
            self.handler.check()
        elif self.body is not None and not self.frozen and not self.body.done:
            self.body.check()

    def children(self) -> Iterator[Inst]:
        if self.handler is not None and not self.handler.done:
            yield self.handler
        if self.body is not None and not self.frozen and not self.body.done:
            yield self.body

    def child_done(self, child: Inst, value: Any) -> None:
        self.finish(value)  # handlers report to their own parent: this is the body

    def finish(self, value: Any) -> None:
        if not self.done:
            self.release("done")
        super().finish(value)

    def abort(self) -> None:
        if not self.done:
            if self.handler is not None:
                self.handler.abort()
            if self.body is not None:
                self.body.abort()
            self.release("terminated")
        super().abort()

    def raise_(self, exc: TaskException) -> None:
        if not self.done:
            self.release("failed")
        super().raise_(exc)

    def release(self, s: str) -> None:
        if self.handler is not None and not self.handler.done:
            self.handler.abort()
        if self.body is not None and not self.body.done:
            self.body.abort()
        self.set_status(s)
        if self.ev.named.get(self.name) is self:
            del self.ev.named[self.name]


class _HandlerParent(Parent):
    """Receives the end of an on_interrupt / on_resume handler."""

    def __init__(self, owner: NamedInst, after: str) -> None:
        self.owner, self.after = owner, after
        self.parent = owner

    def start(self, t: Task) -> Inst | None:
        inst = self.owner.spawn_child(t, parent=self)
        return None if inst.done else inst

    def child_done(self, child: Inst, value: Any) -> None:
        if not self.owner.done:
            self.owner.handler_done(self.after)

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.owner.raise_(exc)


class ScopeInst(Inst):
    """Owns the tasks spawned inside it; they end when it ends."""

    __slots__ = ("body", "spawned", "sid")

    def start(self) -> None:
        self.spawned: dict[str, Inst] = {}
        self.body: Inst | None = None
        self.sid = self.ev.serial()  # the body and each spawned task run side by side
        self.body = self.spawn_child(self.node.args[0], (*self.branch, (self.sid, "body")))

    def add(self, name: str, t: Task, loc: SourceLoc) -> None:
        if name in self.ev.spawned:
            raise SpecError(f"a task named {name!r} is already running", loc,
                            "terminate it first, or spawn under another name")
        self.ev.ctx.statuses[name] = "running"
        holder = _SpawnParent(self, name)
        inst = self.spawn_child(t, (*self.branch, (self.sid, f"spawn:{name}")), parent=holder)
        holder.inst = inst
        if not inst.done:
            self.spawned[name] = inst
            self.ev.spawned[name] = (self, inst)

    def drop(self, name: str, inst: Inst, status: str) -> None:
        if self.spawned.get(name) is inst:
            del self.spawned[name]
        if self.ev.spawned.get(name, (None, None))[1] is inst:
            del self.ev.spawned[name]
        if not inst.done:
            inst.abort()
        self.ev.ctx.statuses[name] = status
        self.ev.changed()

    def check(self) -> None:
        if self.body is not None and not self.body.done:
            self.body.check()
        for inst in list(self.spawned.values()):
            if self.done:
                return
            if not inst.done:
                inst.check()

    def children(self) -> Iterator[Inst]:
        if self.body is not None and not self.body.done:
            yield self.body
        yield from (i for i in self.spawned.values() if not i.done)

    def end_spawned(self) -> None:
        for name, inst in list(self.spawned.items()):
            self.drop(name, inst, "terminated")

    def child_done(self, child: Inst, value: Any) -> None:
        self.end_spawned()  # spawned tasks report to their own parent: this is the body
        self.finish(value)

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.end_spawned()
        self.raise_(exc)

    def abort(self) -> None:
        if not self.done:
            self.end_spawned()
        super().abort()

    def path_label(self) -> str:
        return ""


class _SpawnParent(Parent):
    def __init__(self, scope: ScopeInst, name: str) -> None:
        self.scope, self.name = scope, name
        self.parent = scope
        self.inst: Inst | None = None

    def child_done(self, child: Inst, value: Any) -> None:
        self.scope.ev.ctx.statuses[self.name] = "done"
        if self.inst is not None:
            self.scope.drop(self.name, child, "done")

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.scope.ev.ctx.statuses[self.name] = "failed"
        self.scope.spawned.pop(self.name, None)
        self.scope.ev.spawned.pop(self.name, None)
        self.scope.child_raised(child, exc)


class SpawnInst(_Instant):
    __slots__ = ()

    def value(self) -> Any:
        p: Parent | None = self.parent
        while p is not None and not isinstance(p, ScopeInst):
            p = getattr(p, "parent", None)
        scope = p if isinstance(p, ScopeInst) else self.ev.top
        scope.add(self.node.data, self.node.args[0], self.node.loc)
        return None


class MaintainInst(Inst):
    """PRS's ``maintain``: freeze the body while ``restore`` re-establishes ``cond``."""

    __slots__ = ("cond", "body", "restoring")

    def start(self) -> None:
        self.cond = Instantiation(self.ev.ctx).behavior(self.node.args[0])
        self.restoring: Inst | None = None
        self.body: Inst | None = None
        self.body = self.spawn_child(self.node.args[2])

    def check(self) -> None:
        ok = bool(self.cond.get())
        if self.restoring is not None:
            self.restoring.check()
            return
        if not ok and self.started != self.ev.ctx.tick:
            self.ev.changed()
            self.restoring = _RestoreParent(self).start(self.node.args[1])
            return
        if self.body is not None and not self.body.done:
            self.body.check()

    def restored(self) -> None:
        self.restoring = None
        self.ev.changed()

    def children(self) -> Iterator[Inst]:
        if self.restoring is not None and not self.restoring.done:
            yield self.restoring
        elif self.body is not None and not self.body.done:
            yield self.body

    def child_done(self, child: Inst, value: Any) -> None:
        self.finish(value)  # the restore task reports to its own parent

    def abort(self) -> None:
        if not self.done and self.restoring is not None:
            self.restoring.abort()
        super().abort()

    def path_label(self) -> str:
        return "maintain"


class _RestoreParent(Parent):
    def __init__(self, owner: MaintainInst) -> None:
        self.owner = owner
        self.parent = owner

    def start(self, t: Task) -> Inst | None:
        inst = self.owner.spawn_child(t, parent=self)
        return None if inst.done else inst

    def child_done(self, child: Inst, value: Any) -> None:
        self.owner.restored()

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.owner.raise_(exc)


class ReceiveInst(Inst):
    """``receive``: take the oldest waiting message on the topic (at once if one waits)."""

    __slots__ = ()

    def start(self) -> None:
        self.try_take()

    def try_take(self) -> None:
        found, payload = self.ev.take_message(self.node.data)
        if found:
            self.finish(payload)

    def check(self) -> None:
        self.try_take()


class Root(Parent):
    """The parent of the whole run."""

    def __init__(self, ev: Evaluator) -> None:
        self.ev = ev

    def child_done(self, child: Inst, value: Any) -> None:
        self.ev.end("done", value)

    def child_raised(self, child: Inst, exc: TaskException) -> None:
        self.ev.end("failed", exc)


TASK_OPS: dict[str, type[Inst]] = {
    "prim": PrimInst,
    "return": ReturnInst,
    "snapshot_now": SnapshotNowInst,
    "get_state": GetStateInst,
    "set_state": SetStateInst,
    "db_set": DbSetInst,
    "send": SendInst,
    "receive": ReceiveInst,
    "command": CommandInst,
    "interrupt": InterruptInst,
    "resume": ResumeInst,
    "terminate": TerminateInst,
    "fail": FailInst,
    "do": DoInst,
    "then": ThenInst,
    "repeat": RepeatInst,
    "forever": ForeverInst,
    "map": MapInst,
    "bmap": BmapInst,
    "till": TillInst,
    "till_b": TillBInst,
    "time_limit": TimeLimitInst,
    "snapshot": SnapshotInst,
    "catch": CatchInst,
    "race": RaceInst,
    "both": BothInst,
    "par_obs": ParObsInst,
    "named": NamedInst,
    "scope": ScopeInst,
    "spawn": SpawnInst,
    "maintain": MaintainInst,
}
