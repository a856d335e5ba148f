"""The differential harness: random specs over the whole DSL, checked and run.

:mod:`~checker.difftest.grammar` draws specs as plain data terms,
:mod:`~checker.difftest.render` turns them into spec modules,
:mod:`~checker.difftest.environment` draws the environments they run in,
:mod:`~checker.difftest.oracle` checks a spec, runs it and reports every disagreement
between a verdict and the reference evaluator, and :mod:`~checker.difftest.shrink` makes a
failing term small. :mod:`~checker.difftest.strategies` (which needs hypothesis, a
development dependency) gives the same grammar as hypothesis strategies.
"""

from checker.difftest.environment import Env, break_env, draw_env
from checker.difftest.grammar import BOUND, DT, Chooser, RandomChooser, SpecTerm, draw_spec
from checker.difftest.oracle import SOUNDNESS, Finding, Judgement, Run, judge, run_env
from checker.difftest.render import build, render

__all__ = [
    "BOUND", "DT", "Chooser", "RandomChooser", "SpecTerm", "draw_spec",
    "render", "build",
    "Env", "draw_env", "break_env",
    "Finding", "Judgement", "Run", "judge", "run_env", "SOUNDNESS",
]
