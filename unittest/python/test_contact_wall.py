"""A contact wall pushes but never pulls, and a body resting on it keeps its energy.

The wall of fix wall/sph/exlo is made of mirror images. With the images the material and
its reflection form one symmetric body; a fixed wall then does no work, and the energy
balance of the real half must stay at zero up to the time-integration error. A contact
wall forms no mirror pair whose normal force would draw a particle towards it
(sph_exlo_mirror.h). Before that rule was a pair rule, the image of a particle was
dropped on the stress of that particle alone: one half of a pair of the symmetric body
acted and the other did not, a particle was pulled while it approached the wall, and
the Taylor bar of examples/taylor-3d at 1 mm/s ended with an energy balance of +112 %
(refine 1) and a negative wall load."""

import os
import re

import pytest

from conftest import REPO, run_lmp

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
    out = run_lmp(str(script), variables={"speed": speed, "refine": refine,
                                          "dumpfile": tmp_path / "dump.taylor3d"}, cwd=EXAMPLE)
    line = next(line for line in out.splitlines() if line.startswith("TAYLOR "))
    words = line.split()[1:]
    return {key: float(value) for key, value in zip(words[::2], words[1::2])}


@pytest.mark.parametrize("speed, refine", [(0.001, 1), (0.001, 0.5), (0.1, 0.5), (221.0, 0.5)])
def test_taylor_bar_on_a_contact_wall_keeps_its_energy_and_is_never_pulled(tmp_path, speed, refine):
    """Energy balance within 0.5 % of the impact's kinetic energy (the bound of the
    Taylor runs) at every speed, down to 1 mm/s where the bar barely compresses and any
    work of the wall shows; measured +0.25 % at 1 and 100 mm/s (refine 0.5) and +0.02 % at
    221 m/s. The wall load is never negative (fix halt stops the run otherwise)."""
    values = taylor_never_pulling(tmp_path, speed, refine)
    print(values)
    assert abs(values["balance"]) < 0.005
    assert values["reflected"] == 0
