"""The virial of pair_style sph/exlo: ``thermo press`` and ``compute stress/atom`` against
the closed form for a uniformly compressed elastic block, on the vector and scalar loops.

The block is a periodic simple-cubic lattice of ArmcoIronElastic compressed uniformly by
mu = rho/rho0 - 1 = 1 %: spacing dx0 (1 + mu)^(-1/3), mass rho0 dx0^3 = rho dx^3, density
rho (fix property/atom d_sph_rho), at rest. Every particle has the same state: the
stress is sigma = -p I with p the Mie-Grueneisen pressure of the material at e = 0, and
the deviator is zero.

Closed form of the virial. With sigma = -p I the pair force on i from j is
F_ij = -2 m^2 p / rho^2 grad_i W_ij, so the virial tensor sum_pairs r_ij (x) F_ij is
-N (m/rho) p L with the lattice sum L = sum_j (m/rho) r_ij (x) grad_i W_ij, which is -I
for the exact integral and -l I on the lattice (cubic symmetry; l is computed here from
the cubic B-spline, independently of the plugin). With N m/rho = V the pressure is

    P = p l,  P_xx = P_yy = P_zz = p l,  P_xy = P_xz = P_yz = 0,

and each atom's compute stress/atom is -p l m/rho on the diagonal (pressure x volume).

Two bounds: the plugin's virial against p l (1e-9 relative: the same sums, in another
order), and p l against p (the lattice sum within 2 % of the integral at h = 1.2 dx).
The paths: a global virial with newton on is f.r on the vector loop; per-atom virials
(compute stress/atom) make the vector loop fall back to the scalar loop; loop scalar is
the reference. The extract counters of the pair style show which loop ran."""

import numpy as np
import pytest

from scenes import (CELLS, DX0, MU, RHO0, compressed_block, cubic_spline_dwdr,
                    lattice_factor, mie_gruneisen_pressure)


PATHS = [
    # (loop keyword, per-atom virial, newton, loop that must have run)
    ("vector", False, "on", "vector"),
    ("vector", True, "on", "scalar"),
    ("vector", False, "off", "scalar"),
    ("scalar", False, "on", "scalar"),
    ("scalar", True, "on", "scalar"),
]


@pytest.mark.parametrize("loop,per_atom,newton,ran", PATHS,
                         ids=[f"{p[0]}-{'peratom' if p[1] else 'global'}-newton{p[2]}" for p in PATHS])
def test_virial_of_a_uniformly_compressed_block(lmp, loop, per_atom, newton, ran):
    dx, rho, h = compressed_block(lmp, loop, per_atom, newton)
    # the path this case names ran (and only it)
    vector_runs = lmp.extract_pair("sph/exlo:vector_loops")
    scalar_runs = lmp.extract_pair("sph/exlo:scalar_loops")
    assert (vector_runs > 0, scalar_runs > 0) == (ran == "vector", ran == "scalar")

    # the state is the uniform compressed one
    natoms = lmp.get_natoms()
    assert natoms == CELLS**3
    p = mie_gruneisen_pressure(MU)
    state = lmp.numpy.extract_compute("s", 1, 2)
    np.testing.assert_allclose(state[:, 0], rho, rtol=1e-12)
    np.testing.assert_allclose(state[:, 1], p, rtol=1e-12)
    np.testing.assert_allclose(state[:, 2], -p, rtol=1e-12)   # sxx of the total stress

    l_factor = lattice_factor(dx, h, cubic_spline_dwdr)
    expected = p * l_factor
    assert abs(l_factor - 1.0) < 0.02, f"lattice sum {l_factor}: the closed form needs ~1"
    press = lmp.get_thermo("press")
    print(f"{loop}/{ran} newton {newton}: press {press:.6e}, p l {expected:.6e}, p {p:.6e}")
    assert press == pytest.approx(expected, rel=1e-9)
    for name in ("pxx", "pyy", "pzz"):
        assert lmp.get_thermo(name) == pytest.approx(expected, rel=1e-9), name
    for name in ("pxy", "pxz", "pyz"):
        assert abs(lmp.get_thermo(name)) <= 1e-9 * p, name

    if per_atom:
        sa = lmp.numpy.extract_compute("sa", 1, 2)[: lmp.extract_setting("nlocal")]
        volume = RHO0 * DX0**3 / rho
        np.testing.assert_allclose(sa[:, :3], -expected * volume, rtol=1e-9)
        assert np.abs(sa[:, 3:]).max() <= 1e-9 * p * volume
        # the sum of the per-atom stresses is minus the pressure times the box volume
        box = (CELLS * dx) ** 3
        assert -lmp.extract_compute("sum", 0, 1)[0] / box == pytest.approx(expected, rel=1e-9)
