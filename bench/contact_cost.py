"""Cost of the contact between bodies (pair_style sph/exlo keyword contact), in one run.

    python bench/contact_cost.py [--steps 1000] [--repeat 3]

Runs the first `--steps` steps of the two examples of examples/contact (rubber rings,
copper projectile on an aluminium plate) with and without the keyword, interleaved
(yes no yes no ...) so that a shared, noisy machine affects both alike, and reports
the median time per step and the time in the pair style, with the ratio yes/no.
Without the keyword the two bodies are one body of the SPH sums: the cost compared
is that of contact against the cross-body SPH interactions it replaces.
"""

import argparse
import os
import statistics
import tempfile

from sphexlo.launch import loop_time, run_lmp, section_time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "examples", "contact")
SCENES = {"rings": "in.rings", "projectile": "in.projectile"}


def run_once(name, contact, steps, workdir):
    """The first `steps` steps of an example (its variables nsteps and contact)."""
    out = run_lmp(os.path.join(EXAMPLES, SCENES[name]),
                  {"contact": contact, "nsteps": steps,
                   "dumpfile": os.path.join(workdir, "dump.cost")}).output
    seconds, nsteps, natoms = loop_time(out)
    return seconds / nsteps, section_time(out, "Pair") / nsteps, natoms


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print("| scene | atoms | contact no: ms/step (pair) | contact yes: ms/step (pair) | ratio yes/no (pair) |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as workdir:
        for name in SCENES:
            times = {"yes": [], "no": []}
            for _ in range(args.repeat):
                for contact in ("yes", "no"):
                    step, pair, natoms = run_once(name, contact, args.steps, workdir)
                    times[contact].append((step, pair))
            med = {k: (statistics.median(t[0] for t in v), statistics.median(t[1] for t in v))
                   for k, v in times.items()}
            print(f"| {name} | {natoms} | {1e3 * med['no'][0]:.3f} ({1e3 * med['no'][1]:.3f}) | "
                  f"{1e3 * med['yes'][0]:.3f} ({1e3 * med['yes'][1]:.3f}) | "
                  f"{med['yes'][0] / med['no'][0]:.3f} ({med['yes'][1] / med['no'][1]:.3f}) |", flush=True)


if __name__ == "__main__":
    main()
