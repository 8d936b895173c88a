"""Taylor-impact validation runs: the 3-D example at several resolutions.

    python bench/taylor_validation.py [--refine 1 2 4] [--extra "artificial_stress 0.3 4"]

Runs examples/taylor-3d/in.taylor3d unchanged with its input variables (refine,
pair_options, dumpfile) through sphexlo.launch.run_lmp, one resolution after the other
on one core, and prints a markdown table of particles, steps, simulated time,
wall time, peak memory, final length and footprint diameter beside the experiment and
the source paper's SPH. Refine 4 (152k particles) takes about 20 minutes.
"""

import argparse
import os
import tempfile

from sphexlo.launch import loop_time, print_values, run_lmp

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-3d")


def example(name):
    """Path of the input `name` of examples/taylor-3d (run unchanged from its folder)."""
    return os.path.join(EXAMPLE, name)


def taylor_line(out):
    """The values of the last TAYLOR line of a run's output, as a dict of floats."""
    return print_values(out, "TAYLOR")


def run(refine, extra, workdir):
    result = run_lmp(example("in.taylor3d"),
                     {"refine": refine, "pair_options": extra,
                      "dumpfile": os.path.join(workdir, f"dump.r{refine}")}, measure=True)
    values = taylor_line(result.output)
    values.update(refine=refine, wall_s=result.wall, peak_mb=result.peak_mb)
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--extra", default="", help="extra pair_style keywords (the variable "
                        "pair_options of the input)")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        for refine in args.refine:
            rows.append(run(refine, args.extra, workdir))
            r = rows[-1]
            print(f"refine {refine}: {r['particles']:.0f} particles, {r['steps']:.0f} steps, "
                  f"{r['wall_s']:.1f} s, L = {r['length_mm']:.2f} mm, D = {r['footprint_mm']:.2f} mm",
                  flush=True)
    print()
    print("| particles along the bar | particles | steps | simulated time (us) | wall time (s) | "
          "peak memory (MB) | final length (mm) | footprint diameter (mm) | KE left | energy balance |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {30 * r['refine']} | {r['particles']:.0f} | {r['steps']:.0f} | {r['time_us']:.1f} | "
              f"{r['wall_s']:.1f} | {r['peak_mb']:.0f} | {r['length_mm']:.2f} | {r['footprint_mm']:.2f} | "
              f"{100 * r['keratio']:.2f} % | {100 * r['balance']:+.2f} % |")
    print("| experiment | | | | | | 23.13-23.59 | 16.70-17.04 | | |")
    print("| paper SPH | 1830 | | | | | 22.75 | 16.12 | | |")


if __name__ == "__main__":
    main()
