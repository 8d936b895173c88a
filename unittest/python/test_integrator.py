"""The two integrators of fix sph/exlo (keyword integrator): the predictor-corrector
amplifies an elastic flow that no viscosity damps, the staggered integrator does not
(doc/src/extremes.rst, "Energy of an undamped elastic flow")."""

import numpy as np
import pytest

from conftest import IRON
import sphexlo


def free_block(lmp, integrator, viscosity="monaghan alpha 0 beta 0", fix_options=""):
    """A free elastic block of 10 x 10 x 10 particles (Armco iron without yield, dx = 1 mm)
    with the velocity (2000 x, -1000 y, 0) 1/s about its centre, cfl 0.3."""
    for command in [
        "units si", "dimension 3", "boundary s s s", "atom_style atomic",
        "atom_modify map array", "lattice sc 1.0e-3 origin 0.5 0.5 0.5",
        "region box block 0 10 0 10 0 10", "create_box 1 box", "create_atoms 1 box",
        "mass 1 7.85e-6", "neighbor 3.0e-4 bin", "neigh_modify every 1 delay 0 check yes",
        f"pair_style sph/exlo 1.2e-3 viscosity {viscosity}",
        f"pair_coeff * * {IRON} ArmcoIronElastic",
        f"fix int all sph/exlo cfl 0.3 integrator {integrator} {fix_options}",
        "variable vx atom 2000.0*(x-0.005)", "variable vy atom -1000.0*(y-0.005)",
        "velocity all set v_vx v_vy 0.0 units box",
        "run 0",
    ]:
        lmp.command(command)


def energy(lmp):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 2)


def integration_error(lmp):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 6)


def test_staggered_integrator_does_not_amplify_an_undamped_elastic_flow(lmp):
    """1000 steps without viscosity. Both integrators take the energy of a step from the
    work of its kicks (sph_exlo_compatible_energy.h), so the total energy changes by
    round-off only: bound 1e-10, measured 3e-16 and 7e-16 (a few thousand operations per
    particle and step, each with a relative error of 1e-16). The predictor-corrector
    amplifies the undamped flow: its integration error f_ID[7], the kinetic energy its
    kicks gave beyond the heating rates, passes the watchdog's warning bound of 5 % of the
    energy (measured 8.7 %, a growth of order (omega dt)^4 per step that the watchdog,
    switched off here, stops at 25 %), while the staggered integrator has none."""
    free_block(lmp, "staggered")
    e0 = energy(lmp)
    lmp.command("run 1000")
    staggered = energy(lmp) / e0 - 1.0
    assert integration_error(lmp) == 0.0
    other = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        free_block(other, "pc", fix_options="energy_check off")
        e0 = energy(other)
        other.command("run 1000")
        pc = energy(other) / e0 - 1.0
        pc_integration = integration_error(other) / e0
    finally:
        other.close()
    print(f"energy change over 1000 steps: staggered {staggered:+.3e}, pc {pc:+.3e}; "
          f"integration error of pc {pc_integration:+.4f}")
    assert abs(staggered) < 1.0e-10
    assert abs(pc) < 1.0e-10
    assert pc_integration > 0.05


def test_staggered_integrator_keeps_the_energy_with_the_limited_viscosity(lmp):
    """Issue 23, item 7: the limited viscosity switches on and off with the reconstructed
    velocity, and the heating of the first kick came from a force that was never applied
    (the rates of the mid-step evaluation), so the block gained +0.69 % in 1000 steps at
    cfl 0.3 (+1.08 % in 5000). With the heating taken at the kicks' mean velocity the total
    changes by round-off (bound 1e-10 as above; measured 1e-15), while the kinetic energy
    follows the same path as before to 0.1 % (0.027933 against 0.027912 J at step 1000)."""
    free_block(lmp, "staggered", viscosity="limited")
    e0 = energy(lmp)
    lmp.command("run 1000")
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    kinetic = lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0)
    change = energy(lmp) / e0 - 1.0
    print(f"limited viscosity, 1000 steps: energy change {change:+.3e}, kinetic {kinetic:.6g} J")
    assert abs(change) < 1.0e-10
    # the block still turns most of its kinetic energy into strain energy: the flow is the
    # same, only its energy bookkeeping changed
    assert kinetic == pytest.approx(0.02791, rel=5.0e-3)


@pytest.mark.parametrize("integrator", ["staggered", "pc"])
def test_run_split_in_two_continues_exactly(lmp, integrator):
    """The staggered integrator needs only the stored acceleration between steps: 40 steps
    in one run and in two runs of 20 give the same positions, as with the
    predictor-corrector. Bound 1e-15 m (1e-12 dx): the set-up of the second run sorts the
    atoms, which changes the order of the neighbour sums (measured 2e-19 m staggered, 9e-19 m
    pc); a state that the split lost would show at the scale of the motion, 1e-6 m."""
    free_block(lmp, integrator, viscosity="limited")
    lmp.command("run 20")
    lmp.command("run 20")
    n = lmp.extract_setting("nlocal")
    split = np.array(lmp.numpy.extract_atom("x")[:n])[np.argsort(lmp.numpy.extract_atom("id")[:n])]
    other = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        free_block(other, integrator, viscosity="limited")
        other.command("run 40")
        whole = np.array(other.numpy.extract_atom("x")[:n])[np.argsort(other.numpy.extract_atom("id")[:n])]
    finally:
        other.close()
    print(f"{integrator}: largest difference {np.abs(split - whole).max():.3e} m")
    assert np.abs(split - whole).max() < 1.0e-15


def test_staggered_integrator_refuses_wall_friction(lmp):
    free_block(lmp, "staggered")
    lmp.command("fix w all wall/sph/exlo zlo -1.0e-3 friction 0.2")
    with pytest.raises(Exception, match="integrator staggered does not support the wall friction"):
        lmp.command("run 1")


def test_integrator_bad_value(lmp):
    lmp.command("units si")
    with pytest.raises(Exception, match="integrator"):
        free_block(lmp, "verlet")
