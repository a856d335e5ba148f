"""Settings for the whole test run."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

from checker.cli import CACHE_ENV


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
