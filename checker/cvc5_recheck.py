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
import time
from typing import Any

__all__ = ["available", "recheck_cvc5", "for_cvc5", "scripts_for_cvc5"]

# an SMT-LIB2 token: a comment, a string, a |quoted symbol|, a parenthesis, or an atom
_TOKEN = re.compile(r';[^\n]*|"(?:[^"]|"")*"|\|[^|]*\||[()]|[^\s()";|]+')


def available() -> bool:
    """Whether the ``cvc5`` Python package is installed."""
    return importlib.util.find_spec("cvc5") is not None


def recheck_cvc5(text: str, timeout_s: float, name: str = "certificate") -> tuple[bool, str]:
    """(holds, what cvc5 said) for a certificate whose expected answer is unsat: every
    script of :func:`scripts_for_cvc5` answers unsat, all within ``timeout_s``."""
    cvc5: Any = importlib.import_module("cvc5")  # optional and untyped: looked up at run time
    until = time.perf_counter() + timeout_s
    for script in scripts_for_cvc5(text):
        left = until - time.perf_counter()
        if left <= 0:
            return False, "cvc5 was inconclusive (TIMEOUT)"
        tm = cvc5.TermManager()
        solver = cvc5.Solver(tm)
        solver.setOption("tlimit-per", str(max(1, int(left * 1000))))
        sm = cvc5.SymbolManager(tm)
        parser = cvc5.InputParser(solver, sm)
        said: list[str] = []
        try:
            parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, script, name)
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
        if last == "sat":
            return False, "cvc5 finds the certificate satisfiable: it does not prove the property"
        if last != "unsat":
            return False, f"cvc5 was inconclusive ({last})"
    return True, "unsat"


def for_cvc5(text: str) -> str:
    """The certificate as cvc5 reads it: a logic set, one-term sums unwrapped."""
    return "(set-logic ALL)\n" + "\n".join(_commands(text)[0]) + "\n"


def scripts_for_cvc5(text: str) -> list[str]:
    """The scripts cvc5 is asked, each of which must be unsat: :func:`for_cvc5`'s, or, when
    the text asserts a defined disjunction (``(assert violation)``, the negated property
    over the alternatives), one per disjunct with only the declarations and definitions it
    reads. A disjunction is unsat iff every disjunct is, and cvc5, like z3, decides small
    ones far faster than the whole."""
    out, disjuncts = _commands(text)
    if len(out) < 2 or out[-1] != "(check-sat)" or not out[-2].startswith("(assert "):
        return [for_cvc5(text)]
    parts = disjuncts.get(out[-2][len("(assert "):-1])
    if parts is None:
        return [for_cvc5(text)]
    defined: dict[str, tuple[int, str]] = {}  # a symbol -> (its place, its command)
    for i, c in enumerate(out[:-2]):
        head = c.split(None, 2)
        if len(head) >= 2 and head[0] in ("(declare-fun", "(define-fun", "(declare-const"):
            defined[head[1]] = (i, c)
        elif c.startswith("(assert"):  # anything else asserted: not sliced
            return [for_cvc5(text)]
    scripts = []
    for d in parts:
        needed: set[str] = set()
        stack = [t for t in _SYMBOL.findall(d) if t in defined]
        while stack:
            n = stack.pop()
            if n not in needed:
                needed.add(n)
                body = defined[n][1].split(None, 2)[2]
                stack.extend(t for t in _SYMBOL.findall(body) if t in defined and t not in needed)
        cmds = [c for _, c in sorted(defined[n] for n in needed)]
        scripts.append("(set-logic ALL)\n" + "\n".join(cmds) + f"\n(assert {d})\n(check-sat)\n")
    return scripts


_SYMBOL = re.compile(r"[^\s()]+")


def _commands(text: str) -> tuple[list[str], dict[str, list[str]]]:
    """The top-level commands of ``text`` (one-term sums unwrapped), and the disjuncts of
    every 0-ary Bool defined as an ``(or ...)``."""
    tokens = [t for t in _TOKEN.findall(text) if not t.startswith(";")]
    out: list[str] = []
    # a stack of frames: the index in ``out`` where each open list starts
    opens: list[int] = []
    disjuncts: dict[str, list[str]] = {}
    last_or: tuple[int, list[str]] | None = None  # where the latest (or ...) began, its parts
    for t in tokens:
        if t == "(":
            opens.append(len(out))
            out.append(t)
        elif t == ")":
            start = opens.pop()
            items = out[start + 1:]
            if len(items) == 2 and items[0] == "+":
                out[start:] = [items[1]]
                continue
            if items and items[0] == "or":
                last_or = (start, items[1:])
            elif len(items) == 5 and items[0] == "define-fun" and items[2] == "()" and \
                    items[3] == "Bool" and last_or is not None and last_or[0] == start + 5:
                disjuncts[items[1]] = last_or[1]
            out[start:] = [f"({' '.join(items)})"]
        else:
            out.append(t)
    return out, disjuncts
