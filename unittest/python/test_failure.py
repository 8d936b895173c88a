"""Spall (failure) models: a bar pulled apart in uniaxial strain."""

import numpy as np
import pytest

from conftest import IRON
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

SPALL = """material ArmcoIronSpall
  units     si
  density   7850.0
  eos       mie-gruneisen  c0 3630.0  s 1.8  gamma 1.81
  strength  elastic-perfectly-plastic  shear 80.0e9  yield 0.6e9
  failure   {failure}
end
"""


def pulled_bar(tmp_path, name, failure, material="ArmcoIronSpall", extra=""):
    """A laterally periodic column (uniaxial strain), the halves set moving apart at
    50 m/s each: the tension at the middle, rho0 c_L u = 2.0 GPa, is twice the spall
    strength of 1 GPa used here. Runs 3 us (the tension wave needs 3.9 us to reach the
    ends of the 20 mm halves)."""
    potential = tmp_path / f"{name}.sphexlo"
    potential.write_text(SPALL.format(failure=failure))
    script = tmp_path / f"in.{name}"
    script.write_text(f"""
units si
dimension 3
boundary s p p
atom_style atomic
atom_modify map array
lattice sc 0.5e-3 origin 0.5 0.5 0.5
region box block -42 42 0 4 0 4
create_box 1 box
region bar block -40 40 0 4 0 4
create_atoms 1 region bar
region left block INF 0 INF INF INF INF
group left region left
group right subtract all left
mass 1 $(7850.0*0.5e-3^3)
neighbor 1.0e-4 bin
pair_style sph/exlo 0.6e-3 {extra}
pair_coeff * * {potential} {material}
fix int all sph/exlo cfl 0.3
velocity left set -50.0 0 0 units box
velocity right set 50.0 0 0 units box
compute s all sph/exlo/atom p damage
variable t equal time
fix stop all halt 10 v_t > 3.0e-6 error continue
run 100000
write_dump all custom {name}.dump id x y z vx c_s[1] c_s[2] modify sort id format float %.17g
""")
    run_lmp(str(script), workdir=tmp_path)
    return read_dump(tmp_path / f"{name}.dump", packed=False)


@pytest.mark.parametrize("failure", ["pmin pmin -1.0e9", "principal-stress smax 1.0e9"])
def test_spall_lets_the_bar_separate(tmp_path, failure):
    """With the failure criterion the middle fails at once: each half keeps moving
    (mean speed above 40 m/s, 50 without any pull); the failed particles sit at the
    spall plane, and no failed particle is in tension. Without failure the tension
    wave slows the halves (mean speed below 25 m/s at 3 us; 12 m/s for a sharp wave)."""
    spall = pulled_bar(tmp_path, "spall", failure)
    intact = pulled_bar(tmp_path, "intact", "none")
    right_spall = spall["vx"][spall["x"] > 0].mean()
    right_intact = intact["vx"][intact["x"] > 0].mean()
    failed = spall["c_s[2]"] > 0
    print(f"{failure}: right half {right_spall:.1f} m/s with failure, {right_intact:.1f} m/s "
          f"without; {failed.sum()} failed particles at |x| <= {np.abs(spall['x'][failed]).max() * 1e3:.2f} mm")
    assert right_spall > 40.0
    assert right_intact < 25.0
    assert failed.sum() > 0 and np.all(intact["c_s[2]"] == 0.0)
    assert np.abs(spall["x"][failed]).max() < 3.0e-3
    assert np.all(spall["c_s[1]"][failed] >= 0.0)


def test_failure_none_is_off(tmp_path):
    """'failure none' is bitwise the same material without a failure line."""
    a = pulled_bar(tmp_path, "a", "none")
    text = SPALL.replace("  failure   {failure}\n", "")
    (tmp_path / "plain.sphexlo").write_text(text)
    script = (tmp_path / "in.a").read_text().replace(str(tmp_path / "a.sphexlo"),
                                                     str(tmp_path / "plain.sphexlo"))
    (tmp_path / "in.b").write_text(script.replace("a.dump", "b.dump"))
    run_lmp(str(tmp_path / "in.b"), workdir=tmp_path)
    b = read_dump(tmp_path / "b.dump", packed=False)
    for key in ("x", "vx", "c_s[1]"):
        assert np.array_equal(a[key], b[key])
