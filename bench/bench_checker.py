"""Benchmark of the checker (never part of the tests; it prints tables).

Prints, in one run:

1. the examples suite: the wall time of ``check_spec`` over every spec of
   ``examples/``, all properties, sequentially (and ``frob-check check examples/
   --jobs 2`` as a subprocess when the CLI has ``--jobs``); target <= 10 s;
2. scaling: N = 2 ... 64 tasks composed with ``both`` (a balanced tree), each
   doing turn (its own turret effector), drive (the wheels), turn, all phases
   ended by exact ``after`` timers so the ground truth is known:

   * ``unsafe``: equal offsets, the drives overlap (VIOLATED);
   * ``arbitrated``: each drive phase writes a request effector of its own and
     one arbiter branch, a ``subsumes`` fold of N prioritised wheel controllers,
     is the only writer of the wheels (PROVEN);
   * ``timing``: task i first waits ``i * SLOT`` and drives for less than a slot
     (PROVEN by timing alone); ``timing+1tick``: the drive one tick longer than
     a slot (VIOLATED, exactly at the bound);
   * ``windows``: task i waits for the environment event ``go<i>``, assumed not
     before ``i * SLOT + W0`` and within ``[i * SLOT + W0, i * SLOT + W0 + JITTER]``,
     with jitter + drive = one slot (PROVEN: the solver searches the windows);
     ``windows+1tick``: the drive one tick longer (VIOLATED);

   each the time of ``check_spec`` to the counterexample (confirmed by replay)
   or to the re-checked proof, with a MISMATCH line when the verdict is wrong;
3. side by side, spin on the untimed Promela model (``bench/_promela.py``):
   ``spin -a`` + ``gcc`` + ``pan`` and ``pan`` alone per N, each step limited to
   60 s. Untimed, the timing-only-safe variant is *unsafe* for spin.

Run with ``make bench`` or ``.venv/bin/python bench/bench_checker.py``.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import z3  # noqa: E402

from bench._promela import SpinRun, run_spin, spin_version  # noqa: E402
from checker.check import CheckOptions, check_spec  # noqa: E402
from frob_spec import (  # noqa: E402
    WHEELS,
    Controller,
    Effector,
    Task,
    WheelControl,
    after,
    both,
    mk_task,
    not_before,
    occurs_within,
    sensor_event,
    spec,
    subsumes,
    task,
    wait,
    with_priority,
)
from frob_spec.loader import load_paths  # noqa: E402
from frob_spec.properties import Spec  # noqa: E402

__all__ = ["build", "main"]

DT = 0.01
NS = (2, 4, 8, 16, 32, 64)
SLOT = 1.0  # s: task i's drive slot in the timing variants
TURN = 0.3  # s
DRIVE = 0.8  # s, < SLOT
W0, JITTER = 0.1, 0.4  # s: go<i> occurs within [i*SLOT + W0, i*SLOT + W0 + JITTER]
DRIVE_W = SLOT - JITTER  # s: the longest safe drive under the windows
SOLVER_TIMEOUT = 120.0  # s per solver call
WALL_LIMIT = 180.0  # s per whole check_spec call (run in a child process)
SPIN_LIMIT = 60.0  # s per spin step

VARIANTS: dict[str, str] = {  # name -> expected verdict of "no effector conflict"
    "unsafe": "VIOLATED",
    "arbitrated": "PROVEN",
    "timing": "PROVEN",
    "timing+1tick": "VIOLATED",
    "windows": "PROVEN",
    "windows+1tick": "VIOLATED",
}
WHY = {
    "unsafe": "equal offsets: every drive starts at TURN",
    "arbitrated": "drives write own request effectors; one subsumes-combined arbiter writes WHEELS",
    "timing": f"task i waits i*{SLOT:g} s; drive {DRIVE:g} s < slot",
    "timing+1tick": f"as timing, drive {SLOT:g} s + 1 tick > slot",
    "windows": f"go<i> in [i*{SLOT:g}+{W0:g}, +{JITTER:g}] s; drive {DRIVE_W:g} s = slot - jitter",
    "windows+1tick": "as windows, drive 1 tick longer",
}


# -- the scaling specs -----------------------------------------------------------------------

def _phase(eff: Effector, seconds: float, name: str) -> Task:
    value: Any = (0.2, 0.2) if eff is WHEELS else 1.0
    return mk_task(Controller({eff: value}), after(seconds), name=name)


def _job(i: int, variant: str) -> Task:
    turret = Effector(f"turret{i}", "Turret", frozenset({f"turret{i}"}))
    wheels = WHEELS
    drive = DRIVE
    if variant == "arbitrated":
        wheels = Effector(f"drive{i}", "DriveRequest", frozenset({f"drive_request{i}"}))
    elif variant == "timing+1tick":
        drive = SLOT + DT
    elif variant == "windows":
        drive = DRIVE_W
    elif variant == "windows+1tick":
        drive = DRIVE_W + DT

    @task
    def job() -> Any:
        if variant.startswith("timing") and i > 0:
            yield wait(after(i * SLOT))
        elif variant.startswith("windows"):
            yield wait(sensor_event(f"go{i}"))
        yield _phase(turret, TURN, f"turn{i}")
        yield _phase(wheels, drive, f"drive{i}")
        yield _phase(turret, TURN, f"turn{i}b")

    return job()


def _tree(ts: list[Task]) -> Task:
    """``both`` nested as a balanced tree (a left fold nests N deep)."""
    if len(ts) == 1:
        return ts[0]
    m = len(ts) // 2
    return both(_tree(ts[:m]), _tree(ts[m:]))


def _fold(ts: list[Task]) -> Task:
    t = ts[-1]
    for x in reversed(ts[:-1]):
        t = both(x, t)
    return t


def build(n: int, variant: str, shape: str = "tree") -> Spec:
    """The spec of ``n`` parallel tasks of ``variant``."""
    jobs = [_job(i, variant) for i in range(n)]
    body = (_tree if shape == "tree" else _fold)(jobs)
    assumptions = []
    if variant == "arbitrated":
        stim = with_priority(WheelControl.set_wheel_speeds((0.2, 0.2)), 0.0)
        for i in range(1, n):
            stim = subsumes(with_priority(WheelControl.set_wheel_speeds((0.2 + i / 100, 0.2)),
                                          float(i)), stim)
        arbiter = mk_task(stim.controller, after(2 * TURN + DRIVE), name="arbiter")
        body = both(arbiter, body)
    if variant.startswith("windows"):
        for i in range(n):
            lo = i * SLOT + W0
            assumptions += [not_before(f"go{i}", lo), occurs_within(f"go{i}", lo, lo + JITTER)]
    return spec(body, name=f"{variant}_{n}_{shape}", assumptions=assumptions)


def _child(n: int, variant: str, shape: str, out: str, conn: Any) -> None:
    try:
        s = build(n, variant, shape)
        t0 = time.perf_counter()
        rs = check_spec(s, "bench", CheckOptions(dt=DT, timeout=SOLVER_TIMEOUT, out=Path(out)))
        sec = time.perf_counter() - t0
        r = next(r for r in rs if r.kind == "conflict")
        conn.send((r.verdict, r.reason.splitlines()[0] if r.reason else "", sec))
    except BaseException as e:  # report, never hang the parent
        conn.send(("ERROR", f"{type(e).__name__}: {e}", None))
    finally:
        conn.close()


def checked(n: int, variant: str, shape: str = "tree") -> tuple[str, str, float | None]:
    """(verdict, first reason line, check_spec seconds), in a child process under WALL_LIMIT."""
    ctx = mp.get_context("fork")
    here, there = ctx.Pipe(duplex=False)
    with tempfile.TemporaryDirectory(prefix="bench_check_") as out:
        p = ctx.Process(target=_child, args=(n, variant, shape, out, there))
        p.start()
        there.close()
        got = here.recv() if here.poll(WALL_LIMIT) else ("TIMEOUT", f"> {WALL_LIMIT:g} s", None)
        if p.is_alive():
            p.kill()
        p.join()
    return got  # type: ignore[no-any-return]


# -- output helpers --------------------------------------------------------------------------

def _s(x: float | None) -> str:
    return "-" if x is None else f"{x:.2f}"


def _table(head: list[str], rows: list[list[str]], left: set[int]) -> None:
    widths = [max(len(head[i]), *(len(r[i]) for r in rows)) for i in range(len(head))]
    fmt = [-w if i in left else w for i, w in enumerate(widths)]

    def line(cells: list[str]) -> str:
        return "  ".join(c.ljust(-w) if w < 0 else c.rjust(w)
                         for c, w in zip(cells, fmt, strict=True)).rstrip()

    print(line(head))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r))


# -- 1. the examples suite --------------------------------------------------------------------

def _cli() -> str | None:
    here = Path(sys.executable).parent / "frob-check"
    return str(here) if here.exists() else shutil.which("frob-check")


def suite() -> None:
    print("== 1. examples suite: check_spec on every spec of examples/, all properties ==")
    t0 = time.perf_counter()
    modules = load_paths([str(ROOT / "examples")])
    load = time.perf_counter() - t0
    rows = []
    total = 0.0
    counts = {"PROVEN": 0, "VIOLATED": 0, "UNKNOWN": 0}
    slowest: list[tuple[float, str]] = []
    mismatches: list[str] = []
    with tempfile.TemporaryDirectory(prefix="bench_suite_") as out:
        opts = CheckOptions(dt=DT, timeout=30.0, out=Path(out))
        for m in modules:
            secs = 0.0
            mc = {"PROVEN": 0, "VIOLATED": 0, "UNKNOWN": 0}
            for s in m.specs:
                t1 = time.perf_counter()
                rs = check_spec(s, m.name, opts)
                dt = time.perf_counter() - t1
                secs += dt
                slowest.append((dt, f"{m.name.rsplit('.', 1)[-1]}:{s.name}"))
                for r in rs:
                    mc[r.verdict] += 1
                    want = m.expected.get((s.name, r.property))
                    if want is not None and want != r.verdict:
                        mismatches.append(f"{m.name} {s.name} / {r.property}: "
                                          f"expected {want}, got {r.verdict}")
            for k in counts:
                counts[k] += mc[k]
            total += secs
            rows.append([m.name.rsplit(".", 1)[-1], str(len(m.specs)), str(sum(mc.values())),
                         str(mc["PROVEN"]), str(mc["VIOLATED"]), str(mc["UNKNOWN"]), _s(secs)])
    _table(["module", "specs", "props", "proven", "violated", "unknown", "check s"], rows, {0})
    n_specs = sum(len(m.specs) for m in modules)
    print(f"total: {n_specs} specs, {sum(counts.values())} properties "
          f"({counts['PROVEN']} proven, {counts['VIOLATED']} violated, "
          f"{counts['UNKNOWN']} unknown); loading {load:.2f} s")
    verdict = "met" if total <= 10.0 else "NOT MET"
    print(f"sequential check_spec wall time: {total:.2f} s   (target <= 10 s: {verdict})")
    slowest.sort(reverse=True)
    print("slowest specs: " + ", ".join(f"{n} {t:.2f} s" for t, n in slowest[:3]))
    if mismatches:
        print(f"verdicts differing from the modules' EXPECTED ({len(mismatches)}):")
        for x in mismatches:
            print(f"  MISMATCH {x}")
    else:
        print("every verdict agrees with the modules' EXPECTED tables")
    cli = _cli()
    jobs = False
    if cli is not None:
        try:
            h = subprocess.run([cli, "check", "--help"], capture_output=True, text=True,
                               timeout=60, cwd=ROOT)
            jobs = "--jobs" in h.stdout
        except (OSError, subprocess.TimeoutExpired):
            jobs = False
    if not jobs:
        print("frob-check check has no --jobs option (yet): parallel run not measured")
        return
    assert cli is not None
    for extra in ([], ["--jobs", "2"]):
        with tempfile.TemporaryDirectory(prefix="bench_cli_") as out:
            cmd = [cli, "check", "examples/", *extra, "--out", out]
            t1 = time.perf_counter()
            try:
                proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                                      cwd=ROOT)
                wall = time.perf_counter() - t1
                code = str(proc.returncode)
            except subprocess.TimeoutExpired:
                wall, code = 300.0, "timeout"
        shown = " ".join(["frob-check", "check", "examples/", *extra, "--out", "<tmp>"])
        verdict = "met" if wall <= 10.0 else "NOT MET"
        print(f"{shown}: {wall:.2f} s wall (exit {code}, process start included; "
              f"target <= 10 s: {verdict})")


# -- 2. scaling ----------------------------------------------------------------------------

def scaling() -> dict[tuple[int, str], tuple[str, float | None]]:
    print()
    print("== 2. scaling: N tasks in parallel (turn; drive; turn), check_spec "
          f"(solver timeout {SOLVER_TIMEOUT:g} s per call, dt {DT:g} s) ==")
    for v, why in WHY.items():
        print(f"  {v:<14} {why}")
    rows = []
    got: dict[tuple[int, str], tuple[str, float | None]] = {}
    bad: list[str] = []
    for n in NS:
        for v, want in VARIANTS.items():
            verdict, reason, sec = checked(n, v)
            got[n, v] = (verdict, sec)
            ok = "ok" if verdict == want else "MISMATCH"
            if verdict != want:
                bad.append(f"MISMATCH N={n} {v}: expected {want}, got {verdict}: {reason}")
            target = ""
            if v == "timing" and n in (16, 32):
                limit = 10.0 if n == 16 else 60.0
                met = sec is not None and sec <= limit and verdict == "PROVEN"
                target = f"proof <= {limit:g} s: {'met' if met else 'NOT MET'}"
            what = "to proof" if want == "PROVEN" else "to cex"
            rows.append([str(n), v, want, verdict, ok, _s(sec), what, target])
    _table(["N", "variant", "expected", "verdict", "", "time s", "", "target"], rows,
           {1, 2, 3, 4, 6, 7})
    for b in bad:
        print(b)
    if not bad:
        print("every verdict is the expected one")
    verdict, reason, _ = checked(64, "unsafe", "fold")
    print(f"note: the same 64 tasks as a left fold of both(): {verdict} ({reason})")
    return got


# -- 3. spin side by side ---------------------------------------------------------------------

def spin_side(frob: dict[tuple[int, str], tuple[str, float | None]]) -> None:
    print()
    print("== 3. spin on the equivalent untimed Promela model (safety, partial-order "
          f"reduction; {SPIN_LIMIT:g} s limit per step) ==")
    version = spin_version()
    if version is None:
        print("spin not available")
        return
    print(f"{version}; gcc -O2 -DSAFETY. Untimed: the timing-only-safe variant is UNSAFE for "
          "spin")
    print("(its staggered waits order nothing), so spin reports a violation the timed checker "
          "rightly does not.")
    rows = []
    exploded: dict[str, int] = {}
    for n in NS:
        for v in ("unsafe", "arbitrated", "timing"):
            if v in exploded:
                run = SpinRun(f"not run (N={exploded[v]} exceeded {SPIN_LIMIT:g} s)", None, None,
                              None)
            else:
                run = run_spin(n, v, SPIN_LIMIT)
                if run.verdict in ("timeout", "out of memory"):
                    exploded[v] = n
            total = f">{SPIN_LIMIT:g} s" if run.verdict == "timeout" or run.verdict.startswith(
                "not run") else _s(run.total)
            pan = f">{SPIN_LIMIT:g} s" if run.verdict == "timeout" or run.verdict.startswith(
                "not run") else _s(run.pan)
            fv, fs = frob.get((n, v), ("-", None))
            faster = ""
            if n >= 8 and fs is not None:
                spin_total = run.total if run.total is not None else float("inf")
                faster = "yes" if fs < spin_total else "NO"
            expect = "safe" if v == "arbitrated" else "VIOLATED"
            note = "" if run.verdict in (expect, "timeout") or run.verdict.startswith(
                "not run") else f"MISMATCH: expected {expect}"
            if v == "timing" and run.verdict == "VIOLATED":
                note = "untimed: unsafe for spin"
            rows.append([str(n), v, run.verdict, "-" if run.states is None else str(run.states),
                         total, pan, f"{fv} {_s(fs)}", faster, note])
    _table(["N", "variant", "spin", "states", "spin+gcc+pan s", "pan s", "frob-check s",
            "frob faster (N>=8)", "note"], rows, {1, 2, 6, 7, 8})
    print("target: frob-check faster than spin's total (spin -a + gcc + pan) from N = 8")


def main() -> None:
    t0 = time.perf_counter()
    print(f"checker benchmark: Python {platform.python_version()}, z3 {z3.get_version_string()}, "
          f"{os.cpu_count()} CPU(s)")
    print()
    suite()
    frob = scaling()
    spin_side(frob)
    print()
    print(f"benchmark wall time: {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
