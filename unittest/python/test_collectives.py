"""MPI collectives per step of a default 2-rank run (issue 24, deliverable 3).

In a default run the plugin's styles make at most one global reduction per step, for the
time step and the guards together; LAMMPS's own reductions (the neighbour-list check,
...) do not count. The count comes from a PMPI wrapper, unittest/mpi_count/
count_collectives.c, built here with the mpicc of the MPI that LAMMPS runs with and
preloaded into the two ranks only. It attributes every collective to the shared object
that called it, and, when that is not the plugin, to the plugin's nearest frame further
up the stack (a LAMMPS helper such as Group::count called by the plugin counts as the
plugin's).

The run: examples/taylor-3d unchanged (refine 1, 2 400 particles; default viscosity,
the anvil wall, the default guards) on 2 ranks for 5 and for 45 steps. The per-step
count is the difference of the two runs over the 40 steps, so the set-up, the thermo
output and the final measurement of the input cancel. The example's `thermo 200` is
larger than both runs, so thermo output comes only at the first and last step of each
run, not per step. Both runs stay below step 50, the first check of the input's two
fix halt (which evaluate the fix's energies); the 40 steps hold 4 energy checks of the
default energy watchdog (every 10 steps), which count with 0.1 per step each.

The plugin is the installed one, or $SPHEXLO_PLUGIN (a build of one's own, whose hidden
functions addr2line can then name). The Open MPI path of .ci/openmpi.sh ($SPHEXLO_LMP,
$SPHEXLO_MPIRUN) builds the wrapper with Open MPI's mpicc ($SPHEXLO_MPICC overrides the
choice); without a compiler whose libmpi is that of LAMMPS, or without mpirun, the tests
skip with the reason.
"""

import functools
import os
import re
import shutil
import subprocess
import sys
import time
from collections import Counter

import pytest

from conftest import REPO
from sphexlo import launch

SOURCE = os.path.join(REPO, "unittest", "mpi_count", "count_collectives.c")
EXAMPLE = os.path.join(REPO, "examples", "taylor-3d")
PLUGIN = "sphexloplugin.so"
STEPS = (5, 45)
NPROCS = 2


def which(name):
    return name if os.path.isabs(name) and os.access(name, os.X_OK) else shutil.which(name)


def run_environment():
    """The environment of the LAMMPS runs, as sphexlo.launch.run_lmp sets it: a LAMMPS
    of one's own ($SPHEXLO_LMP) runs in the environment as it is; the wheel's with the
    plugin $SPHEXLO_PLUGIN if set (a build not installed yet), else the installed one."""
    if os.environ.get("SPHEXLO_LMP"):
        return dict(os.environ)
    return launch.environment(plugin=os.environ.get("SPHEXLO_PLUGIN") or None)


def elf_program(cmd):
    """The first ELF executable of a command line (lmp, also behind `env ...`), or None
    (a Python launcher, for example)."""
    for word in cmd:
        path = which(word)
        if path and os.path.isfile(path):
            with open(path, "rb") as f:
                if f.read(4) == b"\x7fELF":
                    return path
    return None


def libmpi(path, env):
    """The libmpi that the loader gives the ELF object `path` in `env` (real path), or
    None."""
    proc = subprocess.run(["ldd", path], capture_output=True, text=True, env=env)
    match = re.search(r"^\s*libmpi\.so[.\d]*\s+=>\s+(\S+)", proc.stdout, re.M)
    return os.path.realpath(match.group(1)) if match and os.path.exists(match.group(1)) else None


def compilers(mpirun):
    """MPI C compiler wrappers to try, most likely match first: $SPHEXLO_MPICC, the
    mpicc beside the mpirun of the runs, beside this Python (the wheel's MPICH), on the
    PATH."""
    names = []
    if os.environ.get("SPHEXLO_MPICC"):
        names.append(os.environ["SPHEXLO_MPICC"])
    names += [os.path.join(os.path.dirname(os.path.realpath(mpirun)), "mpicc"),
              os.path.join(os.path.dirname(mpirun), "mpicc"),
              os.path.join(os.path.dirname(sys.executable), "mpicc"), "mpicc"]
    found = []
    for name in names:
        path = which(name)
        if path and path not in found:
            found.append(path)
    return found


def build_wrapper(directory, mpirun, lmp, env):
    """Compile count_collectives.c with the first MPI compiler whose libmpi is the one
    LAMMPS loads; skip the tests (with the reason) if there is none."""
    if shutil.which("ldd") is None:
        pytest.skip("no ldd to find the libmpi of LAMMPS")
    target = libmpi(lmp, env)
    if target is None:
        pytest.skip(f"{lmp} is not linked to a shared libmpi (ldd): a PMPI wrapper cannot "
                    "be preloaded")
    tried = []
    for cc in compilers(mpirun):
        out = os.path.join(directory, f"libcount_collectives.{len(tried)}.so")
        try:
            proc = subprocess.run([cc, "-shared", "-fPIC", "-O1", "-o", out, SOURCE, "-ldl"],
                                  capture_output=True, text=True, env=env, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as err:
            tried.append(f"{cc}: {err}")
            continue
        if proc.returncode != 0:
            tried.append(f"{cc}: compile failed: {proc.stderr.strip()[-300:]}")
            continue
        got = libmpi(out, env)
        if got == target:
            return out
        tried.append(f"{cc}: links {got}")
    pytest.skip(f"no MPI C compiler links the libmpi of LAMMPS ({target}); tried: "
                + ("; ".join(tried) or "none found (set SPHEXLO_MPICC)"))


@functools.lru_cache(maxsize=None)
def symbol_name(library, symbol):
    """A hidden function that the wrapper could only give as ?+0xOFFSET, named by
    addr2line when the object has its symbol table (a build not stripped by install)."""
    match = re.fullmatch(r"\?\+0x([0-9a-f]+)", symbol)
    if not match or shutil.which("addr2line") is None or not os.path.exists(library):
        return symbol
    proc = subprocess.run(["addr2line", "-f", "-C", "-e", library,
                           hex(int(match.group(1), 16) - 1)], capture_output=True, text=True)
    name = proc.stdout.splitlines()[0] if proc.returncode == 0 and proc.stdout else "??"
    return symbol if name.startswith("??") else f"{name} ({symbol})"


def read_counts(path):
    """{(library, symbol, collective, via, via_symbol): count} of one rank's file."""
    counts = Counter()
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            fields = line.rstrip("\n").split("\t")
            via = (fields[4], symbol_name(fields[4], fields[5])) if len(fields) >= 6 else ("", "")
            key = (fields[0], symbol_name(fields[0], fields[1]), fields[2]) + via
            counts[key] += int(fields[3])
    return counts


def is_plugin(path):
    return os.path.basename(path) == PLUGIN


def is_lammps(path, lmp):
    name = os.path.basename(path)
    return name.startswith("liblammps") or os.path.realpath(path) == os.path.realpath(lmp)


@pytest.fixture(scope="module")
def counted(tmp_path_factory):
    """The two counted runs: {"per_step": [{key: calls per step} per rank],
    "total": [{key: calls} per rank of the longer run], "lmp": path, "seconds": float}."""
    start = time.perf_counter()
    mpirun = which(launch.mpirun_command()[0])
    if mpirun is None:
        pytest.skip(f"no MPI launcher {launch.mpirun_command()[0]!r} (set SPHEXLO_MPIRUN)")
    env = run_environment()
    try:
        yield count_runs(tmp_path_factory, mpirun, env, start)
    finally:
        if not os.environ.get("SPHEXLO_LMP") and os.environ.get("SPHEXLO_PLUGIN"):
            link = os.path.join(env["LAMMPS_PLUGIN_PATH"], PLUGIN)  # made by launch.environment
            os.remove(link)
            os.rmdir(os.path.dirname(link))


def count_runs(tmp_path_factory, mpirun, env, start):
    lmp = elf_program(launch.lmp_command())
    if lmp is None:
        pytest.skip(f"no LAMMPS executable (ELF) in {launch.lmp_command()}")
    with open(os.path.join(EXAMPLE, "in.taylor3d")) as f:
        thermo = re.search(r"^thermo\s+(\d+)", f.read(), re.M)
    assert thermo and int(thermo.group(1)) > max(STEPS), \
        "in.taylor3d must write thermo output less often than every run length here"
    directory = tmp_path_factory.mktemp("collectives")
    wrapper = build_wrapper(str(directory), mpirun, lmp, env)
    counts = []
    for steps in STEPS:
        prefix = os.path.join(directory, f"counts.{steps}")
        # preloaded into the ranks only, not into mpirun
        cmd = (launch.mpirun_command() + ["-np", str(NPROCS), "env", f"LD_PRELOAD={wrapper}",
                                          f"SPHEXLO_COUNT_COLLECTIVES={prefix}",
                                          f"SPHEXLO_COUNT_VIA={PLUGIN}"]
               + launch.lmp_command()
               + ["-in", "in.taylor3d", "-log", "none", "-nocite", "-var", "nsteps", str(steps),
                  "-var", "dumpfile", os.path.join(directory, f"dump.{steps}")])
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              cwd=EXAMPLE, env=env, timeout=300)
        assert proc.returncode == 0, f"{' '.join(cmd)} failed:\n{proc.stdout[-3000:]}"
        loops = re.findall(r"Loop time of \S+ on (\d+) procs for (\d+) steps", proc.stdout)
        assert loops and loops[0] == (str(NPROCS), str(steps)), proc.stdout[-3000:]
        files = [f"{prefix}.{rank}" for rank in range(NPROCS)]
        missing = [p for p in files if not os.path.exists(p)]
        assert not missing, f"the wrapper wrote no {missing}:\n{proc.stdout[-2000:]}"
        counts.append([read_counts(p) for p in files])
    short, long = counts
    span = STEPS[1] - STEPS[0]
    per_step = [{k: (b[k] - a.get(k, 0)) / span for k in set(a) | set(b) if b[k] != a.get(k, 0)}
                for a, b in zip(short, long)]
    return {"per_step": per_step, "total": long, "lmp": lmp,
            "seconds": time.perf_counter() - start}


def plugin_keys(counts):
    """The plugin's calls: made by the plugin itself, or by LAMMPS below a plugin frame."""
    return {k: v for k, v in counts.items() if is_plugin(k[0]) or is_plugin(k[3])}


def label(key):
    library, symbol, collective, via, via_symbol = key
    where = f"{symbol} [{os.path.basename(library)}]"
    if via and not is_plugin(library):
        where += f" via {via_symbol}"
    return f"{where}: {collective}"


def table(counts):
    return "\n".join(f"  {v:7.3f}  {label(k)}" for k, v in
                     sorted(counts.items(), key=lambda kv: (-kv[1], label(kv[0]))))


def test_wrapper_sees_lammps_and_the_plugin(counted):
    """Proof that the interposition works: the wrapper saw collectives of liblammps (the
    neighbour-list check of every step among them) and of the plugin."""
    for rank, (total, per_step) in enumerate(zip(counted["total"], counted["per_step"])):
        lammps = sum(v for k, v in total.items() if is_lammps(k[0], counted["lmp"]))
        plugin = sum(plugin_keys(total).values())
        lammps_step = sum(v for k, v in per_step.items() if is_lammps(k[0], counted["lmp"])
                          and not is_plugin(k[3]))
        print(f"rank {rank}: {lammps} collectives of LAMMPS, {plugin} of the plugin in "
              f"{STEPS[1]} steps; per step: LAMMPS {lammps_step:.3f}, plugin "
              f"{sum(plugin_keys(per_step).values()):.3f} (counted runs: "
              f"{counted['seconds']:.1f} s)\n{table(plugin_keys(per_step))}")
        assert lammps > 0, f"rank {rank}: no collective of liblammps seen:\n{table(total)}"
        assert plugin > 0, f"rank {rank}: no collective of {PLUGIN} seen:\n{table(total)}"
        assert lammps_step > 0, f"rank {rank}: no per-step collective of LAMMPS:\n{table(per_step)}"


def test_at_most_one_plugin_collective_per_step(counted):
    """At most one collective per step made by the plugin's styles (directly, or through a
    LAMMPS helper they call), on every rank."""
    for rank, per_step in enumerate(counted["per_step"]):
        plugin = plugin_keys(per_step)
        total = sum(plugin.values())
        assert total <= 1.0 + 1e-9, (
            f"rank {rank}: {total:.3f} collectives per step by the plugin (at most 1), per "
            f"call site (calls per step, over steps {STEPS[0]}..{STEPS[1]}):\n{table(plugin)}")
