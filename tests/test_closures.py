"""The C++ closures (libproppantModels via proppantClosureTable) against their Python
mirror (harness/closures.py) and against hand-checked numbers."""

import numpy as np
import pytest

from harness.closures import Closures, cd_re, stokes_speed

PAPER = dict(
    rho_fluid=1000.0,
    mu_fluid=1e-3,
    rho_particle=2500.0,
    d_particle=6e-4,
    close_packing=0.6,
    gravity=9.81,
)
CONCENTRATIONS = [0.0, 0.01, 0.1, 0.2, 0.3, 0.45, 0.55, 0.56, 0.575, 0.59, 0.599, 0.6]
VISCOSITIES = [1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 1.0]


def run_closure_table(toolchain, tmp_path, extra_entries: str, *args: str) -> np.ndarray:
    """proppantClosureTable on the paper's parameters (plus extra_entries): its rows."""
    params = tmp_path / "caseParameters"
    params.write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object caseParameters; }\n"
        "rhoFluid 1000; muFluid 0.001; rhoParticle 2500; dParticle 6e-4;\n"
        f"closePacking 0.6; gravity (0 -9.81 0); {extra_entries}\n"
    )
    out = toolchain.run(
        [str(toolchain.solver("proppantClosureTable")), "-dict", str(params), *args],
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    rows = [line.split() for line in out.stdout.splitlines() if line and not line.startswith("#")]
    return np.array(rows, dtype=float)


def cxx_table(toolchain, tmp_path, slip=0.01):
    return run_closure_table(
        toolchain,
        tmp_path,
        "",
        "-concentrations",
        "(" + " ".join(map(repr, CONCENTRATIONS)) + ")",
        "-viscosities",
        "(" + " ".join(map(repr, VISCOSITIES)) + ")",
        "-slip",
        repr(slip),
    )


def test_cxx_and_python_agree_within_1e10(toolchain, tmp_path):
    table = cxx_table(toolchain, tmp_path)
    assert table.shape == (len(CONCENTRATIONS) * len(VISCOSITIES), 9)
    py = Closures(**PAPER)
    for c, mu, visc, drag, slip, cut, settle, kynch, _ in table:
        expected = [
            py.viscosity(c),
            py.drag(0.01, c, mu),
            py.hindered_slip(c, mu),
            py.packing_cutoff(c),
            py.settling_speed(c),
            py.kynch_flux(c),
        ]
        got = [visc, drag, slip, cut, settle, kynch]
        np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-300, err_msg=f"C={c} mu={mu}")


@pytest.mark.parametrize("mu, expected_mm_s", [(1e-3, 54.2), (1e-2, 11.8), (1e-1, 1.30)])
def test_hindered_speed_at_20_percent_matches_hand_checked(mu, expected_mm_s):
    # Wen-Yu with Cd at alpha_f Re, solved by hand (README, Closures): 54.2, 11.8, 1.30 mm/s
    # at C = 0.2 (the paper: 53.2, 11.8, 1.28).
    v = Closures(**PAPER).hindered_slip(0.2, mu) * 1e3
    assert v == pytest.approx(expected_mm_s, abs=0.05)


@pytest.mark.parametrize("mu, expected_mm_s", [(1e-3, 89.0), (1e-2, 24.6), (1e-1, 2.92)])
def test_dilute_speed_matches_hand_checked(mu, expected_mm_s):
    v = Closures(**PAPER).hindered_slip(0.0, mu) * 1e3
    assert v == pytest.approx(expected_mm_s, abs=0.05)


def test_hindered_speed_solves_the_force_balance():
    cl = Closures(**PAPER)
    for c in (0.0, 0.2, 0.5):
        for mu in (1e-4, 1e-3, 1e-1):
            v = cl.hindered_slip(c, mu)
            assert cl.drag(v, c, mu) * v == pytest.approx(cl.reduced_gravity, rel=1e-12)


def test_stokes_limit_at_high_viscosity():
    # At Re_p << 1 Wen-Yu reduces to Stokes drag: v -> v_Stokes (1 - C)^3.65.
    cl = Closures(**PAPER)
    mu = 10.0
    v0 = stokes_speed(1000.0, mu, 2500.0, 6e-4)
    assert cl.hindered_slip(0.0, mu) == pytest.approx(v0, rel=1e-4)
    assert cl.hindered_slip(0.3, mu) == pytest.approx(v0 * 0.7**3.65, rel=1e-4)


def test_newton_regime_above_re_1000():
    # Large heavy particles in a thin fluid: Cd = 0.44, v = sqrt(4 g' d / (3 * 0.44)) * ...
    cl = Closures(rho_fluid=1000.0, mu_fluid=1e-3, rho_particle=8000.0, d_particle=0.02)
    v = cl.hindered_slip(0.0)
    assert 1000 * v * 0.02 / 1e-3 > 1000  # really in the Newton regime
    g_prime = cl.reduced_gravity
    assert v == pytest.approx(np.sqrt(4 * 8000 * 0.02 * g_prime / (3 * 0.44 * 1000)), rel=1e-12)


def test_barree_conway_viscosity():
    cl = Closures(**PAPER)
    assert cl.viscosity(0.0) == 1e-3
    assert cl.viscosity(0.3) == pytest.approx(1e-3 / 0.5**1.82, rel=1e-14)
    # Capped at maxViscosityRatio at and beyond close packing.
    assert cl.viscosity(0.6) == pytest.approx(1e-3 * 1e4)
    assert cl.viscosity(0.7) == pytest.approx(1e-3 * 1e4)
    assert np.all(np.diff(cl.viscosity_array(np.linspace(0, 0.6, 61))) >= 0)


def test_packing_cutoff_is_smooth_and_reaches_zero_at_close_packing():
    cl = Closures(**PAPER)
    w = cl.packing_cutoff_width
    assert w == 0.02  # the packing band: [0.58, 0.6]
    assert cl.packing_cutoff(0.5) == 1.0
    assert cl.packing_cutoff(0.6 - w) == 1.0
    assert cl.packing_cutoff(0.6 - w / 2) == pytest.approx(0.5)
    assert cl.packing_cutoff(0.6) == 0.0
    c = np.linspace(0.57, 0.61, 4001)
    f = np.array([cl.packing_cutoff(x) for x in c])
    assert np.all(np.diff(f) <= 0)
    # C1 smooth: the slope is continuous (no jump bigger than the grid step allows).
    slope = np.diff(f) / np.diff(c)
    assert np.max(np.abs(np.diff(slope))) < 6 / w**2 * (c[1] - c[0]) * 1.01
    assert cl.settling_speed(0.6) == 0.0
    # MP-PIC's particle stress and packing barrier switch on with the complement
    for x in c:
        assert cl.packing_ramp(x) == pytest.approx(1 - cl.packing_cutoff(x), abs=1e-15)


def test_cd_re_branches():
    assert cd_re(0.0) == 24.0
    assert cd_re(1.0) == pytest.approx(24 * 1.15)
    assert cd_re(2000.0) == pytest.approx(880.0)


def test_tabulated_kynch_flux_is_close_to_exact(toolchain, tmp_path):
    # The solver interpolates a 4001-point table of F(C); its error must stay far below
    # the 2 % settling tolerance.
    table = cxx_table(toolchain, tmp_path)
    exact, tabulated = table[:, 7], table[:, 8]
    assert np.max(np.abs(tabulated - exact)) < 1e-5 * np.max(exact)


def test_kynch_flux_is_unimodal_and_vanishes_at_packing():
    cl = Closures(**PAPER)
    c = np.linspace(0.0, 0.6, 601)
    f = np.array([cl.kynch_flux(x) for x in c])
    peak = int(np.argmax(f))
    assert 0.1 < c[peak] < 0.3
    assert np.all(np.diff(f[: peak + 1]) >= 0) and np.all(np.diff(f[peak:]) <= 0)
    assert f[0] == 0.0 and f[-1] == 0.0


GAP_REYNOLDS = [1.0, 100.0, 897.0, 900.0, 1000.0, 3000.0, 30000.0, 3e5]


@pytest.mark.parametrize("law", ["laminar", "dean"])
def test_wall_friction_cxx_and_python_agree(toolchain, tmp_path, law):
    rows = run_closure_table(
        toolchain,
        tmp_path,
        f"wallFrictionLaw {law};",
        "-gapReynolds",
        "(" + " ".join(map(repr, GAP_REYNOLDS)) + ")",
    )
    py = Closures(**PAPER, wall_friction_law=law)
    for re, ratio in rows:
        assert ratio == pytest.approx(py.friction_ratio(re), rel=1e-12)


def test_dean_friction_is_the_correlation_and_continuous():
    dean = Closures(**PAPER, wall_friction_law="dean")
    # laminar below the crossing (12/Re = 0.073 Re^-0.25 at Re = (12/0.073)^(4/3) = 900.5)
    crossing = (12 / 0.073) ** (4 / 3)
    assert crossing == pytest.approx(900.5, abs=0.1)
    assert dean.friction_ratio(0.99 * crossing) == 1.0
    assert dean.friction_ratio(1.01 * crossing) == pytest.approx(1.01**0.75, rel=1e-9)
    # above it: Dean's skin friction c_f = 0.073 Re^-1/4; -dp/dx = c_f rho U^2 / w (2 walls)
    for re in (3000.0, 30000.0):
        u = re * 1e-3 / (1000.0 * 0.005)
        cf = 0.073 * re**-0.25
        assert dean.friction_pressure_gradient(u, 0.005, 1e-3) == pytest.approx(
            cf * 1000.0 * u**2 / 0.005, rel=1e-12
        )
    laminar = Closures(**PAPER)
    assert laminar.friction_ratio(3e4) == 1.0
    assert laminar.friction_pressure_gradient(0.2, 0.005, 1e-3) == pytest.approx(
        12 * 1e-3 * 0.2 / 0.005**2
    )
