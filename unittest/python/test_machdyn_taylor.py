"""The MACHDYN peer input of the speed-accuracy benchmark (examples/taylor-3d/in.taylor3d.machdyn).

The benchmark compares sph/exlo with LAMMPS's smd/ulsph and smd/tlsph on the Taylor
impact, modelling the rigid wall as the collision with a mirror bar. These checks make
sure that input keeps running with the lammps wheel and sets up the case it claims to.
"""

import os

import pytest

from conftest import REPO
from sphexlo.launch import run_lmp

MACHDYN = os.path.join(REPO, "examples", "taylor-3d", "in.taylor3d.machdyn")


def taylor_line(out):
    line = [l for l in out.splitlines() if l.startswith("TAYLOR")][-1].split()
    return dict(zip(line[1::2], map(float, line[2::2])))


@pytest.mark.parametrize("method,steps", [("ulsph", 30), ("tlsph", 60)])
def test_mirror_bar_top_moves_rigidly_until_the_wave_arrives(tmp_path, method, steps):
    """Refine 1 (2 x 2400 particles), the first 2.1 us of the impact. The free end of
    the upper bar keeps the impact speed until the elastic precursor from the symmetry
    plane reaches it, after (30 mm - 2h) / c_L = 27.6 mm / 5173 m/s = 5.3 us. So the bar
    length must be 30 mm - 221 m/s * t exactly (tolerance 1 um: the measured time is the
    sum of the adaptive steps, which this also checks), no particle of the upper bar may
    have crossed the plane, and the bar must have lost kinetic energy (the wave front
    has stopped part of it) but not more than the part behind the front: the front moves
    at c_L and the kernel spreads it over 2h = 2.4 mm, so at most (c_L t + 2h) / 30 mm
    of the bar is slowed."""
    out = run_lmp(MACHDYN, {"method": method, "refine": 1, "nsteps": steps}, workdir=tmp_path).output
    v = taylor_line(out)
    t = v["time_us"] * 1e-6
    assert v["particles"] == 2400 and v["simulated"] == 4800
    assert 1.0e-6 < t < 4.0e-6
    assert v["length_mm"] == pytest.approx(30.0 - 221.0e3 * t, abs=1.0e-3)
    assert v["below_plane"] == 0
    slowed = (5173.0 * t + 2.4e-3) / 30.0e-3
    assert 1.0 - slowed < v["keratio"] < 0.999
