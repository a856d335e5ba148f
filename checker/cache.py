"""The verdict cache: unchanged specs reuse their verdicts, each one earned again.

One JSON file per spec, named by its :func:`checker.fingerprint.fingerprint`, holds
the spec's results and the text of every certificate and counterexample they name.
Nothing read back is trusted: on a hit every PROVEN result's certificate is
re-checked by a fresh solver and every counterexample is read back as a trace,
both are written to the current ``--out`` folder (the results point there), and
an entry that fails any check (bad JSON, another format or version, a schema
mismatch, a checksum that does not match, another spec's entry, a certificate that
does not re-check) is reported on stderr and ignored, so the spec is checked afresh
and the entry rebuilt.

Results that may come out differently with more time (timeouts, a crashed worker)
are never stored: the spec is checked again next time.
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
from checker.certificate import recheck
from checker.check import CheckOptions
from checker.report import load_schema
from checker.result import Result
from frob_spec.atomic import write_atomically
from frob_spec.errors import FrobError
from frob_spec.properties import Spec
from frob_spec.trace import load_json, read_trace

__all__ = ["Cache", "CacheEntryError", "entry_checksum", "FORMAT", "VERSION"]

FORMAT = "frob-check-cache"
VERSION = 2  # 2: entries carry a checksum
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
               opts: CheckOptions) -> list[Result] | None:
        """The spec's results re-earned from its entry, or ``None`` (no usable entry).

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

    def store(self, spec: Spec, module: str, fingerprint: str, results: list[Result],
              opts: CheckOptions) -> bool:
        """Keep ``results`` (with the files they name, read from ``opts.out``) for
        ``fingerprint``; False if they are not to be cached (see the module doc)."""
        if any(_transient(r) for r in results):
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
            "file": spec.loc.file, "results": stored, "files": files}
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


def _expected(spec: Spec) -> list[tuple[str, str]]:
    """The (name, kind) of every result :func:`checker.check.check_spec` gives, in order."""
    return ([("no effector conflict", "conflict"), ("no deadlock", "deadlock"),
             ("no timelock", "timelock")] + [(p.name, p.kind) for p in spec.properties])


def _restore(path: Path, spec: Spec, module: str, fingerprint: str,
             opts: CheckOptions) -> list[Result]:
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
    if not isinstance(results, list) or not isinstance(files, dict) or not isinstance(old_file,
                                                                                      str):
        raise CacheEntryError("results, files or file missing or of the wrong type")
    item_schema = load_schema()["properties"]["results"]["items"]
    errors = [e for r in results for e in jsonschema.Draft202012Validator(item_schema)
              .iter_errors(r)]
    if errors:
        raise CacheEntryError(f"a result does not match the report schema: {errors[0].message}")
    got = [(r["property"], r["kind"]) for r in results]
    if got != _expected(spec):
        raise CacheEntryError("its properties are not the spec's")
    return [_earn(r, files, old_file, spec, module, fingerprint, opts) for r in results]


def _earn(d: dict[str, Any], files: dict[str, Any], old_file: str, spec: Spec, module: str,
          fingerprint: str, opts: CheckOptions) -> Result:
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
            if not text.startswith(f"; {spec.name}: "):
                raise CacheEntryError(f"the certificate of {d['property']!r} is another "
                                      "spec's")
            ok, said = recheck(text, opts.timeout)
            if not ok:
                raise CacheEntryError(f"the certificate of {d['property']!r} does not "
                                      f"re-check: {said}")
        write_atomically(out, text)
        if key == "counterexample":
            try:
                trace = read_trace(out)
            except FrobError as e:
                raise CacheEntryError(f"the counterexample of {d['property']!r} is not a "
                                      f"valid trace: {e.message}") from None
            refutes = trace.header.get("refutes")
            if isinstance(refutes, dict) and refutes.get("property") != d["property"]:
                raise CacheEntryError(f"the counterexample of {d['property']!r} refutes "
                                      f"{refutes.get('property')!r}")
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
