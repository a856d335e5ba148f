"""proofs/: ``prove`` writes certificates with a manifest; ``verify-proofs`` trusts none of it."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path
from typing import Any

import pytest
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.certificate import solve_unsat
from checker.cli import main
from checker.cvc5_recheck import available, recheck_cvc5
from checker.proofs import MANIFEST, verify_proofs

ROOT = Path(__file__).resolve().parents[2]

SPEC = '''\
from frob_spec import SPEED, Controller, after, deadline, lift_t, spec

run = lift_t(Controller({SPEED: 0.3}, name="speed")).till(after(RUN))
short = spec(run, name="short", properties=[deadline(2.0, "in time")])
long = spec(run, name="long", properties=[deadline(3.0, "in time")])
'''


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A spec file and ``wrong_never`` from the examples, proven into ``proofs/``."""
    monkeypatch.chdir(tmp_path)  # the manifest names spec files relative to here
    (tmp_path / "s.py").write_text(SPEC.replace("RUN", "1.0"))
    (tmp_path / "examples").mkdir()
    shutil.copy(ROOT / "examples" / "wrong_never.py", tmp_path / "examples")
    assert main(["prove", "s.py", "examples/wrong_never.py", "--write", "proofs", "--no-cache",
                 "--jobs", "1"]) == 0
    return tmp_path / "proofs"


def manifest(folder: Path) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((folder / MANIFEST).read_text())
    return data


def entry(folder: Path, spec: str) -> dict[str, Any]:
    return next(e for e in manifest(folder)["specs"] if e["spec"] == spec)


def cert(folder: Path, spec: str, prop: str = "in time") -> Path:
    p = next(p for p in entry(folder, spec)["properties"] if p["name"] == prop)
    return folder / p["certificate"]


def test_a_fresh_folder_verifies(folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    m = manifest(folder)
    assert {e["spec"] for e in m["specs"]} == {"short", "long", "announce_early",
                                                "announce_after"}
    early = entry(folder, "announce_early")  # its never_ is VIOLATED: no certificate
    assert [p["verdict"] for p in early["not_proven"]] == ["VIOLATED"]
    assert entry(folder, "short")["file"] == "s.py"
    found = verify_proofs(folder)
    assert found and all(v.ok for v in found)
    assert main(["verify-proofs", str(folder)]) == 0
    out = capsys.readouterr().out
    want = "cvc5 unsat" if available() else "cvc5 not installed"
    assert f"z3 unsat / {want}" in out


def test_prove_removes_the_certificates_of_specs_no_longer_given(folder: Path) -> None:
    gone = cert(folder, "announce_after", "never talks while driving")
    assert gone.exists()
    assert main(["prove", "s.py", "--write", "proofs", "--no-cache", "--jobs", "1"]) == 0
    assert not gone.exists() and not gone.parent.exists()
    assert {e["spec"] for e in manifest(folder)["specs"]} == {"short", "long"}
    assert (folder / MANIFEST).exists()


def test_a_changed_constant_fails_verification(folder: Path) -> None:
    c = cert(folder, "short")
    text = c.read_text()
    bad = text.replace(" 200)", " 50)")  # the deadline's tick: now a run can pass it
    assert bad != text
    c.write_text(bad)
    (v,) = [v for v in verify_proofs(folder) if v.property == "in time" and v.spec == "short"]
    assert not v.ok and any("SHA-256" in p for p in v.problems)
    # with the manifest's hash made to match, the solvers themselves must refuse it
    m = manifest(folder)
    for e in m["specs"]:
        for p in e["properties"]:
            if folder / p["certificate"] == c:
                p["sha256"] = hashlib.sha256(bad.encode()).hexdigest()
    (folder / MANIFEST).write_text(json.dumps(m))
    (v,) = [v for v in verify_proofs(folder) if v.property == "in time" and v.spec == "short"]
    assert not v.ok and v.z3 == "FAILED"
    assert any("satisfiable" in p for p in v.problems)
    if available():
        assert v.cvc5 == "FAILED"
    assert main(["verify-proofs", str(folder)]) == 1


def test_an_edited_spec_is_stale(folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (folder.parent / "s.py").write_text(SPEC.replace("RUN", "1.5"))
    found = verify_proofs(folder)
    stale = {v.spec for v in found if v.property is None and not v.ok}
    assert stale == {"short", "long"}
    assert main(["verify-proofs", str(folder)]) == 1
    assert "STALE   s short" in capsys.readouterr().out


def test_a_missing_spec_file_is_stale(folder: Path) -> None:
    (folder.parent / "examples" / "wrong_never.py").unlink()
    found = verify_proofs(folder)
    assert {v.spec for v in found if not v.ok} == {"announce_early", "announce_after"}
    assert any("is gone" in p for v in found for p in v.problems)


def test_a_certificate_of_another_spec_is_reported(folder: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    a, b = cert(folder, "short"), cert(folder, "long")
    ta, tb = a.read_text(), b.read_text()
    a.write_text(tb)
    b.write_text(ta)
    found = {v.spec: v for v in verify_proofs(folder) if v.property == "in time"}
    assert not found["short"].ok and not found["long"].ok
    assert any("a certificate of 'long', not of 'short'" in p for p in found["short"].problems)
    # the command says so as an error naming the file, exit 3
    assert main(["verify-proofs", str(folder), "--no-cvc5"]) == 3
    err = capsys.readouterr().err
    assert f"error: {a} is a certificate of 'long', not of 'short'" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("damage", ["truncate", "garble", "schema", "missing"])
def test_a_malformed_manifest_exits_3_naming_it(folder: Path, damage: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    path = folder / MANIFEST
    text = path.read_text()
    if damage == "truncate":
        path.write_text(text[: len(text) // 2])
    elif damage == "garble":
        path.write_text(text.replace('"specs"', '"specs" "specs"', 1))
    elif damage == "schema":
        m = json.loads(text)
        del m["specs"][0]["fingerprint"]
        path.write_text(json.dumps(m))
    else:
        path.unlink()
    assert main(["verify-proofs", str(folder)]) == 3
    err = capsys.readouterr().err
    assert f"{path}" in err and "Traceback" not in err
    if damage == "schema":
        assert "fingerprint" in err


@pytest.mark.skipif(not available(), reason="cvc5 is not installed")
@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 2), st.integers(0, 2), st.integers(-5, 5),
                          st.sampled_from(["<=", ">=", "=="])), min_size=1, max_size=5))
def test_cvc5_and_z3_agree_on_certificates(rows: list[tuple[int, int, int, str]]) -> None:
    xs = z3.Ints("x0 x1 x2")
    ops = {"<=": lambda a, b: a <= b, ">=": lambda a, b: a >= b, "==": lambda a, b: a == b}
    s = z3.Solver()
    s.add(z3.And(*[ops[op](xs[i] - xs[j], c) for i, j, c, op in rows]))
    text = s.to_smt2()
    assert solve_unsat(text, 10)[0] == recheck_cvc5(text, 10)[0]


@pytest.mark.skipif(not available(), reason="cvc5 is not installed")
@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.lists(st.lists(st.tuples(st.integers(0, 2), st.integers(0, 2), st.integers(-3, 3),
                                   st.sampled_from(["<=", ">=", "=="])), min_size=1, max_size=4),
                min_size=1, max_size=4))
def test_cvc5_asked_one_disjunct_at_a_time_agrees_with_z3(
        alts: list[list[tuple[int, int, int, str]]]) -> None:
    # the shape of a certificate: alternatives over their own variables (and a shared one),
    # a violation that is their disjunction; cvc5 is asked each disjunct with only what it
    # reads, z3 the whole
    from checker.cvc5_recheck import scripts_for_cvc5

    ops = {"<=": lambda a, b: a <= b, ">=": lambda a, b: a >= b, "==": lambda a, b: a == b}
    shared = z3.Int("t")
    lines = ["(declare-fun t () Int)"]
    disjuncts = []
    for k, rows in enumerate(alts):
        xs = [shared, *z3.Ints(f"a{k}_1 a{k}_2")]
        lines += [f"(declare-fun a{k}_{n} () Int)" for n in (1, 2)]
        body = z3.And(*[ops[op](xs[i] - xs[j], c) for i, j, c, op in rows])
        lines.append(f"(define-fun alt_{k} () Bool\n {body.sexpr()})")
        disjuncts.append(f"(and alt_{k} (>= a{k}_1 t))")
    lines += ["(define-fun violation () Bool\n (or " + " ".join(disjuncts) + "))",
              "(assert violation)", "(check-sat)"]
    text = "\n".join(lines) + "\n"
    assert len(scripts_for_cvc5(text)) == (len(alts) if len(alts) > 1 else 1)
    assert solve_unsat(text, 10)[0] == recheck_cvc5(text, 10)[0]
