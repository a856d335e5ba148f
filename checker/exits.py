"""The exit codes of ``frob-check``: one table every command returns from.

====  ==============  ====================================================================
code  name            meaning
====  ==============  ====================================================================
0     ``OK``          success: every property proven (or, with ``--expected``, every
                      verdict as recorded), a run ended done, no alarm, a counterexample
                      reproduced, every certificate verified
1     ``FAILED``      something is wrong with what was checked: a property violated, a
                      verdict other than the recorded one, a run that failed, conflicted
                      or faulted, a cross-check alarm, a crashed fuzz run, a counterexample
                      not reproduced, a certificate that did not verify or is stale
2     ``UNDECIDED``   nothing is wrong, but something is not decided: a property
                      UNKNOWN, a run stopped by its duration limit
3     ``ERROR``       the user's input is wrong: bad arguments, a spec error, nothing to
                      check (no spec at a path given), a malformed world, scenario,
                      trace, counterexample or proofs folder, a file that cannot be
                      written (named with its file and line, with a hint, no traceback)
4     ``INTERNAL``    a bug in frob-check itself: an exception it did not expect (one
                      line asking to report it; the traceback with ``--traceback`` or
                      ``FROB_TRACEBACK=1``)
130   ``INTERRUPTED`` stopped by Ctrl-C
====  ==============  ====================================================================

When one command has several outcomes (a spec error beside a violation, a run that hit its
duration limit *and* raised a cross-check alarm), the exit code is the most severe of them,
in the order ``INTERRUPTED`` > ``INTERNAL`` > ``ERROR`` > ``FAILED`` > ``UNDECIDED`` >
``OK`` (:func:`worst`): an alarm is never hidden by a duration limit, a violation never by
an unknown, and a spec error, whose spec was not checked at all, outranks what the other
specs showed.

>>> worst(Exit.UNDECIDED, Exit.FAILED)
<Exit.FAILED: 1>
>>> worst()
<Exit.OK: 0>
"""

from __future__ import annotations

from enum import IntEnum

__all__ = ["Exit", "SEVERITY", "worst", "of_verdict"]


class Exit(IntEnum):
    """An exit code of ``frob-check`` (see the module docstring)."""

    OK = 0
    FAILED = 1
    UNDECIDED = 2
    ERROR = 3
    INTERNAL = 4
    INTERRUPTED = 130


SEVERITY: tuple[Exit, ...] = (Exit.OK, Exit.UNDECIDED, Exit.FAILED, Exit.ERROR, Exit.INTERNAL,
                              Exit.INTERRUPTED)
"""The exit codes from the least to the most severe: :func:`worst` picks by this order."""

_RANK = {code: i for i, code in enumerate(SEVERITY)}

_VERDICT = {"PROVEN": Exit.OK, "VIOLATED": Exit.FAILED, "UNKNOWN": Exit.UNDECIDED,
            "ERROR": Exit.ERROR}


def worst(*codes: int) -> Exit:
    """The most severe of ``codes`` (``OK`` when there are none).

    Raises
    ------
    ValueError
        A code that is not one of :class:`Exit`.
    """
    return max((Exit(c) for c in codes), key=_RANK.__getitem__, default=Exit.OK)


def of_verdict(verdict: str) -> Exit:
    """The exit code a property's verdict stands for on its own.

    >>> [int(of_verdict(v)) for v in ("PROVEN", "VIOLATED", "UNKNOWN", "ERROR")]
    [0, 1, 2, 3]
    """
    return _VERDICT[verdict]
