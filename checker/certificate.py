"""Certificates: SMT-LIB2 scripts that a fresh solver re-checks before PROVEN.

A proof here is the claim "these constraints (the lowered task and its
contracts and assumptions) together with the negated property have no
solution". The certificate is exactly that script, as
:mod:`checker.obligation` writes it: every alternative's constraints and the
negated property over them, named and commented; plain ``z3 FILE`` answers
``unsat`` for it. :func:`recheck` refuses a script that states no obligation
(a bare ``(assert false)`` proves nothing) and parses the rest into a fresh
solver, in a context no solver of the proof has run in (a new one, or the one the
text was just printed in), so nothing of the solver that produced the proof is
trusted: only the text.

A process re-checks one text once: the check re-checks each certificate it writes, and a
cross-check or ``verify-proofs`` in the same process reads the same text back. The answer
is kept by the text's content (sha256), and only when it is definite (unsat, sat, a text
that cannot be parsed or states nothing): those do not depend on the time given. An
inconclusive one is asked again, since more time may settle it.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict

import z3

from checker.obligation import stated
from checker.solver_limit import interrupt_after

__all__ = ["recheck", "solve_unsat", "forget", "KEPT"]

KEPT = 4096
"""Re-checked texts whose answers a process keeps (the oldest is dropped first)."""

_ANSWERS: OrderedDict[str, tuple[bool, str]] = OrderedDict()


def forget() -> None:
    """Drop the kept answers."""
    _ANSWERS.clear()


def recheck(text: str, timeout_s: float, ctx: z3.Context | None = None) -> tuple[bool, str]:
    """Re-check a certificate with a fresh solver: (holds, what the solver said).

    The solver is made in ``ctx`` if given: the context the text was just printed in
    (no solver has run in it, and making a context costs more than most re-checks),
    otherwise in a new one."""
    key = hashlib.sha256(text.encode()).hexdigest()
    if key in _ANSWERS:
        _ANSWERS.move_to_end(key)
        return _ANSWERS[key]
    why = stated(text)
    said = (False, f"the certificate states no obligation: {why}") if why is not None \
        else solve_unsat(text, timeout_s, ctx)
    if said[0] or not said[1].startswith(_INCONCLUSIVE):
        _ANSWERS[key] = said
        while len(_ANSWERS) > KEPT:
            _ANSWERS.popitem(last=False)
    return said


def solve_unsat(text: str, timeout_s: float, ctx: z3.Context | None = None
                ) -> tuple[bool, str]:
    """Whether a fresh Z3 solver answers unsat for the SMT-LIB2 ``text``: (unsat, what it
    said). The solver is made in ``ctx``, or in a new context."""
    ctx = ctx or z3.Context()
    s = z3.SimpleSolver(ctx=ctx)
    s.set("timeout", max(1, int(timeout_s * 1000)))
    try:
        s.from_string(text)
        asserted = list(s.assertions())
        # a disjunction is unsat iff every disjunct is: z3 decides them one at a time far
        # faster than the whole (48 s against 0.5 s for one of 4,800 phases' windows)
        parts = asserted[0].children() if len(asserted) == 1 and z3.is_or(asserted[0]) \
            else [z3.And(*asserted)] if asserted else [z3.BoolVal(True, ctx)]
        r = z3.unsat
        with interrupt_after(ctx, timeout_s) as limit:
            for part in parts:
                s.reset()
                s.set("timeout", max(1, int(timeout_s * 1000)))
                s.add(part)
                r = s.check()
                if r != z3.unsat:
                    break
    except z3.Z3Exception as e:
        return False, f"the solver failed on the certificate: {e}"
    if limit.fired:  # interrupted between calls, a part may have been half added
        return False, f"{_INCONCLUSIVE} (canceled)"
    if r == z3.unsat:
        return True, "unsat"
    if r == z3.sat:
        return False, "the certificate is satisfiable: it does not prove the property"
    return False, f"{_INCONCLUSIVE} ({s.reason_unknown()})"


_INCONCLUSIVE = "the re-check was inconclusive"
