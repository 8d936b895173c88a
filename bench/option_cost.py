"""Cost and effect of each optional term, one at a time against the default, on the
3-D Taylor impact (examples/taylor-3d), in one run.

    python bench/option_cost.py [--cost-refine 2] [--steps 300] [--repeat 3]

Cost: particle-steps per second over the first `--steps` steps at `--cost-refine`, each
variant run `--repeat` times, interleaved (A B C ... A B C ...) so that a shared,
noisy machine affects all alike; the median is reported as a ratio to the default.
Effect: one full run to rest per variant at refine 1 (final length, footprint diameter,
energy balance). Prints a markdown table; --csv and --png also write the numbers and a
two-panel chart (speed against the default; change of final length and footprint).
"""

import argparse
import os
import statistics
import sys
import tempfile

from sphexlo.launch import loop_time, print_values, run_lmp

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-3d", "in.taylor3d")

# name and the input variables of examples/taylor-3d/in.taylor3d that select it
VARIANTS = [
    ("default (EPP, cubic, alpha=beta=1)", {}),
    ("strength none (hydrodynamic)", {"material": "ArmcoIronHydro"}),
    ("strength elastic (never yields)", {"material": "ArmcoIronElastic"}),
    ("strength johnson-cook", {"material": "ArmcoIronJC"}),
    ("viscosity alpha=beta=0.5", {"alpha": 0.5, "beta": 0.5}),
    ("artificial_stress 0.3 4", {"pair_options": "artificial_stress 0.3 4"}),
    ("xsph 0.5", {"fix_options": "xsph 0.5"}),
    ("kernel wendland2", {"pair_options": "kernel wendland2"}),
    ("kernel wendland4", {"pair_options": "kernel wendland4"}),
    ("density summation", {"pair_options": "density summation"}),
    ("momentum average", {"pair_options": "momentum average"}),
    ("correction yes", {"pair_options": "correction yes"}),
]


def lmp(variables, workdir, refine, steps=None, dump="dump.x"):
    """Output of one run of the example with the variant's variables (the first
    `steps` steps if given, else to rest)."""
    values = dict(variables, refine=refine, dumpfile=os.path.join(workdir, dump))
    if steps is not None:
        values["nsteps"] = steps
    return run_lmp(EXAMPLE, values).output


def throughput(out):
    seconds, steps, atoms = loop_time(out)
    return atoms * steps / seconds


def write_csv(path, rows):
    import csv

    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def plot(path, rows, ref, cost_refine):
    """Speed ratio (left) and change of final length and footprint (right) per option."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [r["option"] for r in rows]
    y = range(len(rows))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 0.42 * len(rows) + 1.5), sharey=True)
    left.barh(y, [r["speed"] for r in rows], color="tab:blue")
    left.axvline(1.0, color="k", lw=0.8)
    left.set_xlabel(f"particle-steps/s relative to the default (refine {cost_refine})")
    left.set_yticks(list(y))
    left.set_yticklabels(names)
    left.invert_yaxis()
    # a bar that rebounds leaves no footprint: show no bar for it
    dl = [r["length_mm"] - ref["length_mm"] for r in rows]
    df = [r["footprint_mm"] - ref["footprint_mm"] if r["footprint_mm"] > 0 else 0.0 for r in rows]
    right.barh([i - 0.2 for i in y], dl, height=0.4, label="final length")
    right.barh([i + 0.2 for i in y], df, height=0.4, label="footprint diameter")
    right.axvline(0.0, color="k", lw=0.8)
    right.set_xlabel("change against the default at refine 1 (mm)")
    limit = 4.0
    right.set_xlim(-limit, limit)
    # changes beyond the axis (the hydrodynamic bar) are written at the edge
    for i, (a, b) in enumerate(zip(dl, df)):
        for offset, value in ((-0.2, a), (0.2, b)):
            if abs(value) > limit:
                right.text(0.97 * limit * (1 if value > 0 else -1), i + offset, f"{value:+.1f}",
                           ha="right" if value > 0 else "left", va="center", fontsize=8, color="w")
    right.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cost-refine", type=int, default=2)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--no-cost", action="store_true", help="only the effect (full runs at refine 1)")
    parser.add_argument("--csv", help="write the table as CSV to this file")
    parser.add_argument("--png", help="write the chart to this PNG file")
    parser.add_argument("--from-csv", help="only redraw the chart (--png) from a CSV written before")
    args = parser.parse_args()
    if args.from_csv:
        import csv

        with open(args.from_csv) as f:
            rows = [{k: (v if k == "option" else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]
        plot(args.png, rows, rows[0], args.cost_refine)
        return
    if args.no_cost:
        args.repeat = 0
    rates = {v[0]: [] for v in VARIANTS}
    effect = {}
    with tempfile.TemporaryDirectory() as workdir:
        for _ in range(args.repeat):
            for name, variables in VARIANTS:
                rates[name].append(throughput(lmp(variables, workdir, args.cost_refine,
                                                  args.steps)))
        for name, variables in VARIANTS:
            effect[name] = print_values(lmp(variables, workdir, 1), "TAYLOR")
            print(f"{name}: done", file=sys.stderr, flush=True)
    def median(values):
        return statistics.median(values) if values else float("nan")

    base = median(rates[VARIANTS[0][0]])
    ref = effect[VARIANTS[0][0]]
    rows = []
    for name, *_ in VARIANTS:
        e = effect[name]
        rows.append({"option": name, "rate": median(rates[name]), "speed": median(rates[name]) / base,
                     "length_mm": e["length_mm"], "footprint_mm": e["footprint_mm"],
                     "steps": e["steps"], "balance": e["balance"]})
    if args.csv:
        write_csv(args.csv, rows)
    if args.png:
        plot(args.png, rows, ref, args.cost_refine)
    print(f"| option | M particle-steps/s (refine {args.cost_refine}) | speed vs default | "
          "final length (mm) | footprint (mm) | steps | energy balance |")
    print("|---|---|---|---|---|---|---|")
    for name, *_ in VARIANTS:
        rate = median(rates[name])
        e = effect[name]
        # a bar that rebounds off the wall (elastic) leaves no particle at the wall
        foot = (f"{e['footprint_mm']:.2f} ({e['footprint_mm'] - ref['footprint_mm']:+.2f})"
                if e["footprint_mm"] > 0 else "n/a (rebounds)")
        print(f"| {name} | {rate / 1e6:.3f} | {rate / base:.2f} | {e['length_mm']:.2f} "
              f"({e['length_mm'] - ref['length_mm']:+.2f}) | {foot} | {e['steps']:.0f} | "
              f"{100 * e['balance']:+.2f} % |")


if __name__ == "__main__":
    main()
