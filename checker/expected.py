"""Judging results against the verdicts their modules record (``EXPECTED``): one rule for
the exit code of ``check --expected``, its SARIF and JUnit output and ``pytest --frob``.

A spec module may record its verdicts, ``EXPECTED = {(spec, property): verdict}``, so
that the deliberately wrong examples count as right by being refuted. A result is judged:

* ``error`` if it is a spec error (``ERROR``): nothing was checked, no record excuses it;
* in a module that records verdicts: ``passed`` if its verdict is the recorded one
  (*as recorded*: SARIF marks it suppressed, JUnit passes it), else ``failed`` (another
  verdict, or a property the record does not name);
* in a module that records none (or with no records in use): by its verdict alone,
  ``passed`` for PROVEN, ``failed`` for VIOLATED, ``unknown`` for UNKNOWN.

A record with no result (a property renamed or gone) is a mismatch as well
(:meth:`Expected.mismatches`). Each outcome has its exit code (:mod:`checker.exits`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

from checker.exits import Exit, of_verdict, worst
from checker.result import Result, SpecCheck, results_of

if TYPE_CHECKING:
    from frob_spec.loader import SpecModule

__all__ = ["Outcome", "Judgement", "Expected", "Mismatch"]

Outcome = Literal["passed", "failed", "unknown", "error"]

_EXIT: dict[Outcome, Exit] = {"passed": Exit.OK, "failed": Exit.FAILED,
                              "unknown": Exit.UNDECIDED, "error": Exit.ERROR}
_OUTCOME: dict[Exit, Outcome] = {v: k for k, v in _EXIT.items()}


@dataclass(frozen=True)
class Judgement:
    """How one result is judged: the outcome, why (for people), and the verdict the module
    records for it when a record decided (``None``: judged by its verdict alone)."""

    outcome: Outcome
    why: str
    recorded: str | None = None
    by_record: bool = False

    @property
    def as_recorded(self) -> bool:
        """The verdict is the recorded one (a VIOLATED or UNKNOWN that is expected)."""
        return self.by_record and self.outcome == "passed"

    @property
    def exit(self) -> Exit:
        return _EXIT[self.outcome]


@dataclass(frozen=True)
class Mismatch:
    """A verdict other than the recorded one (``got`` None: no result; ``expected`` None: not
    recorded)."""

    module: str
    task: str
    property: str
    expected: str | None
    got: str | None


@dataclass(frozen=True)
class Expected:
    """The recorded verdicts in use: by ``(module, spec, property)``, and the modules that
    record any (the only ones judged by their records)."""

    records: Mapping[tuple[str, str, str], str] = field(default_factory=dict)
    modules: frozenset[str] = frozenset()

    @classmethod
    def of(cls, modules: Iterable[SpecModule]) -> Expected:
        """The records of ``modules`` (their ``EXPECTED``)."""
        ms = [m for m in modules if m.expected]
        return cls({(m.name, t, p): v for m in ms for (t, p), v in m.expected.items()},
                   frozenset(m.name for m in ms))

    def judge(self, r: Result) -> Judgement:
        """``r`` judged as the module docstring says.

        >>> r = Result("m", "t", "no deadlock", "deadlock", "VIOLATED", "stuck", 0.0, {})
        >>> Expected().judge(r).outcome
        'failed'
        >>> j = Expected({("m", "t", "no deadlock"): "VIOLATED"}, frozenset({"m"})).judge(r)
        >>> j.outcome, j.as_recorded
        ('passed', True)
        """
        said = f"{r.verdict}: {r.reason}"
        if r.verdict == "ERROR":
            return Judgement("error", r.reason)
        if r.spec not in self.modules:
            return Judgement(_OUTCOME[of_verdict(r.verdict)], said)
        rec = self.records.get((r.spec, r.task, r.property))
        if rec is None:
            return Judgement("failed", f"not recorded in the module's EXPECTED; got {said}",
                             None, True)
        if rec == r.verdict:
            return Judgement("passed", f"{said} (as EXPECTED)", rec, True)
        return Judgement("failed", f"expected {rec} (EXPECTED), got {said}", rec, True)

    def mismatches(self, checks: Sequence[SpecCheck]) -> list[Mismatch]:
        """Every result whose record decided against it, and every record of a checked spec
        with no result. A spec with an error has no verdicts to compare: its error is
        reported on its own."""
        out = [Mismatch(r.spec, r.task, r.property, j.recorded, r.verdict)
               for r in results_of(checks)
               for j in [self.judge(r)] if j.by_record and j.outcome == "failed"]
        have = {(r.spec, r.task, r.property) for r in results_of(checks)}
        failing = {(c.spec, c.task) for c in checks if c.error is not None}
        for (m, t, p), v in sorted(self.records.items()):
            if (m, t, p) not in have and (m, t) not in failing:
                out.append(Mismatch(m, t, p, v, None))
        return sorted(out, key=lambda x: (x.module, x.task, x.property))

    def exit_code(self, checks: Sequence[SpecCheck]) -> Exit:
        """The exit code of ``checks`` judged by these records: the worst judgement, and
        ``FAILED`` for a record with no result."""
        codes = [self.judge(r).exit for r in results_of(checks)]
        if any(m.got is None for m in self.mismatches(checks)):
            codes.append(Exit.FAILED)
        return worst(*codes)
