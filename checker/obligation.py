"""Proof obligations: what a property's certificate states, built from the encoding.

An obligation is the claim "no run of the lowered task violates the property",
written over the encoding (:mod:`checker.encode`) so that a fresh solver can
re-derive it and a person can read what was proven:

* every alternative's constraints, the phases' tick variables with their windows,
  races, messages and assumptions, as a definition ``alt_N`` whose comment lists
  each phase and instant with its spec line, branch and variables;
* the property's cases over those variables, each a named, commented definition:
  for conflicts every pair of writers of one actuator, whether they lie in different
  parallel branches and when they overlap; for deadlock every wait with whether it
  can block and whether something cuts it off; for timelock every phase's window;
  for a deadline each alternative's end against the bound; for ``always`` /
  ``never_`` the predicate at a tick of each alternative;
* ``violation``, the negated property: some alternative holds together with one of
  its cases; ``(assert violation)``, ``(check-sat)``. The expected answer is unsat.

A case that the structure already rules out (two writers in one sequence, a wait
that some event ends) is still stated, as ``false``, so an obligation is never
empty: it always holds every alternative, and a text without them is refused
(:func:`stated`). :meth:`Obligation.text` is a function of the spec alone (it is
printed from a fresh z3 context, whose names come from what is printed), so a
stored certificate can be matched with the one rebuilt from the spec.
"""

from __future__ import annotations

import os
import re
import weakref
from dataclasses import dataclass, field
from typing import Any

import z3

from checker.encode import NEVER, Active, Clash, Encoding, overlap, parallel
from checker.ir import Phase
from checker.predicate import Translation, translate
from checker.terms import conjunction, disjunction
from frob_spec.properties import Always, Deadline, Never, Spec
from frob_spec.ticks import last_tick_at_or_before

__all__ = ["Definition", "Case", "Obligation", "conflicts", "deadlock", "timelock", "deadline",
           "state_property", "deadline_tick", "stated", "FORMAT"]

FORMAT = "frob-obligation-1"  # the second comment line of every certificate


def deadline_tick(seconds: float, dt: float) -> int:
    """The last tick a run may still be running on to meet a deadline of ``seconds``."""
    return last_tick_at_or_before(seconds, dt)


@dataclass(frozen=True)
class Definition:
    """``(define-fun name () Bool body)`` with the comment lines above it."""

    name: str
    comment: tuple[str, ...]
    body: z3.BoolRef


@dataclass
class Case:
    """One way the property could be broken in one alternative.

    ``formula`` is the case with the alternative's constraints (what the checker's
    confirmation evaluates on a model); ``live`` is False for a case the structure
    rules out (it is stated as ``false``).
    """

    enc: Encoding
    formula: z3.BoolRef
    live: bool
    a: Active | None = None
    b: Active | None = None
    at: z3.ArithRef | None = None
    translation: Translation | None = None
    clash: Clash | None = None  # a case of every property: two tasks of one name at once


@dataclass
class Obligation:
    """The certificate of one property of one spec, before and after printing."""

    spec: str
    property: str
    kind: str
    claim: str  # the first comment line, after the spec's name
    where: str  # the spec's (or property's) file base name and line
    encodings: list[Encoding]
    alternatives: list[Definition] = field(default_factory=list)
    definitions: list[Definition] = field(default_factory=list)
    # per alternative: the case expressions over the definitions' names
    violations: list[list[z3.BoolRef]] = field(default_factory=list)
    notes: list[list[str]] = field(default_factory=list)  # per alternative: why no case
    cases: list[Case] = field(default_factory=list)
    # every case is unsat on its own terms (no timelock with every window at least a tick,
    # and no clash): the certificate's re-check is all the proof needs, no search first
    evident: bool = False

    def violation(self) -> z3.BoolRef:
        """The negated property over the definitions' names."""
        terms = []
        for d, cs in zip(self.alternatives, self.violations, strict=True):
            terms.append(z3.And(z3.Bool(d.name), _or(cs)))
        return _or(terms)

    def formula(self) -> z3.BoolRef:
        """The negated property over the encoding's variables (what the checker solves)."""
        return self._inline()(self.violation())

    def per_alternative(self) -> list[z3.BoolRef]:
        """:meth:`formula` split by alternative (its disjuncts): z3 decides hundreds of small
        ones far faster than their disjunction."""
        inline = self._inline()
        return [inline(z3.And(z3.Bool(d.name), _or(cs)))
                for d, cs in zip(self.alternatives, self.violations, strict=True)]

    def _inline(self) -> _Substitution:
        return _Substitution([(z3.Bool(d.name), d.body)
                              for d in (*self.alternatives, *self.definitions)])

    def any_run(self) -> z3.BoolRef:
        """Some alternative has a run at all (the obligation is not vacuous)."""
        return _or([e.formula() for e in self.encodings])

    def text(self, ctx: z3.Context | None = None) -> str:
        """The SMT-LIB2 certificate (deterministic: the same spec gives the same text).

        It is printed in ``ctx``, which must be a new context (a fresh one if not given):
        the printer's names (let-bindings) depend only on what is printed in it."""
        ctx = ctx or z3.Context()
        own = {d.name for d in (*self.alternatives, *self.definitions)} | {"violation"}
        bodies = [(d, d.body.translate(ctx)) for d in self.alternatives]
        bodies += [(d, d.body.translate(ctx)) for d in self.definitions]
        violation = self.violation().translate(ctx)
        decls = _declarations([b for _, b in bodies] + [violation], own, ctx)
        out = [f"; {self.spec}: {self.claim}",
               f"; {FORMAT}: property {self.property!r} ({self.kind}) of {self.spec} "
               f"({self.where})",
               "; the constraints of every alternative of the lowered task (alt_N) and the",
               "; negated property over their tick variables (violation): unsat means no",
               "; alternative has a run that breaks the property",
               "; expected answer: unsat"]
        out += decls
        by_alt = {d.name: i for i, d in enumerate(self.alternatives)}
        for d, b in bodies:
            out.append("")
            if d.name in by_alt:
                i = by_alt[d.name]
                lines = _alternative(i, self.encodings[i], len(self.encodings)) + self.notes[i]
            else:
                lines = list(d.comment)
            out += [f"; {line}" for line in lines]
            out.append(f"(define-fun {d.name} () Bool\n {b.sexpr()})")
        out += ["", "; the negated property: an alternative together with one of its cases",
                f"(define-fun violation () Bool\n {violation.sexpr()})",
                "(assert violation)", "(check-sat)", ""]
        return "\n".join(_one_line(x) if x.startswith(";") else x for x in out)


class _Substitution:
    """``z3.substitute(term, *pairs)`` for many terms with one list of pairs.

    z3's Python wrapper checks every pair's sorts on every call, which for an obligation
    of n alternatives (n terms, each with all n definitions) is quadratic in Python: 10 s
    of a 100-spec soak against 0.14 s in Z3 itself. The pairs are checked once here and
    passed to Z3 as one array.
    """

    def __init__(self, pairs: list[tuple[z3.ExprRef, z3.ExprRef]]) -> None:
        for a, b in pairs:
            if not a.sort().eq(b.sort()):
                raise ValueError(f"substitution of {a} by a term of another sort")
        self.ctx: z3.Context | None = pairs[0][0].ctx if pairs else None
        if any(x.ctx is not self.ctx for pair in pairs for x in pair):
            raise ValueError("a substitution over terms of two z3 contexts")
        self.n = len(pairs)
        self.keep = pairs  # the arrays hold their ASTs' pointers, not references
        self.src = (z3.Ast * self.n)(*[a.as_ast() for a, _ in pairs])
        self.dst = (z3.Ast * self.n)(*[b.as_ast() for _, b in pairs])

    def __call__(self, term: z3.BoolRef) -> z3.BoolRef:
        if self.n == 0:
            return term
        ctx = self.ctx
        if ctx is None or term.ctx is not ctx:  # Z3 would read the other context's pointers
            raise ValueError("a term of another z3 context than the substitution's")
        return z3.BoolRef(z3.Z3_substitute(ctx.ref(), term.as_ast(), self.n, self.src, self.dst),
                          ctx)


# -- the properties -------------------------------------------------------------------------------

def conflicts(spec: Spec, encs: list[Encoding]) -> Obligation:
    """No two writers of one actuator in different parallel branches on a common tick.

    Each pair in different branches is stated with its overlap; the pairs that lie in
    one branch (one after the other) are listed together, as one ``false`` definition
    per alternative, by the numbers its comment gives its phases."""
    ob = _start(spec, "no effector conflict", "conflict", spec.loc, encs)
    shared = live = 0
    for i, e in enumerate(encs):
        acts, ef = e.actives, e.formula()
        same: list[str] = []
        k = 0
        for x, a in enumerate(acts):
            for y in range(x + 1, len(acts)):
                b = acts[y]
                common = a.item.resources & b.item.resources
                if not common:
                    continue
                shared += 1
                if not parallel(a, b):
                    same.append(f"#{x + 1}-#{y + 1}")
                    ob.cases.append(Case(e, ef, False, a, b))
                    continue
                k += 1
                live += 1
                name = f"alt_{i}_pair_{k}"
                ob.definitions.append(Definition(f"{name}_parallel", (
                    f"pair {k} of alternative {i}: #{x + 1} {_who(a)} and #{y + 1} {_who(b)} "
                    f"both claim {'+'.join(sorted(common))}, {_relation(a, b)}",),
                    z3.BoolVal(True)))
                ob.definitions.append(Definition(f"{name}_overlap", (
                    "  both active on a common tick: each starts before the other stops",),
                    overlap(a, b)))
                ob.violations[i].append(z3.And(z3.Bool(f"{name}_parallel"),
                                               z3.Bool(f"{name}_overlap")))
                ob.cases.append(Case(e, z3.And(ef, overlap(a, b)), True, a, b))
        if same:
            name = f"alt_{i}_one_branch"
            ob.definitions.append(Definition(name, _wrap(
                f"pairs of alternative {i} that claim one actuator but lie in one branch, one "
                "after the other (never active together by construction): " + " ".join(same)),
                z3.BoolVal(False)))
            ob.violations[i].append(z3.Bool(name))
        if not same and k == 0:
            ob.notes[i].append("  no two of its phases claim one actuator")
    ob.claim = (f"no two phases in different parallel branches that drive one actuator are "
                f"active on a common tick ({live} candidate pair(s) in different branches of "
                f"{shared} sharing an actuator, over {len(encs)} alternative(s))")
    return ob


def deadlock(spec: Spec, encs: list[Encoding], external: bool) -> Obligation:
    """No reached wait that can never end (a message nobody is left to send, an event
    the assumptions exclude, a suspension no resume ends)."""
    ob = _start(spec, "no deadlock", "deadlock", spec.loc, encs)
    waits = live = 0
    for i, e in enumerate(encs):
        ef = e.formula()
        ends: list[str] = []
        for x, a in enumerate(e.actives):
            p = a.item
            if not isinstance(p, Phase) or not _waits(p):
                continue
            waits += 1
            can_block = p.blocked is not None and not (p.topic is not None and external)
            if not can_block:
                ob.cases.append(Case(e, ef, False, a))
                ends.append(f"#{x + 1}" + (" (a message may always come from outside: the "
                                           "robot has Messages)" if p.blocked else ""))
                continue
            live += 1
            name = f"alt_{i}_wait_{x + 1}"
            # one that something cuts off (a bound, a terminate) is no deadlock; the encoding
            # already says that no message is left for a receive that waits
            uncut = z3.BoolVal(True) if a.stop is None else a.stop >= NEVER
            ob.definitions.append(Definition(f"{name}_blocked", (
                f"wait #{x + 1} of alternative {i}: {_who(a)}", f"  it blocks: {p.blocked}"),
                z3.BoolVal(True)))
            ob.definitions.append(Definition(f"{name}_uncut", (
                "  and nothing cuts it off (no enclosing race, bound or terminate ends it)",),
                uncut))
            ob.violations[i].append(z3.And(z3.Bool(f"{name}_blocked"), z3.Bool(f"{name}_uncut")))
            ob.cases.append(Case(e, z3.And(ef, uncut), True, a))
        if ends:
            name = f"alt_{i}_waits_end"
            ob.definitions.append(Definition(name, _wrap(
                f"the waits of alternative {i} that an event or a message may always end (they "
                "cannot block): " + ", ".join(ends)), z3.BoolVal(False)))
            ob.violations[i].append(z3.Bool(name))
        elif not ob.violations[i]:
            ob.notes[i].append("  none of its phases waits for an event or a message")
    ob.claim = (f"no alternative reaches a wait that can never end ({live} candidate wait(s) "
                f"of {waits} over {len(encs)} alternative(s)); a receive blocks only if every "
                "message on its topic was taken by another")
    return ob


def timelock(spec: Spec, encs: list[Encoding]) -> Obligation:
    """Time always advances: no phase ends on the tick it starts (each takes at least
    its window's lower bound, which the lowering makes one tick or more)."""
    ob = _start(spec, "no timelock", "timelock", spec.loc, encs)
    for i, e in enumerate(encs):
        ef = e.formula()
        # (a receive may end on its start tick, taking a message sent on an earlier one:
        # there are finitely many, and a loop over receives is refused unless time bounds it)
        phases = [(x, a, a.item, a.end) for x, a in enumerate(e.actives)
                  if isinstance(a.item, Phase) and a.end is not None and a.item.topic is None]
        # each phase's case, built once (the z3 wrapper's And costs more than the solving)
        instant = [conjunction([end >= a.start + p.lo, end <= a.start])
                   for _, a, p, end in phases]
        for (_, a, _, _), inst in zip(phases, instant, strict=True):
            ob.cases.append(Case(e, conjunction([ef, inst]), True, a))
        if not phases:
            ob.notes[i].append("  none of its phases ends by itself")
            continue
        name = f"alt_{i}_instant"
        ob.definitions.append(Definition(name, _wrap(
            f"a phase of alternative {i} ends on the tick it starts, although its window (in "
            f"alt_{i}) makes it take at least its lower bound: "
            + ", ".join(f"#{x + 1} {p.lo}.." for x, _, p, _ in phases)), _or(instant)))
        ob.violations[i].append(z3.Bool(name))
    ob.claim = ("every chain of instantaneous tasks is finite (the lowering terminated on every "
                "alternative) and no phase ends on the tick it starts")
    ob.evident = all(not e.clashes for e in encs) and all(
        a.item.lo >= 1 for e in encs for a in e.actives
        if isinstance(a.item, Phase) and a.end is not None and a.item.topic is None)
    return ob


def deadline(spec: Spec, p: Deadline, encs: list[Encoding], dt: float) -> Obligation:
    """Every alternative ends by the deadline's tick."""
    n = deadline_tick(p.seconds, dt)
    ob = _start(spec, p.name, "deadline", p.loc, encs)
    for i, e in enumerate(encs):
        name = f"alt_{i}_late"
        if e.end is None:
            late: z3.BoolRef = z3.BoolVal(True)
            why = f"alternative {i} never ends by itself: it is late"
        else:
            late = e.end > n
            why = f"alternative {i} ends at tick {_term(e.end)}: late if after tick {n}"
        ob.definitions.append(Definition(name, (why,), late))
        ob.violations[i].append(z3.Bool(name))
        ef = e.formula()
        ob.cases.append(Case(e, z3.And(ef, late) if e.end is not None else ef, True))
    ob.claim = f"every way the task can go ends by tick {n} ({p.seconds:g} s)"
    return ob


def state_property(spec: Spec, p: Always | Never, encs: list[Encoding]) -> Obligation:
    """``always`` / ``never_``: no tick of any run (from the start to the task's end) on
    which the predicate is false / true."""
    ob = _start(spec, p.name, p.kind, p.loc, encs)
    free: set[str] = set()
    broken = "true" if isinstance(p, Never) else "false"
    for i, e in enumerate(encs):
        at = z3.Int(f"at!{e.index}")
        tr = translate(p.predicate, e, at, f"p{e.index}")
        free.update(tr.free)
        bad = tr.formula if isinstance(p, Never) else z3.Not(tr.formula)
        within = [at >= 0] + ([at <= e.end] if e.end is not None else []) + tr.ranges
        ob.definitions.append(Definition(f"alt_{i}_tick", (
            f"a tick {_term(at)} of alternative {i}, from its start"
            + ("" if e.end is None else f" to its end {_term(e.end)}")
            + (", each reading in its declared range" if tr.ranges else ""),),
            z3.And(*within)))
        ob.definitions.append(Definition(f"alt_{i}_broken", (
            f"  on which the predicate is {broken}"
            + (f" (taking {', '.join(tr.free)} as any value)" if tr.free else ""),), bad))
        ob.violations[i].append(z3.And(z3.Bool(f"alt_{i}_tick"), z3.Bool(f"alt_{i}_broken")))
        ob.cases.append(Case(e, z3.And(e.formula(), *within, bad), True, at=at,
                             translation=tr))
    hedge = f" (taking {', '.join(sorted(free))} as any value)" if free else ""
    ob.claim = f"on no tick of any run is {p.describe()!r} broken{hedge}"
    return ob


# -- reading a certificate ------------------------------------------------------------------------

_ALT = re.compile(r"^\(define-fun alt_\d+ \(\) Bool$", re.M)


def stated(text: str) -> str | None:
    """Why ``text`` states no obligation (None: it does): a certificate must define the
    alternatives and assert the negated property over them, never a bare ``false``."""
    lines = text.split("\n")
    if len(lines) < 2 or not lines[1].startswith(f"; {FORMAT}: "):
        return f"it is not a {FORMAT} certificate (its second line says what it proves)"
    if not _ALT.search(text):
        return "it states no alternative of the lowered task: it proves nothing"
    if "\n(define-fun violation () Bool\n" not in text:
        return "it states no negated property (no violation definition)"
    asserts = [x for x in lines if x.startswith("(assert")]
    if asserts != ["(assert violation)"]:
        return "it must assert the violation and nothing else"
    return None


# -- helpers --------------------------------------------------------------------------------------

def _start(spec: Spec, name: str, kind: str, loc: Any, encs: list[Encoding]) -> Obligation:
    ob = Obligation(spec.name, name, kind, "", f"{os.path.basename(loc.file)}:{loc.line}", encs)
    for i, e in enumerate(encs):
        # the comment lists the phases: written out only when the text is
        ob.alternatives.append(Definition(f"alt_{i}", (), e.formula()))
        ob.violations.append([])
        ob.notes.append([])
        # a run that starts a task of a name another one holds stops with an error: the
        # property is proven only where no run can (a case of every property)
        for k, c in enumerate(e.clashes, 1):
            name = f"alt_{i}_clash_{k}"
            ob.definitions.append(Definition(name, _wrap(
                f"clash {k} of alternative {i}: {c.describe()} (it starts on tick "
                f"{_term(c.second.start)}, the other from {_term(c.first.start)})"), c.formula))
            ob.violations[i].append(z3.Bool(name))
            ob.cases.append(Case(e, z3.And(e.formula(), c.formula), True, clash=c))
    return ob


# the comment of each encoding, made once: every property of a spec states the same
# alternatives, and writing the terms of hundreds of them is most of a certificate's cost
_COMMENTS: dict[int, tuple[weakref.ref[Encoding], int, int, tuple[str, ...]]] = {}


def _alternative(i: int, e: Encoding, n: int) -> list[str]:
    """The comment of alternative ``i`` of ``n``: its phases and instants, numbered."""
    key = id(e)
    hit = _COMMENTS.get(key)
    if hit is not None and hit[0]() is e and hit[1:3] == (i, n):
        return list(hit[3])
    lines = _alternative_lines(i, e, n)
    _COMMENTS[key] = (weakref.ref(e, lambda _: _COMMENTS.pop(key, None)), i, n, tuple(lines))
    return lines


def _alternative_lines(i: int, e: Encoding, n: int) -> list[str]:
    out = [f"alternative {i} of {n}"
           + (" (it depends on data the checker does not track)" if e.alt.data else "")]
    out += [f"  #{x + 1} {_who(a)}: {_vars(a)}" for x, a in enumerate(e.actives)]
    if e.end is not None:
        out.append(f"  the task ends at tick {_term(e.end)}")
    return out


def _waits(p: Phase) -> bool:
    return p.blocked is not None or p.env is not None or p.topic is not None or bool(p.waits_on)


def _branch(a: Active) -> str:
    return " > ".join(f"p{pid}.{child}" for pid, child in a.branch) or "main"


def _who(a: Active) -> str:
    return f"{a.item.name} (line {a.item.loc.line}, branch {_branch(a)})"


def _vars(a: Active) -> str:
    p = a.item
    claims = f", claims {'+'.join(sorted(p.resources))}" if p.resources else ""
    if not isinstance(p, Phase):
        return f"an instant at {_term(a.start)}{claims}"
    hi = "" if p.hi is None else str(p.hi)
    end = "never ends" if a.end is None else _term(a.end)
    stop = "" if a.stop is None or a.stop is a.end else f" (active until {_term(a.stop)})"
    return f"[{_term(a.start)}, {end}){stop}, window {p.lo}..{hi}{claims}"


def _relation(a: Active, b: Active) -> str:
    for (pa, ca), (pb, cb) in zip(a.branch, b.branch, strict=False):
        if pa != pb:
            break
        if ca != cb:
            return f"in different children ({ca} and {cb}) of parallel node p{pa}"
    return "in one branch (one after the other): never active together by construction"


def _wrap(text: str, width: int = 96) -> tuple[str, ...]:
    """A long comment as lines of at most ``width`` characters (continuations indented)."""
    out: list[str] = []
    line = ""
    for word in text.split(" "):
        if line and len(line) + 1 + len(word) > width:
            out.append(line)
            line = "   " + word
        else:
            line = f"{line} {word}" if line else word
    out.append(line)
    return tuple(out)


def _term(x: z3.ExprRef) -> str:
    """A term for a comment, as SMT-LIB prints it. The comments name tick variables and
    their sums with a constant, by the thousand: those are written here (z3's printer takes
    longer the more terms its context holds), anything else is z3's."""
    if z3.is_const(x) and x.sort_kind() == z3.Z3_INT_SORT:
        if z3.is_int_value(x):
            v = x.as_long()
            return str(v) if v >= 0 else f"(- {-v})"
        name = x.decl().name()
        if _SIMPLE.fullmatch(name):
            return name
    elif z3.is_add(x) and x.num_args() == 2:
        a, b = x.arg(0), x.arg(1)
        if z3.is_const(a) and not z3.is_int_value(a) and z3.is_int_value(b) and \
                b.as_long() >= 0 and _SIMPLE.fullmatch(a.decl().name()):
            return f"(+ {a.decl().name()} {b.as_long()})"
    return str(x.sexpr())


_SIMPLE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _or(xs: list[z3.BoolRef]) -> z3.BoolRef:
    if not xs:
        return z3.BoolVal(False)
    return xs[0] if len(xs) == 1 else disjunction(xs)


def _declarations(terms: list[z3.BoolRef], own: set[str], ctx: z3.Context) -> list[str]:
    """``(declare-fun ...)`` of every constant in ``terms`` but the definitions ``own``,
    sorted by name (z3 collects and quotes them: walking big terms in Python is slow)."""
    s = z3.Solver(ctx=ctx)
    s.add(*terms)
    out = {}
    for line in s.to_smt2().split("\n"):
        if line.startswith("(declare-fun "):
            name = line[len("(declare-fun "):].split(" ", 1)[0]
            if name in own:
                if not line.endswith("() Bool)"):
                    raise ValueError(f"a definition shadows a variable of the encoding: {line}")
                continue
            if not name.startswith(("a", "p", "|")) or not line.endswith(("() Int)", "() Real)",
                                                                          "() Bool)")):
                raise ValueError(f"an unexpected declaration in an obligation: {line}")
            out[name] = line
    return [out[n] for n in sorted(out)]


def _one_line(comment: str) -> str:
    return comment.replace("\r", " ").replace("\n", " ")
