"""The SPH state through custom per-atom properties (fix property/atom d_sph_rho ...):
initial density, energy and stress from an input script, and a write_data / read_data
round trip that keeps the state; write_data without them warns that it is lost."""

import numpy as np
import pytest

import sphexlo
from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY

from conftest import IRON

PROPERTIES = ("fix props all property/atom d_sph_rho d_sph_e d_sph_sxx d_sph_syy d_sph_szz "
              "d_sph_sxy d_sph_sxz d_sph_syz d_sph_epsp d_sph_damage")
BOX = ["units si", "boundary s s s", "atom_style atomic", "lattice sc 1.0e-3",
       "region box block 0 6 0 6 0 6", "create_box 1 box", "create_atoms 1 box",
       "mass 1 7.85e-6"]
PHYSICS = ["neighbor 2.0e-4 bin", "pair_style sph/exlo 1.2e-3",
           f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo cfl 0.3",
           "compute s all sph/exlo/atom rho e sxx sxy epsp"]


def fields(lmp):
    ids = lmp.numpy.extract_atom("id").copy()
    values = lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY).copy()
    return values[np.argsort(ids)]


def instance(log=None):
    return sphexlo.lammps(cmdargs=["-log", str(log) if log else "none", "-screen", "none",
                                   "-nocite"])


def test_initial_state_from_the_input_script():
    lmp = instance()
    try:
        for command in BOX[:6] + [PROPERTIES] + BOX[6:] + [
                "set group all d_sph_rho 7900.0", "set group all d_sph_e 1000.0",
                "set group all d_sph_sxy 1.0e8"] + PHYSICS + ["run 0"]:
            lmp.command(command)
        values = fields(lmp)
    finally:
        lmp.close()
    assert np.allclose(values[:, 0], 7900.0)
    assert np.allclose(values[:, 1], 1000.0)
    assert np.allclose(values[:, 3], 1.0e8)


def test_write_data_and_read_data_keep_the_state(tmp_path):
    data = tmp_path / "state.data"
    lmp = instance()
    try:
        for command in BOX[:6] + [PROPERTIES] + BOX[6:] + PHYSICS + [
                "velocity all set 0 0 -100.0 units box", "fix wall all wall/sph/exlo zlo -0.5e-3",
                "run 200", f"write_data {data}"]:
            lmp.command(command)
        before = fields(lmp)
    finally:
        lmp.close()
    assert before[:, 4].max() > 0.0    # plastic strain: the state is not the reference one

    lmp = instance()
    try:
        for command in [PROPERTIES, "units si", "boundary s s s", "atom_style atomic",
                        f"read_data {data} fix props NULL props"] + PHYSICS + ["run 0"]:
            lmp.command(command)
        after = fields(lmp)
    finally:
        lmp.close()
    np.testing.assert_allclose(after, before, rtol=1e-14, atol=1e-6)


def test_write_data_without_the_properties_warns(tmp_path):
    log = tmp_path / "log.lammps"
    lmp = instance(log)
    try:
        for command in BOX + PHYSICS + ["run 0", f"write_data {tmp_path / 'x.data'}"]:
            lmp.command(command)
    finally:
        lmp.close()
    assert "WARNING: fix sph/exlo: write_data does not write the SPH state" in log.read_text()


def test_property_of_the_wrong_kind_is_an_error():
    lmp = instance()
    try:
        with pytest.raises(Exception) as info:
            for command in BOX[:6] + ["fix props all property/atom i_sph_rho"] + BOX[6:] + PHYSICS + [
                    "run 0"]:
                lmp.command(command)
    finally:
        lmp.close()
    assert "the custom property sph_rho must be a per-atom floating-point vector" in str(info.value)
