"""Axisymmetric (r-z) solid SPH, pair_style sph/exlo/rz: closed-form rates of a uniform
radial expansion, rest next to the axis, the Lame thick-walled cylinder, bad input."""

import numpy as np
import pytest
from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY

from conftest import IRON

DX = 0.25e-3
RHO0 = 7850.0
G = 80.0e9
# columns of the fix sph/exlo state (src/SPH-EXLO/sph_exlo_state.h)
RHO, DRHO, DS = 0, 14, 16


def kernel_moment(hfac=1.2):
    """M = -sum_j A (x_j - x_i) dW/dx_i over a full square lattice, cubic spline in 2-D:
    the factor by which the SPH gradient of a linear field falls short of 1."""
    h = hfac
    k = np.arange(-4, 5)
    X, Y = np.meshgrid(k, k)
    q = np.hypot(X, Y) / h
    c = 10.0 / (7.0 * np.pi * h**4)
    dw_over_r = np.where(q < 1, c * (-3 + 2.25 * q),
                         np.where(q < 2, -c * 0.75 * (2 - q) ** 2 / np.maximum(q, 1e-12), 0.0))
    return -float(np.sum(X * X * dw_over_r))


def column(lmp, r_cells, z_cells, inner=0.0, hoop="exact", material="ArmcoIronElastic",
           pair_extra=""):
    """Particles at (i + 1/2) dx in r from inner to inner + r_cells, z periodic, ring masses."""
    commands = [
        "units si", "dimension 2", "boundary f p p", "atom_style atomic",
        "atom_modify map array", f"lattice sq {DX} origin 0.5 0.5 0.0",
        f"region box block 0 {inner + r_cells + 4} 0 {z_cells} -0.5 0.5", "create_box 1 box",
        f"region body block {inner} {inner + r_cells} 0 {z_cells} -0.5 0.5",
        "create_atoms 1 region body",
        "fix rm all property/atom rmass ghost yes",
        f"variable ring atom 2.0*PI*x*{RHO0}*{DX * DX}", "set group all mass v_ring",
        f"neighbor {0.2 * DX} bin",
        f"pair_style sph/exlo/rz {1.2 * DX} hoop {hoop} {pair_extra}",
        f"pair_coeff * * {IRON} {material}",
    ]
    for command in commands:
        lmp.command(command)


def local(lmp, name):
    n = lmp.extract_setting("nlocal")
    return lmp.numpy.extract_atom(name)[:n].copy()


@pytest.mark.parametrize("rate", [1.0e3, -1.0e3])
def test_uniform_radial_expansion(lmp, rate):
    """v_r = a r, v_z = 0 in a stress-free column: closed form drho/dt = -2 a rho, hoop
    strain rate a, and by Hooke dS/dt = 2G a (1/3, -2/3, 1/3) for (rr, zz, tt).
    The SPH gradient of a linear field is M a with the lattice moment M = 0.9908 of the
    cubic spline at h = 1.2 dx (the same factor as in Cartesian SPH), the hoop rate is
    exact: so drho/dt = -(M+1) a rho and dS/dt = 2G a ((2M-1), -(M+1), (2-M))/3. Every
    particle more than 2h from the outer surface, the two columns next to the axis
    included, must have exactly these rates (1e-9: the images across the axis complete
    the support), and they are within 2 % of the closed form (twice 1 - M)."""
    column(lmp, 20, 6)
    lmp.command("fix int all sph/exlo cfl 0.3")
    lmp.command(f"variable vr atom {rate}*x")
    lmp.command("velocity all set v_vr 0.0 0.0 units box")
    lmp.command("run 0")
    n = lmp.extract_setting("nlocal")
    state = lmp.numpy.extract_fix("int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n]
    x = local(lmp, "x")
    interior = x[:, 0] < (20 - 2.4) * DX
    assert np.any(x[interior, 0] < DX)  # the axis column is tested

    M = kernel_moment()
    drho = state[interior, DRHO] / (-2.0 * rate * RHO0)
    dS = state[interior, DS:DS + 4]
    closed = 2.0 * G * rate * np.array([1.0 / 3.0, -2.0 / 3.0, 1.0 / 3.0])
    print(f"M = {M:.6f}, drho ratio {drho.min():.6f}..{drho.max():.6f}")
    assert drho == pytest.approx((M + 1.0) / 2.0, rel=1e-9)
    assert drho == pytest.approx(1.0, rel=0.02)
    expected = np.array([2.0 * M - 1.0, (M + 1.0) / 2.0, 2.0 - M])
    for k in range(3):
        ratio = dS[:, k] / closed[k]
        assert ratio == pytest.approx(expected[k], rel=1e-9)
        assert ratio == pytest.approx(1.0, rel=0.02)
    assert np.abs(dS[:, 3]).max() < 1e-9 * abs(closed[0])  # no shear


def test_rest_state_next_to_the_axis(lmp):
    """A stress-free column at rest stays exactly at rest for 200 steps."""
    column(lmp, 12, 4)
    lmp.command("fix int all sph/exlo cfl 0.3")
    lmp.command("run 200")
    assert np.abs(local(lmp, "v")).max() < 1e-12


@pytest.mark.parametrize("hoop,bound", [("kernel", 1e-6), ("exact", 0.03)])
def test_compressed_column_next_to_the_axis(lmp, hoop, bound):
    """A column (radius 40 dx, z periodic) compressed uniformly to 1.01 rho0 (p = 1.05 GPa)
    with a free outer surface: until the rarefaction from the surface arrives, the
    material within 10 dx of the axis is in equilibrium and must stay at rest. The
    free-surface speed p/(rho c_L) is 26 m/s. With hoop kernel the hoop term is the kernel
    estimate that balances the stress divergence exactly: only round-off (measured 1e-10
    m/s; bound 1e-6 m/s). With hoop exact the divergence of the stress carries the
    kernel moment M = 0.9908 while 1/r is exact, which leaves a force (1 - M) p / (rho r):
    measured 0.4 m/s = 1.5 % of p/(rho c_L); bound 3 %, twice 1 - M."""
    column(lmp, 40, 4, hoop=hoop)
    lmp.command("fix int all sph/exlo cfl 0.3")
    lmp.command("run 0")
    n = lmp.extract_setting("nlocal")
    state = lmp.numpy.extract_fix("int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    state[:n, RHO] = 1.01 * RHO0
    lmp.command("compute s all sph/exlo/atom p cl")
    lmp.command("variable t equal time")
    # the rarefaction runs in from r = 40 dx at c_L = 5.2 km/s: at 0.47 us it is at 30 dx
    lmp.command("fix stop all halt 1 v_t > 0.47e-6 error continue")
    lmp.command("run 10000")
    x, v = local(lmp, "x"), local(lmp, "v")
    fields = lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n]
    scale = fields[:, 0].max() / (1.01 * RHO0 * fields[:, 1].max())
    near = x[:, 0] < 10 * DX
    vmax = np.abs(v[near]).max()
    print(f"{hoop}: |v| near the axis {vmax:.3g} m/s, p/(rho c_L) {scale:.3g} m/s, "
          f"surface {np.abs(v).max():.3g} m/s")
    assert np.abs(v).max() > 0.5 * scale  # the surface does move
    if hoop == "kernel":
        assert vmax < bound
    else:
        assert vmax < bound * scale


def test_lame_thick_walled_cylinder(lmp):
    """Thick-walled cylinder a = 5 mm, b = 10 mm (20 particles across), plane strain (z
    periodic), internal pressure P = 100 MPa applied as the radial force P 2 pi a dz on
    each particle of the inner row, damped to rest. Lame: sigma_rr = A - B/r^2,
    sigma_tt = A + B/r^2, A = P a^2/(b^2 - a^2), B = P a^2 b^2/(b^2 - a^2). Rows 1..19
    (all but the loaded row, whose stress the body force smears over dx) within 5 % of
    P: the measured deviation is at most 3.5 % of P, an even-odd oscillation of the
    rows next to the loaded one that decays outwards (1 % of P from the 8th row on).
    Static equilibrium of the hoop force fixes sum_rows sigma_tt dx = P a exactly
    up to the strain of the areas (0.1 %)."""
    a, b, P = 5.0e-3, 10.0e-3, 100.0e6
    nz = 4
    column(lmp, 20, nz, inner=a / DX)
    lmp.command(f"region inner block INF {a / DX + 1} INF INF INF INF")
    lmp.command("group inner region inner")
    lmp.command(f"variable fp equal {P}*2.0*PI*{a}*{DX}")
    lmp.command("fix load inner addforce v_fp 0.0 0.0")
    # mass-proportional damping at about twice the breathing frequency c_L / r
    lmp.command("variable dmx atom -1.0e6*mass*vx")
    lmp.command("variable dmy atom -1.0e6*mass*vy")
    lmp.command("fix damp all addforce v_dmx v_dmy 0.0")
    lmp.command("fix int all sph/exlo cfl 0.3")
    lmp.command("compute s all sph/exlo/atom sxx szz")
    lmp.command("run 3000")
    n = lmp.extract_setting("nlocal")
    x, v = local(lmp, "x"), local(lmp, "v")
    s = lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n]
    assert np.abs(v).max() < 1e-4  # at rest

    r = x[:, 0]
    row = np.floor((r - a) / DX).astype(int)
    A = P * a * a / (b * b - a * a)
    B = P * a * a * b * b / (b * b - a * a)
    worst = 0.0
    for k in range(1, 20):
        m = row == k
        rk = r[m].mean()
        err_rr = abs(s[m, 0].mean() - (A - B / rk**2)) / P
        err_tt = abs(s[m, 1].mean() - (A + B / rk**2)) / P
        worst = max(worst, err_rr, err_tt)
    print(f"largest deviation from Lame: {worst:.4f} P")
    assert worst < 0.05
    hoop_sum = s[:, 1].sum() / nz * DX
    print(f"sum of hoop stresses / (P a) - 1 = {hoop_sum / (P * a) - 1:.2e}")
    assert hoop_sum == pytest.approx(P * a, rel=2e-3)


SETUP_2D = [
    "units si", "dimension 2", "boundary f p p", "atom_style atomic",
    "lattice sq 1.0e-3 origin 0.5 0.5 0.0", "region box block 0 6 0 4 -0.5 0.5",
    "create_box 1 box", "create_atoms 1 box", "neighbor 2.0e-4 bin",
]
RMASS = ["fix rm all property/atom rmass ghost yes",
         "variable ring atom 2.0*PI*x*7850.0*1.0e-6", "set group all mass v_ring"]
PAIR_RZ = ["pair_style sph/exlo/rz 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron",
           "fix int all sph/exlo cfl 0.3"]
SETUP_3D = ["units si", "atom_style atomic", "lattice sc 1.0e-3",
            "region box block 0 4 0 4 0 4", "create_box 1 box", "create_atoms 1 box",
            "mass 1 7.85e-6", "neighbor 2.0e-4 bin"]

BAD = [
    ("dimension 3", SETUP_3D + PAIR_RZ + ["run 0"],
     "pair_style sph/exlo/rz requires dimension 2 (x = r, y = z), got dimension 3"),
    ("no rmass", SETUP_2D + ["mass 1 1.0e-5"] + PAIR_RZ + ["run 0"],
     "pair_style sph/exlo/rz requires per-atom masses"),
    ("ghost masses", SETUP_2D + ["fix rm all property/atom rmass", "set group all mass 1.0e-5"]
     + PAIR_RZ + ["run 0"], "ghost atoms have no mass; with fix property/atom rmass add 'ghost yes'"),
    ("unknown keyword", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 swirl yes"],
     "pair_style sph/exlo/rz: unknown keyword swirl"),
    ("hoop value", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 hoop round"],
     "pair_style sph/exlo/rz: hoop must be exact or kernel, got round"),
    ("hoop no value", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 hoop"],
     "pair_style sph/exlo/rz hoop"),
    ("axis_dt value", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 axis_dt maybe"],
     "Expected boolean parameter instead of 'maybe'"),
    ("density summation", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 density summation"],
     "keyword density of pair_style sph/exlo is not available in axisymmetry"),
    ("artificial stress", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 artificial_stress 0.3 4"],
     "keyword artificial_stress of pair_style sph/exlo is not available in axisymmetry"),
    ("alpha negative", SETUP_2D + RMASS + ["pair_style sph/exlo/rz 1.2e-3 alpha -1"],
     "alpha must be >= 0, got -1"),
    ("wall on the axis", SETUP_2D + RMASS + PAIR_RZ + ["fix w all wall/sph/exlo xlo 0.0", "run 0"],
     "pair_style sph/exlo/rz: fix wall/sph/exlo xlo is not allowed"),
    ("periodic r", [c.replace("boundary f p p", "boundary p p p") for c in SETUP_2D] + RMASS
     + PAIR_RZ + ["run 0"], "pair_style sph/exlo/rz: x is the radius and cannot be periodic"),
]


@pytest.mark.parametrize("name,commands,message", BAD, ids=[c[0] for c in BAD])
def test_bad_input(lmp, name, commands, message):
    with pytest.raises(Exception) as info:
        for command in commands:
            lmp.command(command)
    assert message in str(info.value)


def test_atom_on_the_axis_is_named(lmp):
    """A particle at r <= 0 has no ring: the run stops naming it."""
    for command in ["units si", "dimension 2", "boundary f p p", "atom_style atomic",
                    "atom_modify map array", "region box block -0.002 0.006 0 0.004 -0.5e-3 0.5e-3 units box",
                    "create_box 1 box", "create_atoms 1 single 0.5e-3 0.5e-3 0.0 units box",
                    "create_atoms 1 single 0.0 1.5e-3 0.0 units box",
                    "fix rm all property/atom rmass ghost yes", "set group all mass 1.0e-5",
                    "neighbor 2.0e-4 bin"] + PAIR_RZ:
        lmp.command(command)
    with pytest.raises(Exception) as info:
        lmp.command("run 0")
    assert "pair_style sph/exlo/rz: atom 2 is at r = x = 0" in str(info.value)


@pytest.mark.parametrize("policy", ["", "isolated free"])
def test_isolated_ring_is_named_unless_free(lmp, policy):
    """A ring far from every other particle (and from the axis) has no neighbour in its
    support: by default the run stops naming it, with isolated free it flies on."""
    column(lmp, 4, 4, pair_extra=policy)
    lmp.command("create_atoms 1 single 7.5 2.0 0.0")
    natoms = int(lmp.get_natoms())
    lmp.command(f"set atom {natoms} mass {2.0 * 3.141592653589793 * 7.5 * DX * RHO0 * DX * DX}")
    lmp.command("fix int all sph/exlo cfl 0.3")
    if policy:
        lmp.command("run 5")
    else:
        with pytest.raises(Exception) as info:
            lmp.command("run 0")
        assert (f"pair_style sph/exlo/rz: atom {natoms} has no neighbour within the kernel support"
                in str(info.value))


def rates_far_from_axis(lmp, style):
    """Density and energy rates of a compressed block at r = 100 mm, averaged over the
    columns symmetric about its centre (where the hoop terms cancel)."""
    for command in [
        "units si", "dimension 2", "boundary f p p", "atom_style atomic",
        "atom_modify map array", f"lattice sq {DX} origin 0.5 0.5 0.0",
        "region box block 0 430 0 6 -0.5 0.5", "create_box 1 box",
        "region body block 400 420 0 6 -0.5 0.5", "create_atoms 1 region body",
        "fix rm all property/atom rmass ghost yes",
        f"variable m atom {'2.0*PI*x*' if style.endswith('rz') else ''}{RHO0}*{DX * DX}",
        "set group all mass v_m", f"neighbor {0.2 * DX} bin",
        f"pair_style {style} {1.2 * DX}", f"pair_coeff * * {IRON} ArmcoIronElastic",
        "fix int all sph/exlo cfl 0.3",
        f"variable vx atom -2.0e3*(x-{410 * DX})", "velocity all set v_vx 0.0 0.0 units box",
        "run 0",
    ]:
        lmp.command(command)
    n = lmp.extract_setting("nlocal")
    state = lmp.numpy.extract_fix("int", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n]
    x = local(lmp, "x")
    mid = np.abs(x[:, 0] - 410 * DX) < 4 * DX
    return state[mid, DRHO].mean(), state[mid, DRHO + 1].mean()


def test_far_from_the_axis_it_is_plane_strain(lmp):
    """At r = 400 h the rz style must give the rates of the plane strain style (the
    viscosity Pi/eta_bar with ring masses is the plane strain viscosity): density and
    energy rates (compression and viscous heating) of the middle columns of a block
    compressed in r agree to 1e-4 (measured 3e-5, the order of dx/r squared terms)."""
    rz = rates_far_from_axis(lmp, "sph/exlo/rz")
    import sphexlo

    other = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        planar = rates_far_from_axis(other, "sph/exlo")
    finally:
        other.close()
    assert rz[0] == pytest.approx(planar[0], rel=1e-4)
    assert rz[1] == pytest.approx(planar[1], rel=1e-4)


def test_two_ranks_agree_with_one(tmp_path):
    """The Taylor example at refine 1 to 10 us on 1 and 2 MPI ranks: the images of
    ghost atoms and the reverse communication of the hoop sums give the same final
    length and footprint (printed to 1 um)."""
    import os

    from conftest import REPO
    from sphexlo.launch import run_lmp

    script = os.path.join(REPO, "examples", "taylor-rz", "in.taylor-rz")
    lines = {}
    for nprocs in (1, 2):
        out = run_lmp(script, {"t_end": "10.0e-6", "dumpfile": str(tmp_path / f"d{nprocs}")}, workdir=os.path.dirname(script), nprocs=nprocs).output
        line = [l for l in out.splitlines() if l.startswith("TAYLOR")][0].split()
        lines[nprocs] = (float(line[2]), float(line[4]))
    assert lines[1] == lines[2]


def test_two_threads_agree_with_one(tmp_path):
    """The Taylor example at refine 1 for 200 steps with package omp 1 and 2: the real
    pairs run on both threads (the fewest threads of a per-atom loop of the pair, extract
    "sph/exlo:atom_threads", is 2), and the final positions and velocities agree to 1e-12
    relative (their shares of neighbours are added per thread: the sums differ in the
    order of additions only)."""
    import json
    import os
    import subprocess
    import sys

    from conftest import REPO
    from sphexlo.dumps import read_dump

    example = os.path.join(REPO, "examples", "taylor-rz")
    text = open(os.path.join(example, "in.taylor-rz")).read()
    text = (text.replace("format float %.8g", "format float %.17g")
            .replace("../../potentials/", os.path.join(REPO, "potentials") + "/"))
    # the threads are read after the run of the example, before its closing run 0
    # (whose set-up tallies the virial pair by pair, on one thread)
    run = "run             ${nsteps}\n"
    assert run in text
    script, rest = tmp_path / "in.taylor-rz", tmp_path / "in.rest"
    script.write_text(text[:text.index(run) + len(run)])
    rest.write_text(text[text.index(run) + len(run):])
    results = {}
    for threads in (1, 2):
        dump = tmp_path / f"t{threads}.dump"
        code = f"""
import json
import sphexlo
lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite", "-pk", "omp", "{threads}",
                              "-var", "nsteps", "200", "-var", "dumpfile", {str(dump)!r}])
lmp.file({str(script)!r})
print("THREADS", json.dumps(lmp.extract_pair("sph/exlo:atom_threads")))
lmp.file({str(rest)!r})
lmp.close()
"""
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              timeout=600, cwd=tmp_path)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        line = next(l for l in proc.stdout.splitlines() if l.startswith("THREADS "))
        results[threads] = (json.loads(line.split()[1]), read_dump(dump, packed=False))
    assert results[1][0] == 1
    assert results[2][0] == 2, "package omp 2 ran a per-atom loop of sph/exlo/rz on one thread"
    a, b = results[1][1], results[2][1]
    order_a, order_b = np.argsort(a["id"]), np.argsort(b["id"])
    worst = 0.0
    for name in ("x", "y", "vx", "vy"):
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        worst = max(worst, np.abs(a[name][order_a] - b[name][order_b]).max() / scale)
    print(f"rz Taylor, 1 vs 2 threads: max relative difference {worst:.3e}")
    assert worst <= 1e-12
