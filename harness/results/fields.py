"""Read a finished case's fields into numpy arrays on its structured (ny, nx) grid.

foamlib parses the fields (float64); the grid comes from the case's own
constant/caseParameters (the one parameter dictionary), and the cell order is blockMesh's
for a single hex block: cell = ix + nx * iy.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from foamlib import FoamCase, FoamFieldFile, FoamFile

from ..case.methods import BALANCE_DIR, BALANCE_FILE, PARCEL_LOAD_DIR, PARCEL_LOAD_FILE
from ..errors import HarnessError


@dataclass(frozen=True)
class Grid:
    length: float
    height: float
    aperture: float
    nx: int
    ny: int

    @property
    def dx(self) -> float:
        return self.length / self.nx

    @property
    def dy(self) -> float:
        return self.height / self.ny

    @cached_property
    def x(self) -> np.ndarray:
        return (np.arange(self.nx) + 0.5) * self.dx

    @cached_property
    def y(self) -> np.ndarray:
        return (np.arange(self.ny) + 0.5) * self.dy

    @property
    def cell_area(self) -> float:
        return self.dx * self.dy

    def as_grid(self, values: np.ndarray) -> np.ndarray:
        values = np.asarray(values, dtype=float)
        if values.ndim == 0:
            return np.full((self.ny, self.nx), float(values))
        if values.shape == (3,) and self.nx * self.ny != 3:  # a uniform vector field
            return np.broadcast_to(values, (self.ny, self.nx, 3)).copy()
        if values.shape[0] != self.nx * self.ny:
            raise HarnessError(f"field has {values.shape[0]} cells, the grid {self.nx} x {self.ny}")
        return values.reshape((self.ny, self.nx) + values.shape[1:])


def parameters(case_dir: Path) -> dict[str, Any]:
    """The case's constant/caseParameters as plain values."""
    path = Path(case_dir) / "constant" / "caseParameters"
    if not path.is_file():
        raise HarnessError(f"{path} not found: not a harness case folder")
    values: dict[str, Any] = {str(k): v for k, v in FoamFile(path).as_dict().items()}
    return values


def read_grid(case_dir: Path) -> Grid:
    p = parameters(case_dir)
    return Grid(
        length=float(p["length"]),
        height=float(p["height"]),
        aperture=float(p["aperture"]),
        nx=int(p["cellsX"]),
        ny=int(p["cellsY"]),
    )


def time_names(case_dir: Path) -> list[str]:
    """Written times, in order, the initial time included."""
    return [t.name for t in FoamCase(case_dir)]


def read_field(case_dir: Path, time: str, name: str, grid: Grid | None = None) -> np.ndarray:
    """A cell field at a written time as a (ny, nx[, 3]) array."""
    grid = grid or read_grid(case_dir)
    path = Path(case_dir) / time / name
    if not path.is_file():
        raise HarnessError(f"field {name} not written at time {time} in {case_dir}")
    _check_complete(path)
    return grid.as_grid(np.asarray(FoamFieldFile(path).internal_field, dtype=float))


def _check_complete(path: Path) -> None:
    """Refuse a field file that stops short (a full disk, a killed writer): its brackets
    do not close. foamlib's parser can take minutes over such a file before it fails."""
    text = path.read_bytes()
    if not text.strip():
        raise HarnessError(f"{path} is empty")
    if text.count(b"{") != text.count(b"}") or text.count(b"(") != text.count(b")"):
        raise HarnessError(f"{path} is truncated: its brackets do not close")


def read_balance(case_dir: Path) -> pd.DataFrame:
    """The solver's proppant balance, one row per step, columns by the names in its header
    (the case's Method.balance says which is which). A run that went on from a written
    time (a rebalanced parallel run) starts another file there: the files are joined, each
    up to the next one's start."""
    return read_time_series(case_dir, BALANCE_DIR, BALANCE_FILE, "proppant balance")


def read_parcel_load(case_dir: Path) -> pd.DataFrame | None:
    """A parallel MP-PIC run's load imbalance at each written time and whether it stopped
    there to be re-split (fracturePICFoam's parcelLoadBalance); None where none was written
    (a serial run, the concentration method)."""
    if not (Path(case_dir) / PARCEL_LOAD_DIR).is_dir():
        return None
    return read_time_series(case_dir, PARCEL_LOAD_DIR, PARCEL_LOAD_FILE, "parcel load")


def read_time_series(case_dir: Path, folder: str, name: str, what: str) -> pd.DataFrame:
    """postProcessing/<folder>/<start time>/<name>: '# time ...' header, one row a line;
    the files of a run that went on from written times joined in time order, each up to
    the start of the next (its later rows were superseded)."""
    written = sorted(
        (Path(case_dir) / folder).glob(f"*/{name}"), key=lambda p: float(p.parent.name)
    )
    if not written:
        raise HarnessError(f"no {what} written in {case_dir} ({folder}/<start time>/{name})")
    frames, header0 = [], None
    for i, path in enumerate(written):
        header: list[str] = []
        with open(path) as fh:
            for line in fh:
                if not line.startswith("#"):
                    break
                header = line[1:].split()
        if not header or header[0] != "time":
            raise HarnessError(f"{path}: no column header ('# time ...') found")
        if header0 is not None and header != header0:
            raise HarnessError(f"{path}: columns {header} differ from {written[0]}'s {header0}")
        header0 = header
        with warnings.catch_warnings():  # a run stopped before its first row: no rows
            warnings.simplefilter("ignore", UserWarning)
            values = np.loadtxt(path, comments="#", ndmin=2)
        if values.size and values.shape[1] != len(header):
            raise HarnessError(f"{path}: {values.shape[1]} columns, the header names {len(header)}")
        frame = pd.DataFrame(values.reshape(-1, len(header)), columns=header)
        if i + 1 < len(written):
            frame = frame[frame["time"] <= float(written[i + 1].parent.name) * (1 + 1e-12)]
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


@dataclass
class Cloud:
    """Parcels at one time: positions (n, 3), velocities (n, 3), particles per parcel, d."""

    positions: np.ndarray
    velocities: np.ndarray
    n_particle: np.ndarray
    diameter: np.ndarray
    ids: np.ndarray  # origId: follows a parcel from one written time to the next
    density: np.ndarray  # rho [kg/m3]: a proppant class's, with several

    def particle_volume(self) -> float:
        """Total particle volume [m3] carried by the parcels."""
        return float(np.sum(self.n_particle * np.pi / 6 * self.diameter**3))

    def of_class(self, diameter: float, density: float) -> np.ndarray:
        """Which parcels are of the proppant class with this diameter and density (the
        reader gives them in single precision: matched to 1e-5)."""
        return np.isclose(self.diameter, diameter, rtol=1e-5, atol=0) & np.isclose(
            self.density, density, rtol=1e-5, atol=0
        )

    def subset(self, mask: np.ndarray) -> Cloud:
        return Cloud(
            self.positions[mask],
            self.velocities[mask],
            self.n_particle[mask],
            self.diameter[mask],
            self.ids[mask],
            self.density[mask],
        )


def read_cloud(case_dir: Path, time: str, cloud: str = "kinematicCloud") -> Cloud:
    """The Lagrangian cloud at a written time, through pyvista's OpenFOAM reader."""
    import pyvista

    foam = Path(case_dir) / "case.foam"
    if not foam.exists():
        foam.touch()
    reader = pyvista.POpenFOAMReader(str(foam))
    reader.set_active_time_value(float(time))
    for i in range(reader.reader.GetNumberOfPatchArrays()):
        name = reader.reader.GetPatchArrayName(i)
        reader.reader.SetPatchArrayStatus(name, int(name == f"lagrangian/{cloud}"))
    blocks = reader.read()
    empty = Cloud(
        np.zeros((0, 3)),
        np.zeros((0, 3)),
        np.zeros(0),
        np.zeros(0),
        np.zeros(0, dtype=int),
        np.zeros(0),
    )
    # a MultiBlock's `in` looks at its blocks, not at their names
    if "lagrangian" not in blocks.keys() or blocks["lagrangian"] is None:  # noqa: SIM118
        return empty
    data: Any = blocks["lagrangian"][cloud]
    if data is None or data.n_points == 0:
        return empty
    return Cloud(
        np.asarray(data.points, dtype=float),
        np.asarray(data["U"], dtype=float),
        np.asarray(data["nParticle"], dtype=float),
        np.asarray(data["d"], dtype=float),
        np.asarray(data["origId"], dtype=np.int64),
        np.asarray(data["rho"], dtype=float),
    )
