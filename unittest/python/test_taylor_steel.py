"""examples/taylor-steel: the DynELA Taylor benchmark (42CrMo4 steel, Johnson-Cook with
heat_fraction). Its material constants follow from E and nu, its inputs place a bar of
the benchmark's length and report the initial length, and the first steps of both
inputs run; the full runs are in examples/taylor-steel/README.md."""

import os
import re

import pytest

from conftest import REPO
from sphexlo.launch import run_lmp

EXAMPLE = os.path.join(REPO, "examples", "taylor-steel")
STEEL = os.path.join(EXAMPLE, "steel.sphexlo")


def taylor_line(out):
    line = [l for l in out.splitlines() if l.startswith("TAYLOR ")][-1]
    words = line.split()
    return {k: float(v) for k, v in zip(words[1::2], words[2::2])}


def steel_keys():
    """Key/value pairs of the eos and strength lines of the block Steel42CrMo4 (the file
    also holds Steel42CrMo4-athermal)."""
    text = re.sub(r"#.*", "", open(STEEL).read())
    keys = {}
    block = None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["material"]:
            block = words[1]
        if block != "Steel42CrMo4":
            continue
        if words and words[0] in ("density", "eos", "strength"):
            if words[0] == "density":
                keys["density"] = float(words[1])
            else:
                keys.update({k: float(v) for k, v in zip(words[2::2], words[3::2])})
    return keys


def test_steel_constants_follow_from_young_and_poisson():
    """DynELA's E = 206 GPa, nu = 0.3: K = E/(3(1-2nu)) = rho0 c0^2, G = E/(2(1+nu))."""
    k = steel_keys()
    E, nu = 206.0e9, 0.3
    assert k["density"] == 7830.0
    assert k["density"] * k["c0"] ** 2 == pytest.approx(E / (3.0 * (1.0 - 2.0 * nu)), rel=1e-6)
    assert k["shear"] == pytest.approx(E / (2.0 * (1.0 + nu)), rel=1e-6)
    assert (k["A"], k["B"], k["n"], k["C"], k["m"]) == (806.0e6, 614.0e6, 0.168, 0.0089, 1.1)
    assert k["tmelt"] - k["troom"] == pytest.approx(1520.0)
    assert (k["cv"], k["heat_fraction"], k["edot0"]) == (460.0, 0.9, 1.0)


@pytest.mark.parametrize("name,across,particles,length0", [
    ("in.taylor-steel-rz", 8, 8 * 81, 32.4),
    # 40.5 layers of 0.8 mm: the tie goes to the longer bar
    ("in.taylor-steel-3d", 4, 2132, 32.8),
])
def test_first_steps_of_the_impact(tmp_path, name, across, particles, length0):
    """80 steps at 287 m/s: the bar of the stated initial length is on the wall, shorter
    by the distance its top has moved, wider at the impact face, and its energy balance
    closes."""
    out = run_lmp(os.path.join(EXAMPLE, name), {"across": across, "nsteps": 80, "dumpfile": tmp_path / "dump"}, workdir=EXAMPLE).output
    assert f"TAYLOR-STEEL initial length {length0:.3f} mm" in out
    v = taylor_line(out)
    assert v["length0_mm"] == pytest.approx(length0)
    assert v["particles"] == particles and v["steps"] == 80
    assert v["liftoff_mm"] == 0.0 and v["reflected"] == 0
    # before the elastic wave reaches the top (5.4 us) the top moves at the impact speed
    shortening = 287.0 * v["time_us"] * 1e-3
    assert v["time_us"] < 5.0
    assert length0 - v["length_mm"] == pytest.approx(shortening, rel=0.02)
    assert v["diameter_mm"] > 6.4
    assert abs(v["balance"]) < 2e-3
    assert 0.0 < v["epsp_max"] < 1.0 and v["tmax_C"] > 20.0


def test_bad_heat_fraction_names_the_file_and_line(tmp_path):
    """heat_fraction outside (0,1] stops pair_coeff with the material error."""
    lines = open(STEEL).read().splitlines()
    line = [n for n, l in enumerate(lines) if l.split()[:1] == ["strength"]][0]
    lines[line] = lines[line].replace("heat_fraction 0.9", "heat_fraction 1.5")
    text = "\n".join(lines) + "\n"
    (tmp_path / "steel.sphexlo").write_text(text)
    script = open(os.path.join(EXAMPLE, "in.taylor-steel-rz")).read()
    (tmp_path / "in.steel").write_text(script.split("fix             int")[0] + "run 0\n")
    with pytest.raises(RuntimeError) as err:
        run_lmp(str(tmp_path / "in.steel"), {"across": 2}, workdir=tmp_path)
    assert f"steel.sphexlo:{line + 1}: material Steel42CrMo4: strength johnson-cook " \
           "heat_fraction must be in (0,1], got 1.5" in str(err.value)
