"""Taylor impact in axisymmetry (pair_style sph/exlo/rz) at several resolutions, beside
the finest 3-D run of examples/taylor-3d.

    python bench/taylor_rz.py [--refine 1 2 4 8] [--vars alpha=0.8 hoop=kernel axis_dt=no]

Runs examples/taylor-rz/in.taylor-rz with the lmp launcher, one resolution after the
other on one core, and prints a markdown table of particles, steps, simulated time, wall
time, final length and footprint diameter with their deviation from the 3-D refine-4
result (23.19 mm, 19.52 mm, 151 680 particles, 23 min). Refine 8 takes about 4 minutes,
refine 16 about half an hour.
"""

import argparse
import os
import tempfile

from sphexlo.launch import print_values, run_lmp

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-rz")
REFERENCE_3D = {"length_mm": 23.19, "footprint_mm": 19.52, "wall_s": 23 * 60.0}


def run(refine, variables, workdir):
    """One run of the example; returns the numbers of its TAYLOR line and the wall time."""
    values = {"refine": refine, "dumpfile": os.path.join(workdir, f"dump.r{refine}")}
    for assignment in variables:
        name, value = assignment.split("=", 1)
        values[name] = value
    result = run_lmp(os.path.join(EXAMPLE, "in.taylor-rz"), values)
    line = print_values(result.output, "TAYLOR")
    line.update(refine=refine, wall_s=result.wall)
    return line


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--vars", nargs="*", default=[], help="index variables of the input, name=value")
    args = parser.parse_args()
    ref = REFERENCE_3D
    print("| refine | particles | steps | simulated time (us) | wall time (s) | cost / 3-D refine 4 | "
          "final length (mm) | vs 3-D | footprint diameter (mm) | vs 3-D | KE left | energy balance |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as workdir:
        for refine in args.refine:
            r = run(refine, args.vars, workdir)
            dl = 100 * (r["length_mm"] / ref["length_mm"] - 1)
            dd = 100 * (r["footprint_mm"] / ref["footprint_mm"] - 1)
            print(f"| {refine} | {r['particles']:.0f} | {r['steps']:.0f} | {r['time_us']:.1f} | "
                  f"{r['wall_s']:.1f} | {r['wall_s'] / ref['wall_s']:.3f} | {r['length_mm']:.2f} | "
                  f"{dl:+.1f} % | {r['footprint_mm']:.2f} | {dd:+.1f} % | {100 * r['keratio']:.2f} % | "
                  f"{100 * r['balance']:+.2f} % |", flush=True)
    print("| 3-D refine 4 | 151680 | 5950 | 54.4 | 1380 | 1 | 23.19 | | 19.52 | | | |")
    print("| experiment | | | | | | 23.13-23.59 | | 16.70-17.04 | | | |")


if __name__ == "__main__":
    main()
