"""The pymunk physics runtime that executes frob_spec tasks on a simulated differential-drive
robot."""

__all__: list[str] = []
