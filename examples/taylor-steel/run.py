"""Taylor impact of the DynELA 42CrMo4 steel bar at several resolutions, axisymmetric
and 3-D, against the finite-element results of DynELA (cross-checked there with
Abaqus).

    python run.py [--rz 8 16 32] [--3d 4 8] [--3d-16] [--pair-options "viscosity ..."]
                  [--fix-options "..."] [--vars alpha=0.5 beta=0.5]
                  [--plugin build/sphexloplugin.so]

Runs in.taylor-steel-rz and in.taylor-steel-3d with the LAMMPS binary of the lammps
wheel, one run after the other, serial, and prints a markdown table: particles across
the radius, particles, steps, wall time, final length and impact-face diameter with
their deviations from DynELA (axisymmetric 26.52 / 11.15 mm, 3-D 26.52 / 11.18 mm),
energy balance, and the largest plastic strain and temperature (DynELA gives those of
the element at the centre of the impact face: 1.78 and 582 C axisymmetric, 1.84 and
597 C in 3-D). The 3-D run at 16 across (about 130 000 particles) is left out unless
--3d-16 is given: on one core it takes of the order of half an hour.
"""

import argparse
import os
import tempfile

from sphexlo.launch import print_values, run_lmp

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = {"rz": "in.taylor-steel-rz", "3-D": "in.taylor-steel-3d"}
# DynELA, Documentation/ImpactSamples.tex of pantale/DynELA-v3.0: final length and
# final diameter of the impact face (mm)
REFERENCE = {"rz": (26.52, 11.15), "3-D": (26.52, 11.18)}


def run(geometry, across, args, workdir):
    """One run; returns the numbers of its TAYLOR line and the wall time."""
    values = {"across": across, "dumpfile": os.path.join(workdir, f"dump.{geometry}.{across}")}
    if args.pair_options:
        values["pair_options"] = args.pair_options
    if args.fix_options:
        values["fix_options"] = args.fix_options
    for assignment in args.vars:
        name, value = assignment.split("=", 1)
        values[name] = value
    result = run_lmp(os.path.join(HERE, INPUTS[geometry]), values, plugin=args.plugin)
    line = print_values(result.output, "TAYLOR")
    line.update(wall_s=result.wall)
    return line


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rz", type=int, nargs="*", default=[8, 16, 32],
                        help="particles across the radius of the axisymmetric runs")
    parser.add_argument("--3d", dest="three_d", type=int, nargs="*", default=[4, 8],
                        help="particles across the radius of the 3-D runs")
    parser.add_argument("--3d-16", dest="three_d_16", action="store_true",
                        help="add the 3-D run at 16 across (slow)")
    parser.add_argument("--pair-options", default="", help="further pair_style keywords")
    parser.add_argument("--fix-options", default="", help="further fix sph/exlo keywords")
    parser.add_argument("--vars", nargs="*", default=[],
                        help="index variables of the inputs, name=value")
    parser.add_argument("--plugin", default=None,
                        help="plugin shared object to load instead of the installed one")
    args = parser.parse_args()
    runs = [("rz", n) for n in args.rz] + [("3-D", n) for n in args.three_d]
    if args.three_d_16 and 16 not in args.three_d:
        runs.append(("3-D", 16))

    options = " ".join(filter(None, [args.pair_options, args.fix_options] + args.vars))
    print(f"Taylor impact, 42CrMo4 steel at 287 m/s, 80 us; options: {options or 'defaults'}")
    print()
    print("| geometry | across | particles | steps | wall (s) | initial length (mm) | "
          "length (mm) | vs DynELA | diameter (mm) | vs DynELA | energy balance | "
          "max plastic strain | max T (C) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as workdir:
        for geometry, across in runs:
            r = run(geometry, across, args, workdir)
            ref_length, ref_diameter = REFERENCE[geometry]
            dl = 100.0 * (r["length_mm"] / ref_length - 1.0)
            dd = 100.0 * (r["diameter_mm"] / ref_diameter - 1.0)
            print(f"| {geometry} | {across} | {r['particles']:.0f} | {r['steps']:.0f} | "
                  f"{r['wall_s']:.0f} | {r['length0_mm']:.2f} | {r['length_mm']:.2f} | "
                  f"{dl:+.1f} % | {r['diameter_mm']:.2f} | {dd:+.1f} % | "
                  f"{100.0 * r['balance']:+.2f} % | {r['epsp_max']:.2f} | {r['tmax_C']:.0f} |",
                  flush=True)
    print("| DynELA axisymmetric (Abaqus) | | 250 elements | | | 32.40 | 26.52 (26.56) | | "
          "11.15 (11.16) | | | 1.78 (1.81) | 582 (591) |")
    print("| DynELA 3-D (Abaqus) | | 4455 elements | | | 32.40 | 26.52 (26.55) | | "
          "11.18 (11.22) | | | 1.84 (1.84) | 597 (597) |")


if __name__ == "__main__":
    main()
