"""Restarts and data files of a deformed body continue (issue 23, items 1-3).

The Taylor bar of examples/taylor-3d (refine 1, 2400 particles) is run for 800 steps
with a restart file every 100 steps. By step 700 the particles near the wall are
0.77 dx apart while every particle keeps its mass rho0 dx^3: a mass check that
measured that spacing stopped the continued run. The check now keeps the particle
volumes of the reference configuration in the restart record of the fix, and a body
read from a data file with a deformed state is not measured. A restart read with a
fix ID other than the original one would drop the SPH state: that is an error naming
both IDs."""

import os

import numpy as np
import pytest

from conftest import REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

EXAMPLE = os.path.join(REPO, "examples", "taylor-3d", "in.taylor3d")
IRON = os.path.join(REPO, "potentials", "iron.sphexlo")
STATE = ("id x y z vx vy vz f_{fix}[1] f_{fix}[2] f_{fix}[3] f_{fix}[4] f_{fix}[5] f_{fix}[6] "
         "f_{fix}[7] f_{fix}[8] f_{fix}[9]")
STEPS = 800


def final_dump(fix="int"):
    return (f"write_dump all custom ${{out}} {STATE.format(fix=fix)} modify sort id "
            "format float %.17g\n")


def example_until_run(extra=""):
    """The example's set-up (everything before its run command), with its paths made
    absolute."""
    text = open(EXAMPLE).read().replace("../../potentials/iron.sphexlo", IRON)
    return text[: text.index("# stop once the bar")] + extra


def continuation(fix="int"):
    return f"""
read_restart    ${{restart}}
neighbor        2.0e-4 bin
neigh_modify    every 1 delay 0 check yes
pair_style      sph/exlo 1.5e-3 viscosity limited alpha 1.0 beta 1.0
pair_coeff      * * {IRON} ArmcoIron
fix             {fix} all sph/exlo cfl 0.3
fix             anvil all wall/sph/exlo zlo 0.0 friction 0.0
run             {STEPS} upto
""" + final_dump(fix)


def max_relative_difference(a, b):
    """Largest difference of each column relative to that column's magnitude."""
    worst = 0.0
    for name in a:
        if name == "id":
            continue
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        if scale > 0.0:
            worst = max(worst, np.abs(a[name] - b[name]).max() / scale)
    return worst


@pytest.fixture(scope="module")
def taylor_run(tmp_path_factory):
    """The uninterrupted run, with restart files every 100 steps."""
    path = tmp_path_factory.mktemp("taylor")
    script = path / "in.full"
    script.write_text(example_until_run(f"restart 100 r.*.restart\nrun {STEPS}\n") + final_dump())
    run_lmp(str(script), {"out": "full.dump"}, workdir=path)
    return path


@pytest.mark.parametrize("step", [400, 700])
def test_restart_of_the_deformed_taylor_bar_continues(taylor_run, step):
    """Continue from r.<step> to step 800: the same state as the uninterrupted run to
    1e-10 relative (re-neighbouring at the set-up re-orders the sums, as two
    consecutive run commands in one process do)."""
    script = taylor_run / "in.continue"
    script.write_text(continuation())
    out = f"split{step}.dump"
    run_lmp(str(script), {"restart": f"r.{step}.restart", "out": out}, workdir=taylor_run)
    diff = max_relative_difference(read_dump(taylor_run / "full.dump", packed=False), read_dump(taylor_run / out, packed=False))
    print(f"restart at step {step}: max relative difference {diff:.3e} at step {STEPS}")
    assert read_dump(taylor_run / out, packed=False)["f_int[9]"].max() > 0.5, "the bar should be deformed"
    assert diff < 1e-10


def test_restart_with_another_fix_id_is_an_error(taylor_run):
    script = taylor_run / "in.other_id"
    script.write_text(continuation(fix="int2"))
    with pytest.raises(RuntimeError) as info:
        run_lmp(str(script), {"restart": "r.700.restart", "out": "x.dump"}, workdir=taylor_run)
    message = str(info.value)
    assert "holds the SPH state" in message
    assert "of fix ID int, but this fix has ID int2" in message


def test_mass_changed_after_the_restart_is_still_checked(taylor_run):
    """The reference volumes come from the restart record: a mass command after
    read_restart is checked against them, not against the deformed spacing."""
    script = taylor_run / "in.mass"
    script.write_text(continuation().replace("neighbor ", "mass 1 2.5e-5\nneighbor ", 1))
    with pytest.raises(RuntimeError) as info:
        run_lmp(str(script), {"restart": "r.700.restart", "out": "x.dump"}, workdir=taylor_run)
    message = str(info.value)
    assert "the mass of atom type 1 is 2.5e-05" in message
    # the reference spacing, not the deformed one
    assert "nearest-neighbour distance 0.001," in message


PROPERTIES = ("fix props all property/atom d_sph_rho d_sph_e d_sph_sxx d_sph_syy d_sph_szz "
              "d_sph_sxy d_sph_sxz d_sph_syz d_sph_epsp d_sph_damage")


def test_data_file_of_the_deformed_taylor_bar_continues(tmp_path):
    """write_data at step 700 with the d_sph_* properties, read_data in a new process:
    the run continues (no mass error from the deformed spacing) with the stored state."""
    first = tmp_path / "in.first"
    text = example_until_run("run 700\nwrite_data state.data\n" + final_dump())
    text = text.replace("create_box      1 box\n", "create_box      1 box\n" + PROPERTIES + "\n")
    first.write_text(text)
    run_lmp(str(first), {"out": "before.dump"}, workdir=tmp_path)
    second = tmp_path / "in.second"
    second.write_text(f"""
{PROPERTIES}
units           si
boundary        s s s
atom_style      atomic
atom_modify     map array
read_data       state.data fix props NULL props
neighbor        2.0e-4 bin
neigh_modify    every 1 delay 0 check yes
pair_style      sph/exlo 1.5e-3 viscosity limited alpha 1.0 beta 1.0
pair_coeff      * * {IRON} ArmcoIron
fix             int all sph/exlo cfl 0.3
fix             anvil all wall/sph/exlo zlo 0.0 friction 0.0
run             0
""" + final_dump() + "run 20\n")
    out = run_lmp(str(second), {"out": "after.dump"}, workdir=tmp_path).output
    assert "masses of atom type 1 not checked" in out
    before, after = read_dump(tmp_path / "before.dump", packed=False), read_dump(tmp_path / "after.dump", packed=False)
    assert before["f_int[9]"].max() > 0.5
    for name in ("x", "z", "f_int[1]", "f_int[2]", "f_int[3]", "f_int[9]"):
        np.testing.assert_allclose(after[name], before[name], rtol=1e-12, atol=1e-9)
