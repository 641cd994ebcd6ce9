import pytest

from harness.errors import HarnessError
from harness.toolchain import Toolchain


def test_environment_has_what_openfoam_tools_need(toolchain):
    env = toolchain.environment
    assert env["FOAM_ETC"].endswith("openfoam/etc")
    assert env["WM_PROJECT_DIR"].endswith("openfoam")
    assert str(toolchain.bin_dir) in env["PATH"].split(":")
    assert env["OMPI_ALLOW_RUN_AS_ROOT"] == "1"


def test_blockmesh_runs_in_that_environment(toolchain):
    out = toolchain.run(["blockMesh", "-help"], timeout=30)
    assert out.returncode == 0, out.stderr


def test_unbuilt_solver_names_the_fix(tmp_path, monkeypatch):
    monkeypatch.setenv("HARNESS_BUILD_DIR", str(tmp_path))
    with pytest.raises(HarnessError, match="make setup"):
        Toolchain.locate().solver("proppantClosureTable")


def test_missing_openfoam_names_the_fix(tmp_path, monkeypatch):
    monkeypatch.setenv("HARNESS_FOAM_PROJECT_DIR", str(tmp_path))
    with pytest.raises(HarnessError, match="make setup"):
        Toolchain.locate().require_openfoam()
