"""A contact wall never pulls, and a body resting on it keeps its energy (issue 23,
item 6).

The images of fix wall/sph/exlo make the material and its reflection one symmetric
body. The force on i from the image of j and the force on j from the image of i are the
two halves of one pair of that body, and a contact wall now forms both or neither: the
pair is formed when the wall holds both particles (normal compression, or moving
towards the wall; sph_exlo_mirror.h). The earlier rule read only the particle being
mirrored and kept one half without the other: the Taylor bar of examples/taylor-3d at
1 mm/s then ended with an energy balance of +458 % (refine 1; +209 % at refine 0.5) and
a wall load down to -5.8 N against 1.5 N at the start. Now +0.38 % and +0.26 %, and the
load is never negative; the Taylor run at 221 m/s is unchanged (footprint 15.710 mm
against 15.711 mm).

Rules measured beside it (refine 1, 1 mm/s unless noted; the closest approach of two
particles of the Taylor bar at 221 m/s, 0.10 h with the rule above):
* formed unless its normal force pulls: +0.47 %, never pulling, but the compressed
  face closes up to 0.03 h and the footprint moves to 15.87 mm;
* formed when both are in compression, else when it pushes: +0.50 %, a load down to
  -0.1 % of the first, the same closing-up (0.03 h);
* formed when both are in compression, else when both are held and it pushes: +0.38 %,
  never pulling, also at 221 m/s, but a closing-up to 0.06 h and a footprint of 15.92 mm;
* formed when both are in compression only: 680 particles put back at 221 m/s;
* formed when either particle is held: +7.6 % and a load down to -2.1 N."""

import os
import re

import pytest

from conftest import REPO
from sphexlo.launch import print_values, run_lmp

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
    return print_values(out, "TAYLOR")


@pytest.mark.parametrize("speed, refine", [
    (0.001, 1), (0.001, 0.5), (0.1, 0.5),
    pytest.param(221.0, 0.5, marks=pytest.mark.xfail(
        strict=True, reason="not reached: at 221 m/s the wall load is negative at 7 of the "
        "first 30 steps, down to -25 % of its peak (step 18): particles in normal tension that "
        "still approach the wall are held, and pull. Holding them only while their pair pushes "
        "removes this, but the compressed face then closes up to 0.06 h (module docstring)"))])
def test_taylor_bar_on_a_contact_wall_keeps_its_energy_and_is_never_pulled(tmp_path, speed, refine):
    """Energy balance within 0.5 % of the impact's kinetic energy (the bound of the
    Taylor runs) at every speed, down to 1 mm/s where the bar barely compresses and any
    work of the wall shows (measured +0.38 % at refine 1, +0.26 % at refine 0.5). The wall
    load is never negative (fix halt stops the run otherwise)."""
    values = taylor_never_pulling(tmp_path, speed, refine)
    print(values)
    assert abs(values["balance"]) < 0.005
    assert values["reflected"] == 0


def test_taylor_impact_keeps_its_energy_on_a_contact_wall(tmp_path):
    """The impact at 221 m/s (refine 0.5) without the load guard: energy balance within
    0.5 % (measured +0.05 %) and no particle put back."""
    out = run_lmp(os.path.join(EXAMPLE, "in.taylor3d"), {"refine": 0.5, "dumpfile": tmp_path / "d"},
                  workdir=EXAMPLE).output
    values = print_values(out, "TAYLOR")
    assert abs(values["balance"]) < 0.005
    assert values["reflected"] == 0
