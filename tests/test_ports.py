"""Ports: the case file's openings in the walls, the mesh patches they become, their flow
and the proppant each injects in both methods, and the specifications refused."""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from harness.case.case import load_case
from harness.case.ports import port_area, port_faces, real_interval, wall_patches
from harness.case.render import render_case
from harness.cli import main
from harness.errors import HarnessError
from harness.run.runner import run_case

#: A 1 m x 0.25 m slot on a 40 x 10 grid (25 mm faces): two inlets on the left wall,
#: one of them by speed, an inlet on the bottom wall, and an outlet on the right wall
#: below the top inlet's height.
BASE = """
description = "ports test slot"
[parameters]
cellsX = 40
cellsY = 10
inletConcentration = 0.1
endTime = {end}
writeInterval = {end}
"""
LOWER = """
[[ports]]
name = "lower"
wall = "left"
kind = "inlet"
start = 0.02
end = 0.08
flow = 6e-5
"""
UPPER = """
[[ports]]
name = "upper"
wall = "left"
kind = "inlet"
start = 0.15
end = 0.2
velocity = 0.2
concentration = 0.05
"""
FLOOR = """
[[ports]]
name = "floor"
wall = "bottom"
kind = "inlet"
start = 0.4
end = 0.5
flow = 2e-5
concentration = 0.15
"""
OUT = """
[[ports]]
name = "out"
wall = "right"
kind = "outlet"
start = 0.1
end = 0.15
"""


def case_file(tmp_path: Path, *ports: str, end: float = 0.5, name: str = "slot") -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(BASE.format(end=end) + "".join(ports))
    return path


def test_port_faces_follow_face_centres(tmp_path):
    case = load_case(case_file(tmp_path, LOWER, UPPER, FLOOR, OUT))
    lower, upper, floor, out = case.ports
    # 25 mm faces: centres 12.5, 37.5, 62.5 mm ... ; [20, 80] mm holds 37.5 and 62.5
    assert list(port_faces(case, lower)) == [1, 2]
    assert real_interval(case, lower) == pytest.approx((0.025, 0.075))
    assert real_interval(case, upper) == pytest.approx((0.15, 0.2))
    assert list(port_faces(case, floor)) == [16, 17, 18, 19]  # 25 mm cells along x
    assert port_area(case, out) == pytest.approx(0.05 * 0.005)
    assert wall_patches(case) == ("left", "right", "bottom", "top")
    # a port over a whole wall leaves no wall patch there
    whole = OUT.replace("start = 0.1", "start = 0.0").replace("end = 0.15", "end = 0.25")
    case = load_case(case_file(tmp_path, LOWER, whole, name="whole"))
    assert wall_patches(case) == ("left", "bottom", "top")


def test_the_case_files_entries_reach_the_dictionaries(tmp_path, toolchain):
    case = load_case(case_file(tmp_path, LOWER, UPPER, OUT))
    dest = render_case(case, "concentration", tmp_path / "c", toolchain)
    params = FoamFile(dest / "constant" / "caseParameters")
    assert params["lowerStart"] == 0.02 and params["lowerEnd"] == 0.08
    assert params["lowerFlow"] == pytest.approx(6e-5)
    assert params["lowerConcentration"] == pytest.approx(0.1)  # inletConcentration
    # velocity 0.2 m/s over the real 50 mm x 5 mm: 5e-5 m^3/s
    assert params["upperFlow"] == pytest.approx(5e-5, rel=1e-12)
    assert params["upperConcentration"] == pytest.approx(0.05)
    assert "outFlow" not in params
    allrun = (dest / "Allrun").read_text()
    assert allrun.index("topoSet") < allrun.index("createPatch") < allrun.index("setFields")
    # the paper's slot has no port machinery
    paper = render_case(load_case("paper-re1000"), "concentration", tmp_path / "p", toolchain)
    assert not (paper / "system" / "topoSetDict").exists()
    assert "topoSet" not in (paper / "Allrun").read_text()


def boundary(case_dir: Path) -> dict[str, int]:
    text = (case_dir / "constant" / "polyMesh" / "boundary").read_text()
    return {m[0]: int(m[1]) for m in re.findall(r"(\w+)\s*\{[^}]*?nFaces\s+(\d+)", text)}


def run_both(case, tmp: Path, toolchain) -> dict[str, Path]:
    """Both methods' cases rendered into tmp and run with plain ./Allrun."""
    dirs = {}
    for method in ("concentration", "mppic"):
        dirs[method] = render_case(case, method, tmp / method, toolchain)
        result = run_case(dirs[method], toolchain=toolchain, watchdog=120)
        assert result.ok, result.message
    return dirs


def test_end_time_may_end_a_schedule_early_and_keeps_its_stages_as_written(tmp_path):
    """--end-time before the last stages: refused in a case file, allowed from the command
    line with a note, and the stages before run as written (the ramp toward the shut-in
    at 1.5 s is halfway at 1.25 s, not squeezed to end at the new end time)."""
    from harness.case.case import Overrides, build_case
    from harness.case.schedule import port_series

    path = scheduled_case(tmp_path)
    text = path.read_text().replace("endTime = 2.0", "endTime = 1.25")
    short = tmp_path / "short.toml"
    short.write_text(text.replace("writeInterval = 0.5", "writeInterval = 0.25"))
    with pytest.raises(HarnessError, match=r"'shut-in'.*not before endTime.*--end-time"):
        load_case(short).validate()
    case, notes = build_case(str(path), Overrides(end_time=1.25))
    case.validate()
    assert any("before stage 'shut-in' (from 1.5 s)" in n for n in notes), notes
    full = load_case(path)
    for port_cut, port_full in zip(case.ports, full.ports, strict=True):
        if not port_cut.inlet:
            continue
        times, _, concs = port_series(case, port_cut)
        full_times, _, full_concs = port_series(full, port_full)
        assert float(np.interp(1.25, times, concs)) == pytest.approx(0.115)
        assert float(np.interp(1.25, times, concs)) == pytest.approx(
            float(np.interp(1.25, full_times, full_concs))
        )
    # and it renders and names the stage on the command line
    out = tmp_path / "run"
    args = ["render", "--case", str(path), "--end-time", "1.25", "--out", str(out)]
    assert main([*args, "--method", "concentration"]) == 0


@pytest.fixture(scope="module")
def finished(tmp_path_factory, toolchain) -> dict[str, Path]:
    """Both methods of the four-port slot, 0.5 s."""
    tmp = tmp_path_factory.mktemp("ports")
    return run_both(load_case(case_file(tmp, LOWER, UPPER, FLOOR, OUT)), tmp, toolchain)


@pytest.mark.parametrize("method", ["concentration", "mppic"])
def test_ports_become_patches_of_their_real_size(finished, method):
    faces = boundary(finished[method])
    assert faces["lower"] == 2 and faces["upper"] == 2 and faces["out"] == 2
    assert faces["floor"] == 4  # a port on the bottom wall
    assert faces["left"] == 10 - 4 and faces["right"] == 10 - 2
    assert faces["bottom"] == 40 - 4 and faces["top"] == 40


@pytest.mark.parametrize("method,field", [("concentration", "Us"), ("mppic", "U")])
def test_each_inlet_carries_its_flow(finished, method, field):
    """The slurry flow through each inlet is its own, on its real area, inward."""
    case_dir = finished[method]
    U = FoamFile(case_dir / "0.5" / field)["boundaryField"]
    w = 0.005
    for name, area, flow, normal in (
        ("lower", 0.05 * w, 6e-5, (1, 0)),
        ("upper", 0.05 * w, 5e-5, (1, 0)),
        ("floor", 0.1 * w, 2e-5, (0, 1)),
    ):
        value = U[name]["value"]
        assert value[0] * area == pytest.approx(flow * normal[0], rel=1e-9, abs=1e-15)
        assert value[1] * area == pytest.approx(flow * normal[1], rel=1e-9, abs=1e-15)


def injected(t: float) -> dict[str, float]:
    """Proppant volume [m^3] each inlet's schedule injects by t."""
    return {"lower": 6e-5 * 0.1 * t, "upper": 5e-5 * 0.05 * t, "floor": 2e-5 * 0.15 * t}


def test_mppic_injects_each_ports_proppant(finished):
    props = FoamFile(
        finished["mppic"]
        / "0.5"
        / "uniform"
        / "lagrangian"
        / "kinematicCloud"
        / "kinematicCloudOutputProperties"
    )["injectionModel"]
    for name, volume in injected(0.5).items():
        assert props[name]["massInjected"] == pytest.approx(volume * 2500.0, rel=1e-3), name


@pytest.mark.parametrize("method", ["concentration", "mppic"])
def test_total_proppant_matches_the_ports(finished, method):
    from harness.results.casedata import load

    data = load(finished[method])
    column = data.method.balance.injected
    expected = sum(injected(0.5).values())
    if method == "mppic":
        expected *= 2500.0  # its balance is in kg
    assert float(data.balance[column].iloc[-1]) == pytest.approx(expected, rel=1e-3)


def test_render_writes_the_case_and_runs_nothing(tmp_path, capsys):
    path = case_file(tmp_path, LOWER, OUT)
    out = tmp_path / "rendered"
    assert main(["render", "--case", str(path), "--out", str(out)]) == 0
    assert (out / "concentration" / "Allrun").is_file() and (out / "mppic" / "Allrun").is_file()
    assert not list(out.glob("*/log.*")) and not (out / "mppic" / "constant" / "polyMesh").exists()
    printed = capsys.readouterr()
    assert str(out / "mppic") in printed.out and "--case-dir" in printed.err


#: Port specifications no mesh can hold, and the words their error must say.
BAD = {
    "overlapping ports": (
        [LOWER, LOWER.replace('"lower"', '"lower2"').replace("0.02", "0.05"), OUT],
        "overlap",
    ),
    "a port inside another, past a third": (
        [
            LOWER.replace("end = 0.08", "end = 0.2"),
            UPPER.replace("0.15", "0.05").replace("end = 0.2", "end = 0.07"),
            OUT.replace("right", "left").replace('"out"', '"mid"'),
            OUT,
        ],
        "overlap",
    ),
    "a port outside its wall": ([LOWER.replace("end = 0.08", "end = 0.3"), OUT], "outside"),
    "an outlet-free slot": ([LOWER, UPPER], "no outlet"),
    "an inlet-free slot": ([OUT], "no inlet"),
    "a port narrower than a face": ([LOWER.replace("end = 0.08", "end = 0.03"), OUT], "no"),
    "an edge on a face centre": ([LOWER.replace("start = 0.02", "start = 0.0375"), OUT], "round"),
    "flow and velocity": ([LOWER.replace("flow = 6e-5", "flow = 6e-5\nvelocity = 1"), OUT], "one"),
    "an outlet with a flow": ([LOWER, OUT + "flow = 1e-5\n"], "takes no flow"),
    "an unknown wall": ([LOWER.replace('"left"', '"front"'), OUT], "left, right, bottom, top"),
    "a negative flow": ([LOWER.replace("6e-5", "-6e-5"), OUT], "allowed range"),
    "a name that is a wall": ([LOWER.replace('"lower"', '"top"'), OUT], "not one of"),
    "a name with a space": ([LOWER.replace('"lower"', '"low er"'), OUT], "letter"),
    "an unknown key": ([LOWER + "rate = 1\n", OUT], "unknown keys"),
    "an inlet at packing": ([LOWER + "concentration = 0.59\n", OUT], "closePacking"),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_ports_are_refused_by_name(name, tmp_path, capsys):
    ports, words = BAD[name]
    path = case_file(tmp_path, *ports)
    with pytest.raises(HarnessError, match=words):
        load_case(path).validate()
    out = tmp_path / "r"
    assert main(["render", "--case", str(path), "--out", str(out)]) == 1
    assert words in capsys.readouterr().err
    assert not out.exists()


# -- schedules -----------------------------------------------------------------------------
SCHEDULE = """
[[stages]]
name = "pad"
start = 0
concentration = 0

[[stages]]
name = "slurry"
start = 0.5
concentration = 0.08
[stages.ports.upper]
flow = 3e-5

[[stages]]
name = "ramp"
start = 1.0
concentration = 0.15
ramp = true

[[stages]]
name = "shut-in"
start = 1.5
rate = 0
"""
#: What each inlet's schedule injects [m^3]: slurry 0.5-1 s at 0.08, ramp 1-1.5 s from
#: 0.08 to 0.15 (mean 0.115), nothing in the pad and after shut-in.
SCHEDULED = {"lower": 6e-5 * (0.08 * 0.5 + 0.115 * 0.5), "upper": 3e-5 * (0.08 * 0.5 + 0.115 * 0.5)}


def scheduled_case(tmp_path: Path) -> Path:
    path = case_file(tmp_path, LOWER, UPPER, OUT, end=2.0, name="scheduled")
    path.write_text(path.read_text().replace("writeInterval = 2.0", "writeInterval = 0.5"))
    path.write_text(path.read_text() + SCHEDULE)
    return path


def test_the_schedules_integral(tmp_path):
    from harness.case.schedule import injected_volume, port_series

    case = load_case(scheduled_case(tmp_path))
    lower, upper, _ = case.ports
    for port in (lower, upper):
        assert injected_volume(case, port, 2.0) == pytest.approx(SCHEDULED[port.name], rel=1e-6)
        assert injected_volume(case, port, 0.5 * (1 - 1e-8)) == pytest.approx(0, abs=1e-15)
    times, flows, concs = port_series(case, upper)
    assert flows[0] == pytest.approx(5e-5) and min(flows) == 0 and concs[0] == 0
    assert all(b > a for a, b in itertools.pairwise(times))  # a table's times
    # the ramp reaches 0.15 where the shut-in starts
    k = max(i for i, x in enumerate(times) if x < 1.5)
    assert concs[k] == pytest.approx(0.15) and flows[k] == pytest.approx(3e-5)


def test_a_last_stage_that_ramps_ends_at_the_end_time(tmp_path):
    from harness.case.schedule import injected_volume, port_series

    path = case_file(tmp_path, LOWER, OUT, end=2.0, name="ramped")
    path.write_text(
        path.read_text()
        + "[[stages]]\nstart = 0\nconcentration = 0\n"
        + "[[stages]]\nstart = 1.0\nconcentration = 0.2\nramp = true\n"
    )
    case = load_case(path)
    times, _, concs = port_series(case, case.ports[0])
    assert all(b > a for a, b in itertools.pairwise(times))
    assert dict(zip(times, concs, strict=True))[2.0] == pytest.approx(0.2)
    # 0 to 0.2 over 1-2 s: mean 0.1 for 1 s
    assert injected_volume(case, case.ports[0], 2.0) == pytest.approx(6e-5 * 0.1, rel=1e-9)


@pytest.fixture(scope="module")
def scheduled(tmp_path_factory, toolchain) -> dict[str, Path]:
    tmp = tmp_path_factory.mktemp("schedule")
    return run_both(load_case(scheduled_case(tmp)), tmp, toolchain)


@pytest.mark.parametrize("method", ["concentration", "mppic"])
def test_a_pad_injects_nothing_and_a_shut_in_stops_the_flow(scheduled, method):
    from harness.results.casedata import load

    data = load(scheduled[method])
    balance = data.balance
    injected = balance[data.method.balance.injected]
    time = balance.iloc[:, 0]
    assert float(injected[time < 0.5 - 1e-9].max()) == 0  # the pad
    assert float(injected[time >= 1.5].max() - injected[time >= 1.5].min()) < 1e-12
    field = "Us" if method == "concentration" else "U"
    for t, speed in (("0.5", 6e-5 / (0.05 * 0.005)), ("2", 0.0)):
        value = FoamFile(scheduled[method] / t / field)["boundaryField"]["lower"]["value"]
        assert value[0] == pytest.approx(speed, abs=1e-12), t


def test_mppic_follows_the_schedule_per_port(scheduled):
    """Within half a parcel of each port's scheduled proppant."""
    props = FoamFile(
        scheduled["mppic"]
        / "2"
        / "uniform"
        / "lagrangian"
        / "kinematicCloud"
        / "kinematicCloudOutputProperties"
    )["injectionModel"]
    # the parcel basis: parcelsPerCell (10) parcels in a 25 mm x 25 mm x 5 mm cell at the
    # schedule's peak concentration 0.15
    parcel = 0.15 * 0.025 * 0.025 * 0.005 / 10
    for name, volume in SCHEDULED.items():
        got = props[name]["massInjected"] / 2500.0
        assert abs(got - volume) <= 0.5 * parcel + 1e-15, name


def test_the_concentration_method_follows_the_schedule(scheduled):
    """Its inlet conditions take each step's end value: a step up gains one step's
    injection, a shut-in loses one, a ramp gains half a step's increase."""
    from harness.results.casedata import load

    data = load(scheduled["concentration"])
    got = float(data.balance[data.method.balance.injected].iloc[-1])
    assert got == pytest.approx(sum(SCHEDULED.values()), rel=2.5e-3)


BAD_STAGES = {
    "stages out of order": (SCHEDULE.replace("start = 1.0", "start = 0.4"), "after the stage"),
    "a stage past the end": (SCHEDULE.replace("start = 1.5", "start = 2.5"), "endTime"),
    "an unknown port": (SCHEDULE.replace("stages.ports.upper", "stages.ports.middle"), "not an"),
    "a first stage that ramps": (SCHEDULE.replace('"pad"', '"pad"\nramp = true'), "cannot ramp"),
    "a negative rate": (SCHEDULE.replace("rate = 0", "rate = -1"), "allowed range"),
    "a stage at packing": (SCHEDULE.replace("0.15", "0.59"), "closePacking"),
    "an unknown key": (SCHEDULE.replace("rate = 0", "rate = 0\nduration = 3"), "unknown keys"),
}


@pytest.mark.parametrize("name", list(BAD_STAGES))
def test_bad_stages_are_refused_by_name(name, tmp_path):
    text, words = BAD_STAGES[name]
    path = case_file(tmp_path, LOWER, UPPER, OUT, end=2.0)
    path.write_text(path.read_text() + text)
    with pytest.raises(HarnessError, match=words):
        load_case(path).validate()


def test_a_schedule_needs_ports(tmp_path):
    path = case_file(tmp_path, end=2.0)
    path.write_text(path.read_text() + SCHEDULE.split("[stages.ports.upper]")[0])
    with pytest.raises(HarnessError, match="needs \\[\\[ports\\]\\]"):
        load_case(path).validate()


@pytest.mark.parametrize(
    "case_name, old, new",
    [
        # a port's injection edited alone: twice the flow of its fluid inlet
        ("ports", "flowRate        $lowerFlow;", "flowRate        1.2e-4;"),
        # the paper's inlet: parcels per second multiplied by the height once more (what a
        # user who edited the geometry by hand found: 4.4 x the proppant)
        (
            "paper",
            "parcelsPerSecond #eval{ $inletVelocity*",
            "parcelsPerSecond #eval{ 2*$inletVelocity*",
        ),
    ],
)
def test_mppic_refuses_an_injection_its_inlet_flow_does_not_carry(
    tmp_path, toolchain, case_name, old, new
):
    if case_name == "ports":
        case = load_case(case_file(tmp_path, LOWER, OUT, end=0.1))
    else:
        case = load_case("paper-re1000")
        case.set("endTime", 0.1)
        case.set("writeInterval", 0.1)
    dest = render_case(case, "mppic", tmp_path / "m", toolchain)
    cloud = dest / "constant" / "kinematicCloudProperties"
    text = cloud.read_text()
    assert old in text
    cloud.write_text(text.replace(old, new))
    result = run_case(dest, toolchain=toolchain, watchdog=60)
    assert not result.ok
    log = (dest / "log.fracturePICFoam").read_text()
    assert "make 0/U, constant/kinematicCloudProperties and constant/caseParameters agree" in log
