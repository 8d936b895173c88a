"""Throughput of the pair loop variants beside MACHDYN's smd/ulsph, side by side in one run.

    python bench/throughput.py [--refine 2 4] [--steps 200] [--repeat 3]
        [--portable PLUGIN.so] [--host PLUGIN.so] [--baseline PLUGIN.so] [--threads 2]
        [--vars NAME=VALUE ...] [--variant LABEL=COMMANDS ...] [--scrambled LABEL ...]
        [--seed 1] [--input FILE]
        [--only LABEL ...] [--out bench/results] [--name throughput]

Runs the first --steps steps of the 3-D Taylor impact (examples/taylor-3d) at each
--refine, one rank, with

* smd/ulsph: MACHDYN (in.taylor3d.machdyn, method ulsph), its wall the mirror bar;
* sph/exlo scalar: the portable build with `pair_style ... loop scalar` (the reference);
* sph/exlo vector: the portable build, default vector loop;
* sph/exlo vector (host): the build of --host (cmake -D SPHEXLO_HOST_ARCH=ON);
* sph/exlo vector, N threads: the portable build with `-pk omp N` (--threads N);
* with --baseline, the vector loop on 1 and N threads of another build (for example the
  plugin of the last commit before a change), so that a change is measured side by side.

* with --variant LABEL=COMMANDS, "sph/exlo vector, LABEL": the portable build, vector
  loop, with those LAMMPS commands (`;` between) before the input's first `run`, e.g.
  --variant "no sort=atom_modify sort 0 0.0" "sort 1=atom_modify sort 1 0.0" to time
  the spatial sorting of the atoms (bench/results/sorting.md); --scrambled LABEL ...
  gives those variants a random atom order (--seed), as bench/callgrind_steps.py does.

--only keeps the variants whose label starts with one of the given words (e.g. --only
"sph/exlo vector" baseline, to time threads without the long MACHDYN runs).

--input replaces in.taylor3d for the sph/exlo variants (use it with --only "sph/exlo":
the MACHDYN input is the Taylor bar). An input whose step count is not `${nsteps}`
(examples/plate-impact/in.plate_impact) gets a halt after --steps steps, as in
bench/callgrind_steps.py, and its resolution from --vars (dx=0.25e-3); --refine is
then only the label of its rows.

The variants run in turn, A B C ... A B C ..., --repeat times, so that a change of the
load affects all alike; the medians are reported. The rate is particle-steps per second
of the time-step loop (wall time), with each code's own simulated particles (smd/ulsph
simulates the mirror bar too), as in speed_accuracy.py. The machine load before each run
is recorded: a timing benchmark is meaningful only on an otherwise idle machine.

Writes NAME.md and NAME.json (--name, default throughput) into --out.
"""

import argparse
import json
import os
import statistics
import tempfile
import types

from callgrind_steps import edit_input, parse_variant, scrambled_positions
from sphexlo.launch import loop_time, run_lmp, section_time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-3d")


def variants(args):
    """(label, input, variables, plugin, extra LAMMPS arguments, commands before the
    first run, scrambled) of every variant."""
    own = dict(a.split("=", 1) for a in args.vars)
    exlo = os.path.abspath(getattr(args, "input", None) or os.path.join(EXAMPLE, "in.taylor3d"))
    out = [("smd/ulsph", os.path.join(EXAMPLE, "in.taylor3d.machdyn"), {"method": "ulsph"}, None, (), ()),
           ("sph/exlo scalar", exlo, dict(own, pair_options="loop scalar"), args.portable, (), ()),
           ("sph/exlo vector", exlo, dict(own), args.portable, (), ())]
    if args.host:
        out.append(("sph/exlo vector (host)", exlo, dict(own), args.host, (), ()))
    if args.threads > 1:
        out.append((f"sph/exlo vector, {args.threads} threads", exlo, dict(own), args.portable,
                    ("-pk", "omp", str(args.threads)), ()))
    if args.baseline:
        out.append(("baseline vector", exlo, dict(own), args.baseline, (), ()))
        if args.threads > 1:
            out.append((f"baseline vector, {args.threads} threads", exlo, dict(own), args.baseline,
                        ("-pk", "omp", str(args.threads)), ()))
    scrambled = set()
    for label, commands in (parse_variant(v) for v in getattr(args, "variant", [])):
        out.append((f"sph/exlo vector, {label}", exlo, dict(own), args.portable, (), tuple(commands)))
        if label in getattr(args, "scrambled", []):
            scrambled.add(out[-1][0])
    return [v + (v[0] in scrambled,) for v in out]


def scrambled_dump(example, refine, args, workdir):
    """The atoms of `example` at `refine`, their positions permuted among the IDs (once
    per resolution)."""
    directory = os.path.join(workdir, f"scrambled-{refine}")
    name = os.path.join(directory, "scrambled.dump")
    if not os.path.exists(name):
        os.makedirs(directory)
        setting = types.SimpleNamespace(input=example, vars=args.vars, refine=refine, threads=1, seed=args.seed)
        scrambled_positions(args.portable, setting, directory)
    return name


def run_once(variant, refine, steps, workdir, args=None):
    label, example, variables, plugin, extra, commands, scrambled = variant
    v = dict(variables, refine=refine, nsteps=steps)
    if "machdyn" not in example:
        v["dumpfile"] = os.path.join(workdir, "dump.throughput")
    with open(example) as f:
        text = f.read()
    after_create = [f"read_dump {scrambled_dump(example, refine, args, workdir)} 0 x y z replace yes box no"] \
        if scrambled else []
    edited = (edit_input(text, before_run=commands, after_create=after_create, steps=steps)
              if "machdyn" not in example else text)
    if edited != text:  # the edited copy runs from the input's folder, so its relative paths hold
        name = os.path.join(workdir, "in." + "".join(c if c.isalnum() else "_" for c in label))
        with open(name, "w") as f:
            f.write(edited)
        example_dir, example = os.path.dirname(example), name
    else:
        example_dir = None
    load = os.getloadavg()[0]
    result = run_lmp(example, v, plugin=plugin, args=extra, measure=True, workdir=example_dir)
    seconds, nsteps, natoms = loop_time(result.output)
    split = {name: section_time(result.output, name) for name in ("Pair", "Neigh", "Comm", "Modify", "Output")}
    return {"label": label, "refine": refine, "atoms": natoms, "steps": nsteps, "loop_s": seconds,
            "rate": natoms * nsteps / seconds, "pair_s": split["Pair"], "split": split,
            "peak_mb": result.peak_mb, "load": load}


def summary(runs, labels, refine):
    """Medians per variant at one resolution."""
    rows = []
    for label in labels:
        own = [r for r in runs if r["label"] == label and r["refine"] == refine]
        if not own:
            continue
        rows.append({"label": label, "refine": refine, "atoms": own[0]["atoms"],
                     "rate": statistics.median(r["rate"] for r in own),
                     "pair_s": statistics.median(r["pair_s"] for r in own),
                     "peak_mb": max(r["peak_mb"] for r in own),
                     "load": max(r["load"] for r in own), "repeats": len(own)})
    return rows


def markdown(rows, args):
    case = os.path.relpath(args.input, os.path.join(HERE, "..")) if getattr(args, "input", None) else "Taylor 3-D"
    lines = [f"{case}, first {args.steps} steps, 1 rank, medians of {args.repeat} "
             "interleaved repetitions. Rate: particle-steps per second of the time-step loop "
             "(wall), each code with its own simulated particles.", "",
             "| refine | variant | particles | M particle-steps/s | pair (s) | vs smd/ulsph | "
             "vs sph/exlo scalar | peak MB | max load before |",
             "|---|---|---|---|---|---|---|---|---|"]
    for refine in args.refine:
        at = [r for r in rows if r["refine"] == refine]
        base = {r["label"]: r for r in at}
        for r in at:
            vs_ulsph = r["rate"] / base["smd/ulsph"]["rate"] if "smd/ulsph" in base else float("nan")
            vs_scalar = (r["rate"] / base["sph/exlo scalar"]["rate"]
                         if "sph/exlo scalar" in base and r["label"] != "smd/ulsph" else float("nan"))
            lines.append(f"| {refine} | {r['label']} | {r['atoms']} | {r['rate'] / 1e6:.3f} | "
                         f"{r['pair_s']:.2f} | {vs_ulsph:.2f} | "
                         f"{'' if vs_scalar != vs_scalar else f'{vs_scalar:.2f}'} | "
                         f"{r['peak_mb']:.0f} | {r['load']:.2f} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refine", nargs="+", default=["2", "4"])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--portable", default=None, help="plugin of the portable build (default: installed)")
    parser.add_argument("--host", default=None, help="plugin built with -D SPHEXLO_HOST_ARCH=ON")
    parser.add_argument("--baseline", default=None, help="another build, measured beside the portable one")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--vars", nargs="*", default=[], metavar="NAME=VALUE",
                        help="variables of the sph/exlo runs, e.g. viscosity=monaghan")
    parser.add_argument("--variant", nargs="*", default=[], metavar="LABEL=COMMANDS",
                        help="the vector loop with LAMMPS commands (`;` between) before the first run")
    parser.add_argument("--scrambled", nargs="*", default=[], metavar="LABEL",
                        help="variants whose atoms are in a random order")
    parser.add_argument("--seed", type=int, default=1, help="of the random order of --scrambled")
    parser.add_argument("--input", default=None, metavar="FILE", help="sph/exlo input (default: in.taylor3d)")
    parser.add_argument("--only", nargs="*", default=[], metavar="LABEL")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--name", default="throughput", help="of the report files NAME.md and NAME.json")
    args = parser.parse_args()
    try:
        labels = [parse_variant(v)[0] for v in args.variant]
    except ValueError as err:
        parser.error(str(err))
    if set(args.scrambled) - set(labels):
        parser.error(f"--scrambled names no --variant: {sorted(set(args.scrambled) - set(labels))}")
    all_variants = [v for v in variants(args)
                    if not args.only or any(v[0].startswith(word) for word in args.only)]
    labels = [v[0] for v in all_variants]
    runs = []
    with tempfile.TemporaryDirectory() as workdir:
        for refine in args.refine:
            for _ in range(args.repeat):
                for variant in all_variants:
                    r = run_once(variant, refine, args.steps, workdir, args)
                    runs.append(r)
                    print(f"refine {refine} {r['label']:32s} {r['rate'] / 1e6:.3f} M/s pair {r['pair_s']:.2f} s "
                          f"load {r['load']:.2f}", flush=True)
    rows = [row for refine in args.refine for row in summary(runs, labels, refine)]
    text = markdown(rows, args)
    print(text)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, f"{args.name}.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.out, f"{args.name}.json"), "w") as f:
        json.dump({"runs": runs, "medians": rows, "steps": args.steps}, f, indent=1)


if __name__ == "__main__":
    main()
