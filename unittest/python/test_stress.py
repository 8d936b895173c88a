"""Stress tests at the edges of the model: uniaxial compression through the validity
limit of the equation of state, and a bar pulled apart (tensile instability)."""

import os

import numpy as np
import pytest
from scipy.spatial import cKDTree

from conftest import IRON, REPO
from sphexlo.launch import run_lmp

ALUMINIUM = os.path.join(REPO, "potentials", "aluminium.sphexlo")
DX = 0.5e-3

# Armco iron of iron.sphexlo and the Tillotson aluminium of aluminium.sphexlo
IRON_MG = dict(rho0=7850.0, c0=3630.0, s=1.8, gamma=1.81, limit=0.8)
AL_TILL = dict(rho0=2700.0, A=75.2e9, B=65.0e9, a=0.5, b=1.63, E0=5.0e6)


def mie_gruneisen(rho, e, rho0, c0, s, gamma, limit):
    """Mie-Grueneisen pressure of material_files.rst, written out independently: the
    Hugoniot cold curve up to mu_max = limit/(s-1), its tangent line beyond."""
    K, a, b = rho0 * c0**2, 1.0 - 0.5 * gamma, s - 1.0

    def hugoniot(mu):
        den = 1.0 - b * mu
        return K * mu * (1.0 + a * mu) / den**2, \
            K * ((1.0 + 2.0 * a * mu) * den + 2.0 * b * mu * (1.0 + a * mu)) / den**3

    mu_max = limit / b
    mu = rho / rho0 - 1.0
    p_max, slope = hugoniot(mu_max)
    cold = np.where(mu <= mu_max, hugoniot(np.minimum(mu, mu_max))[0], p_max + slope * (mu - mu_max))
    return cold + gamma * rho0 * e


def tillotson_compressed(rho, e, rho0, A, B, a, b, E0):
    """Condensed branch of the Tillotson EOS (Melosh 1989), used for rho >= rho0."""
    eta = rho / rho0
    mu = eta - 1.0
    omega = 1.0 + e / (E0 * eta**2)
    return (a + b / omega) * rho * e + A * mu + B * mu**2


def compress(tmp_path, potential, material, rho0, ratio=2.6, speed=500.0):
    """A column of 4 x 4 x 20 particles, periodic across (uniaxial strain), between a
    fixed wall at z = 0 and a piston wall at z = 10 mm moving down at `speed`. The
    particles start with the piston's linear velocity profile, so the column is
    compressed homogeneously (no shock) until the geometric compression L0/L reaches
    `ratio`. Returns the thermo rows: time, dt, mean and max density, mean and max
    pressure, mean energy, L0/L."""
    script = tmp_path / f"in.compress.{material}"
    script.write_text(f"""
units si
dimension 3
boundary p p s
atom_style atomic
atom_modify map array
lattice sc {DX} origin 0.5 0.5 0.5
region box block 0 4 0 4 0 20
create_box 1 box
create_atoms 1 box
mass 1 {rho0 * DX**3}
neighbor {0.3 * DX} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/exlo {1.2 * DX}
pair_coeff * * {potential} {material}
fix int all sph/exlo cfl 0.3
fix base all wall/sph/exlo zlo 0.0
fix piston all wall/sph/exlo zhi 10.0e-3 velocity -{speed}
velocity all ramp vz 0.0 -{speed} z 0.0 10.0e-3 units box
compute s all sph/exlo/atom rho p e
compute rho all reduce ave c_s[1]
compute rhomax all reduce max c_s[1]
compute p all reduce ave c_s[2]
compute pmax all reduce max c_s[2]
compute e all reduce ave c_s[3]
variable ratio equal 10.0e-3/(10.0e-3-{speed}*time)
thermo_style custom step time dt c_rho c_rhomax c_p c_pmax c_e v_ratio
thermo_modify format float %.12g
thermo 20
fix stop all halt 1 v_ratio > {ratio} error continue
run 100000
""")
    out = run_lmp(str(script), workdir=tmp_path).output
    rows = [list(map(float, line.split()))[1:] for line in out.splitlines()
            if len(line.split()) == 9 and line.split()[0].isdigit()]
    return np.array(rows)


@pytest.mark.parametrize("case", ["mie-gruneisen", "tillotson"])
def test_compression_through_the_eos_limit(tmp_path, case):
    """Homogeneous uniaxial compression to rho/rho0 = 2.6. For Armco iron's
    Mie-Grueneisen EOS (s = 1.8) this passes mu_max, where the linear continuation
    starts (rho/rho0 = 2.0), and the Hugoniot pole s/(s-1) = 2.25; for the Tillotson
    aluminium it is far into the compressed branch, which has no pole.
    Pass conditions: the run reaches the target without an error; the pressure is
    finite and strictly increasing at every output; the mean density follows the
    geometric compression within 0.5 %; the column stays homogeneous (max/mean
    density within 0.5 %); the mean pressure is the closed-form EOS at the mean state
    within 1e-3 (all particles share one state, up to the 0.5 %). Measured: the run
    ends at rho/rho0 = 2.58 (iron) with p = 20 TPa, finite; the time step falls to
    0.08 of its initial value as the sound speed rises (no floor is hit)."""
    if case == "mie-gruneisen":
        rows = compress(tmp_path, IRON, "ArmcoIron", IRON_MG["rho0"])
        eos = lambda rho, e: mie_gruneisen(rho, e, **IRON_MG)
        rho0 = IRON_MG["rho0"]
    else:
        rows = compress(tmp_path, ALUMINIUM, "AluminiumTillotson", AL_TILL["rho0"])
        eos = lambda rho, e: tillotson_compressed(rho, e, **AL_TILL)
        rho0 = AL_TILL["rho0"]
    dt, rho, rhomax, p, pmax, e, ratio = rows[:, 1:].T
    print(f"{case}: {len(rows)} outputs, final rho/rho0 {rho[-1] / rho0:.3f} (geometric "
          f"{ratio[-1]:.3f}), p {p[-1]:.4g} Pa, dt {dt[-1] / dt[0]:.3f} of initial")
    assert rho[-1] / rho0 > 2.5
    assert np.all(np.isfinite(pmax)) and np.all(np.diff(p) > 0.0)
    assert np.allclose(rho / rho0, ratio, rtol=5.0e-3)
    assert np.all(rhomax / rho < 1.005)
    compressed = rho > rho0
    assert np.allclose(p[compressed], eos(rho[compressed], e[compressed]), rtol=1.0e-3)


def pulled_bar(tmp_path, artificial_stress, periodic, strain):
    """A 20 mm iron bar (ArmcoIron, no failure) gripped by bonded walls at both ends
    that move apart at 25 m/s each (strain rate 2500/s), with a matching initial
    velocity ramp; the lattice is perturbed by random displacements of up to 0.02 dx
    so that the pairing instability has something to grow from. `periodic`: a 4 x 4
    column periodic across (uniaxial strain: the tension is not limited by yield);
    otherwise a free 6 x 6 bar. Returns (strain, nearest-neighbour distance / dx of
    the closest pair) for every dump frame."""
    name = f"bar_{'p' if periodic else 'f'}_{artificial_stress}"
    width = 4 if periodic else 6
    script = tmp_path / f"in.{name}"
    script.write_text(f"""
units si
dimension 3
boundary s {'p p' if periodic else 's s'}
atom_style atomic
atom_modify map array
lattice sc {DX} origin 0.5 0.5 0.5
region box block -20 20 0 {width} 0 {width}
create_box 1 box
create_atoms 1 box
displace_atoms all random {0.02 * DX} {0.02 * DX} {0.02 * DX} 4711 units box
mass 1 {7850.0 * DX**3}
neighbor {0.3 * DX} bin
neigh_modify every 1 delay 0 check yes
pair_style sph/exlo {1.2 * DX} artificial_stress {artificial_stress} 4
pair_coeff * * {IRON} ArmcoIron
fix int all sph/exlo cfl 0.3
fix left all wall/sph/exlo xlo -10.0e-3 contact bonded velocity -25.0
fix right all wall/sph/exlo xhi 10.0e-3 contact bonded velocity 25.0
velocity all ramp vx -25.0 25.0 x -10.0e-3 10.0e-3 units box
variable strain equal 50.0*time/20.0e-3
dump d all custom 100 {name}.dump id x y z
dump_modify d sort id time yes format float %.10g
thermo 100
fix stop all halt 1 v_strain > {strain} error continue
run 100000
""")
    run_lmp(str(script), workdir=tmp_path)
    return nearest_neighbours(tmp_path / f"{name}.dump", periodic)


def nearest_neighbours(path, periodic):
    """(strain, smallest nearest-neighbour distance / DX) of every frame of a dump of
    id x y z written with the time; y and z periodic with the box if `periodic`. The
    strain is the applied one, 2 x 25 m/s x t / 20 mm."""
    lines = open(path).read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    result = []
    for k in starts:
        n = int(lines[k + 3])
        bounds = np.array([list(map(float, lines[k + 5 + j].split())) for j in range(3)])
        x = np.array([list(map(float, line.split()))[1:4] for line in lines[k + 9:k + 9 + n]])
        if periodic:
            x[:, 1:] -= bounds[1:, 0]
            x[:, 1:] %= bounds[1:, 1] - bounds[1:, 0]
            x[:, 0] -= x[:, 0].min()
            # x is not periodic: a box far longer than the bar keeps it so
            size = [x[:, 0].max() + 1.0, *(bounds[1:, 1] - bounds[1:, 0])]
            tree = cKDTree(x, boxsize=size)
        else:
            tree = cKDTree(x)
        dist, _ = tree.query(x, k=2)
        time = float(lines[k - 1])    # the ITEM: TIME value just before ITEM: TIMESTEP
        result.append((50.0 * time / 20.0e-3, dist[:, 1].min() / DX))
    return result


def test_artificial_stress_prevents_clumping_in_a_pulled_bar(tmp_path):
    """A free iron bar stretched to 10 % strain. Pass condition: with artificial stress
    (epsilon 0.3, n 4) the closest pair of particles never comes nearer than 0.8 dx.
    Why 0.8: a homogeneously stretched bar keeps every spacing at or above the lateral
    spacing, which plastic flow at constant volume shrinks by (1 + strain)^(-1/2) =
    0.953 at 10 % strain, times the 0.96 dx of the perturbed start: 0.915 dx. A
    tolerance of about 0.1 dx for waves and the start of a neck gives 0.8; tensile
    instability pairs particles far closer. Measured: 0.84 dx with artificial stress,
    0.63 dx without, so the test also requires clumping without it (below 0.75 dx):
    the scene must be able to show the instability."""
    with_stress = pulled_bar(tmp_path, 0.3, periodic=False, strain=0.1)
    without = pulled_bar(tmp_path, 0.0, periodic=False, strain=0.1)
    nn_with = min(v for _, v in with_stress)
    nn_without = min(v for _, v in without)
    for label, series in (("with", with_stress), ("without", without)):
        print(f"{label:8s} " + " ".join(f"{e:.4f}:{v:.3f}" for e, v in series))
    print(f"free bar, 10 % strain: closest pair {nn_with:.3f} dx with artificial stress, "
          f"{nn_without:.3f} dx without")
    assert nn_with > 0.8
    assert nn_without < 0.75


def test_artificial_stress_delays_clumping_in_uniaxial_strain(tmp_path):
    """The harder case: a laterally periodic column (uniaxial strain) stretched to 6 %,
    where the tension is not limited by yield (homogeneous pressure K (1/1.06 - 1) =
    -5.9 GPa, no failure model). Here artificial stress does not keep 0.8 dx (measured
    0.75 dx at 6 % strain): it delays the instability. Pass conditions: with artificial
    stress the closest pair stays above 0.9 dx beyond 2.5 % strain (homogeneous
    pressure -2.5 GPa), without it it does not (measured: first below 0.9 dx at 4.3 %
    strain with, 1.9 % without), and at 6 % strain the closest pair is at least 0.1 dx
    farther apart with it than without (measured 0.75 and 0.64 dx)."""
    with_stress = pulled_bar(tmp_path, 0.3, periodic=True, strain=0.06)
    without = pulled_bar(tmp_path, 0.0, periodic=True, strain=0.06)

    def onset(series):
        return next((strain for strain, v in series if v < 0.9), np.inf)

    for label, series in (("with", with_stress), ("without", without)):
        print(f"{label:8s} " + " ".join(f"{e:.4f}:{v:.3f}" for e, v in series))
    print(f"below 0.9 dx from {onset(with_stress):.2%} strain with artificial stress, "
          f"{onset(without):.2%} without; at the end {with_stress[-1][1]:.3f} and "
          f"{without[-1][1]:.3f} dx")
    assert onset(without) < 0.025 < onset(with_stress)
    assert with_stress[-1][1] - without[-1][1] > 0.1
