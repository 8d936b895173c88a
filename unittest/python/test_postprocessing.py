"""The Python post-processing: the field schema against the compute, the module layout
(no import cycles), and the dump readers and the sphexlo command line on damaged,
reordered and named dumps and on bad options (no traceback, no silent wrong answer)."""

import ast
import math
import os
import re
import warnings

import numpy as np
import pytest

import sphexlo
from sphexlo import analysis, cli, dumps, taylor

# the modules the split added are imported where they are used, so that the tests of
# behaviour (which use analysis, cli and taylor) also run against an older package


def _module(name):
    import importlib

    return importlib.import_module(f"sphexlo.{name}")

from conftest import REPO

PACKAGE = os.path.dirname(os.path.abspath(sphexlo.__file__))
SOURCE_PACKAGE = os.path.join(REPO, "python", "sphexlo")


# ------------------------------------------------------------------ field schema


def _box(lmp):
    for cmd in ["units si", "atom_style atomic", "region box block 0 1 0 1 0 1",
                "create_box 1 box"]:
        lmp.command(cmd)


def test_every_schema_field_is_accepted_by_the_compute(lmp):
    """Every name of sphexlo.fields is a field of compute sph/exlo/atom, at run time, and
    gives the quantity its schema names: on a block of ArmcoIron at rest at rho0 (set up
    with run 0) each field has its closed-form value (rho0; zero pressure, energy, stress,
    plastic strain and damage; bulk sound speed c0; longitudinal speed
    sqrt(c0^2 + 4 G / (3 rho0))), the same alone as in the compute of all fields."""
    from conftest import IRON

    fields = _module("fields")
    for cmd in ["units si", "atom_style atomic", "lattice sc 1.0e-3", "region box block 0 4 0 4 0 4",
                "create_box 1 box", "create_atoms 1 box", "mass 1 7.85e-6",
                "pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron",
                "fix int all sph/exlo cfl 0.3"]:
        lmp.command(cmd)
    for k, name in enumerate(fields.FIELDS):
        lmp.command(f"compute f{k} all sph/exlo/atom {name}")
    lmp.command(f"compute all_fields all sph/exlo/atom {' '.join(fields.FIELDS)}")
    lmp.command("run 0")
    rho0, c0, shear = 7850.0, 3630.0, 80.0e9
    expected = dict.fromkeys(fields.FIELDS, 0.0)
    expected.update(rho=rho0, cs=c0, cl=(c0**2 + 4.0 * shear / (3.0 * rho0)) ** 0.5)
    n = lmp.extract_setting("nlocal")
    every = lmp.numpy.extract_compute("all_fields", 1, 2)[:n]
    for k, name in enumerate(fields.FIELDS):
        alone = lmp.numpy.extract_compute(f"f{k}", 1, 1)[:n]
        np.testing.assert_array_equal(alone, every[:, k], err_msg=name)
        np.testing.assert_allclose(alone, expected[name], rtol=1e-12, atol=0.0, err_msg=name)


def test_the_compute_knows_no_field_beyond_the_schema(lmp):
    """An unknown name is refused, and the list of known fields in the compute's error
    message is the schema, in its order."""
    fields = _module("fields")
    _box(lmp)
    with pytest.raises(Exception) as err:
        lmp.command("compute bad all sph/exlo/atom rho nosuchfield")
    message = str(err.value)
    assert "unknown field nosuchfield" in message
    known = re.search(r"known: ([^)]*)\)", message).group(1).split()
    assert tuple(known) == fields.FIELDS


def test_schema_records():
    fields = _module("fields")
    assert len(fields.SCHEMA) == len(fields.FIELDS) == 14
    assert fields.STANDARD == ("rho", "p", "e", "sxx", "syy", "szz", "sxy", "sxz", "syz",
                               "seqv", "epsp")
    assert fields.field("cl").unit == "m/s"
    with pytest.raises(KeyError, match="no field 'rhoo'"):
        fields.field("rhoo")
    assert fields.colname_arguments(["rho", "p"]) == "colname c_s[1] rho colname c_s[2] p"


# --------------------------------------------------------------------- layout


def _package_imports(path):
    """The sphexlo submodules a module imports, anywhere in it (functions included)."""
    tree = ast.parse(open(path).read())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level == 1 or module.startswith("sphexlo"):
                base = module[len("sphexlo"):].lstrip(".") if node.level == 0 else module
                if base:
                    found.add(base.split(".")[0])
                else:
                    found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("sphexlo."):
                    found.add(alias.name.split(".")[1])
    return found


def _import_graph(directory):
    modules = {f[:-3] for f in os.listdir(directory) if f.endswith(".py") and f != "__init__.py"}
    return {m: _package_imports(os.path.join(directory, m + ".py")) & modules for m in modules}


@pytest.mark.parametrize("directory", [PACKAGE, SOURCE_PACKAGE])
def test_no_module_imports_one_that_imports_it_back(directory):
    """No cycle among the submodules (every submodule imports the package itself,
    which is not counted)."""
    if not os.path.isdir(directory):
        pytest.skip("no such directory")
    graph = _import_graph(directory)

    def reach(start):
        seen, todo = set(), list(graph[start])
        while todo:
            m = todo.pop()
            if m not in seen:
                seen.add(m)
                todo += graph[m]
        return seen

    cycles = sorted(m for m in graph if m in reach(m))
    assert not cycles, f"modules on an import cycle: {cycles} (graph: {graph})"
    assert graph["fields"] == set(), "sphexlo.fields must be a leaf"
    assert graph["profiles"] == set()
    assert "analysis" not in set().union(*graph.values()), "nothing imports the compatibility module"


def test_analysis_is_a_thin_alias():
    """sphexlo.analysis defines nothing: each of its names is the object of the module
    that defines it."""
    from sphexlo import dumps, logs, plots, profiles

    homes = {"layer_profile": profiles, "front_position": profiles, "read_dump": dumps,
             "iter_dump": dumps, "read_columns": dumps, "dump_columns": dumps,
             "field_names": dumps, "is_dump": dumps, "summary": dumps, "read_log": logs,
             "energy_history": logs, "plot_energy": plots, "plot_field": plots}
    for name, module in homes.items():
        assert getattr(analysis, name) is getattr(module, name), name
    assert analysis.taylor_metrics is taylor.measure
    assert sorted(analysis.__all__) == sorted(list(homes) + ["taylor_metrics", "IncompleteFrameWarning"])


# ---------------------------------------------------------------- test dumps

DX = 1.0e-3


def bar_positions(nz=12, radius=3.0e-3):
    """Lattice sites of a small bar on the wall z = 0, as in examples/taylor-3d."""
    ticks = (np.arange(-4, 4) + 0.5) * DX
    pts = [(x, y, (k + 0.5) * DX) for x in ticks for y in ticks for k in range(nz)
           if math.hypot(x, y) < radius]
    return np.array(pts)


def write_dump(path, frames, columns, values_of):
    """A dump custom text file: frames = steps; values_of(step) -> (N, ncol) array."""
    with open(path, "w") as f:
        for step in frames:
            values = values_of(step)
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(values)}\n"
                    "ITEM: BOX BOUNDS ss ss ss\n-0.01 0.01\n-0.01 0.01\n0 0.02\n"
                    f"ITEM: ATOMS {' '.join(columns)}\n")
            for row in values:
                f.write(" ".join(f"{v:.10g}" for v in row) + "\n")
    return path


STATE = ["rho", "p", "e", "sxx", "syy", "szz", "sxy", "sxz", "syz", "seqv", "epsp"]


def bar_values(step):
    """id type x y z vx vy vz and 11 fields with recognisable values."""
    x = bar_positions()
    n = len(x)
    ids = np.arange(1, n + 1)
    state = np.column_stack([7850.0 + 0 * ids, 1.0e9 + ids, 100.0 + ids] +
                            [1.0e6 * (k + 1) + ids for k in range(8)])
    return np.column_stack([ids, np.ones(n), x, 0 * x[:, :2], -221.0 + 0 * ids + step, state])


BASE_COLUMNS = "id type x y z vx vy vz".split()


@pytest.fixture
def unnamed(tmp_path):
    columns = BASE_COLUMNS + [f"c_s[{k}]" for k in range(1, 12)]
    return write_dump(tmp_path / "dump.unnamed", [0, 100, 200], columns, bar_values)


@pytest.fixture
def named(tmp_path):
    return write_dump(tmp_path / "dump.named", [0, 100, 200], BASE_COLUMNS + STATE, bar_values)


def truncate(path, keep_lines_of_last=5):
    """Cut a dump inside its last frame (a few atom lines and half a line kept)."""
    text = open(path).read()
    start = text.rindex("ITEM: ATOMS")
    cut = start
    for _ in range(keep_lines_of_last + 1):
        cut = text.index("\n", cut) + 1
    with open(path, "w") as f:
        f.write(text[:cut + 7])
    return path


def run_cli(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return rc, out, err


# ---------------------------------------------- item 7: columns by name or refuse


def test_reordered_compute_columns_are_not_labelled_by_position(tmp_path, capsys):
    """A dump whose 11 compute columns are in another order (here p first): nothing is
    shown under 'rho'; the columns keep their names and a note says how to name them."""
    columns = BASE_COLUMNS + [f"c_s[{k}]" for k in range(1, 12)]
    order = [1, 0] + list(range(2, 11))  # p rho e ...

    def values(step):
        v = bar_values(step)
        return np.column_stack([v[:, :8], v[:, 8:][:, order]])

    path = write_dump(tmp_path / "dump.reordered", [0], columns, values)
    frame = analysis.read_dump(path)
    assert "rho" not in frame and "p" not in frame
    np.testing.assert_array_equal(frame["c_s[1]"], values(0)[:, 8])
    rc, out, err = run_cli(capsys, "analyze", path)
    assert rc == 0
    assert not re.search(r"^rho\s", out, re.M)
    assert re.search(r"^c_s\[1\]\s", out, re.M)
    assert "carry no names" in out and "dump_modify colname" in out
    # the user names them in the order of the compute
    names = " ".join(STATE[k] for k in order)
    rc, out, _ = run_cli(capsys, "analyze", path, "--fields", names)
    rho_row = re.search(r"^rho\s+(\S+)", out, re.M).group(1)
    assert float(rho_row) == 7850.0


def test_named_columns_are_read_by_their_header_names(named, capsys):
    dumps = _module("dumps")
    frame = dumps.read_dump(named)
    assert float(frame["rho"][0]) == 7850.0
    assert frame["stress"].shape == (len(frame["id"]), 6)
    np.testing.assert_array_equal(frame["stress"][:, 0], frame["sxx"])
    # the names the dump has need no --fields (given anyway, they must agree)
    assert dumps.field_names(dumps.dump_columns(named), STATE) == {}
    with pytest.raises(ValueError, match="1 field names for 0 unnamed compute columns"):
        dumps.field_names(dumps.dump_columns(named), ["rho2"])
    rc, out, _ = run_cli(capsys, "analyze", named)
    assert rc == 0 and re.search(r"^epsp\s", out, re.M) and "carry no names" not in out


# ------------------------------------------------------ item 8: incomplete frames


def test_truncated_last_frame_is_reported(unnamed, capsys):
    truncate(unnamed)
    with pytest.warns(UserWarning, match="last frame is incomplete"):
        frame = analysis.read_dump(unnamed)
    assert frame["step"] == 100
    rc, out, err = run_cli(capsys, "analyze", unnamed)
    assert rc == 0
    assert "the last frame is incomplete" in err and "step 200" in err
    assert "step 100" in out


def test_taylor_prints_the_step_it_measured(named, capsys):
    rc, out, _ = run_cli(capsys, "taylor", named, "--dx", DX)
    assert rc == 0
    assert "step 200" in out
    assert "final length" in out


# ----------------------------------------------------- item 13: CLI input checks


def test_single_truncated_frame_and_header_only_are_clear_errors(tmp_path, capsys):
    single = write_dump(tmp_path / "dump.single", [0], BASE_COLUMNS + STATE, bar_values)
    truncate(single)
    rc, _, err = run_cli(capsys, "analyze", single)
    assert rc == 1 and "no complete frame" in err and "step 0" in err
    header = tmp_path / "dump.header"
    text = open(write_dump(tmp_path / "d", [0], BASE_COLUMNS + STATE, bar_values)).read()
    header.write_text(text[:text.index("ITEM: ATOMS")])
    rc, _, err = run_cli(capsys, "analyze", header)
    assert rc == 1 and "no complete frame" in err


@pytest.mark.parametrize("frame", [7, -9])
def test_frame_out_of_range(named, capsys, frame):
    rc, _, err = run_cli(capsys, "analyze", named, "--frame", frame)
    assert rc == 1
    assert f"--frame {frame}" in err and "3 complete frames" in err


@pytest.mark.parametrize("argv,message", [
    (["taylor", "{dump}", "--dx", "0"], "--dx 0.0: the spacing must be a positive number"),
    (["taylor", "{dump}", "--dx", "nan"], "--dx nan: the spacing must be a positive number"),
    (["taylor", "{dump}", "--dx=-1e-3"], "--dx -0.001: the spacing must be a positive"),
    (["taylor", "{dump}", "--dx", "1e9"], "is not smaller than the extent"),
    (["taylor", "{dump}", "--dx", "1e-5"], "differs by more than a factor 10"),
    (["analyze", "{dump}", "--taylor", "0"], "--taylor 0.0: the spacing must be a positive"),
    (["plot", "{dump}", "--field", "p", "--spacing", "0"], "--spacing 0.0: the spacing must"),
    (["plot", "{dump}", "--field", "p", "--spacing", "-1"], "--spacing -1.0: the spacing must"),
    (["analyze", "{dump}", "--taylor", "1e-3", "--dimension", "2"],
     "--dimension 2, but the particles are 3-D"),
    (["taylor", "{dump}", "--dx", "1e-3", "--dimension", "2"],
     "--dimension 2, but the particles are 3-D"),
    (["plot", "{dump}", "--field", "rhoo"], "--field rhoo: no such column"),
])
def test_bad_options_are_clear_errors(named, capsys, tmp_path, argv, message):
    argv = [a.format(dump=named) for a in argv]
    os.chdir(tmp_path)
    rc, out, err = run_cli(capsys, *argv)
    assert rc == 1, out
    assert message in err
    assert not list(tmp_path.glob("*.png"))


def test_dimension_is_detected_and_a_2d_dump_refuses_dimension_3(tmp_path, capsys):
    def planar(step):
        # a 2-D bar along y, 8 particles wide and 12 high, in the plane z = 0
        x, y = np.meshgrid((np.arange(-4, 4) + 0.5) * DX, (np.arange(12) + 0.5) * DX)
        n = x.size
        v = np.zeros((n, len(BASE_COLUMNS) + len(STATE)))
        v[:, 0], v[:, 1], v[:, 2], v[:, 3] = np.arange(1, n + 1), 1, x.ravel(), y.ravel()
        return v

    path = write_dump(tmp_path / "dump.2d", [0], BASE_COLUMNS + STATE, planar)
    rc, _, err = run_cli(capsys, "taylor", path, "--dx", DX, "--dimension", "3")
    assert rc == 1 and "--dimension 3, but the particles lie in the plane z = 0" in err
    rc, out, _ = run_cli(capsys, "taylor", path, "--dx", DX)
    assert rc == 0 and "final length" in out


# -------------------------------------------- item 14: columns named in the header


def test_read_columns_returns_header_columns(unnamed, named):
    extra = dumps.read_columns(unnamed, columns=("vx", "c_s[2]"))
    expected = bar_values(200)
    np.testing.assert_array_equal(extra["vx"], expected[:, 5])
    np.testing.assert_array_equal(extra["c_s[2]"], expected[:, 9])
    np.testing.assert_allclose(extra["x"], expected[:, 2:5], rtol=1e-9)  # %.10g in the file
    extra = dumps.read_columns(named, columns=("vz", "epsp"))
    np.testing.assert_array_equal(extra["epsp"], expected[:, -1])
    with pytest.raises(ValueError, match=r"no column 'rho' in the dump header \(columns: id"):
        dumps.read_columns(unnamed, columns=("rho",))


def test_read_dump_unpacked_gives_every_header_column(unnamed):
    """packed=False: each header column under its own name, sorted by id."""
    frame = dumps.read_dump(unnamed, packed=False)
    expected = bar_values(200)
    for k, name in enumerate(["x", "y", "z", "vx"]):
        np.testing.assert_allclose(frame[name], expected[:, 2 + k], rtol=1e-9, err_msg=name)
    assert frame["id"].dtype == np.int64 and "v" not in frame and "stress" not in frame


# ------------------------------------------- reference rows of the run's material


def test_reference_rows_only_for_the_material_that_was_run(named, tmp_path, capsys):
    logs = _module("logs")
    rc, out, _ = run_cli(capsys, "analyze", named, "--taylor", DX)
    assert rc == 0 and "final length" in out and "experiment" not in out
    rc, out, _ = run_cli(capsys, "analyze", named, "--taylor", DX, "--material", "CopperOFHC")
    assert "experiment" not in out and "paper SPH" not in out
    rc, out, _ = run_cli(capsys, "analyze", named, "--taylor", DX, "--material", "ArmcoIronJC")
    assert "experiment" in out and "paper SPH" in out and "Armco iron, 221 m/s" in out
    # from the log of the run that wrote the dump
    log = tmp_path / "log.lammps"
    log.write_text("pair_coeff      * * ../../potentials/iron.sphexlo ${material}\n"
                   "pair_coeff      * * ../../potentials/iron.sphexlo ArmcoIron\n"
                   f"write_dump      all custom {named.name} id type x y z\n")
    rc, out, _ = run_cli(capsys, "taylor", named, "--dx", DX)
    assert "experiment" in out
    log.write_text(log.read_text().replace("ArmcoIron\n", "CopperOFHCEPP\n"))
    rc, out, _ = run_cli(capsys, "taylor", named, "--dx", DX)
    assert "experiment" not in out
    assert logs.materials(log) == ["CopperOFHCEPP"]


# ----------------------------------------------- logs with thermo_modify colname


LOG = """units           si
fix             int all sph/exlo cfl 0.3
variable        time equal time
thermo_style    custom step v_time dt f_int[1] f_int[2] f_int[3]
thermo_modify   norm no colname f_int[1] ke colname 5 ie colname -1 etot colname v_time t
{header}
       0   0             1e-07          10             0              10
     100   1e-05         1e-07          6              4              10
Loop time of 0.1 on 1 procs for 100 steps with 10 atoms
"""


@pytest.mark.parametrize("header,step", [("   Step t  Dt  ke  ie  etot", "Step"),
                                         ("   n t  Dt  ke  ie  etot", "n")])
def test_energy_history_reads_a_log_with_colname(tmp_path, header, step):
    logs = _module("logs")
    log = tmp_path / "log.lammps"
    text = LOG.format(header=header)
    if step != "Step":
        text = text.replace("colname f_int[1] ke", "colname step n colname f_int[1] ke")
    log.write_text(text)
    history = logs.energy_history(log)
    np.testing.assert_array_equal(history["kinetic"], [10.0, 6.0])
    np.testing.assert_array_equal(history["internal"], [0.0, 4.0])
    np.testing.assert_array_equal(history["time"], [0.0, 1e-5])
    np.testing.assert_array_equal(history["step"], [0, 100])
    thermo = logs.read_log(log)
    assert "ke" in thermo and "f_int[1]" in thermo


def test_plot_log_after_colname(tmp_path, capsys):
    log = tmp_path / "log.lammps"
    log.write_text(LOG.format(header="   Step t  Dt  ke  ie  etot"))
    rc, out, _ = run_cli(capsys, "plot", log, "-o", tmp_path / "e.png")
    assert rc == 0 and (tmp_path / "e.png").stat().st_size > 0
