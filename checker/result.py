"""A property's verdict, and one spec's check, as every output format reports them.

A spec that cannot be checked at all (a spec error: a capability its robot lacks, a
property about an effector it cannot have, a file that does not import) is reported as
one result with the verdict ``ERROR`` (kind ``error``, property :data:`SPEC_ERROR`) at
the line of the error, in place of its properties, so the other specs of a run keep
their results and the report says what is wrong, where.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Literal

from frob_spec.errors import FrobError, SpecError
from frob_spec.source import SourceLoc

__all__ = ["Verdict", "VERDICTS", "Result", "KINDS", "SPEC_ERROR", "Note", "SpecCheck",
           "failed", "results_of"]

Verdict = Literal["PROVEN", "VIOLATED", "UNKNOWN", "ERROR"]
VERDICTS: tuple[Verdict, ...] = ("PROVEN", "VIOLATED", "UNKNOWN", "ERROR")
KINDS = ("conflict", "deadlock", "timelock", "deadline", "always", "never", "error")
SPEC_ERROR = "spec error"
"""The property name of an ``ERROR`` result: the spec, not a property, is at fault."""


@dataclass
class Result:
    """The outcome of checking one property of one spec."""

    spec: str
    task: str
    property: str
    kind: str
    verdict: Verdict
    reason: str
    seconds: float
    source: dict[str, Any]
    engine: str = ""
    certificate: str | None = None
    counterexample: str | None = None
    details: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {"spec": self.spec, "task": self.task, "property": self.property,
                "kind": self.kind, "verdict": self.verdict, "reason": self.reason,
                "seconds": round(self.seconds, 4), "source": self.source, "engine": self.engine,
                "certificate": self.certificate, "counterexample": self.counterexample,
                "details": self.details}


@dataclass(frozen=True)
class Note:
    """A warning about a spec: what, and the spec line it is about."""

    message: str
    source: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {"message": self.message, "source": self.source}


@dataclass
class SpecCheck:
    """Everything checking one spec gave: its results (one per property, or one ``ERROR``
    result) and its warnings (a time limit that can never fire, a handler that can never
    run), each at its line. ``spec`` is the module's name, ``task`` the spec's, as in
    :class:`Result`."""

    spec: str
    task: str
    source: dict[str, Any]
    results: list[Result]
    warnings: list[Note] = field(default_factory=list)

    @property
    def error(self) -> Result | None:
        """The ``ERROR`` result, if the spec could not be checked."""
        return next((r for r in self.results if r.verdict == "ERROR"), None)

    def raise_error(self) -> None:
        """Raise the spec error, if there is one, as the error it was (for the commands that
        work on one spec and stop at its error: ``run``, ``crosscheck``, ``fuzz``)."""
        r = self.error
        if r is not None:
            raise SpecError(r.reason, SourceLoc(r.source["file"], r.source["line"]),
                            r.details.get("hint"))

    def to_json(self) -> dict[str, Any]:
        return {"spec": self.spec, "task": self.task, "source": self.source,
                "error": self.error is not None,
                "warnings": [w.to_json() for w in self.warnings]}


def failed(module: str, task: str, where: SourceLoc, error: FrobError) -> SpecCheck:
    """The check of a spec at ``where`` (or, with ``task`` empty, of a whole module) that
    cannot be checked: its one ``ERROR`` result, at the error's line (else ``where``), with
    the error's hint in ``details``."""
    loc = error.loc if error.loc is not None else where
    details: dict[str, Any] = {"hint": error.hint} if error.hint else {}
    r = Result(module, task, SPEC_ERROR, "error", "ERROR", error.message, 0.0, loc.to_json(),
               engine="validation", details=details)
    return SpecCheck(module, task, where.to_json(), [r])


def results_of(checks: Iterable[SpecCheck]) -> list[Result]:
    """Every result of ``checks``, in order."""
    return [r for c in checks for r in c.results]
