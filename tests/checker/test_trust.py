"""Stored verdicts belong to their spec: forged certificates, cache entries and
counterexamples are refused by the real CLI, and certificates state their obligation."""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import z3

from checker import fingerprint as fingerprint_module
from checker.cache import entry_checksum
from checker.certificate import recheck
from checker.check import obligations
from checker.cli import main
from checker.obligation import stated
from checker.proofs import MANIFEST
from frob_spec.loader import load_path

ROOT = Path(__file__).resolve().parents[2]
CONFLICT = "no effector conflict"


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """The exit code, stdout and stderr (without the note naming the spec file imported)."""
    capsys.readouterr()
    code = main(list(args))
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, "".join(line for line in err.splitlines(keepends=True)
                              if not line.startswith("note: importing "))


@pytest.fixture
def work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A folder with copies of two deliberately wrong examples, the working folder."""
    monkeypatch.chdir(tmp_path)  # the manifest names spec files relative to here
    (tmp_path / "examples").mkdir()
    for name in ("wrong_conflict.py", "wrong_deadline.py"):
        shutil.copy(ROOT / "examples" / name, tmp_path / "examples" / name)
    return tmp_path


@pytest.fixture
def proofs(work: Path, capsys: pytest.CaptureFixture[str]) -> Path:
    code, _, err = run(capsys, "prove", "examples/wrong_conflict.py", "--write", "proofs",
                       "--no-cache", "--jobs", "1")
    assert code == 0, err
    return work / "proofs"


def manifest(folder: Path) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((folder / MANIFEST).read_text())
    return data


def entry(data: dict[str, Any], spec: str) -> dict[str, Any]:
    return next(e for e in data["specs"] if e["spec"] == spec)


def forge(folder: Path, spec: str, name: str, kind: str, text: str) -> Path:
    """A manifest entry for ``name`` of ``spec`` whose certificate is ``text``, with the
    right SHA-256 (so only matching it with the spec can catch it)."""
    data = manifest(folder)
    e = entry(data, spec)
    rel = f"{e['tool_version']}/{e['fingerprint']}/forged.smt2"
    (folder / rel).parent.mkdir(parents=True, exist_ok=True)
    (folder / rel).write_text(text)
    e["properties"] = [p for p in e["properties"] if p["name"] != name]
    e["properties"].append({"name": name, "kind": kind, "certificate": rel,
                            "sha256": hashlib.sha256(text.encode()).hexdigest()})
    e["not_proven"] = [p for p in e["not_proven"] if p["name"] != name]
    (folder / MANIFEST).write_text(json.dumps(data))
    return folder / rel


def test_the_stored_proofs_verify_as_written(proofs: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 0, out
    assert "5 of 5 certificate(s) verified" in out


# -- verify-proofs: forged manifest entries ---------------------------------------------------

def test_a_bare_assert_false_for_a_violated_property_is_refused(
        proofs: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert {p["name"] for p in entry(manifest(proofs), "goto_with_nudge")["not_proven"]} == {
        CONFLICT}
    forged = forge(proofs, "goto_with_nudge", CONFLICT, "conflict",
                   "; goto_with_nudge: forged\n(assert false)\n(check-sat)\n")
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1
    assert f"FAILED  examples.wrong_conflict goto_with_nudge / {CONFLICT}" in out
    assert f"it is not the obligation check states for {CONFLICT!r}" in out
    assert "the certificate states no obligation" in out  # and both solvers refuse it
    assert forged.is_file()


def test_the_true_obligation_of_a_violated_property_does_not_verify(
        proofs: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = next(s for s in load_path(Path("examples/wrong_conflict.py")).specs
                if s.name == "goto_with_nudge")
    text = obligations(spec, 0.01)[CONFLICT, "conflict"].text()
    forge(proofs, "goto_with_nudge", CONFLICT, "conflict", text)
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1
    assert "z3: the certificate is satisfiable: it does not prove the property" in out


def test_another_propertys_certificate_is_refused(proofs: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    e = entry(manifest(proofs), "goto_with_nudge")
    other = next(p for p in e["properties"] if p["name"] == "no deadlock")
    forge(proofs, "goto_with_nudge", CONFLICT, "conflict",
          (proofs / other["certificate"]).read_text())  # unsat, of this spec
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1
    assert f"it is not the obligation check states for {CONFLICT!r}" in out
    # a property the spec does not have, or with another kind
    forge(proofs, "goto_with_nudge", "no flying", "conflict", "; goto_with_nudge: x\n")
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1 and "'goto_with_nudge' has no property 'no flying'" in out
    forge(proofs, "goto_with_nudge", "no deadlock", "timelock", "; goto_with_nudge: x\n")
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1 and "'no deadlock' is a deadlock property of 'goto_with_nudge'" in out


UNLOWERABLE = '''\
from frob_spec import receive, send, spec, task


@task
def loop():
    while True:
        yield send("ping", 1)
        yield receive("ping")

s = spec(loop(), name="pinger")
'''


def test_a_certificate_for_an_unknown_property_is_refused(
        work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (work / "u.py").write_text(UNLOWERABLE)
    code, out, _ = run(capsys, "check", "u.py", "--no-cache", "--out", str(work / "o"))
    assert code == 2 and "UNKNOWN" in out and "PROVEN" not in out
    code, _, _ = run(capsys, "prove", "u.py", "--write", "proofs", "--no-cache", "--jobs", "1")
    assert code == 0 and not entry(manifest(work / "proofs"), "pinger")["properties"]
    forge(work / "proofs", "pinger", "no deadlock", "deadlock",
          "; pinger: forged\n(assert false)\n(check-sat)\n")
    code, out, _ = run(capsys, "verify-proofs", "proofs")
    assert code == 1 and "check proves nothing of 'pinger'" in out


# -- verify-proofs: the fingerprint covers the checker's code -----------------------------------

@pytest.fixture
def fresh_code_hash() -> Iterator[None]:
    fingerprint_module.code_hash.cache_clear()
    yield
    fingerprint_module.code_hash.cache_clear()


@pytest.mark.parametrize("module", ["checker/encode.py", "checker/lower.py",
                                    "checker/obligation.py", "frob_spec/evaluator.py"])
def test_a_changed_byte_of_the_checker_makes_the_proofs_stale(
        proofs: Path, module: str, monkeypatch: pytest.MonkeyPatch, fresh_code_hash: None,
        capsys: pytest.CaptureFixture[str]) -> None:
    real = fingerprint_module._source

    def edited(name: str) -> bytes:
        data = bytearray(real(name))
        if name == module:
            data[len(data) // 2] ^= 1
        return bytes(data)

    monkeypatch.setattr(fingerprint_module, "_source", edited)
    code, out, _ = run(capsys, "verify-proofs", str(proofs))
    assert code == 1
    assert "STALE   examples.wrong_conflict goto_with_nudge" in out
    assert "the spec or the checker changed since it was proven" in out


def test_the_code_hash_covers_the_lowering_and_the_dsl() -> None:
    assert {"checker/lower.py", "checker/encode.py", "checker/obligation.py",
            "checker/check.py"} <= set(fingerprint_module.CODE)
    for name in fingerprint_module.CODE:
        assert (ROOT / name).is_file(), name


# modules the check imports that decide no verdict, each with why
_NOT_DECIDING = {
    "checker/__init__.py": "sets the allocator's thresholds",
    "checker/allocator.py": "how freed memory is kept, not what is computed",
    "checker/result.py": "the record a verdict is written in",
}


def test_every_module_the_check_runs_is_in_the_code_hash() -> None:
    code = (
        "import sys, checker.check, checker.lowering, checker.certificate\n"
        "print('\\n'.join(sorted(m.__file__ for n, m in sys.modules.items()\n"
        "      if n.split('.')[0] == 'checker' and getattr(m, '__file__', None))))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT).stdout.split()
    used = {Path(f).resolve().relative_to(ROOT).as_posix() for f in out}
    missing = used - set(fingerprint_module.CODE) - set(_NOT_DECIDING)
    assert not missing, f"add to checker.fingerprint.CODE (or say why not): {sorted(missing)}"


# -- the verdict cache: forged entries ---------------------------------------------------------

def _entry(cache: Path) -> tuple[Path, dict[str, Any]]:
    (path,) = [p for p in cache.glob("*.json")
               if json.loads(p.read_text())["spec"] == "goto_with_nudge"]
    return path, json.loads(path.read_text())


def _rewrite(path: Path, d: dict[str, Any]) -> None:
    d["checksum"] = entry_checksum(d)  # recomputed: only the evidence can catch the edit
    path.write_text(json.dumps(d))


def _check(capsys: pytest.CaptureFixture[str], work: Path, *more: str) -> tuple[int, str, str]:
    return run(capsys, "check", "examples/wrong_conflict.py", "--cache", str(work / "cache"),
               "--out", str(work / "out"), "--jobs", "1", *more)


def forged_proven(d: dict[str, Any]) -> None:
    rs = {r["property"]: r for r in d["results"]}
    rs[CONFLICT].update(verdict="PROVEN", reason="certificate re-checked by a fresh solver",
                        certificate=rs["no deadlock"]["certificate"], counterexample=None)


def forged_unknown(d: dict[str, Any]) -> None:
    rs = {r["property"]: r for r in d["results"]}
    rs[CONFLICT].update(verdict="UNKNOWN", reason="a candidate counterexample was not "
                        "confirmed", counterexample=None)


def forged_violated(d: dict[str, Any]) -> None:  # another property's counterexample
    rs = {r["property"]: r for r in d["results"]}
    rs["no deadlock"].update(verdict="VIOLATED", certificate=None,
                             counterexample=rs[CONFLICT]["counterexample"])


@pytest.mark.parametrize(("edit", "why"), [
    (forged_proven, f"the certificate of {CONFLICT!r} is not its own: it is not the "
                    "obligation check states"),
    (forged_unknown, f"it says {CONFLICT!r} is UNKNOWN, but checked afresh it is VIOLATED"),
    (forged_violated, "the counterexample of 'no deadlock' refutes 'no effector conflict'"),
])
def test_a_forged_cache_entry_is_refused_and_the_spec_checked_afresh(
        work: Path, edit: Callable[[dict[str, Any]], None], why: str,
        capsys: pytest.CaptureFixture[str]) -> None:
    code, _, _ = _check(capsys, work)
    assert code == 1
    path, d = _entry(work / "cache")
    edit(d)
    _rewrite(path, d)
    code, out, err = _check(capsys, work, "--json", str(work / "r.json"))
    assert code == 1, out
    assert "warning: ignoring cache entry" in err and why in err, err
    got = {r["property"]: r for r in json.loads((work / "r.json").read_text())["results"]
           if r["task"] == "goto_with_nudge"}
    assert got[CONFLICT]["verdict"] == "VIOLATED" and got["no deadlock"]["verdict"] == "PROVEN"
    assert not got[CONFLICT]["engine"].startswith("cache")
    # the entry was rebuilt, and prove and verify-proofs are not fooled by it
    path, d = _entry(work / "cache")
    assert {r["property"]: r["verdict"] for r in d["results"]}[CONFLICT] == "VIOLATED"
    code, _, _ = run(capsys, "prove", "examples/wrong_conflict.py", "--write", "proofs",
                     "--cache", str(work / "cache"), "--jobs", "1")
    assert code == 0
    assert CONFLICT not in {p["name"] for p in entry(manifest(work / "proofs"),
                                                     "goto_with_nudge")["properties"]}
    assert run(capsys, "verify-proofs", "proofs")[0] == 0


def test_prove_does_not_store_a_forged_proven_it_reads_from_the_cache(
        work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _check(capsys, work)
    path, d = _entry(work / "cache")
    forged_proven(d)
    _rewrite(path, d)
    code, _, err = run(capsys, "prove", "examples/wrong_conflict.py", "--write", "proofs",
                       "--cache", str(work / "cache"), "--jobs", "1")
    assert code == 0 and "is not its own" in err
    assert CONFLICT not in {p["name"] for p in entry(manifest(work / "proofs"),
                                                     "goto_with_nudge")["properties"]}


def test_a_genuine_unknown_is_checked_afresh_and_the_rest_reused(
        work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (work / "u.py").write_text(UNLOWERABLE)
    args = ("check", "u.py", "--cache", str(work / "cache"), "--out", str(work / "out"),
            "--json", str(work / "r.json"), "--jobs", "1")
    assert run(capsys, *args)[0] == 2
    code, _, err = run(capsys, *args)
    assert code == 2 and "warning" not in err
    rs = json.loads((work / "r.json").read_text())["results"]
    assert all(r["verdict"] == "UNKNOWN" and not r["engine"].startswith("cache") for r in rs)


# -- replay: the header is judged against the spec ----------------------------------------------

@pytest.fixture
def cexs(work: Path, capsys: pytest.CaptureFixture[str]) -> dict[str, Path]:
    out = work / "out"
    for f in ("wrong_conflict.py", "wrong_deadline.py"):
        run(capsys, "check", f"examples/{f}", "--no-cache", "--out", str(out), "--jobs", "1")
    return {"conflict": out / "examples.wrong_conflict" / "goto_with_nudge" /
            "no_effector_conflict.cex.jsonl",
            "deadline": out / "examples.wrong_deadline" / "patrol_20s" / "within_20_s.cex.jsonl"}


def relabel(src: Path, dst: Path, change: Callable[[dict[str, Any]], None]) -> Path:
    records = [json.loads(line) for line in src.read_text().splitlines()]
    change(records[0]["counterexample"])
    dst.write_text("".join(json.dumps(r) + "\n" for r in records))
    return dst


FORGED = {
    # each of these answered REPRODUCED before the header was judged against the spec
    "conflict as a deadlock": ("conflict", lambda h: h.update(property="no deadlock",
                                                              kind="deadlock"),
                               "names no wait that the lowering of 'goto_with_nudge' says can "
                               "block"),
    "deadline as a deadlock": ("deadline", lambda h: h.update(property="no deadlock",
                                                              kind="deadlock"),
                               "names no wait that the lowering of 'patrol_20s' says can block"),
    "deadline tick moved": ("deadline", lambda h: h.update(tick=h["tick"] - 500),
                            "its tick 1500 is not the deadline of 'within 20 s': 20 s is tick "
                            "2000 at dt = 0.01 s"),
    "conflict as a timelock": ("conflict", lambda h: h.update(property="no timelock",
                                                              kind="timelock", tick=None),
                               "finds no loop that takes no time"),
    "wrong kind": ("deadline", lambda h: h.update(kind="conflict"),
                   "it says 'within 20 s' is a conflict property; in 'patrol_20s' it is a "
                   "deadline one"),
    "no such property": ("conflict", lambda h: h.update(property="no collision"),
                         "it refutes 'no collision', which is not a property of "
                         "'goto_with_nudge'"),
}


@pytest.mark.parametrize("case", sorted(FORGED))
def test_a_relabelled_counterexample_is_refused(case: str, cexs: dict[str, Path], work: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    which, change, message = FORGED[case]
    forged = relabel(cexs[which], work / "forged.cex.jsonl", change)
    code, out, err = run(capsys, "replay", str(forged), "--out", str(work / "r"))
    assert code == 3, out
    assert "REPRODUCED" not in out
    assert err.startswith(f"error: {forged}: this is no counterexample of ") and message in err, \
        err
    assert not (work / "r" / "report.json").exists()


def test_the_genuine_counterexamples_still_pass_the_judgement(cexs: dict[str, Path]) -> None:
    from checker.replay import _belongs
    from runtime.counterexample import load_counterexample, load_spec

    for path in cexs.values():
        cex = load_counterexample(path)
        spec, _ = load_spec(cex)
        assert _belongs(cex, spec) is None


# -- certificates state the obligation -----------------------------------------------------------

def _example_specs() -> list[Any]:
    return [s for m in ("wrong_conflict", "wrong_deadline", "wrong_never", "wrong_deadlock",
                        "colbert_patrol", "goalkeeper")
            for s in load_path(ROOT / "examples" / f"{m}.py").specs]


def test_every_certificate_states_its_alternatives_and_the_negated_property() -> None:
    for s in _example_specs():
        try:
            obs = obligations(s, 0.01)
        except Exception:  # not lowered: nothing to certify
            continue
        for (name, _), ob in obs.items():
            text = ob.text()
            assert stated(text) is None, (s.name, name)
            assert "(assert false)" not in text and "(assert\n false)" not in text
            assert text.startswith(f"; {s.name}: ")
            assert len(re.findall(r"^\(define-fun alt_\d+ \(\) Bool$", text, re.M)) == \
                len(ob.encodings) >= 1
            # every phase is named with its line in the comments
            for e in ob.encodings:
                for a in e.actives:
                    assert f"{a.item.name} (line {a.item.loc.line}" in text


def test_a_certificate_that_states_no_obligation_is_refused_by_the_recheck() -> None:
    for text in ("(assert false)\n(check-sat)\n",
                 "; s: x\n; expected answer: unsat\n(assert false)\n(check-sat)\n"):
        ok, said = recheck(text, 5)
        assert not ok and "states no obligation" in said
    s = _example_specs()[0]
    good = obligations(s, 0.01)["no deadlock", "deadlock"].text()
    assert recheck(good, 10) == (True, "unsat")
    # a second assertion smuggled in (false) would make anything unsat
    ok, said = recheck(good.replace("(assert violation)", "(assert violation)\n(assert false)"),
                       10)
    assert not ok and "nothing else" in said


def test_the_text_says_what_the_solver_is_asked() -> None:
    """The certificate, parsed, is the formula the checker solves: equivalent in z3."""
    for s in _example_specs()[:6]:
        for ob in obligations(s, 0.01).values():
            ctx = z3.Context()
            parsed = z3.parse_smt2_string(ob.text(), ctx=ctx)
            f = ob.formula().translate(ctx)
            solver = z3.Solver(ctx=ctx)
            solver.add(z3.Not(z3.And(*parsed) == f))
            assert solver.check() == z3.unsat, (s.name, ob.property)


_TEXTS = ("import sys, hashlib; from checker.check import obligations; "
          "from frob_spec.loader import load_path; "
          "print([hashlib.sha256(ob.text().encode()).hexdigest() for m in "
          "[load_path(__import__('pathlib').Path(p)) for p in sys.argv[1:]] "
          "for s in m.specs for ob in obligations(s, 0.01).values()])")


def test_the_writer_is_deterministic_in_every_process() -> None:
    files = ["examples/wrong_conflict.py", "examples/wrong_never.py"]
    seen = set()
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(ROOT)}
        seen.add(subprocess.run([sys.executable, "-c", _TEXTS, *files], env=env, check=True,
                                capture_output=True, text=True, cwd=ROOT).stdout)
    assert len(seen) == 1
    # and in this process, whatever else it built first
    for _ in range(3):
        z3.Solver().check(z3.Int("a0_1_x") > z3.Int("a0_2_y"))
    here = [hashlib.sha256(ob.text().encode()).hexdigest()
            for f in files for s in load_path(ROOT / f).specs
            for ob in obligations(s, 0.01).values()]
    assert str(here) + "\n" in seen


def test_a_text_is_rechecked_once_unless_the_answer_was_inconclusive(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import checker.certificate as certificate

    good = obligations(_example_specs()[0], 0.01)["no deadlock", "deadlock"].text()
    answers = iter([(False, "the re-check was inconclusive (timeout)"), (True, "unsat")])
    asked: list[str] = []

    def solve(text: str, timeout_s: float, ctx: z3.Context | None = None) -> tuple[bool, str]:
        asked.append(text)
        return next(answers)

    certificate.forget()
    monkeypatch.setattr(certificate, "solve_unsat", solve)
    assert not recheck(good, 1)[0]  # inconclusive: not kept
    assert recheck(good, 1) == (True, "unsat")
    assert recheck(good, 1) == (True, "unsat")  # kept: not asked again
    assert len(asked) == 2
    # another text (one byte more) is another certificate
    with pytest.raises(StopIteration):
        recheck(good + "\n", 1)
    certificate.forget()
