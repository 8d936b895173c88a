"""Side-by-side speed of two builds of the plugin on the same scene, in one run.

    python bench/pair_speed.py OLD.so NEW.so [--refine 2] [--steps 300] [--repeat 3]
        [--extra "pair_style keywords"] [--material ArmcoIron]

Runs the first `--steps` steps of the 3-D Taylor impact (examples/taylor-3d) with each
plugin in turn, alternating A B A B ... so that a shared, noisy machine affects both
alike, and reports particle-steps per second and the time in the pair style, with the
ratio B/A of the medians. The LAMMPS executable of the lammps wheel is run directly
(sphexlo.launch.run_lmp) with only the given plugin on LAMMPS_PLUGIN_PATH, so the
installed plugin is not picked up.
"""

import argparse
import os
import statistics
import tempfile

from sphexlo.launch import loop_time, run_lmp, section_time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-3d", "in.taylor3d")


def run_once(plugin, args, workdir):
    """The first `--steps` steps of the example with one plugin build (its variables
    refine, nsteps, pair_options, material)."""
    variables = {"refine": args.refine, "nsteps": args.steps, "pair_options": args.extra,
                 "material": args.material, "dumpfile": os.path.join(workdir, "dump.speed")}
    out = run_lmp(EXAMPLE, variables, plugin=plugin).output
    seconds, nsteps, natoms = loop_time(out)
    return natoms * nsteps / seconds, section_time(out, "Pair"), natoms


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--refine", type=int, default=2)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--extra", default="")
    parser.add_argument("--material", default="ArmcoIron")
    args = parser.parse_args()
    results = {"old": [], "new": []}
    with tempfile.TemporaryDirectory() as workdir:
        for _ in range(args.repeat):
            for key in ("old", "new"):
                rate, pair, natoms = run_once(getattr(args, key), args, workdir)
                results[key].append((rate, pair))
                print(f"{key}: {rate / 1e6:.3f} M particle-steps/s, pair {pair:.2f} s", flush=True)
    old = statistics.median(r[0] for r in results["old"])
    new = statistics.median(r[0] for r in results["new"])
    old_pair = statistics.median(r[1] for r in results["old"])
    new_pair = statistics.median(r[1] for r in results["new"])
    print(f"\n{natoms} particles, {args.steps} steps, medians of {args.repeat}:")
    print(f"  throughput old {old / 1e6:.3f}, new {new / 1e6:.3f} M particle-steps/s: "
          f"ratio new/old {new / old:.3f}")
    print(f"  pair time  old {old_pair:.2f} s, new {new_pair:.2f} s: ratio old/new {old_pair / new_pair:.3f}")


if __name__ == "__main__":
    main()
