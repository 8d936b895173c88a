"""sphexlo-lmp (sphexlo.launch): the LAMMPS binary of the wheel without a Python parent,
so that a signal to the command reaches LAMMPS; and the run helper of the benchmarks."""

import os
import signal
import subprocess
import sys
import time

import pytest

from sphexlo import launch

from conftest import lmp_executable, mpirun_executable

CONSOLE_SCRIPT = os.path.join(os.path.dirname(sys.executable), "sphexlo-lmp")
# the module, and the console script that pip installs for it
COMMANDS = [[sys.executable, "-m", "sphexlo.launch"]] + \
    ([[CONSOLE_SCRIPT]] if os.path.exists(CONSOLE_SCRIPT) else [])

LONG_RUN = """units lj
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
mass 1 1.0
run 2000000000
"""


def _processes_running(tag):
    """PIDs whose command line contains `tag`."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmdline = f.read().decode(errors="replace")
            with open(f"/proc/{pid}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if tag in cmdline and state != "Z":
            found.append(int(pid))
    return found


def _wait_for(predicate, timeout=20.0):
    end = time.time() + timeout
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    return predicate()


def _script(tmp_path, name):
    path = tmp_path / name
    path.write_text(LONG_RUN)
    return str(path)


@pytest.mark.parametrize("command", COMMANDS, ids=[os.path.basename(c[-1]) for c in COMMANDS])
def test_sphexlo_lmp_is_lammps_itself_and_kill_9_leaves_nothing(tmp_path, command):
    script = _script(tmp_path, "in.sphexlo_lmp_kill_test")
    proc = subprocess.Popen(command + ["-in", script, "-log", "none", "-screen", "none"],
                            cwd=tmp_path)
    try:
        # after the exec, the process started is the LAMMPS binary, with the same PID
        exe = _wait_for(lambda: os.path.realpath(f"/proc/{proc.pid}/exe")
                        if os.path.realpath(f"/proc/{proc.pid}/exe") == os.path.realpath(launch.binary())
                        else None)
        assert exe == os.path.realpath(launch.binary())
        assert _processes_running(script) == [proc.pid]
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=20)
        assert _wait_for(lambda: not _processes_running(script))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_the_wheel_launcher_leaves_an_orphan_on_kill_9(tmp_path):
    """What the README warns about: kill -9 of the wheel's lmp (a Python process that
    waits for the binary) leaves the binary running."""
    script = _script(tmp_path, "in.wheel_lmp_kill_test")
    proc = subprocess.Popen([lmp_executable(), "-in", script, "-log", "none", "-screen", "none"],
                            cwd=tmp_path)
    children = []
    try:
        children = _wait_for(lambda: [p for p in _processes_running(script) if p != proc.pid])
        assert children, "the launcher started no LAMMPS process"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=20)
        time.sleep(0.3)
        assert [p for p in _processes_running(script) if p in children], \
            "the binary ended with its launcher: update the README"
    finally:
        for pid in children:  # the orphan this test made
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_sphexlo_lmp_runs_an_input_and_reports_a_missing_binary(tmp_path, monkeypatch):
    script = tmp_path / "in.short"
    script.write_text(LONG_RUN.replace("run 2000000000", "run 10\nprint 'DONE steps $(step)'"))
    out = subprocess.run([sys.executable, "-m", "sphexlo.launch", "-in", str(script), "-log",
                          "none"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "DONE steps 10" in out.stdout
    # the SPH-EXLO styles are there (the plugin entry point is on LAMMPS_PLUGIN_PATH)
    styles = tmp_path / "in.styles"
    styles.write_text("units si\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                      "pair_style sph/exlo 1.0\nprint 'STYLE OK'\n")
    out = subprocess.run([sys.executable, "-m", "sphexlo.launch", "-in", str(styles), "-log",
                          "none"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "STYLE OK" in out.stdout, out.stdout[-2000:]
    monkeypatch.setattr(launch, "binary", lambda: str(tmp_path / "no-such-lmp"))
    assert launch.main(["-h"]) == 1


def test_sphexlo_lmp_under_mpirun(tmp_path):
    styles = tmp_path / "in.styles"
    styles.write_text("units si\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                      "pair_style sph/exlo 1.0\nprint 'STYLE OK'\n")
    out = subprocess.run([mpirun_executable(), "-np", "2"] + COMMANDS[-1] +
                         ["-in", str(styles), "-log", "none"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    assert "1 by 1 by 2 MPI processor grid" in out.stdout and "STYLE OK" in out.stdout


def test_run_lmp_and_the_output_parsers(tmp_path):
    script = tmp_path / "in.helper"
    script.write_text("variable n index 5\n" + LONG_RUN.replace("run 2000000000", "run ${n}") +
                      "print 'RESULT steps $(step) half $(step/2)'\n")
    result = launch.run_lmp(script, {"n": 12}, measure=True)
    assert launch.loop_time(result.output)[1:] == (12, 1)
    assert launch.print_values(result.output, "RESULT") == {"steps": 12.0, "half": 6.0}
    assert launch.section_time(result.output, "Pair") >= 0.0
    assert result.peak_mb is None or result.peak_mb > 1.0
    with pytest.raises(RuntimeError, match="failed"):
        launch.run_lmp(script, {"n": "notanumber"})
    with pytest.raises(ValueError, match="no 'MISSING' line"):
        launch.print_values(result.output, "MISSING")
