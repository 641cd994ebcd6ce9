"""Find OpenFOAM and our built solvers; give the environment to run them in.

Debian's OpenFOAM v1912 lives in /usr (binaries in /usr/bin, libraries in /usr/lib, etc
tree in /usr/share/openfoam/etc). Every OpenFOAM tool needs FOAM_ETC and WM_PROJECT_DIR,
and ours need the build folder's bin/ and lib/ on PATH and LD_LIBRARY_PATH.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from .errors import HarnessError

REPO_ROOT = Path(__file__).resolve().parents[1]
FIX = "run `make setup` in the repository"

#: The applications and library that solvers/Allwmake builds.
OUR_APPS = ("proppantClosureTable", "concentrationTransportFoam", "fracturePICFoam")
OUR_LIBS = ("libproppantModels.so", "libproppantParcels.so", "libproppantDecompose.so")


@dataclass(frozen=True)
class Toolchain:
    project_dir: Path  # Debian's WM_PROJECT_DIR (/usr/share/openfoam)
    build_dir: Path  # our git-ignored build folder

    @classmethod
    def locate(cls) -> Toolchain:
        project = Path(os.environ.get("HARNESS_FOAM_PROJECT_DIR", "/usr/share/openfoam"))
        build = Path(os.environ.get("HARNESS_BUILD_DIR", REPO_ROOT / "build"))
        return cls(project_dir=project, build_dir=build)

    @property
    def etc_dir(self) -> Path:
        return self.project_dir / "etc"

    @property
    def bin_dir(self) -> Path:
        return self.build_dir / "platforms" / "bin"

    @property
    def lib_dir(self) -> Path:
        return self.build_dir / "platforms" / "lib"

    @property
    def source_tree(self) -> Path:
        return self.build_dir / "openfoam-src"

    # -- checks ----------------------------------------------------------------------------
    def require_openfoam(self) -> None:
        if not (self.etc_dir / "controlDict").is_file() or shutil.which("blockMesh") is None:
            raise HarnessError(
                f"OpenFOAM not found (expected Debian's package: {self.etc_dir}/controlDict "
                f"and blockMesh on PATH); {FIX}"
            )

    def solver(self, name: str) -> Path:
        """Path of one of our applications, or a stock one on PATH."""
        ours = self.bin_dir / name
        if ours.is_file():
            return ours
        if name in OUR_APPS:
            raise HarnessError(f"solver '{name}' is not built ({ours} missing); {FIX}")
        stock = shutil.which(name)
        if stock is None:
            raise HarnessError(f"OpenFOAM application '{name}' not found; {FIX}")
        return Path(stock)

    # -- environment -----------------------------------------------------------------------
    @cached_property
    def environment(self) -> dict[str, str]:
        env = dict(os.environ)
        env["FOAM_ETC"] = str(self.etc_dir)
        env["WM_PROJECT_DIR"] = str(self.project_dir)
        env["WM_PROJECT"] = "OpenFOAM"
        env["PATH"] = os.pathsep.join([str(self.bin_dir), env.get("PATH", "")])
        env["LD_LIBRARY_PATH"] = os.pathsep.join(
            p for p in (str(self.lib_dir), env.get("LD_LIBRARY_PATH", "")) if p
        )
        # OpenMPI refuses root without these, and 2 cores need oversubscription.
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
        # Off-screen figures through EGL, no X server.
        env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
        return env

    def environment_in(self, cwd: Path | None) -> dict[str, str]:
        """The environment for a process started in cwd (OpenFOAM warns when PWD differs)."""
        env = dict(self.environment)
        if cwd is not None:
            env["PWD"] = str(Path(cwd).resolve())
        return env

    def version(self) -> str:
        """Installed OpenFOAM package version (Debian's dpkg), or 'unknown'."""
        try:
            out = subprocess.run(
                ["dpkg-query", "-W", "-f=${Version}", "openfoam"],
                capture_output=True,
                text=True,
                check=True,
            )
            return out.stdout.strip() or "unknown"
        except (OSError, subprocess.CalledProcessError):
            return "unknown"

    def run(
        self, args: list[str], cwd: Path | None = None, **kw: Any
    ) -> subprocess.CompletedProcess[str]:
        """Run an OpenFOAM command to completion in our environment, capturing output."""
        return subprocess.run(
            args, cwd=cwd, env=self.environment_in(cwd), capture_output=True, text=True, **kw
        )
