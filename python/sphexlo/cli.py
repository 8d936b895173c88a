"""Command-line entry point ``sphexlo``: run SPH-EXLO inputs, analyse and plot results.

    sphexlo run in.taylor3d -var refine 2           # run with a progress display
    sphexlo analyze dump.taylor3d                   # min/mean/max of every column
    sphexlo analyze dump.taylor3d --taylor 1e-3     # Taylor length and footprint
    sphexlo plot log.lammps -o energy.png           # energy history
    sphexlo plot dump.plate_impact --field sxx --axis x --spacing 0.5e-3 -o sxx.png
    sphexlo converge in.taylor-rz --vary refine 2 4 8 --target 1%   # convergence study
"""

import argparse
import math
import os
import sys
import warnings

import numpy as np

from typing import Optional, Sequence

from . import __version__, plugin_dir, potentials_dir


class UsageError(ValueError):
    """A command-line option with a value that cannot be used."""


def _add_fields_option(parser):
    parser.add_argument("--fields", help="names of unnamed compute columns c_ID[1] ... in the "
                        "order of the compute command, e.g. 'rho p e sxx syy szz seqv epsp' "
                        "(default: the names of the dump header; dumps written with "
                        "dump_modify colname need none)")


def _add_dimension_option(parser):
    parser.add_argument("--dimension", type=int, choices=(2, 3),
                        help="2 or 3 (default: 2 if the particles lie in a plane z = const)")


def _add_material_options(parser):
    parser.add_argument("--material", help="material of the run, for the reference rows "
                        "(default: from the pair_coeff command of a log.lammps next to the "
                        "dump that wrote it; none found: no reference rows)")
    parser.add_argument("--log", dest="material_log", metavar="LOG",
                        help="LAMMPS log of the run, to take the material from")


def _parser():
    parser = argparse.ArgumentParser(prog="sphexlo", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"sphexlo {__version__}")
    sub = parser.add_subparsers(dest="command")
    sub.add_parser("plugin-dir", help="print the directory holding sphexloplugin.so")
    sub.add_parser("potentials-dir", help="print the directory of the material files")

    run = sub.add_parser("run", help="run a LAMMPS input script with a progress display",
                         description="Run a LAMMPS input script through the Python module "
                         "(sphexlo.run.Scene). A status line on stderr shows the step, the "
                         "simulated time, the time step and the percentage of the end time "
                         "(the variable t_end of the script, or --end-time).")
    run.add_argument("input", help="LAMMPS input script")
    run.add_argument("-var", "--var", nargs=2, action="append", default=[],
                     metavar=("NAME", "VALUE"), help="set an index variable (repeatable)")
    run.add_argument("--workdir", help="working directory (default: that of the input)")
    run.add_argument("--log", default="log.lammps", help="log file, relative to the working "
                     "directory (default: log.lammps)")
    run.add_argument("--material-file", help="replace the material file of the pair_coeff commands")
    run.add_argument("--materials", nargs="+", help="replace the material names of the pair_coeff commands")
    run.add_argument("--end-time", type=float, help="end time for the percentage display")
    run.add_argument("--interval", type=float, default=2.0, help="seconds between status lines")
    run.add_argument("--quiet", action="store_true", help="no progress display")
    run.add_argument("--screen", action="store_true", help="show LAMMPS's screen output")

    ana = sub.add_parser("analyze", help="summary of a dump, or Taylor-impact metrics")
    ana.add_argument("dump", help="LAMMPS dump custom file")
    ana.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    _add_fields_option(ana)
    ana.add_argument("--taylor", type=float, metavar="DX",
                     help="Taylor-impact metrics (final length, footprint) for spacing DX")
    _add_dimension_option(ana)
    _add_material_options(ana)

    plot = sub.add_parser("plot", help="PNG of the energy history (log) or of a field (dump)")
    plot.add_argument("file", help="LAMMPS log file or dump file")
    plot.add_argument("-o", "--output", help="PNG file (default: derived from the input name)")
    plot.add_argument("--field", default="p", help="per-atom quantity of a dump (default: p)")
    plot.add_argument("--axis", default="x", choices=("x", "y", "z"), help="coordinate axis")
    plot.add_argument("--spacing", type=float, help="layer thickness for a mean profile")
    plot.add_argument("--frame", type=int, default=-1, help="frame index of a dump")
    _add_fields_option(plot)
    plot.add_argument("--taylor", type=float, metavar="DX",
                      help="plot the Taylor-impact profile of the dump for spacing DX")
    _add_dimension_option(plot)

    tay = sub.add_parser("taylor", help="final length, footprint and profile of a Taylor-impact dump")
    tay.add_argument("dump", help="LAMMPS dump custom file with x y z (the last complete "
                     "frame is used)")
    tay.add_argument("--dx", type=float, required=True, help="initial particle spacing")
    _add_dimension_option(tay)
    tay.add_argument("--plot", help="write the profile plot to this PNG file")
    tay.add_argument("--geometry", choices=["3d", "rz", "plane"],
                     help="bar geometry: 3-D cylinder, axisymmetric (x the radius) or 2-D "
                     "plane strain (default: from the dump and the log of its run)")
    _add_material_options(tay)

    con = sub.add_parser(
        "converge", help="convergence study: observed order, Richardson extrapolation, GCI",
        description="Run an input at several resolutions (one run after the other) and report, "
        "for each metric, the observed order p, the extrapolated value, the grid convergence "
        "index (GCI, Celik et al. 2008) of the finest run, the asymptotic-range ratio and "
        "whether the convergence is monotone, oscillatory or divergent; fit CPU = a N^b and "
        "estimate the resolution and CPU time of a requested GCI (--target). Writes a table "
        "(text and CSV) and a plot to the output folder.",
        epilog="SPEC: PREFIX:word (the number after 'word' on the last printed line that starts "
        "with PREFIX, e.g. TAYLOR:footprint_mm), thermo:COLUMN (last thermo row), "
        "py:MODULE:FUNCTION (FUNCTION(final dump path), or FUNCTION(dump, dict of the run's "
        "-var values) if it takes two; MODULE may be a .py file; looked up in the input's "
        "folder first). Without --metric: TAYLOR length_mm and footprint_mm "
        "(or diameter_mm). Spacing: 1/VALUE for counts (refine, across, layers), VALUE for "
        "dx; --spacing-from inverse|direct|EXPR-of-v overrides. Exit status: 0 analysed, "
        "1 nothing could be analysed, 3 analysed but a run failed or a metric was missing.")
    con.add_argument("input", nargs="?", help="LAMMPS input script (not with --from-logs)")
    con.add_argument("--vary", nargs="+", metavar=("NAME", "VALUE"),
                     help="the index variable that sets the resolution and its values, e.g. "
                     "--vary refine 2 4 8")
    con.add_argument("-var", "--var", nargs=2, action="append", default=[],
                     metavar=("NAME", "VALUE"), help="further index variable of every run")
    con.add_argument("--link", action="append", default=[], metavar="NAME=EXPR",
                     help="a further variable that follows the varied one, as an expression "
                     "of its value v (repeatable), e.g. --link nlen=67*v/20")
    con.add_argument("--metric", action="append", default=[], metavar="[NAME=]SPEC",
                     help="a quantity to study (repeatable; see SPEC below)")
    con.add_argument("-np", "--np", type=int, default=1, dest="nprocs",
                     help="MPI processes of each run (default 1)")
    con.add_argument("--spacing-from", metavar="RULE", help="inverse (h = 1/v), direct (h = v) "
                     "or an expression of v such as 3.2e-3/v")
    con.add_argument("--order", type=float, help="order assumed with two resolutions (default "
                     "1, the scheme's order for impacts; also the reference of the order "
                     "warning)")
    con.add_argument("--target", metavar="GCI", help="requested GCI, e.g. 1%%: estimate the "
                     "spacing, particles and CPU time it needs")
    con.add_argument("--output", metavar="DIR", help="folder of logs, dumps, CSV and plot "
                     "(default converge-<input name>, or the current folder with --from-logs)")
    con.add_argument("--csv", metavar="FILE", help="summary CSV (default DIR/converge.csv; the "
                     "runs go to FILE with _runs before the extension)")
    con.add_argument("--plot", metavar="FILE", help="PNG plot (default DIR/converge.png; 'none': "
                     "no plot)")
    con.add_argument("--dump-var", default="dumpfile", metavar="NAME", help="index variable "
                     "of the input that names its final dump (default dumpfile)")
    con.add_argument("--from-logs", nargs="+", metavar="LOG", help="analyse these logs of runs "
                     "already done instead of running")
    con.add_argument("--spacing", nargs="+", type=float, metavar="H", help="with --from-logs: "
                     "the spacing of each log (default: from --vary, else the log's lattice "
                     "spacing)")
    con.add_argument("--timeout", type=float, help="seconds after which a run is stopped")
    con.add_argument("--quiet", action="store_true", help="no progress display")
    return parser


def _run(args):
    from .run import Scene

    scene = Scene(args.input, variables=dict(args.var), workdir=args.workdir, log=args.log,
                  material_file=args.material_file, materials=args.materials,
                  screen=args.screen, end_time=args.end_time)
    with scene:
        scene.run(progress=not args.quiet, interval=args.interval)
        print(f"finished {os.path.basename(scene.input_file)}: {scene.natoms} particles, "
              f"{scene.step} steps to time {scene.time:.6g}, wall time {scene.wall_time:.1f} s")
        print(f"log: {scene.log}")
        try:
            history = scene.energies()
        except ValueError as err:
            print(f"energies: not in the thermo output ({err})")
        else:
            print(f"{'':10s}{'kinetic':>14s}{'internal':>14s}{'total':>14s}")
            for label, k in (("start", 0), ("end", -1)):
                print(f"{label:10s}{history['kinetic'][k]:14.6g}{history['internal'][k]:14.6g}"
                      f"{history['total'][k]:14.6g}")
    return 0


def _positive(option, value):
    """A spacing option: a positive finite number, or a UsageError naming the option."""
    if value is None:
        return None
    if not (math.isfinite(value) and value > 0.0):
        raise UsageError(f"{option} {value}: the spacing must be a positive number")
    return value


def _read_frame(args, path):
    """The frame --frame of a dump, with the errors naming the options."""
    from . import dumps

    with warnings.catch_warnings():
        # read_dump below says it, once
        warnings.simplefilter("ignore", dumps.IncompleteFrameWarning)
        count = dumps.frame_count(path)
    if not -count <= args.frame < count:
        raise UsageError(f"--frame {args.frame}: {path} has {count} complete "
                         f"frame{'s' if count != 1 else ''} (use 0 to {count - 1}, or -{count} "
                         "to -1)")
    return dumps.read_dump(path, frame=args.frame, fields=getattr(args, "fields", None))


def _measure(args, frame, dx, option):
    """Taylor metrics of a frame, with the errors naming the options."""
    from . import dumps, taylor

    dimension = args.dimension or dumps.dimension(frame)
    try:
        taylor.check_spacing(frame["x"], dx, dimension=dimension, option=option)
    except ValueError as err:
        text = str(err)
        if text.startswith("dimension"):
            text = "--" + text
        raise UsageError(text) from None
    return taylor.measure(frame, dx, dimension=dimension)


def _material(args, dump):
    """The material(s) of the run that wrote a dump, or None."""
    from . import logs

    if args.material:
        return args.material.split()
    log = args.material_log or logs.log_for_dump(dump)
    return logs.materials(log) if log else None


def _unnamed_note(frame, columns):
    from . import dumps

    unnamed = [c for c in dumps.unnamed_compute_columns(columns) if c in frame]
    if unnamed:
        return (f"note: the compute columns {' '.join(unnamed)} carry no names in the dump "
                "header; give --fields in the order of the compute command, or write the dump "
                "with dump_modify colname (see sphexlo.fields)")
    return None


def _analyze(args):
    from . import dumps, taylor

    dx = _positive("--taylor", args.taylor)
    frame = _read_frame(args, args.dump)
    print(f"{args.dump}: step {frame['step']}, {len(frame['id'])} particles")
    if dx is not None:
        result = _measure(args, frame, dx, "--taylor")
        for line in taylor.report(result, material=_material(args, args.dump)):
            print(line)
        return 0
    print(f"{'quantity':12s}{'min':>16s}{'mean':>16s}{'max':>16s}")
    for name, lo, mean, hi in dumps.summary(frame):
        print(f"{name:12s}{lo:16.6g}{mean:16.6g}{hi:16.6g}")
    note = None if args.fields else _unnamed_note(frame, dumps.dump_columns(args.dump))
    if note:
        print(note)
    return 0


def _plot(args):
    from . import dumps, logs, plots, taylor

    stem = os.path.basename(args.file).replace(".", "_")
    _positive("--spacing", args.spacing)
    dx = _positive("--taylor", args.taylor)
    if not dumps.is_dump(args.file):
        output = args.output or f"{stem}_energy.png"
        plots.plot_energy(logs.energy_history(args.file), output,
                          title=f"energy history: {os.path.basename(args.file)}")
    elif dx is not None:
        output = args.output or f"{stem}_profile.png"
        result = _measure(args, _read_frame(args, args.file), dx, "--taylor")
        taylor.plot_profile(result, output)
    else:
        output = args.output or f"{stem}_{args.field}.png"
        frame = _read_frame(args, args.file)
        if args.field not in frame:
            have = " ".join(k for k in frame if k not in ("step", "stress"))
            note = _unnamed_note(frame, dumps.dump_columns(args.file)) if not args.fields else None
            raise UsageError(f"--field {args.field}: no such column in {args.file} (have: "
                             f"{have})" + (f"; {note[len('note: '):]}" if note else ""))
        plots.plot_field(frame, args.field, output, axis=args.axis, spacing=args.spacing)
    print(f"plot: {output}")
    return 0


def _box_periodic(path):
    """Per axis, whether the first frame's box is periodic (its ITEM: BOX BOUNDS flags)."""
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("ITEM: BOX BOUNDS"):
                flags = [w for w in line.split()[3:] if len(w) == 2 and w.isalpha()]
                return [w == "pp" for w in flags[:3]] + [False] * (3 - len(flags[:3]))
    return [False, False, False]


def _geometry(args, frame, dimension):
    """The bar geometry: '3d', 'rz' (x is the radius) or 'plane' (2-D plane strain).

    An axisymmetric run (pair_style sph/exlo/rz in its log) or, without a log, a 2-D
    dump with every particle at x >= 0 is a half section of a cylinder: its footprint is
    a diameter, twice the radius, not the width of a plane-strain slab."""
    from . import logs

    if args.geometry:
        return args.geometry
    if dimension == 3:
        return "3d"
    log = args.material_log or logs.log_for_dump(args.dump)
    if log:
        with open(log, errors="replace") as f:
            styles = [line.split()[1] for line in f
                      if line.strip().startswith("pair_style") and len(line.split()) > 1]
        if styles:
            return "rz" if styles[-1].startswith("sph/exlo/rz") else "plane"
    x = frame["x"][:, 0]
    return "rz" if x.min() >= 0.0 else "plane"


def _taylor(args):
    from . import dumps, taylor

    dx = _positive("--dx", args.dx)
    args.frame = -1
    frame = _read_frame(args, args.dump)
    dimension = args.dimension or dumps.dimension(frame)
    # a Taylor bar is free laterally: a periodic lateral boundary (a plate impact, a
    # shock tube) is a column, whose 'footprint' is the box
    periodic = _box_periodic(args.dump)
    axis = 2 if dimension == 3 else 1
    lateral = [k for k in range(dimension) if k != axis]
    if any(periodic[k] for k in lateral):
        raise UsageError(f"{args.dump}: not a Taylor bar: the box is periodic along "
                         f"{' '.join('xyz'[k] for k in lateral if periodic[k])}, across the bar "
                         f"axis {'xyz'[axis]} (a Taylor bar is free laterally; this is a column, "
                         "as in a plate impact)")
    geometry = _geometry(args, frame, dimension)
    if geometry == "3d" and dimension != 3:
        raise UsageError("--geometry 3d, but the particles lie in a plane z = const")
    if geometry != "3d" and dimension == 3:
        raise UsageError(f"--geometry {geometry}, but the particles are not in a plane")
    if geometry == "rz":
        if frame["x"][:, 0].min() < -0.5 * dx:
            raise UsageError(f"--geometry rz, but particles lie at x < 0 (down to "
                             f"{frame['x'][:, 0].min():.6g}): x is the radius of an "
                             "axisymmetric run")
        # the half section mirrored across the axis: the width of the foot is then the
        # diameter, 2 r + dx
        mirrored = dict(frame)
        mirrored["x"] = np.vstack([frame["x"], frame["x"] * np.array([-1.0, 1.0, 1.0])])
        mirrored["id"] = np.concatenate([frame["id"], frame["id"]])
        measured = mirrored
    else:
        measured = frame
    result = _measure(args, measured, dx, "--dx")
    names = {"3d": "3-D cylinder", "rz": "axisymmetric (x the radius)",
             "plane": "2-D plane strain"}
    print(f"{args.dump}: step {frame['step']}, {len(frame['id'])} particles, geometry "
          f"{names[geometry]}")
    material = _material(args, args.dump)
    if geometry == "plane" and material is not None:
        # the experiment and the paper's 3-D SPH are of a cylinder, not of a slab
        print("note: no reference rows: they belong to the 3-D cylinder, and this is a "
              "plane-strain slab")
        material = None
    for line in taylor.report(result, material=material):
        print(line)
    if args.plot:
        taylor.plot_profile(result, args.plot)
        print(f"profile plot: {args.plot}")
    return 0


def _converge(args):
    from . import converge

    variable, values = None, None
    if args.vary:
        if len(args.vary) < 2:
            raise UsageError("--vary NAME V1 V2 ...: give the variable and its values")
        variable, values = args.vary[0], args.vary[1:]
    if args.from_logs:
        if args.input:
            raise UsageError("give either an input to run or --from-logs, not both")
        output = args.output or "."
    else:
        if not args.input:
            raise UsageError("give the input script (or --from-logs LOG ...)")
        if not args.vary:
            raise UsageError("--vary NAME V1 V2 ...: the index variable that sets the "
                             "resolution and its values (e.g. --vary refine 2 4 8)")
        if len(values) < 2:
            raise UsageError(f"--vary {variable} {' '.join(values)}: a convergence study needs "
                             "at least two resolutions")
        try:
            order = [float(v) for v in values]
        except ValueError:
            raise UsageError(f"--vary {variable} {' '.join(values)}: the values must be "
                             "numbers") from None
        steps = [b - a for a, b in zip(order, order[1:])]
        if not (all(d > 0 for d in steps) or all(d < 0 for d in steps)):
            raise UsageError(f"--vary {variable} {' '.join(values)}: give the values in "
                             "increasing or decreasing order, each once (non-monotone spacing)")
        output = args.output or f"converge-{os.path.basename(args.input)}"
    if args.nprocs < 1:
        raise UsageError(f"-np {args.nprocs}: give one process or more")
    linked = {}
    for text in args.link:
        name, sep, expr = text.partition("=")
        if not (sep and name and expr):
            raise UsageError(f"--link {text}: give NAME=EXPR, e.g. nlen=67*v/20")
        linked[name] = expr
    result = converge.study(args.input, vary=(variable, values) if variable else None,
                            metrics=args.metric, variables=dict(args.var), nprocs=args.nprocs,
                            spacing_from=args.spacing_from, order=args.order,
                            target=args.target, output=output, logs=args.from_logs,
                            spacing=args.spacing, dump_var=args.dump_var,
                            progress=not args.quiet, timeout=args.timeout, linked=linked)
    for line in result.table():
        print(line)
    csv_path = args.csv or os.path.join(output, "converge.csv")
    summary, runs = result.write_csv(csv_path)
    print(f"\ncsv: {summary} {runs}")
    if (args.plot or "").lower() != "none":
        plot = result.plot(args.plot or os.path.join(output, "converge.png"))
        print(f"plot: {plot}" if plot else "plot: none (matplotlib missing or nothing analysed)")
    if not result.analyses:
        return 1
    if result.failed or result.errors or any(r.missing for r in result.runs):
        return 3
    return 0


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"sphexlo: warning: {message}", file=sys.stderr)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``sphexlo`` command.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 1 if the run or the analysis failed (the message is
        printed to stderr); ``converge`` returns 3 when it analysed the metrics but a run
        failed or a metric was missing from a run.
    """
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command == "plugin-dir":
        print(plugin_dir())
        return 0
    if args.command == "potentials-dir":
        print(potentials_dir())
        return 0
    commands = {"run": _run, "analyze": _analyze, "plot": _plot, "taylor": _taylor,
                "converge": _converge}
    if args.command not in commands:
        parser.print_help()
        return 0
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("default")
            warnings.showwarning = _show_warning
            return commands[args.command](args)
    except KeyError as err:
        print(f"sphexlo {args.command}: {err.args[0] if err.args else err}", file=sys.stderr)
        return 1
    except (OSError, ValueError, RuntimeError) as err:
        print(f"sphexlo {args.command}: {err}", file=sys.stderr)
        return 1
    except Exception as err:  # a LAMMPS error from the lammps module
        if type(err).__module__.startswith("lammps") or type(err) is Exception:
            print(f"sphexlo {args.command}: LAMMPS error: {err}", file=sys.stderr)
            return 1
        raise


if __name__ == "__main__":
    sys.exit(main())
