"""The impact-face measure of the 3-D Taylor bars (compute sph/exlo/footprint and
sphexlo.taylor.face_outline): the undeformed bar of a cubic lattice read within 1 %
of its diameter, where the earlier measure (twice the largest radius + dx) reads 2.8
to 7.7 % too large; the compute and the Python function agree; bad input is refused."""

import os

import numpy as np
import pytest

from sphexlo import taylor
from sphexlo.dumps import read_dump

from conftest import REPO
from sphexlo.launch import run_lmp

STEEL = os.path.join(REPO, "examples", "taylor-steel", "in.taylor-steel-3d")


def lattice_section(radius, across):
    """Sites of a simple cubic lattice at (i + 1/2) dx inside a circle, as create_atoms
    fills the bar region of the examples."""
    dx = radius / across
    k = (np.arange(-across - 2, across + 2) + 0.5) * dx
    u, v = np.meshgrid(k, k)
    inside = u * u + v * v <= radius * radius * (1 + 1e-12)
    return u[inside], v[inside], dx


@pytest.mark.parametrize("across", [4, 8, 16])
def test_undeformed_section_within_one_percent(across):
    u, v, dx = lattice_section(1.0, across)
    diameter = 2.0 * np.median(taylor.face_outline(u, v, dx))
    assert diameter == pytest.approx(2.0, rel=0.01)
    earlier = 2.0 * np.hypot(u, v).max() + dx
    assert earlier / 2.0 - 1.0 > 0.025    # the bias the measure removes


@pytest.mark.parametrize("across", [4, 8])
def test_compute_reads_the_undeformed_bar(tmp_path, across):
    """The steel bar of examples/taylor-steel (radius 3.2 mm) with no step run: the TAYLOR
    line's diameter within 1 % of 6.4 mm, rmax with its old bias, and the Python measure
    of the dump equal to the compute's to the dump's 8 digits."""
    dump = tmp_path / "bar.dump"
    out = run_lmp(STEEL, {"across": across, "t_end": 0, "nsteps": 0, "dumpfile": dump}, workdir=os.path.dirname(STEEL)).output
    line = [l for l in out.splitlines() if l.startswith("TAYLOR ")][-1].split()
    values = dict(zip(line[1::2], map(float, line[2::2])))
    assert values["diameter_mm"] == pytest.approx(6.4, rel=0.01)
    assert values["rmax_mm"] > 6.4 * 1.025
    positions = read_dump(str(dump))["x"]
    result = taylor.metrics(positions, 3.2e-3 / across)
    assert result["footprint"] * 1e3 == pytest.approx(values["diameter_mm"], abs=1e-3)
    assert result["rmax"] * 1e3 == pytest.approx(values["rmax_mm"], abs=1e-3)


@pytest.mark.parametrize("args, message", [
    ("q 0.0 1.0e-3", "axis must be x, y or z, got q"),
    ("z 0.0 -1.0", "spacing must be > 0, got -1.0"),
    ("z 0.0 1.0e-3 rays 2", "rays must be >= 8, got 2"),
    ("z 0.0 1.0e-3 layer 0", "layer must be > 0, got 0"),
    ("z 0.0 1.0e-3 colour red", "unknown keyword colour"),
])
def test_bad_arguments(lmp, args, message):
    lmp.commands_string("units si\nregion b block 0 1 0 1 0 1\ncreate_box 1 b")
    with pytest.raises(Exception, match=message):
        lmp.command(f"compute f all sph/exlo/footprint {args}")
