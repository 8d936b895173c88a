"""The Python side: sphexlo.run.Scene, sphexlo.analysis (MDAnalysis dumps, logs, plots)
and the sphexlo command line, on short runs of the example inputs."""

import os
import subprocess
import sys

import numpy as np
import pytest

from sphexlo import analysis, dumps, taylor
from sphexlo.fields import STANDARD
from sphexlo.run import FIELDS, Scene, replace_pair_coeff

from conftest import IRON, REPO, mpirun_command

EXAMPLES = os.path.join(REPO, "examples")
PLATE = os.path.join(EXAMPLES, "plate-impact", "in.plate_impact")
TAYLOR2D = os.path.join(EXAMPLES, "taylor-2d", "in.taylor2d")
TAYLOR3D = os.path.join(EXAMPLES, "taylor-3d", "in.taylor3d")
# the compute of in.plate_impact has 8 of the 11 fields
PLATE_FIELDS = "rho p e sxx syy szz seqv epsp"
PLATE_T_END = 2.0e-6  # 120 steps, 0.5 s
# 0.5 rho v^2 of the 20 mm flyer (640 particles of 7850 (0.5 mm)^3) at 200 m/s
PLATE_KINETIC = 0.5 * 640 * 7850.0 * 0.5e-3**3 * 200.0**2


# the step counts and energy bounds below were measured with the Monaghan viscosity; these
# tests are about the Python interface, so they keep it (the examples default to limited)
PLATE_VISCOSITY = "monaghan"


def soft_iron(path, yield_stress):
    """A copy of potentials/iron.sphexlo with another yield stress of ArmcoIron."""
    text = open(IRON).read()
    assert text.count("yield 0.6e9") == 1
    path.write_text(text.replace("yield 0.6e9", f"yield {yield_stress:g}"))
    return path


@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    """The plate-impact example to t = 2 us, run through the Python module with a
    progress callback; the scene stays open for the tests of this module."""
    workdir = tmp_path_factory.mktemp("plate")
    reports = []
    potentials = os.environ.get("LAMMPS_POTENTIALS")
    scene = Scene(PLATE, variables={"t_end": PLATE_T_END, "viscosity": PLATE_VISCOSITY}, workdir=workdir)
    scene.run(progress=reports.append, interval=0.02)
    scene.reports = reports
    scene.potentials_before = potentials
    yield scene
    scene.close()


def test_scene_runs_an_example_unchanged_from_another_directory(plate):
    """The example's material file path (../../potentials/iron.sphexlo) does not exist
    from the work directory; it is found in the package's material files."""
    assert plate.natoms == 2560
    assert plate.step == 120  # fix halt checks every 10 steps
    assert PLATE_T_END < plate.time < PLATE_T_END + 10 * 2.0e-8
    assert os.path.isfile(os.path.join(plate.workdir, "dump.plate_impact"))
    assert os.path.isfile(plate.log)
    assert os.environ.get("LAMMPS_POTENTIALS") == plate.potentials_before  # restored


def test_fields_match_the_dump_of_the_same_run(plate):
    """Scene.fields (compute sph/exlo/atom, extract_compute) against the dump that the
    input writes at its end, read with MDAnalysis: same atoms, values to the 10
    significant digits of the dump's format."""
    fields = plate.fields()
    dump = analysis.read_dump(os.path.join(plate.workdir, "dump.plate_impact"), fields=PLATE_FIELDS)
    assert dump["step"] == plate.step
    np.testing.assert_array_equal(fields["id"], dump["id"])
    # 10 digits of |x| < 0.06 m; y and z of 1e-30 m in the dump are wrapped to 0 by
    # the periodic boundaries in the 'run 0' of fields()
    np.testing.assert_allclose(fields["x"], dump["x"], rtol=0, atol=1e-11)
    np.testing.assert_allclose(fields["v"][:, 0], dump["vx"], rtol=1e-9, atol=1e-12)
    for name in PLATE_FIELDS.split():
        scale = np.abs(fields[name]).max()
        np.testing.assert_allclose(fields[name], dump[name], rtol=0, atol=1e-9 * scale, err_msg=name)
    # the total stress is -p I + S with a traceless S
    np.testing.assert_allclose(-fields["stress"][:, :3].mean(axis=1), fields["p"], rtol=0,
                               atol=1e-9 * np.abs(fields["p"]).max())
    np.testing.assert_array_equal(fields["stress"][:, 0], fields["sxx"])
    assert set(FIELDS) <= set(fields)
    assert fields["rho"].min() > 7000.0 and fields["epsp"].max() > 0.0


def test_energies_come_from_the_log(plate):
    """Energy series from the log (thermo column Time); fix halt prints no line for
    the step it stops at, the scene appends the fix's values for it."""
    history = plate.energies()
    assert history["fix_id"] == "int" and history["units"] == "si"
    assert list(history["step"]) == [0, 100, 120]
    assert history["time"][-1] == pytest.approx(plate.time, rel=1e-12)
    assert np.all(np.diff(history["time"]) > 0)
    assert history["kinetic"][0] == pytest.approx(PLATE_KINETIC, rel=1e-9)
    assert history["internal"][0] == 0.0
    assert history["internal"][-1] > 0.05 * PLATE_KINETIC
    np.testing.assert_allclose(history["total"], history["kinetic"] + history["internal"], rtol=1e-6)
    assert abs(history["total"][-1] / history["total"][0] - 1.0) < 1e-4
    # the log alone: the same rows up to the last thermo line
    from_log = analysis.energy_history(plate.log)
    assert list(from_log["step"][:2]) == [0, 100]


def test_progress_reports_and_does_not_change_the_run(plate, tmp_path):
    reports = plate.reports
    assert reports, "no progress report"
    steps = [r.step for r in reports]
    assert steps == sorted(set(steps))
    last = reports[-1]
    assert last.step == plate.step and last.time == pytest.approx(plate.time, rel=1e-12)
    assert last.end_time == PLATE_T_END and last.fraction == pytest.approx(plate.time / PLATE_T_END)
    assert last.dt > 0
    # the same run without the watcher thread: bitwise the same state
    with Scene(PLATE, variables={"t_end": PLATE_T_END, "viscosity": PLATE_VISCOSITY}, workdir=tmp_path).run() as quiet:
        a, b = quiet.fields(), plate.fields()
        for name in ("x", "v", "rho", "e", "stress", "epsp"):
            np.testing.assert_array_equal(a[name], b[name], err_msg=name)


def test_changing_the_yield_stress_between_runs(plate, tmp_path):
    """A modified copy of the material file with half the yield stress: the radial
    return caps the von Mises stress at the new Y0, and the plastic strain grows. In
    uniaxial strain the plastic strain behind the wave is eps_p = 2/3 eps_x - Y0/(3G),
    so at the same total strain halving Y0 adds 0.3 GPa / (3 * 80 GPa) = 1.25e-3; the
    peak (at the impact face) must grow by that within 30 % (measured 1.07e-3: the
    weaker target is struck at a slightly lower stress). The hydrodynamic material
    (chosen by name) carries no deviatoric stress at all."""
    base = plate.fields()
    soft_file = soft_iron(tmp_path / "soft.sphexlo", 0.3e9)
    with Scene(PLATE, variables={"t_end": PLATE_T_END, "viscosity": PLATE_VISCOSITY}, workdir=tmp_path / "soft",
               material_file=soft_file).run() as soft:
        weak = soft.fields()
    with Scene(PLATE, variables={"t_end": PLATE_T_END, "viscosity": PLATE_VISCOSITY}, workdir=tmp_path / "hydro",
               materials=["ArmcoIronHydro"]).run() as hydro:
        fluid = hydro.fields()
    assert base["seqv"].max() == pytest.approx(0.6e9, rel=1e-6)
    assert weak["seqv"].max() == pytest.approx(0.3e9, rel=1e-6)
    assert weak["epsp"].max() - base["epsp"].max() == pytest.approx(0.3e9 / (3 * 80.0e9), rel=0.3)
    assert np.count_nonzero(weak["epsp"]) > np.count_nonzero(base["epsp"])
    assert fluid["seqv"].max() == 0.0 and fluid["epsp"].max() == 0.0
    # the input file itself is untouched and no rewritten copy is left behind
    assert "../../potentials/iron.sphexlo" in open(PLATE).read()
    assert not [f for f in os.listdir(tmp_path / "soft") if f.startswith(".sphexlo-")]


def test_replace_pair_coeff_keeps_comments_and_rejects_scripts_without_it():
    text = "units si\npair_coeff * * ../a.sphexlo Iron   # the bar\npair_coeff * * b.sphexlo X Y\n"
    out = replace_pair_coeff(text, material_file="/m/c.sphexlo", materials=["A", "B"])
    assert out.splitlines() == ["units si", "pair_coeff * * /m/c.sphexlo A B # the bar",
                                "pair_coeff * * /m/c.sphexlo A B"]
    with pytest.raises(ValueError, match="no 'pair_coeff"):
        replace_pair_coeff("units si\n", material_file="x")


def taylor_line(log):
    """The values of the TAYLOR line that the Taylor inputs print."""
    line = [l for l in open(log) if l.startswith("TAYLOR")][-1].split()
    return dict(zip(line[1::2], map(float, line[2::2])))


@pytest.mark.parametrize("script, dx, dimension, t_end", [
    (TAYLOR3D, 1.0e-3, 3, 10.0e-6),
    (TAYLOR2D, 0.38e-3, 2, 10.0e-6),
])
def test_mdanalysis_reads_the_taylor_dumps(tmp_path, script, dx, dimension, t_end):
    """The Taylor examples, stopped at 10 us, write their final dump (3-D: id type x y
    z vx vy vz c_s[*]; 2-D: id type x y z vx vy c_s[*]). MDAnalysis reads both; the
    values agree with Scene.fields and the metrics with the TAYLOR line that LAMMPS
    prints, and with sphexlo.dumps.read_columns. The same
    2-D dump without its z column (MDAnalysis needs x y z) is read with z = 0."""
    dump = tmp_path / "final.dump"
    with Scene(script, variables={"t_end": t_end, "dumpfile": dump, "viscosity": PLATE_VISCOSITY},
               workdir=tmp_path).run() as scene:
        fields = scene.fields()
        history = scene.energies()
        length = scene.variable("length")
    frame = analysis.read_dump(dump)
    np.testing.assert_array_equal(frame["id"], fields["id"])
    np.testing.assert_array_equal(frame["type"], fields["type"])
    # the dump's 8 digits
    np.testing.assert_allclose(frame["x"], fields["x"], rtol=0, atol=1e-7 * np.abs(fields["x"]).max())
    np.testing.assert_allclose(frame["v"], fields["v"], rtol=0, atol=1e-7 * 221.0)
    for name in STANDARD:  # the fields the examples dump
        scale = max(np.abs(fields[name]).max(), 1e-30)
        np.testing.assert_allclose(frame[name], fields[name], rtol=0, atol=1e-7 * scale, err_msg=name)
    if dimension == 2:
        assert np.all(frame["x"][:, 2] == 0.0) and np.all(frame["v"][:, 2] == 0.0)
        lines = dump.read_text().splitlines()
        columns = lines[8].split()[2:]
        k = columns.index("z")
        flat = tmp_path / "noz.dump"
        flat.write_text("\n".join(lines[:8] + [" ".join(lines[8].split()[:2 + k] + lines[8].split()[3 + k:])]
                                  + [" ".join(l.split()[:k] + l.split()[k + 1:]) for l in lines[9:]]) + "\n")
        assert "z" not in analysis.dump_columns(flat)
        no_z = analysis.read_dump(flat)
        for name in ("x", "v", "rho", "stress"):
            np.testing.assert_array_equal(no_z[name], frame[name], err_msg=name)

    printed = taylor_line(scene.log)
    result = analysis.taylor_metrics(str(dump), dx, dimension=dimension)
    # the dump's 8 digits, 1e-7 of the scale as above (the 1e-6 dx of before, 3.8e-10, was
    # below the 5e-10 a dumped coordinate of 0.0234 m can be rounded by)
    assert result["length"] == pytest.approx(length, abs=1e-7 * length)
    assert result["length"] * 1e3 == pytest.approx(printed["length_mm"], abs=1e-3)
    assert result["footprint"] * 1e3 == pytest.approx(printed["footprint_mm"], abs=1e-3)
    if dimension == 3:
        positions = dumps.read_columns(str(dump), ())["x"]
        np.testing.assert_array_equal(positions, frame["x"])

    # energies: column v_time of the example; wall work is zero for a static wall
    assert history["time"][-1] == pytest.approx(printed["time_us"] * 1e-6, abs=0.006e-6)
    assert abs(history["total"][-1] / history["total"][0] - 1.0) < 1e-3
    assert history["kinetic"][-1] < history["kinetic"][0]


def test_iter_dump_reads_every_frame(tmp_path):
    """A dump with several frames (written every 20 steps by a script line added to a
    copy of the plate-impact input): one frame per output, steps in order."""
    script = tmp_path / "in.plate"
    text = open(PLATE).read().replace(
        "thermo          100",
        "thermo          100\ndump            d all custom 20 frames.dump id x y z vx vy vz c_s[*]")
    script.write_text(text)
    with Scene(script, variables={"t_end": 1.0e-6}, workdir=tmp_path).run() as scene:
        last = scene.fields()
        steps = scene.step
    frames = list(analysis.iter_dump(tmp_path / "frames.dump", fields=PLATE_FIELDS))
    assert [f["step"] for f in frames] == list(range(0, steps + 1, 20))
    assert frames[0]["rho"].min() == frames[0]["rho"].max() == 7850.0
    np.testing.assert_allclose(frames[-1]["x"], last["x"], rtol=1e-5, atol=1e-12)
    np.testing.assert_allclose(frames[-1]["v"], last["v"], rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError, match="3 field names for 8 unnamed compute columns"):
        analysis.read_dump(tmp_path / "frames.dump", fields="rho p e")


def test_read_log_joins_runs(tmp_path):
    """Runs are joined; the first line of a run repeats the last of the one before."""
    log = tmp_path / "log.test"
    log.write_text("units si\nfix int all sph/exlo\nvariable t equal time\n"
                   "   Step          v_t          f_int[1]       f_int[2]\n"
                   "         0   0              2.0            0\n"
                   "        10   1.0e-6         1.5            0.5\n"
                   "Loop time of 0.1 on 1 procs for 10 steps with 8 atoms\n"
                   "   Step          v_t          f_int[1]       f_int[2]\n"
                   "        10   1.0e-6         1.5            0.5\n"
                   "        20   2.0e-6         1.0            1.0\n"
                   "Loop time of 0.1 on 1 procs for 10 steps with 8 atoms\n")
    thermo = analysis.read_log(log)
    assert list(thermo) == ["Step", "v_t", "f_int[1]", "f_int[2]"]
    history = analysis.energy_history(log)
    assert list(history["step"]) == [0, 10, 20]
    np.testing.assert_allclose(history["time"], [0.0, 1e-6, 2e-6])
    np.testing.assert_allclose(history["total"], [2.0, 2.0, 2.0])
    # a later run with another thermo_style: its extra column is NaN before it
    log.write_text(log.read_text() + "   Step          v_t          f_int[1]       f_int[2]   c_x\n"
                   "        30   3.0e-6         1.0            1.0        7.0\n"
                   "Loop time of 0.1 on 1 procs for 10 steps with 8 atoms\n")
    thermo = analysis.read_log(log)
    np.testing.assert_array_equal(thermo["c_x"], [np.nan, np.nan, np.nan, 7.0])
    log.write_text(log.read_text().replace("v_t ", "Dt  "))
    with pytest.raises(ValueError, match="no time column"):
        analysis.energy_history(log)


def test_plots_are_png(plate, tmp_path):
    fields = plate.fields()
    for path in (analysis.plot_energy(plate.energies(), tmp_path / "energy.png"),
                 analysis.plot_field(fields, "sxx", tmp_path / "sxx.png", axis="x", spacing=0.5e-3)):
        assert open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(KeyError, match="no field"):
        analysis.plot_field(fields, "temperature", tmp_path / "t.png")


def test_fields_gathered_from_two_ranks(tmp_path):
    """Under mpirun every rank gets all atoms, sorted by ID, the same as in the dump;
    the script ends without closing the scene (the exit handler finalizes MPI, else
    rank 0 would be ended by rank 1 leaving first)."""
    code = f"""
import numpy as np
from sphexlo import analysis
from sphexlo.run import Scene
scene = Scene({PLATE!r}, variables={{"t_end": 1.0e-6}}, workdir={str(tmp_path)!r}).run()
fields = scene.fields()
rank = scene.lmp.extract_setting("world_rank")
nprocs = scene.lmp.extract_setting("world_size")
if rank == 0:
    dump = analysis.read_dump({str(tmp_path / "dump.plate_impact")!r}, fields={PLATE_FIELDS!r})
    assert (dump["id"] == fields["id"]).all()
    assert np.abs(dump["x"] - fields["x"]).max() < 1e-11
    assert np.abs(dump["p"] - fields["p"]).max() < 1e-9 * np.abs(fields["p"]).max()
print("rank", rank, "of", nprocs, "atoms", len(fields["id"]), flush=True)
"""
    cmd = mpirun_command() + ["-np", "2", sys.executable, "-c", code]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert sorted(l for l in out.stdout.splitlines() if l.startswith("rank")) == [
        "rank 0 of 2 atoms 2560", "rank 1 of 2 atoms 2560"]


def sphexlo_cli(*args, cwd=None):
    exe = os.path.join(os.path.dirname(sys.executable), "sphexlo")
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def test_cli_run_analyze_plot(tmp_path):
    """The installed sphexlo script: run the 3-D Taylor example to 5 us with a progress
    display, then analyse and plot what it wrote."""
    out = sphexlo_cli("run", TAYLOR3D, "-var", "t_end", "5e-6", "-var", "dumpfile", "final.dump",
                      "--workdir", tmp_path, "--interval", "0.1")
    assert out.returncode == 0, out.stderr
    assert "finished in.taylor3d: 2400 particles" in out.stdout
    assert "kinetic" in out.stdout and "total" in out.stdout
    status = [l for l in out.stderr.splitlines() if l.startswith("step")]
    assert status and "% of end time 5e-06" in status[-1] and "dt" in status[-1]
    assert (tmp_path / "final.dump").is_file() and (tmp_path / "log.lammps").is_file()

    out = sphexlo_cli("analyze", tmp_path / "final.dump")
    assert out.returncode == 0, out.stderr
    names = [l.split()[0] for l in out.stdout.splitlines()[2:]]
    assert {"rho", "p", "seqv", "epsp", "x[2]", "v[2]", "type"} <= set(names)

    out = sphexlo_cli("analyze", tmp_path / "final.dump", "--taylor", "1e-3")
    assert out.returncode == 0, out.stderr
    printed = taylor_line(tmp_path / "log.lammps")
    sph = [l for l in out.stdout.splitlines() if l.startswith("SPH-EXLO")][0].split()
    assert float(sph[1]) == pytest.approx(printed["length_mm"], abs=0.01)

    for args, png in ((["plot", "log.lammps", "-o", "energy.png"], "energy.png"),
                      (["plot", "final.dump", "--field", "szz", "--axis", "z", "--spacing",
                        "1e-3", "-o", "szz.png"], "szz.png"),
                      (["plot", "final.dump", "--taylor", "1e-3", "-o", "profile.png"], "profile.png")):
        out = sphexlo_cli(*args, cwd=tmp_path)
        assert out.returncode == 0, out.stderr
        assert open(tmp_path / png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"

    out = sphexlo_cli("run", tmp_path / "missing.in")
    assert out.returncode == 1 and "not found" in out.stderr
    out = sphexlo_cli("plot", "final.dump", "--field", "nope", cwd=tmp_path)
    assert out.returncode == 1 and "--field nope: no such column" in out.stderr
