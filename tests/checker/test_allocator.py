"""The allocator keeps what a Z3 context frees, so the next context does not fault it in."""

from __future__ import annotations

import resource

import pytest
import z3

from checker.allocator import keep_freed_memory


def test_a_new_context_reuses_the_memory_of_the_last() -> None:
    if not keep_freed_memory():
        pytest.skip("not glibc: the allocator is left as it is")
    z3.Context()  # the first one takes its memory from the kernel
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    for _ in range(10):
        z3.Context()  # made and freed at once
    faults = (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / 10
    # returned to the kernel each time it is about 4,100 page faults a context
    assert faults < 1500, faults
