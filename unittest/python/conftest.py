"""Shared fixtures for the LAMMPS-driven tests of SPH-EXLO."""

import os
import shlex
import shutil
import sys

import pytest

import sphexlo

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
IRON = os.path.join(REPO, "potentials", "iron.sphexlo")


@pytest.fixture
def lmp():
    """A fresh LAMMPS instance with the plugin, silent, closed afterwards."""
    instance = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    yield instance
    instance.close()


def lmp_command():
    """The LAMMPS command line: ``$SPHEXLO_LMP`` if set (for example the ``lmp`` of a LAMMPS
    built with Open MPI), else the lmp launcher of the environment running the tests."""
    if os.environ.get("SPHEXLO_LMP"):
        return shlex.split(os.environ["SPHEXLO_LMP"])
    return [lmp_executable()]


def lmp_executable():
    """The lmp launcher of the environment running the tests."""
    exe = os.path.join(os.path.dirname(sys.executable), "lmp")
    return exe if os.path.exists(exe) else shutil.which("lmp")


def mpirun_command():
    """The MPI launcher command line: ``$SPHEXLO_MPIRUN`` if set (for example
    ``mpirun.openmpi --oversubscribe``; it must match the MPI of the LAMMPS under test),
    else the mpirun of the environment running the tests."""
    if os.environ.get("SPHEXLO_MPIRUN"):
        return shlex.split(os.environ["SPHEXLO_MPIRUN"])
    return [mpirun_executable()]


def mpirun_executable():
    exe = os.path.join(os.path.dirname(sys.executable), "mpirun")
    return exe if os.path.exists(exe) else shutil.which("mpirun")


def load_bench(name):
    """The module of the bench script bench/NAME.py (which imports its neighbours in bench/
    by plain name, so bench/ is on sys.path while it loads)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, os.path.join(REPO, "bench", f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, os.path.join(REPO, "bench"))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.pop(0)
    return module
