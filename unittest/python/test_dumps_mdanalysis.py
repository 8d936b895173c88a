"""Every example's dump opens in MDAnalysis (issue 23, item 15): the LAMMPSDUMP reader
needs the three coordinates x y z, so the 2-D and axisymmetric examples write z (0)
too. Each example runs 10 steps here."""

import os

import pytest

from conftest import REPO
from sphexlo.launch import run_lmp

EXAMPLES = [("taylor-rz", "in.taylor-rz", {}), ("taylor-steel", "in.taylor-steel-rz", {"across": 8}),
            ("contact", "in.projectile", {}), ("contact", "in.rings", {}),
            ("taylor-2d", "in.taylor2d", {}), ("taylor-3d", "in.taylor3d", {})]


@pytest.mark.parametrize("folder, script, variables", EXAMPLES, ids=[e[1] for e in EXAMPLES])
def test_example_dump_opens_in_mdanalysis(tmp_path, folder, script, variables):
    import MDAnalysis as mda

    dump = tmp_path / "dump.example"
    run_lmp(os.path.join(REPO, "examples", folder, script), {"dumpfile": dump, "nsteps": 10, **variables}, workdir=os.path.join(REPO, "examples", folder))
    universe = mda.Universe(str(dump), format="LAMMPSDUMP")
    assert universe.atoms.n_atoms > 0
    assert universe.trajectory.n_frames >= 1
