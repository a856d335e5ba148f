"""The stream diagrams of sec. 3.1 of the paper, reproduced as tests.

Each diagram is copied from the paper's text as printed and parsed by
:func:`parse_row` (``_`` / ``__``: no occurrence, ``|``: an occurrence with value
``()``, ``T`` / ``F``: booleans, numbers, other words: values). Our copy of the
paper was extracted from a PDF and some rows are damaged: rows of one diagram
have different lengths and no semantics reproduces them. Where the printed rows
are consistent they are tested verbatim; where not, the test says so and uses the
minimal repair that only re-inserts tokens assumed lost in extraction (rows end
with "...", so a shorter row is a prefix of the longer stream). Semantics tested:
switches are immediate (the new value counts at the tick of the event) and
``whenE`` does not fire at tick 0.
"""

from __future__ import annotations

from typing import Any

import pytest

from frob_spec import (
    NO_EVENT,
    const,
    local_time,
    recursive,
    sample,
    sensor,
    sensor_event,
    step,
    step_accum,
    switch,
    till,
    when,
)

# ---------------------------------------------------------------------------------------------
# the diagram rows as printed (frob-paper.txt, sec. 3.1)

STEP_E = r"\_\_ \_\_ a1 \_\_ a2 \_\_ \_\_ a3 a4 \_\_ a5 \_\_ \_\_ ..."
STEP_B = "a0 a0 a1 a1 a2 a2 a2 a2 a2 a3 a4 a4 a5 a5 a5 ..."
COUNTER_LBP = r"\_ \_ | \_ | | \_ \_ \_ | | \_ \_ \_ | \_ \_ ..."
COUNTER = "0 0 1 1 2 3 3 3 3 4 4 4 5 5 5 ..."
WHEN_B = "F F F T T F T T T F F T F ...."
WHEN_E = r"\_ \_ | \_ | \_ | \_ \_ \_ | \_ ...."


def parse_row(row: str) -> list[Any]:
    """Tokens of a printed diagram row: None for no occurrence, () for ``|``."""
    out: list[Any] = []
    for tok in row.replace("\\_", "_").split():
        if set(tok) == {"."}:
            break
        if set(tok) == {"_"}:
            out.append(None)
        elif tok == "|":
            out.append(())
        elif tok in ("T", "F"):
            out.append(tok == "T")
        elif tok.lstrip("-").isdigit():
            out.append(int(tok))
        else:
            out.append(tok)
    return out


def as_stream(xs: list[Any]) -> list[Any]:
    """An event row as sample() returns it (NO_EVENT where None)."""
    return [NO_EVENT if x is None else x for x in xs]


def inserted_only(printed: list[Any], repaired: list[Any]) -> bool:
    """``repaired`` is ``printed`` with tokens inserted (nothing changed or dropped)."""
    it = iter(repaired)
    return all(any(x == y for y in it) for x in printed)


def test_parser() -> None:
    assert parse_row(r"\_\_ a1 | T F 3 ...") == [None, "a1", (), True, False, 3]
    assert parse_row(STEP_E)[:3] == [None, None, "a1"]


# ---------------------------------------------------------------------------------------------
# stepB:  e : __ __ a1 __ a2 ...   /   a0 `stepB` e : a0 a0 a1 ...

def test_step_rows_as_printed_agree_on_their_first_seven_ticks() -> None:
    e, b = parse_row(STEP_E), parse_row(STEP_B)
    assert sample(step("a0", sensor_event("e")), e=e[:7]) == b[:7]


def test_step_rows_as_printed_are_inconsistent() -> None:
    # The printed e row has 13 entries and a3 at tick 7, but the printed step row
    # still shows a2 at ticks 7 and 8 and a3 at tick 9: no stepB gives both.
    e, b = parse_row(STEP_E), parse_row(STEP_B)
    assert (len(e), len(b)) == (13, 15)
    assert sample(step("a0", sensor_event("e")), e=e)[:len(e)] != b[:len(e)]


def test_step_repaired() -> None:
    # Repair: two "__" lost between a2 and a3 (after the fifth token of e).
    printed = parse_row(STEP_E)
    e = [*printed[:7], None, None, *printed[7:]]
    assert inserted_only(printed, e) and len(e) == 15
    assert sample(step("a0", sensor_event("e")), e=e) == parse_row(STEP_B)


# ---------------------------------------------------------------------------------------------
# counter = 0 `stepAccumB` lbp -=> (+1)

def counter_b() -> Any:
    return step_accum(0, sensor_event("lbp").tag(lambda n: n + 1))


def test_counter_rows_as_printed_agree_up_to_tick_9() -> None:
    lbp, counter = parse_row(COUNTER_LBP), parse_row(COUNTER)
    assert sample(counter_b(), lbp=lbp[:10]) == counter[:10]


def test_counter_rows_as_printed_are_inconsistent() -> None:
    # 17 lbp entries against 15 counter values; presses at ticks 9 and 10 would make the
    # counter 5 at tick 10, but it is printed as 4 until tick 12.
    lbp, counter = parse_row(COUNTER_LBP), parse_row(COUNTER)
    assert (len(lbp), len(counter)) == (17, 15)
    assert sample(counter_b(), lbp=lbp)[10] == 5 != counter[10]


def test_counter_repaired() -> None:
    # Repair: two "_" lost between the presses printed at ticks 9 and 10. The repaired
    # lbp row has 19 entries; the printed counter row is the first 15 of its counter.
    printed = parse_row(COUNTER_LBP)
    lbp = [*printed[:10], None, None, *printed[10:]]
    assert inserted_only(printed, lbp) and len(lbp) == 19
    got = sample(counter_b(), lbp=lbp)
    assert got[:15] == parse_row(COUNTER)
    assert got[15:] == [5, 6, 6, 6]
    # its first 15 entries are the row "_ _ | _ | | _ _ _ | _ _ | _ _"
    assert lbp[:15] == parse_row(r"\_ \_ | \_ | | \_ \_ \_ | \_ \_ | \_ \_")


def test_counter_is_immediate_not_delayed() -> None:
    # The printed counter is 1 at the tick of the first press (tick 2): immediate.
    assert sample(counter_b(), lbp=[None, None, ()]) == [0, 0, 1]


# ---------------------------------------------------------------------------------------------
# whenE: b : F F F T T F T T T F F T F   /   whenE b : _ _ | _ | _ | _ _ _ | _

def test_when_on_the_printed_b_row() -> None:
    # The printed b row rises at ticks 3, 6 and 11.
    got = sample(when(sensor("b")), b=parse_row(WHEN_B))
    assert got == as_stream(parse_row(r"\_ \_ \_ | \_ \_ | \_ \_ \_ \_ | \_"))


def test_when_rows_as_printed_are_inconsistent() -> None:
    # The printed whenE row has 4 occurrences (the first at tick 2, where b has been
    # F F F) but b rises only 3 times: no edge detector gives it.
    b, w = parse_row(WHEN_B), parse_row(WHEN_E)
    assert (len(b), len(w)) == (13, 12)
    assert sum(x == () for x in w) == 4
    assert sample(when(sensor("b")), b=b)[: len(w)] != as_stream(w)


# Every repair that only re-inserts lost tokens needs at least three of them (the b
# row needs a fourth rising edge); these are all five such repairs, (b, whenE b).
WHEN_REPAIRS = [
    ("F F F T F T F T T T F F T F", r"\_ \_ \_ | \_ | \_ | \_ \_ \_ \_ | \_"),
    ("F F F T F T F T T T F T F T F", r"\_ \_ \_ | \_ | \_ | \_ \_ \_ | \_"),
    ("F F F T T F T F T T F F T F", r"\_ \_ \_ | \_ \_ | \_ | \_ \_ \_ | \_"),
    ("F F T F T T F T T T F F T F", r"\_ \_ | \_ | \_ \_ | \_ \_ \_ \_ | \_"),
    ("F F T F T T F T T T F T F T F", r"\_ \_ | \_ | \_ \_ | \_ \_ \_ | \_"),
]


@pytest.mark.parametrize(("b_row", "w_row"), WHEN_REPAIRS)
def test_when_repaired(b_row: str, w_row: str) -> None:
    b, w = parse_row(b_row), parse_row(w_row)
    assert inserted_only(parse_row(WHEN_B), b) and inserted_only(parse_row(WHEN_E), w)
    assert len(b) - 13 + len(w) - 12 == 3
    assert sample(when(sensor("b")), b=b)[: len(w)] == as_stream(w)


def test_when_does_not_fire_at_tick_0() -> None:
    assert sample(when(sensor("b")), b=[True, True, False, True]) == as_stream(
        [None, None, None, ()])


# ---------------------------------------------------------------------------------------------
# color = red `switch` (lbp `snapshotE_` color ==> changeColor)

RED, YELLOW, GREEN = "Red", "Yellow", "Green"
red, yellow, green = const(RED), const(YELLOW), const(GREEN)


def change_color(old: str) -> Any:
    return yellow if old == RED else green if old == YELLOW else red


def paper_color() -> Any:
    """``color = red `switch` (lbp `snapshotE_` color ==> changeColor)``, literally.

    ``recursive`` gives the definition its own name; the self-reference sees the
    previous tick's colour (a same-tick snapshot of itself would be a causality loop).
    """
    lbp = sensor_event("lbp")
    return recursive(lambda color: red.switch(lbp.snapshot_(color).map(change_color)), RED)


def test_color_cycling() -> None:
    lbp = parse_row(r"\_ | \_ \_ | | \_ | \_ | \_")
    want = [RED, YELLOW, YELLOW, YELLOW, GREEN, RED, RED, YELLOW, YELLOW, GREEN, GREEN]
    assert sample(paper_color(), lbp=lbp) == want


def test_color_cycles_through_all_three_on_consecutive_presses() -> None:
    assert sample(paper_color(), lbp=[(), (), (), ()]) == [YELLOW, GREEN, RED, YELLOW]
    assert sample(paper_color(), lbp=[None, None]) == [RED, RED]


# ---------------------------------------------------------------------------------------------
# b1 `switch` (lbp -=> b2 .|. key ==> \x -> if x == 'A' then b3 else b4), and with till

def b_(n: int) -> Any:
    # b_n is n*100 plus its own local time (dt = 1), so a row shows which behaviour
    # is on and since when it was started
    return n * 100 + local_time()


def choose(x: str) -> Any:
    return b_(3) if x == "A" else b_(4)


LBP = [None, (), None, None, (), None, (), None]
KEY = [None, None, "A", None, "A", "z", None, "A"]


def test_switch_lbp_or_key() -> None:
    lbp, key = sensor_event("lbp"), sensor_event("key")
    b = switch(b_(1), lbp.tag(b_(2)) | key.map(choose))
    # tick 4: lbp and key together, the left one (lbp) wins; each switch restarts
    want = [100.0, 200.0, 300.0, 301.0, 200.0, 400.0, 200.0, 300.0]
    assert sample(b, lbp=LBP, key=KEY) == want


def test_till_lbp_or_key_only_first_counts() -> None:
    lbp, key = sensor_event("lbp"), sensor_event("key")
    b = till(b_(1), lbp.tag(b_(2)) | key.map(choose))
    want = [100.0, 200.0, 201.0, 202.0, 203.0, 204.0, 205.0, 206.0]
    assert sample(b, lbp=LBP, key=KEY) == want
    # the first occurrence is a key press 'z': b4 from then on
    assert sample(b, lbp=[None] * 4, key=[None, None, "z", "A"]) == [100.0, 101.0, 400.0,
                                                                     401.0]
