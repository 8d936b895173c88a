"""Speed against accuracy of the 3-D Taylor impact: SPH-EXLO beside LAMMPS's MACHDYN.

    python bench/speed_accuracy.py [--refine 1/3 2/3 1 4/3 2 3] [--max-refine 3]
        [--codes sphexlo,ulsph,tlsph] [--cap tlsph=2] [--mpi-refine 3] [--mpi-steps 300]
        [--mpi-codes sphexlo,ulsph] [--out bench/results]

Runs the Taylor impact of examples/taylor-3d (Armco iron, 30 mm x 10 mm, 221 m/s onto a
rigid frictionless wall) to rest at a ladder of resolutions (refine r: spacing 1/r mm,
30 r particles along the bar), with

* sphexlo: pair_style sph/exlo, wall of reflected ghosts (in.taylor3d);
* ulsph, tlsph: MACHDYN's smd/ulsph and smd/tlsph, the wall replaced by the mirror bar
  (in.taylor3d.machdyn, see doc/src/benchmark.rst for the input choices).

The codes run one after the other at each resolution (interleaved, so that a change of
the machine load during the benchmark affects all of them alike), each on one MPI rank.
For every run it records particles, steps, wall time, particle-steps per second, peak
memory, final length and footprint diameter, their errors against the middle of the
experimental band and against the finest sph/exlo run, and the observed order of
convergence of each code towards its own finest run. Then, at --mpi-refine, each code of
--mpi-codes runs --mpi-steps steps on 1 and on 2 ranks (speed-up and agreement).

Writes speed_accuracy.csv, speed_accuracy.md and speed_accuracy.png (final-length and
footprint errors against wall time) for the ladder, and speed_accuracy_mpi.csv and
speed_accuracy_mpi.md for the MPI comparison, into --out (after every run, so that an
interrupted benchmark keeps what it measured). --mpi-only runs only the MPI part, for
when the machine is quiet.
"""

import argparse
import csv
import math
import os
import shutil
import sys
import tempfile
from fractions import Fraction

from sphexlo.launch import loop_time, run_lmp

import taylor_validation as tv

HERE = os.path.dirname(os.path.abspath(__file__))
# Armco iron Taylor test at 221 m/s (DESIGN.md / REFERENCES.md): final length and
# footprint diameter bands of the experiment
LENGTH_BAND = (23.13, 23.59)
FOOT_BAND = (16.70, 17.04)
LENGTH_MID = 0.5 * sum(LENGTH_BAND)
FOOT_MID = 0.5 * sum(FOOT_BAND)
INPUTS = {"sphexlo": "in.taylor3d", "ulsph": "in.taylor3d.machdyn", "tlsph": "in.taylor3d.machdyn"}
LABELS = {"sphexlo": "sph/exlo", "ulsph": "smd/ulsph", "tlsph": "smd/tlsph"}


def code_variables(code, refine, workdir):
    """The -var settings of one run of `code` at `refine`."""
    variables = {"refine": repr(float(refine))}
    if code == "sphexlo":
        variables["dumpfile"] = os.path.join(workdir, "dump.taylor3d")
    else:
        variables["method"] = code
    return variables


def run_case(code, refine, workdir, nprocs=1, nsteps=None):
    """One Taylor run of `code` at `refine`; returns a dict of the measured values."""
    variables = code_variables(code, refine, workdir)
    if nsteps is not None:
        variables["nsteps"] = nsteps
    result = run_lmp(tv.example(INPUTS[code]), variables, nprocs=nprocs, measure=True)
    out, wall, peak, cpu = result.output, result.wall, result.peak_mb, result.cpu
    values = tv.taylor_line(out)
    loop, steps, atoms = loop_time(out)
    values.setdefault("simulated", values["particles"])
    return {"code": code, "refine": refine, "nprocs": nprocs, "along": 30 * refine,
            "particles": int(values["particles"]), "simulated": atoms, "steps": steps,
            "time_us": values["time_us"], "wall_s": wall, "cpu_s": cpu, "loop_s": loop,
            "rate": atoms * steps / loop, "rate_cpu": atoms * steps / cpu, "peak_mb": peak, "length_mm": values["length_mm"],
            "footprint_mm": values["footprint_mm"], "keratio": values["keratio"]}


def add_errors(rows):
    """Errors against experiment and the finest sph/exlo run; observed orders."""
    exlo = [r for r in rows if r["code"] == "sphexlo"]
    finest_exlo = max(exlo, key=lambda r: r["refine"]) if exlo else None
    for r in rows:
        r["err_L_exp"] = r["length_mm"] - LENGTH_MID
        r["err_D_exp"] = r["footprint_mm"] - FOOT_MID
        r["err_L_ref"] = r["length_mm"] - finest_exlo["length_mm"] if finest_exlo else float("nan")
        r["err_D_ref"] = r["footprint_mm"] - finest_exlo["footprint_mm"] if finest_exlo else float("nan")
        r["order_L"] = float("nan")
    # order between two successive resolutions of one code, each measured against that
    # code's finest run: p = ln(e_k / e_k+1) / ln(dx_k / dx_k+1)
    for code in {r["code"] for r in rows}:
        own = sorted((r for r in rows if r["code"] == code), key=lambda r: r["refine"])
        finest = own[-1]["length_mm"]
        for coarse, fine in zip(own[:-2], own[1:-1]):
            e1, e2 = abs(coarse["length_mm"] - finest), abs(fine["length_mm"] - finest)
            if e1 > 0.0 and e2 > 0.0:
                fine["order_L"] = math.log(e1 / e2) / math.log(float(fine["refine"] / coarse["refine"]))


# the accuracy a run must reach for the time-to-solution column: final length within the
# experimental band, footprint within 2 % of the footprint of the finest run of its own
# code (the converged value of that code; the finest run itself cannot certify its own
# convergence and does not count)
FOOT_TOLERANCE = 0.02


def reaches_accuracy(row, finest):
    return (LENGTH_BAND[0] <= row["length_mm"] <= LENGTH_BAND[1]
            and abs(row["footprint_mm"] - finest["footprint_mm"]) <= FOOT_TOLERANCE * finest["footprint_mm"]
            and row["refine"] < finest["refine"])


def time_to_accuracy(rows):
    """Per code: the cheapest run (CPU seconds) that reaches the accuracy above, or None."""
    out = {}
    for code in LABELS:
        own = [r for r in rows if r["code"] == code]
        if not own:
            continue
        finest = max(own, key=lambda r: r["refine"])
        reached = [r for r in own if reaches_accuracy(r, finest)]
        out[code] = (min(reached, key=lambda r: r["cpu_s"]) if reached else None, finest)
    return out


def markdown_time_to_accuracy(rows):
    """The time-to-solution table."""
    tta = time_to_accuracy(rows)
    lines = ["Time to solution: CPU seconds of the cheapest run whose final length is in the "
             f"experimental band ({LENGTH_BAND[0]}-{LENGTH_BAND[1]} mm) and whose footprint is within "
             f"{100 * FOOT_TOLERANCE:.0f} % of the footprint of the finest run of the same code:", "",
             "| code | finest run (refine, D) | cheapest run reaching it (refine) | L (mm) | D (mm) | CPU (s) | "
             "CPU / sph/exlo's |", "|---|---|---|---|---|---|---|"]
    exlo = tta.get("sphexlo", (None, None))[0]
    for code, (best, finest) in tta.items():
        head = f"| {LABELS[code]} | {fmt_refine(finest['refine'])}, {finest['footprint_mm']:.2f} |"
        if best is None:
            lines.append(head + " not reached | | | | |")
            continue
        ratio = f"{best['cpu_s'] / exlo['cpu_s']:.2f}" if exlo else ""
        lines.append(head + f" {fmt_refine(best['refine'])} | {best['length_mm']:.2f} | {best['footprint_mm']:.2f} | "
                     f"{best['cpu_s']:.1f} | {ratio} |")
    return "\n".join(lines) + "\n"


def fmt_refine(refine):
    """A resolution as written on the command line: 1/3, 1, 2."""
    return str(refine) if refine.denominator != 1 else str(refine.numerator)


def markdown(rows):
    """The ladder tables of the benchmark page, as markdown."""
    lines = ["| code | refine | along bar | particles (simulated) | steps | wall (s) | CPU (s) | "
             "M particle-steps/s (CPU) | (loop wall) | peak MB | L (mm) | D (mm) | L - exp (mm) | D - exp (mm) | "
             "L - finest sph/exlo (mm) | order of L | load |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        order = "" if math.isnan(r["order_L"]) else f"{r['order_L']:.2f}"
        lines.append(
            f"| {LABELS[r['code']]} | {fmt_refine(r['refine'])} | {float(r['along']):.0f} | "
            f"{r['particles']} ({r['simulated']}) | {r['steps']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | "
            f"{r['rate_cpu'] / 1e6:.3f} | {r['rate'] / 1e6:.3f} | {r['peak_mb']:.0f} | {r['length_mm']:.2f} | {r['footprint_mm']:.2f} | "
            f"{r['err_L_exp']:+.2f} | {r['err_D_exp']:+.2f} | {r['err_L_ref']:+.2f} | {order} | {r['load']} |")
    lines.append(f"| experiment | | | | | | | | | | {LENGTH_BAND[0]}-{LENGTH_BAND[1]} | "
                 f"{FOOT_BAND[0]}-{FOOT_BAND[1]} | | | | | |")
    lines += ["", "Throughput ratio sph/exlo / MACHDYN at the same resolution (particle-steps per "
              "CPU second of the whole run, each code with its own simulated particles; in brackets "
              "the same ratio from the wall time of the time-step loop, which a loaded machine "
              "distorts):", "",
              "| refine | " + " | ".join(f"vs {LABELS[c]}" for c in ("ulsph", "tlsph")) + " |",
              "|---|---|---|"]
    for refine in sorted({r["refine"] for r in rows}):
        at = {r["code"]: r for r in rows if r["refine"] == refine}
        if "sphexlo" not in at or not {"ulsph", "tlsph"} & set(at):
            continue
        cells = [f"{at['sphexlo']['rate_cpu'] / at[c]['rate_cpu']:.2f} ({at['sphexlo']['rate'] / at[c]['rate']:.2f})"
                 if c in at else "" for c in ("ulsph", "tlsph")]
        lines.append(f"| {fmt_refine(refine)} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n\n" + markdown_time_to_accuracy(rows)


def markdown_mpi(mpi):
    """The MPI table of the benchmark page, as markdown."""
    lines = []
    if mpi:
        lines += [f"MPI, {mpi[0]['steps']} steps at refine {fmt_refine(mpi[0]['refine'])}:", "",
                  "| code | ranks | loop time (s) | M particle-steps/s | speed-up | L (mm) | D (mm) | "
                  "KE left | load before |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in mpi:
            lines.append(f"| {LABELS[r['code']]} | {r['nprocs']} | {r['loop_s']:.2f} | {r['rate'] / 1e6:.3f} | "
                         f"{r['speedup']:.2f} | {r['length_mm']:.4f} | {r['footprint_mm']:.4f} | "
                         f"{100 * r['keratio']:.3f} % | {r['load']} |")
    return "\n".join(lines) + "\n"


def plot(rows, path):
    """PNG of the final-length and footprint errors against the run's CPU time, per code
    (on a shared machine the CPU time is the wall time the run would take alone)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    markers = {"sphexlo": "o-", "ulsph": "s--", "tlsph": "^:"}
    for code in ("sphexlo", "ulsph", "tlsph"):
        own = sorted((r for r in rows if r["code"] == code), key=lambda r: r["refine"])
        if not own:
            continue
        walls = [r["cpu_s"] for r in own]
        axes[0].plot(walls, [abs(r["err_L_exp"]) for r in own], markers[code], label=LABELS[code])
        axes[1].plot(walls, [abs(r["err_D_exp"]) for r in own], markers[code], label=LABELS[code])
        for r in own:
            axes[0].annotate(fmt_refine(r["refine"]), (r["cpu_s"], abs(r["err_L_exp"])),
                             textcoords="offset points", xytext=(4, 4), fontsize=7)
    half_l = 0.5 * (LENGTH_BAND[1] - LENGTH_BAND[0])
    half_d = 0.5 * (FOOT_BAND[1] - FOOT_BAND[0])
    axes[0].axhline(half_l, color="grey", lw=0.8, ls="-.", label="half width of the experimental band")
    axes[1].axhline(half_d, color="grey", lw=0.8, ls="-.", label="half width of the experimental band")
    # third panel: the CPU time to the accuracy of the time-to-solution table
    tta = time_to_accuracy(rows)
    names = [LABELS[c] for c in tta]
    values = [best["cpu_s"] if best else 0.0 for best, _ in tta.values()]
    bars = axes[2].bar(names, values, color=["C0", "C1", "C2"][:len(names)])
    for bar, (best, _) in zip(bars, tta.values()):
        axes[2].annotate(f"refine {fmt_refine(best['refine'])}" if best else "not reached",
                         (bar.get_x() + bar.get_width() / 2, max(bar.get_height(), 1e-3)),
                         ha="center", va="bottom", fontsize=8)
    axes[2].set_ylabel("CPU time to the accuracy (s)")
    axes[2].set_title(f"L in band, D within {100 * FOOT_TOLERANCE:.0f} % of own finest", fontsize=10)
    axes[0].set_ylabel("|final length - experiment| (mm)")
    axes[1].set_ylabel("|footprint diameter - experiment| (mm)")
    for ax in axes[:2]:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time of the run to rest, 1 rank (s)")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=8)
    axes[0].set_title("final length (labels: refine)", fontsize=10)
    axes[1].set_title("footprint diameter", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def write_csv(rows, path):
    """One line per run, refine and bar length as fractions."""
    keys = list(rows[0].keys())
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (fmt_refine(v) if isinstance(v, Fraction) else v) for k, v in r.items()})


def read_csv(path):
    """The rows of a ladder CSV written by write_csv."""
    rows = []
    with open(path) as f:
        for raw in csv.DictReader(f):
            r = {}
            for key, value in raw.items():
                if key in ("refine", "along"):
                    r[key] = Fraction(value)
                elif key in ("code", "load"):
                    r[key] = value
                elif key in ("nprocs", "particles", "simulated", "steps"):
                    r[key] = int(value)
                else:
                    r[key] = float(value)
            rows.append(r)
    return rows


def load_average():
    """The 1-minute load average of the machine, as text."""
    return f"{os.getloadavg()[0]:.2f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", nargs="+", default=["1/3", "2/3", "1", "4/3", "2", "3", "4"],
                        help="resolutions (fractions allowed)")
    parser.add_argument("--max-refine", type=Fraction, default=None, help="drop the resolutions above this")
    parser.add_argument("--codes", default="sphexlo,ulsph,tlsph")
    parser.add_argument("--cap", default="tlsph=2,ulsph=3", help="largest refine per code")
    parser.add_argument("--mpi-refine", type=Fraction, default=None, help="default: the finest of the ladder")
    parser.add_argument("--mpi-steps", type=int, default=300)
    parser.add_argument("--mpi-codes", default="sphexlo,ulsph", help="empty: no MPI comparison")
    parser.add_argument("--mpi-only", action="store_true", help="skip the ladder")
    parser.add_argument("--replot", metavar="CSV", help="only rewrite table and plot from a ladder CSV")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args()

    os.makedirs(args.out, exist_ok=True)
    if args.replot:
        rows = read_csv(args.replot)
        write_outputs(rows, [], args.out)
        print(open(os.path.join(args.out, "speed_accuracy.md")).read())
        return
    ladder = sorted(Fraction(r) for r in args.refine)
    if args.mpi_only:
        args.codes = ""
    if args.max_refine is not None:
        ladder = [r for r in ladder if r <= args.max_refine]
    codes = [c for c in args.codes.split(",") if c]
    for code in codes:
        if code not in INPUTS:
            sys.exit(f"speed_accuracy.py: unknown code {code} (use {', '.join(INPUTS)})")
    caps = {k: Fraction(v) for k, v in (item.split("=") for item in args.cap.split(",") if item)}

    rows, mpi = [], []
    with tempfile.TemporaryDirectory() as workdir:
        for refine in ladder:
            for code in codes:
                if refine > caps.get(code, refine):
                    continue
                before = load_average()
                r = run_case(code, refine, workdir)
                r["load"] = before
                rows.append(r)
                print(f"{LABELS[code]:9s} refine {fmt_refine(refine):4s}: {r['simulated']:7d} particles, "
                      f"{r['steps']:5d} steps, {r['wall_s']:7.1f} s, {r['rate'] / 1e6:.3f} M particle-steps/s, "
                      f"L = {r['length_mm']:.2f} mm, D = {r['footprint_mm']:.2f} mm (load {before})", flush=True)
                # written after every run, so that an interrupted ladder keeps what it measured
                write_outputs(rows, mpi, args.out)

        mpi_refine = args.mpi_refine if args.mpi_refine is not None else ladder[-1]
        for code in [c for c in args.mpi_codes.split(",") if c]:
            before = load_average()
            pair = [run_case(code, mpi_refine, workdir, nprocs, args.mpi_steps) for nprocs in (1, 2)]
            for r in pair:
                r["speedup"] = pair[0]["loop_s"] / r["loop_s"]
                r["load"] = before
            mpi += pair
            print(f"{LABELS[code]:9s} MPI refine {fmt_refine(mpi_refine)}, {args.mpi_steps} steps: "
                  f"1 rank {pair[0]['loop_s']:.2f} s, 2 ranks {pair[1]['loop_s']:.2f} s, "
                  f"speed-up {pair[1]['speedup']:.2f} (load before {before})", flush=True)
            write_outputs(rows, mpi, args.out)
    print()
    for name in ("speed_accuracy.md", "speed_accuracy_mpi.md"):
        if os.path.exists(os.path.join(args.out, name)) and (rows if name == "speed_accuracy.md" else mpi):
            print(open(os.path.join(args.out, name)).read())


def write_outputs(rows, mpi, out):
    """CSV files, markdown table and plot of everything measured so far."""
    if rows:
        add_errors(rows)
        write_csv(rows, os.path.join(out, "speed_accuracy.csv"))
        plot(rows, os.path.join(out, "speed_accuracy.png"))
        # the benchmark page shows the same plot: keep its copy the one of bench/results
        results = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
        if os.path.abspath(out) == results:
            shutil.copyfile(os.path.join(out, "speed_accuracy.png"),
                            os.path.join(results, "..", "..", "doc", "src", "img", "speed_accuracy.png"))
        with open(os.path.join(out, "speed_accuracy.md"), "w") as f:
            f.write(markdown(rows))
    if mpi:
        write_csv(mpi, os.path.join(out, "speed_accuracy_mpi.csv"))
        with open(os.path.join(out, "speed_accuracy_mpi.md"), "w") as f:
            f.write(markdown_mpi(mpi))


if __name__ == "__main__":
    main()
