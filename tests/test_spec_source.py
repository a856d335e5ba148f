"""A spec's source is where its spec module binds it, also when a helper in another module built
it: the report, the counterexample's header and ``replay`` all name the spec module."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest

from checker.cli import main
from frob_spec.binding import binding_lines
from frob_spec.loader import load_path

HELPER = textwrap.dedent('''\
    from frob_spec import WHEELS, Controller, after, both, lift_t, spec


    def wheels(v):
        return Controller({WHEELS: (v, v)}, name="wheels")


    def make_clash(name):
        return spec(both(lift_t(wheels(0.2)).till(after(0.5)),
                         lift_t(wheels(0.1)).till(after(0.5))), name=name)
    ''')

SPECS = textwrap.dedent('''\
    """Specs that a helper builds."""
    from _clash_helpers import make_clash

    clash = make_clash("clash")
    if True:
        late = make_clash("late")
    ''')


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    (tmp_path / "_clash_helpers.py").write_text(HELPER)
    (tmp_path / "specs.py").write_text(SPECS)
    monkeypatch.chdir(tmp_path)
    monkeypatch.delitem(__import__("sys").modules, "_clash_helpers", raising=False)
    return tmp_path


def test_the_loader_gives_the_binding_line_in_the_spec_module(project: Path) -> None:
    m = load_path(project / "specs.py")
    assert {s.name: (Path(s.loc.file).name, s.loc.line) for s in m.specs} == {
        "clash": ("specs.py", 4), "late": ("specs.py", 6)}


def test_check_reports_and_replay_finds_a_spec_a_helper_built(
        project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["check", "specs.py", "--no-cache", "--jobs", "1", "--out", "o",
                 "--json", "r.json"])
    assert code == 1  # both clash
    out = capsys.readouterr().out
    rows = [line.split() for line in out.splitlines() if line.startswith("specs ")]
    assert len(rows) == 6  # the source column: the spec module, not the helper
    assert {r[-1] for r in rows if r[1] == "clash"} == {"specs.py:4"}
    assert {r[-1] for r in rows if r[1] == "late"} == {"specs.py:6"}
    report = json.loads((project / "r.json").read_text())
    conflict = next(r for r in report["results"]
                    if r["task"] == "clash" and r["kind"] == "conflict")
    assert Path(conflict["source"]["file"]).name == "specs.py"
    assert conflict["source"]["line"] == 4
    cex = conflict["counterexample"]
    head = json.loads(Path(cex).read_text().splitlines()[0])
    assert Path(head["spec"]["file"]).name == "specs.py"
    code = main(["replay", cex, "--out", "r"])
    err = capsys.readouterr().err
    assert code in (0, 1), err  # judged in physics: the spec was found where it is bound
    assert "is not in" not in err


def test_binding_lines_follow_module_level_statements(tmp_path: Path) -> None:
    f = tmp_path / "m.py"
    f.write_text(textwrap.dedent('''\
        import a.b
        from c import d as e
        x = 1
        y: int = 2
        p, (q, *r) = 1, (2, 3)
        try:
            z = 3
        except ImportError:
            z = 4
        for w in []:
            pass
        with open(__file__) as h:
            pass


        def f():
            inner = 5
        x = 6
        '''))
    assert binding_lines(f) == {"a": 1, "e": 2, "x": 18, "y": 4, "p": 5, "q": 5, "r": 5,
                                "z": 9, "w": 10, "h": 12, "f": 16}
    assert binding_lines(tmp_path / "missing.py") == {}
