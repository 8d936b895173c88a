"""Randles-Libersky kernel gradient correction (pair_style sph/exlo correction yes)."""

import numpy as np
import pytest

from conftest import IRON
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

GAMMA_DOT = 1.0e4  # 1/s


def shear_block(tmp_path, name, option):
    """A free 6 x 6 x 6 block with the linear velocity field v_x = gamma_dot y, one
    step of 1e-12 s: the stored equivalent strain rate of every particle is that of
    the field, sqrt(2/3 d':d') = gamma_dot / sqrt(3)."""
    script = tmp_path / f"in.{name}"
    script.write_text(f"""
units si
boundary s s s
atom_style atomic
atom_modify map array
lattice sc 1.0e-3
region box block -1 7 -1 7 -1 7
create_box 1 box
region blk block 0 5.5 0 5.5 0 5.5
create_atoms 1 region blk
mass 1 7.85e-6
neighbor 2.0e-4 bin
pair_style sph/exlo 1.2e-3 {option}
pair_coeff * * {IRON} ArmcoIronElastic
fix int all sph/exlo
timestep 1.0e-12
variable vx atom {GAMMA_DOT}*y
velocity all set v_vx 0 0 units box
run 1
write_dump all custom {name}.dump id x y z f_int[37] modify sort id format float %.17g
""")
    run_lmp(str(script), workdir=tmp_path)
    return read_dump(tmp_path / f"{name}.dump", packed=False)


def test_corrected_gradient_is_exact_for_a_linear_field(tmp_path):
    """Patch test: with the correction the velocity gradient of a linear field is
    exact at every particle, free surfaces and corners included (bound 1e-6 relative:
    the field moved by 1e-12 s, round-off of the moment-matrix inverse); without it
    the surface particles are off by tens of per cent."""
    exact = GAMMA_DOT / np.sqrt(3.0)
    plain = shear_block(tmp_path, "plain", "")
    corrected = shear_block(tmp_path, "corrected", "correction yes")
    err_plain = np.abs(plain["f_int[37]"] / exact - 1.0).max()
    err_corr = np.abs(corrected["f_int[37]"] / exact - 1.0).max()
    print(f"largest strain-rate error: plain {err_plain:.3e}, corrected {err_corr:.3e}")
    assert err_corr < 1e-6
    assert err_plain > 0.1


def test_correction_off_is_off(tmp_path):
    a = shear_block(tmp_path, "a", "")
    b = shear_block(tmp_path, "b", "correction no")
    assert np.array_equal(a["f_int[37]"], b["f_int[37]"])


def test_stress_correction_is_exact_for_a_linear_field(tmp_path):
    """The patch test of correction stress: the gradient that drives the stress update is
    that of the linear field at every particle (1e-6 relative)."""
    exact = GAMMA_DOT / np.sqrt(3.0)
    corrected = shear_block(tmp_path, "stress", "correction stress")
    assert np.abs(corrected["f_int[37]"] / exact - 1.0).max() < 1e-6


def test_conservative_correction_on_the_linear_field(tmp_path):
    """The patch test of correction conservative, whose K is limited to |K| <= 2: exact
    (1e-6) inside the block; on the faces, where the lattice at h = 1.2 dx needs
    |K| = 2.037 (sum over the sites of a face of a 7^3 lattice, computed beside the
    test), within a few per cent of exact (measured: 1.8 % mid-face, 2.7 % next to an
    edge; bound 3 %); at edges and corners (|K| 3.4 and 4.3) only partly corrected, but
    never worse than the plain gradient."""
    exact = GAMMA_DOT / np.sqrt(3.0)
    cons = shear_block(tmp_path, "cons", "correction conservative")
    plain = shear_block(tmp_path, "plain", "")
    error = np.abs(cons["f_int[37]"] / exact - 1.0)
    sites = np.rint(np.c_[cons["x"], cons["y"], cons["z"]] / 1.0e-3).astype(int)
    on_boundary = ((sites == 0) | (sites == 5)).sum(axis=1)
    assert error[on_boundary == 0].max() < 1e-6
    assert error[on_boundary == 1].max() < 0.03
    assert error.max() < np.abs(plain["f_int[37]"] / exact - 1.0).max()


def oscillating_block(tmp_path, name, option, steps=400, cfl=0.3):
    """A free elastic 7 x 7 x 7 block whose particles start with random velocities of
    1 m/s (seeded): elastic waves and particle-scale noise, no wall. Returns the thermo
    rows step, kinetic + internal energy and the three momentum components."""
    script = tmp_path / f"in.{name}"
    script.write_text(f"""
units si
boundary s s s
atom_style atomic
atom_modify map array
lattice sc 1.0e-3 origin 0.5 0.5 0.5
region box block -2 9 -2 9 -2 9
create_box 1 box
region blk block 0 7 0 7 0 7
create_atoms 1 region blk
mass 1 7.85e-6
neighbor 2.0e-4 bin
pair_style sph/exlo 1.2e-3 viscosity limited {option}
pair_coeff * * {IRON} ArmcoIronElastic
fix int all sph/exlo cfl {cfl}
velocity all create 1.0 4928459 dist uniform mom yes units box
compute p all momentum
variable px equal vcm(all,x)*mass(all)
variable py equal vcm(all,y)*mass(all)
variable pz equal vcm(all,z)*mass(all)
thermo_style custom step f_int[3] v_px v_py v_pz
thermo_modify format float %.17g
thermo 50
run {steps}
""")
    out = run_lmp(str(script), workdir=tmp_path).output
    rows = []
    reading = False
    for line in out.splitlines():
        words = line.split()
        if words[:2] == ["Step", "f_int[3]"]:
            reading = True
            continue
        if reading:
            if not words or not words[0].isdigit():
                reading = False
                continue
            rows.append([float(w) for w in words])
    return np.array(rows)


def test_conservative_correction_conserves_energy_and_momentum(tmp_path):
    """Conservation of correction conservative (Bonet & Lok 1999): the pair force is
    antisymmetric, so the total momentum stays at its initial zero to round-off
    (1e-12 of the momentum scale m_total * 1 m/s); its work is the stress power of the
    corrected gradient, and the energy update takes the work of the kicks
    (sph_exlo_compatible_energy.h), so kinetic + internal energy change by round-off only,
    as in the plain scheme (bound 1e-12; measured 1.3e-15 for both). correction full
    corrects the rates but not the force, so its heating is not the work of its force and
    the energy drifts (measured 4.6e-2; bound 1e-3, far above round-off)."""
    cons = oscillating_block(tmp_path, "cons", "correction conservative")
    plain = oscillating_block(tmp_path, "plain", "")
    full = oscillating_block(tmp_path, "full", "correction full")
    mtotal = 343 * 7.85e-6
    assert np.abs(cons[:, 2:5]).max() < 1e-12 * mtotal
    drift = lambda rows: np.abs(rows[:, 1] / rows[0, 1] - 1.0).max()
    print(f"energy drift: conservative {drift(cons):.3e}, plain {drift(plain):.3e}, "
          f"full {drift(full):.3e}")
    assert drift(cons) < 1.0e-12
    assert drift(plain) < 1.0e-12
    assert drift(full) > 1.0e-3
