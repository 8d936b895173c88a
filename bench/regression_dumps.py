"""Same scenes, two builds of the plugin: do they give the same particles?

    python bench/regression_dumps.py OLD.so NEW.so [--ranks 1 2] [--cases taylor-3d ...]
                                     [--vars viscosity=monaghan ...]

Runs every example scene with each plugin (the LAMMPS executable of the lammps wheel with
`plugin load`, so the installed plugin is not picked up), writes the final state of every
atom (position, velocity and the nine public columns of fix sph/exlo) sorted by atom ID,
and reports for each scene and rank count whether the two are bitwise identical, and
otherwise the largest difference relative to the largest magnitude of that column. A
refactoring that changes no result shows 0; one that had to change the order of a
floating-point sum shows round-off grown over the run.
"""

import argparse
import os
import tempfile

import numpy as np

from sphexlo.launch import run_lmp

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.abspath(os.path.join(HERE, "..", "examples"))
POTENTIALS = os.path.abspath(os.path.join(HERE, "..", "potentials"))

# scene -> (input, variables); the resolutions of the refactoring acceptance list
CASES = {
    "taylor-3d": ("taylor-3d/in.taylor3d", {"refine": "1"}),
    "taylor-2d": ("taylor-2d/in.taylor2d", {}),
    "taylor-rz": ("taylor-rz/in.taylor-rz", {"refine": "4"}),
    "plate-impact": ("plate-impact/in.plate_impact", {}),
    "contact-rings": ("contact/in.rings", {}),
    "contact-projectile": ("contact/in.projectile", {}),
    "hypervelocity": ("hypervelocity/in.hypervelocity", {"layers": "4"}),
}
COLUMNS = "x y z vx vy vz " + " ".join(f"f_int[{k}]" for k in range(1, 10))


def run(plugin, case, ranks, workdir, extra=None):
    """The final state of every atom of one scene, sorted by atom ID: the example is
    included unchanged from a folder two levels below workdir, where ../../potentials
    leads to the shipped material files, and its dump goes into workdir."""
    path, variables = CASES[case]
    variables = dict(variables, **(extra or {}))
    scene_dir = os.path.join(workdir, "examples", "scene")
    os.makedirs(scene_dir)
    os.symlink(POTENTIALS, os.path.join(workdir, "potentials"))
    final = os.path.join(workdir, "final.dump")
    script = os.path.join(scene_dir, "in.scene")
    with open(script, "w") as f:
        f.write(f"include {os.path.join(EXAMPLES, path)}\n")
        f.write(f"write_dump all custom {final} id {COLUMNS} modify sort id format float %.17g\n")
    run_lmp(script, variables, nprocs=ranks, plugin=plugin)
    return np.loadtxt(final, skiprows=9)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    parser.add_argument("--vars", nargs="+", default=[], metavar="NAME=VALUE",
                        help="index variables for every scene, e.g. viscosity=monaghan to "
                             "compare the Monaghan path of two builds")
    args = parser.parse_args()
    extra = dict(assignment.split("=", 1) for assignment in args.vars)
    worst = 0.0
    for case in args.cases:
        for ranks in args.ranks:
            data = []
            for plugin in (args.old, args.new):
                with tempfile.TemporaryDirectory() as workdir:
                    data.append(run(os.path.abspath(plugin), case, ranks, workdir, extra))
            a, b = data
            if a.shape != b.shape or not np.array_equal(a[:, 0], b[:, 0]):
                print(f"{case:20s} np={ranks}  DIFFERENT ATOMS ({a.shape} vs {b.shape})")
                worst = np.inf
                continue
            scale = np.maximum(np.abs(a).max(axis=0), np.finfo(float).tiny)
            rel = (np.abs(a - b) / scale)[:, 1:].max()
            worst = max(worst, rel)
            verdict = "bitwise identical" if np.array_equal(a, b) else f"max rel diff {rel:.3e}"
            print(f"{case:20s} np={ranks}  atoms={len(a):6d}  {verdict}", flush=True)
    print(f"worst relative difference: {worst:.3e}")


if __name__ == "__main__":
    main()
