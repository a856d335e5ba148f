"""The SMT encoding of the timed IR: start and end ticks as integer variables.

Ticks are exact: the evaluator is synchronous, so every start and end is a
whole tick and the encoding agrees with it at every boundary (a conflict iff
one phase's longest dwell exceeds another's shortest is decided exactly at, just
under and just over the bound). For each alternative:

* a phase started at ``s`` ends at ``e`` with ``s + lo <= e <= s + hi``;
* a sequence chains ends to starts; parallel children share their start;
* in a race the winner's end is the race's end; a child left of the winner
  ends strictly later, one right of it no earlier (the left wins a tie);
* a phase inside a race's losing side is *cut*: it is active on the ticks
  ``[s, min(e, cuts))``;
* assumptions on environment events bound the phases that wait for them.

Two phases overlap iff both are active on some common tick.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import z3

from checker.ir import (
    ANY_TOPIC,
    Alt,
    Both,
    Instant,
    Iter,
    Loop,
    Maintain,
    Named,
    Phase,
    Race,
    Scope,
    Seq,
    Signal,
    Spawn,
    Terminate,
    nodes,
)
from checker.ir import ends as _ends_ir
from checker.terms import conjunction
from frob_spec.properties import Assumption, AtMost, MinSeparation, NotBefore, OccursWithin
from frob_spec.ticks import first_tick_at_or_after, last_tick_at_or_before

__all__ = ["Active", "Clash", "Encoding", "NameUse", "encode", "executed", "overlap", "parallel",
           "NEVER"]


Branch = tuple[tuple[int, int | str], ...]  # (parallel node, child) from the root


@dataclass
class Active:
    """One phase (or instant) occurrence in an alternative, with its variables."""

    item: Phase | Instant
    start: z3.ArithRef
    end: z3.ArithRef | None  # natural end; None: never ends by itself
    stop: z3.ArithRef | None  # the tick it stops claiming its resources (None: never)
    branch: Branch  # (parallel node, child) from the root
    frozen: bool = False  # inside a maintain's body: a freeze may hold it past its window


@dataclass
class Encoding:
    alt: Alt
    index: int
    constraints: list[z3.BoolRef] = field(default_factory=list)
    actives: list[Active] = field(default_factory=list)
    end: z3.ArithRef | None = None
    occurrences: list[tuple[str, z3.ArithRef]] = field(default_factory=list)
    winners: list[Any] = field(default_factory=list)  # what ends each race walked
    names: list[NameUse] = field(default_factory=list)  # in the order they are walked
    clashes: list[Clash] = field(default_factory=list)

    def sends(self, topic: str) -> list[Active]:
        return [a for a in self.actives if isinstance(a.item, Instant) and a.item.topic == topic]

    def receives(self, topic: str) -> list[Active]:
        return [a for a in self.actives
                if isinstance(a.item, Phase) and a.item.topic == topic and a.item.ends]

    def formula(self) -> z3.BoolRef:
        return conjunction(self.constraints) if self.constraints else z3.BoolVal(True)


NEVER = z3.IntVal(10**9)  # a tick no run of interest reaches: "not cut"


@dataclass(frozen=True, eq=False)
class NameUse:
    """A task that holds a name while it runs: a named task, or a spawned one (the
    evaluator keeps one table of each). A second task of that name started while the first
    holds it stops the run with an error."""

    kind: str  # "named" or "spawned"
    name: str
    loc: Any
    start: z3.ArithRef
    until: z3.ArithRef  # the tick it gives the name up by (NEVER: never)
    held: z3.BoolRef  # that it starts at all (not cut off first, in a copy that runs)
    branch: Branch
    # that it does not end by itself on its start tick (a spawned task that does is never
    # entered in the table; one cut on that tick still is: soak seed 655)
    lasting: z3.BoolRef | None = None
    copy: bool = False  # in an optional copy (a handler, the body again): its time is loose


@dataclass(frozen=True)
class Clash:
    """``second`` may start while ``first`` holds their name: the run stops with an error
    there, so no property of the spec is proven while ``formula`` can hold. ``lines``: the
    lines of all the tasks of that name, when too many pairs of them were taken as one
    case (any two of them at once)."""

    first: NameUse
    second: NameUse
    formula: z3.BoolRef
    lines: tuple[int, ...] = ()

    def describe(self) -> str:
        what = "named task" if self.first.kind == "named" else "spawned task"
        if self.lines:
            return (f"two {what}s {self.first.name!r} (of lines "
                    f"{', '.join(map(str, self.lines))}) may run at once: the evaluator stops "
                    "such a run with an error")
        return (f"a second {what} {self.first.name!r} (line {self.second.loc.line}) may start "
                f"while the one of line {self.first.loc.line} runs: the evaluator stops such "
                "a run with an error")

# A cut: the tick something is cut off at, and how a command on that very tick fares: True,
# it comes first (left of a race's winner: it has been issued); False, it does not happen;
# EITHER, the order within the tick decides (a terminate from another branch); a tick, the
# first one commands no longer happen on when it is not the cut's own.
EITHER = "either"
Cut = tuple[z3.ArithRef, bool | str | z3.ArithRef]


@dataclass
class _ScopeCtx:
    # (spawn, its tick, whether it happens, the copy it is in may not run: its guard)
    spawns: list[tuple[Spawn, z3.ArithRef, z3.BoolRef, z3.BoolRef | None]] = field(
        default_factory=list)


class _Encoder:
    def __init__(self, alt: Alt, index: int, assumptions: dict[str, list[Assumption]],
                 dt: float) -> None:
        self.enc = Encoding(alt, index)
        self.assumptions = assumptions
        self.dt = dt
        self.n = 0
        self.par = 0
        self.occ: dict[str, list[z3.ArithRef]] = {}
        self.scopes: list[_ScopeCtx] = []
        self.interrupted: set[str] = set()  # named tasks something may interrupt
        self.terminates: dict[str, list[tuple[z3.ArithRef, z3.BoolRef]]] = {}
        # named tasks a terminate may end: (node, start, end or None, the kill tick variable)
        # (and the guard of the optional copy it is in: its ties hold only if that runs)
        self.killable: list[tuple[Named, z3.ArithRef, z3.ArithRef | None, z3.ArithRef,
                                  z3.BoolRef | None]] = []
        self.frozen = 0  # inside a maintain's body: a freeze stops its clocks for any time
        self.guards: list[z3.BoolRef] = []  # the optional copies being walked: they run
        # spawned tasks a terminate may stop: (name, spawn tick, stop tick, guard)
        self.stoppable: list[tuple[str, z3.ArithRef, z3.ArithRef, z3.BoolRef | None]] = []
        # inside a continuation (a body going on after a freeze): any part of it may have
        # run before the freeze, so each step may be left out and each phase cut short
        self.partial = 0
        self.open_named: list[NameUse] = []  # the named tasks being walked, outermost first
        self.nested: list[tuple[NameUse, NameUse]] = []  # one inside another of its name
        # inside the body of a named task that an interrupt freezes (it goes on after a
        # resume): a task in it keeps its name while frozen, past the interrupt's cut
        self.holding = 0

    def var(self, what: str) -> z3.ArithRef:
        self.n += 1
        safe = "".join(ch if ch.isalnum() else "_" for ch in what)[:24]
        return z3.Int(f"a{self.enc.index}_{self.n}_{safe}")

    def add(self, c: Any) -> None:
        self.enc.constraints.append(c)

    def occurrence(self, event: str) -> list[z3.ArithRef]:
        """A variable per ``occurs_within`` assumption on ``event``: the tick it occurs at."""
        if event not in self.occ:
            vs = []
            for a in self.assumptions.get(event, []):
                if isinstance(a, OccursWithin):
                    o = self.var(f"occ_{event}")
                    self.add(o >= first_tick_at_or_after(a.lo, self.dt))
                    self.add(o <= last_tick_at_or_before(a.hi, self.dt))
                    vs.append(o)
            self.occ[event] = vs
            self.enc.occurrences.extend((event, v) for v in vs)
        return self.occ[event]

    def environment(self, event: str) -> None:
        """What the assumptions say of the assumed occurrences of ``event`` among
        themselves, so that a set of assumptions no environment satisfies leaves no run
        (and is found vacuous) rather than proving anything."""
        occ = self.occ.get(event, [])
        for a in self.assumptions.get(event, []):
            if isinstance(a, NotBefore):
                for o in occ:
                    self.add(o >= first_tick_at_or_after(a.seconds, self.dt))
            elif isinstance(a, MinSeparation):
                gap = first_tick_at_or_after(a.seconds, self.dt)
                for i, o in enumerate(occ):
                    for p in occ[i + 1:]:
                        self.add(z3.Or(o == p, o - p >= gap, p - o >= gap))
            elif isinstance(a, AtMost):
                # the number of distinct ticks among them
                firsts = [z3.And(*[o != p for p in occ[:i]]) if i else z3.BoolVal(True)
                          for i, o in enumerate(occ)]
                if firsts:
                    self.add(z3.Sum([z3.If(f, 1, 0) for f in firsts]) <= a.times)
            elif not isinstance(a, OccursWithin):
                raise TypeError(f"an assumption the encoding does not know: {a!r}")

    def minimum(self, xs: list[z3.ArithRef], what: str) -> z3.ArithRef:
        if len(xs) == 1:
            return xs[0]
        m = self.var(what)
        for x in xs:
            self.add(m <= x)
        self.add(z3.Or(*[m == x for x in xs]))
        return m

    def walk(self, n: Any, s: z3.ArithRef, cuts: list[Cut],
             branch: Branch) -> z3.ArithRef | None:
        """``cuts``: the ends of the races around ``n`` that ``n`` loses, each with
        whether ``n`` lies left of the winner."""
        if isinstance(n, Phase):
            return self.phase(n, s, [c for c, _ in cuts], branch)
        if isinstance(n, Instant):
            # the evaluator looks at a race's branches left to right, so a command issued
            # left of the winner on the tick the race ends has already been issued
            bounds = [s + 1] + [self.cut_for_commands(c, left) for c, left in cuts]
            stop = self.minimum(bounds, "stop")
            done = self.done_before()
            self.enc.actives.append(Active(n, s, s, stop if done is None else
                                           z3.If(done, s, stop), branch))
            return s
        if isinstance(n, Scope):
            return self.scope(n, s, cuts, branch)
        if isinstance(n, Signal):
            return s
        if isinstance(n, Named):
            return self.named(n, s, cuts, branch)
        if isinstance(n, Maintain):
            return self.maintain(n, s, cuts, branch)
        if isinstance(n, Iter):
            k = self.var("round")
            self.add(k >= s)
            e_it = self.walk(n.body, k, cuts, branch)
            after = self.var("after_rounds")
            if e_it is not None:
                self.add(after >= e_it)
            return after
        if isinstance(n, Loop):
            # some iteration, begun at any tick from the loop's start on: each real
            # iteration is one such assignment, and iterations never overlap each other
            k = self.var("iteration")
            self.add(k >= s)
            e_it = self.walk(n.body, k, cuts, branch)
            return e_it if n.final else None
        if isinstance(n, Spawn):
            if not self.scopes:
                raise TypeError("a spawn outside any scope")
            self.scopes[-1].spawns.append((n, s, self.step_at(s, cuts), self.guard()))
            return s
        if isinstance(n, Terminate):
            self.terminates.setdefault(n.name, []).append((s, self.step_at(s, cuts)))
            # (executed_at is under the guards: a terminate in a copy that does not run
            # never happens)
            return s
        if isinstance(n, Seq):
            t: z3.ArithRef | None = s
            for item in n.items:
                assert t is not None
                t = self.walk(item, t, cuts, branch)
                if t is None:
                    return None
            return None if n.cut else t
        if isinstance(n, Race):
            self.par += 1
            pid = self.par
            if n.winner < 0:  # nobody ends: every child runs on, under the outer cuts
                for i, c in enumerate(n.children):
                    self.walk(c, s, cuts, (*branch, (pid, i)))
                return None
            end = self.var("race_end")
            ends: list[z3.ArithRef | None] = []
            # a winner a terminate ends: the loser's terminate that ends it happens on that
            # tick, whatever its side (soak seed 311059: race(named n1, both(x, terminate
            # n1)) ended on tick 0, which no way allowed)
            killed = any(isinstance(x, Named) and x.killed for x in nodes(n.children[n.winner]))
            for i, c in enumerate(n.children):
                # a race of both() ended by a raise (not ordered): a loser's step on that tick
                # may come before the raise, whatever its side (it may even cause it: a
                # terminate that ends the task which then raises, soak seed 19523)
                left: bool | str = (i < n.winner or (EITHER if killed else False)) \
                    if n.ordered else EITHER
                inner = cuts if i == n.winner else [*cuts, (end, left)]
                ends.append(self.walk(c, s, inner, (*branch, (pid, i))))
            we = ends[n.winner]
            assert we is not None, "a race's winner must be able to end"
            self.add(end == we)
            self.enc.winners.append(n.children[n.winner])
            for i, e in enumerate(ends):
                if i != n.winner and e is not None and n.ordered:
                    self.add(e > end if i < n.winner else e >= end)
            return end
        if isinstance(n, Both):
            self.par += 1
            pid = self.par
            ends2 = [self.walk(c, s, cuts, (*branch, (pid, i))) for i, c in enumerate(n.children)]
            if any(e is None for e in ends2):
                return None
            e2 = self.var("both_end")
            for e in ends2:
                assert e is not None
                self.add(e2 >= e)
            self.add(z3.Or(*[e2 == e for e in ends2 if e is not None]))
            return e2
        raise TypeError(f"not an IR node: {n!r}")

    def cut_for_commands(self, c: z3.ArithRef, left: bool | str | z3.ArithRef) -> z3.ArithRef:
        """The first tick a command under the cut ``(c, left)`` no longer happens on."""
        if isinstance(left, z3.ArithRef):  # the cut's own tick for commands
            return left
        if left == EITHER:
            t = self.var("tie")
            self.add(z3.Or(t == c, z3.And(c < NEVER, t == c + 1)))
            return t
        return c + 1 if left else c

    def optional(self, n: Any, s: z3.ArithRef, cuts: list[Cut],
                 branch: Branch, what: str) -> None:
        """``n`` walked as a copy that may or may not run: one way of a handler or restoring
        task among several, only some of which can happen. Its constraints hold only if it
        runs; if it does not, none of its occurrences is active or executed."""
        self.guarded(z3.Bool(f"{self.var(what)}"), lambda: self.walk(n, s, cuts, branch))

    def guarded(self, runs: z3.BoolRef, walk: Callable[[], Any]) -> Any:
        """``walk()`` with its constraints holding only if ``runs``; if not, none of its
        occurrences is active or executed. A task it spawns is walked later, by its scope,
        under the same guard (see :meth:`scope`)."""
        before_c, before_a = len(self.enc.constraints), len(self.enc.actives)
        self.guards.append(runs)
        try:
            end = walk()
        finally:
            self.guards.pop()
        added = self.enc.constraints[before_c:]
        del self.enc.constraints[before_c:]
        if added:
            self.add(z3.Implies(runs, z3.And(*added)))
        for a in self.enc.actives[before_a:]:
            a.stop = z3.If(runs, NEVER if a.stop is None else a.stop, a.start)
        return end

    def done_before(self) -> z3.BoolRef | None:
        """In a continuation: a fresh choice of whether this step already ran before the
        freeze (None elsewhere: it runs here)."""
        return z3.Bool(str(self.var("done_before"))) if self.partial else None

    def step_at(self, s: z3.ArithRef, cuts: list[Cut]) -> z3.BoolRef:
        """Whether a spawn or terminate at ``s`` happens here: executed, and not done
        before a freeze."""
        done = self.done_before()
        ok = self.executed_at(s, cuts)
        return ok if done is None else z3.And(z3.Not(done), ok)

    def guard(self) -> z3.BoolRef | None:
        """That every optional copy being walked runs (None outside any)."""
        return z3.And(*self.guards) if self.guards else None

    def executed_at(self, s: z3.ArithRef, cuts: list[Cut]) -> z3.BoolRef:
        """Whether something that takes no time, at ``s``, happens at all under ``cuts``
        (and in the optional copies it is in, if they run)."""
        conds = [*self.guards, *(s < self.cut_for_commands(c, left) for c, left in cuts)]
        return z3.And(*conds) if conds else z3.BoolVal(True)

    def scope(self, n: Scope, s: z3.ArithRef, cuts: list[Cut],
              branch: Branch) -> z3.ArithRef | None:
        """The body, then each task spawned in it, in parallel from its spawn tick until it
        ends, is terminated, or the body ends (the spawn's own surroundings do not cut it:
        a spawned task belongs to its scope). With ``raised_by``, that spawned task
        raises first, which ends the body and the scope at that tick."""
        self.par += 1
        pid = self.par
        ctx = _ScopeCtx()
        raised = self.var("raise") if n.raised_by is not None else None
        self.scopes.append(ctx)
        # a task spawned in the body may raise on its spawn tick: the body's steps on the
        # raise tick may or may not come first
        body_cuts = cuts if raised is None else [*cuts, (raised, EITHER)]
        end = self.walk(n.body, s, body_cuts, (*branch, (pid, "body")))
        # a task spawned inside a spawned task belongs to this scope too: the list grows while
        # it is walked, so the scope stays open until every spawn in it is walked
        walked = 0
        while walked < len(ctx.spawns):
            sp, at, happened, guard = ctx.spawns[walked]
            walked += 1
            inner = list(cuts)
            by_body: list[z3.ArithRef] = []
            if end is not None:
                by_body.append(end)
            if sp is n.raised_by:
                # it raises while the body still runs (the body is looked at first)
                if end is not None:
                    self.add(end > raised)
            elif end is not None:
                # the spawn starts its task at once: the commands of one spawned on the tick
                # the body ends are still issued that tick (its phases do not run on it)
                inner.append((end, z3.If(end > at, end, at + 1)))
            if raised is not None and sp is not n.raised_by:
                # cut off by the raise; but a spawned task that spawns the raising one (soak
                # seed 104515) ran its step that spawned it on that tick
                spawns_it = any(x is n.raised_by for x in nodes(sp.node))
                inner.append((raised, EITHER if spawns_it else False))
            # the first terminate that happens once it runs, or never (one on its spawn tick
            # may come before the spawn, and then does nothing)
            # (tied to the terminates once the whole run is walked: one may come later in
            # the walk, even inside this task itself; see stops)
            stopped = self.var(f"term_{sp.name}")
            self.stoppable.append((sp.name, at, stopped, guard))
            inner.append((stopped, EITHER))
            not_spawned = self.var(f"nospawn_{sp.name}")  # a spawn cut off never starts it
            self.add(not_spawned == z3.If(happened, NEVER, at))
            inner.append((not_spawned, False))
            sb: Branch = (*branch, (pid, f"spawn:{sp.name}"))
            e_sp = self.walk(sp.node, at, inner, sb) if guard is None else \
                self.guarded(guard, functools.partial(self.walk, sp.node, at, inner, sb))
            # it holds its name from its spawn until it ends or is cut (not_spawned: then
            # it never held it, which happened says)
            until = _least([NEVER if e_sp is None else e_sp,
                            *[c for c, _ in inner if c is not not_spawned]])
            self.enc.names.append(NameUse("spawned", sp.name, sp.loc, at, until, happened, sb,
                                          None if e_sp is None else e_sp > at,
                                          copy=guard is not None))
            if sp.raises is None or e_sp is None:
                continue
            if sp is n.raised_by:
                self.add(z3.And(happened, e_sp == raised, e_sp < stopped))
            else:  # this way of it raises: here something must end it first
                cut = [c for c, _ in inner if c is not not_spawned] + by_body
                self.add(z3.Or(z3.Not(happened), *[e_sp >= c for c in cut]))
        self.scopes.pop()
        if raised is not None:
            if not any(sp is n.raised_by for sp, *_ in ctx.spawns):
                self.add(z3.BoolVal(False))
            return raised
        return end

    def named(self, n: Named, s: z3.ArithRef, cuts: list[Cut],
              branch: Branch) -> z3.ArithRef | None:
        """:meth:`named_body`, noting the name it holds from its start to its end (or a cut:
        one on its start tick may come first, and it is taken to start)."""
        held = z3.And(*self.guards, *[s <= c for c, _ in cuts]) if self.guards or cuts \
            else z3.BoolVal(True)
        at = len(self.enc.names)
        outer = [u for u in self.open_named if u.name == n.name]
        use = NameUse("named", n.name, n.loc, s, NEVER, held, branch)  # until: below
        self.open_named.append(use)
        try:
            e = self.named_body(n, s, cuts, branch)
        finally:
            self.open_named.pop()
        # (a frozen one keeps its name for any time: see holding and frozen)
        until = NEVER if e is None or self.holding or self.frozen else \
            _least([e, *[c for c, _ in cuts]])
        use = NameUse("named", n.name, n.loc, s, until, held, branch, copy=bool(self.guards))
        self.enc.names.insert(at, use)  # before those inside it: in the order they start
        self.nested += [(o, use) for o in outer]  # it starts while that one runs
        return e

    def named_body(self, n: Named, s: z3.ArithRef, cuts: list[Cut],
                   branch: Branch) -> z3.ArithRef | None:
        """Exact when nothing interrupts it. When something may (an ``interrupt`` of this
        name anywhere in the run), over-approximated: the body runs from the start until an
        interrupt (or to its end); its handlers, and the body again, may run at any later
        time; it may be suspended from any time until a resume, or for ever; and it ends at
        some time after its start."""
        kill = self.var(f"killed_{n.name}") if n.killed is not None else None
        if n.killed:  # a terminate ends it: nothing of it runs from that tick on
            assert kill is not None
            cuts = [*cuts, (kill, EITHER)]
        if n.name not in self.interrupted:
            e = self.walk(n.body, s, cuts, branch)
            if kill is None:
                return e
            self.killable.append((n, s, e, kill, self.guard()))
            return kill if n.killed else e
        first_cut = self.var(f"interrupt_{n.name}")
        self.add(first_cut >= s)
        self.add(first_cut <= NEVER)
        self.holding += not n.restart
        self.walk(n.body, s, [*cuts, (first_cut, False)], branch)
        self.holding -= not n.restart
        for part in (*n.handlers, n.body):  # any of them again, at any time
            k = self.var(f"again_{n.name}")
            stop = self.var(f"stop_{n.name}")
            self.add(k >= s)
            self.add(stop >= k)
            self.add(stop <= NEVER)
            # without restart, a resume continues the body where the interrupt froze it
            going_on = part is n.body and not n.restart
            self.frozen += going_on
            self.partial += going_on
            self.optional(part, k, [*cuts, (stop, False)], branch, f"again_{n.name}")
            self.frozen -= going_on
            self.partial -= going_on
        k = self.var(f"suspended_{n.name}")
        self.add(k >= s)
        # a resume may end the suspension at any later tick, or none may come (NEVER)
        resumed = self.var(f"resumed_{n.name}")
        self.add(resumed > k)
        self.add(resumed <= NEVER)
        wait = Phase(n.name, n.loc, frozenset(), (), 1, None, False, None, "suspended",
                     blocked=f"may stay suspended for ever (no resume of {n.name!r} follows)",
                     confirmable=False)
        self.phase(wait, k, [c for c, _ in cuts] + [resumed], branch)
        end = self.var(f"end_{n.name}")
        self.add(end >= s)
        if kill is not None:
            self.killable.append((n, s, end, kill, self.guard()))
            if n.killed:
                self.add(end == kill)
        return end

    def stops(self) -> None:
        """Ties each spawned task to the terminates of the run (all walked by now): it
        stops at the first one executed after its spawn, or never."""
        for name, at, stopped, guard in self.stoppable:
            terms = self.terminates_of(name)
            ties = [z3.Implies(z3.And(ok, t > at), stopped <= t) for t, ok in terms]
            ties.append(z3.Or(stopped == NEVER,
                              *[z3.And(ok, stopped == t, t >= at) for t, ok in terms]))
            ties.append(stopped <= NEVER)
            for tie in ties:
                self.add(tie if guard is None else z3.Implies(guard, tie))

    def kills(self) -> None:
        """Ties each named task a terminate may end to the terminates of the run (they are
        all walked by now): ended by the first one executed after its start, or by none
        while it runs (one on its start tick may come just before it starts)."""
        for n, s, e, kill, guard in self.killable:
            terms = self.terminates.get(n.name, [])
            ties: list[z3.BoolRef] = []
            if n.killed:
                ties.append(z3.Or(*[z3.And(ok, kill == t, t >= s) for t, ok in terms])
                            if terms else z3.BoolVal(False))
                for t, ok in terms:
                    ties.append(z3.Implies(z3.And(ok, t > s), kill <= t))
                if e is not None:
                    ties.append(kill <= e)
            else:
                for t, ok in terms:
                    inside = [t > s] + ([t < e] if e is not None else [])
                    ties.append(z3.Not(z3.And(ok, *inside)))
            for tie in ties:
                self.add(tie if guard is None else z3.Implies(guard, tie))

    def maintain(self, n: Maintain, s: z3.ArithRef, cuts: list[Cut],
                 branch: Branch) -> z3.ArithRef | None:
        """Over-approximated: the body as it runs when never frozen (exact among its own
        parallel parts, whose clocks a freeze stops together), the body again shifted to
        any later start (a freeze delays what follows it; a delayed phase lies within the
        shifted copy), a restoring task at any time, and the end at some time after the
        start (the end is unbounded: nothing says how often the condition fails)."""
        self.frozen += 1  # the body's phases may stay frozen past their windows
        self.walk(n.body, s, cuts, branch)
        self.frozen -= 1
        for part in (n.body, *n.restores):
            k = self.var("maintain_at")
            stop = self.var("maintain_stop")
            self.add(k >= s)
            self.add(stop >= k)
            self.add(stop <= NEVER)
            # the body going on after a freeze: what ran before it is not run again
            self.frozen += part is n.body
            self.partial += part is n.body
            self.optional(part, k, [*cuts, (stop, False)], branch, "maintain_runs")
            self.frozen -= part is n.body
            self.partial -= part is n.body
        if not _ends_ir(n.body):
            return None
        end = self.var("maintain_end")
        self.add(end >= s)
        return end

    def terminates_of(self, name: str) -> list[tuple[z3.ArithRef, z3.BoolRef]]:
        return self.terminates.get(name, [])

    def phase(self, p: Phase, s: z3.ArithRef, cuts: list[z3.ArithRef],
              branch: Branch) -> z3.ArithRef | None:
        e: z3.ArithRef | None = None
        if p.ends:
            e = self.var(p.name)
            # a continued phase has run for a while before the freeze: only what is left
            self.add(e >= s + (0 if self.partial else p.lo))
            if p.hi is not None and not self.frozen:
                self.add(e <= s + p.hi)
            for a in self.assumptions.get(p.env or "", []):
                if isinstance(a, NotBefore):
                    self.add(e >= first_tick_at_or_after(a.seconds, self.dt))
            # a frozen wait misses what occurs while it is frozen: no occurrence ends it
            for ev in sorted(p.waits_on) if not self.frozen else ():
                for o in self.occurrence(ev):
                    # the assumed occurrence o ends the wait if it comes after its start
                    # (the first occurrence after the start ends it: none lies in between)
                    self.add(z3.Implies(s < o, e <= o))
        bounds = ([e] if e is not None else []) + cuts
        stop = self.minimum(bounds, "stop") if bounds else None
        if p.declared is not None and not self.frozen and not self.partial:
            # a declared contract (frob_spec.contract): its own end never comes before the
            # window, and it is not active past it (cut off before, or ended in it); a task
            # cut off first never ends by itself, so its own end (which the events that
            # would end it still bound) is free of the window (soak seed 231453: a spawn cut
            # at once by its scope's end, waiting for an event assumed before the window,
            # left no run at all); and only of a task a run reaches: one that starts at NEVER,
            # after a wait that never ends, is bound to nothing, or a contract nothing can
            # keep would cut off the runs that never get to it
            lo, hi = p.declared
            if e is not None:
                self.add(z3.Implies(z3.And(s < NEVER, *[e < c for c in cuts]), e >= s + lo))
            if hi is not None:
                self.add(z3.Implies(s < NEVER, z3.BoolVal(False) if stop is None
                                    else stop <= s + hi))
        self.enc.actives.append(Active(p, s, e, stop, branch, self.frozen > 0))
        return e


def _least(xs: list[z3.ArithRef]) -> z3.ArithRef:
    """The least of ``xs`` as a term (no variable: the encoding's constraints stay as
    they are)."""
    m = xs[0]
    for x in xs[1:]:
        m = z3.If(x < m, x, m)
    return m


def _diverge(x: Branch, y: Branch) -> bool:
    """Whether two branches lie in different children of one parallel node (neither runs
    only before or after the other)."""
    for (pa, ca), (pb, cb) in zip(x, y, strict=False):
        if pa != pb:
            return False
        if ca != cb:
            return True
    return False


CLASH_PAIRS = 64  # pairs of tasks of one name stated one by one; more are taken as one case


def _clashes(uses: list[NameUse], nested: list[tuple[NameUse, NameUse]]) -> list[Clash]:
    """Each pair of tasks of one name where the second may start while the first holds it
    (``nested``: a named task inside one of its name, which starts while that one runs).

    Two named tasks in one branch, neither in an optional copy, run one after the other
    (or one inside the other: ``nested``), so they never clash. Over-approximated where the
    order within a tick is not known (a task in another branch, or spawned: spawned tasks
    run beside everything, started on the tick the first gives the name up may come first)
    and where the encoding's times are loose (a task in an optional copy clashes with any
    other of its name that runs at all). More than :data:`CLASH_PAIRS` pairs of one name
    are one case: any two of them run at all."""
    out = [Clash(o, u, z3.And(o.held, u.held)) for o, u in nested]
    groups: dict[tuple[str, str], list[NameUse]] = {}
    for u in uses:
        groups.setdefault((u.kind, u.name), []).append(u)
    for group in groups.values():
        pairs = []
        for i, a in enumerate(group):
            for j, b in enumerate(group):
                if i == j:
                    continue
                if a.kind == "spawned":
                    # one that ends by itself on its spawn tick never holds the name; one
                    # that lasts holds it until the tick it ends or is cut on (there, either
                    # may come first: the scope's end on the tick of a second spawn comes
                    # after it)
                    f = z3.And(a.held, b.held, *([] if a.lasting is None else [a.lasting]),
                               a.start <= b.start, b.start <= a.until)
                elif a.copy or b.copy:
                    if i > j:
                        continue
                    f = z3.And(a.held, b.held)
                elif _diverge(a.branch, b.branch):
                    f = z3.And(a.held, b.held, a.start <= b.start, b.start <= a.until)
                else:
                    continue
                pairs.append(Clash(a, b, f))
        if len(pairs) > CLASH_PAIRS:
            lines = tuple(sorted({u.loc.line for u in group}))
            pairs = [Clash(group[0], group[1], z3.AtLeast(*[u.held for u in group], 2), lines)]
        out += pairs
    return out


def encode(alt: Alt, index: int, assumptions: list[Assumption], dt: float,
           external_messages: bool = False) -> Encoding:
    """The constraints of one alternative, started at tick 0.

    A ``receive`` that ends takes a message sent on an earlier tick by some
    ``send`` of the same alternative that is executed (not cut off); with
    ``external_messages`` (the robot has Messages) one may also come from outside.
    """
    by_event: dict[str, list[Assumption]] = {}
    for a in assumptions:
        by_event.setdefault(a.event, []).append(a)
    en = _Encoder(alt, index, by_event, dt)
    en.interrupted = _interrupted(alt.node)
    start = z3.IntVal(0)
    # the run is a scope, as in the evaluator
    top = alt.node if isinstance(alt.node, Scope) else Scope(alt.node)
    en.enc.end = en.walk(top, start, [], ())
    en.kills()
    en.stops()
    en.enc.clashes = _clashes(en.enc.names, en.nested)
    for event in sorted(by_event):  # every assumed occurrence is part of the witness
        en.occurrence(event)
        en.environment(event)
    if not external_messages:
        _messages(en)
    return en.enc


def _messages(en: _Encoder) -> None:
    """Messages come only from the run's own sends, one tick after each is sent: a receive
    takes one sent on an earlier tick (or waits for ever only if every one went to another
    receive); a wait for a message event ends on the tick one arrives, or lasts for ever
    only if none is sent while it waits."""
    sends = [a for a in en.enc.actives if isinstance(a.item, Instant) and a.item.topic is not None]

    def senders(topic: str | None) -> list[Active]:
        return [x for x in sends if topic is None or topic == ANY_TOPIC or x.item.topic == topic]

    def sent(xs: list[Active]) -> z3.ArithRef:
        return z3.Sum([z3.If(executed(x), 1, 0) for x in xs] or [z3.IntVal(0)])

    phases = [a for a in en.enc.actives if isinstance(a.item, Phase)]
    takers = [a for a in phases if isinstance(a.item, Phase) and a.item.topic is not None
              and a.item.ends]
    for a in phases:
        p = a.item
        assert isinstance(p, Phase)
        if p.topic is not None:  # a receive
            if p.ends:
                assert a.end is not None
                en.add(z3.Implies(executed(a), _any([z3.And(executed(x), x.start + 1 <= a.end)
                                                     for x in senders(p.topic)])))
            elif _blocked_for_ever(a):
                rivals = [r for r in takers if p.topic == ANY_TOPIC or
                          r.item.topic in (p.topic, ANY_TOPIC)]
                en.add(sent(senders(p.topic)) <= len(rivals))
        elif a.frozen:
            continue  # a frozen wait misses a message that arrives while it is frozen: no tie
        elif p.listens and p.ends and p.env is not None and p.env.startswith("message:"):
            assert a.end is not None
            en.add(z3.Implies(executed(a), _any([z3.And(executed(x), a.end == x.start + 1)
                                                 for t in p.listens for x in senders(t)])))
        elif p.listens and not p.ends:
            for t in p.listens:
                for x in senders(t):
                    gone = [x.start < a.start] + ([x.start + 1 >= a.stop] if a.stop is not None
                                                  else [])
                    en.add(z3.Implies(z3.And(executed(a), executed(x)), z3.Or(*gone)))


def _any(xs: list[z3.BoolRef]) -> z3.BoolRef:
    """Their disjunction; false for none (an empty ``or`` is no SMT-LIB every solver reads)."""
    return z3.Or(*xs) if xs else z3.BoolVal(False)


def _blocked_for_ever(a: Active) -> bool:
    return isinstance(a.item, Phase) and a.item.blocked is not None and a.stop is None


def _interrupted(n: Any) -> set[str]:
    """The names of the ``interrupt`` signals anywhere in an alternative."""
    return {x.name for x in nodes(n) if isinstance(x, Signal) and x.kind == "interrupt"}


def executed(a: Active) -> z3.BoolRef:
    """The occurrence happens at all (it is not cut off before it starts). A phase that may
    end on its start tick (a receive of a waiting message) and does so has run: it took its
    message (one cut off there can be told by an end after its start)."""
    if a.stop is None:
        return z3.BoolVal(True)
    if isinstance(a.item, Phase) and a.item.lo == 0 and a.end is not None:
        return z3.Or(a.start < a.stop, a.end == a.start)
    return a.start < a.stop


def parallel(a: Active, b: Active) -> bool:
    """Whether two occurrences are in different children of one parallel node."""
    for (pa, ca), (pb, cb) in zip(a.branch, b.branch, strict=False):
        if pa != pb:
            return False
        if ca != cb:
            return True
    return False


def overlap(a: Active, b: Active) -> z3.BoolRef:
    """Both are active on some common tick."""
    terms = []
    if a.stop is not None:
        terms += [a.start < a.stop, b.start < a.stop]
    if b.stop is not None:
        terms += [b.start < b.stop, a.start < b.stop]
    return z3.And(*terms) if terms else z3.BoolVal(True)
