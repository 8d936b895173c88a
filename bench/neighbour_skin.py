"""Neighbour skin and rebuild check of the 3-D Taylor impact, measured in one run.

    python bench/neighbour_skin.py [--refine 2] [--steps 600] [--repeat 3]
        [--skins 0.05 0.1 0.2 0.3 0.5]

A larger skin means fewer neighbour-list builds but more pairs outside the kernel support
in every force evaluation; a smaller one the opposite. This runs the first `--steps` steps
of examples/taylor-3d (the fastest-deforming part of the impact) for each skin, given as
a fraction of the particle spacing, with `neigh_modify every 1 delay 0 check yes`, the
variants interleaved so that a shared machine affects all alike, and prints a markdown
table of the medians: particle-steps per second, time in pair and in neighbour builds,
number of builds, and dangerous builds (must be 0: a list built too late misses pairs).
"""

import argparse
import os
import re
import statistics
import sys
import tempfile

from sphexlo.launch import loop_time, run_lmp, section_time

from taylor_validation import example


def run_once(skin_fraction, args, workdir):
    """The 3-D Taylor example with the skin set to `skin_fraction` spacings (its
    variable skin)."""
    variables = {"refine": args.refine, "nsteps": args.steps, "skin": skin_fraction,
                 "dumpfile": os.path.join(workdir, "dump.skin")}
    out = run_lmp(example("in.taylor3d"), variables).output
    seconds, nsteps, natoms = loop_time(out)
    # the breakdown of the main run (the shape measurement at the end is a run 0)
    builds = int(re.findall(r"Neighbor list builds = (\d+)", out)[0])
    dangerous = int(re.findall(r"Dangerous builds = (\d+)", out)[0])
    return {"rate": natoms * nsteps / seconds, "pair": section_time(out, "Pair"),
            "neigh": section_time(out, "Neigh"), "builds": builds, "dangerous": dangerous,
            "natoms": natoms}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", type=int, default=2)
    parser.add_argument("--steps", type=int, default=600)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--skins", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.3, 0.5])
    args = parser.parse_args()
    runs = {s: [] for s in args.skins}
    with tempfile.TemporaryDirectory() as workdir:
        for _ in range(args.repeat):
            for skin in args.skins:
                runs[skin].append(run_once(skin, args, workdir))
                print(f"skin {skin} dx: {runs[skin][-1]['rate'] / 1e6:.3f} M particle-steps/s",
                      file=sys.stderr, flush=True)
    med = {s: {k: statistics.median(r[k] for r in runs[s]) for k in runs[s][0]} for s in args.skins}
    best = max(med[s]["rate"] for s in args.skins)
    natoms = int(med[args.skins[0]]["natoms"])
    print(f"{natoms} particles, first {args.steps} steps, medians of {args.repeat} interleaved runs\n")
    print("| skin (dx) | M particle-steps/s | vs best | pair (s) | neighbour (s) | builds | dangerous |")
    print("|---|---|---|---|---|---|---|")
    for s in args.skins:
        m = med[s]
        print(f"| {s:g} | {m['rate'] / 1e6:.3f} | {m['rate'] / best:.2f} | {m['pair']:.2f} | "
              f"{m['neigh']:.2f} | {m['builds']:.0f} | {m['dangerous']:.0f} |")


if __name__ == "__main__":
    main()
