"""Installation: entry point, auto-loading, the Python module and the CLI."""

import os
import subprocess
import sys

import pytest

import sphexlo

from conftest import IRON
from sphexlo.launch import run_lmp


def test_plugin_dir_holds_the_plugin():
    assert os.path.isfile(os.path.join(sphexlo.plugin_dir(), "sphexloplugin.so"))
    assert os.path.isfile(os.path.join(sphexlo.potentials_dir(), "iron.sphexlo"))


def test_lmp_finds_the_styles_without_plugin_load(tmp_path):
    script = tmp_path / "in.auto"
    script.write_text(f"""
units si
lattice sc 1.0e-3
region box block 0 3 0 3 0 3
create_box 1 box
create_atoms 1 box
mass 1 7.85e-6
neighbor 2.0e-4 bin
pair_style sph/exlo 1.2e-3
pair_coeff * * {IRON} ArmcoIron
fix int all sph/exlo cfl 0.3
compute s all sph/exlo/atom rho
run 2
""")
    out = run_lmp(str(script), workdir=tmp_path).output
    assert "Loaded 1 plugins from" in out


def test_plain_import_lammps_works_in_a_fresh_interpreter():
    """No LD_LIBRARY_PATH, no sphexlo import: the lammps.plugins entry point loads
    sphexlo, which loads the wheel's MPI library before liblammps needs it."""
    code = ("import lammps; l = lammps.lammps(cmdargs=['-log', 'none', '-screen', 'none']); "
            "print(sorted(p[1] for p in l.available_plugins()))")
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "LAMMPS_PLUGIN_PATH")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    for style in ("sph/exlo", "sph/exlo/atom", "wall/sph/exlo"):
        assert style in out.stdout


def test_cli():
    exe = os.path.join(os.path.dirname(sys.executable), "sphexlo")
    out = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == f"sphexlo {sphexlo.__version__}"
    out = subprocess.run([exe, "plugin-dir"], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == sphexlo.plugin_dir()


def test_citation_of_the_method_is_registered(tmp_path):
    """A run with pair_style sph/exlo lists the method paper and the package in the
    citation file of LAMMPS (-cite)."""
    import sphexlo

    from conftest import IRON

    cite = tmp_path / "cite.bib"
    lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-cite", str(cite)])
    try:
        for command in ["units si", "atom_style atomic", "lattice sc 1.0e-3",
                        "region box block 0 3 0 3 0 3", "create_box 1 box", "create_atoms 1 box",
                        "mass 1 7.85e-6", "neighbor 2.0e-4 bin", "pair_style sph/exlo 1.2e-3",
                        f"pair_coeff * * {IRON} ArmcoIron", "fix int all sph/exlo cfl 0.3",
                        "run 0"]:
            lmp.command(command)
    finally:
        lmp.close()
    text = cite.read_text()
    assert "SPH-EXLO package" in text and "LeeCho2011" in text and "Libersky1993" in text


def test_import_loads_no_mpi_until_a_lammps_instance_is_made():
    """import sphexlo and its post-processing modules load neither libmpi nor liblammps;
    sphexlo.lammps() loads both (the MPI library first)."""
    code = ("import sphexlo, sphexlo.dumps, sphexlo.taylor, sphexlo.profiles, sphexlo.fields\n"
            "def loaded():\n"
            "    maps = open('/proc/self/maps').read()\n"
            "    return 'libmpi' in maps, 'liblammps' in maps\n"
            "print(loaded())\n"
            "lmp = sphexlo.lammps(cmdargs=['-log', 'none', '-screen', 'none'])\n"
            "print(loaded())\n"
            "lmp.close()\n")
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "LAMMPS_PLUGIN_PATH")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == ["(False, False)", "(True, True)"], out.stdout


def test_mypy_is_clean_on_the_package():
    """mypy over python/sphexlo, with the settings of pyproject.toml ([tool.mypy])."""
    pytest.importorskip("mypy")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    out = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "python/sphexlo"],
                         cwd=root, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]
    assert os.path.isfile(os.path.join(root, "python", "sphexlo", "py.typed"))


def test_progress_reads_the_step_with_the_integer_size_of_lammps(lmp):
    """The progress thread of sphexlo.run reads ntimestep and atimestep as LAMMPS's
    bigint, whose size LAMMPS reports (8 bytes in the default smallbig build): after a
    run it gives the step that LAMMPS gives."""
    import ctypes

    from sphexlo.run import _Watcher

    for c in ["units si", "atom_style atomic", "lattice sc 1.0e-3", "region box block 0 2 0 2 0 2",
              "create_box 1 box", "create_atoms 1 box", "mass 1 7.85e-6",
              "pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron",
              "fix int all sph/exlo", "run 7", "reset_timestep 5000000000 time 1.0e-3", "run 3"]:
        lmp.command(c)
    watcher = _Watcher(lmp, lambda progress: None, 1.0, None)
    size = lmp.extract_setting("bigint")
    assert ctypes.sizeof(watcher.bigint) == size
    progress = watcher.sample()
    # above 2^32: a 4-byte read of the 8-byte step would give another number
    assert progress.step == lmp.extract_global("ntimestep") == 5000000003
    assert progress.time == pytest.approx(lmp.get_thermo("time"), rel=1e-12)
