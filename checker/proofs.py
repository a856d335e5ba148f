"""``frob-check prove`` and ``frob-check verify-proofs``: a folder of checked proofs.

``prove PATH... --write proofs/`` checks the specs and stores the certificate of
every PROVEN property as ``<tool version>/<fingerprint>/<property>.smt2`` with a
manifest (``manifest.json``) naming, for each spec, its module, spec file (relative
to the working folder), name, fingerprint (:mod:`checker.fingerprint`), tool
version and tick, and for each certificate its property, kind, file and SHA-256.
Certificates of specs no longer checked are removed.

``verify-proofs proofs/`` trusts none of it: each spec is loaded from its file and
its fingerprint recomputed, and every certificate must be exactly the obligation that
``check`` states for its property now, rebuilt from the spec as ``check`` lowers it
(:class:`checker.trust.Rebuilt`: a certificate of another property, of a property
``check`` does not prove, or of a vacuous spec is refused), and is then re-checked by
a fresh Z3 and, when the ``cvc5`` package is installed, by cvc5 too. A certificate
that is not the rebuilt obligation, does not re-check or differs from its recorded
hash, and a spec whose file is gone or whose fingerprint changed (it is *stale*: prove
it again) are errors. The manifest is data: a spec file it names is imported only inside
the working folder (:mod:`frob_spec.import_policy`), so run ``verify-proofs`` in the
project's folder. Exit 0 when all is verified, 1 on any error, 3 for a folder that
cannot be read as one (a missing or malformed manifest, one naming a spec file outside
the working folder, a certificate file that cannot be read or is another spec's).
``prove`` refuses a path that holds no spec (exit 3) rather than write a folder of
nothing and remove the certificates it held.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import importlib.resources
import json
import os
import re
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any

import jsonschema

import frob_spec
from checker.exits import Exit, worst
from frob_spec.errors import FrobError
from frob_spec.source import SourceLoc
from frob_spec.trace import load_json

__all__ = ["add_parser", "ProofsError", "write_proofs", "load_manifest", "verify_proofs",
           "Verification", "MANIFEST"]

MANIFEST = "manifest.json"
FORMAT = "frob-proofs"
VERSION = 1
_KEEP = {MANIFEST, "README.md"}  # what a rewrite of the folder leaves alone


class ProofsError(FrobError):
    """A proofs folder that cannot be read as one (exit code 3)."""


def add_parser(sub: Any) -> None:
    """The ``prove`` and ``verify-proofs`` subcommands."""
    from checker.cli import add_cache_arguments

    p = sub.add_parser("prove", help="check specs and store their certificates in a folder",
                       description="Check the specs and store the certificate of every "
                                   "PROVEN property, keyed by the spec's fingerprint and the "
                                   "tool version, with a manifest; certificates of specs no "
                                   "longer given are removed.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="spec files or folders")
    p.add_argument("--write", metavar="DIR", default="proofs",
                   help="the proofs folder (default: proofs)")
    p.add_argument("--timeout", metavar="S", type=float, default=30.0,
                   help="seconds per solver call (default 30)")
    p.add_argument("--dt", metavar="S", type=float, default=0.01,
                   help="the tick the specs run at (default 0.01 s)")
    p.add_argument("--jobs", metavar="N", type=int, default=min(4, os.cpu_count() or 1),
                   help="check specs in N worker processes (default: cores, at most 4)")
    add_cache_arguments(p)
    p.set_defaults(run=_cmd_prove)
    v = sub.add_parser("verify-proofs", help="re-check a proofs folder with z3 (and cvc5)",
                       description="Re-check every certificate of a proofs folder with a fresh "
                                   "Z3, and with cvc5 when it is installed, and report stale "
                                   "entries whose spec changed. Exit 0 all verified, 1 a "
                                   "certificate failed or is stale, 3 a malformed folder.")
    v.add_argument("folder", nargs="?", default="proofs", metavar="DIR",
                   help="the proofs folder (default: proofs)")
    v.add_argument("--timeout", metavar="S", type=float, default=60.0,
                   help="seconds per certificate and solver (default 60)")
    v.add_argument("--no-cvc5", action="store_true", help="re-check with z3 only")
    v.set_defaults(run=_cmd_verify)


# -- prove --------------------------------------------------------------------------------------

def _cmd_prove(args: argparse.Namespace) -> int:
    from checker.batch import check_modules
    from checker.cli import cache_of, check_options, no_specs, print_no_specs, print_spec_errors
    from checker.result import results_of
    from frob_spec.loader import load_paths
    from frob_spec.stdio import refuse_folder

    given = check_options(args, Path("."))  # refuses bad values before anything is loaded
    refuse_folder("--write", args.write)
    modules = load_paths(args.paths)
    if print_no_specs(no_specs(args.paths, modules)):  # a typo must not empty proofs/
        print(f"{args.write}: not written: nothing to prove at the path(s) above",
              file=sys.stderr)
        return Exit.ERROR
    with tempfile.TemporaryDirectory(prefix="frob-prove-") as out:
        opts = dataclasses.replace(given, out=Path(out))
        checks = check_modules(modules, opts, args.jobs, progress=sys.stderr.isatty(),
                               cache=cache_of(args))
        if print_spec_errors(checks):  # proofs of a folder with a wrong spec are not written
            print(f"{args.write}: not written: fix the spec error(s) above first",
                  file=sys.stderr)
            return Exit.ERROR
        manifest = write_proofs(Path(args.write), modules, results_of(checks), opts)
    n = sum(len(s["properties"]) for s in manifest["specs"])
    left = sum(len(s["not_proven"]) for s in manifest["specs"])
    print(f"{args.write}: {n} certificate(s) of {len(manifest['specs'])} spec(s)"
          + (f"; {left} not proven (nothing stored for those)" if left else ""))
    return Exit.OK


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", s).strip("_.") or "property"


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _rel_file(path: Path) -> str:
    try:
        return path.resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(path.resolve())


def write_proofs(folder: Path, modules: list[Any], results: list[Any],
                 opts: Any) -> dict[str, Any]:
    """Store the PROVEN results' certificates of ``modules`` in ``folder``; the manifest."""
    from checker.fingerprint import fingerprint
    from frob_spec.atomic import write_atomically

    by_spec: dict[tuple[str, str], list[Any]] = {}
    for r in results:
        by_spec.setdefault((r.spec, r.task), []).append(r)
    specs: list[dict[str, Any]] = []
    wanted: set[Path] = set()
    version = frob_spec.__version__
    for m in modules:
        for s in m.specs:
            fp = fingerprint(s, opts)
            props, not_proven, used = [], [], set()
            for r in by_spec.get((m.name, s.name), []):
                if r.verdict != "PROVEN" or r.certificate is None:
                    not_proven.append({"name": r.property, "kind": r.kind,
                                       "verdict": r.verdict})
                    continue
                name = _slug(r.property)
                while name in used:  # two names with one slug
                    name += "_"
                used.add(name)
                rel = f"{version}/{fp}/{name}.smt2"
                text = Path(r.certificate).read_text()
                write_atomically(folder / rel, text)
                wanted.add((folder / rel).resolve())
                props.append({"name": r.property, "kind": r.kind, "certificate": rel,
                              "sha256": _sha(text)})
            specs.append({"module": m.name, "file": _rel_file(Path(s.loc.file)), "spec": s.name,
                          "fingerprint": fp, "tool_version": version, "dt": opts.dt,
                          "properties": props, "not_proven": not_proven})
    specs.sort(key=lambda d: (d["module"], d["spec"]))
    manifest = {"format": FORMAT, "version": VERSION, "tool_version": version, "specs": specs}
    write_atomically(folder / MANIFEST, json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    _remove_unlisted(folder, wanted)
    return manifest


def _remove_unlisted(folder: Path, wanted: set[Path]) -> None:
    """Delete certificates no spec of the new manifest names, and emptied folders."""
    for root, dirs, files in os.walk(folder, topdown=False):
        for f in files:
            p = Path(root, f)
            if f.endswith(".smt2") and p.resolve() not in wanted:
                p.unlink()
        for d in dirs:
            q = Path(root, d)
            if not any(q.iterdir()):
                q.rmdir()


# -- verify -------------------------------------------------------------------------------------

@dataclass
class Verification:
    """What ``verify-proofs`` found for one certificate, or for a spec (``property`` None)."""

    module: str
    spec: str
    property: str | None
    ok: bool
    z3: str = ""
    cvc5: str = ""
    problems: tuple[str, ...] = ()
    z3_seconds: float = 0.0
    cvc5_seconds: float = 0.0
    bad_file: str | None = None  # a certificate file that cannot be one of this spec (exit 3)


def load_manifest(folder: Path) -> dict[str, Any]:
    """The manifest of ``folder``, checked against its schema; :class:`ProofsError` if not."""
    path = folder / MANIFEST
    loc = SourceLoc(str(path), 0)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ProofsError(f"{folder} is not a proofs folder: it has no {MANIFEST}", loc,
                          "write one with: frob-check prove examples/ --write "
                          f"{folder}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ProofsError(f"cannot read the manifest: {e}", loc) from None
    try:
        data = load_json(text)
    except ValueError as e:
        raise ProofsError(f"the manifest is not valid JSON ({e})",
                          SourceLoc(str(path), getattr(e, "lineno", 0)),
                          "write it again with frob-check prove") from None
    schema = json.loads(importlib.resources.files("checker").joinpath(
        "schemas/proofs-manifest-v1.schema.json").read_text())
    err = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema)
                                           .iter_errors(data))
    if err is not None:
        where = "/".join(str(p) for p in err.absolute_path) or "the top level"
        raise ProofsError(f"the manifest is malformed at {where}: {err.message}", loc,
                          "write it again with frob-check prove")
    for entry in data["specs"]:
        for p in entry["properties"]:
            parts = PurePosixPath(p["certificate"]).parts
            if ".." in parts:
                raise ProofsError(f"the manifest names a certificate outside the folder: "
                                  f"{p['certificate']!r}", loc)
    return data  # type: ignore[no-any-return]


def verify_proofs(folder: Path, timeout_s: float = 60.0, use_cvc5: bool = True
                  ) -> list[Verification]:
    """Every certificate and spec of ``folder`` checked again (see the module doc)."""
    from checker.check import CheckOptions
    from checker.fingerprint import fingerprint
    from checker.trust import Rebuilt, recheck_both
    from frob_spec.errors import SpecError
    from frob_spec.import_policy import load_named_spec, refuse_outside
    from frob_spec.loader import find_spec

    manifest = load_manifest(folder)
    for e in manifest["specs"]:  # before anything is imported: none, then, if one is foreign
        refuse_outside(e["file"], str(folder / MANIFEST), option=None)
    out: list[Verification] = []
    for e in manifest["specs"]:
        stale: list[str] = []
        rebuilt: Rebuilt | None = None
        if e["tool_version"] != frob_spec.__version__:
            stale.append(f"proven with version {e['tool_version']}, this is "
                         f"{frob_spec.__version__}")
        spec_file = Path(e["file"])
        if not spec_file.exists():
            stale.append(f"its spec file {e['file']} is gone")
        else:
            try:
                m = load_named_spec(e["file"], str(folder / MANIFEST), option=None)
            except FrobError as err:
                stale.append(f"its spec file no longer loads: {err.message}")
            else:
                try:
                    s = find_spec(m, e["spec"])
                except SpecError as err:
                    stale.append(f"{err.message} any more")
                else:
                    if fingerprint(s, CheckOptions(dt=e["dt"])) != e["fingerprint"]:
                        stale.append("the spec or the checker changed since it was proven "
                                     "(its fingerprint differs)")
                    rebuilt = Rebuilt(s, e["dt"])
        out.append(Verification(e["module"], e["spec"], None, not stale,
                                problems=tuple(f"STALE: {p}" for p in stale)))
        for p in e["properties"]:
            problems: list[str] = []
            path = folder / p["certificate"]
            try:
                text = path.read_text()
            except (OSError, UnicodeDecodeError) as err:
                why = f"cannot read {path}: {err}"
                out.append(Verification(e["module"], e["spec"], p["name"], False,
                                        problems=(why,), bad_file=why))
                continue
            if _sha(text) != p["sha256"]:
                problems.append(f"{path} is not the certificate the manifest recorded (its "
                                "SHA-256 differs)")
            first = text.split("\n", 1)[0]
            foreign = None
            if not first.startswith(f"; {e['spec']}: "):
                said = first[2:].split(":", 1)[0] if first.startswith("; ") else first[:40]
                foreign = f"{path} is a certificate of {said!r}, not of {e['spec']!r}"
                problems.append(foreign)
            if rebuilt is None:
                problems.append("its spec cannot be loaded, so the certificate cannot be "
                                "matched with the obligation check states")
            elif foreign is None:
                problems += rebuilt.problems(p["name"], p["kind"], text, timeout_s)
            rc = recheck_both(text, timeout_s, use_cvc5, str(path))
            problems += rc.problems()
            out.append(Verification(e["module"], e["spec"], p["name"], not problems,
                                    rc.z3_said if rc.z3_ok else "FAILED",
                                    rc.cvc5_said if rc.cvc5_ok else "FAILED", tuple(problems),
                                    rc.z3_seconds, rc.cvc5_seconds, foreign))
    return out


def _cmd_verify(args: argparse.Namespace) -> int:
    from checker.cvc5_recheck import available

    if not args.timeout > 0:
        raise FrobError("--timeout must be a positive number of seconds")
    folder = Path(args.folder)
    t0 = time.perf_counter()
    found = verify_proofs(folder, args.timeout, use_cvc5=not args.no_cvc5)
    for v in found:
        if v.property is None:
            if not v.ok:
                print(f"STALE   {v.module} {v.spec}")
        else:
            print(f"{'OK     ' if v.ok else 'FAILED '} {v.module} {v.spec} / {v.property}: "
                  f"z3 {v.z3} / cvc5 {v.cvc5}")
        for p in v.problems:
            print(f"    {p}")
    certs = [v for v in found if v.property is not None]
    bad = [v for v in found if not v.ok]
    z3_s = sum(v.z3_seconds for v in certs)
    cvc5_s = sum(v.cvc5_seconds for v in certs)
    solvers = "z3" + (" and cvc5" if not args.no_cvc5 and available() else "")
    print(f"{len(certs) - sum(1 for v in certs if not v.ok)} of {len(certs)} certificate(s) "
          f"verified by {solvers}; {sum(1 for v in found if v.property is None and not v.ok)} "
          f"stale spec(s); z3 {z3_s:.2f} s, cvc5 {cvc5_s:.2f} s, "
          f"total {time.perf_counter() - t0:.2f} s")
    if not args.no_cvc5 and not available():
        print("note: cvc5 is not installed (pip install cvc5): z3 alone re-checked")
    wrong = [v.bad_file for v in found if v.bad_file is not None]
    for why in wrong:
        print(f"error: {why}\n  hint: the proofs folder is damaged; write it again with "
              "frob-check prove PATH --write FOLDER", file=sys.stderr)
    return worst(Exit.ERROR if wrong else Exit.OK, Exit.FAILED if bad else Exit.OK)
