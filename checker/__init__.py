"""Lowering of frob_spec tasks to hybrid automata and their verification with Z3; home of the
frob-check CLI."""

__all__: list[str] = []
