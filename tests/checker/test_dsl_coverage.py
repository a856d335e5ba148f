"""The differential harness covers the whole DSL: every public name of ``frob_spec`` is
written by its grammar (it appears in the spec modules it draws) or is excluded here with
the reason. A new public construct fails this test until the grammar draws it."""

from __future__ import annotations

import ast
import functools

import frob_spec
from checker.difftest.render import render
from checker.difftest.soak import spec_of

SEEDS = range(600)

EXCLUDED = {
    # type names: what the constructors return, never written in a spec
    "Behavior": "the type of behaviors",
    "Event": "the type of events",
    "Effector": "the type of effectors (the grammar writes WHEELS, SPEED ...)",
    "Stimulus": "the type with_priority returns (the grammar uses .controller / .value)",
    "Situation": "the type situation returns (the grammar adds two of them with +)",
    "Spec": "the type spec returns",
    # a constant of the evaluator's own
    "NO_EVENT": "the evaluator's marker of no occurrence; a spec never writes it",
    # the reference semantics and its drivers: the harness runs specs with them
    "Evaluator": "the reference evaluator the oracle runs every spec in",
    "Step": "what the evaluator gives per tick (the oracle reads it)",
    "ActiveTask": "part of a Step",
    "Conflict": "part of a Step",
    "ConflictError": "raised only under conflict_policy='error'; the oracle runs 'first'",
    "Scripted": "a driver of scripted streams (I/O of tests), not a spec construct",
    "sample": "a driver of scripted streams (I/O of tests), not a spec construct",
    "run": "a driver of scripted streams (I/O of tests), not a spec construct",
    "Requirements": "what requirements() returns",
    "requirements": "exploration of a task's needs; the oracle and the checker call it",
    # errors: raised at a spec, never written in one
    "FrobError": "an error class", "SpecError": "an error class",
    "SpecTypeError": "an error class", "ClockError": "an error class",
    "CapabilityError": "an error class", "EffectorDeclarationError": "an error class",
    "SymbolicBranchError": "an error class",
    "InstantaneousLoopError": "an error class (the oracle judges timelocks by it)",
    "TraceError": "an error class",
    "__version__": "the package version",
    "Declared": "the type declared() returns",
    "ContractBreak": "what the evaluator records of a broken declared contract (the oracle "
                     "reads it)",
}


@functools.cache
def _written() -> frozenset[str]:
    """The public names the drawn spec modules use (as names in the code, not imports)."""
    public = set(frob_spec.__all__)
    out: set[str] = set()
    for seed in SEEDS:
        tree = ast.parse(render(spec_of(seed)))
        out |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id in public}
    return frozenset(out)


def test_every_public_name_is_drawn_by_the_grammar_or_excluded_with_a_reason() -> None:
    written = _written()
    missing = sorted(set(frob_spec.__all__) - written - set(EXCLUDED))
    assert not missing, f"public names the differential grammar never draws: {missing}"


def test_the_exclusions_are_public_names_the_grammar_does_not_draw() -> None:
    assert set(EXCLUDED) <= set(frob_spec.__all__)
    assert not set(EXCLUDED) & _written(), "drawn after all: drop them from EXCLUDED"
    assert all(reason.strip() for reason in EXCLUDED.values())


def test_every_assumption_and_property_kind_is_drawn() -> None:
    from frob_spec.properties import Assumption, Property

    assumptions = {a[0] for seed in SEEDS for a in spec_of(seed).assumptions}
    properties = {"never" if p[0] == "never_" else p[0]
                  for seed in SEEDS for p in spec_of(seed).properties}
    assert {c.kind for c in Assumption.__subclasses__()} <= assumptions
    assert {c.kind for c in Property.__subclasses__()} <= properties
