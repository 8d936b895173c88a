"""The vector pair loop against the scalar reference, and the threads of the pair loop.

The vector loop (pair_style sph/exlo ... loop vector, the default) evaluates the same pair
routine as the scalar loop (loop scalar) on blocks of neighbours and accumulates in the
same order, so the two give the same states; the bound is 1e-12 relative per column, the
agreement the vector loop must keep with the reference. Threads (package omp N) split
the neighbour list and reduce per-thread sums, which re-orders floating-point sums: the
bound is 1e-12 relative after the short runs here, where the re-ordered round-off of
1e-16 per evaluation has not grown beyond it."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO
from sphexlo.dumps import read_dump
from sphexlo.launch import run_lmp
from scenes import two_blocks

from sphexlo import launch

# the two-block collision of the parallel tests, next to a wall of mirror particles:
# migration, re-neighbouring, plasticity, wall mirrors and compression in one short run
RUN = """
fix             w all wall/sph/exlo ylo -0.5e-3
run             100
dump            d all custom 1 ${out} id f_site[1] f_site[2] f_site[3] x y z vx vy vz f_int[1] f_int[2] f_int[3] f_int[4] f_int[5] f_int[6] f_int[7] f_int[8] f_int[9]
dump_modify     d sort id format float %.17g
run             0
"""


WALL = "fix             w all wall/sph/exlo ylo -0.5e-3\n"


def scene_text(pair_options, fix_options="", package="", steps=100, wall=True, bodies=1):
    """bodies = 2: the blocks are atom types 1 and 2 of the same material, two bodies for
    the keyword contact type."""
    run = RUN.replace("run             100", f"run             {steps}")
    if not wall:
        run = run.replace(WALL, "")
    scene = two_blocks(pair_options, fix_options, "-200.0 -20.0 0")
    if bodies == 2:
        for one, other in [("create_box      1 box", "create_box      2 box"),
                           ("create_atoms    1 region b", "create_atoms    2 region b"),
                           ("mass            1 ", "mass            * "),
                           (" ArmcoIron\n", " ArmcoIron ArmcoIron\n")]:
            assert one in scene, one
            scene = scene.replace(one, other)
    return package + "\n" + scene + run


COLUMNS = ["x", "y", "z", "vx", "vy", "vz"] + [f"f_int[{k}]" for k in range(1, 10)]

# every set of pair terms the loop is specialised on, each viscosity model and kernel
OPTIONS = [
    ("monaghan", "viscosity monaghan", ""),
    ("limited", "viscosity limited", ""),
    ("balsara", "viscosity balsara", ""),
    ("wendland2", "kernel wendland2 viscosity limited", ""),
    ("wendland4", "kernel wendland4", ""),
    ("artificial stress", "artificial_stress 0.3 4", ""),
    ("correction", "correction yes", ""),
    ("average form", "momentum average", ""),
    # a solid block with free surfaces under density summation: the density deficit at
    # the surfaces pulls the blocks together and the energy balance falls by 25 % by
    # step 90, which the default energy watchdog stops; this test compares the loops,
    # so the watchdog is off here (doc/src/extremes.rst, energy watchdog)
    ("summation", "density summation", "energy_check off"),
    ("xsph", "viscosity limited", "xsph 0.5"),
]


def by_site(snapshot):
    order = np.lexsort((snapshot["f_site[3]"], snapshot["f_site[2]"], snapshot["f_site[1]"]))
    return {name: values[order] for name, values in snapshot.items()}


def max_relative_difference(a, b):
    worst = 0.0
    for name in COLUMNS:
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        if scale > 0.0:
            worst = max(worst, np.abs(a[name] - b[name]).max() / scale)
    return worst


def run_counted(tmp_path, name, pair_options, fix_options="", package="", steps=100, wall=True,
                bodies=1):
    """The scene in a Python child process; returns the snapshot and which loop evaluated
    the real pairs: (vector evaluations, scalar evaluations, threads of the last vector
    one, fewest threads of a per-atom loop of the pair's last evaluation, the same of fix
    sph/exlo's last step), from the pair style's extract counters. A child process, not this one: a LAMMPS
    started in the test process would initialise MPI there (as a singleton), and the
    mpirun of a later test would inherit that MPI's environment (seen with Open MPI)."""
    script = tmp_path / f"in.{name}"
    script.write_text(scene_text(pair_options, fix_options, package, steps, wall, bodies))
    out = tmp_path / f"{name}.dump"
    code = f"""
import json
import sphexlo
lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite", "-var", "out", {str(out)!r}])
lmp.file({str(script)!r})
loops = [lmp.extract_pair(key) for key in
         ("sph/exlo:vector_loops", "sph/exlo:scalar_loops", "sph/exlo:loop_threads",
          "sph/exlo:atom_threads", "sph/exlo:fix_atom_threads")]
lmp.close()
print("LOOPS", json.dumps(loops))
"""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    line = next(l for l in proc.stdout.splitlines() if l.startswith("LOOPS "))
    loops = tuple(json.loads(line[len("LOOPS "):]))
    return by_site(read_dump(out, packed=False)), loops


# the evaluations of the scene's 100 + 0 steps: set-up and step of each run; the default
# thermo output (press at the first and last step of a run) needs a virial tallied pair
# by pair, which the vector loop leaves to the scalar one on those evaluations
EVALUATIONS = 100 + 2
THERMO_EVALUATIONS = 3


def run_scene(tmp_path, name, pair_options, fix_options="", package="", nprocs=1):
    script = tmp_path / f"in.{name}"
    script.write_text(scene_text(pair_options, fix_options, package))
    out = tmp_path / f"{name}.dump"
    run_lmp(str(script), {"out": out}, workdir=tmp_path, nprocs=nprocs)
    return by_site(read_dump(out, packed=False))


@pytest.mark.parametrize("label,pair_options,fix_options", OPTIONS, ids=[o[0] for o in OPTIONS])
def test_vector_loop_matches_scalar_reference(tmp_path, label, pair_options, fix_options):
    """100 steps with each loop. Bound 1e-12 relative (measured: 0, the same sums). The
    counters of the pair style show that each loop ran: loop scalar only the scalar one;
    loop vector the vector one on every evaluation but those of the thermo output."""
    scalar, (v_count, s_count, *_threads) = run_counted(tmp_path, "scalar", pair_options + " loop scalar",
                                                       fix_options)
    assert v_count == 0 and s_count >= EVALUATIONS
    vector, (v_count, s_count, *_threads) = run_counted(tmp_path, "vector", pair_options + " loop vector",
                                                       fix_options)
    assert v_count >= EVALUATIONS - THERMO_EVALUATIONS and s_count <= THERMO_EVALUATIONS, (v_count, s_count)
    diff = max_relative_difference(scalar, vector)
    print(f"{label}: vector vs scalar max relative difference {diff:.3e}")
    assert diff <= 1e-12
    assert scalar["f_int[9]"].max() > 0.0, "the scene should exercise plasticity"


# (label, pair options, fix options, wall). Summed density is not made for the free
# surfaces of this scene: the density deficit there pulls the blocks together and the
# energy balance drifts by 30 % in 40 steps, so its watchdog is off (the test compares
# threads, not physics). It runs without the wall: at rest on the wall the summed
# pressure is zero to round-off, and its sign decides whether the wall holds a particle
# (sph_exlo_mirror.h), so the round-off of any change of the order of the sums moves
# whole image layers (1 vs 2 threads: 0.45 relative after one step, as on main before
# density summation was threaded; without the wall 2e-13 after 100 steps)
THREADED_OPTIONS = [
    ("monaghan", "viscosity monaghan", "", True, 1),
    ("limited", "viscosity limited", "", True, 1),
    ("density summation", "viscosity limited density summation", "energy_check off", False, 1),
    ("correction conservative", "viscosity limited correction conservative", "", True, 1),
    ("correction full", "viscosity limited correction full", "", True, 1),
    # the blocks as two bodies: the collision is the contact of pair sph/exlo, with friction
    ("contact", "viscosity limited contact type friction 0.3", "", True, 2),
]


@pytest.mark.parametrize("label,pair_options,fix_options,wall,bodies", THREADED_OPTIONS,
                         ids=[o[0] for o in THREADED_OPTIONS])
def test_two_threads_match_one(tmp_path, label, pair_options, fix_options, wall, bodies):
    """package omp 1 against package omp 2 on one rank. Bound 1e-12 relative. The pair
    style's counters show that the vector loop ran on 1 and on 2 threads, and so did every
    per-atom loop of the step (the pair's: sums, brackets, wall holds, rates, and the
    pairs of density summation, of the moment matrices and of contact; the fix's: predictor,
    corrector, signal speeds); a plugin built without OpenMP (SPHEXLO_OPENMP=OFF) runs one
    thread, and the test says so. Density summation and the moment matrices add the
    shares of neighbours per thread, so their sums differ in the last bits."""
    one, (v_one, _s, threads_one, atoms_one, fix_one) = run_counted(
        tmp_path, "one", pair_options, fix_options, package="package omp 1", wall=wall,
        bodies=bodies)
    two, (v_two, _s, threads_two, atoms_two, fix_two) = run_counted(
        tmp_path, "two", pair_options, fix_options, package="package omp 2", wall=wall,
        bodies=bodies)
    assert atoms_one == 1 and fix_one == 1, (atoms_one, fix_one)
    if "conservative" in label:
        # the corrected kernel gradient runs the scalar loop (one thread) only
        assert v_one == 0 and v_two == 0
    else:
        assert v_one > 0 and v_two > 0 and threads_one == 1
        if threads_two == 1:
            pytest.fail("package omp 2 ran the pair loop on one thread: is the plugin built with OpenMP?")
        assert threads_two == 2
    assert atoms_two == 2 and fix_two == 2, (
        f"a per-atom loop ran on fewer threads than the rank has: pair {atoms_two}, fix {fix_two}")
    diff = max_relative_difference(one, two)
    print(f"{label}: 1 vs 2 threads max relative difference {diff:.3e}")
    assert diff <= 1e-12


def test_ranks_and_threads_agree_on_taylor(tmp_path):
    """The 3-D Taylor example for 100 steps on 2 ranks x 1 thread and on 1 rank x 2
    threads. Bound 1e-12 relative on positions and velocities of the final dump (the
    example's dump, written here with all 17 digits)."""
    example = os.path.join(REPO, "examples", "taylor-3d")
    text = open(os.path.join(example, "in.taylor3d")).read()
    assert "format float %.8g" in text
    full = tmp_path / "in.taylor3d"
    full.write_text(text.replace("format float %.8g", "format float %.17g")
                    .replace("../../potentials/", os.path.join(REPO, "potentials") + "/"))
    dumps = {}
    for label, nprocs, threads in (("ranks", 2, 1), ("threads", 1, 2)):
        dump = tmp_path / f"{label}.dump"
        out = launch.run_lmp(full, {"nsteps": 100, "dumpfile": dump}, nprocs=nprocs,
                             args=("-pk", "omp", str(threads))).output
        assert f"with {nprocs} MPI tasks x {threads} OpenMP threads" in out
        dumps[label] = read_dump(dump, packed=False)
    a, b = dumps["ranks"], dumps["threads"]
    assert len(a["id"]) == len(b["id"]) == 2400
    worst = 0.0
    for name in ("x", "y", "z", "vx", "vy", "vz"):
        scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
        worst = max(worst, np.abs(a[name] - b[name]).max() / scale)
    print(f"Taylor 2 ranks x 1 thread vs 1 rank x 2 threads: max relative difference {worst:.3e}")
    assert worst <= 1e-12


def test_unknown_loop_is_an_error(tmp_path):
    script = tmp_path / "in.bad"
    script.write_text(scene_text("loop fast"))
    with pytest.raises(RuntimeError) as error:
        run_lmp(str(script), {"out": tmp_path / "bad.dump"}, workdir=tmp_path)
    assert "pair_style sph/exlo" in str(error.value) and "loop" in str(error.value)
    assert "fast" in str(error.value)
