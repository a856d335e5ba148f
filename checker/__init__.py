"""Lowering of frob_spec tasks to hybrid automata and their verification with Z3; home of the
frob-check CLI."""

from checker.allocator import keep_freed_memory

# every entry point (the CLI, the workers, the tests, the soak) makes Z3 contexts by the
# hundred; see checker.allocator for why the allocator keeps what they free
keep_freed_memory()

__all__: list[str] = []
