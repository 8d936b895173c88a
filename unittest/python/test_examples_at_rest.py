"""Every example runs at speed 0 (a body at rest): its variable formulas divide by no
zero, its result line says nothing moved. At the default speed the formulas give the
same numbers as before (the reference energy is the impact's kinetic energy itself)."""

import os
import shutil

import pytest

from conftest import REPO
from sphexlo.launch import run_lmp

# example folder, input, variables that keep the run short, result line tag
CASES = [
    ("taylor-3d", "in.taylor3d", {}, "TAYLOR"),
    ("taylor-2d", "in.taylor2d", {}, "TAYLOR"),
    ("taylor-rz", "in.taylor-rz", {}, "TAYLOR"),
    ("contact", "in.rings", {"t_end": 2.0e-6}, "RINGS"),
    ("contact", "in.projectile", {"t_end": 1.0e-6}, "PROJECTILE"),
    ("plate-impact", "in.plate_impact", {"t_end": 2.0e-7}, None),
    ("hypervelocity", "in.hypervelocity", {"layers": 4, "rplate": 12.0e-3, "nmax": 20}, None),
    # these run to t_end, not to rest: the step cap ends them at the same step 50
    ("taylor-steel", "in.taylor-steel-rz", {"across": 4, "nsteps": 50}, "TAYLOR"),
    ("taylor-steel", "in.taylor-steel-3d", {"across": 2, "nsteps": 50}, "TAYLOR"),
]


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """A copy of examples/ and potentials/ (the inputs name ../../potentials/...)."""
    root = tmp_path_factory.mktemp("examples_at_rest")
    shutil.copytree(os.path.join(REPO, "examples"), root / "examples",
                    ignore=shutil.ignore_patterns("dump.*", "log.*", "*.png"))
    shutil.copytree(os.path.join(REPO, "potentials"), root / "potentials")
    return root


@pytest.mark.parametrize("folder,name,variables,tag", CASES, ids=[c[1] for c in CASES])
def test_example_runs_at_speed_zero(tree, folder, name, variables, tag):
    cwd = tree / "examples" / folder
    out = run_lmp(name, dict(variables, speed=0.0), workdir=cwd).output
    assert "Divide by 0" not in out and "ERROR" not in out
    if tag is None:
        return
    line = [l for l in out.splitlines() if l.startswith(tag + " ")][-1]
    values = dict(zip(line.split()[1::2], line.split()[2::2]))
    for key in ("keratio", "ke_ratio", "balance", "py_change", "v_left", "v_rod"):
        if key in values:
            assert float(values[key]) == 0.0, (key, line)
    if tag == "TAYLOR":
        # at rest the bar stops at the first check of fix halt (step 50): ratios of 0
        assert values["steps"] == "50"


@pytest.mark.parametrize("folder,name,variables,tag", [c for c in CASES if c[3]],
                         ids=[c[1] for c in CASES if c[3]])
def test_reference_energy_is_the_impact_energy_at_the_default_speed(tree, folder, name,
                                                                     variables, tag):
    """The ratios divide by v_eref = ternary(v_ke0>0.0,v_ke0,...): at the default speed
    the example, run for one step in this process, has v_eref equal to the impact's
    kinetic energy, computed here as 1/2 M v^2 from the masses and velocities LAMMPS
    holds at the start."""
    import numpy as np

    import sphexlo

    cwd = tree / "examples" / folder
    args = ["-log", "none", "-screen", "none", "-nocite"]
    for key, value in dict(variables, nsteps=1, t_end=1.0e-12).items():
        args += ["-var", key, str(value)]
    here = os.getcwd()
    os.chdir(cwd)
    lmp = sphexlo.lammps(cmdargs=args)
    try:
        kinetic = []

        def start_energy():
            n = lmp.extract_setting("nlocal")
            v = lmp.numpy.extract_atom("v")[:n]
            rmass = lmp.numpy.extract_atom("rmass")
            if rmass is not None:
                mass = rmass[:n]
            else:
                mass = lmp.numpy.extract_atom("mass")[lmp.numpy.extract_atom("type")[:n]]
            kinetic.append(0.5 * float(np.sum(mass * np.sum(v * v, axis=1))))

        text = open(name).read()
        # the energy of the atoms just before the first run, then the whole input
        head, run_and_rest = text.split("\nrun ", 1) if "\nrun " in text else (text, "")
        lmp.commands_string(head)
        start_energy()
        lmp.commands_string("run " + run_and_rest)
        assert kinetic[0] > 0.0
        assert lmp.extract_variable("eref") == pytest.approx(kinetic[0], rel=1e-10)
        assert lmp.extract_variable("ke0") == pytest.approx(kinetic[0], rel=1e-10)
    finally:
        lmp.close()
        os.chdir(here)
