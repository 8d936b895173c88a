"""Instructions per particle-step of plugin builds, counted by callgrind: the noise-free
figure beside the wall-time benchmarks, and the functions where a change added work.

    python bench/callgrind_steps.py PLUGIN.so [PLUGIN2.so ...] [--labels a b ...]
        [--refine 1] [--steps 10 30] [--vars NAME=VALUE ...] [--threads 1] [--top 25]
        [--raw DIR] [--out bench/results]

Runs the 3-D Taylor impact (examples/taylor-3d/in.taylor3d, unchanged, its dump into a
temporary directory) with the LAMMPS executable of the lammps wheel and each plugin under
`valgrind --tool=callgrind`, once for each of the two --steps. The difference of the two
runs' instruction counts (Ir), divided by atoms x extra steps, is the count per
particle-step of the time-step loop alone: set-up, the closing `run 0` and the final dump
are the same in both runs and cancel. The exclusive Ir of every function (read from the
callgrind output file; the `fn=` blocks, without the inclusive costs of the calls) gives
the same difference per function, so two builds can be compared function by function.
A function is named as callgrind names it (demangled) with the basename of its object;
the plugin is `plugin` whatever its file is called. Without debug information, inlined
code counts to the function it was inlined into.

The same build measured twice differs by a few Ir per particle-step of ~25 000 (refine 1),
in the start-up of the MPI library (UCX) and in time calls; a difference of whole
functions of the plugin above that is a change of the work done.

Unlike a wall time, the count does not depend on the load of the machine, the clock or
the cache; it is not the time either: a division costs more than an addition, and cache
misses, branch misses and the alignment of the code are not seen (two builds of the same
instructions can differ in time). --threads N > 1 runs with `-pk omp N`; callgrind
serialises the threads and counts the instructions of all of them. The early steps of
the impact are measured (steps 10 to 30 by default), not a whole run. callgrind runs
about 50 times slower than the plain binary: at refine 1 (2 400 atoms) a run of 30 steps
takes ~12 s, the default comparison of two builds ~45 s.

The report also lists the ten largest functions of the first build, with their counts in
the others. Writes callgrind_steps.md and callgrind_steps.json into --out; --raw DIR
keeps the callgrind output files (callgrind_annotate can read them).
"""

import argparse
import datetime
import json
import os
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
    parser.add_argument("--refine", default="1")
    parser.add_argument("--steps", nargs=2, type=int, default=[10, 30], metavar=("SHORT", "LONG"))
    parser.add_argument("--vars", nargs="*", default=[], metavar="NAME=VALUE",
                        help="further variables of in.taylor3d, e.g. viscosity=monaghan")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--top", type=int, default=25, help="functions in the table of differences")
    parser.add_argument("--raw", default=None, metavar="DIR", help="keep the callgrind output files here")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args(argv)
    if args.labels is None:
        args.labels = default_labels(args.plugins)
    if len(args.labels) != len(args.plugins):
        parser.error(f"{len(args.plugins)} plugins but {len(args.labels)} labels")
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
    return {"atoms": long["atoms"], "steps": [short["steps"], long["steps"]],
            "total": (long["total"] - short["total"]) / scale, "functions": functions}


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


def markdown(labels, results, rows, info, biggest=()):
    base = results[0]["total"]
    lines = [f"Taylor 3-D (examples/taylor-3d/in.taylor3d), refine {info['refine']}, "
             f"{results[0]['atoms']} atoms, {info['threads']} thread(s), callgrind "
             f"({info['valgrind']}): instructions (Ir) per particle-step of the time-step loop, "
             f"(Ir of {info['steps'][1]} steps - Ir of {info['steps'][0]} steps) / "
             f"(atoms x {info['steps'][1] - info['steps'][0]})."
             + (f" Variables: {' '.join(info['vars'])}." if info["vars"] else ""),
             f"{info['date']}, {info['nproc']} cores, {info['cpu']}.", "",
             "| build | plugin | Ir / particle-step | vs " + labels[0] + " |", "|---|---|---|---|"]
    for label, plugin, r in zip(labels, info["plugins"], results):
        lines.append(f"| {label} | `{plugin}` | {r['total']:.0f} | {r['total'] / base:.3f} |")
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


def run_callgrind(plugin, steps, args, workdir, tag):
    """One run under callgrind: its total and per-function Ir, atoms, steps, wall time."""
    out_file = os.path.join(workdir, f"callgrind.{tag}.{steps}")
    variables = dict(a.split("=", 1) for a in args.vars)
    variables.update(refine=args.refine, nsteps=steps, dumpfile=os.path.join(workdir, "dump.callgrind"))
    cmd = [VALGRIND, "--tool=callgrind", f"--callgrind-out-file={out_file}", binary(),
           "-in", os.path.abspath(EXAMPLE), "-log", "none", "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    if args.threads > 1:
        cmd += ["-pk", "omp", str(args.threads)]
    env = environment(plugin=plugin)
    env["OMP_NUM_THREADS"] = str(args.threads)
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              cwd=os.path.dirname(os.path.abspath(EXAMPLE)), env=env)
    finally:
        directory = env["LAMMPS_PLUGIN_PATH"]
        os.remove(os.path.join(directory, "sphexloplugin.so"))
        os.rmdir(directory)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-40:])
        raise RuntimeError(f"{' '.join(cmd)} failed (exit status {proc.returncode}):\n{tail}")
    _, nsteps, natoms = loop_time(proc.stdout)
    with open(out_file) as f:
        total, functions = parse_callgrind(f, plugin)
    if args.raw:
        os.makedirs(args.raw, exist_ok=True)
        shutil.copy(out_file, args.raw)
    os.remove(out_file)
    return {"total": total, "functions": functions, "atoms": natoms, "steps": nsteps, "wall_s": wall}


def main(argv=None):
    args = parse_args(argv)
    start = time.perf_counter()
    info = dict(machine(), date=datetime.datetime.now().isoformat(timespec="seconds"),
                refine=args.refine, steps=args.steps, threads=args.threads, vars=args.vars,
                plugins=[os.path.abspath(p) for p in args.plugins], labels=args.labels,
                command=" ".join([os.path.basename(sys.argv[0])] + (sys.argv[1:] if argv is None else argv)))
    results, runs = [], []
    with tempfile.TemporaryDirectory(prefix="callgrind-steps-") as workdir:
        for k, (label, plugin) in enumerate(zip(args.labels, args.plugins)):
            pair = []
            for steps in args.steps:
                r = run_callgrind(plugin, steps, args, workdir, f"{k}")
                print(f"{label:12s} {steps:5d} steps {r['atoms']} atoms {r['total']:,d} Ir "
                      f"({r['wall_s']:.0f} s)", flush=True)
                pair.append(r)
                runs.append({"label": label, "steps": r["steps"], "atoms": r["atoms"], "total_ir": r["total"],
                             "wall_s": r["wall_s"]})
            results.append(per_particle_step(*pair))
    rows = top_differences(results, args.top)
    text = markdown(args.labels, results, rows, info, largest(results, 10))
    print(text)
    info["wall_s"] = time.perf_counter() - start
    kept = {k for k, values, _ in top_differences(results, 10 ** 9)
            if max(abs(v) for v in values) >= 0.01}
    data = {"info": info, "runs": runs,
            "builds": [{"label": l, "atoms": r["atoms"], "steps": r["steps"], "ir_per_particle_step": r["total"],
                        "functions": {k: v for k, v in sorted(r["functions"].items()) if k in kept}}
                       for l, r in zip(args.labels, results)],
            "top": [{"function": n, "ir_per_particle_step": v, "difference": d} for n, v, d in rows],
            "largest": [{"function": n, "ir_per_particle_step": v, "difference": d}
                        for n, v, d in largest(results, 10)]}
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "callgrind_steps.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.out, "callgrind_steps.json"), "w") as f:
        json.dump(data, f, indent=1)
    print(f"wall time {info['wall_s']:.0f} s; wrote {os.path.join(args.out, 'callgrind_steps.md')} and .json")


if __name__ == "__main__":
    main()
