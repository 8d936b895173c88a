"""The bench scripts without simulations: bench/validation_ladder.py parses its schemes
and arguments, and turns metrics into the comparison table (fake numbers here, so the
whole file runs in well under a second)."""

import json
import os

import pytest

from conftest import REPO, load_bench

ladder = load_bench("validation_ladder")
Scheme = ladder.Scheme


def test_scheme_syntax():
    assert ladder.parse_scheme("limited=viscosity limited|cfl 0.4") == Scheme(
        "limited", "viscosity limited", "cfl 0.4")
    assert ladder.parse_scheme("m=viscosity  monaghan alpha 1 ") == Scheme(
        "m", "viscosity monaghan alpha 1", "")
    assert ladder.parse_scheme("default=") == Scheme("default", "", "")
    assert ladder.parse_scheme("c=|cfl 0.2") == Scheme("c", "", "cfl 0.2")
    for text in ["limited=viscosity limited|cfl 0.4", "default=", "c=|cfl 0.2"]:
        assert ladder.scheme_spec(ladder.parse_scheme(text)) == text
    for bad in ["viscosity limited", "=viscosity limited", "two words=alpha 1", "x=a|b|c"]:
        with pytest.raises(ValueError):
            ladder.parse_scheme(bad)
    assert ladder.fix_cfl(Scheme("s", "", "cfl 0.4 xsph 0.5 cfl 0.25"), 0.3) == 0.25
    assert ladder.fix_cfl(Scheme("s", "", ""), 0.3) == 0.3


def test_arguments():
    args = ladder.parse_args(["--scheme", "monaghan=viscosity monaghan", "--scheme",
                              "limited=viscosity limited|cfl 0.4", "--quick", "--only",
                              "taylor-rz,sod", "--out", "here/ladder"])
    assert [s.name for s in args.schemes] == ["monaghan", "limited"]
    assert args.schemes[1].fix == "cfl 0.4"
    assert args.quick and args.only == ["taylor-rz", "sod"] and args.out == "here/ladder"
    assert ladder.parse_args(["--scheme", "a="]).only is None
    for bad in [[], ["--scheme", "a=x", "--scheme", "a=y"], ["--scheme", "a=x", "--only", "taylor"],
                ["--scheme", "no-equals-sign"]]:
        with pytest.raises(SystemExit):
            ladder.parse_args(bad)


def test_every_input_of_the_ladder_takes_the_scheme_keywords(tmp_path):
    """An input without the variables would run without the scheme: the ladder stops such
    a case with a message, and every example input it runs has both variables."""
    for path in ["taylor-3d/in.taylor3d", "taylor-rz/in.taylor-rz", "plate-impact/in.plate_impact",
                 "hypervelocity/in.hypervelocity"]:
        example = os.path.join(REPO, "examples", path)
        values = ladder.scheme_variables(example, Scheme("s", "viscosity limited", "cfl 0.4"))
        assert values == {"pair_options": "viscosity limited", "fix_options": "cfl 0.4"}
    bare = tmp_path / "in.bare"
    bare.write_text("variable pair_options index \"\"\n")
    values = ladder.scheme_variables(str(bare), Scheme("s", "alpha 1", ""))
    assert values == {"pair_options": "alpha 1"}
    with pytest.raises(ValueError, match="no variable fix_options"):
        ladder.scheme_variables(str(bare), Scheme("s", "alpha 1", "cfl 0.2"))


def entry(metrics, errors=None, skipped=None, wall=1.0):
    return {"metrics": metrics, "errors": errors or {}, "skipped": skipped, "wall_s": wall}


FAKE = {
    "taylor-3d": {
        "a": entry({"r2.length_mm": 23.58, "r2.footprint_mm": 19.29, "r2.balance_pct": -0.31,
                    "r4.length_mm": 23.19, "r4.balance_pct": -0.34,
                    "r2_vs_r4.length_pct": 1.68}, wall=1500.0),
        "b": entry({"r2.length_mm": 23.30, "r2.footprint_mm": 18.90, "r2.balance_pct": -0.62,
                    "r4.length_mm": 23.25, "r4.balance_pct": -0.10,
                    "r2_vs_r4.length_pct": 0.22}, wall=1600.0),
    },
    "taylor-steel": {"a": entry({}, skipped="examples/taylor-steel does not exist"),
                     "b": entry({}, skipped="examples/taylor-steel does not exist")},
    "sod": {"a": entry({"dx400.l1_rho": 0.00435, "dx400.l1_u": 0.00736, "dx400.l1_p": 0.00454}),
            "b": entry({"dx400.l1_rho": 0.00470, "dx400.l1_u": 0.00900})},
    "rebound": {"a": entry({"rebound_pct": 84.56}), "b": entry({"rebound_pct": 98.5})},
    "hypervelocity": {
        "a": entry({"v6.18.ok": True, "v6.18.steps": 300, "v20.ok": True}),
        "b": entry({"v6.18.ok": True, "v6.18.steps": 310, "v20.ok": False},
                   errors={"20 km/s": "ERROR on proc 0: fix sph/exlo: atom 7 density | NaN"}),
    },
}
SCHEMES = [Scheme("a", "viscosity monaghan", ""), Scheme("b", "viscosity limited", "cfl 0.4")]


def table_rows(text):
    return [[c.strip() for c in line.strip("|").split(" | ")] for line in text.splitlines()[2:]]


def test_table_of_fake_metrics():
    text = ladder.format_table(SCHEMES, FAKE)
    lines = text.splitlines()
    assert lines[0] == "| case | metric | a | b | reference | target | pass/fail (a / b) |"
    # the case name only on its first row
    cases = [r[0] for r in table_rows(text) if r[0]]
    assert cases == ["taylor-3d", "taylor-steel", "sod", "rebound", "hypervelocity"]
    by_metric = {r[1]: r for r in table_rows(text)}
    assert by_metric["refine 2: final length (mm)"] == [
        "taylor-3d", "refine 2: final length (mm)", "23.58", "23.30", "23.13-23.59 (experiment)",
        "", ""]
    assert by_metric["refine 2: energy balance (%)"][2:] == ["-0.31", "-0.62", "0", "within 0.5 %",
                                                            "pass / FAIL"]
    assert by_metric["refine 2 against refine 4: length (%)"][2:4] == ["+1.68", "+0.22"]
    assert by_metric["refine 2 against refine 4: length (%)"][-1] == "FAIL / pass"
    # rows of metrics that no scheme has (a quick ladder, a run that failed) are left out
    assert "refine 1: final length (mm)" not in by_metric
    assert "refine 4: footprint diameter (mm)" not in by_metric
    # a metric that one scheme lacks: an empty cell, not evaluated
    assert by_metric["dx = 1/400: L1 error of pressure"][2:] == [
        "0.00454", "", "", "<= 1.10 x first scheme", "pass / n/a"]
    assert by_metric["6.18 km/s: steps"][2:] == ["300", "310", "", "", ""]
    # relative to the first scheme: 0.00900 > 1.1 x 0.00736
    assert by_metric["dx = 1/400: L1 error of velocity"][-1] == "pass / FAIL"
    assert by_metric["dx = 1/400: L1 error of density"][-1] == "pass / pass"
    assert by_metric["normal momentum back (%)"][2:] == [
        "84.56", "98.50", "100 (elastic)", ">= 98 %", "FAIL / pass"]
    assert by_metric["6.18 km/s: finished, no NaN"][2:4] == ["yes", "yes"]
    assert by_metric["20 km/s: finished, no NaN"][-1] == "pass / FAIL"
    assert by_metric["skipped"][2] == "examples/taylor-steel does not exist"
    error = [line for line in lines if "error (20 km/s)" in line][0]
    assert "density \\| NaN" in error  # the pipe of the message stays inside its cell
    assert by_metric["error (20 km/s)"][2] == ""
    assert ladder.summary(SCHEMES, FAKE) == [
        "a: 7 targets passed, 2 failed, 0 not evaluated, 0 errors",
        "b: 5 targets passed, 3 failed, 1 not evaluated, 1 errors"]


def test_report_files(tmp_path):
    report = {"schemes": [s._asdict() for s in SCHEMES], "quick": True, "cases": list(FAKE),
              "started": "2026-01-01T00:00:00", "host": "test", "command": "validation_ladder.py",
              "results": dict(FAKE, plate={"a": entry({"hel_gpa": float("nan")}),
                                           "b": entry({"hel_gpa": 0.80})})}
    report["results"]["plate-impact"] = report["results"].pop("plate")
    out = tmp_path / "sub" / "ladder"
    ladder.write_report(report, str(out))
    md = (tmp_path / "sub" / "ladder.md").read_text()
    assert md.startswith("# Validation ladder (quick)")
    assert "| b | viscosity limited | cfl 0.4 |" in md
    assert ladder.format_table(SCHEMES, report["results"]) in md
    def refuse(name):
        raise ValueError(f"{name} in the JSON")

    data = json.loads((tmp_path / "sub" / "ladder.json").read_text(), parse_constant=refuse)
    assert data["results"]["plate-impact"]["a"]["metrics"]["hel_gpa"] == "nan"
    assert data["rows"][0]["case"] == "taylor-3d" and data["rows"][0]["values"]["b"] == "23.30"


def test_time_to_accuracy():
    """The cheapest run with the length in the band and the footprint within 2 % of the
    finest run of its own code; the finest run itself does not count."""
    from fractions import Fraction
    sa = load_bench("speed_accuracy")
    rows = [
        {"code": "sphexlo", "refine": Fraction(1), "length_mm": 23.90, "footprint_mm": 18.0, "cpu_s": 3.0},
        {"code": "sphexlo", "refine": Fraction(2), "length_mm": 23.58, "footprint_mm": 19.29, "cpu_s": 52.0},
        {"code": "sphexlo", "refine": Fraction(3), "length_mm": 23.41, "footprint_mm": 19.44, "cpu_s": 313.0},
        {"code": "sphexlo", "refine": Fraction(4), "length_mm": 23.19, "footprint_mm": 19.52, "cpu_s": 1083.0},
        {"code": "ulsph", "refine": Fraction(2), "length_mm": 23.24, "footprint_mm": 15.88, "cpu_s": 97.0},
        {"code": "ulsph", "refine": Fraction(3), "length_mm": 22.68, "footprint_mm": 17.15, "cpu_s": 570.0},
    ]
    result = sa.time_to_accuracy(rows)
    best, finest = result["sphexlo"]
    assert best["refine"] == 2 and finest["refine"] == 4
    assert result["ulsph"][0] is None
    # 2 % exactly at the bound is accepted, just above it is not
    assert sa.reaches_accuracy({"refine": 1, "length_mm": 23.2, "footprint_mm": 19.52 * 0.98},
                               {"refine": 2, "footprint_mm": 19.52})
    assert not sa.reaches_accuracy({"refine": 1, "length_mm": 23.2, "footprint_mm": 19.52 * 0.979},
                                   {"refine": 2, "footprint_mm": 19.52})
    text = sa.markdown_time_to_accuracy(rows)
    assert "| sph/exlo | 4, 19.52 | 2 | 23.58 | 19.29 | 52.0 | 1.00 |" in text
    assert "| smd/ulsph | 3, 17.15 | not reached" in text


def test_throughput_table():
    tp = load_bench("throughput")
    runs = [{"label": "smd/ulsph", "refine": "2", "atoms": 200, "rate": 1.0e5, "pair_s": 2.0, "peak_mb": 10, "load": 0.5},
            {"label": "sph/exlo scalar", "refine": "2", "atoms": 100, "rate": 1.5e5, "pair_s": 1.0, "peak_mb": 9, "load": 0.5},
            {"label": "sph/exlo vector", "refine": "2", "atoms": 100, "rate": 3.0e5, "pair_s": 0.5, "peak_mb": 9, "load": 0.5},
            {"label": "sph/exlo vector", "refine": "2", "atoms": 100, "rate": 2.0e5, "pair_s": 0.7, "peak_mb": 9, "load": 0.7}]
    labels = ["smd/ulsph", "sph/exlo scalar", "sph/exlo vector"]
    rows = tp.summary(runs, labels, "2")
    assert [r["rate"] for r in rows] == [1.0e5, 1.5e5, 2.5e5]

    class Args:
        refine, steps, repeat = ["2"], 10, 2
    text = tp.markdown(rows, Args)
    assert "| 2 | sph/exlo vector | 100 | 0.250 | 0.60 | 2.50 | 1.67 | 9 | 0.70 |" in text


CALLGRIND = """# callgrind format
version: 1
creator: callgrind-3.19.0
positions: line
events: Ir
summary: 1000

ob=(1) /lib/liblammps.so.0
fl=(1) ???
fn=(1) main
0 10
cob=(2) /tmp/build/new.so
cfi=(1)
cfn=(2) LAMMPS_NS::PairSPHExlo::compute(int, int)
calls=1 0
0 900
+2 5
ob=(2)
fl=(1)
fn=(2)
0 800
fi=(2) /src/kernel.h
-3 70
fe=(1)
* 30
fn=(3) std::vector<std::pair<int, int>, std::allocator<std::pair<int, int> > >::size() const
0 1
"""


def test_callgrind_steps_parse():
    cg = load_bench("callgrind_steps")
    total, functions = cg.parse_callgrind(CALLGRIND.splitlines(True), "/tmp/build/new.so")
    pair = "LAMMPS_NS::PairSPHExlo::compute(int, int) [plugin]"
    # the call's inclusive 900 is not main's own; inlined lines count to the function
    assert total == 1000
    assert functions == {"main [liblammps.so.0]": 15, pair: 900,
                         "std::vector<std::pair<int, int>, std::allocator<std::pair<int, int> > >::size() const [plugin]": 1}
    assert cg.object_name("/x/sphexloplugin.so") == "plugin"
    assert cg.short_name("std::vector<std::pair<int, int>, std::allocator<std::pair<int, int> > >::size() const [plugin]") \
        == "std::vector<std::pair<...>, std::allocator<...> >::size() const [plugin]"
    assert cg.short_name("operator<<(A<B<C> >, int) [x.so]") == "operator<<(A<B<C> >, int) [x.so]"
    assert cg.short_name("f(a|b)") == "f(a\\|b)"


def test_callgrind_steps_tables():
    cg = load_bench("callgrind_steps")

    def run(steps, total, pair, fix):
        return {"atoms": 100, "steps": steps, "total": total,
                "functions": {"pair [plugin]": pair, "fix [plugin]": fix}}
    before = cg.per_particle_step(run(10, 1000, 100, 50), run(30, 201000, 150100, 10050))
    after = cg.per_particle_step(run(10, 1000, 100, 50), run(30, 221000, 170100, 8050))
    assert before["total"] == 100.0 and before["functions"] == {"pair [plugin]": 75.0, "fix [plugin]": 5.0}
    assert after["total"] == 110.0
    rows = cg.top_differences([before, after], 5)
    assert rows == [("pair [plugin]", [75.0, 85.0], [10.0]), ("fix [plugin]", [5.0, 4.0], [-1.0])]
    with pytest.raises(ValueError):
        cg.per_particle_step(run(10, 0, 0, 0), dict(run(30, 0, 0, 0), atoms=99))
    info = {"refine": "1", "threads": 1, "valgrind": "valgrind-3.19.0", "steps": [10, 30], "vars": [],
            "date": "2026-12-20", "nproc": 2, "cpu": "AMD EPYC", "plugins": ["/a/old.so", "/a/new.so"]}
    text = cg.markdown(["before", "after"], [before, after], rows, info)
    assert "| after | `/a/new.so` | 110 | 1.100 |" in text
    assert "| pair [plugin] | 75.0 | 85.0 | +10.0 |" in text
    assert "after - before +10.0 Ir per particle-step" in text
    assert cg.largest([before, after], 1) == [("pair [plugin]", [75.0, 85.0], [10.0])]
    assert "The 1 largest functions of before" in cg.markdown(["before", "after"], [before, after], rows, info,
                                                              cg.largest([before, after], 1))
    args = cg.parse_args(["a/x.so", "b/x.so", "--steps", "5", "20"])
    assert args.labels == ["a/x.so", "b/x.so"] and args.steps == [5, 20]
    for bad in [["x.so", "--labels", "a", "b"], ["x.so", "--steps", "30", "10"], ["x.so", "--vars", "nsteps=5"]]:
        with pytest.raises(SystemExit):
            cg.parse_args(bad)


CALLGRIND_CACHE = """# callgrind format
version: 1
creator: callgrind-3.19.0
desc: I1 cache: 32768 B, 64 B, 8-way associative
desc: D1 cache: 32768 B, 64 B, 8-way associative
desc: LL cache: 4194304 B, 64 B, 16-way associative
desc: Timerange: Basic block 0 - 10
positions: line
events: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw
summary: 1000 400 200 3 40 20 1 4 2

ob=(1) /lib/liblammps.so.0
fl=(1) ???
fn=(1) main
0 1000 400 200 3 40 20 1 4 2
"""


def test_callgrind_steps_cache_events():
    cg = load_bench("callgrind_steps")
    events, caches = cg.parse_events(CALLGRIND_CACHE.splitlines(True))
    assert events == {"Ir": 1000, "Dr": 400, "Dw": 200, "I1mr": 3, "D1mr": 40, "D1mw": 20,
                      "ILmr": 1, "DLmr": 4, "DLmw": 2}
    assert caches == {"I1": "32768 B, 64 B, 8-way associative", "D1": "32768 B, 64 B, 8-way associative",
                      "LL": "4194304 B, 64 B, 16-way associative"}
    assert cg.parse_events(CALLGRIND.splitlines(True)) == ({"Ir": 1000}, {})
    assert cg.cycle_estimate(events) == 1000 + 10 * 63 + 100 * 7

    def run(steps, scale):
        return {"atoms": 10, "steps": steps, "total": 100 * scale, "functions": {},
                "events": {e: v * scale for e, v in events.items()}}
    sorted_ = cg.per_particle_step(run(5, 1), run(15, 3))
    scrambled = cg.per_particle_step(run(5, 1), run(15, 5))
    assert sorted_["events"]["D1mr"] == 0.8 and scrambled["events"]["DLmw"] == 0.08
    info = {"refine": "2", "threads": 1, "valgrind": "valgrind-3.19.0", "steps": [5, 15], "vars": ["dx=1"],
            "refine_used": False, "load": (1.5, 1.0, 0.5),
            "date": "2026-12-20", "nproc": 2, "cpu": "AMD EPYC", "plugins": ["/a/x.so", "/a/x.so"],
            "input": "examples/plate-impact/in.plate_impact", "commands": [["atom_modify sort 0 0.0"], []],
            "scrambled": ["b"], "caches": caches}
    text = cg.markdown(["a", "b"], [sorted_, scrambled], [], info)
    assert text.startswith("in.plate_impact (examples/plate-impact/in.plate_impact), 10 atoms, 1 thread(s)")
    assert "load average 1.50 at the start" in text
    assert "LL 4194304 B, 64 B, 16-way associative" in text
    assert "| a | `/a/x.so` | atom_modify sort 0 0.0 | 2 | 1.000 | 1.20 | 0.80 | 0.40 | 0.12 | 0.08 | 0.04 |" in text
    assert "| b | `/a/x.so` | atoms scrambled; (none) | 4 | 2.000 |" in text


def test_callgrind_steps_inputs():
    cg = load_bench("callgrind_steps")
    text = ("variable nsteps index 5\ncreate_atoms 1 region a\ncreate_atoms 1 region b &\n  units box\n"
            "group g region a\nrun ${nsteps}\nrun 0\n")
    out = cg.edit_input(text, before_run=["atom_modify sort 0 0.0"], after_create=["read_dump f 0 x y z"], steps=5)
    assert out.splitlines() == ["variable nsteps index 5", "create_atoms 1 region a", "create_atoms 1 region b &",
                                "  units box", "read_dump f 0 x y z", "group g region a",
                                "atom_modify sort 0 0.0", "run ${nsteps}", "run 0"]
    capped = cg.edit_input("create_atoms 1 box\nrun 100000 # long\n", steps=7).splitlines()
    assert capped[1:3] == ["variable bench_step equal step",
                           "fix bench_steps all halt 1 v_bench_step >= 7 error continue"]
    with pytest.raises(ValueError):
        cg.edit_input("create_atoms 1 box\n# run 5\n")
    dump = "ITEM: TIMESTEP\n0\nITEM: ATOMS id x y z\n" + "".join(f"{i} {i}.0 0 {-i}\n" for i in range(1, 21))
    shuffled = cg.permuted_dump(dump, 3).splitlines()
    rows = [line.split() for line in shuffled[3:]]
    assert [r[0] for r in rows] == [str(i) for i in range(1, 21)]
    assert sorted(r[1:] for r in rows) == sorted([f"{i}.0", "0", f"{-i}"] for i in range(1, 21))
    assert [r[1] for r in rows] != [f"{i}.0" for i in range(1, 21)]
    assert cg.permuted_dump(dump, 3) == cg.permuted_dump(dump, 3)
    assert cg.parse_variant("no sort = atom_modify sort 0 0.0; neigh_modify every 2") == (
        "no sort", ["atom_modify sort 0 0.0", "neigh_modify every 2"])
    assert cg.parse_variant("default=") == ("default", [])
    args = cg.parse_args(["x.so", "--variant", "a=atom_modify sort 0 0.0", "b=", "--scrambled", "b", "--cache-sim",
                          "--LL", "4194304,16,64"])
    assert args.labels == ["a", "b"] and cg.builds(args)[1] == ("b", "x.so", [], True)
    assert cg.valgrind_options(args) == ["--cache-sim=yes", "--LL=4194304,16,64"]
    for bad in [["x.so", "y.so", "--variant", "a="], ["x.so", "--variant", "=cmd"], ["x.so", "--variant", "a", "b="],
                ["x.so", "--variant", "a=", "--scrambled", "c"], ["x.so", "--LL", "1,1,64"],
                ["x.so", "--variant", "a=", "--labels", "z"]]:
        with pytest.raises(SystemExit):
            cg.parse_args(bad)


def test_throughput_variants():
    tp = load_bench("throughput")

    class Args:
        vars, portable, host, baseline, threads, input = ["skin=0.3"], "p.so", None, None, 1, None
        variant, scrambled = ["no sort=atom_modify sort 0 0.0", "bad order=atom_modify sort 0 0.0"], ["bad order"]
    out = tp.variants(Args)
    assert [v[0] for v in out] == ["smd/ulsph", "sph/exlo scalar", "sph/exlo vector", "sph/exlo vector, no sort",
                                   "sph/exlo vector, bad order"]
    assert out[3][5] == ("atom_modify sort 0 0.0",) and out[3][2] == {"skin": "0.3"}
    assert [v[6] for v in out] == [False, False, False, False, True]
