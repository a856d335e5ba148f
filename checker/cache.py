"""The verdict cache: unchanged specs reuse their verdicts, each one earned again.

One JSON file per spec, named by its :func:`checker.fingerprint.fingerprint`, holds
the spec's results and warnings and the text of every certificate and counterexample
they name. Nothing read back is trusted (the checksum only catches accidents: anyone can
recompute it), each verdict is earned again from its evidence (:mod:`checker.trust`):

* a PROVEN only if its certificate is exactly the obligation ``check`` states for that
  property, rebuilt from the spec, the spec is not vacuous, and a fresh z3 re-checks it:
  the evidence a fresh PROVEN stands on (``verify-proofs`` adds cvc5, an independent
  solver, for the stored proofs; asked here on every read it cost more than checking the
  spec afresh);
* a VIOLATED only if its counterexample is a valid trace whose header names that
  property with its kind (a deadline's own tick) and shows it broken there;
* an UNKNOWN carries no evidence, and a forged one could hide a violation: its
  property is checked afresh (only those properties), and an entry whose UNKNOWN
  comes out otherwise is refused.

The files are written to the current ``--out`` folder (the results point there). An
entry that fails any check (bad JSON, another format or version, a schema mismatch, a
checksum that does not match, another spec's entry, evidence that does not belong to
its property) is reported on stderr and ignored, so the spec is checked afresh and the
entry rebuilt.

Results that may come out differently with more time (timeouts, a crashed worker)
are never stored, nor is a spec error: the spec is checked again next time.
"""

from __future__ import annotations

import hashlib
import json
import sys
import time
from pathlib import Path, PurePosixPath
from typing import Any

import jsonschema

import frob_spec
from checker.check import CheckOptions, check_spec, checked_properties
from checker.report import result_schema, warning_schema
from checker.result import Note, Result, SpecCheck
from checker.trust import Rebuilt, recheck_both, refutation_problem
from frob_spec.atomic import write_atomically
from frob_spec.errors import FrobError
from frob_spec.properties import Spec
from frob_spec.trace import load_json, read_trace

__all__ = ["Cache", "CacheEntryError", "entry_checksum", "FORMAT", "VERSION"]

FORMAT = "frob-check-cache"
VERSION = 3  # 2: entries carry a checksum; 3: and the spec's warnings
_TRANSIENT = ("timeout", "inconclusive", "could not show")  # reasons more time may change


class CacheEntryError(FrobError):
    """A cache entry that cannot be trusted (it is ignored and rebuilt)."""


class Cache:
    """Verdicts by fingerprint in ``folder`` (created when first written)."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def entry_path(self, fingerprint: str) -> Path:
        return self.folder / f"{fingerprint}.json"

    def lookup(self, spec: Spec, module: str, fingerprint: str,
               opts: CheckOptions) -> SpecCheck | None:
        """The spec's check re-earned from its entry, or ``None`` (no usable entry).

        A corrupt entry is reported on stderr and treated as missing."""
        path = self.entry_path(fingerprint)
        if not path.exists():
            return None
        try:
            return _restore(path, spec, module, fingerprint, opts)
        except CacheEntryError as e:
            print(f"warning: ignoring cache entry {path}: {e.message}; checking "
                  f"{module} {spec.name} afresh", file=sys.stderr)
            return None

    def store(self, spec: Spec, module: str, fingerprint: str, checked: SpecCheck,
              opts: CheckOptions) -> bool:
        """Keep ``checked`` (with the files its results name, read from ``opts.out``) for
        ``fingerprint``; False if it is not to be cached (see the module doc)."""
        results = checked.results
        if checked.error is not None or any(_transient(r) for r in results):
            return False
        files: dict[str, str] = {}
        stored = []
        for r in results:
            d = r.to_json()
            for key in ("certificate", "counterexample"):
                if d[key] is None:
                    continue
                try:
                    rel = Path(d[key]).relative_to(opts.out).as_posix()
                    files[rel] = Path(d[key]).read_text()
                except (ValueError, OSError):
                    return False  # a file outside --out or gone: nothing to cache
                d[key] = rel
            d["seconds"] = r.seconds
            stored.append(d)
        entry: dict[str, Any] = {
            "format": FORMAT, "version": VERSION, "tool_version": frob_spec.__version__,
            "fingerprint": fingerprint, "module": module, "spec": spec.name,
            "file": spec.loc.file, "results": stored, "files": files,
            "warnings": [w.to_json() for w in checked.warnings]}
        entry["checksum"] = entry_checksum(entry)
        try:
            write_atomically(self.entry_path(fingerprint),
                             json.dumps(entry, indent=1, sort_keys=True) + "\n")
        except OSError as e:  # a cache that cannot be written only costs time next run
            print(f"warning: cannot write the cache entry {self.entry_path(fingerprint)}: "
                  f"{e.strerror or e}; the verdicts are not cached", file=sys.stderr)
            return False
        return True


def entry_checksum(entry: dict[str, Any]) -> str:
    """What a damaged entry that still parses (a changed reason or line) is caught by."""
    body = {k: v for k, v in entry.items() if k != "checksum"}
    return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()


def _transient(r: Result) -> bool:
    if r.engine == "worker":
        return True
    return r.verdict == "UNKNOWN" and any(w in r.reason for w in _TRANSIENT)


def _restore(path: Path, spec: Spec, module: str, fingerprint: str,
             opts: CheckOptions) -> SpecCheck:
    try:
        entry = load_json(path.read_bytes())  # too deep, NaN, a key twice: damaged
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise CacheEntryError(f"not readable JSON ({e})") from None
    if not isinstance(entry, dict):
        raise CacheEntryError("not a JSON object")
    if entry.get("format") != FORMAT or entry.get("version") != VERSION:
        raise CacheEntryError(f"not a {FORMAT} version {VERSION} entry")
    if entry.get("tool_version") != frob_spec.__version__:
        raise CacheEntryError(f"written by version {entry.get('tool_version')!r}")
    if entry.get("checksum") != entry_checksum(entry):
        raise CacheEntryError("its checksum does not match its content (it was damaged)")
    if (entry.get("fingerprint"), entry.get("module"), entry.get("spec")) != (
            fingerprint, module, spec.name):
        raise CacheEntryError(f"it is the entry of {entry.get('module')!r} "
                              f"{entry.get('spec')!r} (fingerprint {entry.get('fingerprint')!r})")
    results, files, old_file = entry.get("results"), entry.get("files"), entry.get("file")
    warnings = entry.get("warnings")
    if not isinstance(results, list) or not isinstance(files, dict) or not isinstance(
            old_file, str) or not isinstance(warnings, list):
        raise CacheEntryError("results, files, file or warnings missing or of the wrong type")
    errors = [e for r in results for e in jsonschema.Draft202012Validator(result_schema())
              .iter_errors(r)]
    errors += [e for w in warnings for e in jsonschema.Draft202012Validator(warning_schema())
               .iter_errors(w)]
    if errors:
        raise CacheEntryError(f"a result or warning does not match the report schema: "
                              f"{errors[0].message}")
    got = [(r["property"], r["kind"]) for r in results]
    if got != [(name, kind) for name, kind, _ in checked_properties(spec)]:
        raise CacheEntryError("its properties are not the spec's")
    rebuilt = Rebuilt(spec, opts.dt) if any(r["verdict"] == "PROVEN" for r in results) \
        else None
    earned = [_earn(r, files, old_file, spec, module, fingerprint, opts, rebuilt)
              for r in results]
    unknown = [r.property for r in earned if r.verdict == "UNKNOWN"]
    if unknown:  # no evidence to match: checked afresh, and they must come out the same
        fresh = {r.property: r for r in check_spec(spec, module, opts, only=unknown)}
        for name in unknown:
            if fresh[name].verdict != "UNKNOWN":
                raise CacheEntryError(f"it says {name!r} is UNKNOWN, but checked afresh it is "
                                      f"{fresh[name].verdict}")
        earned = [fresh.get(r.property, r) if r.verdict == "UNKNOWN" else r for r in earned]
    moved = _moved(old_file, spec.loc.file)  # the lines are the fingerprint's, the folder not
    return SpecCheck(module, spec.name, spec.loc.to_json(), earned,
                     [Note(w["message"], moved(w["source"])) for w in warnings])


def _earn(d: dict[str, Any], files: dict[str, Any], old_file: str, spec: Spec, module: str,
          fingerprint: str, opts: CheckOptions, rebuilt: Rebuilt | None) -> Result:
    """One stored result, its files written to ``opts.out`` and checked again."""
    t0 = time.perf_counter()
    paths: dict[str, str | None] = {}
    for key in ("certificate", "counterexample"):
        rel = d[key]
        if rel is None:
            paths[key] = None
            continue
        text = files.get(rel)
        p = PurePosixPath(rel)
        if not isinstance(text, str) or p.is_absolute() or ".." in p.parts:
            raise CacheEntryError(f"{key} {rel!r} of {d['property']!r} is missing or unsafe")
        out = opts.out / Path(*p.parts)
        if key == "certificate" and d["verdict"] == "PROVEN":
            assert rebuilt is not None  # built for every entry with a PROVEN
            wrong = rebuilt.problems(d["property"], d["kind"], text, opts.timeout)
            if wrong:
                raise CacheEntryError(f"the certificate of {d['property']!r} is not its own: "
                                      f"{wrong[0]}")
            rc = recheck_both(text, opts.timeout, cvc5=False, name=rel)
            if not rc.ok:
                raise CacheEntryError(f"the certificate of {d['property']!r} does not "
                                      f"re-check: {'; '.join(rc.problems())}")
        write_atomically(out, text)
        if key == "counterexample":
            try:
                trace = read_trace(out)
            except FrobError as e:
                raise CacheEntryError(f"the counterexample of {d['property']!r} is not a "
                                      f"valid trace: {e.message}") from None
            refutes = trace.header.get("counterexample")
            if not isinstance(refutes, dict) or refutes.get("property") != d["property"] \
                    or refutes.get("kind") != d["kind"]:
                said = refutes.get("property") if isinstance(refutes, dict) else None
                raise CacheEntryError(f"the counterexample of {d['property']!r} refutes "
                                      f"{said!r}")
            if trace.header.get("dt") != opts.dt:
                raise CacheEntryError(f"the counterexample of {d['property']!r} runs at dt = "
                                      f"{trace.header.get('dt')!r}, not {opts.dt:g}")
            why = refutation_problem(spec, refutes, trace.ticks, opts.dt)
            if why is not None:
                raise CacheEntryError(f"the counterexample of {d['property']!r} is not one: "
                                      f"{why}")
        paths[key] = str(out)
    if d["verdict"] == "VIOLATED" and paths["counterexample"] is None:
        raise CacheEntryError(f"VIOLATED {d['property']!r} has no counterexample")
    moved = _moved(old_file, spec.loc.file)  # the lines are the fingerprint's, the folder not
    details = dict(moved(d.get("details", {})))
    details["cache"] = {"fingerprint": fingerprint, "seconds": d["seconds"]}
    return Result(module, spec.name, d["property"], d["kind"], d["verdict"], d["reason"],
                  time.perf_counter() - t0, moved(d["source"]),
                  engine=f"cache+{d.get('engine', '')}",
                  certificate=paths["certificate"], counterexample=paths["counterexample"],
                  details=details)


def _moved(old: str, new: str) -> Any:
    def fix(x: Any) -> Any:
        if x == old:
            return new
        if isinstance(x, dict):
            return {k: fix(v) for k, v in x.items()}
        if isinstance(x, list):
            return [fix(v) for v in x]
        return x
    return fix
