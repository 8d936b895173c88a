"""Contact between bodies (pair_style sph/exlo keyword contact).

The scene: two elastic blocks in 2-d plane strain (and once in 3-d), periodic across
(so in uniaxial strain, where one-dimensional elastic wave theory is exact), block A
moving at v onto block B at rest; their facing rows start one spacing apart, i.e.
touching.

Elastic result (impedances Z = rho c_L, equal wave transit times L/c_L): the contact
stress Z_A Z_B/(Z_A + Z_B) v is released by the waves reflected at the free ends,
which come back to the contact face together after 2 L/c_L; then both blocks are
stress free and part with v_A = (Z_A - Z_B)/(Z_A + Z_B) v, v_B = 2 Z_A/(Z_A + Z_B) v
(for equal blocks: A stops, B leaves with v; coefficient of restitution 1).

Tolerance of the rebound: 0.03 v. Energy is conserved to 1e-5 and the contact
potential is zero after separation, so what the blocks do not get back is heat of
the artificial viscosity at the wave fronts inside the blocks (their internal
energy), not a loss of the contact: the measured restitution of two iron blocks is
0.969, 0.975, 0.980, 0.983 for 10, 20, 40, 80 spacings at 40 m/s, and 0.995 with
alpha = beta = 0.1 (doc/src/contact.rst). At 40 spacings it is 0.983 at 10 m/s:
3 % bounds that loss with margin.

Interpenetration: the Hertz law carries the contact stress sigma on a particle face
dp^2 with the overlap delta/dp = (15/8 sigma/K)^(2/3) (K the bulk modulus); the
measured largest overlap must be that within 10 % and below 5 % of the spacing
(measured: 0.4 % off in 2-d, 3 % in 3-d).
"""

import numpy as np
import pytest
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR

from conftest import IRON, REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

ALUMINIUM = f"{REPO}/potentials/aluminium.sphexlo"
DX = 1.0e-3


def c_longitudinal(rho0, c0, shear):
    return np.sqrt(c0**2 + 4.0 * shear / (3.0 * rho0))


IRON_CL = c_longitudinal(7850.0, 3630.0, 80.0e9)   # ArmcoIronElastic
AL_CL = c_longitudinal(2703.0, 5240.0, 26.9e9)      # Al6061T6


def scene(na, nb, speed, pair_options="contact type", materials="ArmcoIronElastic ArmcoIronElastic",
          rho=(7850.0, 7850.0), material_file=IRON, atom_style="atomic", ny=4, newton="on", dim=2,
          fix_options=""):
    """Commands of the two-block scene; type 1 is block A (moving), type 2 block B. In 3d
    the cross-section is ny x ny, periodic in y and z. fix_options: further keywords of
    fix sph/exlo (bench/validation_ladder.py passes its schemes)."""
    z = "-0.5 0.5" if dim == 2 else f"0 {ny}"
    return [
        "units si", f"dimension {dim}", "boundary s p p", f"atom_style {atom_style}",
        "atom_modify map array", f"newton {newton}",
        f"lattice {'sq' if dim == 2 else 'sc'} {DX} origin 0.5 0.5 {0.0 if dim == 2 else 0.5}",
        f"region box block 0 {na + nb} 0 {ny} {z}",
        "create_box 2 box",
        f"region a block 0 {na} 0 {ny} {z}", f"region b block {na} {na + nb} 0 {ny} {z}",
        "create_atoms 1 region a", "create_atoms 2 region b",
        "group a type 1", "group b type 2",
        f"mass 1 {rho[0] * DX**dim}", f"mass 2 {rho[1] * DX**dim}",
        f"neighbor {0.2 * DX} bin",
        f"pair_style sph/exlo {1.2 * DX} {pair_options}",
        f"pair_coeff * * {material_file} {materials}",
        f"fix int all sph/exlo cfl 0.3 {fix_options}",
        f"velocity a set {speed} 0 0 units box",
        "compute s all sph/exlo/atom rho p e sxx syy szz sxy sxz syz seqv epsp",
        "variable pa equal mass(a)*vcm(a,x)", "variable pb equal mass(b)*vcm(b,x)",
        "variable va equal vcm(a,x)", "variable vb equal vcm(b,x)",
        "compute epsp all reduce max c_s[11]",
    ]


def energies(lmp):
    return [lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, k) for k in (0, 1, 2, 4)]


def gap(lmp):
    """Distance between the facing rows of the two blocks, in spacings."""
    n = lmp.extract_setting("nlocal")
    x = lmp.numpy.extract_atom("x")[:n, 0]
    t = lmp.numpy.extract_atom("type")[:n]
    return (x[t == 2].min() - x[t == 1].max()) / DX


def collide(lmp, commands, steps, chunk=10):
    """Run the collision; smallest gap and the state before and after."""
    for command in commands:
        lmp.command(command)
    lmp.command("run 0")
    before = dict(p=lmp.extract_variable("pa") + lmp.extract_variable("pb"), e=energies(lmp))
    smallest = gap(lmp)
    for _ in range(steps // chunk):
        lmp.command(f"run {chunk} pre no post no")
        smallest = min(smallest, gap(lmp))
    after = dict(p=lmp.extract_variable("pa") + lmp.extract_variable("pb"), e=energies(lmp),
                 va=lmp.extract_variable("va"), vb=lmp.extract_variable("vb"), gap=gap(lmp),
                 epsp=lmp.extract_compute("epsp", LMP_STYLE_GLOBAL, 0))
    return before, after, smallest


def predicted_overlap(sigma, bulk):
    return (15.0 / 8.0 * sigma / bulk) ** (2.0 / 3.0)


@pytest.mark.parametrize("dim,length", [(2, 40), (3, 20)])
def test_equal_blocks_exchange_their_velocities(lmp, dim, length):
    """2d plane strain (4 rows) and 3d (3 x 3 cross-section): the 3d contact law is the
    force of the spheres, the 2d one that force per unit thickness."""
    speed = 10.0
    before, after, smallest = collide(lmp, scene(length, length, speed, ny=4 if dim == 2 else 3,
                                                 dim=dim), 40 * length)
    ke0, _, total0, _ = before["e"]
    ke1, ie1, total1, contact1 = after["e"]
    restitution = (after["vb"] - after["va"]) / speed
    overlap = 1.0 - smallest
    sigma = 7850.0 * IRON_CL * speed / 2.0
    expected_overlap = predicted_overlap(sigma, 7850.0 * 3630.0**2)
    print(f"v_A {after['va']:.4f} v_B {after['vb']:.4f} m/s, restitution {restitution:.4f}, "
          f"momentum change {abs(after['p'] - before['p']) / before['p']:.2e}, "
          f"overlap {overlap:.4f} dp (predicted {expected_overlap:.4f}), "
          f"energy change {(total1 - total0) / total0:.2e}")
    # momentum: the contact forces are pairwise equal and opposite
    assert abs(after["p"] - before["p"]) < 1e-12 * before["p"]
    assert after["gap"] > 1.1, "the blocks must have separated"
    assert after["va"] == pytest.approx(0.0, abs=0.03 * speed)
    assert after["vb"] == pytest.approx(speed, abs=0.03 * speed)
    # separated: no contact energy left; the kinetic energy missing is internal energy
    assert contact1 == 0.0
    assert total1 == pytest.approx(total0, rel=1e-5)
    assert ke0 - ke1 == pytest.approx(ie1, rel=1e-3)
    assert overlap == pytest.approx(expected_overlap, rel=0.10)
    assert overlap < 0.05
    assert after["epsp"] == 0.0


def test_iron_onto_aluminium_rebounds_with_the_impedance_ratio(lmp, tmp_path):
    """Different materials in contact: iron (30 spacings) onto Al 6061-T6 (37 spacings,
    so that L/c_L agree to 0.02 %), 10 m/s, both elastic at this speed."""
    materials = tmp_path / "fe_al.sphexlo"
    materials.write_text(open(IRON).read() + open(ALUMINIUM).read())
    speed = 10.0
    commands = scene(30, 37, speed, materials="ArmcoIronElastic Al6061T6", rho=(7850.0, 2703.0),
                     material_file=materials)
    before, after, smallest = collide(lmp, commands, 1200)
    za, zb = 7850.0 * IRON_CL, 2703.0 * AL_CL
    va, vb = (za - zb) / (za + zb) * speed, 2.0 * za / (za + zb) * speed
    overlap = 1.0 - smallest
    k_eff = 2.0 * (7850.0 * 3630.0**2) * (2703.0 * 5240.0**2) / (7850.0 * 3630.0**2 + 2703.0 * 5240.0**2)
    expected_overlap = predicted_overlap(za * zb / (za + zb) * speed, k_eff)
    print(f"v_Fe {after['va']:.4f} (elastic {va:.4f}), v_Al {after['vb']:.4f} (elastic {vb:.4f}), "
          f"overlap {overlap:.4f} dp (predicted {expected_overlap:.4f})")
    assert abs(after["p"] - before["p"]) < 1e-12 * before["p"]
    assert after["gap"] > 1.1
    assert after["va"] == pytest.approx(va, abs=0.03 * speed)
    assert after["vb"] == pytest.approx(vb, abs=0.03 * speed)
    assert after["e"][2] == pytest.approx(before["e"][2], rel=1e-5)
    assert overlap == pytest.approx(expected_overlap, rel=0.10)
    assert after["epsp"] == 0.0


def test_without_contact_the_blocks_stick(lmp):
    """Without the keyword the two types form one body: the SPH stress holds the blocks
    together in tension and they never part."""
    _, after, _ = collide(lmp, scene(40, 40, 10.0, pair_options=""), 1600)
    assert after["gap"] < 1.05
    assert after["vb"] - after["va"] < 0.2 * 10.0


def state_arrays(lmp):
    n = lmp.extract_setting("nlocal")
    return (np.array(lmp.numpy.extract_atom("x")[:n]), np.array(lmp.numpy.extract_atom("v")[:n]),
            np.array(lmp.numpy.extract_fix("int", 1, 2)[:n]))


def test_one_body_with_contact_is_bitwise_the_same(lmp):
    """With every atom in one body the keyword must change nothing, to the last bit:
    a 3-d block on a wall of mirror particles, 200 steps."""
    def run(options):
        instance = type(lmp)(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        for command in [
            "units si", "dimension 3", "boundary p p s", "atom_style atomic",
            "atom_modify map array", "lattice sc 1.0e-3 origin 0.5 0.5 0.5",
            "region box block 0 5 0 5 0 12", "create_box 1 box",
            "region blk block 0 5 0 5 0 8", "create_atoms 1 region blk",
            "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
            f"pair_style sph/exlo 1.2e-3 {options}", f"pair_coeff * * {IRON} ArmcoIron",
            "fix int all sph/exlo cfl 0.3", "fix w all wall/sph/exlo zlo 0.0",
            "velocity all set 0 0 -100.0 units box", "run 200",
        ]:
            instance.command(command)
        arrays = state_arrays(instance)
        instance.close()
        return arrays

    plain, with_contact = run(""), run("contact type")
    for a, b in zip(plain, with_contact):
        assert np.array_equal(a, b)


def test_molecule_bodies_act_like_type_bodies(lmp):
    """Bodies by molecule ID (atom_style bond) in place of atom types: the same pairs
    are skipped and pushed apart, so the run is bitwise that of contact type."""
    commands = scene(20, 20, 10.0, pair_options="contact type")
    for command in commands:
        lmp.command(command)
    lmp.command("run 300")
    by_type = state_arrays(lmp)

    other = type(lmp)(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    commands = scene(20, 20, 10.0, pair_options="contact molecule", atom_style="bond")
    for command in commands:
        other.command(command)
        if command == "group b type 2":
            other.command("set group a mol 1")
            other.command("set group b mol 2")
    other.command("run 300")
    by_molecule = state_arrays(other)
    other.close()
    for a, b in zip(by_type, by_molecule):
        assert np.array_equal(a, b)


def test_stiff_contact_shortens_the_time_step(lmp):
    """stiffness 100: the step falls to cfl/omega_max, omega_max the contact frequency
    at full overlap, and energy stays conserved (bound 1e-4 over 300 steps)."""
    stiffness = 100.0
    before, after, _ = collide(lmp, scene(20, 20, 10.0, pair_options=f"contact type stiffness {stiffness}"), 300)
    bulk, r = 7850.0 * 3630.0**2, DX / 2.0
    kmax = 1.5 * stiffness * 16.0 / 15.0 * bulk * np.sqrt(r / 2.0 * 2.0 * r) / (2.0 * r)
    omega_max = np.sqrt(kmax * 2.0 / (7850.0 * DX * DX))
    dt = lmp.extract_global("dt")
    print(f"dt {dt:.4e} s, cfl/omega_max {0.3 / omega_max:.4e} s")
    assert dt == pytest.approx(0.3 / omega_max, rel=1e-6)
    assert after["e"][2] == pytest.approx(before["e"][2], rel=1e-4)
    # still in contact: its energy is the pair's potential energy as well
    lmp.command("variable pe equal pe")
    assert after["e"][3] > 0.0
    assert lmp.extract_variable("pe") == pytest.approx(after["e"][3], rel=1e-12)


def test_touching_bodies_rest_on_a_wall(lmp):
    """Two stress-free blocks (two bodies) side by side on a wall of mirror particles,
    their facing rows one spacing apart (touching, zero contact force): the mirrors of
    each block act on its own body only, so nothing moves (1000 steps, 1e-12 m/s)."""
    for command in [
        "units si", "dimension 3", "boundary s p s", "atom_style atomic",
        "atom_modify map array", "lattice sc 1.0e-3 origin 0.5 0.5 0.5",
        "region box block 0 8 0 4 0 8", "create_box 2 box",
        "region a block 0 4 0 4 0 4", "region b block 4 8 0 4 0 4",
        "create_atoms 1 region a", "create_atoms 2 region b",
        "mass * 7.85e-6", "neighbor 2.0e-4 bin",
        "pair_style sph/exlo 1.2e-3 contact type",
        f"pair_coeff * * {IRON} ArmcoIronElastic ArmcoIron",
        "fix int all sph/exlo cfl 0.3", "fix w all wall/sph/exlo zlo 0.0", "run 1000",
    ]:
        lmp.command(command)
    v = lmp.numpy.extract_atom("v")[: lmp.extract_setting("nlocal")]
    assert np.abs(v).max() < 1e-12
    assert lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 4) == 0.0


def test_ranks_newton_and_restart(tmp_path):
    """The contact pass uses ghost atoms like the SPH sums: 1 rank, 2 ranks, newton off,
    and a run split by write_restart/read_restart (the contact keeps no state) give the
    same blocks to round-off (bound 1e-10 relative)."""
    def text(newton="on"):
        # atom IDs depend on the domain decomposition: match atoms by initial site
        return "\n".join(scene(30, 30, 10.0, newton=newton)) + "\nfix site all store/state 0 x y\n"
    dump = ("dump d all custom 1 ${out} id f_site[1] f_site[2] x y vx vy\n"
            "dump_modify d sort id format float %.17g\nrun 0\n")
    full = tmp_path / "in.full"
    full.write_text(text() + "run 600\n" + dump)
    off = tmp_path / "in.off"
    off.write_text(text("off") + "run 600\n" + dump)
    first = tmp_path / "in.first"
    first.write_text(text() + "run 300\nwrite_restart half.restart\n")
    second = tmp_path / "in.second"
    second.write_text(f"""read_restart half.restart
neighbor {0.2 * DX} bin
pair_style sph/exlo {1.2 * DX} contact type
pair_coeff * * {IRON} ArmcoIronElastic ArmcoIronElastic
fix int all sph/exlo cfl 0.3
fix site all store/state 0 x y
run 300
""" + dump)
    run_lmp(str(full), {"out": tmp_path / "one.dump"}, workdir=tmp_path)
    run_lmp(str(full), {"out": tmp_path / "two.dump"}, workdir=tmp_path, nprocs=2)
    run_lmp(str(off), {"out": tmp_path / "off.dump"}, workdir=tmp_path)
    run_lmp(str(first), workdir=tmp_path)
    run_lmp(str(second), {"out": tmp_path / "split.dump"}, workdir=tmp_path)
    def by_site(path):
        snapshot = read_dump(path, packed=False)
        order = np.lexsort((snapshot["f_site[2]"], snapshot["f_site[1]"]))
        return {name: values[order] for name, values in snapshot.items()}

    ref = by_site(tmp_path / "one.dump")
    assert ref["vx"].max() > 5.0, "block B must be moving: the contact acted"
    for name in ("two", "off", "split"):
        other = by_site(tmp_path / f"{name}.dump")
        for column, scale_column in (("x", "x"), ("y", "x"), ("vx", "vx"), ("vy", "vx")):
            scale = np.abs(ref[scale_column]).max()
            diff = np.abs(ref[column] - other[column]).max() / scale
            assert diff < 1e-10, f"{name}: {column} differs by {diff:.2e}"


BAD = [
    ("no body", "contact", "pair_style sph/exlo contact"),
    ("unknown body", "contact atom", "pair_style sph/exlo contact: body must be type or molecule, got atom"),
    ("molecule without IDs", "contact molecule", "pair_style sph/exlo contact: molecule needs an atom style with molecule IDs"),
    ("stiffness missing", "contact type stiffness", "pair_style sph/exlo contact stiffness"),
    ("stiffness zero", "contact type stiffness 0", "pair_style sph/exlo contact: stiffness must be > 0, got 0"),
    ("stiffness text", "contact type stiffness hard", "stiffness expects a number, got 'hard'"),
]


@pytest.mark.parametrize("name,options,message", BAD, ids=[b[0] for b in BAD])
def test_bad_contact_input(lmp, name, options, message):
    with pytest.raises(Exception) as info:
        for command in scene(4, 4, 0.0, pair_options=options):
            lmp.command(command)
    assert message in str(info.value)


def test_contact_needs_per_type_masses(lmp):
    commands = [c.replace("atom_style atomic", "atom_style sphere") for c in scene(4, 4, 0.0)]
    commands = [c for c in commands if not c.startswith("mass")]
    with pytest.raises(Exception) as info:
        for command in commands:
            lmp.command(command)
            if command.startswith("create_atoms 2"):
                lmp.command(f"set group all mass {7850.0 * DX * DX}")
        lmp.command("run 0")
    assert "pair_style sph/exlo contact needs per-type masses" in str(info.value)


@pytest.mark.parametrize("script,t_end,tag", [("in.rings", 2.0e-5, "RINGS"),
                                              ("in.projectile", 2.0e-6, "PROJECTILE")])
def test_examples_run(tmp_path, script, t_end, tag):
    """The inputs of examples/contact run (a short stretch of each): the rings are in
    contact after 4.2 us, the projectile from the start; momentum stays at round-off."""
    # the energy bound was measured with the Monaghan viscosity; with the examples' default
    # (limited) the rings end at 1.2e-4 (the ladder reports the contact scene for every model)
    out = run_lmp(f"{REPO}/examples/contact/{script}", {"t_end": t_end, "dumpfile": tmp_path / "dump.example", "viscosity": "monaghan"}, workdir=f"{REPO}/examples/contact").output
    line = [l for l in out.splitlines() if l.startswith(tag)][-1].split()
    values = dict(zip(line[1::2], map(float, line[2::2])))
    assert values["contact_energy"] > 0.0
    assert abs(values["balance"]) < 1e-4
    if tag == "RINGS":
        assert abs(values["px"]) < 1e-12
    else:
        assert abs(values["py_change"]) < 1e-12


@pytest.mark.parametrize("gap_dx,isolated", [(1.0, False), (4.0, True)])
def test_a_particle_near_another_body_is_not_isolated(lmp, gap_dx, isolated):
    """A one-particle body one spacing from a block (within 2h = 2.4 dx) is in contact
    range and runs; four spacings away it has no partner at all and the run stops
    naming it (isolated error, the default)."""
    for command in ["units si", "boundary s s s", "atom_style atomic", "atom_modify map array",
                    "lattice sc 1.0e-3", "region box block -1 10 -1 5 -1 5", "create_box 2 box",
                    "region blk block 0 4 0 4 0 4", "create_atoms 1 region blk",  # 5 x 5 x 5, ids 1-125
                    f"create_atoms 2 single {4.0 + gap_dx} 2.0 2.0",
                    "mass * 7.85e-6", "neighbor 2.0e-4 bin",
                    "pair_style sph/exlo 1.2e-3 contact type",
                    f"pair_coeff * * {IRON} ArmcoIron ArmcoIron",
                    "fix int all sph/exlo cfl 0.3"]:
        lmp.command(command)
    if isolated:
        with pytest.raises(Exception) as info:
            lmp.command("run 0")
        assert "atom 126 has no neighbour within the kernel support" in str(info.value)
    else:
        lmp.command("run 10")
