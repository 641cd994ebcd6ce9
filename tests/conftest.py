import pytest

from harness.toolchain import Toolchain


@pytest.fixture(scope="session")
def toolchain() -> Toolchain:
    tc = Toolchain.locate()
    tc.require_openfoam()
    return tc
