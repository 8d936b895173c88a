"""Johnson-Cook strength through LAMMPS (material ArmcoIronJC of iron.sphexlo)."""

import os

import numpy as np

from conftest import IRON, REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp

TAYLOR = os.path.join(REPO, "examples", "taylor-3d", "in.taylor3d")


def armco_jc_flow_stress(epsp, rate, energy):
    """Johnson & Cook (1983) Armco iron, as in potentials/iron.sphexlo."""
    T = 293.0 + np.maximum(energy, 0.0) / 449.0
    tstar = np.clip((T - 293.0) / (1811.0 - 293.0), 0.0, 1.0)
    return ((175e6 + 380e6 * np.maximum(epsp, 0.0) ** 0.32)
            * (1.0 + 0.06 * np.log(np.maximum(rate, 1.0))) * (1.0 - tstar**0.55))


def test_johnson_cook_stress_stays_on_its_flow_surface(tmp_path):
    """150 steps of the Taylor impact with Johnson-Cook strength: after every return
    the von Mises stress of each particle must not exceed its flow stress
    Y(epsp, edot, T) (evaluated here independently from the dumped state; relative
    slack 1e-9 for the dump's 17 digits), and the particles that flow plastically
    must sit on it, so that the hardening, rate and thermal terms are all exercised.
    "On it" means within 0.5 % below: the return of a step uses the flow stress of the
    plastic strain before that step's increment (explicit hardening), and one step's
    increment of at most a few 1e-3 moves Y by a few 0.1 % (measured: 0.2 % at most)."""
    text = open(TAYLOR).read().replace("../../potentials/iron.sphexlo", IRON)
    head = text.split("# stop once the bar is at rest")[0]
    script = tmp_path / "in.jc"
    script.write_text(head + "run 150\nwrite_dump all custom jc.dump id x y z f_int[2] f_int[9] "
                      "f_int[37] c_s[10] modify sort id format float %.17g\n")
    run_lmp(str(script), {"material": "ArmcoIronJC"}, workdir=tmp_path)
    d = read_dump(tmp_path / "jc.dump", packed=False)
    energy, epsp, rate, seqv = d["f_int[2]"], d["f_int[9]"], d["f_int[37]"], d["c_s[10]"]
    Y = armco_jc_flow_stress(epsp, rate, energy)
    assert np.all(seqv <= Y * (1.0 + 1e-9))
    plastic = epsp > 0.05
    assert plastic.sum() > 50
    ratio = seqv[plastic] / Y[plastic]
    on_surface = ratio > 0.995
    print(f"{plastic.sum()} plastic particles, {on_surface.sum()} on the flow surface, "
          f"Y from {Y[plastic].min() / 1e6:.0f} to {Y[plastic].max() / 1e6:.0f} MPa, "
          f"rates up to {rate.max():.3g}/s, T up to {293 + energy.max() / 449:.0f} K")
    assert on_surface.sum() > 0.5 * plastic.sum()
    assert ratio.min() > 0.99
    assert Y[plastic].max() > 1.3 * 175e6  # hardening and rate terms active


def test_copper_material_file_parses(lmp):
    """potentials/copper.sphexlo (second metal with Johnson-Cook constants) loads, and its
    constants are the ones in use: at rest at rho0 the density is the file's 8930 kg/m^3,
    the bulk sound speed is its c0 = 3940 m/s (dp/drho of the Mie-Grueneisen EOS at
    mu = 0, e = 0) and the longitudinal speed sqrt(c0^2 + 4 G / (3 rho0)) with its shear
    modulus 47.7 GPa, for both the Johnson-Cook (type 1) and the elastic-perfectly-plastic
    (type 2) material."""
    import os

    import numpy as np

    from conftest import REPO

    for command in ["units si", "lattice sc 1.0e-3", "region box block 0 2 0 2 0 2",
                    "create_box 2 box", "create_atoms 1 box",
                    "set group all type/ratio 2 0.5 4817", "mass * 8.93e-6",
                    "pair_style sph/exlo 1.2e-3",
                    f"pair_coeff * * {os.path.join(REPO, 'potentials', 'copper.sphexlo')} "
                    "CopperOFHC CopperOFHCEPP",
                    "fix int all sph/exlo cfl 0.3", "compute s all sph/exlo/atom rho cs cl",
                    "run 0"]:
        lmp.command(command)
    nlocal = lmp.extract_setting("nlocal")
    types = lmp.numpy.extract_atom("type")[:nlocal]
    assert set(types) == {1, 2}
    state = lmp.numpy.extract_compute("s", 1, 2)[:nlocal]
    np.testing.assert_allclose(state[:, 0], 8930.0, rtol=1e-14)
    np.testing.assert_allclose(state[:, 1], 3940.0, rtol=1e-12)
    np.testing.assert_allclose(state[:, 2], (3940.0**2 + 4.0 * 47.7e9 / (3.0 * 8930.0)) ** 0.5,
                               rtol=1e-12)
