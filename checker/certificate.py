"""Certificates: SMT-LIB2 scripts that a fresh solver re-checks before PROVEN.

A proof here is the claim "these constraints (the lowered task and its
contracts and assumptions) together with the negated property have no
solution". The certificate is exactly that script, as
:mod:`checker.obligation` writes it: every alternative's constraints and the
negated property over them, named and commented; plain ``z3 FILE`` answers
``unsat`` for it. :func:`recheck` refuses a script that states no obligation
(a bare ``(assert false)`` proves nothing) and runs the rest in a new Z3
context, so nothing of the solver that produced the proof is trusted.
"""

from __future__ import annotations

import z3

from checker.obligation import stated
from checker.solver_limit import interrupt_after

__all__ = ["recheck", "solve_unsat"]


def recheck(text: str, timeout_s: float) -> tuple[bool, str]:
    """Re-check a certificate with a fresh solver: (holds, what the solver said)."""
    why = stated(text)
    if why is not None:
        return False, f"the certificate states no obligation: {why}"
    return solve_unsat(text, timeout_s)


def solve_unsat(text: str, timeout_s: float) -> tuple[bool, str]:
    """Whether a fresh Z3 answers unsat for the SMT-LIB2 ``text``: (unsat, what it said)."""
    ctx = z3.Context()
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
        with interrupt_after(ctx, timeout_s):
            for part in parts:
                s.reset()
                s.set("timeout", max(1, int(timeout_s * 1000)))
                s.add(part)
                r = s.check()
                if r != z3.unsat:
                    break
    except z3.Z3Exception as e:
        return False, f"the solver failed on the certificate: {e}"
    if r == z3.unsat:
        return True, "unsat"
    if r == z3.sat:
        return False, "the certificate is satisfiable: it does not prove the property"
    return False, f"the re-check was inconclusive ({s.reason_unknown()})"
