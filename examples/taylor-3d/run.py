"""Run the 3-D Taylor impact of Armco iron and compare with experiment.

    python run.py [--refine 1|2|4] [--plot taylor3d_profile.png]

Prints the final length and footprint diameter beside the experimental values and
the source paper's SPH result, and writes a PNG of the deformed profile.
"""

import argparse
import os
import time

import sphexlo
from sphexlo import dumps, taylor

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", type=int, default=1, help="1: 30 particles along the bar (paper)")
    parser.add_argument("--plot", default="taylor3d_profile.png")
    args = parser.parse_args()

    os.chdir(HERE)
    dump = f"dump.taylor3d.r{args.refine}"
    lmp = sphexlo.lammps(cmdargs=["-log", f"log.taylor3d.r{args.refine}", "-screen", "none",
                                  "-nocite", "-var", "refine", str(args.refine),
                                  "-var", "dumpfile", dump])
    start = time.perf_counter()
    lmp.file("in.taylor3d")
    wall_time = time.perf_counter() - start
    steps = int(lmp.get_thermo("step"))
    natoms = lmp.get_natoms()
    sim_time = lmp.extract_variable("time")
    ke_ratio = lmp.extract_variable("keratio")
    balance = lmp.extract_variable("balance")
    lmp.close()

    dx = 1.0e-3 / args.refine
    positions = dumps.read_dump(dump)["x"]
    result = taylor.metrics(positions, dx)
    print(f"Taylor impact 3-D, Armco iron at 221 m/s: {natoms} particles "
          f"({30 * args.refine} along the bar), {steps} steps to {sim_time * 1e6:.1f} us, "
          f"{wall_time:.1f} s")
    print(f"  kinetic energy left {100 * ke_ratio:.2f} % of the impact's, "
          f"energy balance error {100 * balance:+.4f} %")
    for line in taylor.report(result):
        print("  " + line)
    print(f"  footprint: median outline of the layer at the wall (compute sph/exlo/footprint); "
          f"twice the largest radius + dx, the earlier measure: {1e3 * result['rmax']:.2f} mm")
    print("  the anvil is frictionless (mu = 0); the experiment's anvil friction is unknown:")
    print("  lmp -in in.taylor3d -var mu 0.1 (or 0.2, 0.3) gives the friction sensitivity")
    print("  (doc/src/validation_taylor.rst, 'Anvil friction')")
    taylor.plot_profile(result, args.plot, title=f"Taylor impact 3-D, {natoms} particles")
    print(f"  profile plot: {os.path.join(HERE, args.plot)}")


if __name__ == "__main__":
    main()
