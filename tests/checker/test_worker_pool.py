"""Checks in worker processes are bounded from outside: a worker past its budget is ended,
one that dies or runs out of memory is reported, and the others go on (issue 11)."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from checker.cli import main
from checker.worker_pool import run_jobs


def _job(kind: str) -> object:
    if kind == "sleep":  # in C, with the stage alarm no help: only a hard stop ends it
        time.sleep(600)
    if kind == "memory":
        return bytearray(8 * 2**30)  # past the worker's memory bound
    if kind == "exit":
        os._exit(7)
    if kind == "raise":
        raise ValueError("bad")
    return kind


def test_every_job_ends_within_its_budget_and_the_others_go_on() -> None:
    t0 = time.monotonic()
    kinds = ["a", "sleep", "memory", "exit", "raise", "b"]
    out = run_jobs(_job, [(k,) for k in kinds], 2, lambda i: 1.5)
    assert time.monotonic() - t0 < 20
    assert [o.value for o in out] == ["a", None, None, None, None, "b"]
    assert out[1].stopped is not None and "hard stop" in out[1].stopped
    assert isinstance(out[2].error, MemoryError)
    assert out[3].stopped is not None and "died (exit code 7" in out[3].stopped
    assert isinstance(out[4].error, ValueError) and str(out[4].error) == "bad"


BLOCKED = '''
"""A task generator that blocks the stage alarm and sleeps: only a hard stop ends it."""
import signal
import time

from frob_spec import after, deadline, spec, task, wait


@task
def stuck():
    signal.pthread_sigmask(signal.SIG_BLOCK, [signal.SIGALRM])
    time.sleep(600)
    yield wait(after(1))


blocked = spec(stuck(), name="blocked", properties=[deadline(2, "d")])
quick = spec(wait(after(1)), name="quick", properties=[deadline(2, "d")])
'''


@pytest.mark.slow
def test_a_check_whose_worker_never_returns_is_ended_and_unknown(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "blocked.py").write_text(BLOCKED)
    t0 = time.monotonic()
    code = main(["check", "blocked.py", "--jobs", "2", "--timeout", "0.5", "--no-cache",
                 "--json", "out.json"])
    assert time.monotonic() - t0 < 60
    import json

    report = json.loads((tmp_path / "out.json").read_text())
    verdicts = {(r["task"], r["property"]): (r["verdict"], r["reason"])
                for r in report["results"]}
    assert verdicts[("blocked", "d")][0] == "UNKNOWN"
    assert "hard stop" in verdicts[("blocked", "d")][1]
    assert verdicts[("quick", "d")][0] == "PROVEN"
    assert code == 2  # UNKNOWN, nothing violated
    capsys.readouterr()
