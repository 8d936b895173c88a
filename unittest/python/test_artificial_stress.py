"""Monaghan/Gray artificial stress (pair_style sph/exlo artificial_stress eps n)."""

import os

import numpy as np

from conftest import IRON, REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

TAYLOR2D = os.path.join(REPO, "examples", "taylor-2d", "in.taylor2d")


def taylor2d(tmp_path, name, option):
    text = open(TAYLOR2D).read().replace("../../potentials/iron.sphexlo", IRON)
    text = text.replace("artificial_stress 0.3 4", option)
    script = tmp_path / f"in.{name}"
    script.write_text(text)
    run_lmp(str(script), {"dumpfile": tmp_path / f"{name}.dump"}, workdir=tmp_path)
    return read_dump(tmp_path / f"{name}.dump", packed=False)


def test_artificial_stress_keeps_the_plane_strain_foot_on_the_wall(tmp_path):
    """2-D plane-strain Taylor impact (the example). Without artificial stress the foot
    tears into strings of particles and its centre lifts 3.4 mm off the wall (measured);
    with it (epsilon 0.3, n 4) the material stays coherent: the lowest particle within
    1 mm of the axis stays within 2 spacings of the wall, and no particle of the foot
    is separated from its nearest neighbour by more than 2 spacings."""
    dx = 0.38e-3
    d = taylor2d(tmp_path, "with", "artificial_stress 0.3 4")
    x, y = d["x"], d["y"]
    centre = np.abs(x) < 1.0e-3
    assert y[centre].min() < 2 * dx
    foot = y < 4.0e-3
    pts = np.stack([x[foot], y[foot]], axis=1)
    dist = np.sqrt(((pts[:, None, :] - pts[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(dist, np.inf)
    print(f"largest nearest-neighbour distance in the foot {dist.min(axis=1).max() / dx:.2f} dx")
    assert dist.min(axis=1).max() < 2.0 * dx


def test_artificial_stress_zero_is_off(tmp_path):
    """epsilon = 0 must be bitwise the run without the keyword."""
    base = open(TAYLOR2D).read().replace("../../potentials/iron.sphexlo", IRON)
    outs = []
    for name, option in (("none", ""), ("zero", "artificial_stress 0.0 4")):
        script = tmp_path / f"in.{name}"
        script.write_text(base.replace("artificial_stress 0.3 4", option))
        run_lmp(str(script), {"dumpfile": tmp_path / f"{name}.dump", "nsteps": 300}, workdir=tmp_path)
        outs.append(read_dump(tmp_path / f"{name}.dump", packed=False))
    for key in ("x", "y", "vx", "vy", "rho", "sxx"):
        assert np.array_equal(outs[0][key], outs[1][key]), key
