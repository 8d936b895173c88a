"""Shared fixtures for the LAMMPS-driven tests of SPH-EXLO."""

import os
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pytest

import sphexlo  # loads the MPI library of the wheel (if installed) before liblammps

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


def run_lmp(script_path, nprocs=1, variables=None, cwd=None, timeout=600):
    """Run an input script with LAMMPS (``lmp_command()``, under ``mpirun_command()`` for
    nprocs > 1)."""
    cmd = lmp_command() + ["-in", script_path, "-log", "none", "-nocite"]
    for name, value in (variables or {}).items():
        cmd += ["-var", name, str(value)]
    if nprocs > 1:
        cmd = mpirun_command() + ["-np", str(nprocs)] + cmd
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc.stdout


def read_dump(path):
    """Last snapshot of a 'dump custom' text file as a dict of columns sorted by id."""
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    k = starts[-1]
    natoms = int(lines[k + 3])
    header = lines[k + 8].split()[2:]
    data = np.array([list(map(float, line.split())) for line in lines[k + 9 : k + 9 + natoms]])
    data = data[np.argsort(data[:, header.index("id")])]
    return {name: data[:, j] for j, name in enumerate(header)}
