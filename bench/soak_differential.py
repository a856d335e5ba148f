"""Soak the checker with the differential harness: many drawn specs, each checked and run.

    python bench/soak_differential.py --specs 20000 --jobs 2            # local workers
    python bench/soak_differential.py --specs 20000 --ray auto          # a Ray cluster

Seed ``i`` draws spec ``i`` of the grammar (:func:`checker.difftest.soak.spec_of`) and its
environments; each is judged by :func:`checker.difftest.oracle.judge` on the fuzz
campaign's back ends (:func:`checker.campaign.backend`). Every property's check is bounded
(``--timeout``), every run is :data:`~checker.difftest.grammar.BOUND` ticks at most, and
every job has a wall limit (``--wall``): a job that raises, hangs or kills its worker is a
finding, never the end of the soak. The state (seeds done, findings, counts) is written
atomically to ``OUT/state.json`` after every batch, so a soak that stops resumes where it
was (run the same command again). Each finding is written to ``OUT/findings/seed-N.py``
(the spec module, runnable with ``frob-check check``, its environment as ``ENV``) and
``seed-N.json`` (term, environments, verdicts, findings); the first few of each kind are
also shrunk (``shrunk-N.py``). ``python -m checker.difftest replay OUT/findings/seed-N.json``
judges one again. Exit status: 0 no finding, 1 findings.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from checker.campaign import backend
from checker.difftest.soak import SoakJob, SoakOutcome, soak_one
from frob_spec.atomic import write_atomically

STATE_VERSION = 1
SHRINK_PER_KIND = 3  # findings of one kind that are shrunk


def _intervals(seeds: set[int]) -> list[list[int]]:
    out: list[list[int]] = []
    for s in sorted(seeds):
        if out and out[-1][1] == s:
            out[-1][1] = s + 1
        else:
            out.append([s, s + 1])
    return out


def _seeds(intervals: list[list[int]]) -> set[int]:
    return {s for lo, hi in intervals for s in range(lo, hi)}


class Soak:
    def __init__(self, args: argparse.Namespace) -> None:
        self.args = args
        self.out = Path(args.out)
        self.state_file = self.out / "state.json"
        self.config = {"size": args.size, "timeout": args.timeout, "wall": args.wall,
                       "inside": args.inside, "outside": args.outside}
        self.done: set[int] = set()
        self.findings: list[dict[str, Any]] = []
        self.kinds: Counter[str] = Counter()
        self.verdicts: Counter[str] = Counter()
        self.errors = 0
        self.skipped = 0  # specs too big to judge
        self.slowest: list[list[float]] = []  # [seconds, seed] of the slowest specs
        self.seconds = 0.0  # wall seconds of earlier sessions
        self.runs = 0
        self.shrinks: Counter[str] = Counter()  # findings of each kind sent to be shrunk
        self.asked: set[int] = set()
        if self.state_file.is_file() and not args.fresh:
            self._load()

    def _load(self) -> None:
        st = json.loads(self.state_file.read_text())
        if st.get("version") != STATE_VERSION or st.get("config") != self.config:
            sys.exit(f"{self.state_file} is of another soak ({st.get('config')}); give "
                     "--fresh to start again, or another --out")
        self.done = _seeds(st["done"])
        self.findings = st["findings"]
        self.kinds = Counter(st["kinds"])
        self.verdicts = Counter(st["verdicts"])
        self.errors = st["errors"]
        self.skipped = st.get("skipped", 0)
        self.slowest = st.get("slowest", [])
        self.seconds = st["seconds"]
        self.runs = st.get("runs", 0)
        self.shrinks = Counter(st.get("shrinks", {}))

    def save(self, session: float) -> None:
        st = {"version": STATE_VERSION, "config": self.config, "done": _intervals(self.done),
              "specs": len(self.done), "runs": self.runs, "seconds": self.seconds + session,
              "findings": self.findings, "kinds": dict(self.kinds),
              "verdicts": dict(self.verdicts), "errors": self.errors,
              "skipped": self.skipped, "slowest": self.slowest,
              "shrinks": dict(self.shrinks)}
        write_atomically(self.state_file, json.dumps(st, indent=1, sort_keys=True) + "\n")

    def record(self, o: SoakOutcome) -> None:
        self.done.add(o.seed)
        self.runs += o.runs
        self.skipped += o.skipped
        self.slowest = sorted([*self.slowest, [round(o.seconds, 2), o.seed]], reverse=True)[:10]
        for p, v in o.verdicts.items():
            self.verdicts[f"{_kind(p)}:{v}"] += 1
        if o.error is not None:
            self.errors += 1
        if not o.finding:
            return
        kinds = list(o.signatures) or [o.error.split(":", 1)[0] if o.error else "error"]
        for k in kinds:
            self.kinds[k] += 1
        files = self._write(o)
        self.findings.append({"seed": o.seed, "kinds": kinds, "files": files,
                              "error": None if o.error is None else o.error.splitlines()[0]})

    def _write(self, o: SoakOutcome) -> list[str]:
        folder = self.out / "findings"
        files = []
        j = o.judgement or {}
        if o.shrunk and "source" in o.shrunk:
            path = folder / f"shrunk-{o.seed}.py"
            write_atomically(path, _module(o.shrunk, o.seed, "shrunk"))
            files.append(str(path))
        if "source" in j:
            path = folder / f"seed-{o.seed}.py"
            if not path.exists() or not o.shrunk:
                write_atomically(path, _module(j, o.seed, o.error or ""))
            files.append(str(path))
        data = {"seed": o.seed, "seconds": round(o.seconds, 3), "signatures": o.signatures,
                "error": o.error, "verdicts": o.verdicts, "judgement": j, "shrunk": o.shrunk}
        path = folder / f"seed-{o.seed}.json"
        write_atomically(path, json.dumps(data, indent=1, sort_keys=True, default=str) + "\n")
        files.append(str(path))
        return files

    # -- the loop ------------------------------------------------------------------------------
    def job(self, seed: int, shrink: float = 0.0) -> SoakJob:
        a = self.args
        return SoakJob(seed, a.size, a.timeout, a.wall, a.inside, a.outside, shrink)

    def run(self) -> int:
        a = self.args
        todo = [s for s in range(a.start, a.start + a.specs) if s not in self.done]
        t0 = time.perf_counter()
        first = len(self.done)
        batch = a.batch or 64 * max(1, a.jobs)  # few ends of batch, where a worker idles
        stop_at = None if a.minutes is None else t0 + 60 * a.minutes
        print(f"soak: {len(todo)} spec(s) to judge ({first} done before), {a.jobs} worker(s)"
              f"{' on Ray ' + a.ray if a.ray else ''}; state in {self.state_file}",
              flush=True)
        retry: list[SoakJob] = []
        while todo or retry:
            try:
                with backend(soak_one, a.jobs, a.ray) as mapper:
                    while todo or retry:
                        if stop_at is not None and time.perf_counter() > stop_at:
                            todo = []
                            retry = []
                            break
                        fresh = max(0, batch - len(retry))
                        jobs = retry + [self.job(s) for s in todo[:fresh]]
                        del todo[:fresh]
                        retry = []
                        outcomes = mapper(jobs)
                        self._take(outcomes, retry)
                        self.save(time.perf_counter() - t0)
                        self._progress(t0, first, len(todo))
            except BrokenProcessPool:
                # a worker died (a crash in native code, the memory limit, the watchdog):
                # judge that batch's jobs one by one, each in a pool of its own
                for j in jobs:
                    self._take([_alone(j)], retry)
                self.save(time.perf_counter() - t0)
        session = time.perf_counter() - t0
        self.save(session)
        return self.report(session, len(self.done) - first)

    def _take(self, outcomes: list[SoakOutcome], retry: list[SoakJob]) -> None:
        for o in outcomes:
            new = [k for k in o.signatures if self.shrinks[k] < SHRINK_PER_KIND]
            if new and self.args.shrink > 0 and o.shrunk is None and o.seed not in self.asked:
                self.shrinks.update(new)
                self.asked.add(o.seed)
                retry.append(self.job(o.seed, self.args.shrink))  # again, shrinking it
                continue
            self.record(o)

    def _progress(self, t0: float, first: int, left: int) -> None:
        n = len(self.done) - first
        dt = time.perf_counter() - t0
        rate = n / dt if dt > 0 else 0.0
        eta = left / rate if rate > 0 else float("inf")
        print(f"  {len(self.done)} done, {rate:.2f} specs/s, {len(self.findings)} finding(s) "
              f"({', '.join(f'{k} {v}' for k, v in sorted(self.kinds.items()) if v)}), "
              f"{left} left, ~{eta / 60:.0f} min", flush=True)

    def report(self, session: float, judged: int) -> int:
        rate = judged / session if session > 0 else 0.0
        rep = {"specs": len(self.done), "judged_now": judged, "seconds_now": round(session, 1),
               "specs_per_second": round(rate, 3), "runs": self.runs,
               "findings": len(self.findings), "kinds": dict(sorted(self.kinds.items())),
               "errors": self.errors, "skipped": self.skipped, "slowest": self.slowest,
               "verdicts": dict(sorted(self.verdicts.items())),
               "config": self.config, "jobs": self.args.jobs, "ray": self.args.ray}
        write_atomically(self.out / "report.json", json.dumps(rep, indent=1) + "\n")
        print(f"soak: {judged} spec(s) in {session:.0f} s = {rate:.2f} specs/s "
              f"({len(self.done)} in all, {self.runs} runs, {self.skipped} too big to judge); "
              f"{len(self.findings)} finding(s), {self.errors} error(s)")
        for k, v in sorted(self.kinds.items()):
            if v:
                print(f"  {v:6d}  {k}")
        print(f"  findings in {self.out / 'findings'}, report in {self.out / 'report.json'}")
        return 1 if self.findings else 0


def _alone(job: SoakJob) -> SoakOutcome:
    """``job`` in a worker process of its own: one that dies is itself the finding."""
    try:
        with backend(soak_one, 2) as mapper:
            return mapper([job])[0]
    except BrokenProcessPool:
        return SoakOutcome(job.seed, 0.0, error="worker died: the process judging this spec "
                           "ended (a native crash, the memory limit or the watchdog)")


def _kind(prop: str) -> str:
    if prop[1:].isdigit():
        return "deadline" if prop[0] == "d" else "monitor"
    return prop


def _module(j: dict[str, Any], seed: int, what: str) -> str:
    """A finding as a spec module: the spec, then its verdicts, findings and environments."""
    lines = [j["source"].rstrip("\n"), "", "",
             f"# -- differential harness: seed {seed} {what}".rstrip(), "#",
             "# checker verdicts:"]
    for p, v in j.get("verdicts", {}).items():
        lines.append(f"#   {p}: {v} ({j.get('reasons', {}).get(p, '')[:110]})")
    lines.append("# findings:")
    for f in j.get("findings", []):
        lines.append(f"#   [{f['kind']}] env {f['env']}, {f['property']}: "
                     f"{f['message'].splitlines()[0][:200]}")
    lines.append("# ENV: the environments (event -> [[tick, value]], sensor -> [[from tick, "
                 "reading]]); judge again with python -m checker.difftest replay FILE.json")
    lines.append(f"ENV = {j.get('envs', [])!r}")  # Python, not JSON: null would not load
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--specs", type=int, default=20000, help="seeds to judge (default 20000)")
    p.add_argument("--start", type=int, default=0, help="the first seed")
    p.add_argument("--jobs", type=int, default=2, help="worker processes (1: this process)")
    p.add_argument("--ray", default=None, help="a Ray address (auto, local) instead")
    p.add_argument("--out", default="out/soak", help="state, report and findings")
    p.add_argument("--timeout", type=float, default=0.5, help="seconds per property's check")
    p.add_argument("--wall", type=float, default=30.0, help="seconds per spec at most")
    p.add_argument("--inside", type=int, default=2, help="runs within the assumptions")
    p.add_argument("--outside", type=int, default=1, help="runs breaking one assumption")
    p.add_argument("--size", type=int, default=8, help="task leaves per spec at most")
    p.add_argument("--shrink", type=float, default=60.0,
                   help=f"seconds to shrink each of the first {SHRINK_PER_KIND} findings of "
                        "a kind (0: none)")
    p.add_argument("--batch", type=int, default=0, help="jobs per batch (default 64 x jobs)")
    p.add_argument("--minutes", type=float, default=None, help="stop after this long")
    p.add_argument("--fresh", action="store_true", help="forget the state and start again")
    args = p.parse_args(argv)
    return Soak(args).run()


if __name__ == "__main__":
    sys.exit(main())

