"""Sod's shock tube: the exact Riemann solver (sphexlo.riemann) against Toro's tables,
and pair_style sph/exlo with the ideal-gas EOS against the exact solution.

The LAMMPS case is the one of bench/shock_tube.py (imported from there, so that the
benchmark and the test run the same set-up): 2-D, periodic in y, equal particle masses
with the density ratio 8 as a spacing ratio, density by summation, units lj, t = 0.2.
"""


import numpy as np
import pytest

from conftest import load_bench

st = load_bench("shock_tube")
riemann = st.riemann()

SOD_LEFT, SOD_RIGHT = (1.0, 0.0, 1.0), (0.125, 0.0, 0.1)

# Toro (2009), ch. 4, Table 4.3: exact star states of his five tests, gamma = 1.4
# (left state, right state, p*, u*, rho*_L, rho*_R)
TORO_TABLE_4_3 = [
    (SOD_LEFT, SOD_RIGHT, 0.30313, 0.92745, 0.42632, 0.26557),
    ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.00189, 0.00000, 0.02185, 0.02185),
    ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 460.894, 19.5975, 0.57506, 5.99924),
    ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), 46.0950, -6.19633, 5.99242, 0.57511),
    ((5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 1691.64, 8.68975, 14.2823, 31.0426),
]


@pytest.mark.parametrize("left, right, p, u, rho_l, rho_r", TORO_TABLE_4_3)
def test_star_state_matches_toro_table_4_3(left, right, p, u, rho_l, rho_r):
    """p*, u*, rho*_L, rho*_R to the 5 to 6 figures printed by Toro (half a unit of the
    last printed digit, relative 5e-5 or absolute 5e-6)."""
    star = riemann.star_state(left, right, 1.4)
    for got, expected in zip(star, (p, u, rho_l, rho_r)):
        assert got == pytest.approx(expected, rel=5e-5, abs=5e-6)


def test_sod_wave_structure():
    """Sod: left rarefaction, contact, right shock. Head of the fan at -c_L, shock speed
    from the Rankine-Hugoniot condition rho_R S = rho*_R (S - u*) (mass flux through the
    shock), and the sampled solution takes the five constant states."""
    star = riemann.star_state(SOD_LEFT, SOD_RIGHT, 1.4)
    waves = riemann.wave_speeds(SOD_LEFT, SOD_RIGHT, 1.4)
    assert waves.left_head == pytest.approx(-np.sqrt(1.4), rel=1e-14)
    assert waves.left_head < waves.left_tail < waves.contact < waves.right_tail
    assert waves.right_tail == waves.right_head  # a shock
    s = waves.right_head
    assert SOD_RIGHT[0] * s == pytest.approx(star.rho_right * (s - star.u), rel=1e-10)
    assert s == pytest.approx(1.75216, rel=1e-5)
    t = 0.2
    x = 0.5 + t * np.array([waves.left_head - 0.1, 0.5 * (waves.left_tail + waves.contact),
                            0.5 * (waves.contact + s), s + 0.1])
    rho, u, p = riemann.sample(x, t, SOD_LEFT, SOD_RIGHT, 1.4, 0.5)
    np.testing.assert_allclose(rho, [1.0, star.rho_left, star.rho_right, 0.125], rtol=1e-12)
    np.testing.assert_allclose(u, [0.0, star.u, star.u, 0.0], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(p, [1.0, star.p, star.p, 0.1], rtol=1e-12)


def test_sampled_solution_conserves_mass_momentum_energy():
    """The exact solution conserves mass, momentum and total energy: the integrals over
    [0, 1] at t = 0.2 (no wave has left the interval) equal the initial ones, up to the
    quadrature error of 2e5 trapezoids across the discontinuities (< 1e-5)."""
    gamma, t = 1.4, 0.2
    x = np.linspace(0.0, 1.0, 200001)
    rho, u, p = riemann.sample(x, t, SOD_LEFT, SOD_RIGHT, gamma, 0.5)
    energy = p / (gamma - 1.0) + 0.5 * rho * u**2

    def integral(f):
        return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x)))

    assert integral(rho) == pytest.approx(0.5 * 1.0 + 0.5 * 0.125, abs=1e-5)
    # momentum: the pressure difference pushes for time t, d/dt int rho u = p_L - p_R
    assert integral(rho * u) == pytest.approx((1.0 - 0.1) * t, abs=1e-5)
    # energy: the fluxes at both ends are zero (u = 0 there)
    assert integral(energy) == pytest.approx(0.5 * (1.0 + 0.1) / (gamma - 1.0), abs=1e-5)
    # the rarefaction is continuous: no jump larger than the grid step allows
    fan = (x > 0.5 + t * -1.2) & (x < 0.5 + t * -0.07)
    assert np.max(np.abs(np.diff(rho[fan]))) < 1e-4


def test_riemann_rejects_bad_input():
    with pytest.raises(ValueError, match="vacuum"):
        riemann.star_state((1.0, -10.0, 0.4), (1.0, 10.0, 0.4), 1.4)
    with pytest.raises(ValueError, match="gamma"):
        riemann.star_state(SOD_LEFT, SOD_RIGHT, 1.0)
    with pytest.raises(ValueError, match="rho > 0"):
        riemann.star_state((0.0, 0.0, 1.0), SOD_RIGHT, 1.4)
    with pytest.raises(ValueError, match="t must be > 0"):
        riemann.sample([0.5], 0.0, SOD_LEFT, SOD_RIGHT, 1.4, 0.5)


def test_sod_shock_tube_against_exact_solution(lmp, tmp_path):
    """pair_style sph/exlo, ideal gas gamma 1.4, Sod's tube at t = 0.2 (bench/shock_tube.py
    for the set-up and why density summation). The issue's criteria: post-shock plateau
    density within 5 % of rho*_R = 0.26557 and shock position within 2 smoothing lengths
    of x0 + S t. Tight regression values beside them (measured: -0.35 %, +0.06 h,
    at dx = 1/400, h = 3.7 dx). The walls are static and the pair style conserves
    energy: total energy drift below 1e-4 (measured 2.5e-6)."""
    r = st.run_case(lmp, str(tmp_path))
    print(f"{r['particles']} particles, {r['steps']} steps, {r['wall_s']:.1f} s: plateau "
          f"{r['rho_plateau']:.5f} vs {r['rho_plateau_exact']:.5f} ({100 * r['rho_plateau_error']:+.2f} %), "
          f"shock {r['x_shock']:.5f} vs {r['x_shock_exact']:.5f} ({r['shock_error_h']:+.2f} h)")
    # the energies really were set: internal energy 0.5 * (1 * 2.5 + 0.125 * 2.0) * width
    width = st.NY * st.DX
    assert r["energy_start"][1] == pytest.approx(0.5 * (2.5 + 0.125 * 2.0) * width, rel=1e-12)
    assert r["energy_start"][0] == 0.0
    assert abs(r["t"] - st.T_END) < 0.01 * st.T_END

    assert abs(r["rho_plateau_error"]) < 0.05
    assert abs(r["shock_error_h"]) < 2.0
    # regression: a change of the scheme shows here long before it breaks the criteria
    assert r["rho_plateau"] == pytest.approx(0.26465, rel=1e-3)
    assert r["shock_error_h"] == pytest.approx(0.06, abs=0.05)
    assert r["rho_plateau_std"] < 0.002  # a flat plateau, no ringing

    e0, e1 = r["energy_start"][2], r["energy_end"][2]
    assert abs(e1 - e0) < 1e-4 * e0
    # the gas really moved: kinetic energy of the order of rho* u*^2 / 2 over the plateaus
    assert r["energy_end"][0] > 0.05 * e0
