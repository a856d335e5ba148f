"""Re-checking a certificate with cvc5, a solver independent of the one that found the proof.

cvc5 is optional (``pip install cvc5``); :func:`available` says whether it can be
imported. The certificate's SMT-LIB2 text is parsed with cvc5's own parser (its
``InputParser`` and ``SymbolManager``) and its commands are run in a new solver.
Z3 prints no ``set-logic``, which cvc5 needs before the first declaration, so
``(set-logic ALL)`` is put in front; and Z3 prints a sum of one term as ``(+ t)``,
which cvc5 rejects, so those become ``t`` (the same term: a one-term sum is the term).
"""

from __future__ import annotations

import importlib
import importlib.util
import re
from typing import Any

__all__ = ["available", "recheck_cvc5", "for_cvc5"]

# an SMT-LIB2 token: a comment, a string, a |quoted symbol|, a parenthesis, or an atom
_TOKEN = re.compile(r';[^\n]*|"(?:[^"]|"")*"|\|[^|]*\||[()]|[^\s()";|]+')


def available() -> bool:
    """Whether the ``cvc5`` Python package is installed."""
    return importlib.util.find_spec("cvc5") is not None


def recheck_cvc5(text: str, timeout_s: float, name: str = "certificate") -> tuple[bool, str]:
    """(holds, what cvc5 said) for a certificate whose expected answer is unsat."""
    cvc5: Any = importlib.import_module("cvc5")  # optional and untyped: looked up at run time
    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    solver.setOption("tlimit-per", str(max(1, int(timeout_s * 1000))))
    sm = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, sm)
    said: list[str] = []
    try:
        parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, for_cvc5(text), name)
        while True:
            cmd: Any = parser.nextCommand()
            if cmd.isNull():
                break
            said.append(cmd.invoke(solver, sm))
    except RuntimeError as e:  # cvc5 reports parse and solver errors as RuntimeError
        return False, f"cvc5 failed on the certificate: {e}"
    answers = "".join(said).split()
    if not answers:
        return False, "the certificate asks cvc5 nothing (no check-sat)"
    last = answers[-1]
    if last == "unsat":
        return True, "unsat"
    if last == "sat":
        return False, "cvc5 finds the certificate satisfiable: it does not prove the property"
    return False, f"cvc5 was inconclusive ({last})"


def for_cvc5(text: str) -> str:
    """The certificate as cvc5 reads it: a logic set, one-term sums unwrapped."""
    tokens = [t for t in _TOKEN.findall(text) if not t.startswith(";")]
    out: list[str] = []
    # a stack of frames: the index in ``out`` where each open list starts
    opens: list[int] = []
    for t in tokens:
        if t == "(":
            opens.append(len(out))
            out.append(t)
        elif t == ")":
            start = opens.pop()
            items = out[start + 1:]
            if len(items) == 2 and items[0] == "+":
                out[start:] = [items[1]]
            else:
                out[start:] = [f"({' '.join(items)})"]
        else:
            out.append(t)
    return "(set-logic ALL)\n" + "\n".join(out) + "\n"
