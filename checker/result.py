"""A property's verdict, as every output format reports it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

__all__ = ["Verdict", "Result", "KINDS"]

Verdict = Literal["PROVEN", "VIOLATED", "UNKNOWN"]
KINDS = ("conflict", "deadlock", "timelock", "deadline", "always", "never")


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
