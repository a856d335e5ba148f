"""Certificates: SMT-LIB2 scripts that a fresh solver re-checks before PROVEN.

A proof here is the claim "these constraints (the lowered task and its
contracts and assumptions) together with the negated property have no
solution". The certificate is exactly that script; plain ``z3 FILE`` answers
``unsat`` for it. :func:`recheck` runs it in a new Z3 context, so nothing of
the solver that produced the proof is trusted.
"""

from __future__ import annotations

import z3

__all__ = ["script", "recheck"]


def script(formula: z3.BoolRef, comment: str) -> str:
    """The SMT-LIB2 text asserting ``formula``, with ``(check-sat)``; expected: unsat."""
    # printed from a fresh context: let-names come from AST ids, so the text would
    # otherwise depend on whatever else the process holds
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    s.add(formula.translate(ctx))
    head = "".join(f"; {line}\n" for line in comment.splitlines())
    return head + "; expected answer: unsat\n" + s.to_smt2()


def recheck(text: str, timeout_s: float) -> tuple[bool, str]:
    """Re-check a certificate with a fresh solver: (holds, what the solver said)."""
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    s.set("timeout", max(1, int(timeout_s * 1000)))
    try:
        s.from_string(text)
        r = s.check()
    except z3.Z3Exception as e:
        return False, f"the solver failed on the certificate: {e}"
    if r == z3.unsat:
        return True, "unsat"
    if r == z3.sat:
        return False, "the certificate is satisfiable: it does not prove the property"
    return False, f"the re-check was inconclusive ({s.reason_unknown()})"
