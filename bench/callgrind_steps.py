"""Instructions per particle-step of plugin builds, counted by callgrind: the noise-free
figure beside the wall-time benchmarks, and the functions where a change added work;
with --cache-sim, the simulated cache misses too.

    python bench/callgrind_steps.py PLUGIN.so [PLUGIN2.so ...] [--labels a b ...]
        [--input FILE] [--refine 1] [--steps 10 30] [--vars NAME=VALUE ...] [--threads 1]
        [--variant LABEL=COMMANDS ...] [--scrambled LABEL ...] [--seed 1]
        [--cache-sim] [--D1 SIZE,ASSOC,LINE] [--LL SIZE,ASSOC,LINE]
        [--top 25] [--raw DIR] [--out bench/results] [--name callgrind_steps]

Runs the 3-D Taylor impact (examples/taylor-3d/in.taylor3d, unchanged but for the
commands below, its dump into a temporary directory), or the LAMMPS input of --input
(a copy, run from the input's own folder so that its relative paths hold), with the
LAMMPS executable of the lammps wheel and each plugin under `valgrind --tool=callgrind`,
once for each of the two --steps. The difference of the two
runs' instruction counts (Ir), divided by atoms x extra steps, is the count per
particle-step of the time-step loop alone: set-up, the closing `run 0` and the final dump
are the same in both runs and cancel. The exclusive Ir of every function (read from the
callgrind output file; the `fn=` blocks, without the inclusive costs of the calls) gives
the same difference per function, so two builds can be compared function by function.
A function is named as callgrind names it (demangled) with the basename of its object;
the plugin is `plugin` whatever its file is called. Without debug information, inlined
code counts to the function it was inlined into.

The script passes the variables refine, nsteps and dumpfile (and --vars). An input whose
step count is not `${nsteps}` (e.g. examples/plate-impact/in.plate_impact, `run 100000`)
gets `fix bench_steps all halt 1 ...` before its first `run`, which ends that run after
nsteps steps; its resolution is then set with --vars (e.g. dx=0.25e-3).

Variants of one build instead of several builds: each --variant LABEL=COMMANDS (LAMMPS
commands separated by `;`, inserted before the input's first `run`; empty for the input
as it is) is a column of its own, with the one plugin given. E.g. the spatial sorting of
the atoms (bench/results/sorting.md):

    --variant "no sort=atom_modify sort 0 0.0" "default=" "sort 10=atom_modify sort 10 0.0"

--scrambled LABEL ... gives those variants a random atom order (--seed): the script runs
the input once up to its last `create_atoms` and writes the positions, permutes them
among the atom IDs, and the measured runs read them back there (`read_dump ... x y z
replace yes`, after the last `create_atoms`, before groups and velocities are set).
The particles are the same; only their order in memory is random, as after a long
flow without sorting. LAMMPS sorts the atoms spatially by default, also at the set-up
of every run (Verlet::setup calls Atom::sort when the sort frequency is > 0), so a
scrambled variant shows a bad order only with `atom_modify sort 0 0.0`.

--cache-sim runs callgrind with --cache-sim=yes: the reads and writes that miss the
simulated first-level data cache (D1mr, D1mw) and the last-level cache (DLmr, DLmw) per
particle-step, by the same difference of the two runs, beside Ir, and KCachegrind's
rough cycle estimate Ir + 10 x (I1 + D1 misses) + 100 x (LL misses) (no branch
simulation). Valgrind simulates the caches of the host unless --D1 and --LL set them
(bytes, associativity, line bytes; set them: valgrind 3.19 takes the L3 of an AMD EPYC
VM for a direct-mapped 256 MiB cache); the sizes simulated are in the report. The
simulation is as noise-free as the Ir count: it says whether an atom order costs
misses, not how many seconds (prefetching, the real hierarchy of three levels and
out-of-order execution are not modelled); timings are for an idle machine.

The same build measured twice differs by a few Ir per particle-step of ~25 000 (refine 1),
in the start-up of the MPI library (UCX) and in time calls; a difference of whole
functions of the plugin above that is a change of the work done.

Unlike a wall time, the count does not depend on the load of the machine, the clock or
the cache; it is not the time either: a division costs more than an addition, and cache
misses (unless --cache-sim), branch misses and the alignment of the code are not seen
(two builds of the same instructions can differ in time). --threads N > 1 runs with `-pk omp N`; callgrind
serialises the threads and counts the instructions of all of them. The early steps of
the impact are measured (steps 10 to 30 by default), not a whole run. callgrind runs
about 50 times slower than the plain binary: at refine 1 (2 400 atoms) a run of 30 steps
takes ~12 s, the default comparison of two builds ~45 s. With --cache-sim at refine 2
(18 960 atoms) a run of 9 steps took 2 to 5 minutes on a loaded machine.

The report also lists the ten largest functions of the first build, with their counts in
the others. Writes NAME.md and NAME.json (--name, default callgrind_steps) into --out;
--raw DIR keeps the callgrind output files (callgrind_annotate can read them).
"""

import argparse
import datetime
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

from sphexlo.launch import binary, environment, loop_time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "taylor-3d", "in.taylor3d")
VALGRIND = "/usr/bin/valgrind"
PLUGIN_OBJECT = "plugin"


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("plugins", nargs="+", metavar="PLUGIN.so")
    parser.add_argument("--labels", nargs="+", default=None, help="one per plugin (default: file names)")
    parser.add_argument("--input", default=EXAMPLE, metavar="FILE", help="LAMMPS input (default: in.taylor3d)")
    parser.add_argument("--refine", default="1")
    parser.add_argument("--steps", nargs=2, type=int, default=[10, 30], metavar=("SHORT", "LONG"))
    parser.add_argument("--vars", nargs="*", default=[], metavar="NAME=VALUE",
                        help="further variables of in.taylor3d, e.g. viscosity=monaghan")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--variant", nargs="+", default=[], metavar="LABEL=COMMANDS",
                        help="variants of one plugin: LAMMPS commands (`;` between) before the first run")
    parser.add_argument("--scrambled", nargs="+", default=[], metavar="LABEL",
                        help="variants whose atoms are in a random order")
    parser.add_argument("--seed", type=int, default=1, help="of the random order of --scrambled")
    parser.add_argument("--cache-sim", action="store_true", help="simulate the caches: misses per particle-step")
    parser.add_argument("--D1", default=None, metavar="SIZE,ASSOC,LINE", help="simulated D1 (default: the host's)")
    parser.add_argument("--LL", default=None, metavar="SIZE,ASSOC,LINE", help="simulated LL (default: the host's)")
    parser.add_argument("--top", type=int, default=25, help="functions in the table of differences")
    parser.add_argument("--raw", default=None, metavar="DIR", help="keep the callgrind output files here")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--name", default="callgrind_steps", help="of the report files NAME.md and NAME.json")
    args = parser.parse_args(argv)
    try:
        args.variants = [parse_variant(v) for v in args.variant]
    except ValueError as err:
        parser.error(str(err))
    if args.variants:
        if len(args.plugins) != 1:
            parser.error(f"--variant compares variants of one plugin, got {len(args.plugins)} plugins")
        if args.labels is not None:
            parser.error("--labels names plugins; the variants are named by their LABEL=")
        args.labels = [label for label, _ in args.variants]
    elif args.labels is None:
        args.labels = default_labels(args.plugins)
    unknown = sorted(set(args.scrambled) - ({label for label, _ in args.variants} if args.variants else set()))
    if unknown:
        parser.error(f"--scrambled names no --variant: {unknown}")
    if not args.variants and len(args.labels) != len(args.plugins):
        parser.error(f"{len(args.plugins)} plugins but {len(args.labels)} labels")
    if (args.D1 or args.LL) and not args.cache_sim:
        parser.error("--D1 and --LL need --cache-sim")
    if len(set(args.labels)) != len(args.labels):
        parser.error(f"labels must differ: {args.labels}")
    if not 0 < args.steps[0] < args.steps[1]:
        parser.error(f"--steps needs 0 < SHORT < LONG, got {args.steps}")
    if any("=" not in v for v in args.vars):
        parser.error(f"--vars takes NAME=VALUE, got {args.vars}")
    reserved = {"refine", "nsteps", "dumpfile"} & {v.split("=", 1)[0] for v in args.vars}
    if reserved:
        parser.error(f"--vars cannot set {sorted(reserved)}: the script sets them")
    return args


def parse_variant(text):
    """(label, [LAMMPS command, ...]) of a --variant LABEL=COMMANDS, the commands split at `;`."""
    label, sep, commands = text.partition("=")
    label = label.strip()
    if not sep or not label:
        raise ValueError(f"--variant takes LABEL=COMMANDS, got {text!r}")
    return label, [c.strip() for c in commands.split(";") if c.strip()]


def builds(args):
    """(label, plugin, commands, scrambled) of every column of the report."""
    if args.variants:
        return [(label, args.plugins[0], commands, label in args.scrambled) for label, commands in args.variants]
    return [(label, plugin, [], False) for label, plugin in zip(args.labels, args.plugins)]


def _command(line):
    """The command word of an input line (empty for blank and comment lines)."""
    words = line.split("#", 1)[0].split()
    return words[0] if words else ""


def edit_input(text, before_run=(), after_create=(), steps=None):
    """The input `text` with `before_run` commands inserted before its first `run`, and
    `after_create` ones after its last `create_atoms`; with `steps` and an input whose
    step count is not ${nsteps}, a halt that ends its first run after that many steps.
    Continued lines (`&`) are not split."""
    lines = text.splitlines()
    commands = [_command(line) for line in lines]
    ends = [i for i, line in enumerate(lines) if not line.split("#", 1)[0].rstrip().endswith("&")]
    if "run" not in commands:
        raise ValueError("the input has no run command")
    first_run = commands.index("run")
    before = list(before_run)
    if steps is not None and "${nsteps}" not in lines[first_run] and "v_nsteps" not in lines[first_run]:
        before += ["variable bench_step equal step",
                   f"fix bench_steps all halt 1 v_bench_step >= {steps} error continue"]
    out = lines[:first_run] + before + lines[first_run:]
    if after_create:
        if "create_atoms" not in commands[:first_run]:
            raise ValueError("the input has no create_atoms before its first run")
        last = max(i for i, c in enumerate(commands[:first_run]) if c == "create_atoms")
        last = min(i for i in ends if i >= last)  # the end of a continued create_atoms
        out = out[:last + 1] + list(after_create) + out[last + 1:]
    return "\n".join(out) + "\n"


def default_labels(plugins):
    """File names without .so, or the last two path components if those are not unique."""
    names = [os.path.basename(p).removesuffix(".so") for p in plugins]
    if len(set(names)) == len(names):
        return names
    return [os.path.join(os.path.basename(os.path.dirname(os.path.abspath(p))), os.path.basename(p))
            for p in plugins]


def object_name(path, plugin=None):
    """Short name of a callgrind object: its basename, or `plugin` for the plugin (the
    file `plugin`, which callgrind names by its real path, or any sphexloplugin.so)."""
    base = os.path.basename(path)
    if base == "sphexloplugin.so" or (plugin is not None and path == os.path.realpath(plugin)):
        return PLUGIN_OBJECT
    return base


def parse_callgrind(lines, plugin=None):
    """(total Ir, {"function [object]": exclusive Ir}) of a callgrind output file (its lines).

    Follows the format of valgrind's callgrind/docs (name compression `(id) name`, any
    position columns, the Ir column of `events:`); the cost line after a `calls=` line is
    the inclusive cost of that call and is not the caller's own. Functions of the same
    name and object (e.g. in several files) are summed.
    """
    names = {"ob": {}, "fl": {}, "fn": {}}
    kind_of = {"ob": "ob", "cob": "ob", "fl": "fl", "fi": "fl", "fe": "fl", "cfi": "fl", "cfl": "fl",
               "fn": "fn", "cfn": "fn"}
    npos, ir_col, total = 1, 0, None
    obj, fn = "???", None
    skip_next = False
    costs = {}
    for raw in lines:
        line = raw.rstrip("\n")
        if not line:
            continue
        head = line[0]
        if head.isdigit() or head in "+-*":
            if skip_next:
                skip_next = False
                continue
            fields = line.split()
            if fn is not None and len(fields) > npos + ir_col:
                key = f"{fn} [{obj}]"
                costs[key] = costs.get(key, 0) + int(fields[npos + ir_col])
            continue
        if line.startswith("calls="):
            skip_next = True
            continue
        tag, sep, value = line.partition("=")
        if sep and tag in kind_of:
            name = _compressed(names[kind_of[tag]], value)
            if tag == "ob":
                obj = object_name(name, plugin)
            elif tag == "fn":
                fn = name
            continue
        if line.startswith("positions:"):
            npos = len(line.split(":", 1)[1].split())
        elif line.startswith("events:"):
            events = line.split(":", 1)[1].split()
            if "Ir" not in events:
                raise ValueError(f"callgrind file without Ir events: {line}")
            ir_col = events.index("Ir")
        elif line.startswith(("summary:", "totals:")) and total is None:
            values = line.split(":", 1)[1].split()
            total = int(values[ir_col]) if len(values) > ir_col else 0
    if total is None:
        total = sum(costs.values())
    return total, costs


def parse_events(lines):
    """({event: total}, {cache: description}) of a callgrind output file (its lines): every
    event of its `events:` line (Ir, and with --cache-sim Dr Dw I1mr D1mr D1mw ILmr DLmr
    DLmw) from the `summary:` (or `totals:`) line, and the `desc: I1/D1/LL cache:` lines."""
    events, totals, caches = None, None, {}
    for raw in lines:
        if raw.startswith("desc:"):
            name, sep, text = raw[5:].partition(":")
            if sep and name.strip().endswith(" cache"):
                caches[name.strip().removesuffix(" cache")] = text.strip()
        elif raw.startswith("events:"):
            events = raw.split(":", 1)[1].split()
        elif raw.startswith(("summary:", "totals:")) and totals is None:
            totals = [int(v) for v in raw.split(":", 1)[1].split()]
    if events is None or totals is None:
        raise ValueError("callgrind file without events: or summary: line")
    return dict(zip(events, totals + [0] * (len(events) - len(totals)))), caches


CACHE_COLUMNS = (("D1 misses", ("D1mr", "D1mw")), ("D1 read", ("D1mr",)), ("D1 write", ("D1mw",)),
                 ("LL misses", ("DLmr", "DLmw")), ("LL read", ("DLmr",)), ("LL write", ("DLmw",)))


def cycle_estimate(events):
    """KCachegrind's rough cycle estimate of callgrind events (per particle-step or totals):
    Ir + 10 x first-level misses + 100 x last-level misses (no branch events)."""
    l1 = sum(events.get(e, 0) for e in ("I1mr", "D1mr", "D1mw"))
    ll = sum(events.get(e, 0) for e in ("ILmr", "DLmr", "DLmw"))
    return events.get("Ir", 0) + 10 * l1 + 100 * ll


_COMPRESSED = re.compile(r"^\((\d+)\)(?: (.*))?$")


def _compressed(table, value):
    """The name of a `(id) name` or `(id)` field, recording new ids; plain names pass."""
    m = _COMPRESSED.match(value)
    if not m:
        return value
    if m.group(2) is not None:
        table[m.group(1)] = m.group(2)
    return table.get(m.group(1), f"({m.group(1)})")


def per_particle_step(short, long):
    """Ir per particle-step of the loop from two runs (dicts with total, functions, atoms,
    steps): total and per function, the difference over atoms x extra steps."""
    if short["atoms"] != long["atoms"]:
        raise ValueError(f"atom counts differ between the runs: {short['atoms']} and {long['atoms']}")
    scale = long["atoms"] * (long["steps"] - short["steps"])
    if scale <= 0:
        raise ValueError(f"the long run has no more steps than the short one: {short['steps']}, {long['steps']}")
    keys = set(short["functions"]) | set(long["functions"])
    functions = {k: (long["functions"].get(k, 0) - short["functions"].get(k, 0)) / scale for k in keys}
    out = {"atoms": long["atoms"], "steps": [short["steps"], long["steps"]],
           "total": (long["total"] - short["total"]) / scale, "functions": functions}
    if "events" in short and "events" in long:
        out["events"] = {e: (long["events"][e] - short["events"].get(e, 0)) / scale for e in long["events"]}
    return out


def top_differences(results, top):
    """The `top` functions with the largest |Ir per particle-step of a build - the first's|
    over the builds, as (function, [value of each build], [difference to the first])."""
    keys = set().union(*(r["functions"] for r in results))
    rows = []
    for k in keys:
        values = [r["functions"].get(k, 0.0) for r in results]
        diffs = [v - values[0] for v in values[1:]]
        rows.append((k, values, diffs))
    rows.sort(key=lambda row: (-max((abs(d) for d in row[2]), default=0.0), row[0]))
    return rows[:top]


def largest(results, count):
    """The `count` functions of the most Ir per particle-step in the first build, as
    (function, [value of each build], [difference to the first]): where the work is."""
    first = results[0]["functions"]
    rows = []
    for k in sorted(first, key=lambda k: (-first[k], k))[:count]:
        values = [r["functions"].get(k, 0.0) for r in results]
        rows.append((k, values, [v - values[0] for v in values[1:]]))
    return rows


def short_name(key, width=140):
    """A `function [object]` key for a table cell: template arguments beyond the first
    level cut to `<...>`, the function at most `width` characters, `|` escaped."""
    name, sep, obj = key.rpartition(" [")
    if not sep:
        name, obj = key, ""
    out, depth = [], 0
    for ch in name:
        if ch == "<":
            depth += 1
            if depth == 2:
                out.append("<...")
            if depth > 1:
                continue
        elif ch == ">":
            depth -= 1
            if depth >= 1:
                if depth == 1:
                    out.append(">")
                continue
        elif depth > 1:
            continue
        out.append(ch)
    text = "".join(out) if depth == 0 else name  # unbalanced: operator<, operator<< ...
    if len(text) > width:
        text = text[:width - 3] + "..."
    return (text + (f" [{obj}" if obj else "")).replace("|", "\\|")


def function_table(labels, rows):
    lines = ["| function | " + " | ".join(labels) + " | "
             + " | ".join(f"{l} - {labels[0]}" for l in labels[1:]) + " |",
             "|---|" + "---|" * (2 * len(labels) - 1)]
    for name, values, diffs in rows:
        lines.append(f"| {short_name(name)} | " + " | ".join(f"{v:.1f}" for v in values) + " | "
                     + " | ".join(f"{d:+.1f}" for d in diffs) + " |")
    return lines


def summary_table(labels, results, info):
    """The table of the builds (or variants): Ir per particle-step and, with the cache
    simulation, the misses per particle-step and the cycle estimate; ratios to the first."""
    commands = info.get("commands") or [[] for _ in labels]
    scrambled = info.get("scrambled") or []
    with_commands = any(commands) or scrambled
    cache = all("events" in r and "D1mr" in r["events"] for r in results)
    head = ["build", "plugin"] + (["commands"] if with_commands else []) + ["Ir / particle-step", "vs " + labels[0]]
    if cache:
        head += [name for name, _ in CACHE_COLUMNS] + ["cycle estimate", "vs " + labels[0]]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    base = results[0]["total"]
    base_cycles = cycle_estimate(results[0]["events"]) if cache else None
    for k, (label, plugin, r) in enumerate(zip(labels, info["plugins"], results)):
        cells = [label, f"`{plugin}`"]
        if with_commands:
            text = "; ".join(commands[k]) or "(none)"
            if label in scrambled:
                text = "atoms scrambled; " + text
            cells.append(text.replace("|", "\\|"))
        cells += [f"{r['total']:.0f}", f"{r['total'] / base:.3f}"]
        if cache:
            cells += [f"{sum(r['events'][e] for e in events):.2f}" for _, events in CACHE_COLUMNS]
            cycles = cycle_estimate(r["events"])
            cells += [f"{cycles:.0f}", f"{cycles / base_cycles:.3f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def markdown(labels, results, rows, info, biggest=()):
    base = results[0]["total"]
    name = info.get("input", "examples/taylor-3d/in.taylor3d")
    case = "Taylor 3-D" if name.endswith("in.taylor3d") else os.path.basename(name)
    refine = f", refine {info['refine']}" if info.get("refine_used", True) else ""
    lines = [f"{case} ({name}){refine}, "
             f"{results[0]['atoms']} atoms, {info['threads']} thread(s), callgrind "
             f"({info['valgrind']}): instructions (Ir) per particle-step of the time-step loop, "
             f"(Ir of {info['steps'][1]} steps - Ir of {info['steps'][0]} steps) / "
             f"(atoms x {info['steps'][1] - info['steps'][0]})."
             + (f" Variables: {' '.join(info['vars'])}." if info["vars"] else ""),
             f"{info['date']}, {info['nproc']} cores, {info['cpu']}"
             + (f", load average {info['load'][0]:.2f} at the start (Ir and misses do not depend on it)."
                if info.get("load") else ".")]
    if info.get("caches"):
        lines += ["", "Simulated caches (--cache-sim; misses per particle-step, the same difference): "
                  + "; ".join(f"{c} {d}" for c, d in info["caches"].items()) + "."]
    lines += [""] + summary_table(labels, results, info)
    lines += ["", f"The {len(rows)} functions of the largest difference to {labels[0]} "
              "(exclusive Ir per particle-step; [plugin] is the plugin, other objects by file name):", ""]
    lines += function_table(labels, rows)
    if biggest:
        lines += ["", f"The {len(biggest)} largest functions of {labels[0]}:", ""]
        lines += function_table(labels, biggest)
    total_diffs = [r["total"] - base for r in results[1:]]
    if total_diffs:
        lines += ["", "Sum over all functions of the differences: "
                  + ", ".join(f"{l} - {labels[0]} {d:+.1f}" for l, d in zip(labels[1:], total_diffs))
                  + " Ir per particle-step. (Two runs of one build differ by a few Ir per "
                  "particle-step, in the MPI library's start-up and time calls.)"]
    return "\n".join(lines) + "\n"


def machine():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    version = subprocess.run([VALGRIND, "--version"], stdout=subprocess.PIPE, text=True).stdout.strip()
    return {"nproc": os.cpu_count(), "cpu": cpu, "valgrind": version}


def uses_refine(input_file):
    """Whether an input reads the variable refine (the plate impact sets dx instead)."""
    with open(input_file) as f:
        return "${refine}" in f.read()


def valgrind_options(args):
    """The callgrind options of the cache simulation (none without --cache-sim)."""
    if not args.cache_sim:
        return []
    return ["--cache-sim=yes"] + [f"--{name}={value}" for name, value in (("D1", args.D1), ("LL", args.LL)) if value]


def lammps_command(input_file, variables, args):
    cmd = [binary(), "-in", os.path.abspath(input_file), "-log", "none", "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    if args.threads > 1:
        cmd += ["-pk", "omp", str(args.threads)]
    return cmd


def run_lammps(cmd, plugin, args, cwd):
    """Run a command line of the LAMMPS executable with `plugin` (None: the installed
    plugins); its screen output."""
    env = environment(plugin=plugin)
    env["OMP_NUM_THREADS"] = str(args.threads)
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=cwd, env=env)
    finally:
        if plugin is not None:  # the directory of its own that environment() made
            directory = env["LAMMPS_PLUGIN_PATH"]
            os.remove(os.path.join(directory, "sphexloplugin.so"))
            os.rmdir(directory)
    if proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-40:])
        raise RuntimeError(f"{' '.join(cmd)} failed (exit status {proc.returncode}):\n{tail}")
    return proc.stdout


def variables_of(args, steps, workdir):
    variables = dict(a.split("=", 1) for a in args.vars)
    variables.update(refine=args.refine, nsteps=steps, dumpfile=os.path.join(workdir, "dump.callgrind"))
    return variables


def permuted_dump(text, seed):
    """A LAMMPS dump (`id x y z`, one snapshot) with the positions permuted among the IDs."""
    lines = text.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    if lines[head - 1].split()[2:] != ["id", "x", "y", "z"]:
        raise ValueError(f"expected a dump of id x y z, got {lines[head - 1]}")
    rows = [line.split() for line in lines[head:] if line.strip()]
    positions = [row[1:] for row in rows]
    random.Random(seed).shuffle(positions)
    return "\n".join(lines[:head] + [" ".join([row[0]] + xyz) for row, xyz in zip(rows, positions)]) + "\n"


def scrambled_positions(plugin, args, workdir):
    """Write the input's atoms, as created, with their positions permuted among the IDs
    (--seed): the input up to its last create_atoms, a dump, `quit`. Returns the file."""
    created = os.path.join(workdir, "created.dump")
    with open(args.input) as f:
        text = edit_input(f.read(), after_create=[
            f"write_dump all custom {created} id x y z modify format float %.17g", "quit 0"])
    edited = os.path.join(workdir, "in.created")
    with open(edited, "w") as f:
        f.write(text)
    run_lammps(lammps_command(edited, variables_of(args, 0, workdir), args), plugin, args,
               os.path.dirname(os.path.abspath(args.input)))
    scrambled = os.path.join(workdir, "scrambled.dump")
    with open(created) as f, open(scrambled, "w") as g:
        g.write(permuted_dump(f.read(), args.seed))
    return scrambled


def run_callgrind(build, steps, args, workdir, tag, scrambled=None):
    """One run under callgrind: its total and per-function Ir, all events, the simulated
    caches, atoms, steps, wall time. `build` is (label, plugin, commands, scrambled)."""
    _, plugin, commands, is_scrambled = build
    out_file = os.path.join(workdir, f"callgrind.{tag}.{steps}")
    after_create = [f"read_dump {scrambled} 0 x y z replace yes box no"] if is_scrambled else []
    with open(args.input) as f:
        text = edit_input(f.read(), before_run=commands, after_create=after_create, steps=steps)
    edited = os.path.join(workdir, f"in.{tag}")
    with open(edited, "w") as f:
        f.write(text)
    cmd = ([VALGRIND, "--tool=callgrind", f"--callgrind-out-file={out_file}"] + valgrind_options(args)
           + lammps_command(edited, variables_of(args, steps, workdir), args))
    start = time.perf_counter()
    output = run_lammps(cmd, plugin, args, os.path.dirname(os.path.abspath(args.input)))
    wall = time.perf_counter() - start
    _, nsteps, natoms = loop_time(output)
    if nsteps != steps:
        raise RuntimeError(f"{' '.join(cmd)}: its first run has {nsteps} steps, not {steps}")
    with open(out_file) as f:
        total, functions = parse_callgrind(f, plugin)
    with open(out_file) as f:
        events, caches = parse_events(f)
    if args.raw:
        os.makedirs(args.raw, exist_ok=True)
        shutil.copy(out_file, args.raw)
    os.remove(out_file)
    return {"total": total, "functions": functions, "events": events, "caches": caches,
            "atoms": natoms, "steps": nsteps, "wall_s": wall}


def main(argv=None):
    args = parse_args(argv)
    start = time.perf_counter()
    columns = builds(args)
    info = dict(machine(), date=datetime.datetime.now().isoformat(timespec="seconds"),
                load=os.getloadavg(), input=os.path.relpath(os.path.abspath(args.input), os.path.join(HERE, "..")),
                refine=args.refine, steps=args.steps, threads=args.threads, vars=args.vars,
                plugins=[os.path.abspath(b[1]) for b in columns], labels=args.labels,
                commands=[b[2] for b in columns], scrambled=args.scrambled, seed=args.seed,
                valgrind_options=valgrind_options(args), refine_used=uses_refine(args.input),
                command=" ".join([os.path.basename(sys.argv[0])] + (sys.argv[1:] if argv is None else argv)))
    results, runs = [], []
    with tempfile.TemporaryDirectory(prefix="callgrind-steps-") as workdir:
        scrambled = scrambled_positions(columns[0][1], args, workdir) if args.scrambled else None
        for k, build in enumerate(columns):
            pair = []
            for steps in args.steps:
                r = run_callgrind(build, steps, args, workdir, f"{k}", scrambled)
                print(f"{build[0]:12s} {steps:5d} steps {r['atoms']} atoms {r['total']:,d} Ir "
                      f"({r['wall_s']:.0f} s)", flush=True)
                pair.append(r)
                runs.append({"label": build[0], "steps": r["steps"], "atoms": r["atoms"], "total_ir": r["total"],
                             "events": r["events"], "wall_s": r["wall_s"]})
                info["caches"] = r["caches"] if args.cache_sim else {}
            results.append(per_particle_step(*pair))
    rows = top_differences(results, args.top)
    text = markdown(args.labels, results, rows, info, largest(results, 10))
    print(text)
    info["wall_s"] = time.perf_counter() - start
    kept = {k for k, values, _ in top_differences(results, 10 ** 9)
            if max(abs(v) for v in values) >= 0.01}
    data = {"info": info, "runs": runs,
            "builds": [{"label": l, "atoms": r["atoms"], "steps": r["steps"], "ir_per_particle_step": r["total"],
                        "events_per_particle_step": r.get("events", {}),
                        "functions": {k: v for k, v in sorted(r["functions"].items()) if k in kept}}
                       for l, r in zip(args.labels, results)],
            "top": [{"function": n, "ir_per_particle_step": v, "difference": d} for n, v, d in rows],
            "largest": [{"function": n, "ir_per_particle_step": v, "difference": d}
                        for n, v, d in largest(results, 10)]}
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, f"{args.name}.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.out, f"{args.name}.json"), "w") as f:
        json.dump(data, f, indent=1)
    print(f"wall time {info['wall_s']:.0f} s; wrote {os.path.join(args.out, args.name + '.md')} and .json")


if __name__ == "__main__":
    main()
