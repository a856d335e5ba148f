"""``python -m checker.difftest``: look at the harness's specs and judge findings again.

    python -m checker.difftest show SEED           # the spec module of a soak seed
    python -m checker.difftest judge SEED          # judge it as the soak does
    python -m checker.difftest replay FINDING.json # judge a finding's spec on its environments
    python -m checker.difftest hunt N [SIG ...]    # hypothesis: N examples, shrink the first
                                                   # wrong verdict whose kind is not a SIG
"""

from __future__ import annotations

import ast
import json
import sys

from checker.difftest.environment import Env
from checker.difftest.grammar import RandomChooser, SpecTerm
from checker.difftest.oracle import Judgement, judge
from checker.difftest.render import render
from checker.difftest.soak import spec_of


def _term(text: str) -> SpecTerm:
    """A term from its ``repr`` (plain tuples, strings and numbers: read as literals)."""
    tree = ast.parse(text, mode="eval").body
    if not (isinstance(tree, ast.Call) and isinstance(tree.func, ast.Name)
            and tree.func.id == "SpecTerm" and not tree.args):
        raise SystemExit(f"not a SpecTerm: {text[:80]}")
    kw = {k.arg: ast.literal_eval(k.value) for k in tree.keywords if k.arg is not None}
    return SpecTerm(**kw)


def _print(j: Judgement) -> int:
    print(j.source)
    for p, v in j.verdicts.items():
        print(f"{p}: {v} ({j.reasons.get(p, '')})")
    for f in j.findings:
        print(f"[{f.kind}] env {f.env}, {f.prop}: {f.message}")
    for n in j.notes:
        print(f"note: {n}")
    return 1 if j.findings else 0


def main(argv: list[str]) -> int:
    if len(argv) >= 2 and argv[0] == "hunt":
        from checker.difftest.strategies import hunt  # hypothesis: a development dependency

        known = set(argv[2:])
        found = hunt(int(argv[1]), wanted=lambda f: f.soundness and f.signature() not in known)
        if found is None:
            print("nothing found")
            return 0
        return _print(found)
    if len(argv) != 2 or argv[0] not in ("show", "judge", "replay"):
        print(__doc__, file=sys.stderr)
        return 3
    cmd, arg = argv
    if cmd == "show":
        print(render(spec_of(int(arg))))
        return 0
    if cmd == "judge":
        seed = int(arg)
        return _print(judge(spec_of(seed), env_chooser=RandomChooser(f"env:{seed}"),
                            timeout=0.5))
    with open(arg) as f:
        data = json.load(f)
    j = data.get("shrunk") if data.get("shrunk") and "term" in data["shrunk"] else \
        data["judgement"]
    envs = [Env.from_json(e) for e in j.get("envs", [])]
    return _print(judge(_term(j["term"]), envs=envs, timeout=0.5))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
