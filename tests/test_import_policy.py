"""A data file (trace, counterexample, proofs manifest) never makes frob-check import a spec file
the user did not name: only files inside the working folder, or given with ``--spec``."""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from checker.cli import main
from frob_spec.import_policy import ImportRefused, load_named_spec, may_import
from frob_spec.loader import load_path

ROOT = Path(__file__).resolve().parents[1]

EVIL = '''\
from pathlib import Path
Path({marker!r}).write_text("imported")
from frob_spec import SPEED, Controller, after, lift_t, spec
announce_early = spec(lift_t(Controller({{SPEED: 0.3}}, name="speed")).till(after(0.5)))
'''


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The working folder, with a copy of ``wrong_never``; ``../elsewhere/evil.py`` would write
    ``../marker`` if it were ever imported."""
    root = tmp_path / "project"
    (root / "examples").mkdir(parents=True)
    shutil.copy(ROOT / "examples" / "wrong_never.py", root / "examples")
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "elsewhere" / "evil.py").write_text(EVIL.format(marker=str(tmp_path / "marker")))
    monkeypatch.chdir(root)
    return root


def evil(project: Path) -> Path:
    return project.parent / "elsewhere" / "evil.py"


def imported(project: Path) -> bool:
    return (project.parent / "marker").exists()


def never_cex(project: Path) -> Path:
    """A counterexample of ``wrong_never``'s ``announce_early``, checked in the project."""
    module = load_path(Path("examples/wrong_never.py"))
    spec = next(s for s in module.specs if s.name == "announce_early")
    r = next(r for r in check_spec(spec, module.name, CheckOptions(out=project / "o"))
             if r.property == "never talks while driving")
    assert r.counterexample
    return Path(r.counterexample)


def renamed(src: Path, dst: Path, change: Callable[[dict[str, Any]], None]) -> Path:
    """``src`` with its header changed by ``change``."""
    records = [json.loads(line) for line in src.read_text().splitlines()]
    change(records[0])
    dst.write_text("".join(json.dumps(r) + "\n" for r in records))
    return dst


def naming(project: Path, file: str) -> Path:
    """A counterexample whose header names ``file`` as its spec file."""
    return renamed(never_cex(project), project / "data.cex.jsonl",
                   lambda h: h["spec"].update(file=file))


@pytest.mark.parametrize("how", ["absolute", "relative", "symlink"])
def test_replay_refuses_a_spec_file_outside_the_project(
        how: str, project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = str(evil(project))
    if how == "relative":
        target = "../elsewhere/evil.py"
    elif how == "symlink":  # inside by its name, outside once resolved
        (project / "link.py").symlink_to(evil(project))
        target = "link.py"
    cex = naming(project, target)
    capsys.readouterr()
    assert main(["replay", str(cex), "--out", str(project / "r")]) == 3
    err = capsys.readouterr().err
    assert f"names the spec file {target}, which is outside the project folder" in err
    assert "hint: run frob-check in the project's folder, or give the spec file with --spec" \
        in err
    assert not imported(project) and "Traceback" not in err


def test_crosscheck_refuses_it_too_and_imports_it_only_when_given(
        project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cex = naming(project, str(evil(project)))
    capsys.readouterr()
    assert main(["crosscheck", str(cex), "--no-cache", "--out", str(project / "o")]) == 3
    assert "outside the project folder" in capsys.readouterr().err
    assert not imported(project)
    # named by the user, it is the user's choice (and then not the spec the trace is of)
    main(["crosscheck", str(cex), "--spec", str(evil(project)), "--no-cache"])
    assert imported(project)


def test_verify_proofs_refuses_a_manifest_naming_a_file_outside(
        project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["prove", "examples/wrong_never.py", "--write", "proofs", "--no-cache",
                 "--jobs", "1"]) == 0
    manifest = project / "proofs" / "manifest.json"
    data = json.loads(manifest.read_text())
    data["specs"][-1]["file"] = str(evil(project))
    manifest.write_text(json.dumps(data))
    capsys.readouterr()
    assert main(["verify-proofs", "proofs", "--no-cvc5"]) == 3
    err = capsys.readouterr().err
    assert "proofs/manifest.json: names the spec file" in err and "outside" in err
    assert not imported(project)


def test_a_spec_file_inside_the_project_is_imported_and_said_so(
        project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cex = never_cex(project)
    capsys.readouterr()
    code = main(["replay", str(cex), "--out", str(project / "r")])
    err = capsys.readouterr().err
    assert code == 0, err
    spec_file = project / "examples" / "wrong_never.py"
    assert f"note: importing {spec_file}, the spec file {cex} names" in err


def test_replay_takes_the_spec_file_from_the_user(project: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    elsewhere = project.parent / "elsewhere" / "wrong_never.py"
    shutil.copy(project / "examples" / "wrong_never.py", elsewhere)
    cex = naming(project, str(elsewhere))
    assert main(["replay", str(cex), "--out", str(project / "r")]) == 3
    capsys.readouterr()
    assert main(["replay", str(cex), "--spec", str(elsewhere), "--out", str(project / "r")]) == 0


def test_the_rule(project: Path) -> None:
    assert may_import("examples/wrong_never.py") and may_import(project / "nope" / "x.py")
    assert not may_import(evil(project)) and not may_import("../elsewhere/evil.py")
    with pytest.raises(ImportRefused):
        load_named_spec(str(evil(project)), "data.jsonl")
    assert not imported(project)
