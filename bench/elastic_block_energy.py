"""Energy of a free elastic block under both integrators of fix sph/exlo (issue 23, item 7).

    python bench/elastic_block_energy.py [--baseline OLD.so] [--out bench/results/elastic_block_energy.md]

The block of unittest/python/test_integrator.py: Armco iron without yield, 10 x 10 x 10
particles, dx = 1 mm, initial velocity (2000 x, -1000 y, 0) 1/s about its centre. Three
tables:

1. the issue's runs (adaptive step, 20 000 steps): change of the total energy and the
   integration error f_ID[7], relative to the initial energy;
2. both integrators and three viscosities at cfl 0.3, 5000 steps;
3. accuracy: kinetic and internal energy at t = 5000 x 6.95e-8 s with fixed steps
   (Courant number about 0.3 and 0.1) against a reference with the staggered integrator
   at a sixth of the step. With --baseline, the same runs with another build of the
   plugin (the energy update before this change) beside them.

Each run takes 10 s to 2 min on one core; the whole script about 15 minutes.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IRON = os.path.join(REPO, "potentials", "iron.sphexlo")

BLOCK = """units si
dimension 3
boundary s s s
atom_style atomic
atom_modify map array
lattice sc 1.0e-3 origin 0.5 0.5 0.5
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 box
mass 1 7.85e-6
neighbor 3.0e-4 bin
neigh_modify every 1 delay 0 check yes
pair_style sph/exlo 1.2e-3 viscosity {viscosity}
pair_coeff * * {iron} ArmcoIronElastic
fix int all sph/exlo {cfl} integrator {integrator} energy_check off
{timestep}
variable vx atom 2000.0*(x-0.005)
variable vy atom -1000.0*(y-0.005)
velocity all set v_vx v_vy 0.0 units box
thermo_style custom step f_int[1] f_int[2] f_int[3]
thermo_modify format float %.12g
run 0
variable E0 equal f_int[3]
variable e0 equal ${{E0}}
run {steps}
print "RESULT $(f_int[1]:%.12g) $(f_int[2]:%.12g) $((f_int[3]-v_e0)/v_e0:%.6e) {integration}"
"""

VISCOSITIES = {"none": "monaghan alpha 0 beta 0", "limited": "limited", "Monaghan": "monaghan"}


def lammps_command(plugin):
    """The lmp of this Python, or its binary with another plugin (LAMMPS_PLUGIN_PATH)."""
    if plugin is None:
        return [os.path.join(os.path.dirname(sys.executable), "lmp")], dict(os.environ)
    import lammps
    from importlib import metadata
    env = dict(os.environ)
    env["LAMMPS_PLUGIN_PATH"] = os.path.dirname(os.path.abspath(plugin))
    mpi = [p for p in metadata.files("mpich") if "libmpi.so" in str(p)]
    if mpi:
        env["LD_LIBRARY_PATH"] = str(mpi[0].locate().parent)
    return [os.path.join(os.path.dirname(lammps.__file__), "lmp")], env


def run(integrator, viscosity, steps, cfl=0.0, dt=None, plugin=None):
    """Kinetic and internal energy at the end, relative change of the total, and the
    integration error relative to the initial energy (None for a build without it);
    an adaptive step at cfl, or the fixed step dt."""
    integration = "$(f_int[7]/v_e0:%.6e)" if plugin is None else "none"
    text = BLOCK.format(viscosity=VISCOSITIES[viscosity], iron=IRON,
                        cfl=f"cfl {cfl}" if not dt else "",
                        timestep=f"timestep {dt}" if dt else "", integrator=integrator,
                        steps=steps, integration=integration)
    cmd, env = lammps_command(plugin)
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "in.block")
        with open(script, "w") as f:
            f.write(text)
        proc = subprocess.run(cmd + ["-in", script, "-log", "none", "-nocite"],
                              cwd=tmp, capture_output=True, text=True, env=env)
    found = re.findall(r"^RESULT (\S+) (\S+) (\S+) (\S+)", proc.stdout, re.M)
    if proc.returncode != 0 or not found:
        raise RuntimeError(f"{integrator} {viscosity} cfl {cfl} dt {dt}: rc {proc.returncode}\n"
                           + proc.stdout[-2000:] + proc.stderr[-2000:])
    kinetic, internal, change, error = found[-1]
    return float(kinetic), float(internal), float(change), (None if error == "none" else float(error))


def percent(x):
    return "n/a" if x is None else f"{100.0 * x:+.3g} %"


def energy_table(args, emit, title, first_columns, cases):
    """A table of the energy change and the integration error of each case
    (cells of the first columns, integrator, viscosity, steps, cfl), with the baseline's
    energy change beside them if there is one."""
    emit(f"## {title}")
    emit("")
    emit("| " + " | ".join(first_columns) + " | energy change | integration error |"
         + (" baseline: energy change |" if args.baseline else ""))
    emit("|" + "---|" * (len(first_columns) + 2) + ("---|" if args.baseline else ""))
    for cells, integrator, viscosity, steps, cfl in cases:
        _, _, change, error = run(integrator, viscosity, steps, cfl=cfl)
        row = "| " + " | ".join(str(c) for c in cells) + f" | {percent(change)} | {percent(error)} |"
        if args.baseline:
            baseline = run(integrator, viscosity, steps, cfl=cfl, plugin=args.baseline)
            row += f" {percent(baseline[2])} |"
        emit(row)
    emit("")


def issue_runs(args, emit):
    cases = [((viscosity, cfl), "pc", viscosity, 20000, cfl)
             for viscosity, cfl in [("limited", 0.3), ("limited", 0.1), ("Monaghan", 0.3)]]
    energy_table(args, emit, "1. The issue's runs: adaptive step, 20 000 steps, integrator pc",
                 ["viscosity", "cfl"], cases)


def both_integrators(args, emit):
    cases = [((viscosity, integrator), integrator, viscosity, 5000, 0.3)
             for viscosity in VISCOSITIES for integrator in ("pc", "staggered")]
    energy_table(args, emit, "2. Both integrators, cfl 0.3, 5000 steps",
                 ["viscosity", "integrator"], cases)


def accuracy(args, emit):
    emit("## 3. Accuracy at t = 3.475e-4 s, limited viscosity, fixed steps")
    emit("")
    dt = 6.95e-8    # the adaptive step of cfl 0.3 at the start
    reference = run("staggered", "limited", 30000, dt=dt / 6)
    emit(f"Reference: integrator staggered, dt = {dt / 6:.4g} s: kinetic {reference[0]:.6g} J, "
         f"internal {reference[1]:.6g} J.")
    emit("")
    emit("| build | integrator | dt (s) | kinetic error | internal error | energy change |")
    emit("|---|---|---|---|---|---|")
    builds = [("this", None)] + ([("baseline", args.baseline)] if args.baseline else [])
    for name, plugin in builds:
        for integrator in ("pc", "staggered"):
            for divisor in (1, 3):
                kinetic, internal, change, _ = run(integrator, "limited", 5000 * divisor,
                                                   dt=dt / divisor, plugin=plugin)
                emit(f"| {name} | {integrator} | {dt / divisor:.4g} | "
                     f"{kinetic - reference[0]:+.3e} J | {internal - reference[1]:+.3e} J | "
                     f"{percent(change)} |")
    emit("")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", help="another build of the plugin, run beside this one")
    parser.add_argument("--out", help="write the markdown tables to this file")
    parser.add_argument("--tables", default="1,2,3", help="which tables (default 1,2,3)")
    args = parser.parse_args()
    tables = {int(t) for t in args.tables.split(",")}
    lines = []

    def emit(line):
        lines.append(line)
        print(line, flush=True)

    if 1 in tables:
        issue_runs(args, emit)
    if 2 in tables:
        both_integrators(args, emit)
    if 3 in tables:
        accuracy(args, emit)
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
