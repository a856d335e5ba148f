"""Deadlock and timelock: found with a confirmed counterexample, or proven."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from checker.check import CheckOptions, check_spec
from frob_spec import (
    StuckDetection,
    after,
    at_most,
    both,
    forever,
    pure,
    race,
    receive,
    send,
    set_state,
    spec,
    task,
    wait,
)
from frob_spec.trace import read_trace


def verdicts(t: Any, tmp_path: Path, **kw: Any) -> dict[str, Any]:
    return {r.property: r for r in check_spec(spec(t, name="t", **kw), "t",
                                              CheckOptions(out=tmp_path))}


@pytest.mark.parametrize(("make", "verdict"), [
    (lambda: receive("go"), "VIOLATED"),  # nobody sends
    (lambda: both(receive("go"), send("go")), "PROVEN"),
    # the message waits in the mailbox until the receive starts
    (lambda: both(send("go"), wait(after(1)).then(lambda _: receive("go"))), "PROVEN"),
    # each waits for the other to send first: a circular wait
    (lambda: both(receive("a").then(lambda _: send("b")),
                  receive("b").then(lambda _: send("a"))), "VIOLATED"),
    (lambda: both(receive("a").then(lambda _: send("b")),
                  send("a").then(lambda _: receive("b"))), "PROVEN"),
    # one message, two takers
    (lambda: both(receive("a"), both(receive("a"), send("a"))), "VIOLATED"),
    (lambda: race(receive("go"), wait(after(1))), "PROVEN"),  # the wait is cut off by the timer
])
def test_message_deadlocks(tmp_path: Path, make: Any, verdict: str) -> None:
    r = verdicts(make(), tmp_path)["no deadlock"]
    assert r.verdict == verdict, r.reason
    if verdict == "VIOLATED":
        last = read_trace(r.counterexample).ticks[-1]
        assert any(a["task"].startswith("receive(") for a in last["active"])


def test_waiting_for_an_excluded_event_is_a_deadlock(tmp_path: Path) -> None:
    stuck = StuckDetection.stuck
    assert verdicts(wait(stuck), tmp_path, assumptions=[at_most(stuck, 0)])[
        "no deadlock"].verdict == "VIOLATED"
    assert verdicts(wait(stuck), tmp_path)["no deadlock"].verdict == "PROVEN"


def test_instantaneous_loops_are_timelocks(tmp_path: Path) -> None:
    @task
    def spin() -> Any:
        while True:
            yield set_state(lambda s: s)

    for t in (forever(pure(1)), spin()):
        r = verdicts(t, tmp_path)["no timelock"]
        assert r.verdict == "VIOLATED"
        assert "instantaneous loop" in r.reason
    assert verdicts(wait(after(1)), tmp_path)["no timelock"].verdict == "PROVEN"
