"""The benchmark scripts run end to end on a tiny case and report what they promise.
(No timing is asserted: benchmarks measure ratios, tests do not time.)"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


def run_json(script: str, *args: str) -> dict:
    out = subprocess.run(
        [sys.executable, str(BENCHMARKS / script), *args, "--json"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout)


def test_concentration_benchmark_reports_a_ratio():
    # 400 steps: short runs of the stock solver drown in its start-up jitter.
    r = run_json("concentration_cost.py", "--end-time", "2", "--repeat", "1")
    assert r["steps"] == 400
    # The ratio is the two fastest per-step costs, each from its own time loop's profiler.
    ours, stock = r["concentrationTransportFoam_s_per_step"], r["scalarTransportFoam_s_per_step"]
    assert 0 < stock < ours, "our step does more (pressure, settling) than stock transport"
    assert r["ratio"] == pytest.approx(ours / stock, rel=1e-12)
    assert r["repeats"] == 1 and r["ratio_per_run"] == pytest.approx([r["ratio"]], rel=1e-12)
    # The stages of our solver's step account for its time loop (the rest is the write
    # check and the log).
    stages = r["concentrationTransportFoam_stage_s_per_step"]
    step = {"buoyancyRate", "pEqn", "CEqn", "properties", "balance"}
    parts = {"CEqn::flux", "CEqn::settling", "CEqn::limiter", "CEqn::residual"}
    assert set(stages) == step | parts | {"pEqn::solve"}
    assert 0.3 < stages["pEqn::solve"] / stages["pEqn"] <= 1.0  # the linear solver inside it
    assert 0.85 < sum(stages[s] for s in step) / r["concentrationTransportFoam_s_per_step"] <= 1.0
    # CEqn's parts are inside it (vanLeer + Euler here: no limiter work, but its section runs)
    assert 0.5 < sum(stages[s] for s in parts) / stages["CEqn"] <= 1.0


def test_mppic_benchmark_reports_ratio_parcels_and_sensitivity():
    r = run_json("mppic_cost.py", "--end-time", "0.5", "--cells", "20", "5")
    assert r["fracturePICFoam"]["status"] == "ok" and r["MPPICFoam"]["status"] == "ok"
    assert r["ratio"] > 0
    # Both solvers injected the same parcels (the benchmark compares like with like).
    assert r["injected_relative_difference"] <= 0.01
    assert set(r["sensitivity_parcelsPerCell"]) == {"parcelsPerCell 10", "parcelsPerCell 20"}
    assert all(v["status"] == "ok" for v in r["sensitivity_parcelsPerCell"].values())
    assert all(v["mean_per_occupied_cell"] > 0 for v in r["parcels_per_occupied_cell"].values())


def test_parallel_benchmark_reports_speedups_imbalance_and_a_cost_model():
    r = run_json(
        "parallel_speedup.py",
        "--meshes",
        "20x5",
        "--end-time",
        "0.1",
        "--methods",
        "concentration,mppic",
        "--repeat",
        "2",
    )
    assert r["np"] == 2
    for method in ("concentration", "mppic"):
        row = r["methods"][method]["rows"][0]
        assert row["serial"]["ranks"] == 1 and row["parallel"]["ranks"] == 2
        assert row["serial"]["steps"] == row["parallel"]["steps"] > 0
        ratio = row["serial"]["solver_s"] / row["parallel"]["solver_s"]
        assert row["speedup"] == pytest.approx(ratio, rel=1e-12)
        # each time is the median of its repeats (two: their mean)
        for kind in ("serial", "parallel"):
            runs = row[kind]["solver_s_runs"]
            assert len(runs) == 2 and row[kind]["solver_s"] == pytest.approx(sum(runs) / 2)
        # the machine's ceiling: two serial copies at once, N T_alone / mean(T_together)
        together = row["serial_copies_at_once"]
        assert together["copies"] == 2 and len(together["solver_s"]) == 2
        assert together["solver_s"] in together["solver_s_runs"]
        assert all(t > 0 for t in together["solver_s"])
        bound = 2 * row["serial"]["solver_s"] / (sum(together["solver_s"]) / 2)
        assert row["machine_ceiling"] == pytest.approx(bound, rel=1e-12)
        assert row["fraction_of_ceiling"] == pytest.approx(row["speedup"] / bound, rel=1e-12)
        model = r["methods"][method]["cost_model"]
        assert model["s_per_cell_step"] > 0
        f = model["serial_fraction"]
        assert 0 <= f <= 1
        assert model["predicted_speedup"]["16"] == pytest.approx(1 / (f + (1 - f) / 16))
    mppic = r["methods"]["mppic"]["rows"][0]["parallel"]
    assert 1 <= mppic["imbalance_mean"] <= mppic["imbalance_max"] <= 2
    assert 1 <= mppic["imbalance_weighted"] <= mppic["imbalance_max"]
    assert r["methods"]["mppic"]["cost_model"]["s_per_parcel_step"] > 0


def test_speedup_benchmark_times_stock_icofoam_on_the_mppic_mesh():
    """--stock-fluid: icoFoam serial and on 2 ranks on each MP-PIC mesh (the concentration
    method gets none), each time the median of its repeats, the speed-up their ratio."""
    r = run_json(
        "parallel_speedup.py",
        *("--meshes", "20x5", "--end-time", "0.05", "--methods", "concentration,mppic"),
        *("--repeat", "2", "--stock-fluid"),
    )
    assert "stock_fluid" not in r["methods"]["concentration"]["rows"][0]
    ref = r["methods"]["mppic"]["rows"][0]["stock_fluid"]
    for kind in ("serial", "parallel"):
        runs = ref[f"{kind}_runs"]
        assert len(runs) == 2 and all(t > 0 for t in runs)
        assert ref[f"{kind}_s"] == pytest.approx(sum(runs) / 2)
    assert ref["speedup"] == pytest.approx(ref["serial_s"] / ref["parallel_s"], rel=1e-12)


def test_rebalance_benchmark_compares_a_drifting_split_with_and_without_re_splits():
    r = run_json(
        "rebalance_gain.py", "--end-time", "0.4", "--write-interval", "0.1", "--cells", "40", "10"
    )
    rows = {row["case"]: row for row in r["rows"]}
    assert set(rows) == {"strips1", "strips1-rebalanced", "default"}
    # rebalancing off never stops; every run holds about the same parcels (the same
    # injection; another sample of where they go, and of the few that escape)
    assert rows["strips1"]["rebalanced_at"] == []
    held = [row["parcels"] for row in rows.values()]
    assert min(held) > 0 and max(held) <= 1.02 * min(held), held
    # one strip a rank: the inlet rank carries the parcels, so the load is uneven
    assert max(rows["strips1"]["load_imbalance"]) > 1.1
    assert r["ratio_strips1_over_rebalanced"] == pytest.approx(
        rows["strips1"]["wall_s"] / rows["strips1-rebalanced"]["wall_s"], rel=1e-12
    )


def test_parcel_cost_benchmark_divides_the_stages_by_the_parcel_steps():
    r = run_json(
        "parcel_cost.py", "--cells", "40", "16", "--end-time", "0.5", "--parcels-per-cell", "5"
    )
    # the laboratory slot's three ports inject Q ppc / V_cell parcels a second (none leave
    # in 0.5 s): 3 x 1.26167e-4 m3/s, 5 parcels a cell of 1.219/40 x 0.3048/16 x 0.00762 m
    rate = 3 * 1.26167e-4 * 5 / (1.219 / 40 * 0.3048 / 16 * 0.00762)
    assert r["steps"] == 100
    assert r["max_parcels"] == pytest.approx(rate * 0.5, rel=0.02)
    assert r["mean_parcels"] == pytest.approx(r["parcel_steps"] / r["steps"], rel=1e-12)
    assert r["s_per_parcel_step"] == pytest.approx(r["loop_s"] / r["parcel_steps"], rel=1e-12)
    stages = r["stage_s_per_parcel_step"]
    assert set(stages) == {"cloud", "projection", "particleFraction", "fluid", "balance"}
    assert all(v > 0 for v in stages.values())
    # the stages are the time loop's work (the rest: the write check and the log)
    assert 0.8 < sum(stages.values()) / r["s_per_parcel_step"] <= 1.0


def test_parcel_cost_benchmark_refuses_bad_input_before_it_runs():
    for args, message in (
        (["--parcels-per-cell", "-1"], "'parcelsPerCell' = -1.0 is outside the allowed range"),
        (["--case", "no-such-case"], "case file 'no-such-case' not found"),
        (["--cells", "24", "6"], "port 'inletMiddle'"),
    ):
        out = subprocess.run(
            [sys.executable, str(BENCHMARKS / "parcel_cost.py"), *args],
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert out.returncode == 2 and message in out.stderr, out.stderr
