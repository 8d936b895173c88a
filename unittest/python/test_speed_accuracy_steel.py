"""bench/speed_accuracy_steel.py: the error and threshold logic on synthetic rows, the
run plan, the CSV round trip; and a smoke test of the MACHDYN steel input.

The pure-Python tests run in well under a second. The smoke test runs
examples/taylor-steel/in.taylor-steel-3d.machdyn at across 2 (2 x 240 particles) to
80 us with smd/ulsph and smd/tlsph, about 1 s and 3 s: it checks that the input runs
with the lammps wheel and prints the TAYLOR keys the benchmark reads, not the physics.
"""

import os

import pytest

from conftest import REPO, load_bench
from sphexlo.launch import run_lmp


sa = load_bench("speed_accuracy_steel")


def row(case, across, cpu, length, diameter, geometry="3d", length0=32.4):
    return sa.add_errors({"case": case, "label": f"label {case}", "geometry": geometry, "code": "x",
                          "across": across, "cpu_s": cpu, "length_mm": length,
                          "diameter_mm": diameter, "length0_mm": length0})


def test_errors_against_the_fe_answer_of_the_geometry():
    r3 = row("a", 8, 1.0, 26.52 * 1.01, 11.18 * 0.98)
    assert r3["err_L_pct"] == pytest.approx(1.0)
    assert r3["err_D_pct"] == pytest.approx(-2.0)
    rz = row("b", 8, 1.0, 26.52, 11.18, geometry="rz")
    assert rz["err_D_pct"] == pytest.approx(100.0 * (11.18 - 11.15) / 11.15)
    # across 4: a 32.8 mm bar; its length is scaled to the 32.4 mm of the benchmark
    r4 = row("a", 4, 1.0, 26.52 * 32.8 / 32.4, 11.18, length0=32.8)
    assert r4["err_L_scaled_pct"] == pytest.approx(0.0, abs=1e-12)
    assert r4["err_L_pct"] == pytest.approx(100.0 * (32.8 / 32.4 - 1.0))


def test_tolerance_bounds():
    assert sa.within(row("a", 8, 1.0, 26.52, 11.18 * 1.02), "D")
    assert not sa.within(row("a", 8, 1.0, 26.52, 11.18 * 1.0201), "D")
    assert sa.within(row("a", 8, 1.0, 26.52 * 0.99, 20.0), "L")
    assert not sa.within(row("a", 8, 1.0, 26.52 * 0.9899, 11.18), "L")
    # the length criterion uses the scaled length: raw L within 1 %, scaled not
    assert not sa.within(row("a", 4, 1.0, 26.52 * 0.995, 11.18, length0=32.8), "L")


def synthetic():
    fe = 11.18
    return [
        # crosses the FE diameter at 6 and leaves the band at 8
        row("cross", 4, 10.0, 26.0, fe * 0.90), row("cross", 6, 50.0, 26.0, fe * 1.015),
        row("cross", 8, 160.0, 26.0, fe * 1.04),
        # converges into the band from 6 on
        row("conv", 4, 20.0, 26.52, fe * 0.95), row("conv", 6, 90.0, 26.52, fe * 0.981),
        row("conv", 8, 300.0, 26.52, fe * 0.995),
        # never within
        row("never", 4, 5.0, 25.0, fe * 0.80), row("never", 6, 30.0, 25.0, fe * 0.85),
        # within only at its finest run
        row("last", 4, 8.0, 26.52, fe * 0.90), row("last", 6, 40.0, 26.52, fe * 0.99),
    ]


def test_cheapest_run_within_and_from_there_on():
    result = sa.cheapest_within(synthetic(), "D")
    assert list(result) == ["cross", "conv", "never", "last"]
    best, stays, own = result["cross"]
    assert best["across"] == 6 and stays is None and [r["across"] for r in own] == [4, 6, 8]
    best, stays, _ = result["conv"]
    assert best["across"] == 6 and stays["across"] == 6
    assert result["never"][:2] == (None, None)
    best, stays, own = result["last"]
    assert best is stays is own[-1]
    # length: every run of 'conv' and 'last' is on the FE length; the cheapest is across 4
    assert sa.cheapest_within(synthetic(), "L")["conv"][0]["across"] == 4


def test_threshold_table_text():
    rows = synthetic()
    text = sa.markdown_threshold(rows, "D")
    assert "within 2 % of the FE impact-face diameter" in text
    assert "| label cross | 3d | 4, 6, 8 | 50.0 (across 6) | +1.50 % | not reached |" in text
    assert "| label conv | 3d | 4, 6, 8 | 90.0 (across 6) | -1.90 % | 90.0 (across 6) |" in text
    assert "| label never | 3d | 4, 6 | not reached | | not reached |" in text
    assert "| label last | 3d | 4, 6 | 40.0 (across 6) | -1.00 % | 40.0 (across 6), finest run only |" in text
    assert "within 1 % of the FE final length" in sa.markdown_threshold(rows, "L")


def test_plan_order_resume_and_ladders():
    class Args:
        only, quick, across, with_16, cap = "", False, None, None, ""
    keys, ladders = sa.ladders_from(Args)
    assert keys == list(sa.CASES) and ladders["3d-h1.5"] == [4, 6, 8] and ladders["rz-h1.2"] == [4, 8, 16, 32]
    Args.with_16, Args.cap = [], "tlsph=6"
    _, ladders = sa.ladders_from(Args)
    assert ladders["3d-h1.5"] == [4, 6, 8, 16] and ladders["3d-h1.2"] == [4, 6, 8]
    assert ladders["tlsph"] == [4, 6] and ladders["rz-h1.5"] == [4, 8, 16, 32]
    Args.quick, Args.only = True, "rz-h1.2,tlsph"
    keys, ladders = sa.ladders_from(Args)
    assert keys == ["rz-h1.2", "tlsph"] and ladders == {"rz-h1.2": [4], "tlsph": [4]}
    # cheap spacings of every case first; done runs are skipped
    runs = sa.plan(["3d-h1.5", "rz-h1.2", "tlsph"], {"3d-h1.5": [4, 8], "rz-h1.2": [4, 8, 32], "tlsph": [4]},
                   done={("rz-h1.2", 4)})
    assert runs == [("rz-h1.2", 8), ("3d-h1.5", 4), ("tlsph", 4), ("3d-h1.5", 8), ("rz-h1.2", 32)]


def test_csv_round_trip(tmp_path):
    rows = synthetic()
    for r in rows:
        r.update(particles=100, simulated=200, steps=1000, load="0.50")
    path = tmp_path / "x.csv"
    sa.write_csv(rows, path)
    back = sa.read_csv(path)
    assert back == rows


@pytest.mark.parametrize("method", ["ulsph", "tlsph"])
def test_smoke_machdyn_steel_input(tmp_path, method):
    """Smoke test (not physics): the MACHDYN steel input at across 2 runs to 80 us and
    prints every key the benchmark reads."""
    out = run_lmp(os.path.join(REPO, "examples", "taylor-steel", "in.taylor-steel-3d.machdyn"),
                  {"method": method, "across": 2}, workdir=tmp_path).output
    line = [l for l in out.splitlines() if l.startswith("TAYLOR ")][-1].split()
    v = dict(zip(line[1::2], map(float, line[2::2])))
    for key in ("length_mm", "diameter_mm", "rmax_mm", "length0_mm", "liftoff_mm", "time_us",
                "steps", "particles", "keratio", "balance", "epsp_max", "tmax_C"):
        assert key in v
    assert v["particles"] == 240 and v["simulated"] == 480 and v["below_plane"] == 0
    assert v["length0_mm"] == pytest.approx(32.0) and 80.0 <= v["time_us"] < 80.2
    assert 20.0 < v["length_mm"] < 32.0 and 6.4 < v["diameter_mm"] < v["rmax_mm"]


def test_smoke_tlsph_johnson_cook_has_no_thermal_softening(tmp_path):
    """The label "JC without thermal softening" of the tlsph case: MACHDYN reads T0,
    Tmelt and m but leaves the thermal factor out, so a melting point of 400 K (just
    above room temperature) and m = 0.2, which would soften the steel strongly, give
    the same result to the last printed digit. If a LAMMPS version adds the factor, this
    fails and the labels of the benchmark must change."""
    path = os.path.join(REPO, "examples", "taylor-steel", "in.taylor-steel-3d.machdyn")
    lines = []
    for extra in ({}, {"jcTm": 400.0, "jcm": 0.2}):
        out = run_lmp(path, dict({"method": "tlsph", "across": 2}, **extra), workdir=tmp_path).output
        lines.append([l for l in out.splitlines() if l.startswith("TAYLOR ")][-1])
    assert lines[0] == lines[1]
