"""Parallel consistency and restart round trips.

Both compare whole per-atom states (positions, velocities, density, energy, the six
deviatoric stress components, plastic strain) after a plastic collision of two Armco
iron blocks at 200 m/s, which exercises migration, re-neighbouring, adaptive time
steps and the radial return."""

import os

import numpy as np
import pytest

from conftest import IRON
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp
from scenes import two_blocks


STATE = "id f_site[1] f_site[2] f_site[3] x y z vx vy vz f_int[1] f_int[2] f_int[3] f_int[4] f_int[5] f_int[6] f_int[7] f_int[8] f_int[9]"
COLUMNS = STATE.split()[4:]


def by_site(snapshot):
    """Reorder a snapshot by initial lattice site."""
    order = np.lexsort((snapshot["f_site[3]"], snapshot["f_site[2]"], snapshot["f_site[1]"]))
    return {name: values[order] for name, values in snapshot.items()}


def dump_command(path):
    return (f"dump d all custom 1 {path} {STATE}\n"
            "dump_modify d sort id format float %.17g\n"
            "run 0\n"
            "undump d\n")


# every viscosity model: those that reconstruct the velocity carry the velocity gradient
# of the last step in the state, to ghosts and through restarts; and the scheme of the
# 3-D examples, whose gradient correction K of the ghosts comes by forward communication
VISCOSITIES = ["monaghan", "limited", "balsara", "limited correction conservative"]


def scene(viscosity):
    return two_blocks(f"viscosity {viscosity}")


def max_relative_difference(a, b):
    """Largest difference of each column relative to that column's magnitude."""
    worst = 0.0
    for name in COLUMNS:
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        if scale > 0.0:
            worst = max(worst, np.abs(a[name] - b[name]).max() / scale)
    return worst


@pytest.mark.parametrize("viscosity", VISCOSITIES)
def test_one_and_two_ranks_agree(tmp_path, viscosity):
    """The same 200-step run on 1 and 2 MPI ranks: only the order of floating-point
    sums differs, so states agree to round-off growth. Bound 1e-10 relative."""
    script = tmp_path / "in.ranks"
    script.write_text(scene(viscosity) + "run 200\n" + dump_command("${out}"))
    run_lmp(str(script), {"out": tmp_path / "one.dump"}, workdir=tmp_path)
    run_lmp(str(script), {"out": tmp_path / "two.dump"}, workdir=tmp_path, nprocs=2)
    one = by_site(read_dump(tmp_path / "one.dump", packed=False))
    two = by_site(read_dump(tmp_path / "two.dump", packed=False))
    assert len(one["id"]) == len(two["id"]) == 720
    diff = max_relative_difference(one, two)
    print(f"{viscosity} 1 vs 2 ranks: max relative difference {diff:.3e}")
    assert diff < 1e-10
    assert one["f_int[9]"].max() > 0.0, "the test should exercise plasticity"


@pytest.mark.parametrize("viscosity", VISCOSITIES)
@pytest.mark.parametrize("nprocs", [1, 2])
def test_restart_continues_the_run(tmp_path, nprocs, viscosity):
    """200 steps in one go against 100 steps, write_restart, a new LAMMPS process that
    reads the restart file and runs 100 more steps. The stored rates make the
    continuation exact up to re-ordered sums after re-neighbouring: bound 1e-10."""
    cont = tmp_path / "in.continuous"
    cont.write_text(scene(viscosity) + "run 200\n" + dump_command("continuous.dump"))
    first = tmp_path / "in.first"
    first.write_text(scene(viscosity) + "run 100\nwrite_restart half.restart\n")
    second = tmp_path / "in.second"
    second.write_text(f"""
read_restart    half.restart
neighbor        2.0e-4 bin
pair_style      sph/exlo 1.2e-3 viscosity {viscosity}
pair_coeff      * * {IRON} ArmcoIron
fix             int all sph/exlo cfl 0.3
fix             site all store/state 0 x y z
run             100
""" + dump_command("split.dump"))
    for script in (cont, first, second):
        run_lmp(str(script), workdir=tmp_path, nprocs=nprocs)
    a = read_dump(tmp_path / "continuous.dump", packed=False)
    b = read_dump(tmp_path / "split.dump", packed=False)
    diff = max_relative_difference(a, b)
    print(f"{viscosity} restart on {nprocs} rank(s): max relative difference {diff:.3e}")
    assert diff < 1e-10


def test_consecutive_runs_equal_one_run(tmp_path):
    """'run 100' twice equals 'run 200': the setup of the second run must not change
    the stored rates or the adaptive time step (it does re-build and re-order the
    neighbour lists, so sums are re-ordered: bound 1e-10 as above)."""
    a_script = tmp_path / "in.a"
    a_script.write_text(scene("monaghan") + "run 200\n" + dump_command("a.dump"))
    b_script = tmp_path / "in.b"
    b_script.write_text(scene("monaghan") + "run 100\nrun 100\n" + dump_command("b.dump"))
    run_lmp(str(a_script), workdir=tmp_path)
    run_lmp(str(b_script), workdir=tmp_path)
    diff = max_relative_difference(read_dump(tmp_path / "a.dump", packed=False), read_dump(tmp_path / "b.dump", packed=False))
    assert diff < 1e-10


def test_velocity_changed_between_runs_is_honoured(tmp_path):
    """'run 0' followed by a velocity command must behave like setting the velocity
    first: stored rates of atoms whose velocity changed are taken afresh."""
    base = scene("monaghan").replace("velocity        b set -200.0 0 0 units box\n", "")
    a_script = tmp_path / "in.a"
    a_script.write_text(base + "velocity b set -200.0 0 0 units box\nrun 100\n" + dump_command("a.dump"))
    b_script = tmp_path / "in.b"
    b_script.write_text(base + "run 0\nvelocity b set -200.0 0 0 units box\nrun 100\n" + dump_command("b.dump"))
    run_lmp(str(a_script), workdir=tmp_path)
    run_lmp(str(b_script), workdir=tmp_path)
    diff = max_relative_difference(read_dump(tmp_path / "a.dump", packed=False), read_dump(tmp_path / "b.dump", packed=False))
    assert diff < 1e-10
