"""Run guards: inputs and runs that used to end with rc 0 and a wrong answer now stop
with an error (or warn) that names the command, the atom, the step and the value.
Each test reproduces one failure of a new-user trial; on the code before the guards
every one of them ran silently."""

import pytest

import sphexlo
from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR

from conftest import IRON

# a 6 x 6 x 6 block of iron particles, spacing 1 mm, non-periodic
BLOCK = [
    "units si", "boundary s s s", "atom_style atomic", "lattice sc 1.0e-3",
    "region box block 0 6 0 6 0 6", "create_box 1 box", "create_atoms 1 box",
    "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
    "pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron",
]


def run_commands(lmp, commands):
    for command in commands:
        lmp.command(command)


def error_of(lmp, commands):
    with pytest.raises(Exception) as info:
        run_commands(lmp, commands)
    return str(info.value)


def total_energy(lmp):
    """f_int[3], kinetic + internal (+ contact) energy of fix sph/exlo int."""
    return lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 2)


def run_conserving(lmp, commands, nsteps, dt=None, bound=1e-3):
    """Set up with run 0, then run nsteps: the run completes every step (at the fixed
    step dt if given) and conserves the energy f_int[3] to ``bound`` relative (the
    blocks fly and collide with no wall and no external work); returns the drift."""
    run_commands(lmp, commands + ["run 0"])
    before = total_energy(lmp)
    lmp.command(f"run {nsteps}")
    assert lmp.extract_global("ntimestep") == nsteps
    if dt is not None:
        assert lmp.extract_global("dt") == dt
    drift = abs(total_energy(lmp) / before - 1.0)
    assert drift < bound, f"energy drift {drift:.3g} over {nsteps} steps"
    return drift


def log_of(tmp_path, commands):
    """The log of a run that completes."""
    log = tmp_path / "log.lammps"
    lmp = sphexlo.lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
    try:
        run_commands(lmp, commands)
    finally:
        lmp.close()
    return log.read_text()


def test_compute_before_the_first_run_is_an_error_not_a_crash(lmp):
    run_commands(lmp, BLOCK + ["fix int all sph/exlo cfl 0.3",
                               "compute s all sph/exlo/atom rho p seqv"])
    with pytest.raises(Exception) as info:
        lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    assert "compute sph/exlo/atom s: no values before the first run" in str(info.value)
    lmp.command("run 0")
    values = lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    assert values[:, 0].min() == pytest.approx(7850.0)


# two blocks 4 mm apart closing at 2 x 400 m/s: the contact compresses them, so the
# stable step shrinks below a fixed step that was fine in free flight
COLLISION = [
    "units si", "boundary s s s", "atom_style atomic", "lattice sc 1.0e-3",
    "region box block -1 24 -1 6 -1 6", "create_box 1 box",
    "region a block 0 9.5 0 5 0 5", "region b block 13 22.5 0 5 0 5",
    "create_atoms 1 region a", "create_atoms 1 region b", "group a region a",
    "group b region b", "mass 1 7.85e-6", "neighbor 2.0e-4 bin",
    "pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron",
    "velocity a set 400.0 0 0 units box", "velocity b set -400.0 0 0 units box",
]


def test_fixed_step_above_the_stable_step_stops_the_run(lmp):
    # 2e-7 s is 1.7 stable steps of the free iron (h / (c_L + v) = 1.2e-7 s)
    text = error_of(lmp, COLLISION + ["timestep 2.0e-7", "fix int all sph/exlo", "run 10"])
    assert "fix sph/exlo: the fixed time step 2e-07 is" in text
    assert "is a Courant number 1.7" in text and "at atom" in text and "at step 10" in text


@pytest.mark.parametrize("viscosity, courant", [("limited", 0.5), ("balsara", 0.5)])
def test_fixed_step_limit_is_the_stable_courant_number_of_the_viscosity(lmp, viscosity, courant):
    """1.5e-7 s is a Courant number 0.70 in free flight (h / (c_L + v) = 2.15e-7 s):
    stable with Monaghan's viscosity (1.0), not with
    the limited or Balsara models (0.5, bench/results/max_cfl.md), whose adaptive step
    fix sph/exlo already limits to that number. The fixed step used 1 for all."""
    commands = [c.replace("pair_style sph/exlo 1.2e-3", f"pair_style sph/exlo 1.2e-3 viscosity {viscosity}")
                for c in COLLISION]
    text = error_of(lmp, commands + ["timestep 1.5e-7", "fix int all sph/exlo", "run 1"])
    assert "is a Courant number 0.69" in text and "at step 0" in text
    assert f"above {courant}, the Courant number stable with the viscosity {viscosity}" in text


def test_fixed_step_below_the_monaghan_limit_passes(lmp):
    """The same step as above with Monaghan's viscosity (stable Courant number 1.0) runs,
    keeps its fixed step and conserves the energy."""
    commands = [c.replace("pair_style sph/exlo 1.2e-3", "pair_style sph/exlo 1.2e-3 viscosity monaghan")
                for c in COLLISION]
    run_conserving(lmp, commands + ["timestep 1.5e-7", "fix int all sph/exlo"], 1, dt=1.5e-7)


def test_fixed_step_check_can_warn_instead(tmp_path):
    log = log_of(tmp_path, COLLISION + ["timestep 2.0e-7", "fix int all sph/exlo cfl_limit 1.0 warn",
                                        "run 20"])
    assert log.count("WARNING: fix sph/exlo: the fixed time step 2e-07 is") == 1
    assert "(warned once)" in log


def test_a_stable_fixed_step_passes(lmp):
    """3e-8 s (Courant number 0.14) runs 20 steps at that step, conserving the energy."""
    run_conserving(lmp, COLLISION + ["timestep 3.0e-8", "fix int all sph/exlo"], 20, dt=3.0e-8)


def test_energy_check_stops_a_run_whose_energy_drifts(lmp):
    # an unstable step (warned only) lets the kinetic energy grow, which the energy update
    # takes from the internal energy, until the watchdog stops it on the integration error
    text = error_of(lmp, COLLISION + [
        "timestep 2.4e-7", "fix int all sph/exlo cfl_limit 1.0 warn energy_check 0.01 every 5",
        "run 2000"])
    assert "fix sph/exlo: the integration error of the energy reached" in text
    assert "above energy_check 0.01" in text


def test_default_energy_watchdog_warns_then_stops(tmp_path):
    """No energy_check keyword: the default watchdog warns once at 5 % and stops at 25 %,
    naming the step and the terms (issue 23, item 8). Before, the unstable run ended
    rc 0 with its energy grown by a large factor."""
    log = tmp_path / "log.lammps"
    lmp = sphexlo.lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
    try:
        # (2.1e-7: the error passes 5 % and 25 % at different checks, steps 60 and 80)
        text = error_of(lmp, COLLISION + ["timestep 2.1e-7", "fix int all sph/exlo cfl_limit 100 warn",
                                          "run 400"])
    finally:
        lmp.close()
    assert "the integration error of the energy reached +" in text
    assert "above the watchdog's stop bound (0.25" in text
    assert "kinetic" in text and "internal" in text and "integrator staggered" in text
    assert "at step" in text
    assert log.read_text().count("above the watchdog's warning bound (0.05") == 1


def test_default_energy_watchdog_can_warn_only(tmp_path):
    log = log_of(tmp_path, COLLISION + ["timestep 2.2e-7",
                                        "fix int all sph/exlo cfl_limit 100 warn energy_check 0.05 warn",
                                        "run 50"])
    assert log.count("WARNING: fix sph/exlo: the integration error of the energy reached") == 1


def test_default_energy_watchdog_is_quiet_on_a_sound_run(tmp_path):
    log = log_of(tmp_path, COLLISION + ["fix int all sph/exlo cfl 0.3", "run 300"])
    assert "energy balance drifted" not in log and "integration error of the energy" not in log
    assert "energy watchdog: largest drift of the balance" in log


def test_energy_watchdog_is_off_with_work_it_cannot_account_for(tmp_path):
    log = log_of(tmp_path, COLLISION + ["fix int all sph/exlo cfl 0.3",
                                        "fix push all addforce 1.0 0.0 0.0", "run 10"])
    assert ("the energy watchdog is off: fix push (addforce) does work it cannot account for"
            in log)


def test_energy_check_off(tmp_path):
    log = log_of(tmp_path, COLLISION + ["timestep 2.2e-7",
                                        "fix int all sph/exlo cfl_limit 100 warn energy_check off",
                                        "run 50"])
    assert "energy balance drifted" not in log and "energy watchdog" not in log
    assert "integration error of the energy" not in log


def test_energy_check_passes_a_sound_run(lmp):
    """A sound run (adaptive step, cfl 0.3) through the collision passes a tight watchdog
    (0.5 %) because its energy balance, measured here from f_int[3], drifts by less."""
    drift = run_conserving(lmp, COLLISION + ["fix int all sph/exlo cfl 0.3 energy_check 0.005 every 10"],
                           200, bound=0.005)
    print(f"energy drift over 200 steps: {drift:.3g}")


@pytest.mark.parametrize("value", ["-1", "abc"])
def test_energy_check_bad_value(lmp, value):
    text = error_of(lmp, BLOCK + [f"fix int all sph/exlo energy_check {value}"])
    assert "fix sph/exlo: energy_check" in text


def test_two_walls_on_one_face_are_an_error(lmp):
    text = error_of(lmp, BLOCK + ["fix int all sph/exlo cfl 0.3",
                                  "fix w1 all wall/sph/exlo zlo -0.5e-3",
                                  "fix w2 all wall/sph/exlo zlo -0.5e-3", "run 0"])
    assert "two walls on face zlo" in text


def test_fix_deform_is_refused(lmp):
    text = error_of(lmp, ["units si", "atom_style atomic", "lattice sc 1.0e-3",
                          "region box block 0 6 0 6 0 6", "create_box 1 box", "create_atoms 1 box",
                          "mass 1 7.85e-6", "neighbor 2.0e-4 bin", "pair_style sph/exlo 1.2e-3",
                          f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo cfl 0.3",
                          "fix d all deform 1 x erate 1e5 remap x", "run 10"])
    assert "fix sph/exlo: fix d (deform) changes the positions" in text


def test_mass_of_the_wrong_dimension_is_an_error(lmp):
    # 2-D: the mass per unit thickness is rho0 dx^2 = 7.85e-3; the 3-D value is 1000x smaller
    text = error_of(lmp, ["units si", "dimension 2", "boundary s s p", "atom_style atomic",
                          "lattice sq 1.0e-3", "region box block 0 6 0 6 -0.5 0.5",
                          "create_box 1 box", "create_atoms 1 box", "mass 1 7.85e-6",
                          "neighbor 2.0e-4 bin", "pair_style sph/exlo 1.2e-3",
                          f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo cfl 0.3",
                          "run 0"])
    assert "fix sph/exlo: the mass of atom type 1 is 7.85e-06" in text
    assert "needs about 0.00785" in text


def test_tiny_mass_is_an_error(lmp):
    commands = [c if not c.startswith("mass") else "mass 1 1e-300" for c in BLOCK]
    text = error_of(lmp, commands + ["fix int all sph/exlo cfl 0.3", "run 0"])
    assert "the mass of atom type 1 is 1e-300" in text and "needs about 7.85e-06" in text


def test_sphere_style_without_mass_names_the_mass(lmp):
    commands = [c.replace("atom_style atomic", "atom_style sphere") for c in BLOCK if not c.startswith("mass")]
    text = error_of(lmp, commands + ["fix int all sph/exlo cfl 0.3", "run 0"])
    assert "the masses of atom type 1 are" in text and "needs about 7.85e-06" in text


def test_wall_through_a_particle_layer_is_an_error(lmp):
    # the first layer is at z = 0: a wall there runs through it
    text = error_of(lmp, BLOCK + ["fix int all sph/exlo cfl 0.3", "fix w all wall/sph/exlo zlo 0.0",
                                  "run 0"])
    assert "from wall zlo at z = 0, less than a quarter of its particle spacing 0.001" in text


def test_wall_half_a_spacing_out_passes(lmp):
    run_commands(lmp, BLOCK + ["fix int all sph/exlo cfl 0.3", "fix w all wall/sph/exlo zlo -0.5e-3",
                               "run 5"])


def test_wall_normal_to_a_dimension_made_periodic_is_an_error(lmp):
    text = error_of(lmp, BLOCK + ["fix int all sph/exlo cfl 0.3", "fix w all wall/sph/exlo zlo -0.5e-3",
                                  "run 0", "change_box all boundary s s p", "run 1"])
    assert "wall zlo is normal to the periodic dimension z" in text


def test_coincident_particles_are_named(lmp):
    text = error_of(lmp, BLOCK + ["create_atoms 1 single 2 2 2", "fix int all sph/exlo cfl 0.3",
                                  "run 0"])
    assert "are at the same position" in text and "atoms" in text


def test_change_box_remap_warns_that_the_state_is_stale(tmp_path):
    log = log_of(tmp_path, BLOCK + ["fix int all sph/exlo cfl 0.3", "run 5",
                                    "change_box all x scale 1.1 remap", "run 5"])
    assert "WARNING: fix sph/exlo: " in log and "atoms moved since the last run" in log


def test_continued_run_does_not_warn(tmp_path):
    log = log_of(tmp_path, BLOCK + ["fix int all sph/exlo cfl 0.3", "run 5", "run 5"])
    assert "moved since the last run" not in log
