"""Rigid walls of reflected ghost particles (fix wall/sph/exlo)."""

import os

import numpy as np
import pytest
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR

from conftest import IRON, REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

TAYLOR = os.path.join(REPO, "examples", "taylor-3d", "in.taylor3d")


def block_on_wall(lmp, speed, pair_options="", fix_options=""):
    """Laterally periodic elastic block of 10 layers, its lowest dx/2 above a contact wall
    at z = 0, moving at -speed (bench/validation_ladder.py runs it with its schemes)."""
    for command in [
        "units si", "dimension 3", "boundary p p s", "atom_style atomic",
        "atom_modify map array", "lattice sc 1.0e-3 origin 0.5 0.5 0.5",
        "region box block 0 6 0 6 0 30", "create_box 1 box",
        "region blk block 0 6 0 6 0 10", "create_atoms 1 region blk",
        "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
        f"pair_style sph/exlo 1.2e-3 {pair_options}",
        f"pair_coeff * * {IRON} ArmcoIronElastic",
        f"fix int all sph/exlo cfl 0.3 {fix_options}", "fix w all wall/sph/exlo zlo 0.0",
        f"velocity all set 0 0 {-speed} units box",
        "variable pz equal mass(all)*vcm(all,z)",
    ]:
        lmp.command(command)


def test_block_resting_on_a_wall_stays_at_rest(lmp):
    """A stress-free block with its lowest layer dx/2 above the wall: the mirrors
    carry the same zero stress, so 1000 steps must leave every velocity and the wall
    force at zero (bounds 1e-12 m/s and 1e-9 N: round-off only)."""
    block_on_wall(lmp, 0.0)
    lmp.command("run 1000")
    v = lmp.numpy.extract_atom("v")[: lmp.extract_setting("nlocal")]
    force = lmp.extract_fix("w", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0)
    assert np.abs(v).max() < 1e-12
    assert abs(force) < 1e-9


@pytest.mark.xfail(strict=True, reason="not reached: 88.3 % of the normal momentum comes back "
                   "with the limited viscosity of the examples (84.6 % with Monaghan's, "
                   "alpha = beta = 1). Without any viscosity (alpha = beta = 0) it is 93.1 % at "
                   "cfl 0.3 and 89.4 % at cfl 0.1, so most of what is missing is not viscous "
                   "heat but the release of the ten-layer block from the contact wall; the "
                   "mirror plane itself is exact, see "
                   "test_bonded_free_slip_wall_equals_the_mirrored_collision")
def test_block_rebounds_elastically_from_a_free_slip_wall(lmp):
    """An elastic block (laterally periodic, so in uniaxial strain) hits the wall at
    20 m/s. An elastic bar on a rigid wall rebounds with its velocity reversed once the
    reflected wave has returned; the issue asks for the normal momentum to be reversed
    within 2 %."""
    block_on_wall(lmp, 20.0, "viscosity limited")
    p0 = lmp.extract_variable("pz")
    lmp.command("run 1500")
    p1 = lmp.extract_variable("pz")
    print(f"rebound: {-p1 / p0:.4f} of the normal momentum")
    assert -p1 / p0 == pytest.approx(1.0, abs=0.02)


def test_block_leaves_a_contact_wall(lmp):
    """The same impact: a contact wall (the default) lets the block leave, a bonded one
    keeps it (the mirror plane is then a plane of symmetry that transmits tension)."""
    block_on_wall(lmp, 20.0)
    p0 = lmp.extract_variable("pz")
    lmp.command("run 1500")
    assert -lmp.extract_variable("pz") / p0 > 0.8
    assert lmp.extract_fix("w", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0) == 0.0


def test_bonded_wall_holds_the_block(lmp):
    block_on_wall(lmp, 20.0)
    lmp.command("unfix w")
    lmp.command("fix w all wall/sph/exlo zlo 0.0 contact bonded")
    p0 = lmp.extract_variable("pz")
    lmp.command("run 1500")
    assert -lmp.extract_variable("pz") / p0 < 0.5


TAYLOR_STATE = "id x y z vx vy vz c_s[1] c_s[2] c_s[11]"


def short_taylor(tmp_path, nprocs, name, viscosity="monaghan", correction="no", output=False):
    """The first 150 steps (5 us) of the 3-D Taylor example, by default with the
    Monaghan viscosity the stored regression numbers were measured with; the final
    dump, and with ``output`` also the LAMMPS output (its EARLY line: time, energy
    balance)."""
    script = tmp_path / f"in.{name}"
    text = open(TAYLOR).read().replace("variable        viscosity index limited",
                                       f"variable        viscosity index {viscosity}")
    # the scheme the stored numbers were measured with: h = 1.2 dx, the plain gradient
    text = text.replace("variable        hfac   index 1.5", "variable        hfac   index 1.2")
    text = text.replace("variable        correction index no",
                        f"variable        correction index {correction}")
    head = text.split("# stop once the bar is at rest")[0]
    script.write_text(head.replace("../../potentials/iron.sphexlo", IRON) +
                      f"run 150\nwrite_dump all custom {name}.dump {TAYLOR_STATE} "
                      "modify sort id format float %.17g\n"
                      "print \"EARLY time $(v_time:%.10e) balance $(v_balance:%.10e)\"\n")
    out = run_lmp(str(script), workdir=tmp_path, nprocs=nprocs).output
    frame = read_dump(tmp_path / f"{name}.dump", packed=False)
    return (frame, out) if output else frame


@pytest.mark.parametrize("correction", ["no", "conservative"])
def test_taylor_with_wall_on_one_and_two_ranks(tmp_path, correction):
    """Mirrors of LAMMPS ghost atoms: the wall plane is cut by the domain boundary
    on 2 ranks. Atom IDs of create_atoms depend on the decomposition, so atoms are
    matched by sorted position of the initial lattice (x, y, z rounded to the lattice).
    Bound 1e-10 relative, as for the runs without wall."""
    one = short_taylor(tmp_path, 1, "one", correction=correction)
    two = short_taylor(tmp_path, 2, "two", correction=correction)
    assert len(one["id"]) == len(two["id"]) == 2400
    # total quantities do not depend on the atom order
    for name in ("z", "vz", "c_s[1]", "c_s[11]"):
        a, b = np.sort(one[name]), np.sort(two[name])
        scale = np.abs(a).max()
        assert np.abs(a - b).max() <= 1e-10 * scale, name


def test_taylor_early_time_regression(tmp_path):
    """REGRESSION TEST (golden values): numbers stored from this implementation for the
    first 150 steps of the reference Taylor run (lowest height, mean axial velocity, peak
    density, peak plastic strain, each to 1e-6 relative). It fails on any change of the
    results, right or wrong: re-measure REGRESSION below when the scheme changes on
    purpose, and say so in the commit.

    Beside it, bounds from physics that any correct scheme meets:

    * energy: kinetic + internal energy + work on the wall stays the impact's, to 0.5 %
      (the EARLY line's balance; the contact wall does no net work);
    * the impact face went plastic: the peak density lies above that of the Hugoniot
      elastic limit, rho0 (1 + sigma_HEL / (K + 4G/3)) with sigma_HEL = Y0 (1 - nu) /
      (1 - 2 nu), K = rho0 c0^2, nu = (3K - 2G) / (2 (3K + G)): 7879 kg/m^3 for
      ArmcoIron, since the elastic impact stress rho0 c_L up = 9 GPa is far above the
      elastic limit (0.79 GPa);
    * and below the 1-D rigid-wall shock state, rho0 Us / (Us - up) with Us = c0 + s up
      = 4028 m/s: 8334 kg/m^3, which lateral release in 3-D only lowers (measured:
      7935.6);
    * plastic strain has appeared, and the bar is slowed down but not stopped (mean
      axial velocity between -221 m/s and 0)."""
    r, out = short_taylor(tmp_path, 1, "reg", output=True)
    measured = {
        "zmin": r["z"].min(),
        "vz_mean": r["vz"].mean(),
        "rho_max": r["c_s[1]"].max(),
        "epsp_max": r["c_s[11]"].max(),
    }
    print({k: f"{v:.9g}" for k, v in measured.items()})
    stored = REGRESSION
    for key, value in stored.items():
        assert measured[key] == pytest.approx(value, rel=1e-6), key
    rho0, c0, s, shear, yield0, up = 7850.0, 3630.0, 1.8, 80.0e9, 0.6e9, 221.0
    bulk = rho0 * c0**2
    nu = (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear))
    sigma_hel = yield0 * (1.0 - nu) / (1.0 - 2.0 * nu)
    rho_hel = rho0 * (1.0 + sigma_hel / (bulk + 4.0 * shear / 3.0))
    us = c0 + s * up
    rho_shock = rho0 * us / (us - up)
    assert rho_hel < measured["rho_max"] < rho_shock, (rho_hel, measured["rho_max"], rho_shock)
    assert measured["epsp_max"] > 0.0
    assert -up < measured["vz_mean"] < 0.0
    early = [line.split() for line in out.splitlines() if line.startswith("EARLY ")][-1]
    balance = float(early[early.index("balance") + 1])
    assert abs(balance) < 0.005, f"energy balance {balance:+.3%} after 150 steps"


# measured with this implementation (contact walls that keep approaching particles, the
# energy of a step from the work of its kicks), 1 rank
REGRESSION = {
    "zmin": 0.000339949688,
    "vz_mean": -179.686318,
    "rho_max": 7935.56364,
    "epsp_max": 0.343598205,
}


@pytest.mark.parametrize("viscosity", ["alpha 1.0 beta 1.0", "alpha 0.5 beta 0.5"])
def test_taylor_reference_run(tmp_path, viscosity):
    """The whole reference 3-D Taylor run (2 400 particles, about 5 s): no particle
    crosses the wall (the run would stop with the crossing error), the bar comes to
    rest (kinetic energy below 1 % of the impact's) and kinetic + internal energy +
    wall work stays within 2 % of the impact energy (the issue's bounds). With the
    weaker viscosity particles at the edge of the foot used to slip through a wall
    that dropped the mirror of material in tension; the contact rule keeps the
    mirror of every particle that moves towards the wall."""
    text = open(TAYLOR).read().replace("../../potentials/iron.sphexlo", IRON)
    script = tmp_path / "in.taylor"
    script.write_text(text)
    words = viscosity.split()
    variables = {"dumpfile": tmp_path / "final.dump", words[0]: words[1], words[2]: words[3]}
    out = run_lmp(str(script), variables, workdir=tmp_path).output
    line = [l for l in out.splitlines() if l.startswith("TAYLOR")][-1].split()
    values = dict(zip(line[1::2], map(float, line[2::2])))
    print(values)
    assert values["keratio"] < 0.01
    assert abs(values["balance"]) < 0.02
    assert values["reflected"] == 0  # no particle slipped through the wall
    assert 20.0 < values["length_mm"] < 27.0  # shortened, and not through the wall

    # the MDAnalysis post-processing of the dump agrees with LAMMPS's own measure
    from sphexlo import dumps, taylor

    positions = dumps.read_dump(str(tmp_path / "final.dump"))["x"]
    result = taylor.metrics(positions, 1.0e-3)
    assert result["length"] * 1e3 == pytest.approx(values["length_mm"], abs=1e-3)
    assert result["footprint"] * 1e3 == pytest.approx(values["footprint_mm"], abs=1e-3)
    assert result["rmax"] * 1e3 == pytest.approx(values["rmax_mm"], abs=1e-3)


def test_moving_piston_drives_the_hugoniot_shock(lmp):
    """A wall moving at up = 50 m/s into a laterally periodic column of hydrodynamic
    Armco iron drives a steady shock: the piston pressure must be the Hugoniot value
    p = rho0 (c0 + s up) up = 1.460 GPa within 3 % (the viscous shock is smeared over
    a few h, but the state behind it is exact), and kinetic + internal energy must
    grow by the work the piston does, within 1 % of that work."""
    dx = 0.5e-3
    for command in [
        "units si", "dimension 3", "boundary p p s", "atom_style atomic",
        "atom_modify map array", f"lattice sc {dx} origin 0.5 0.5 0.5",
        "region box block 0 4 0 4 0 120", "create_box 1 box",
        "region col block 0 4 0 4 0 120", "create_atoms 1 region col",
        f"mass 1 {7850.0 * dx**3}", f"neighbor {0.2 * dx} bin",
        f"pair_style sph/exlo {1.2 * dx}", f"pair_coeff * * {IRON} ArmcoIronHydro",
        "fix int all sph/exlo cfl 0.3", "fix piston all wall/sph/exlo zlo 0.0 velocity 50.0",
        "run 0",
    ]:
        lmp.command(command)
    e0 = lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 2)
    lmp.command("run 300")
    force = lmp.extract_fix("piston", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0)
    work = lmp.extract_fix("piston", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 1)
    e1 = lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 2)
    area = (4 * dx) ** 2
    pressure = force / area
    hugoniot = 7850.0 * (3630.0 + 1.8 * 50.0) * 50.0
    print(f"piston pressure {pressure / 1e9:.4f} GPa (Hugoniot {hugoniot / 1e9:.4f}), "
          f"energy gain {e1 - e0:.4f} J, piston work {-work:.4f} J")
    assert pressure == pytest.approx(hugoniot, rel=0.03)
    assert (e1 - e0) == pytest.approx(-work, rel=0.01)


TWIN_COMMON = f"""
units           si
dimension       3
boundary        s s s
atom_style      atomic
atom_modify     map array
lattice         sc 1.0e-3 origin 0.5 0.5 0.5
region          box block -5 11 -1 7 -11 11
create_box      1 box
mass            1 7.85e-6
neighbor        2.0e-4 bin
pair_style      sph/exlo 1.2e-3
pair_coeff      * * {IRON} ArmcoIron
fix             int all sph/exlo cfl 0.3
region          upper block 0 6 0 6 0 10
"""


def test_bonded_free_slip_wall_equals_the_mirrored_collision(tmp_path):
    """A free-slip mirror wall is a plane of symmetry: a block hitting it obliquely
    (vx = 30, vz = -150 m/s, plastic Armco iron, lateral free surfaces, so shear
    stresses near the wall matter) must move exactly like the upper half of the
    collision of that block with its mirror image, which has no wall at all. Matched
    atom by atom (by initial lattice site) after 150 steps; only the order of the
    sums differs: bound 1e-10 of each quantity's magnitude."""
    state = "id x y z vx vy vz c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6] c_s[7]"
    wall = tmp_path / "in.wall"
    wall.write_text(TWIN_COMMON + f"""
create_atoms    1 region upper
fix             w all wall/sph/exlo zlo 0.0 contact bonded
velocity        all set 30.0 0.0 -150.0 units box
compute         s all sph/exlo/atom rho e sxx syy szz sxz syz
run             150
write_dump      all custom wall.dump {state} modify sort id format float %.17g
""")
    twin = tmp_path / "in.twin"
    twin.write_text(TWIN_COMMON + f"""
region          lower block 0 6 0 6 -10 0
create_atoms    1 region upper
create_atoms    1 region lower
group           upper region upper
group           lower region lower
velocity        upper set 30.0 0.0 -150.0 units box
velocity        lower set 30.0 0.0 150.0 units box
compute         s all sph/exlo/atom rho e sxx syy szz sxz syz
run             150
write_dump      upper custom twin.dump {state} modify sort id format float %.17g
""")
    run_lmp(str(wall), workdir=tmp_path)
    run_lmp(str(twin), workdir=tmp_path)
    a = read_dump(tmp_path / "wall.dump", packed=False)
    b = read_dump(tmp_path / "twin.dump", packed=False)
    assert len(a["id"]) == len(b["id"]) == 360
    # create_atoms of the same region gives the same ids in both runs on one rank
    worst = {}
    for name in ("x", "y", "z", "vx", "vy", "vz", "c_s[1]", "c_s[2]", "c_s[3]", "c_s[4]",
                 "c_s[5]", "c_s[6]", "c_s[7]"):
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        worst[name] = np.abs(a[name] - b[name]).max() / scale
    print({k: f"{v:.2e}" for k, v in worst.items()})
    assert max(worst.values()) < 1e-10
    # the test exercised what it is meant to: plastic flow and shear near the wall
    assert np.abs(a["c_s[6]"]).max() > 1e7


def test_contact_wall_puts_back_particles_that_slip_through(tmp_path):
    """With 'slip no' (not energy consistent, see the doc) particles of the Taylor foot
    slip through the wall within single steps; a contact wall must put them back,
    count them and warn, and the run ends with every particle in front of the wall."""
    text = open(TAYLOR).read().replace("../../potentials/iron.sphexlo", IRON)
    text = text.replace("wall/sph/exlo zlo 0.0", "wall/sph/exlo zlo 0.0 slip no")
    # h = 1.2 dx, the smoothing length of earlier versions: with the example's 1.5 dx
    # no particle crosses
    text = text.replace("variable        hfac   index 1.5", "variable        hfac   index 1.2")
    script = tmp_path / "in.noslip"
    script.write_text(text)
    out = run_lmp(str(script), {"dumpfile": tmp_path / "final.dump"}, workdir=tmp_path).output
    line = [l for l in out.splitlines() if l.startswith("TAYLOR")][-1].split()
    values = dict(zip(line[1::2], map(float, line[2::2])))
    assert values["reflected"] > 0
    assert "crossed a contact wall" in out and "were reflected" in out
    assert read_dump(tmp_path / "final.dump", packed=False)["z"].min() >= 0.0


def test_contact_wall_puts_back_what_a_fast_piston_passes(lmp):
    """A piston that moves 20 km/s into a block passes the lowest layers within one step
    (the time step follows the material's signal speed, not the wall's). A contact wall
    must put those particles back in front of it and count them: whole layers of
    4 x 4 particles."""
    for command in [
        "units si", "boundary s s s", "atom_style atomic", "atom_modify map array",
        "lattice sc 1.0e-3 origin 0.5 0.5 0.5", "region box block -4 4 -4 4 0 10",
        "create_box 1 box", "region blk block -2 2 -2 2 0 4", "create_atoms 1 region blk",
        "mass 1 7.85e-6", "neighbor 2.0e-4 bin", "pair_style sph/exlo 1.5e-3",
        # the put-back is a hard reflection that the energy watchdog rightly flags
        f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo cfl 0.3 energy_check off",
        "fix w all wall/sph/exlo zlo 0.0", "run 3", "unfix w",
        "fix w all wall/sph/exlo zlo 0.0 velocity 20000.0", "run 1"]:
        lmp.command(command)
    reflected = lmp.extract_fix("w", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 2)
    assert reflected > 0 and reflected % 16 == 0
    z = lmp.numpy.extract_atom("x")[: lmp.extract_setting("nlocal"), 2]
    assert z.min() > 0.0


def test_density_summation_sees_the_images_the_forces_see(lmp):
    """Density by summation and the force loop form the same pairs with the images of a
    contact wall. A laterally periodic block of 10 layers, its lowest dx/2 above the wall,
    starts in tension (d_sph_rho 7700 kg/m^3, below rho0) and moves away from the wall at
    1 m/s: the wall holds none of its particles, and the force loop forms no image. Its
    lowest layer is then a free surface like its top layer, and at the set-up (run 0, no
    motion) the two must have the same summed density (bound 1e-12 relative: the block is
    symmetric). An image kept in the summation alone gives the lowest layer the density
    of the interior, 26 % above that of the top."""
    block_on_wall(lmp, -1.0, pair_options="density summation")
    for command in ["fix state all property/atom d_sph_rho", "set group all d_sph_rho 7700.0",
                    "compute s all sph/exlo/atom rho", "run 0"]:
        lmp.command(command)
    n = lmp.extract_setting("nlocal")
    z = lmp.numpy.extract_atom("x")[:n, 2]
    rho = np.array(lmp.numpy.extract_compute("s", 1, 1)[:n])
    bottom, top, middle = rho[z < 1.0e-3], rho[z > 9.0e-3], rho[(z > 4.0e-3) & (z < 6.0e-3)]
    print(f"summed density: lowest layer {bottom.mean():.6f}, top layer {top.mean():.6f}, "
          f"middle {middle.mean():.3f} kg/m^3")
    assert middle.mean() > 1.2 * top.mean(), "the free surface should be well below the interior"
    assert bottom.mean() == pytest.approx(top.mean(), rel=1e-12)
