"""Coulomb friction at walls (fix wall/sph/exlo keyword friction) and between bodies
(pair_style sph/exlo contact ... friction).

The scenes: an elastic block (ArmcoIronElastic, 4 x 4 particles across, periodic
across, 1 mm spacing) pressed onto a wall, or onto a second block, by a body force g
(fix gravity), first brought to rest under the load with fix viscous, then set sliding
along x at v0. Closed form (rigid block, Coulomb's law, normal force F_n = M g): it
decelerates at mu F_n / M = mu g and stops after v0^2 / (2 mu g); two equal blocks
pressed together by opposite body forces g and sliding at +-v0/2 decelerate relative
to each other at 2 mu g and stop after a relative slide of v0^2 / (4 mu g). Tolerance
2 % for both (measured: 0.01 % and 0.6 %). The block is elastic, so after the stop it
keeps a shear vibration of amplitude ~ mu g L^2 / c_s^2 (L its height, c_s the shear
wave speed): below 0.1 % of the sliding distance here.

Energy: the friction work is heat (internal energy of the particles), so kinetic +
internal energy (f_int[3]) + the potential energy of the body forces is conserved
(bound 1e-3 of the sliding kinetic energy) and the heat reported (f_w[n+3] at walls,
f_int[6] between bodies) is the kinetic energy lost.
"""

import numpy as np
import pytest
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, LMP_TYPE_VECTOR

from conftest import IRON, REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

DX = 1.0e-3
M1 = 7850.0 * DX**3    # mass of one particle
G = 1.0e5              # body force per unit mass pressing the block (m/s^2)


def vector(lmp, fix, k):
    return lmp.extract_fix(fix, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, k)


def scalar(lmp, fix):
    return lmp.extract_fix(fix, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)


def geometry(dim, layers_from, layers_to):
    """Commands of the lattice and box, 4 spacings across (periodic), the material from
    layer `layers_from` to `layers_to` along the normal (z in 3d, y in 2d plane strain)
    as region blk; the particle mass, and the normal and its face."""
    if dim == 3:
        return ([f"lattice sc {DX} origin 0.5 0.5 0.5", "region box block 0 4 0 4 0 30",
                 f"region blk block 0 4 0 4 {layers_from} {layers_to}"], M1, "0 0 1", "zlo")
    return ([f"lattice sq {DX} origin 0.5 0.5 0.0", "region box block 0 4 0 30 -0.5 0.5",
             f"region blk block 0 4 {layers_from} {layers_to} -0.5 0.5"], 7850.0 * DX**2, "0 1 0",
            "ylo")


def block_on_wall(lmp, mu, layers=10, push=None, wall_options="", dim=3):
    """A block of `layers` layers, its lowest dx/2 above a wall with friction mu (z = 0,
    or y = 0 in 2d), pressed onto it by g and brought to rest under the load (fix viscous
    with a damping rate of 6e5/s); `push`: a tangential force per particle along x (fix
    addforce, defined before the wall). Returns the particle mass."""
    lattice, m, normal, face = geometry(dim, 0, layers)
    down = " ".join(str(-int(c)) for c in normal.split())
    for command in [
        "units si", f"dimension {dim}", "boundary p p s" if dim == 3 else "boundary p s p",
        "atom_style atomic", "atom_modify map array"] + lattice[:2] + [
        "create_box 1 box", lattice[2], "create_atoms 1 region blk",
        f"mass 1 {m}", f"neighbor {0.2 * DX} bin",
        f"pair_style sph/exlo {1.2 * DX}", f"pair_coeff * * {IRON} ArmcoIronElastic",
        "fix int all sph/exlo cfl 0.3", f"fix g all gravity {G} vector {down}",
        f"fix damp all viscous {6.4e5 * m}",
        f"fix w all wall/sph/exlo {face} 0.0 friction {mu} {wall_options}",
        "variable xc equal xcm(all,x)", "variable vx equal vcm(all,x)",
    ]:
        lmp.command(command)
    lmp.command("run 1500")
    lmp.command("unfix damp")
    if push is not None:
        # before the wall in the fix list, so that the sticking force balances it
        lmp.command("unfix w")
        lmp.command(f"fix push all addforce {push} 0 0")
        lmp.command(f"fix w all wall/sph/exlo {face} 0.0 friction {mu} {wall_options}")
    return m


def slide(lmp, xvar, vvar, duration, every=20):
    """Run for `duration` seconds of simulated time: times, positions and velocities
    of the variables every `every` steps, from the start."""
    t0, x0 = lmp.get_thermo("time"), lmp.extract_variable(xvar)
    ts, xs, vs = [], [], []
    while lmp.get_thermo("time") - t0 < duration:
        lmp.command(f"run {every}")
        ts.append(lmp.get_thermo("time") - t0)
        xs.append(lmp.extract_variable(xvar) - x0)
        vs.append(lmp.extract_variable(vvar))
    return np.array(ts), np.array(xs), np.array(vs)


def deceleration(ts, vs, v0):
    """Slope of the velocity while it falls from 0.8 v0 to 0.2 v0."""
    window = (vs < 0.8 * v0) & (vs > 0.2 * v0)
    return -np.polyfit(ts[window], vs[window], 1)[0]


@pytest.mark.parametrize("mu,dim", [(0.1, 3), (0.3, 3), (0.3, 2)])
def test_block_sliding_on_a_wall_stops_like_coulomb(lmp, mu, dim):
    """Deceleration mu g and stopping distance v0^2/(2 mu g) within 2 %, energy balance
    within 1e-3 of the kinetic energy of the slide, heat = kinetic energy lost; in 3d
    and in 2d plane strain."""
    v0 = 15.0 * mu    # the same stopping time 150 us for both
    mass = block_on_wall(lmp, mu, dim=dim) * lmp.get_natoms()
    lmp.command(f"velocity all set {v0} NULL NULL units box")
    energy0 = vector(lmp, "int", 2) + scalar(lmp, "g")
    ke0 = 0.5 * mass * v0**2
    ts, xs, vs = slide(lmp, "xc", "vx", 1.3 * v0 / (mu * G))
    decel = deceleration(ts, vs, v0) / (mu * G)
    stop = xs[-1] / (v0**2 / (2.0 * mu * G))
    balance = (vector(lmp, "int", 2) + scalar(lmp, "g") - energy0) / ke0
    heat = vector(lmp, "w", 3) / ke0
    ke_left = vector(lmp, "int", 0) / ke0
    print(f"mu {mu}: deceleration {decel:.5f} mu g, stop {stop:.5f} of v0^2/(2 mu g), "
          f"balance {balance:.2e}, heat {heat:.5f}, kinetic energy left {ke_left:.2e}")
    assert decel == pytest.approx(1.0, abs=0.02)
    assert stop == pytest.approx(1.0, abs=0.02)
    assert abs(balance) < 1e-3
    assert heat == pytest.approx(1.0 - ke_left, abs=2e-3)


def test_block_sticks_below_the_friction_cone(lmp):
    """A tangential push of half the cone, 0.5 mu g per unit mass: the lowest layer
    does not move at all (the sticking force stops it within each step), and the
    block's centre of mass moves only by the elastic shear of the block, rho a L^2/(3G)
    statically, at most twice that with the dynamic overshoot. Without friction the
    same push moves it by a t^2/2 (1 %)."""
    mu, push = 0.3, 0.5
    a_push = push * mu * G
    block_on_wall(lmp, mu, push=push * mu * G * M1)
    x = lmp.numpy.extract_atom("x")
    lowest = x[: lmp.extract_setting("nlocal"), 2] < 1.0e-3
    x0 = x[: lmp.extract_setting("nlocal"), 0].copy()
    ts, xs, vs = slide(lmp, "xc", "vx", 1.0e-4, every=100)
    x = lmp.numpy.extract_atom("x")[: lmp.extract_setting("nlocal"), 0]
    free = 0.5 * a_push * ts[-1]**2
    shear = 7850.0 * a_push * (10 * DX)**2 / (3.0 * 80.0e9)
    print(f"lowest layer moved {np.abs(x - x0)[lowest].max():.2e} m, centre of mass "
          f"{xs[-1]:.3e} m (largest {np.abs(xs).max():.3e}), elastic shear {shear:.3e} m, "
          f"free {free:.3e} m")
    assert np.abs(x - x0)[lowest].max() < 1e-12
    assert np.abs(xs).max() < 2.0 * shear


def test_block_slides_freely_without_friction(lmp):
    mu, push = 0.3, 0.5
    a_push = push * mu * G
    block_on_wall(lmp, 0.0, push=push * mu * G * M1)
    ts, xs, vs = slide(lmp, "xc", "vx", 1.0e-4, every=100)
    assert xs[-1] / (0.5 * a_push * ts[-1]**2) == pytest.approx(1.0, abs=0.01)


def test_block_slides_above_the_friction_cone(lmp):
    """A push of 1.5 times the cone: the block slides and accelerates at
    (1.5 - 1) mu g (2 %), measured once the bottom has started to slide (after 50 us)."""
    mu, push = 0.3, 1.5
    block_on_wall(lmp, mu, push=push * mu * G * M1)
    ts, xs, vs = slide(lmp, "xc", "vx", 1.5e-4, every=20)
    late = ts > 5.0e-5
    acc = np.polyfit(ts[late], vs[late], 1)[0] / ((push - 1.0) * mu * G)
    print(f"acceleration {acc:.4f} of (push - mu) g")
    assert acc == pytest.approx(1.0, abs=0.02)


def two_blocks(lmp, mu, layers=5, push=0.0, dim=3):
    """Blocks A (type 1, below) and B (type 2, above), each `layers` thick, touching,
    pressed together by opposite body forces G/10 and brought to rest; `push`: opposite
    tangential forces per unit mass along x on B (+) and A (-). Returns g and the
    particle mass."""
    g = 0.1 * G
    lattice_a, m, normal, _ = geometry(dim, 0, layers)
    lattice_b = geometry(dim, layers, 2 * layers)[0]
    down = " ".join(str(-int(c)) for c in normal.split())
    for command in [
        "units si", f"dimension {dim}", "boundary p p s" if dim == 3 else "boundary p s p",
        "atom_style atomic", "atom_modify map array"] + lattice_a[:2] + [
        "create_box 2 box", lattice_a[2].replace("blk", "a"), "create_atoms 1 region a",
        lattice_b[2].replace("blk", "b"), "create_atoms 2 region b",
        f"mass * {m}", "group a type 1", "group b type 2", f"neighbor {0.2 * DX} bin",
        f"pair_style sph/exlo {1.2 * DX} contact type friction {mu}",
        f"pair_coeff * * {IRON} ArmcoIronElastic ArmcoIronElastic",
        "fix int all sph/exlo cfl 0.3",
        f"fix ga a gravity {g} vector {normal}", f"fix gb b gravity {g} vector {down}",
        f"fix damp all viscous {6.4e5 * m}",
        "variable dx equal xcm(b,x)-xcm(a,x)", "variable dv equal vcm(b,x)-vcm(a,x)",
    ]:
        lmp.command(command)
    lmp.command("run 3000")
    lmp.command("unfix damp")
    if push:
        lmp.command(f"fix pb b addforce {push * m} 0 0")
        lmp.command(f"fix pa a addforce {-push * m} 0 0")
    return g, m


@pytest.mark.parametrize("dim", [3, 2])
def test_block_sliding_on_a_block_stops_like_coulomb(lmp, dim):
    """Relative deceleration 2 mu g and relative slide v0^2/(4 mu g) within 2 %, energy
    balance within 1e-3 of the kinetic energy of the slide, heat (f_int[6]) = kinetic
    energy lost. The slide is 0.2 % of a spacing: the particles of B stay on top of
    those of A (over a spacing, the particle surfaces are bumps whose slopes tilt the
    contact normal)."""
    mu, v0 = 0.3, 0.2
    g, m = two_blocks(lmp, mu, dim=dim)
    mass = lmp.get_natoms() * m
    lmp.command(f"velocity b set {0.5 * v0} NULL NULL units box")
    lmp.command(f"velocity a set {-0.5 * v0} NULL NULL units box")
    energy = lambda: vector(lmp, "int", 2) + scalar(lmp, "ga") + scalar(lmp, "gb")
    energy0 = energy()
    ke0 = 0.5 * mass * (0.5 * v0)**2
    ts, xs, vs = slide(lmp, "dx", "dv", 1.5 * v0 / (2.0 * mu * g), every=10)
    decel = deceleration(ts, vs, v0) / (2.0 * mu * g)
    stop = xs[-1] / (v0**2 / (4.0 * mu * g))
    balance = (energy() - energy0) / ke0
    heat = vector(lmp, "int", 5) / ke0
    ke_left = vector(lmp, "int", 0) / ke0
    print(f"deceleration {decel:.5f} of 2 mu g, slide {stop:.5f} of v0^2/(4 mu g), "
          f"balance {balance:.2e}, heat {heat:.5f}, kinetic energy left {ke_left:.2e}")
    assert decel == pytest.approx(1.0, abs=0.02)
    assert stop == pytest.approx(1.0, abs=0.02)
    assert abs(balance) < 1e-3
    assert heat == pytest.approx(1.0 - ke_left, abs=1e-2)


def test_contact_below_the_friction_cone_creeps_at_the_kinematic_rate(lmp):
    """Opposite pushes of half the cone on the two blocks. The contact stops the relative
    tangential velocity of a pair within a step from the velocities alone, so under a
    sustained load P per pair below the cone the pair does not stick exactly: it slips
    at the speed u = P dt / m* (m* = m/2 the reduced mass) at which the stopping force
    m* u / dt equals the load. Bound: relative slide within twice u t plus the elastic
    shear, and below 1 % of the free slide a t^2 (measured 0.3 %)."""
    mu, push = 0.3, 0.5
    g, _ = two_blocks(lmp, mu, push=push * mu * 0.1 * G)
    dt = lmp.get_thermo("dt")
    ts, xs, vs = slide(lmp, "dx", "dv", 8.0e-5, every=100)
    a_rel = 2.0 * push * mu * g
    load = push * mu * g * 5 * M1    # a column of 5 particles per contact pair
    creep = load * dt / (0.5 * M1) * ts[-1]
    shear = 2.0 * 7850.0 * push * mu * g * (5 * DX)**2 / (3.0 * 80.0e9)
    free = 0.5 * a_rel * ts[-1]**2
    print(f"relative slide {xs[-1]:.3e} m, kinematic creep {creep:.3e} m, elastic shear "
          f"{shear:.3e} m, free {free:.3e} m")
    assert abs(xs[-1]) < 2.0 * (creep + shear)
    assert abs(xs[-1]) < 0.01 * free


RANKS_SCENE = """units si
dimension 3
boundary p p s
atom_style atomic
atom_modify map array
newton ${{newton}}
processors ${{px}} 1 1
lattice sc {dx} origin 0.5 0.5 0.5
region box block 0 4 0 4 0 30
create_box 2 box
region a block 0 4 0 4 0 5
create_atoms 1 region a
region b block 0 4 0 4 5 10
create_atoms 2 region b
mass * {m}
group b type 2
neighbor {skin} bin
fix site all store/state 0 x y z
"""
RANKS_STYLES = """pair_style sph/exlo {h} contact type friction 0.3
pair_coeff * * {iron} ArmcoIronElastic ArmcoIronElastic
fix int all sph/exlo cfl 0.3
fix g all gravity {g} vector 0 0 -1
fix w all wall/sph/exlo zlo 0.0 friction 0.1
"""
RANKS_DUMP = """run 0
print "HEAT $(f_w[4]:%.17g) $(f_int[6]:%.17g)"
write_dump all custom ${{out}} id f_site[1] f_site[2] f_site[3] x y z vx vy vz f_int[2] modify sort id format float %.17g
"""


def test_ranks_newton_and_restart(tmp_path):
    """Block B slides at 3 m/s on block A, which rests on a wall with friction and is
    dragged along (the wall's cone, 0.1 of the weight of both, is below the contact's,
    0.3 of the weight of B): wall
    friction (normal forces of mirrors of ghost atoms, summed on their owners) and
    contact friction (accelerations of ghost atoms) on 1 and 2 ranks (split across the
    sliding direction), with newton off, and a run split by write_restart/read_restart
    (the wall keeps its friction heat, fix sph/exlo its contact heat): positions,
    velocities, energies and both heats agree to 1e-10 relative."""
    values = dict(dx=DX, m=M1, skin=0.2 * DX, h=1.2 * DX, iron=IRON, g=0.1 * G)
    head = RANKS_SCENE.format(**values) + RANKS_STYLES.format(**values)
    start = "fix damp all viscous 5.0\nrun 1500\nunfix damp\nvelocity b set 3.0 NULL NULL units box\n"
    (tmp_path / "in.full").write_text(head + start + "run 400\n" + RANKS_DUMP.format())
    (tmp_path / "in.first").write_text(head + start + "run 200\nwrite_restart half.restart\n")
    (tmp_path / "in.second").write_text(
        "newton ${newton}\nread_restart half.restart\n" + f"neighbor {0.2 * DX} bin\n"
        + "fix site all store/state 0 x y z\n" + RANKS_STYLES.format(**values)
        + "run 200\n" + RANKS_DUMP.format())

    def run(script, name, px=1, newton="on"):
        out = run_lmp(str(tmp_path / script), {"out": tmp_path / f"{name}.dump",
                                                  "px": px, "newton": newton}, workdir=tmp_path, nprocs=px).output
        heats = [l for l in out.splitlines() if l.startswith("HEAT")]
        snapshot = read_dump(tmp_path / f"{name}.dump", packed=False)
        order = np.lexsort((snapshot["f_site[3]"], snapshot["f_site[2]"], snapshot["f_site[1]"]))
        result = {key: column[order] for key, column in snapshot.items()}
        result["heat"] = np.array([float(v) for v in heats[-1].split()[1:]])
        return result

    ref = run("in.full", "one")
    print("heat at the wall and between the blocks (J):", ref["heat"])
    assert ref["heat"][0] > 0.0 and ref["heat"][1] > 0.0, "both frictions must have acted"
    others = {"two": run("in.full", "two", px=2), "off": run("in.full", "off", newton="off")}
    run_lmp(str(tmp_path / "in.first"), {"px": 1, "newton": "on"}, workdir=tmp_path)
    others["split"] = run("in.second", "split")
    for name, other in others.items():
        for column, scale_column in (("x", "x"), ("z", "z"), ("vx", "vx"), ("vz", "vx"),
                                     ("f_int[2]", "f_int[2]"), ("heat", "heat")):
            scale = np.abs(ref[scale_column]) if column == "heat" else np.abs(ref[scale_column]).max()
            diff = (np.abs(ref[column] - other[column]) / scale).max()
            print(f"{name} {column}: {diff:.2e}")
            assert diff < 1e-10, f"{name}: {column} differs by {diff:.2e}"


def test_zero_friction_is_frictionless(lmp, tmp_path):
    """friction 0 at the wall and between bodies changes nothing, to the last bit."""
    def final(wall, contact):
        script = tmp_path / "in.zero"
        script.write_text(RANKS_SCENE.format(dx=DX, m=M1, skin=0.2 * DX)
                          + f"pair_style sph/exlo {1.2 * DX} contact type {contact}\n"
                          + f"pair_coeff * * {IRON} ArmcoIronElastic ArmcoIronElastic\n"
                          + "fix int all sph/exlo cfl 0.3\n"
                          + f"fix g all gravity {0.1 * G} vector 0 0 -1\n"
                          + f"fix w all wall/sph/exlo zlo 0.0 {wall}\n"
                          + "velocity b set 3.0 NULL NULL units box\nrun 300\n"
                          + "write_dump all custom ${out} id x y z vx vy vz f_int[2] modify "
                          "sort id format float %.17g\n")
        out = tmp_path / "zero.dump"
        run_lmp(str(script), {"out": out, "px": 1, "newton": "on"}, workdir=tmp_path)
        return np.loadtxt(out, skiprows=9)

    plain = final("", "")
    assert np.array_equal(plain, final("friction 0.0", "friction 0"))
    assert np.abs(plain[:, 4]).max() > 1.0, "block B must slide"


BAD = [
    ("wall negative", "fix w all wall/sph/exlo zlo 0.0 friction -0.1",
     "fix wall/sph/exlo: friction must be >= 0, got -0.1"),
    ("wall text", "fix w all wall/sph/exlo zlo 0.0 friction rough",
     "fix wall/sph/exlo: friction expects a number, got 'rough'"),
    ("wall missing", "fix w all wall/sph/exlo zlo 0.0 friction", "fix wall/sph/exlo friction"),
    ("wall slip no", "fix w all wall/sph/exlo zlo 0.0 slip no friction 0.2",
     "fix wall/sph/exlo: friction 0.2 and slip no exclude each other"),
    ("wall slip no after", "fix w all wall/sph/exlo zlo 0.0 friction 0.5 slip no",
     "fix wall/sph/exlo: friction 0.5 and slip no exclude each other"),
    ("contact negative", "pair_style sph/exlo 1.2e-3 contact type friction -1",
     "pair_style sph/exlo contact: friction must be >= 0, got -1"),
    ("contact text", "pair_style sph/exlo 1.2e-3 contact type stiffness 2 friction high",
     "pair_style sph/exlo contact: friction expects a number, got 'high'"),
    ("contact missing", "pair_style sph/exlo 1.2e-3 contact type friction",
     "pair_style sph/exlo contact friction"),
]


@pytest.mark.parametrize("name,command,message", BAD, ids=[b[0] for b in BAD])
def test_bad_friction_input(lmp, name, command, message):
    setup = ["units si", "dimension 3", "boundary p p s", "atom_style atomic",
             f"lattice sc {DX}", "region box block 0 4 0 4 0 4", "create_box 1 box",
             "create_atoms 1 box", f"mass 1 {M1}"]
    if command.startswith("fix"):
        setup += [f"pair_style sph/exlo {1.2 * DX}", f"pair_coeff * * {IRON} ArmcoIronElastic",
                  "fix int all sph/exlo"]
    with pytest.raises(Exception) as info:
        for c in setup + [command]:
            lmp.command(c)
    assert message in str(info.value)


def test_zero_friction_with_slip_no_is_accepted(lmp):
    """friction 0 adds no force, so an input with a variable mu also runs with slip no:
    a block sliding (20 m/s) onto a no-slip wall (50 m/s) for 40 steps ends bit for bit
    where the same block ends without the friction keyword."""
    import sphexlo

    def slide(instance, wall):
        for c in ["units si", "dimension 3", "boundary p p s", "atom_style atomic",
                  "atom_modify map array sort 0 0.0",
                  f"lattice sc {DX}", "region box block 0 4 0 4 0 4", "create_box 1 box",
                  "create_atoms 1 box", f"mass 1 {M1}", f"pair_style sph/exlo {1.2 * DX}",
                  f"pair_coeff * * {IRON} ArmcoIronElastic", "fix int all sph/exlo",
                  "velocity all set 20.0 0.0 -50.0", wall, "run 40"]:
            instance.command(c)
        n = instance.extract_setting("nlocal")
        order = np.argsort(instance.numpy.extract_atom("id")[:n])
        return (instance.numpy.extract_atom("x")[:n][order].copy(),
                instance.numpy.extract_atom("v")[:n][order].copy())

    x0, v0 = slide(lmp, "fix w all wall/sph/exlo zlo -0.5e-3 slip no friction 0.0")
    other = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        x1, v1 = slide(other, "fix w all wall/sph/exlo zlo -0.5e-3 slip no")
    finally:
        other.close()
    np.testing.assert_array_equal(x0, x1)
    np.testing.assert_array_equal(v0, v1)
    # the wall acted: the block is slowed down normal to it and sheared along it
    assert v0[:, 2].max() > -50.0 and v0[:, 0].min() < 20.0


def test_friction_after_a_force_fix_warns(tmp_path):
    """A fix that adds forces after the wall friction is not balanced by the sticking
    force: say so."""
    script = tmp_path / "in.order"
    script.write_text(f"""units si
boundary p p s
lattice sc {DX} origin 0.5 0.5 0.5
region box block 0 4 0 4 0 10
create_box 1 box
create_atoms 1 box
mass 1 {M1}
pair_style sph/exlo {1.2 * DX}
pair_coeff * * {IRON} ArmcoIronElastic
fix int all sph/exlo cfl 0.3
fix w all wall/sph/exlo zlo 0.0 friction 0.3
fix g all gravity 10.0 vector 0 0 -1
run 0
""")
    out = run_lmp(str(script), workdir=tmp_path).output
    assert "fix wall/sph/exlo w: fix g (gravity) adds its forces after the wall friction" in out


TAYLOR_RZ = f"{REPO}/examples/taylor-rz/in.taylor-rz"


def test_taylor_rz_with_anvil_friction(tmp_path):
    """The axisymmetric Taylor example at refine 1 with mu = 0 and 0.2: friction holds
    the foot back (smaller footprint, longer bar), the friction heat is a few per cent of
    the impact energy, and the energy balance closes as without friction (the heat is
    internal energy)."""
    script = tmp_path / "in.taylor-rz"
    script.write_text(open(TAYLOR_RZ).read().replace("../../potentials/iron.sphexlo", IRON))
    results = {}
    for mu in (0.0, 0.2):
        out = run_lmp(str(script), {"mu": mu, "dumpfile": tmp_path / "dump.rz"}, workdir=tmp_path).output
        line = [l for l in out.splitlines() if l.startswith("TAYLOR")][-1].split()
        results[mu] = dict(zip(line[1::2], map(float, line[2::2])))
    print(results)
    free, rough = results[0.0], results[0.2]
    assert free["friction_heat"] == 0.0
    assert 0.005 < rough["friction_heat"] < 0.2
    assert rough["footprint_mm"] < free["footprint_mm"]
    assert rough["length_mm"] > free["length_mm"]
    assert abs(rough["balance"]) < 0.01
