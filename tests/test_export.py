"""`harness export`: a synthetic results/ folder (no OpenFOAM) written as a vtu + pvd or
xdmf time series and read back with meshio and pyvista."""

from __future__ import annotations

import json
from pathlib import Path
from xml.etree import ElementTree as ET

import meshio
import meshio.xdmf
import numpy as np
import pytest

from harness.cli import main
from harness.errors import HarnessError
from harness.results.export import export
from harness.results.metrics import bank_mask
from harness.results.remap import on_common_grid

LENGTH, HEIGHT, CP = 1.0, 0.25, 0.6
LABELS = ["concentration", "MP-PIC"]
KEYS = {"concentration": "concentration", "MP-PIC": "mppic"}


def field(t: float, shape: tuple[int, int], shift: float = 0.0) -> np.ndarray:
    """Asymmetric in x and y (grows right and up) with a bank in the bottom rows, so a
    transposed or flipped export differs from it."""
    ny, nx = shape
    x = (np.arange(nx) + 0.5) * LENGTH / nx
    y = (np.arange(ny) + 0.5) * HEIGHT / ny
    c = 0.1 * x[None, :] / LENGTH + 0.05 * y[:, None] / HEIGHT + 0.01 * t + shift
    c[: max(1, ny // 5), x < 0.1 * (t + 1)] = CP
    return c


def write_results(
    run: Path,
    shapes: dict[str, tuple[int, int]],
    times: dict[str, list[str]] | None = None,
) -> Path:
    """A results/ folder as the run writes it, for the labels in `shapes` (all finished)."""
    times = times or {lb: ["0", "0.5", "1"] for lb in shapes}
    results = run / "results"
    results.mkdir(parents=True)
    cases = {
        lb: {"status": "ok", "method": KEYS[lb], "case_dir": str(run / KEYS[lb])} for lb in shapes
    }
    first = next(iter(shapes.values()))
    summary = {
        "labels": list(shapes),
        "cases": cases,
        "grid": {"length": LENGTH, "height": HEIGHT, "nx": first[1], "ny": first[0]},
        "grids": {lb: {"nx": s[1], "ny": s[0]} for lb, s in shapes.items()},
    }
    summary["grid"]["close_packing"] = CP
    (results / "summary.json").write_text(json.dumps(summary))
    rows = ["label,time"] + [f"{lb},{t}" for lb in shapes for t in times[lb]]
    (results / "metrics.csv").write_text("\n".join(rows) + "\n")
    (results / "bank_profile.csv").write_text(
        "label,x,height\n" + "".join(f"{lb},0.5,0.01\n" for lb in shapes)
    )
    if len(shapes) == 2:
        (results / "difference.csv").write_text("time,mean_abs_difference\n0,0\n")
    np.savez(
        results / "fields.npz",
        **{
            f"{lb}@{t}": field(float(t), s, 0.02 * i)
            for i, (lb, s) in enumerate(shapes.items())
            for t in times[lb]
        },
    )
    return run


def expected(run: Path) -> dict[float, dict[str, np.ndarray]]:
    """The exported arrays as the brief defines them, from fields.npz directly."""
    with np.load(run / "results" / "fields.npz") as npz:
        found = {k: npz[k] for k in npz.files}
    labels = [lb for lb in LABELS if any(k.startswith(lb + "@") for k in found)]
    per = {
        lb: {k.split("@")[1]: v for k, v in found.items() if k.startswith(lb + "@")}
        for lb in labels
    }
    common = sorted(set.intersection(*(set(per[lb]) for lb in labels)), key=float)
    out = {}
    for t in common:
        if len(labels) == 2:
            fs = dict(
                zip(labels, on_common_grid(per[labels[0]][t], per[labels[1]][t]), strict=True)
            )
        else:
            fs = {labels[0]: per[labels[0]][t]}
        arrays = {f"fraction.{KEYS[lb]}": f for lb, f in fs.items()}
        arrays.update({f"bank.{KEYS[lb]}": bank_mask(f, CP).astype(float) for lb, f in fs.items()})
        if len(labels) == 2:
            arrays["difference"] = fs[labels[0]] - fs[labels[1]]
        out[float(t)] = arrays
    return out


def cell_centres(points: np.ndarray, quads: np.ndarray) -> np.ndarray:
    return points[quads].mean(axis=1)


def check_frame(points, quads, data: dict[str, np.ndarray], want: dict[str, np.ndarray]) -> None:
    ny, nx = next(iter(want.values())).shape
    assert len(quads) == nx * ny
    assert set(data) == set(want)
    # cell k must sit where field[iy, ix] is: locate each cell by its centre
    centre = cell_centres(points, quads)
    ix = np.floor(centre[:, 0] / (LENGTH / nx)).astype(int)
    iy = np.floor(centre[:, 1] / (HEIGHT / ny)).astype(int)
    assert np.allclose(centre[:, 2], 0.0)
    for name, values in want.items():
        got = np.asarray(data[name], dtype=float).ravel()
        np.testing.assert_allclose(got, values[iy, ix], rtol=1e-12, atol=0, err_msg=name)


def read_pvd(pvd: Path) -> list[tuple[float, Path]]:
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), pvd.parent / d.get("file")) for d in root.iter("DataSet")]


@pytest.mark.parametrize(
    "shapes",
    [
        {"concentration": (5, 20), "MP-PIC": (5, 20)},
        {"concentration": (5, 20), "MP-PIC": (10, 40)},
        {"concentration": (10, 40), "MP-PIC": (5, 20)},
    ],
    ids=["same-mesh", "finer-second", "finer-first"],
)
def test_vtu_series_holds_the_fields_on_the_common_grid(tmp_path, shapes):
    run = write_results(tmp_path / "run", shapes)
    pvd = export(run, "vtu")
    assert pvd == run / "export" / "fields.pvd"
    want = expected(run)
    series = read_pvd(pvd)
    assert [t for t, _ in series] == [0.0, 0.5, 1.0] == list(want)
    for t, path in series:
        mesh = meshio.read(path)
        quads = mesh.cells_dict["quad"]
        assert len(quads) == 20 * 5  # the coarser of the two meshes
        check_frame(mesh.points, quads, {n: v[0] for n, v in mesh.cell_data.items()}, want[t])
        np.testing.assert_array_equal(
            want[t]["difference"], want[t]["fraction.concentration"] - want[t]["fraction.mppic"]
        )


def test_xdmf_series_holds_the_same_arrays(tmp_path):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (10, 40)})
    path = export(run, "xdmf")
    assert path == run / "export" / "fields.xdmf"
    want = expected(run)
    with meshio.xdmf.TimeSeriesReader(path) as reader:
        points, cells = reader.read_points_cells()
        assert reader.num_steps == 3
        for k in range(reader.num_steps):
            t, _, cell_data = reader.read_data(k)
            check_frame(points, cells[0].data, {n: v[0] for n, v in cell_data.items()}, want[t])
        assert [reader.read_data(k)[0] for k in range(3)] == [0.0, 0.5, 1.0]


def test_only_the_common_times_are_exported(tmp_path):
    times = {"concentration": ["0", "0.5", "1", "1.5"], "MP-PIC": ["0.5", "1", "2"]}
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)}, times)
    assert [t for t, _ in read_pvd(export(run))] == [0.5, 1.0]


def test_one_finished_label_exports_its_times_without_a_difference(tmp_path):
    times = {"MP-PIC": ["0", "0.25", "0.75"]}
    run = write_results(tmp_path / "run", {"MP-PIC": (5, 20)}, times)
    series = read_pvd(export(run))
    assert [t for t, _ in series] == [0.0, 0.25, 0.75]
    mesh = meshio.read(series[-1][1])
    assert set(mesh.cell_data) == {"fraction.mppic", "bank.mppic"}
    want = expected(run)[0.75]
    check_frame(
        mesh.points, mesh.cells_dict["quad"], {n: v[0] for n, v in mesh.cell_data.items()}, want
    )


def test_pyvista_opens_the_pvd_as_a_time_series(tmp_path):
    pv = pytest.importorskip("pyvista")
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (10, 40)})
    reader = pv.get_reader(str(export(run)))
    assert list(reader.time_values) == [0.0, 0.5, 1.0]
    reader.set_active_time_value(1.0)
    block = reader.read()[0]
    assert block.n_cells == 100
    assert block.bounds[:4] == (0.0, LENGTH, 0.0, HEIGHT)
    want = expected(run)[1.0]["fraction.mppic"]
    np.testing.assert_allclose(block.cell_data["fraction.mppic"], want.ravel(), rtol=1e-12)


def test_cli_exports_and_prints_the_path(tmp_path, capsys):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)})
    out = tmp_path / "x"
    assert main(["export", str(run), "--format", "xdmf", "--out", str(out)]) == 0
    assert capsys.readouterr().out.strip() == str(out / "fields.xdmf")
    assert (out / "fields.xdmf").is_file()


def test_a_second_export_needs_force(tmp_path, capsys):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)})
    assert main(["export", str(run)]) == 0
    capsys.readouterr()
    assert main(["export", str(run)]) != 0
    err = capsys.readouterr().err
    assert "--force" in err and "Traceback" not in err
    # --force replaces it, and a format switch leaves no stale files behind
    assert main(["export", str(run), "--force", "--format", "xdmf"]) == 0
    assert not list((run / "export").glob("*.vtu"))


@pytest.mark.parametrize("made_by", ["nobody", "run"])
def test_force_never_replaces_a_folder_the_export_did_not_make(tmp_path, capsys, made_by):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)})
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    if made_by == "run":  # a run folder: marked by the harness, but not by export
        (other / ".harness-run").write_text(json.dumps({"command": "run"}))
    before = {p.name: p.read_bytes() for p in other.iterdir()}
    assert main(["export", str(run), "--out", str(other), "--force"]) != 0
    err = capsys.readouterr().err
    assert str(other) in err and "Traceback" not in err
    assert {p.name: p.read_bytes() for p in other.iterdir()} == before


def test_out_may_not_be_the_run_folder(tmp_path):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)})
    (run / ".harness-run").write_text(json.dumps({"command": "run"}))
    with pytest.raises(HarnessError, match="--out"):
        export(run, "vtu", run, force=True)
    assert (run / "results" / "fields.npz").is_file()


def test_a_folder_without_results_is_a_clear_error(tmp_path, capsys):
    empty = tmp_path / "not-a-run"
    empty.mkdir()
    assert main(["export", str(empty)]) == 1
    err = capsys.readouterr().err
    assert "summary.json" in err and "not a finished run folder" in err
    assert "Traceback" not in err
    assert not (empty / "export").exists()


def test_an_unknown_format_is_a_usage_error_naming_the_choices(tmp_path, capsys):
    run = write_results(tmp_path / "run", {"concentration": (5, 20), "MP-PIC": (5, 20)})
    assert main(["export", str(run), "--format", "vtk"]) == 2
    assert "--format vtk: choose one of vtu, xdmf" in capsys.readouterr().err
    assert not (run / "export").exists()
