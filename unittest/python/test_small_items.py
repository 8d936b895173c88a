"""Small silent failures of issue 23 (item 16): each used to pass without a word or with
the wrong message."""

import os
import subprocess
import sys

import pytest

import sphexlo

from conftest import IRON, REPO
from sphexlo.launch import run_lmp

BLOCK = ["units si", "boundary s s s", "atom_style atomic", "lattice sc 1.0e-3",
         "region box block 0 5 0 5 0 5", "create_box 1 box", "create_atoms 1 box",
         "mass 1 7.85e-6", "neighbor 2.0e-4 bin", "pair_style sph/exlo 1.2e-3",
         f"pair_coeff * * {IRON} ArmcoIron"]


def error_of(lmp, commands):
    with pytest.raises(Exception) as info:
        for command in commands:
            lmp.command(command)
    return str(info.value)


def test_fix_on_an_empty_group_is_an_error(lmp):
    text = error_of(lmp, BLOCK + ["group empty region box", "group empty clear",
                                  "fix int empty sph/exlo cfl 0.3", "run 1"])
    assert "fix sph/exlo: group empty holds none of the 216 atoms: nothing would be integrated" in text


def test_particle_a_hundredth_of_a_spacing_from_another_is_an_error(lmp):
    text = error_of(lmp, BLOCK + ["create_atoms 1 single 2.01 2.0 2.0",
                                  "fix int all sph/exlo cfl 0.3", "run 0"])
    assert "are 1e-05 apart" in text and "closer than 0.05 h = 6e-05" in text


def test_wall_reflections_are_not_taken_for_moved_atoms(tmp_path):
    """A contact wall puts back particles that crossed it in end_of_step, after the
    corrector recorded their position; the next run (or a restart) took that for
    displace_atoms or set and replaced their rates. The slip-no Taylor bar reflects
    particles from step 294 on; a restart written at every step from 290 to 300 and
    read again must not warn."""
    text = open(os.path.join(REPO, "examples", "taylor-3d", "in.taylor3d")).read()
    text = text.replace("../../potentials/iron.sphexlo", IRON)
    text = text.replace("wall/sph/exlo zlo 0.0", "wall/sph/exlo zlo 0.0 slip no")
    # h = 1.2 dx, the smoothing length of earlier versions, whose slip-no foot crosses
    # the wall (with the example's 1.5 dx it stays in front of it)
    text = text.replace("variable        hfac   index 1.5", "variable        hfac   index 1.2")
    head = text[: text.index("# stop once the bar")]
    script = tmp_path / "in.reflect"
    script.write_text(head + "run 290\nrestart 1 r.*.restart\nrun 10\n")
    out = run_lmp(str(script), workdir=tmp_path).output
    assert "were reflected" in out
    assert "atoms moved since the last run" not in out
    second = tmp_path / "in.second"
    for step in range(291, 301):
        second.write_text(f"""read_restart r.{step}.restart
pair_style      sph/exlo 1.2e-3 viscosity limited alpha 1.0 beta 1.0
pair_coeff      * * {IRON} ArmcoIron
fix             int all sph/exlo cfl 0.3
fix             anvil all wall/sph/exlo zlo 0.0 slip no
run             0
""")
        out = run_lmp(str(second), workdir=tmp_path).output
        assert "atoms moved since the last run" not in out, f"restart at step {step}"


def test_sphexlo_run_on_an_example_folder(tmp_path):
    folder = tmp_path / "scene"
    folder.mkdir()
    (folder / "in.one").write_text("print hello\n")
    from sphexlo.run import _input_in
    assert _input_in(str(folder)) == str(folder / "in.one")
    (folder / "in.two").write_text("print hello\n")
    with pytest.raises(FileNotFoundError) as info:
        _input_in(str(folder))
    assert "2 input scripts (in.one, in.two): name one of them" in str(info.value)
    proc = subprocess.run([sys.executable, "-m", "sphexlo.cli", "run", str(folder)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "name one of them" in proc.stderr


def test_rebounded_taylor_bar_reports_no_footprint(tmp_path):
    """Item 11: at 10 m/s the bar rebounds and no particle is at the wall at the end; the
    TAYLOR line gave footprint_mm -2e23 (the maximum over an empty group)."""
    from sphexlo.launch import print_values

    example = os.path.join(REPO, "examples", "taylor-3d")
    out = run_lmp(os.path.join(example, "in.taylor3d"), {"speed": 10.0, "dumpfile": tmp_path / "dump"}, workdir=example).output
    assert "the impact face has left the wall" in out
    values = print_values(out, "TAYLOR")
    assert values["footprint_mm"] != values["footprint_mm"]    # nan
    assert values["length_mm"] > 30.0
