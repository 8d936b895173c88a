"""Speed against accuracy on the DynELA steel bar: every sph/exlo scheme, rz and 3-D,
beside LAMMPS's MACHDYN, against the finite-element answer.

    python bench/speed_accuracy_steel.py [--quick] [--only KEY,KEY] [--list]
        [--across 4 6 8] [--with-16 [KEY ...]] [--cap tlsph=6] [--resume] [--out bench/results]

Runs the Taylor impact of examples/taylor-steel (42CrMo4 steel, 32.4 mm x radius
3.2 mm, 287 m/s onto a rigid frictionless wall, shape at 80 us; README.md there) for
each case of CASES (``--list`` prints them) at its ladder of spacings (``across``
particles across the radius), one run at a time on one MPI rank:

* rz: pair_style sph/exlo/rz (in.taylor-steel-rz), h = 1.2 dx (the input's default)
  and h = 1.5 dx, across 4, 8, 16, 32;
* 3-D: pair_style sph/exlo (in.taylor-steel-3d) with h = 1.5 dx (the default),
  h = 1.2 dx, h = 1.2 dx with ``correction conservative``, h = 1.5 dx with
  ``tension yes``, and as a control the default scheme with the steel of MACHDYN's
  tlsph (Johnson-Cook without thermal softening), across 4, 6, 8 (16 with ``--with-16``,
  about 40 minutes each);
* 3-D: smd/ulsph and smd/tlsph (in.taylor-steel-3d.machdyn, the wall replaced by the
  mirror bar), across 4, 6, 8, with MACHDYN's nearest material (see that input and
  doc/src/benchmark.rst: tlsph Johnson-Cook without thermal softening, ulsph linear
  hardening fitted to it).

Per run: particles (of the measured bar; MACHDYN simulates twice as many), steps, CPU
and wall seconds, final length L and impact-face diameter D (compute
sph/exlo/footprint for every code), their errors against the FE answer in % (3-D
against DynELA 3-D, 26.52 / 11.18 mm; rz against DynELA axisymmetric, 26.52 / 11.15
mm), the energy balance and the 1-minute load average before the run. The length error
is also given for the length scaled to the benchmark's initial bar, L 32.4 mm / L0 (the
bar holds whole layers: 32.8 and 32.53 mm at across 4 and 6, exact from 8 on); the
thresholds use that one.

Writes speed_accuracy_steel.csv, .md and .png into --out after every run, so that an
interrupted benchmark keeps what it measured; ``--resume`` skips the runs already in
the CSV there. ``--quick`` runs across 4 only (a smoke check of the pipeline, about
3 minutes); ``--replot CSV`` only rewrites table and plot.
"""

import argparse
import csv
import os
import sys
import tempfile

from sphexlo.launch import loop_time, run_lmp

from speed_accuracy import load_average
from taylor_validation import taylor_line

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-steel")
# DynELA (pantale/DynELA-v3.0, Documentation/ImpactSamples.tex): final length and
# impact-face diameter (mm) of the 32.4 mm bar
FE = {"3d": (26.52, 11.18), "rz": (26.52, 11.15)}
LENGTH0 = 32.4
INPUTS = {"sphexlo": "in.taylor-steel-3d", "sphexlo-rz": "in.taylor-steel-rz",
          "ulsph": "in.taylor-steel-3d.machdyn", "tlsph": "in.taylor-steel-3d.machdyn"}
# tolerances of the time-to-accuracy table (relative to the FE value)
D_TOLERANCE = 0.02
L_TOLERANCE = 0.01

# key: (label, geometry, code, -var settings, ladder of 'across')
CASES = {
    "rz-h1.2": ("sph/exlo/rz, h = 1.2 dx (default)", "rz", "sphexlo-rz", {}, (4, 8, 16, 32)),
    "rz-h1.5": ("sph/exlo/rz, h = 1.5 dx", "rz", "sphexlo-rz", {"hfac": 1.5}, (4, 8, 16, 32)),
    "3d-h1.5": ("sph/exlo, h = 1.5 dx (default)", "3d", "sphexlo", {}, (4, 6, 8)),
    "3d-h1.2": ("sph/exlo, h = 1.2 dx", "3d", "sphexlo", {"hfac": 1.2}, (4, 6, 8)),
    "3d-h1.2-conservative": ("sph/exlo, h = 1.2 dx, correction conservative", "3d", "sphexlo",
                             {"hfac": 1.2, "correction": "conservative"}, (4, 6, 8)),
    "3d-h1.5-tension": ("sph/exlo, h = 1.5 dx, tension yes", "3d", "sphexlo",
                        {"pair_options": "tension yes"}, (4, 6, 8)),
    "3d-h1.5-athermal": ("sph/exlo, h = 1.5 dx, JC without thermal softening (control)", "3d",
                         "sphexlo", {"material": "Steel42CrMo4-athermal"}, (4, 6, 8)),
    "ulsph": ("smd/ulsph, linear hardening fit of JC", "3d", "ulsph", {"method": "ulsph"}, (4, 6, 8)),
    "tlsph": ("smd/tlsph, JC without thermal softening", "3d", "tlsph", {"method": "tlsph"}, (4, 6, 8)),
}
# relative cost of a spacing, for the order of the runs: cheap runs of every case
# first, so that an interrupted benchmark has every case at its coarse spacings
LEVEL = {"3d": {4: 0, 6: 1, 8: 2, 16: 4}, "rz": {4: 0, 8: 0, 16: 1, 32: 3}}


def plan(keys, ladders, done=()):
    """The runs (case key, across) to do, cheapest level first, in the order of CASES
    within a level; those in ``done`` are left out."""
    runs = [(key, across) for key in keys for across in ladders[key] if (key, across) not in done]
    order = list(CASES)
    return sorted(runs, key=lambda r: (LEVEL[CASES[r[0]][1]].get(r[1], r[1]), order.index(r[0]), r[1]))


def add_errors(row):
    """Errors against the FE answer of the row's geometry, in %."""
    fe_l, fe_d = FE[row["geometry"]]
    row["err_L_pct"] = 100.0 * (row["length_mm"] - fe_l) / fe_l
    row["err_L_scaled_pct"] = 100.0 * (row["length_mm"] * LENGTH0 / row["length0_mm"] - fe_l) / fe_l
    row["err_D_pct"] = 100.0 * (row["diameter_mm"] - fe_d) / fe_d
    return row


def run_case(key, across, workdir, plugin=None):
    """One run of case ``key`` at ``across``; returns its row."""
    label, geometry, code, variables, _ = CASES[key]
    variables = dict(variables, across=across)
    if code.startswith("sphexlo"):
        variables["dumpfile"] = os.path.join(workdir, f"dump.{key}.{across}")
    result = run_lmp(os.path.join(EXAMPLE, INPUTS[code]), variables, plugin=plugin, measure=True)
    values = taylor_line(result.output)
    loop, steps, atoms = loop_time(result.output)
    row = {"case": key, "label": label, "geometry": geometry, "code": code, "across": across,
           "particles": int(values["particles"]), "simulated": atoms, "steps": int(values["steps"]),
           "cpu_s": result.cpu, "wall_s": result.wall, "loop_s": loop, "peak_mb": result.peak_mb,
           "length_mm": values["length_mm"], "diameter_mm": values["diameter_mm"],
           "rmax_mm": values.get("rmax_mm", float("nan")), "length0_mm": values["length0_mm"],
           "liftoff_mm": values["liftoff_mm"], "time_us": values["time_us"],
           "keratio": values["keratio"], "balance": values["balance"],
           "epsp_max": values["epsp_max"], "tmax_C": values["tmax_C"]}
    return add_errors(row)


def within(row, quantity):
    """Whether the row's error of ``quantity`` ("D" or "L", the scaled length) is within
    its tolerance (the bound itself counts)."""
    if quantity == "D":
        return abs(row["err_D_pct"]) <= 100.0 * D_TOLERANCE + 1e-9
    return abs(row["err_L_scaled_pct"]) <= 100.0 * L_TOLERANCE + 1e-9


def cheapest_within(rows, quantity):
    """Per case (in the order of first appearance): (cheapest run within the tolerance or
    None, the cheapest run from which every finer run of the case stays within it or
    None, the case's runs sorted by across)."""
    out = {}
    for key in dict.fromkeys(r["case"] for r in rows):
        own = sorted((r for r in rows if r["case"] == key), key=lambda r: r["across"])
        reached = [r for r in own if within(r, quantity)]
        best = min(reached, key=lambda r: r["cpu_s"]) if reached else None
        stays = None
        for i, r in enumerate(own):
            if all(within(s, quantity) for s in own[i:]):
                stays = r
                break
        out[key] = (best, stays, own)
    return out


def fmt_run(r):
    return f"{r['cpu_s']:.1f} (across {r['across']})"


def markdown_threshold(rows, quantity):
    """The table "CPU seconds of the cheapest run within the tolerance" for D or L."""
    tol = 100.0 * (D_TOLERANCE if quantity == "D" else L_TOLERANCE)
    what = ("the FE impact-face diameter" if quantity == "D"
            else "the FE final length (length scaled to the 32.4 mm bar)")
    lines = [f"CPU seconds of the cheapest run within {tol:.0f} % of {what}; "
             "\"from there on\": the cheapest run from which every finer run of the case "
             "stays within it (a single crossing of the FE value does not count there):", "",
             "| case | geometry | runs (across) | cheapest run within (CPU s) | error there | "
             "from there on (CPU s) |", "|---|---|---|---|---|---|"]
    column = "err_D_pct" if quantity == "D" else "err_L_scaled_pct"
    for key, (best, stays, own) in cheapest_within(rows, quantity).items():
        ladder = ", ".join(str(r["across"]) for r in own)
        head = f"| {own[0]['label']} | {own[0]['geometry']} | {ladder} |"
        if best is None:
            lines.append(head + " not reached | | not reached |")
            continue
        if stays is None:
            tail = "not reached"
        elif stays is own[-1]:
            tail = fmt_run(stays) + ", finest run only"
        else:
            tail = fmt_run(stays)
        lines.append(head + f" {fmt_run(best)} | {best[column]:+.2f} % | {tail} |")
    return "\n".join(lines) + "\n"


def markdown(rows):
    """All runs, then the two threshold tables."""
    lines = ["| case | geometry | across | particles (simulated) | steps | CPU (s) | wall (s) | "
             "L (mm) | L vs FE | L scaled vs FE | D (mm) | D vs FE | energy balance | "
             "max plastic strain | load |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['label']} | {r['geometry']} | {r['across']} | {r['particles']} ({r['simulated']}) | "
            f"{r['steps']} | {r['cpu_s']:.1f} | {r['wall_s']:.1f} | {r['length_mm']:.2f} | "
            f"{r['err_L_pct']:+.2f} % | {r['err_L_scaled_pct']:+.2f} % | {r['diameter_mm']:.2f} | "
            f"{r['err_D_pct']:+.2f} % | {100.0 * r['balance']:+.2f} % | {r['epsp_max']:.2f} | {r['load']} |")
    lines.append(f"| DynELA 3-D / axisymmetric | | | 4455 / 250 elements | | | | "
                 f"{FE['3d'][0]} / {FE['rz'][0]} | | | {FE['3d'][1]} / {FE['rz'][1]} | | | | |")
    return ("\n".join(lines) + "\n\n" + markdown_threshold(rows, "D") + "\n"
            + markdown_threshold(rows, "L"))


def plot(rows, path):
    """|error of L| and |error of D| against the CPU seconds of the run, one line per
    case (rz dashed), labelled with across."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.5))
    for n, key in enumerate(dict.fromkeys(r["case"] for r in rows)):
        own = sorted((r for r in rows if r["case"] == key), key=lambda r: r["across"])
        style = "--" if own[0]["geometry"] == "rz" else "-"
        marker = "s" if own[0]["code"] in ("ulsph", "tlsph") else "o"
        cpu = [r["cpu_s"] for r in own]
        for ax, column in zip(axes, ("err_L_scaled_pct", "err_D_pct")):
            ax.plot(cpu, [abs(r[column]) for r in own], style, marker=marker, color=f"C{n % 10}",
                    label=f"{own[0]['label']} [{own[0]['geometry']}]")
            for r in own:
                ax.annotate(str(r["across"]), (r["cpu_s"], abs(r[column])), textcoords="offset points",
                            xytext=(3, 3), fontsize=7)
    axes[0].axhline(100.0 * L_TOLERANCE, color="grey", lw=0.8, ls="-.")
    axes[1].axhline(100.0 * D_TOLERANCE, color="grey", lw=0.8, ls="-.")
    axes[0].set_ylabel("|L - FE| (%), L scaled to the 32.4 mm bar")
    axes[1].set_ylabel("|D - FE| (%), impact-face diameter")
    axes[0].set_title(f"final length (labels: across; line: {100 * L_TOLERANCE:.0f} %)", fontsize=10)
    axes[1].set_title(f"impact-face diameter (line: {100 * D_TOLERANCE:.0f} %)", fontsize=10)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel("CPU time of the run to 80 us, 1 rank (s)")
        ax.grid(True, which="both", lw=0.3)
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=3)
    fig.suptitle("DynELA steel bar: error against DynELA FE (3-D: 3-D FE; rz: axisymmetric FE)",
                 fontsize=11)
    fig.tight_layout(rect=(0.0, 0.14, 1.0, 1.0))
    fig.savefig(path, dpi=120)
    plt.close(fig)


INTEGER = ("across", "particles", "simulated", "steps")
TEXT = ("case", "label", "geometry", "code", "load")


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def read_csv(path):
    rows = []
    with open(path) as f:
        for raw in csv.DictReader(f):
            rows.append({k: (v if k in TEXT else int(v) if k in INTEGER else float(v))
                         for k, v in raw.items()})
    return rows


def write_outputs(rows, out, plot_too=True):
    """CSV, markdown and plot of everything measured so far."""
    base = os.path.join(out, "speed_accuracy_steel")
    write_csv(rows, base + ".csv")
    with open(base + ".md", "w") as f:
        f.write(markdown(rows))
    if plot_too:
        plot(rows, base + ".png")


def ladders_from(args):
    """The ladder of each selected case after --quick, --across, --with-16 and --cap."""
    keys = list(CASES) if not args.only else [k for k in args.only.split(",") if k]
    for key in keys:
        if key not in CASES:
            sys.exit(f"speed_accuracy_steel.py: unknown case {key} (--list shows them)")
    caps = {}
    for item in (i for i in args.cap.split(",") if i):
        name, value = item.split("=")
        caps[name] = int(value)
    ladders = {}
    for key in keys:
        ladder = list(CASES[key][4])
        if args.with_16 is not None and key in (args.with_16 or ["3d-h1.5"]) and CASES[key][1] == "3d":
            ladder.append(16)
        if args.across:
            ladder = [a for a in ladder if a in args.across]
        if args.quick:
            ladder = [a for a in ladder if a == 4]
        if key in caps:
            ladder = [a for a in ladder if a <= caps[key]]
        ladders[key] = ladder
    return keys, ladders


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--list", action="store_true", help="print the cases and exit")
    parser.add_argument("--only", default="", help="comma-separated case keys (default: all)")
    parser.add_argument("--quick", action="store_true", help="across 4 only: a smoke check")
    parser.add_argument("--across", type=int, nargs="+", help="keep only these spacings of each ladder")
    parser.add_argument("--with-16", nargs="*", metavar="KEY",
                        help="add across 16 to these 3-D cases (no KEY: 3d-h1.5); ~40 min each for sph/exlo")
    parser.add_argument("--cap", default="", help="largest across per case, e.g. tlsph=6,ulsph=8")
    parser.add_argument("--resume", action="store_true", help="keep the runs of the CSV in --out, skip them")
    parser.add_argument("--replot", metavar="CSV", help="only rewrite table and plot from a CSV")
    parser.add_argument("--plugin", help="a plugin build to load instead of the installed one")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args(argv)

    if args.list:
        for key, (label, geometry, code, variables, ladder) in CASES.items():
            settings = " ".join(f"-var {k} '{v}'" for k, v in variables.items())
            print(f"{key:22s} {geometry}  across {','.join(map(str, ladder)):10s} {INPUTS[code]} {settings}"
                  f"   # {label}")
        return
    os.makedirs(args.out, exist_ok=True)
    if args.replot:
        rows = read_csv(args.replot)
        write_outputs(rows, args.out)
        print(open(os.path.join(args.out, "speed_accuracy_steel.md")).read())
        return
    keys, ladders = ladders_from(args)
    csv_path = os.path.join(args.out, "speed_accuracy_steel.csv")
    rows = read_csv(csv_path) if args.resume and os.path.exists(csv_path) else []
    runs = plan(keys, ladders, done={(r["case"], r["across"]) for r in rows})
    print(f"{len(runs)} runs: " + ", ".join(f"{k} {a}" for k, a in runs), flush=True)
    with tempfile.TemporaryDirectory() as workdir:
        for key, across in runs:
            before = load_average()
            row = run_case(key, across, workdir, plugin=args.plugin)
            row["load"] = before
            rows.append(row)
            print(f"{key:22s} across {across:2d}: {row['particles']:7d} particles, {row['steps']:6d} steps, "
                  f"CPU {row['cpu_s']:8.1f} s, L = {row['length_mm']:.2f} mm ({row['err_L_scaled_pct']:+.2f} %), "
                  f"D = {row['diameter_mm']:.2f} mm ({row['err_D_pct']:+.2f} %), "
                  f"balance {100 * row['balance']:+.2f} % (load {before})", flush=True)
            # after every run, so that an interrupted benchmark keeps what it measured
            write_outputs(rows, args.out)
    if rows:
        print()
        print(open(os.path.join(args.out, "speed_accuracy_steel.md")).read())


if __name__ == "__main__":
    main()
