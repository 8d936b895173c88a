"""A contact wall must never pull, and a body resting on it must keep its energy
(issue 23, item 6): not reached, so these tests are expected to fail.

With the contact rule of sph_exlo_mirror.h (the image of a particle j is dropped when j
is in normal tension and does not approach the wall, for every pair it enters) the
Taylor bar of examples/taylor-3d at 1 mm/s ends with an energy balance of +112 %
(refine 1) and a negative wall load. The images make the material and its reflection
one symmetric body; the force on i from the image of j and the force on j from the
image of i are the two halves of one pair of that body, and the rule, which reads the
stress of one particle, keeps one half and drops the other. Measured with rules that
treat both halves alike (refine 1 unless noted):

* a pair is formed unless its normal force pulls i towards the wall: +0.47 % at 1 mm/s
  (+0.25 % at refine 0.5), the load never negative, the Taylor bar at 221 m/s +0.02 %;
  but particles of the second layer close up on each other, to 0.03 h (0.11 h with
  the present rule), and a restart of the bar stops at the coincidence guard;
* formed when both particles are in normal compression, else only if it pushes:
  +0.50 %, a load down to -0.7 % of the first, and the same closing-up (0.04 h);
* formed when either is in compression, else only if it pushes: no closing-up, but
  +1.2 % (+7.5 % at refine 0.5) and a load down to -7 % (-80 %).

A rule that keeps the pairs continuous in force (the first) conserves the energy; the
pairs it drops carry the shear of the compressed face, and the layer above loses its
support. The next step is a contact force that goes to zero smoothly (a penalty on the
gap, or the images' stress clipped to compression) instead of a switch."""

import os
import re

import pytest

from conftest import REPO
from sphexlo.launch import run_lmp

EXAMPLE = os.path.join(REPO, "examples", "taylor-3d")


def taylor_never_pulling(tmp_path, speed, refine):
    """examples/taylor-3d at `speed` and `refine`, stopped with an error at the first step
    whose wall load (f_anvil[1], compressive positive) is negative. Returns the TAYLOR
    line's values."""
    with open(os.path.join(EXAMPLE, "in.taylor3d")) as f:
        text = f.read()
    anvil = re.search(r"^fix\s+anvil .*$", text, re.M)
    assert anvil, "in.taylor3d has no fix anvil"
    guard = ("\nvariable        wall_load equal f_anvil[1]"
             "\nfix             never_pulls all halt 1 v_wall_load < 0.0 error hard message yes")
    text = text[: anvil.end()] + guard + text[anvil.end():]
    script = tmp_path / "in.taylor3d"
    script.write_text(text)
    out = run_lmp(str(script), {"speed": speed, "refine": refine,
                                "dumpfile": tmp_path / "dump.taylor3d"}, workdir=EXAMPLE).output
    line = next(line for line in out.splitlines() if line.startswith("TAYLOR "))
    words = line.split()[1:]
    return {key: float(value) for key, value in zip(words[::2], words[1::2])}


@pytest.mark.xfail(strict=True, reason="not reached: the contact rule keeps one half of a "
                   "pair of the body and its image and drops the other (module docstring)")
@pytest.mark.parametrize("speed, refine", [(0.001, 1), (0.001, 0.5), (0.1, 0.5), (221.0, 0.5)])
def test_taylor_bar_on_a_contact_wall_keeps_its_energy_and_is_never_pulled(tmp_path, speed, refine):
    """Energy balance within 0.5 % of the impact's kinetic energy (the bound of the
    Taylor runs) at every speed, down to 1 mm/s where the bar barely compresses and any
    work of the wall shows. The wall load is never negative (fix halt stops the run
    otherwise)."""
    values = taylor_never_pulling(tmp_path, speed, refine)
    print(values)
    assert abs(values["balance"]) < 0.005
    assert values["reflected"] == 0
