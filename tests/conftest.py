"""Settings for the whole test run."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest
from hypothesis import HealthCheck, settings
from hypothesis.database import DirectoryBasedExampleDatabase

from checker.cli import CACHE_ENV

# The suite is not a lottery: by default every property-based test draws the same inputs on
# every run (derandomised, so no example database either). ``make explore``
# (HYPOTHESIS_PROFILE=explore) draws fresh ones and keeps failures in .hypothesis/; a failure
# it finds belongs in the test as an @example (or in tests/checker/test_regressions.py).
_DB = DirectoryBasedExampleDatabase(".hypothesis/examples")
# Nor a stopwatch: how long an example or drawing an input takes depends on the machine's
# load, so neither the per-example deadline nor the health check that fails a slow draw is
# on (a test that sets its own list of health checks adds too_slow to it).
_TIMING = [HealthCheck.too_slow]
settings.register_profile("ci", derandomize=True, database=None, print_blob=True,
                          deadline=None, suppress_health_check=_TIMING)
settings.register_profile("explore", derandomize=False, database=_DB, print_blob=True,
                          max_examples=400, deadline=None, suppress_health_check=_TIMING)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(autouse=True, scope="session")
def _verdict_cache_outside_the_repo(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """Commands the tests run use a verdict cache in a temporary folder, not the
    working directory's default one."""
    old = os.environ.get(CACHE_ENV)
    os.environ[CACHE_ENV] = str(tmp_path_factory.mktemp("frob-cache"))
    yield
    if old is None:
        os.environ.pop(CACHE_ENV, None)
    else:
        os.environ[CACHE_ENV] = old
