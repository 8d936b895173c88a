"""Largest drift of the energy balance that the default watchdog of fix sph/exlo sees
in every example, run at its smallest size, one at a time, on one core.

    python bench/watchdog_drift.py [--out bench/results/watchdog_drift.md]

Each run's log has the line 'fix sph/exlo: energy watchdog: largest drift of the
balance X at step S; largest integration error Y at step T' (one per run command; the
largest of each is kept) and any watchdog warning. The table goes into
doc/src/extremes.rst."""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LMP = os.path.join(os.path.dirname(sys.executable), "lmp")

# example folder, input, variables of the smallest size
CASES = [
    ("taylor-3d", "in.taylor3d", {"refine": 1}),
    ("taylor-3d", "in.taylor3d", {"refine": 1, "viscosity": "monaghan"}),
    ("taylor-3d", "in.taylor3d", {"refine": 1, "viscosity": "balsara"}),
    ("taylor-3d", "in.taylor3d", {"refine": 1, "mu": 0.2}),
    ("taylor-2d", "in.taylor2d", {}),
    ("taylor-rz", "in.taylor-rz", {"refine": 1}),
    ("taylor-steel", "in.taylor-steel-3d", {"across": 4}),
    ("taylor-steel", "in.taylor-steel-rz", {"across": 8}),
    ("contact", "in.projectile", {"refine": 1}),
    ("contact", "in.rings", {"refine": 1}),
    ("plate-impact", "in.plate_impact", {"dx": 1.0e-3}),
    ("hypervelocity", "in.hypervelocity", {"layers": 2}),
]

DRIFT = re.compile(r"energy watchdog: largest drift of the balance (\S+) at step (\d+)")
INTEGRATION = re.compile(r"largest integration error (\S+) at step (\d+)")


def run(folder, script, variables):
    cwd = os.path.join(REPO, "examples", folder)
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [LMP, "-in", script, "-log", "none", "-nocite", "-var", "dumpfile",
               os.path.join(tmp, "dump")]
        for name, value in variables.items():
            cmd += ["-var", name, str(value)]
        start = time.time()
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
        wall = time.time() - start
    out = proc.stdout + proc.stderr
    drifts = [(float(d), int(s)) for d, s in DRIFT.findall(out)]
    worst = max(drifts, key=lambda d: abs(d[0])) if drifts else (float("nan"), -1)
    errors = [(float(d), int(s)) for d, s in INTEGRATION.findall(out)]
    integration = max(errors, key=lambda d: abs(d[0])) if errors else (0.0, -1)
    warnings = sum("energy balance drifted" in line or "integration error of the energy" in line
                   for line in out.splitlines())
    steps = re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms", out)
    nsteps = sum(int(s) for s, _ in steps)
    natoms = steps[0][1] if steps else "?"
    off = "watchdog is off" in out
    return proc.returncode, worst, integration, warnings, nsteps, natoms, wall, off


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="write the markdown table to this file")
    args = parser.parse_args()
    rows = ["| example | variables | particles | steps | largest drift | at step "
            "| largest integration error | at step | warnings | rc |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for folder, script, variables in CASES:
        rc, (drift, step), (error, error_step), warnings, nsteps, natoms, wall, off = run(
            folder, script, variables)
        shown = " ".join(f"{k}={v}" for k, v in variables.items()) or "(defaults)"
        drift_text = "off" if off else f"{drift:+.2e}"
        error_text = "off" if off else f"{error:+.2e}"
        rows.append(f"| {folder}/{script} | {shown} | {natoms} | {nsteps} | {drift_text} | {step} "
                    f"| {error_text} | {error_step} | {warnings} | {rc} |")
        print(rows[-1], f"({wall:.0f} s)", flush=True)
    text = "\n".join(rows) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    print(text)


if __name__ == "__main__":
    main()
