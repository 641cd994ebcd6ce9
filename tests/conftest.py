import os

import pytest

from harness.toolchain import Toolchain

# `make test` runs the suite on every core (pytest-xdist), so an MPI test's ranks share the
# cores with another test's solver: ranks that spin while they wait for a message (Open
# MPI's default) then slow both by 5-10x. Waiting ranks yield the core instead.
os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")

#: The longest tests (minutes), started first so that no worker waits on one at the end.
LONGEST_FIRST = ("test_validate_quick_passes_and_writes_its_report",)


def pytest_collection_modifyitems(config, items):
    items.sort(key=lambda item: item.originalname not in LONGEST_FIRST)


@pytest.fixture(scope="session")
def toolchain() -> Toolchain:
    tc = Toolchain.locate()
    tc.require_openfoam()
    return tc
