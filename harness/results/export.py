"""A finished run's fields as a time series ParaView opens: `harness export RUN_DIR`.

What is exported, from results/fields.npz alone (no OpenFOAM case is read):

- the times common to the finished labels (matched as numbers, as difference.csv matches
  them: a difference needs both); with one finished label, all of its times;
- the common grid of the labels (remap.on_common_grid: the coarser mesh in each direction,
  conservative overlap means), as 2-D quad cells in the z = 0 plane from x = 0 to the slot
  length and y = 0 (bottom) to its height [m]; cell k is field[iy, ix] with k = iy * nx + ix;
- cell data, float64, per time:
    fraction.<key>   the particle volume fraction of a label [-]
    difference       fraction of the first label minus the second (two finished labels only)
    bank.<key>       1 where metrics.bank_mask marks the cell as bank, else 0 [-]
  <key> is the method key (`concentration`, `mppic`; an ensemble's label is its method's)
  or, for a `harness compare --labels` name, that name with every character other than
  a letter, digit or '_' replaced by '_' (ParaView shows '.' and '_' in names as they are).

Formats. `vtu` (the default): one VTK XML unstructured grid per time, binary and zlib
compressed, and a `.pvd` collection giving each file's time; ParaView and pyvista open
the .pvd as a time series, and each .vtu is usable on its own. `xdmf`: one `.xdmf` file
written by meshio.xdmf.TimeSeriesWriter with the data inline as text (data_format "XML").
The vtu series is the default because it is about three times smaller (binary against
text: 0.9 MB against 2.6 MB for the paper case, 100 x 25 cells, 8 times) and needs
nothing beyond meshio; meshio's HDF5 XDMF would need h5py and (meshio 5.3)
writes its .h5 file into the current directory, not beside the .xdmf (meshio#1351), so
the inline form is the one used here. meshio also keeps the mesh as a grid of its own
beside the time series (meshio#1399): VTK's vtkXdmfReader (ParaView's "XDMF Reader")
shows two blocks, the series `TimeSeries_meshio` and a static `mesh` block that it fills
with the first time's arrays; look at `TimeSeries_meshio` (Multiblock Inspector). The vtu
series has no such block.

The export folder (default RUN_DIR/export/, or --out DIR) is claimed like every folder the
harness writes (folders.claim: marked, locked); --force replaces only a folder whose marker
says `harness export` made it, never a run or report folder.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree as ET

import meshio
import meshio.xdmf
import numpy as np

from ..case.methods import by_label
from ..errors import HarnessError, UsageError
from ..folders import MARKER, check_path, claim, existing, release
from . import metrics
from .remap import on_common_grid
from .store import Results, load_results

FORMATS = ("vtu", "xdmf")
DEFAULT_FORMAT = "vtu"
#: The export's folder inside the run folder (the default of --out).
FOLDER = "export"
#: The name of the files written: fields.pvd + fields_0000.vtu ..., or fields.xdmf.
STEM = "fields"
COMMAND = "export"


@dataclass(frozen=True)
class Frame:
    """One exported time: name -> values of the cells, cell k = field[iy, ix], k = iy*nx + ix."""

    time: float
    cell_data: dict[str, np.ndarray]


def array_key(label: str) -> str:
    """The name part of a label's arrays: its method key, else the label made safe."""
    method = by_label(label)
    return method.key if method is not None else re.sub(r"[^A-Za-z0-9_]", "_", label)


def _keys(labels: list[str]) -> list[str]:
    # two compare labels may make the same safe name ("a b", "a-b"): keep them apart
    keys: list[str] = []
    for label in labels:
        key = array_key(label)
        keys.append(key if key not in keys else f"{key}_{len(keys) + 1}")
    return keys


def frames(res: Results) -> tuple[tuple[int, int], list[Frame]]:
    """The common grid's (ny, nx) and the exported arrays at each exported time."""
    labels = list(res.fields)  # finished labels, summary order, times in numeric order
    if not labels:
        raise HarnessError("the run has no finished case: there are no fields to export")
    if len(labels) > 2:
        raise HarnessError(f"export compares two labels, this run has {', '.join(labels)}")
    keys = _keys(labels)
    a = res.fields[labels[0]]
    cp = res.close_packing
    out: list[Frame] = []
    shape: tuple[int, ...] = ()
    for ta, fa in a.items():
        fields = [fa]
        if len(labels) == 2:
            b = res.fields[labels[1]]
            match = [tb for tb in b if np.isclose(float(tb), float(ta))]
            if not match:
                continue
            fields = list(on_common_grid(fa, b[match[0]]))
        shape = fields[0].shape
        data = {f"fraction.{k}": f for k, f in zip(keys, fields, strict=True)}
        if len(fields) == 2:
            data["difference"] = fields[0] - fields[1]
        data.update(
            {
                f"bank.{k}": metrics.bank_mask(f, cp).astype(float)
                for k, f in zip(keys, fields, strict=True)
            }
        )
        out.append(Frame(float(ta), {n: np.ravel(v).astype(float) for n, v in data.items()}))
    if not out:
        raise HarnessError(
            f"{labels[0]} and {labels[1]} have no written time in common: nothing to export"
        )
    return (int(shape[0]), int(shape[1])), out


def quad_mesh(shape: tuple[int, int], length: float, height: float) -> tuple[np.ndarray, ...]:
    """Points (cell corners, z = 0) and quads (counter-clockwise) of a uniform grid;
    point j * (nx + 1) + i is (i dx, j dy), cell k = iy * nx + ix as in Frame."""
    ny, nx = shape
    px, py = np.meshgrid(np.linspace(0.0, length, nx + 1), np.linspace(0.0, height, ny + 1))
    points = np.column_stack([px.ravel(), py.ravel(), np.zeros(px.size)])
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny))
    corner = (iy * (nx + 1) + ix).ravel()
    cells = np.column_stack([corner, corner + 1, corner + nx + 2, corner + nx + 1])
    return points, cells


def _write_vtu(out: Path, points: np.ndarray, cells: np.ndarray, series: list[Frame]) -> Path:
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    collection = ET.SubElement(root, "Collection")
    for k, frame in enumerate(series):
        name = f"{STEM}_{k:04d}.vtu"
        mesh = meshio.Mesh(
            points, [("quad", cells)], cell_data={n: [v] for n, v in frame.cell_data.items()}
        )
        meshio.write(out / name, mesh, file_format="vtu")
        ET.SubElement(
            collection, "DataSet", timestep=repr(frame.time), group="", part="0", file=name
        )
    ET.indent(root)
    pvd = out / f"{STEM}.pvd"
    ET.ElementTree(root).write(pvd, encoding="utf-8", xml_declaration=True)
    return pvd


def _write_xdmf(out: Path, points: np.ndarray, cells: np.ndarray, series: list[Frame]) -> Path:
    path = out / f"{STEM}.xdmf"
    # inline text: no h5py, and nothing written outside the export folder
    with meshio.xdmf.TimeSeriesWriter(path, data_format="XML") as writer:
        writer.write_points_cells(points, [("quad", cells)])
        for frame in series:
            writer.write_data(frame.time, cell_data={n: [v] for n, v in frame.cell_data.items()})
    return path


def _made_by_export(path: Path) -> None:
    """Refuse a non-empty harness folder that another command made (a run, a report)."""
    marker = path / MARKER
    if not marker.is_file():
        return  # empty, missing or not the harness's: claim() decides
    try:
        command = json.loads(marker.read_text()).get("command")
    except (OSError, ValueError, AttributeError):
        command = None
    if command != COMMAND:
        made_by = f"`harness {command}`" if isinstance(command, str) else "another command"
        raise HarnessError(
            f"export folder {path} was made by {made_by}, not by `harness export`; "
            "--force replaces only an export folder: choose another --out"
        )


def export(
    run_dir: Path, fmt: str = DEFAULT_FORMAT, out: Path | None = None, force: bool = False
) -> Path:
    """Write the run's fields into the export folder; the path of the file to open."""
    if fmt not in FORMATS:
        raise UsageError(f"--format {fmt}: choose one of {', '.join(FORMATS)}")
    run_dir = Path(run_dir).expanduser().resolve()
    if not run_dir.is_dir():
        raise HarnessError(
            f"RUN_DIR {run_dir} "
            + ("does not exist" if not run_dir.exists() else "is not a folder")
        )
    inside = out is None
    if inside:
        existing(run_dir)  # writable, and locked against a run --force replacing it
    try:
        target = check_path(run_dir / FOLDER if out is None else out, "export folder")
        if run_dir.is_relative_to(target.resolve()):
            raise UsageError(f"--out {target} holds the run folder {run_dir}: choose another one")
        res = load_results(run_dir / "results")
        shape, series = frames(res)
        grid = res.grid
        try:
            length, height = float(grid["length"]), float(grid["height"])
        except (KeyError, TypeError, ValueError):
            raise HarnessError(
                f"{run_dir / 'results' / 'summary.json'} has no grid length and height; "
                "rerun the comparison"
            ) from None
        points, cells = quad_mesh(shape, length, height)
        if target.is_dir():
            _made_by_export(target)
        folder = claim(target, force, COMMAND, "export folder")
        try:
            write = _write_vtu if fmt == "vtu" else _write_xdmf
            return write(folder, points, cells, series)
        finally:
            release(folder)
    finally:
        if inside:
            release(run_dir)
