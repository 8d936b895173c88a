"""Every optional term is active when switched on and really off when switched off."""

import numpy as np
import pytest

from conftest import IRON
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

LINEAR = """material LinearElastic
  units si
  density 7850.0
  eos linear c0 3630.0
  strength elastic shear 80.0e9
end
"""


def collision(tmp_path, name, pair="", fix="", material="ArmcoIron", potential=IRON, steps=250):
    """Two blocks colliding at 2 x 150 m/s (plastic for Armco iron): 500 atoms."""
    script = tmp_path / f"in.{name}"
    script.write_text(f"""
units si
boundary s s s
atom_style atomic
atom_modify map array
lattice sc 1.0e-3
region box block -1 24 -1 6 -1 6
create_box 1 box
region a block 0 9.5 0 4.5 0 4.5
region b block 12 21.5 0 4.5 0 4.5
create_atoms 1 region a
create_atoms 1 region b
group a region a
group b region b
mass 1 7.85e-6
neighbor 2.0e-4 bin
pair_style sph/exlo 1.2e-3 {pair}
pair_coeff * * {potential} {material}
fix int all sph/exlo cfl 0.3 {fix}
velocity a set 150.0 0 0 units box
velocity b set -150.0 0 0 units box
run {steps}
write_dump all custom {name}.dump id x y z vx vy vz f_int[1] f_int[2] f_int[3] f_int[9] modify sort id format float %.17g
""")
    run_lmp(str(script), workdir=tmp_path)
    return read_dump(tmp_path / f"{name}.dump", packed=False)


def same(a, b, keys=("x", "y", "z", "vx", "vy", "vz", "f_int[1]", "f_int[2]", "f_int[3]")):
    return all(np.array_equal(a[k], b[k]) for k in keys)


def test_xsph_off_is_off_and_on_is_active(tmp_path):
    base = collision(tmp_path, "base")
    zero = collision(tmp_path, "zero", fix="xsph 0.0")
    on = collision(tmp_path, "on", fix="xsph 0.5")
    assert same(base, zero)
    # XSPH moves particles with the smoothed velocity, not with their own
    assert np.abs(on["x"] - base["x"]).max() > 1e-6


def test_energy_equation_off(tmp_path):
    """With an EOS and strength that do not depend on e, 'energy no' leaves the
    trajectory bitwise unchanged and e at zero; with 'energy yes' e grows."""
    potential = tmp_path / "linear.sphexlo"
    potential.write_text(LINEAR)
    on = collision(tmp_path, "on", material="LinearElastic", potential=potential)
    off = collision(tmp_path, "off", fix="energy no", material="LinearElastic", potential=potential)
    assert same(on, off, keys=("x", "y", "z", "vx", "vy", "vz", "f_int[1]", "f_int[3]"))
    assert np.all(off["f_int[2]"] == 0.0)
    assert np.abs(on["f_int[2]"]).max() > 0.0


def test_viscosity_off_and_on(tmp_path):
    """alpha = beta = 0 switches the Monaghan viscosity off: the trajectory changes, and
    both runs conserve kinetic + internal energy (the viscosity turns kinetic energy
    into heat, it neither creates nor destroys energy): 1 % as in the collision test."""
    potential = tmp_path / "linear.sphexlo"
    potential.write_text(LINEAR)
    av = collision(tmp_path, "av", material="LinearElastic", potential=potential, steps=120)
    none = collision(tmp_path, "none", pair="alpha 0.0 beta 0.0", material="LinearElastic",
                     potential=potential, steps=120)
    assert not same(av, none)
    e0 = 0.5 * 7.85e-6 * 150.0**2 * len(av["x"])
    for run in (av, none):
        kinetic = 0.5 * 7.85e-6 * (run["vx"] ** 2 + run["vy"] ** 2 + run["vz"] ** 2).sum()
        internal = 7.85e-6 * run["f_int[2]"].sum()
        assert kinetic + internal == pytest.approx(e0, rel=0.01)


def test_density_summation_is_active(tmp_path):
    """Summation sets rho_i = sum_j m_j W_ij: at the free surfaces of a block that has
    not moved yet this is below rho0 (missing neighbours), continuity keeps rho0."""
    cont = collision(tmp_path, "cont", steps=0)
    summ = collision(tmp_path, "summ", pair="density summation", steps=0)
    assert np.all(cont["f_int[1]"] == 7850.0)
    assert summ["f_int[1]"].min() < 0.7 * 7850.0
    # the best-surrounded particles of these 5 x 5 x 10 blocks come close to rho0
    assert summ["f_int[1]"].max() > 0.9 * 7850.0


@pytest.mark.parametrize("kernel", ["cubic", "wendland2", "wendland4"])
def test_kernel_choice_is_active(lmp, kernel):
    """The kernel keyword selects the kernel that the pair sums use: the pressure of a
    uniformly compressed periodic block (scenes.compressed_block) is p l, with l the
    lattice sum -(1/3) tr sum_j V r_ij (x) grad W_ij of that kernel, computed here from
    its formula; the sums of the kernels differ by 5e-4 and more, the bound is 1e-9."""
    from scenes import KERNEL_DWDR, MU, compressed_block, lattice_factor, mie_gruneisen_pressure

    dx, _rho, h = compressed_block(lmp, pair_options=f"kernel {kernel}")
    factors = {name: lattice_factor(dx, h, dwdr) for name, dwdr in KERNEL_DWDR.items()}
    press = lmp.get_thermo("press")
    expected = mie_gruneisen_pressure(MU) * factors[kernel]
    print(f"{kernel}: press {press:.9e}, lattice sums {factors}")
    assert press == pytest.approx(expected, rel=1e-9)
    for other, factor in factors.items():
        if other != kernel:
            assert abs(factor / factors[kernel] - 1.0) > 1e-4


def test_hydrodynamic_material_has_no_deviator(tmp_path):
    """strength none: no deviatoric stress, no plastic strain, whatever the impact."""
    d = collision(tmp_path, "hydro", material="ArmcoIronHydro")
    assert np.all(d["f_int[9]"] == 0.0)
