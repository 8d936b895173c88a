"""How sphexlo.lammps() finds the plugin: the plugin= argument, SPHEXLO_PLUGIN, the copy
in the package, and a clear error when none gives the styles.

These tests also run in the environment of the README's cluster section (LAMMPS's own
Python module, no lammps wheel, SPHEXLO_PLUGIN naming a CMake-built plugin), from
.ci/openmpi.sh."""

import os
import re
import subprocess
import sys
import textwrap

import pytest

import sphexlo

ARGS = ["-log", "none", "-screen", "none", "-nocite"]


def usable_plugin():
    """The plugin under test: SPHEXLO_PLUGIN if set, else the one of the package."""
    path = os.environ.get("SPHEXLO_PLUGIN") or sphexlo.plugin_path()
    assert os.path.isfile(path), f"no plugin to test with at {path}"
    return path


def fresh_python(code, **env):
    """Run code in a new Python process (a plugin, once loaded, stays listed for every
    later LAMMPS instance of a process). LAMMPS loads nothing by itself there: the
    LAMMPS_PLUGIN_PATH that the wheel's module sets on import is removed first."""
    prelude = f"""
import os, sys
import lammps, sphexlo
os.environ.pop("LAMMPS_PLUGIN_PATH", None)
ARGS = {ARGS!r}
def styles(lmp):
    return {{tuple(p) for p in lmp.available_plugins(None)}}  # 4 Feb 2025 needs an argument
"""
    environ = {k: v for k, v in os.environ.items() if k not in ("SPHEXLO_PLUGIN", "LAMMPS_PLUGIN_PATH")}
    environ.update(env)
    proc = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)], env=environ,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def test_plugin_argument_loads_that_file():
    out = fresh_python(f"""
        lmp = sphexlo.lammps(plugin={usable_plugin()!r}, cmdargs=ARGS)
        assert ("pair", "sph/exlo") in styles(lmp) and ("fix", "wall/sph/exlo") in styles(lmp)
        lmp.close()
        print("loaded")
        """)
    assert "loaded" in out


def test_environment_variable_names_the_plugin(tmp_path):
    out = fresh_python(f"""
        sphexlo.plugin_path = lambda: {str(tmp_path / "sphexloplugin.so")!r}
        lmp = sphexlo.lammps(cmdargs=ARGS)
        assert ("compute", "sph/exlo/atom") in styles(lmp)
        lmp.close()
        print("loaded")
        """, SPHEXLO_PLUGIN=usable_plugin())
    assert "loaded" in out


def test_missing_file_is_named(tmp_path):
    missing = tmp_path / "nowhere" / "sphexloplugin.so"
    with pytest.raises(RuntimeError, match=r"plugin=.*nowhere/sphexloplugin.so: no such plugin file"):
        sphexlo.lammps(plugin=str(missing), cmdargs=ARGS)


def test_missing_file_from_the_environment_is_named(monkeypatch, tmp_path):
    monkeypatch.setenv("SPHEXLO_PLUGIN", str(tmp_path / "gone.so"))
    with pytest.raises(RuntimeError, match=r"SPHEXLO_PLUGIN=.*gone.so: no such plugin file"):
        sphexlo.lammps(cmdargs=ARGS)


NO_STYLES = """
    try:
        lmp = sphexlo.lammps({call})
    except RuntimeError as exc:
        print("RuntimeError:", exc)
    else:
        print("no error; styles:", sorted(styles(lmp)))
    """


def test_no_plugin_anywhere_is_an_error(tmp_path):
    """Before, this printed a failed open and returned an instance with no styles."""
    out = fresh_python(f"sphexlo.plugin_path = lambda: {str(tmp_path / 'sphexloplugin.so')!r}\n"
                       + textwrap.dedent(NO_STYLES.format(call="cmdargs=ARGS")))
    assert re.search(r"RuntimeError: sphexlo: no SPH-EXLO plugin: .* does not exist .*SPHEXLO_PLUGIN",
                     out), out


def test_a_plugin_that_cannot_be_opened_gives_the_reason(tmp_path):
    broken = tmp_path / "brokenplugin.so"
    broken.write_bytes(b"not a shared object\n")
    out = fresh_python(NO_STYLES.format(call=f"plugin={str(broken)!r}, cmdargs=ARGS"))
    assert re.search(r"RuntimeError: sphexlo: LAMMPS could not load the plugin .*brokenplugin.so: "
                     r".*(invalid ELF header|too short)", out), out
