"""Checking many specs: in this process or in parallel worker processes.

Specs are Python code and do not pickle, so a worker loads the spec file
itself and checks the one spec it was given by name; results (plain data)
come back and are put in spec order, so ``--jobs`` never changes the report.

A spec error costs only that spec: it is its :class:`~checker.result.SpecCheck`'s one
``ERROR`` result, and a file that does not import is one ``ERROR`` result for the file
(:func:`check_files`); the other specs are checked and reported as usual.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from checker.cache import Cache
from checker.check import CheckOptions, check, checked_properties, wall_budget
from checker.contracts import preload
from checker.expected import Expected, Mismatch
from checker.result import Result, SpecCheck, failed
from checker.worker_pool import Outcome, run_jobs
from frob_spec.errors import FrobError
from frob_spec.limits import StageTimeout, time_limit
from frob_spec.loader import LoadFailure, SpecModule, find_spec, load_path
from frob_spec.properties import Spec
from frob_spec.source import SourceLoc
from frob_spec.validation import validate_spec

__all__ = ["check_modules", "check_files", "Mismatch", "compare_expected"]


def _one(path: str, name: str, opts: CheckOptions, cache: str | None) -> SpecCheck:
    os.environ.setdefault("PYTHONHASHSEED", "0")
    # whatever a solver prints from C++ (assertion messages) must not mix into the report:
    # results travel back by pipe, so the worker's own stdout can go
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    m = load_path(Path(path))
    return _checked(m.name, find_spec(m, name), opts, None if cache is None else Cache(Path(cache)))


def _checked(module: str, s: Spec, opts: CheckOptions, cache: Cache | None) -> SpecCheck:
    """The check of spec ``s``: with ``cache``, its stored verdicts re-earned if it is
    unchanged, else checked afresh and stored (in a worker, the look-up's re-check runs in
    parallel and a crash in it is the worker's)."""
    if cache is None:
        return check(s, module, opts)
    from checker.fingerprint import fingerprint

    try:
        # first: a stored verdict must never stand for a spec now refused (validating
        # explores the task: bounded, as the lowering is)
        with time_limit(opts.timeout, stage="lowering"):
            validate_spec(s)
        print_ = fingerprint(s, opts)
    except StageTimeout:
        return check(s, module, opts)  # it ran out of time: checked (UNKNOWN), never cached
    except FrobError as e:
        return failed(module, s.name, s.loc, e)
    hit = cache.lookup(s, module, print_, opts)
    if hit is not None:
        return hit
    res = check(s, module, opts)
    cache.store(s, module, print_, res, opts)
    return res


def check_files(items: list[SpecModule | LoadFailure], opts: CheckOptions, jobs: int = 1,
                progress: bool = False, cache: Cache | None = None) -> list[SpecCheck]:
    """:func:`check_modules` of the modules among ``items`` (from
    :func:`frob_spec.loader.load_each`), each file that failed to import one ``ERROR``
    check in its place."""
    modules = [m for m in items if isinstance(m, SpecModule)]
    checks = iter(check_modules(modules, opts, jobs, progress, cache))
    out: list[SpecCheck] = []
    for item in items:
        if isinstance(item, LoadFailure):
            out.append(failed(item.name, "", SourceLoc(str(item.path), 0), item.error))
        else:
            out.extend(next(checks) for _ in item.specs)
    return out


def check_modules(modules: list[SpecModule], opts: CheckOptions, jobs: int = 1,
                  progress: bool = False, cache: Cache | None = None) -> list[SpecCheck]:
    """The check of every spec of ``modules``, in spec order. With ``cache`` (a
    :class:`checker.cache.Cache`), unchanged specs reuse their re-checked verdicts:
    entries are looked up here, only the misses are checked (in the pool with ``jobs``)."""
    specs = [(m, s) for m in modules for s in m.specs]
    done = _check(specs, list(range(len(specs))), opts, jobs, progress, cache)
    return [done[i] for i in range(len(specs))]


def _check(specs: list[tuple[SpecModule, Spec]], todo: list[int], opts: CheckOptions,
           jobs: int, progress: bool, cache: Cache | None) -> dict[int, SpecCheck]:
    """The checks of the specs at the indices ``todo`` (:func:`_checked`)."""
    done: dict[int, SpecCheck] = {}
    if jobs <= 1 or len(todo) <= 1:
        for n, i in enumerate(todo, 1):
            m, s = specs[i]
            if progress:
                print(f"[{n}/{len(todo)}] {m.name} {s.name}", flush=True, file=sys.stderr)
            done[i] = _checked(m.name, s, opts, cache)
        return done
    def budget(n: int) -> float:
        return wall_budget(specs[todo[n]][1], opts)

    ended = 0

    def finished(n: int, o: Outcome) -> None:
        nonlocal ended
        ended += 1
        if progress:
            print(f"[{ended}/{len(todo)}] done", flush=True, file=sys.stderr)

    folder = None if cache is None else str(cache.folder)
    preload()  # forked workers share the import instead of each paying it
    outcomes = run_jobs(_one, [(str(specs[i][0].path), specs[i][1].name, opts, folder)
                               for i in todo], jobs, budget, finished)
    for i, o in zip(todo, outcomes, strict=True):
        if isinstance(o.error, FrobError):
            raise o.error
        if o.value is not None:
            done[i] = o.value
        elif o.error is not None:
            done[i] = _crashed(*specs[i], f"{type(o.error).__name__}: {o.error}")
        else:  # past its budget, or dead: contained, UNKNOWN
            done[i] = _crashed(*specs[i], o.stopped or "no answer")
    return done


def _crashed(m: SpecModule, s: Spec, what: str) -> SpecCheck:
    why = f"the checking process failed ({what}); nothing is claimed"
    return SpecCheck(m.name, s.name, s.loc.to_json(), [
        Result(m.name, s.name, name, kind, "UNKNOWN", why, 0.0, s.loc.to_json(), engine="worker")
        for name, kind, _ in checked_properties(s)])


def compare_expected(modules: list[SpecModule], checks: list[SpecCheck]) -> list[Mismatch]:
    """Where the verdicts differ from the modules' recorded ``EXPECTED`` ones
    (:meth:`checker.expected.Expected.mismatches`)."""
    return Expected.of(modules).mismatches(checks)
