"""Stability at the extremes: impacts from 0.1 to 20 km/s."""

import numpy as np
import pytest

from conftest import IRON
from sphexlo.launch import run_lmp


LIMITED_OVERSHOOT = pytest.mark.xfail(
    strict=True, reason="not reached: the limited viscosity overshoots the Hugoniot density "
    "by +8.2 % at 6 km/s and +9.0 % at 20 km/s (bound 3 %): across a strong shock that is "
    "spread over a few particles the velocity gradients of the two sides of a pair have the "
    "same sign, so the limiter keeps most of the reconstruction and removes the viscosity "
    "the shock front needs")


@pytest.mark.parametrize("speed, viscosity", [
    (speed, viscosity) for viscosity in ["monaghan", "balsara"]
    for speed in [100.0, 1000.0, 6000.0, 20000.0]] + [
    (100.0, "limited"), (1000.0, "limited"),
    pytest.param(6000.0, "limited", marks=LIMITED_OVERSHOOT),
    pytest.param(20000.0, "limited", marks=LIMITED_OVERSHOOT)])
def test_symmetric_impact_over_three_decades_of_speed(tmp_path, speed, viscosity):
    """Two Armco iron blocks in contact collide at +-speed/2 (artificial stress on), run for two
    transit times of the shock. Pass conditions: the run finishes (any NaN, negative
    density or lost particle would stop it with an error), the time step never falls
    below 10 % of its initial value, and kinetic + internal energy is conserved within
    1 % (the scheme is conservative). Physics: the shocked density must be the
    Hugoniot density rho0 Us / (Us - up), Us = c0 + s up with up = speed/2, within
    3 % (measured +0.05 % at 0.1 km/s to +1.2 % at 20 km/s, the peak of the viscous
    shock profile). At 20 km/s the free edges spray single particles (measured: the first
    at step 90), so fragments are allowed to fly freely (isolated free)."""
    script = tmp_path / "in.impact"
    script.write_text(f"""
units si
boundary s s s
atom_style atomic
atom_modify map array
lattice sc 0.5e-3 origin 0.5 0.5 0.5
region box block -1 41 -1 9 -1 9
create_box 1 box
region a block 0 20 0 8 0 8
region b block 20 40 0 8 0 8
create_atoms 1 region a
create_atoms 1 region b
group a region a
group b region b
mass 1 $(7850.0*0.5e-3^3)
neighbor 1.0e-4 bin
pair_style sph/exlo 0.6e-3 viscosity {viscosity} artificial_stress 0.3 4 isolated free
pair_coeff * * {IRON} ArmcoIron
fix int all sph/exlo cfl 0.3
velocity a set {speed / 2} 0 0 units box
velocity b set {-speed / 2} 0 0 units box
compute s all sph/exlo/atom rho
compute rmax all reduce max c_s
variable t equal time
variable tend equal 2.0*10e-3/({speed}+5173.0)
fix stop all halt 10 v_t > ${{tend}} error continue
thermo_style custom step time dt c_rmax f_int[3]
thermo_modify format float %.12g
thermo 1
run 20000
""")
    out = run_lmp(str(script), workdir=tmp_path).output
    rows = []
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 5 and parts[0].isdigit():
            try:
                rows.append([float(p) for p in parts])
            except ValueError:
                continue    # a LAMMPS info line that happens to have five words
    rows = np.array(rows)
    dt, rho, energy = rows[:, 2], rows[:, 3], rows[:, 4]
    print(f"{viscosity} {speed:.0f} m/s: {len(rows)} steps, dt min/initial {dt.min() / dt[0]:.3f}, "
          f"peak density {rho.max():.0f}, energy drift {energy[-1] / energy[0] - 1:+.2e}")
    up = speed / 2.0
    us = 3630.0 + 1.8 * up
    hugoniot = 7850.0 * us / (us - up)
    print(f"  Hugoniot density {hugoniot:.0f}: {rho.max() / hugoniot - 1:+.2%}")
    assert rho.max() == pytest.approx(hugoniot, rel=0.03)
    assert dt.min() > 0.1 * dt[0]
    assert energy[-1] == pytest.approx(energy[0], rel=0.01)


TAYLOR = __import__("os").path.join(__import__("conftest").REPO, "examples", "taylor-3d", "in.taylor3d")


def taylor_with(tmp_path, fix_line):
    text = open(TAYLOR).read().replace("../../potentials/iron.sphexlo", IRON)
    text = text.replace("fix             int all sph/exlo cfl 0.3", fix_line)
    script = tmp_path / "in.taylor"
    script.write_text(text)
    return script


@pytest.mark.parametrize("viscosity, cfl", [("monaghan", 1.0), ("limited", 0.5), ("balsara", 0.5)])
def test_adaptive_step_is_stable_up_to_the_limit_of_the_model(tmp_path, viscosity, cfl):
    """The adaptive step of every viscosity model runs the reference Taylor impact to
    rest at the largest Courant factor measured stable for it (bench/results/max_cfl.md):
    Monaghan's signal speed counts 1.2 alpha c on top of c_L and is stable up to the
    largest cfl the fix accepts, 1.0 (measured 400 steps, balance +0.19 %); the limited
    and Balsara models count only their compression speed and are stable up to 0.5
    (measured 500 steps, +0.07 % and +0.37 %). Bound 2 %, the Taylor target."""
    out = run_lmp(str(taylor_with(tmp_path, f"fix int all sph/exlo cfl {cfl}")), {"dumpfile": tmp_path / "d", "viscosity": viscosity}, workdir=tmp_path).output
    line = [l for l in out.splitlines() if l.startswith("TAYLOR")][-1].split()
    values = dict(zip(line[1::2], map(float, line[2::2])))
    print(viscosity, cfl, values)
    assert abs(values["balance"]) < 0.02 and values["keratio"] < 0.01
    assert "WARNING: fix sph/exlo: cfl" not in out


def test_cfl_above_the_limit_of_the_model_is_warned(tmp_path):
    """cfl 0.7 with the limited viscosity is beyond its measured stable range (the
    Taylor run ends with an energy balance of +11 %): the fix says so at the start."""
    script = taylor_with(tmp_path, "fix int all sph/exlo cfl 0.7")
    out = run_lmp(str(script), {"dumpfile": tmp_path / "d", "viscosity": "limited", "nsteps": 0}, workdir=tmp_path).output
    assert "fix sph/exlo: cfl 0.7 is above 0.5, the largest Courant factor measured stable" in out


@pytest.mark.parametrize("dt", ["3.0e-7", "1.0e-6"])
def test_too_large_fixed_step_stops_with_a_message(tmp_path, dt):
    """A fixed step 2.6x (3e-7 s) and 8.6x (1e-6 s) the cfl-1 step of the reference
    Taylor run is refused by the time-step guard of fix sph/exlo, which names the ratio,
    the atom and the step, before the run can go wrong."""
    script = taylor_with(tmp_path, f"timestep {dt}\nfix int all sph/exlo")
    with pytest.raises(RuntimeError) as info:
        run_lmp(str(script), {"dumpfile": tmp_path / "d"}, workdir=tmp_path)
    text = str(info.value)
    assert "fix sph/exlo: the fixed time step" in text and "is a Courant number" in text
    assert "at atom" in text and "at step" in text


@pytest.mark.parametrize("dt", ["3.0e-7", "1.0e-6"])
def test_too_large_fixed_step_past_the_guard_stops_with_a_message(tmp_path, dt):
    """With the time-step guard relaxed (cfl_limit 100, warn) the run blows up; it must
    still stop with a LAMMPS error naming the atom, the step and the quantity (negative
    density, a wall crossed, a non-finite value, a particle torn from all its
    neighbours), or the default energy watchdog naming the step and the energy terms
    (the balance, or the integration error of the energy, which the energy update takes
    from the internal energy), before any NaN reaches the thermo output."""
    script = taylor_with(tmp_path, f"timestep {dt}\nfix int all sph/exlo cfl_limit 100 warn")
    with pytest.raises(RuntimeError) as info:
        run_lmp(str(script), {"dumpfile": tmp_path / "d"}, workdir=tmp_path)
    text = str(info.value)
    per_atom = (("ERROR on proc 0: fix" in text or "ERROR on proc 0: pair_style" in text)
                and "atom" in text and "at step" in text)
    watchdog = ("ERROR: fix sph/exlo: the energy balance drifted by +" in text
                or "ERROR: fix sph/exlo: the integration error of the energy reached +" in text
                ) and "at step" in text
    assert per_atom or watchdog
    assert "nan" not in text.lower().split("error")[0]
