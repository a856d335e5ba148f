"""Untimed Promela models of the checker benchmark's N-task scenario, and a spin runner.

Each of N processes does turn; drive; turn. The turns write a local variable
(nothing shared). The drive is a critical section on the shared ``drivers``
count, asserting ``drivers <= 1``:

* ``unsafe``: every task drives directly (the drives can overlap);
* ``timing``: the same with a leading wait step; Promela has no clock, so the
  staggered waits order nothing and the model is as unsafe as ``unsafe``;
* ``arbitrated``: a drive only raises the task's own request flag; one arbiter
  process is the only writer of the wheels (it picks the lowest requesting
  index in one deterministic step), so the assertion holds.

:func:`run_spin` times ``spin -a`` + ``gcc`` + ``pan`` in a temporary folder,
each step under a timeout.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["SpinRun", "model", "run_spin", "spin_version"]


def model(n: int, variant: str) -> str:
    """The Promela text for ``n`` tasks of ``variant`` (unsafe, timing, arbitrated)."""
    lines = [f"#define N {n}", "byte drivers = 0;"]
    if variant == "arbitrated":
        lines += [
            "bool req[N];",
            "active [N] proctype task() {",
            "  byte turret = 0;",
            "  turret = 1;          /* turn */",
            "  req[_pid] = true;    /* drive: this task's own request flag */",
            "  req[_pid] = false;",
            "  turret = 2           /* turn */",
            "}",
            "active proctype arbiter() {",
            "  byte i = 0;",
            "end: do",
            "  :: d_step {",
            "       i = 0;",
            "       do",
            "       :: i < N && !req[i] -> i++",
            "       :: else -> break",
            "       od;",
            "       if",
            "       :: i < N -> drivers++; assert(drivers <= 1); drivers--",
            "       :: else -> skip",
            "       fi;",
            "       i = 0",
            "     }",
            "  od",
            "}",
        ]
    elif variant in ("unsafe", "timing"):
        lines += ["active [N] proctype task() {", "  byte turret = 0;"]
        if variant == "timing":
            lines.append("  skip;          /* the staggered wait (untimed: orders nothing) */")
        lines += [
            "  turret = 1;          /* turn */",
            "  drivers++;           /* drive: the critical section */",
            "  assert(drivers <= 1);",
            "  drivers--;",
            "  turret = 2           /* turn */",
            "}",
        ]
    else:
        raise ValueError(f"unknown variant {variant!r}")
    return "\n".join(lines) + "\n"


@dataclass
class SpinRun:
    verdict: str  # "VIOLATED", "safe", "timeout", "error: ..."
    total: float | None  # spin -a + gcc + pan, seconds (None: not finished)
    pan: float | None  # pan alone
    states: int | None


def spin_version() -> str | None:
    """``spin -V``'s first line, or None when spin is not installed."""
    if shutil.which("spin") is None or shutil.which("gcc") is None:
        return None
    try:
        out = subprocess.run(["spin", "-V"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout.strip().splitlines()[0] if out.stdout.strip() else None


def run_spin(n: int, variant: str, limit: float = 60.0) -> SpinRun:
    """Verify the model exhaustively (safety, partial-order reduction on), timing each step."""
    with tempfile.TemporaryDirectory(prefix="bench_spin_") as d:
        Path(d, "model.pml").write_text(model(n, variant))
        t0 = time.perf_counter()
        try:
            for cmd in (["spin", "-a", "model.pml"],
                        ["gcc", "-O2", "-DSAFETY", "-DMEMLIM=8192", "-o", "pan", "pan.c"]):
                r = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=limit)
                if r.returncode != 0:
                    return SpinRun(f"error: {cmd[0]} failed: {(r.stderr or r.stdout)[:200]}",
                                   None, None, None)
        except subprocess.TimeoutExpired:
            return SpinRun("timeout", None, None, None)
        t1 = time.perf_counter()
        try:
            r = subprocess.run(["./pan", "-m1000000"], cwd=d, capture_output=True, text=True,
                               timeout=limit)
        except subprocess.TimeoutExpired:
            return SpinRun("timeout", None, None, None)
        t2 = time.perf_counter()
        out = r.stdout
        m = re.search(r"errors: (\d+)", out)
        st = re.search(r"(\d+) states, stored", out)
        states = int(st.group(1)) if st else None
        if "out of memory" in out:
            return SpinRun("out of memory", None, t2 - t1, states)
        if m is None:
            return SpinRun(f"error: pan said {out[-200:]!r}", None, None, states)
        if int(m.group(1)) > 0:
            verdict = "VIOLATED"
        elif "Search not completed" in out:
            verdict = "incomplete"
        else:
            verdict = "safe"
        return SpinRun(verdict, t2 - t0, t2 - t1, states)
