"""Smoke test of examples/hypervelocity: the scene runs, coarse and short, with no NaN."""

import os

import numpy as np

from conftest import REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

EXAMPLE = os.path.join(REPO, "examples", "hypervelocity", "in.hypervelocity")


def test_hypervelocity_scene_runs_without_nan(tmp_path):
    """The example input at 4 particle layers through the plate, with a 12 mm plate
    radius and 300 steps (2.6 us of the 8 us of the example; the sphere has passed
    through the plate). Pass conditions: the run ends without an error (the guards of
    fix sph/exlo stop it on any NaN, Inf or non-positive density), every dumped value
    is finite, total energy is conserved within 1e-4 (measured +4.4e-6), the spall model
    has failed material (measured 90 % of the particles) and the projectile is still
    moving into the plate at more than half the impact speed on average (measured
    4614 m/s)."""
    text = open(EXAMPLE).read().replace("../../potentials/",
                                        os.path.join(REPO, "potentials") + os.sep)
    script = tmp_path / "in.hypervelocity"
    script.write_text(text)
    out = run_lmp(str(script), {"layers": 4, "rplate": 12.0e-3, "nmax": 300,
                             "dumpfile": tmp_path / "dump.hv"}, workdir=tmp_path).output
    rows = [list(map(float, line.split())) for line in out.splitlines()
            if len(line.split()) == 9 and line.split()[0].isdigit()]
    rows = np.array(rows)
    assert rows[-1, 0] == 300
    energy = rows[:, 5]
    frame = read_dump(tmp_path / "dump.hv", packed=False)
    failed = frame["damage"].mean()
    vz = frame["vz"][frame["type"] == 1].mean()
    print(f"{len(frame['x'])} particles, energy drift {energy[-1] / energy[0] - 1:+.1e}, "
          f"failed fraction {failed:.3f}, projectile mean vz {vz:.0f} m/s")
    assert all(np.all(np.isfinite(v)) for v in frame.values())
    assert abs(energy[-1] / energy[0] - 1.0) < 1.0e-4
    assert failed > 0.05
    assert vz < -0.5 * 6180.0
