"""Compare the last snapshots of two LAMMPS text dumps ('dump custom' / 'write_dump').

    python .ci/compare_dumps.py A B [--tol 1e-10] [--label NAME]

Atoms are matched by id. For every column the difference is relative to the largest
magnitude of that column in B (so that components that pass through zero, such as a
shear stress, are judged on the scale of the field). Prints the largest relative
difference and the column where it occurs; exits 1 above the tolerance or when the two
dumps do not hold the same atoms and columns.
"""

import argparse
import sys

import numpy as np


def last_snapshot(path):
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise SystemExit(f"compare_dumps: {path} holds no snapshot")
    k = starts[-1]
    natoms = int(lines[k + 3])
    header = lines[k + 8].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in lines[k + 9 : k + 9 + natoms]])
    if data.shape != (natoms, len(header)):
        raise SystemExit(f"compare_dumps: {path}: last snapshot is incomplete")
    order = np.argsort(data[:, header.index("id")])
    return int(lines[k + 1]), header, data[order]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--tol", type=float, default=1e-10)
    parser.add_argument("--label", default="")
    args = parser.parse_args(argv)
    step_a, head_a, a = last_snapshot(args.a)
    step_b, head_b, b = last_snapshot(args.b)
    label = args.label or f"{args.a} vs {args.b}"
    if head_a != head_b or a.shape != b.shape or step_a != step_b:
        print(f"compare_dumps: {label}: different dumps (step {step_a} vs {step_b}, "
              f"columns {head_a} vs {head_b}, shape {a.shape} vs {b.shape})")
        return 1
    if not np.array_equal(a[:, head_a.index("id")], b[:, head_b.index("id")]):
        print(f"compare_dumps: {label}: the atom ids differ")
        return 1
    worst, where = 0.0, "-"
    for j, name in enumerate(head_a):
        scale = np.abs(b[:, j]).max()
        diff = np.abs(a[:, j] - b[:, j]).max()
        rel = diff / scale if scale > 0 else diff
        if rel > worst:
            worst, where = rel, name
    verdict = "ok" if worst <= args.tol else "FAILED"
    print(f"compare_dumps: {label}: step {step_a}, {a.shape[0]} atoms, {len(head_a)} columns: "
          f"max relative difference {worst:.3e} (column {where}), tolerance {args.tol:.0e}: {verdict}")
    return 0 if worst <= args.tol else 1


if __name__ == "__main__":
    sys.exit(main())
