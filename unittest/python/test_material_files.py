"""The material file guards of doc/src/extremes.rst as pair_coeff reports them: a
directory, a byte-order mark, invisible bytes, repeated lines, parameters out of range,
and the warning for a yield stress above the shear modulus. The reader itself is tested
in unittest/cpp/test_material.cpp and test_material_fuzz.cpp."""

import pytest

import sphexlo

from test_bad_input import GOOD_MATERIAL, SETUP


def pair_coeff(lmp, path, name="M"):
    for command in SETUP + ["pair_style sph/exlo 1.2e-3", f"pair_coeff * * {path} {name}"]:
        lmp.command(command)


def coeff_error(lmp, path):
    with pytest.raises(Exception) as info:
        pair_coeff(lmp, path)
    text = str(info.value)
    assert "pair_coeff sph/exlo" in text
    return text


def test_directory_is_named(lmp, tmp_path):
    """A directory was read as an empty file: "no material defined"."""
    text = coeff_error(lmp, tmp_path)
    assert f"material file {tmp_path} is a directory, not a file" in text
    assert "no material" not in text


def test_byte_order_mark_is_skipped(lmp, tmp_path):
    """A file saved by a Windows editor, with a byte-order mark and CR LF line ends."""
    path = tmp_path / "bom.sphexlo"
    path.write_bytes(b"\xef\xbb\xbf" + GOOD_MATERIAL.replace("\n", "\r\n").encode())
    pair_coeff(lmp, path)
    assert lmp.extract_global("ntypes") == 1


def test_invisible_bytes_are_shown(lmp, tmp_path):
    """A non-breaking space glues two words; the message shows its bytes."""
    path = tmp_path / "nbsp.sphexlo"
    path.write_bytes(GOOD_MATERIAL.replace("density 7850.0", "density\u00a07850.0").encode())
    text = coeff_error(lmp, path)
    assert ":3: material M: unknown keyword 'density\\xc2\\xa07850.0'" in text


@pytest.mark.parametrize("line,first", [
    ("  units si", 2),
    ("  density 1000.0", 3),
    ("  eos linear c0 1480", 4),
    ("  strength none", 5),
    ("  failure pmin pmin -1e9", 6),
])
def test_repeated_line_is_an_error(lmp, tmp_path, line, first):
    """Every line of a block may be given once (doc/src/material_files.rst)."""
    text = GOOD_MATERIAL.replace("end\n", "  failure pmin pmin -2e9\n" + line + "\nend\n")
    path = tmp_path / "repeat.sphexlo"
    path.write_text(text)
    keyword = line.split()[0]
    assert f":7: material M: '{keyword}' given twice (first on line {first})" in coeff_error(lmp, path)


@pytest.mark.parametrize("changes,message", [
    ({"c0 3630.0": "c0 1e200"},
     ":4: material M: eos mie-gruneisen: reference sound speed 1e+200 is out of range"),
    ({"7850.0": "1e-10", "shear 80e9": "shear 1e299"},
     ":5: material M: strength elastic-perfectly-plastic: shear modulus 1e+299 is out of range"
     " for density 1e-10"),
    ({"7850.0": "0x1p13"}, ":3: material M: density: expected a finite number, got '0x1p13'"),
    ({"7850.0": "1e-400"}, ":3: material M: density: number out of range, got '1e-400'"),
], ids=["c0 overflows", "shear overflows", "hexadecimal", "underflow"])
def test_parameters_out_of_range(lmp, tmp_path, changes, message):
    text = GOOD_MATERIAL
    for old, new in changes.items():
        text = text.replace(old, new)
    path = tmp_path / "range.sphexlo"
    path.write_text(text)
    assert message in coeff_error(lmp, path)


def test_yield_above_shear_modulus_warns(tmp_path):
    path = tmp_path / "soft.sphexlo"
    path.write_text(GOOD_MATERIAL.replace("shear 80e9", "shear 80e6"))
    log = tmp_path / "log.lammps"
    lmp = sphexlo.lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
    try:
        pair_coeff(lmp, path)
    finally:
        lmp.close()
    assert ("WARNING: pair_coeff sph/exlo: " + f"{path}:5: material M: strength "
            "elastic-perfectly-plastic: yield stress 6e+08 is above the shear modulus 8e+07"
            ) in log.read_text()
