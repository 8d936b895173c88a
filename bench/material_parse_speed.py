"""Time of the material-file parser: many materials, and the fuzz test's cases.

    python bench/material_parse_speed.py [--materials 50000] [--bound 5]
        [--unittests build/unittest/unittest/cpp/sphexlo_unittests] [--fuzz-bound 30]

1. Writes a material file of ``--materials`` blocks and times ``pair_coeff`` reading it
   in a LAMMPS instance (sphexlo.lammps): the duplicate-name check of the parser was
   quadratic once (48,310 materials took 12 s, against 0.5 s for the rest of the parse).
   Fails (exit status 1) above ``--bound`` seconds.
2. If the C++ unit tests are built (``bash tools/run_tests.sh`` builds them), runs
   ``MaterialFileFuzz.*`` and reads the time it prints: fails above ``--fuzz-bound``
   seconds in all or 5 s for the slowest case (a hang or a pathological slow path).

These bounds were asserts of the unit tests; they are timings, which belong here: a
shared or slow machine can fail them without a fault in the code.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
UNITTESTS = os.path.join(HERE, "..", "build", "unittest", "unittest", "cpp", "sphexlo_unittests")


def parse_time(count):
    """Seconds for pair_coeff to read a file of ``count`` materials (the last one used)."""
    import sphexlo

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "many.sphexlo")
        with open(path, "w") as f:
            for i in range(count):
                f.write(f"material M{i}\n  units si\n  density 7850\n  eos linear c0 3630\n"
                        "  strength elastic shear 80e9\nend\n")
        lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        try:
            for cmd in ["units si", "region box block 0 1 0 1 0 1", "create_box 1 box",
                        "pair_style sph/exlo 1.0"]:
                lmp.command(cmd)
            start = time.perf_counter()
            lmp.command(f"pair_coeff * * {path} M{count - 1}")
            return time.perf_counter() - start
        finally:
            lmp.close()


def fuzz_times(binary):
    """(total seconds, slowest case) printed by MaterialFileFuzz, or None if not built."""
    if not os.path.exists(binary):
        return None
    out = subprocess.run([binary, "--gtest_filter=MaterialFileFuzz.*"], capture_output=True,
                         text=True, timeout=600).stdout
    match = re.search(r"; ([0-9.]+) s, slowest case ([0-9.]+) s", out)
    return (float(match.group(1)), float(match.group(2))) if match else None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--materials", type=int, default=50000)
    parser.add_argument("--bound", type=float, default=5.0)
    parser.add_argument("--unittests", default=UNITTESTS)
    parser.add_argument("--fuzz-bound", type=float, default=30.0)
    args = parser.parse_args(argv)
    ok = True
    seconds = parse_time(args.materials)
    print(f"pair_coeff with {args.materials} materials: {seconds:.2f} s (bound {args.bound} s)")
    ok &= seconds < args.bound
    fuzz = fuzz_times(args.unittests)
    if fuzz is None:
        print(f"fuzz test: {args.unittests} not built, not timed")
    else:
        print(f"fuzz test: {fuzz[0]:.2f} s, slowest case {fuzz[1]:.4f} s "
              f"(bounds {args.fuzz_bound} s, 5 s)")
        ok &= fuzz[0] < args.fuzz_bound and fuzz[1] < 5.0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
