"""Every keyword of every style and the material file parser, given a wrong or
missing value, stops with a LAMMPS error that names it."""

import pytest

from conftest import IRON

SETUP = [
    "units si",
    "atom_style atomic",
    "lattice sc 1.0e-3",
    "region box block 0 4 0 4 0 4",
    "create_box 1 box",
    "create_atoms 1 box",
    "mass 1 7.85e-6",
    "neighbor 2.0e-4 bin",
]
PAIR = ["pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron"]
FIX = ["fix int all sph/exlo cfl 0.3"]
VALID = SETUP + PAIR + FIX

GOOD_MATERIAL = """material M
  units si
  density 7850.0
  eos mie-gruneisen c0 3630.0 s 1.8 gamma 1.81
  strength elastic-perfectly-plastic shear 80e9 yield 0.6e9
end
"""

CASES = [
    # pair_style
    ("pair h missing", SETUP + ["pair_style sph/exlo"], "Illegal pair_style sph/exlo command"),
    ("pair h negative", SETUP + ["pair_style sph/exlo -1.0"], "smoothing length h must be > 0"),
    ("pair h text", SETUP + ["pair_style sph/exlo abc"], "pair_style sph/exlo: h expects a number, got 'abc'"),
    ("pair kernel unknown", SETUP + ["pair_style sph/exlo 1e-3 kernel gauss"], "unknown kernel gauss"),
    ("pair kernel no value", SETUP + ["pair_style sph/exlo 1e-3 kernel"], "pair_style sph/exlo kernel"),
    ("pair artificial stress with per-atom masses",
     ["units si", "atom_style sphere"] + SETUP[2:6] + ["set group all mass 7.85e-6", "neighbor 2.0e-4 bin",
      "pair_style sph/exlo 1.2e-3 artificial_stress 0.3 4", f"pair_coeff * * {IRON} ArmcoIron"] + FIX + ["run 0"],
     "artificial_stress needs per-type masses"),
    ("pair isolated unknown", SETUP + ["pair_style sph/exlo 1e-3 isolated ignore"],
     "isolated must be error or free, got ignore"),
    ("pair alpha negative", SETUP + ["pair_style sph/exlo 1e-3 alpha -1"], "alpha must be >= 0"),
    ("pair beta text", SETUP + ["pair_style sph/exlo 1e-3 beta x"], "beta expects a number, got 'x'"),
    ("pair eta zero", SETUP + ["pair_style sph/exlo 1e-3 eta 0"], "eta must be > 0"),
    ("pair momentum unknown", SETUP + ["pair_style sph/exlo 1e-3 momentum fancy"], "momentum must be symmetric or average, got fancy"),
    ("pair artificial stress no n", SETUP + ["pair_style sph/exlo 1e-3 artificial_stress 0.3"], "pair_style sph/exlo artificial_stress"),
    ("pair artificial stress eps", SETUP + ["pair_style sph/exlo 1e-3 artificial_stress 1.5 4"], "artificial_stress epsilon must be in [0,1), got 1.5"),
    ("pair artificial stress n", SETUP + ["pair_style sph/exlo 1e-3 artificial_stress 0.3 2.5"], "artificial_stress n must be an integer >= 1, got 2.5"),
    ("pair density value", SETUP + ["pair_style sph/exlo 1e-3 density sum"], "density must be continuity or summation, got sum"),
    ("pair correction value", SETUP + ["pair_style sph/exlo 1e-3 correction maybe"], "correction must be no or full or stress or conservative, got maybe"),
    ("pair correction average", SETUP + ["pair_style sph/exlo 1e-3 momentum average correction yes"], "correction full needs momentum symmetric"),
    ("pair conservative summation", SETUP + ["pair_style sph/exlo 1e-3 density summation correction conservative"], "correction conservative needs density continuity"),
    ("pair tension value", SETUP + ["pair_style sph/exlo 1e-3 viscosity limited tension maybe"], "Expected boolean parameter instead of 'maybe'"),
    ("pair unknown keyword", SETUP + ["pair_style sph/exlo 1e-3 xsph 0.5"], "unknown keyword xsph"),
    # pair_coeff
    ("coeff too few", SETUP + ["pair_style sph/exlo 1e-3", f"pair_coeff * * {IRON}"], "one material name per atom type"),
    ("coeff not star", SETUP + ["pair_style sph/exlo 1e-3", f"pair_coeff 1 1 {IRON} ArmcoIron"], "Pair_coeff must start with * * for pair style sph/exlo"),
    ("coeff no file", SETUP + ["pair_style sph/exlo 1e-3", "pair_coeff * * nofile.sphexlo ArmcoIron"], "cannot open material file nofile.sphexlo"),
    ("coeff no material", SETUP + ["pair_style sph/exlo 1e-3", f"pair_coeff * * {IRON} Unobtainium"], "material Unobtainium (atom type 1) not found"),
    ("coeff units", ["units cgs"] + SETUP[1:] + ["pair_style sph/exlo 0.12", f"pair_coeff * * {IRON} ArmcoIron"], "is written in units si, but the simulation uses units cgs"),
    # fix sph/exlo
    ("fix cfl zero", SETUP + PAIR + ["fix int all sph/exlo cfl 0"], "cfl must be in (0,1], got 0"),
    ("fix cfl large", SETUP + PAIR + ["fix int all sph/exlo cfl 1.5"], "cfl must be in (0,1], got 1.5"),
    ("fix cfl text", SETUP + PAIR + ["fix int all sph/exlo cfl fast"], "fix sph/exlo: cfl expects a number, got 'fast'"),
    ("fix cfl no value", SETUP + PAIR + ["fix int all sph/exlo cfl"], "fix sph/exlo cfl"),
    ("fix dtmin negative", SETUP + PAIR + ["fix int all sph/exlo cfl 0.3 dtmin -1"], "dtmin must be > 0"),
    ("fix dtmax zero", SETUP + PAIR + ["fix int all sph/exlo cfl 0.3 dtmax 0"], "dtmax must be > 0"),
    ("fix dtmin above dtmax", SETUP + PAIR + ["fix int all sph/exlo cfl 0.3 dtmin 1e-6 dtmax 1e-7"], "dtmin 1e-06 is larger than dtmax 1e-07"),
    ("fix dtmin without cfl", SETUP + PAIR + ["fix int all sph/exlo dtmin 1e-9"], "dtmin and dtmax need the cfl keyword"),
    ("fix xsph range", SETUP + PAIR + ["fix int all sph/exlo xsph 2.0"], "xsph must be in [0,1], got 2.0"),
    ("fix energy value", SETUP + PAIR + ["fix int all sph/exlo energy maybe"], "Expected boolean parameter instead of 'maybe'"),
    ("fix energy no with mie-gruneisen", VALID[:-1] + ["fix int all sph/exlo energy no", "run 1"], "energy no, but material ArmcoIron (atom type 1) depends on the internal energy through its eos mie-gruneisen"),
    ("fix unknown keyword", SETUP + PAIR + ["fix int all sph/exlo courant 0.3"], "fix sph/exlo: unknown keyword courant"),
    ("fix twice", VALID + ["fix int2 all sph/exlo", "run 1"], "requires exactly one fix sph/exlo, found 2"),
    ("fix without pair", SETUP + ["pair_style zero 1e-3", "pair_coeff * *"] + FIX + ["run 1"], "fix sph/exlo requires pair_style sph/exlo"),
    ("pair without fix", SETUP + PAIR + ["fix nve all nve", "run 1"], "requires exactly one fix sph/exlo, found 0"),
    # fix wall/sph/exlo (the SETUP box is periodic: shrink-wrap z for walls)
    ("wall no face", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo"], "fix wall/sph/exlo: no wall given"),
    ("wall only options", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo slip free"], "no wall given"),
    ("wall coordinate missing", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo"], "fix wall/sph/exlo zlo"),
    ("wall coordinate text", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo bottom"], "fix wall/sph/exlo: zlo expects a number, got 'bottom'"),
    ("wall face twice", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 0 zlo 1"], "wall zlo given twice"),
    ("wall periodic", VALID + ["fix w all wall/sph/exlo xlo 0.0"], "a wall normal to a periodic dimension is not allowed"),
    ("wall slip value", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 0 slip sticky"], "slip must be free or no, got sticky"),
    ("wall contact value", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 0 contact glued"], "contact must be unilateral or bonded, got glued"),
    ("wall velocity text", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 0 velocity fast"], "velocity expects a number, got 'fast'"),
    ("wall unknown keyword", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 0 roughness 0.3"], "fix wall/sph/exlo: unknown keyword roughness"),
    ("wall z in 2d", ["dimension 2", "boundary p s p"] + SETUP[:2] + ["lattice sq 1.0e-3", "region box block 0 4 0 4 -0.5 0.5"] + SETUP[4:] + ["pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo", "fix w all wall/sph/exlo zlo 0"], "no z wall in a 2d simulation"),
    ("wall without pair", ["boundary p p s"] + SETUP + ["pair_style zero 1e-3", "pair_coeff * *", "fix w all wall/sph/exlo zlo 0", "run 1"], "fix wall/sph/exlo requires pair_style sph/exlo"),
    ("atom behind wall", ["boundary p p s"] + VALID + ["fix w all wall/sph/exlo zlo 1.5e-3", "run 1"], "is behind wall zlo"),
    # compute sph/exlo/atom
    ("compute no field", VALID + ["compute s all sph/exlo/atom"], "Illegal compute sph/exlo/atom command"),
    ("compute unknown field", VALID + ["compute s all sph/exlo/atom rho temperature"], "unknown field temperature"),
    ("compute unknown field damage typo", VALID + ["compute s all sph/exlo/atom damaged"], "unknown field damaged"),
    ("compute without fix", SETUP + ["compute s all sph/exlo/atom rho", "run 0"], "compute sph/exlo/atom requires fix sph/exlo"),
]


@pytest.mark.parametrize("name,commands,message", CASES, ids=[c[0] for c in CASES])
def test_bad_command(lmp, name, commands, message):
    with pytest.raises(Exception) as info:
        for command in commands:
            lmp.command(command)
    assert message in str(info.value)


MATERIAL_CASES = [
    ("unknown block keyword", GOOD_MATERIAL.replace("  density", "  colour red\n  density"), ":3: material M: unknown keyword 'colour'"),
    ("missing end", GOOD_MATERIAL.replace("end\n", ""), ":1: material M: missing 'end'"),
    ("missing units", GOOD_MATERIAL.replace("  units si\n", ""), "material M: missing 'units' line"),
    ("missing eos", "\n".join(l for l in GOOD_MATERIAL.splitlines() if "eos" not in l), "material M: missing 'eos' line"),
    ("text density", GOOD_MATERIAL.replace("7850.0", "heavy"), "density: expected a finite number, got 'heavy'"),
    ("negative density", GOOD_MATERIAL.replace("7850.0", "-7850.0"), "density must be positive"),
    ("unknown eos", GOOD_MATERIAL.replace("mie-gruneisen", "tillotsen"), "unknown eos style 'tillotsen'"),
    ("eos missing key", GOOD_MATERIAL.replace(" gamma 1.81", ""), ":4: material M: eos mie-gruneisen: missing required keyword 'gamma'"),
    ("eos key without value", GOOD_MATERIAL.replace(" gamma 1.81", " gamma"), "keyword 'gamma' has no value"),
    ("eos unknown key", GOOD_MATERIAL.replace(" gamma 1.81", " gamma 1.81 q 2"), "eos mie-gruneisen: unknown keyword 'q'"),
    ("eos negative c0", GOOD_MATERIAL.replace("c0 3630.0", "c0 -3630.0"), "eos mie-gruneisen c0 must be positive"),
    ("strength unknown", GOOD_MATERIAL.replace("elastic-perfectly-plastic", "johnson-cooke"), "unknown strength style 'johnson-cooke'"),
    ("strength missing yield", GOOD_MATERIAL.replace(" yield 0.6e9", ""), "missing required keyword 'yield'"),
    ("repeated density", GOOD_MATERIAL.replace("  density 7850.0\n", "  density 7850.0\n  density 1000.0\n"), ":4: material M: 'density' given twice"),
    ("unknown failure", GOOD_MATERIAL.replace("end\n", "  failure crack pmin -1e9\nend\n"), "unknown failure style 'crack'"),
    ("failure positive pmin", GOOD_MATERIAL.replace("end\n", "  failure pmin pmin 1e9\nend\n"), "pmin must be negative"),
    ("duplicate material", GOOD_MATERIAL + GOOD_MATERIAL, "material M defined twice"),
    ("no material", "# only a comment\n", "no material defined"),
]


@pytest.mark.parametrize("name,text,message", MATERIAL_CASES, ids=[c[0] for c in MATERIAL_CASES])
def test_bad_material_file(lmp, tmp_path, name, text, message):
    path = tmp_path / "bad.sphexlo"
    path.write_text(text)
    with pytest.raises(Exception) as info:
        for command in SETUP + ["pair_style sph/exlo 1.2e-3", f"pair_coeff * * {path} M"]:
            lmp.command(command)
    assert "pair_coeff sph/exlo" in str(info.value)
    assert message in str(info.value)


def test_time_step_floor_at_the_start(lmp):
    """A floor above the stable step of the initial state stops the run at setup."""
    for command in SETUP + PAIR + ["fix int all sph/exlo cfl 0.3 dtmin 1.0e-6"]:
        lmp.command(command)
    with pytest.raises(Exception) as info:
        lmp.command("run 10")
    text = str(info.value)
    assert "at the start is already below dtmin 1e-06" in text and "limited by atom" in text


def test_time_step_floor_stops_the_run(lmp):
    """Two blocks approach at 2 x 400 m/s; once they touch, compression and viscosity
    shrink the stable step below the floor (set 10 % under the step of the free
    flight, 0.3 h / (c_L + 400 m/s) = 6.45e-8 s): the run stops with a message naming
    the limit and the atom that sets it, instead of letting the step creep to zero."""
    commands = [
        "units si", "boundary s s s", "atom_style atomic", "lattice sc 1.0e-3",
        "region box block -1 24 -1 6 -1 6", "create_box 1 box",
        "region a block 0 9.5 0 5 0 5", "region b block 13 22.5 0 5 0 5",
        "create_atoms 1 region a", "create_atoms 1 region b", "group a region a",
        "group b region b", "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
    ] + PAIR + [
        "fix int all sph/exlo cfl 0.3 dtmin 5.8e-8",
        "velocity a set 400.0 0 0 units box", "velocity b set -400.0 0 0 units box",
    ]
    for command in commands:
        lmp.command(command)
    with pytest.raises(Exception) as info:
        lmp.command("run 2000")
    text = str(info.value)
    assert "fell below dtmin 5.8e-08 at step" in text and "limited by atom" in text


def _one_atom_fired_out_of_a_block(lmp, pair_extra):
    commands = ["units si", "boundary f p p", "atom_style atomic", "lattice sc 1.0e-3",
                "region box block -3 7 0 4 0 4", "create_box 1 box",
                "region blk block 0 3.5 0 3.5 0 3.5", "create_atoms 1 region blk",
                "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
                "pair_style sph/exlo 1.2e-3 " + pair_extra,
                f"pair_coeff * * {IRON} ArmcoIron"] + FIX
    for command in commands:
        lmp.command(command)
    lmp.command("group one id 1")
    lmp.command("velocity one set -1.0e4 0 0 units box")
    with pytest.raises(Exception) as info:
        lmp.command("run 100")
    return str(info.value)


def test_atom_leaving_a_fixed_box_is_named(lmp):
    """An atom flying out through a fixed boundary stops the run with its id instead of
    being lost silently at the next re-neighbouring (free flight allowed, so that the box
    check is what stops it)."""
    assert "fix sph/exlo: atom 1 left the box (x =" in _one_atom_fired_out_of_a_block(
        lmp, "isolated free")


def test_isolated_atom_is_named(lmp):
    """By default an atom that has lost every neighbour within 2h stops the run with its
    id, the step and the support radius, before it reaches the box boundary."""
    text = _one_atom_fired_out_of_a_block(lmp, "")
    assert "pair_style sph/exlo: atom 1 has no neighbour within the kernel support 2h = 0.0024 at step" in text
    assert "isolated free" in text


def test_valid_input_runs(lmp):
    """The baseline of all cases above is itself valid, and does what it says: a block of
    ArmcoIron at rest at rho0 has zero stress, so 5 steps leave every particle where it
    was, at rest, at rho0, p = 0, e = 0; and the adaptive step is the closed form of
    fix sph/exlo at rest, cfl h / c_L with c_L = sqrt(c0^2 + 4 G / (3 rho0))."""
    import numpy as np

    for command in VALID + ["compute s all sph/exlo/atom rho p e"]:
        lmp.command(command)
    def positions():
        n = lmp.extract_setting("nlocal")
        order = np.argsort(lmp.numpy.extract_atom("id")[:n])
        return lmp.numpy.extract_atom("x")[:n][order].copy()

    x0 = positions()
    lmp.command("run 5")
    assert lmp.extract_global("ntimestep") == 5
    nlocal = lmp.extract_setting("nlocal")
    assert nlocal == 64
    np.testing.assert_array_equal(positions(), x0)
    assert np.all(lmp.numpy.extract_atom("v")[:nlocal] == 0.0)
    state = lmp.numpy.extract_compute("s", 1, 2)[:nlocal]
    np.testing.assert_allclose(state[:, 0], 7850.0, rtol=1e-14)
    assert np.all(state[:, 1:] == 0.0)
    c_l = (3630.0**2 + 4.0 * 80.0e9 / (3.0 * 7850.0)) ** 0.5
    assert lmp.extract_global("dt") == pytest.approx(0.3 * 1.2e-3 / c_l, rel=1e-12)
