"""Each style page's Syntax block against the keywords its parser accepts, so the two
cannot drift apart.

The documented keywords are read from the page (the ``* keyword = *a* or *b* ...`` line
and the ``.. parsed-literal::`` block under it). What the parser accepts is not read from
the C++ source: LAMMPS is asked, one command per keyword. The vocabulary tried on every
style is the union of the keywords and sub-keywords of all the pages plus a word that is
no keyword, so a keyword that one style takes and its page omits (``tension`` of
sph/exlo/rz, ``friction`` of ``contact``) is found. A keyword counts as accepted if one
of its candidate values (each documented choice, then numbers) gives no error.

The counts that the pages give and the code defines (columns of fix sph/exlo and of the
fields of compute sph/exlo/atom) are checked against LAMMPS in the same way."""

import os
import re

import pytest

import sphexlo
from conftest import IRON, REPO

DOC = os.path.join(REPO, "doc", "src")
NUMBERS = ["0.3", "1", "4", "8", "1.0e-9"]
NOT_A_KEYWORD = "nosuchkeyword"

SETUP_3D = ["units si", "atom_style atomic", "lattice sc 1.0e-3", "region box block 0 4 0 4 0 4",
            "create_box 1 box", "create_atoms 1 box", "mass 1 7.85e-6", "neighbor 2.0e-4 bin"]
SETUP_RZ = ["units si", "dimension 2", "boundary f p p", "atom_style atomic", "lattice sq 1.0e-3",
            "region box block 0 4 0 4 -0.5 0.5", "create_box 1 box", "create_atoms 1 box",
            "mass 1 7.85e-6", "neighbor 2.0e-4 bin"]
PAIR = ["pair_style sph/exlo 1.2e-3", f"pair_coeff * * {IRON} ArmcoIron"]
# contact molecule needs molecule IDs
SETUP_MOLECULE = [c.replace("atom_style atomic", "atom_style bond") for c in SETUP_3D]

# page, set-up commands, the command whose keywords are tested (the keywords follow it)
STYLES = {
    "pair_sph_exlo": (SETUP_MOLECULE, "pair_style sph/exlo 1.2e-3"),
    "pair_sph_exlo_rz": (SETUP_RZ, "pair_style sph/exlo/rz 1.2e-3"),
    # dtmin and dtmax need cfl: the command gives it first
    "fix_sph_exlo": (SETUP_3D + PAIR, "fix int all sph/exlo cfl 0.3"),
    "fix_wall_sph_exlo": ([c.replace("units si", "units si\nboundary p p s") for c in SETUP_3D]
                          + PAIR + ["fix int all sph/exlo"], "fix w all wall/sph/exlo zlo 0.0"),
    "compute_sph_exlo_footprint": (SETUP_3D + PAIR + ["fix int all sph/exlo"],
                                   "compute f all sph/exlo/footprint z 0.0 1.0e-3"),
}


def syntax_block(page):
    text = open(os.path.join(DOC, page + ".rst"), encoding="utf-8").read()
    match = re.search(r'^Syntax\n"+\n(.*?)^Examples\n"+\n', text, re.S | re.M)
    assert match, f"{page}.rst has no Syntax section before its Examples"
    return match.group(1)


def listed(block, name="keyword"):
    """The words of the ``* name = *a* or *b* ...`` line."""
    match = re.search(rf"^\* {name} = (.*)$", block, re.M)
    assert match, f"no '* {name} = ...' line in the Syntax block"
    return re.findall(r"\*([A-Za-z_/0-9-]+)\*", match.group(1))


def entries(block):
    """{keyword: [its lines]} of the parsed-literal blocks (a line '*a*, *b* ...' is the
    entry of each keyword it names)."""
    result, current = {}, []
    for line in block.splitlines():
        head = re.match(r"^ {7}((?:\*[A-Za-z_0-9]+\*(?:, )?)+)( |$)", line)
        if head:
            current = []
            for word in re.findall(r"\*([A-Za-z_0-9]+)\*", head.group(1)):
                result[word] = current
        if line.startswith("       "):
            current.append(line.strip())
    return result


def value_spec(lines):
    """(choices, required values, optional sub-keywords) of an entry; None for an entry
    that refers to another page. The required values are the plain words of the value
    line, e.g. ["body"] for "body [stiffness s]", each with the choices of its own line
    ("body = *type* or *molecule*") or none."""
    first = lines[0] if lines else ""
    spec = first.split("=", 1)[1].strip() if "=" in first else ""
    if spec.startswith("as for"):
        return None
    bare = re.sub(r"\[[^]]*\]", "", spec)
    choices = re.findall(r"\*([A-Za-z0-9_-]+)\*", bare)
    plain = [w for w in bare.split(" or ")[0].split() if not w.startswith("*")]
    named = {}
    for line in lines[1:]:
        m = re.match(r"^([A-Za-z]+) = (\*.*)$", line)
        if m and m.group(1) in plain:
            named[m.group(1)] = re.findall(r"\*([A-Za-z0-9_-]+)\*", m.group(2))
    required = [named.get(w, []) for w in plain]
    if not plain and choices:
        required = [choices]
    elif len(required) == 1 and not required[0] and choices and not bare.startswith(tuple(plain)):
        required = [choices]
    subs = [s.split()[0] for s in re.findall(r"\[([^]]+)\]", spec) if s.split()[0] != "action"]
    return choices if not named else named[plain[0]], required, subs


def fill(required, first=None):
    """Values for the required words: the choice ``first`` or the first choice of each,
    else a number."""
    values = []
    for k, options in enumerate(required):
        if k == 0 and first is not None:
            values.append(first)
        else:
            values.append(options[0] if options else "0.3")
    return values


def accepts(setup, command):
    lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        lmp.commands_string("\n".join(setup))
        try:
            lmp.command(command)
            return True
        except Exception:
            return False
    finally:
        lmp.close()


def candidates(spec):
    if spec is None:
        return [[v] for v in NUMBERS + ["cubic", "monaghan", "error", "yes"]]
    choices, required, _ = spec
    out = [fill(required, c) for c in choices]
    for v in NUMBERS:
        out.append([v] * max(len(required), 1))
    if len(required) >= 2:
        out.append(["0.3", "4"])
    return out


def all_pages():
    pages = {}
    for page in STYLES:
        block = syntax_block(page)
        pages[page] = (listed(block), entries(block))
    return pages


PAGES = all_pages()
VOCABULARY = sorted({k for keys, _ in PAGES.values() for k in keys}
                    | {s for _, ent in PAGES.values() for lines in ent.values()
                       for s in (value_spec(lines) or ([], 0, []))[2]}
                    | {NOT_A_KEYWORD})


def spec_anywhere(word):
    for keys, ent in PAGES.values():
        if word in ent and value_spec(ent[word]) is not None:
            return value_spec(ent[word])
    return None


@pytest.mark.parametrize("page", list(STYLES))
def test_syntax_block_lists_exactly_the_keywords_the_parser_accepts(page):
    setup, command = STYLES[page]
    documented, ent = PAGES[page]
    accepted = set()
    for word in VOCABULARY:
        spec = value_spec(ent[word]) if word in ent else spec_anywhere(word)
        if any(accepts(setup, f"{command} {word} {' '.join(values)}") for values in candidates(spec)):
            accepted.add(word)
    assert accepted == set(documented), (
        f"{page}.rst: accepted but not in its Syntax block: {sorted(accepted - set(documented))}; "
        f"in the block but refused: {sorted(set(documented) - accepted)}")


@pytest.mark.parametrize("page", list(STYLES))
def test_every_documented_choice_and_sub_keyword_is_accepted(page):
    """Each choice of a keyword's value, and each optional sub-keyword in [brackets], is
    accepted; no other word of the vocabulary is taken as a sub-keyword."""
    setup, command = STYLES[page]
    documented, ent = PAGES[page]
    for word in documented:
        if word not in ent:
            continue
        spec = value_spec(ent[word])
        if spec is None:
            continue
        choices, required, subs = spec
        for choice in choices:
            values = fill(required, choice) if required else [choice]
            assert accepts(setup, f"{command} {word} {' '.join(values)}"), f"{page}: {word} {choice}"
        if not subs:
            continue
        first = fill(required)
        taken = {w for w in VOCABULARY if w != word and any(
            accepts(setup, f"{command} {word} {' '.join(first)} {w} {v}") for v in ("0.3", "1", "4"))}
        # a keyword of the command itself may follow the sub-keywords
        taken -= set(documented)
        assert taken == set(subs) - set(documented), (
            f"{page}: {word} takes {sorted(taken)}, its entry documents {subs}")


def test_compute_atom_fields_are_the_documented_ones():
    """compute sph/exlo/atom: the field line of the page is the list the compute gives
    in its error message for an unknown field, in the same order."""
    documented = listed(syntax_block("compute_sph_exlo_atom"), "field")
    lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        for c in SETUP_3D:
            lmp.command(c)
        with pytest.raises(Exception) as err:
            lmp.command(f"compute bad all sph/exlo/atom {NOT_A_KEYWORD}")
    finally:
        lmp.close()
    known = re.search(r"known: ([^)]*)\)", str(err.value)).group(1).split()
    assert known == documented


def test_the_fix_column_count_of_the_page_is_that_of_the_code():
    """fix_sph_exlo.rst gives the number of per-atom columns: f_ID[N] exists, f_ID[N+1]
    does not."""
    text = open(os.path.join(DOC, "fix_sph_exlo.rst"), encoding="utf-8").read()
    counts = {int(n) for n in re.findall(r"per-atom array with (\d+) columns", text)}
    counts |= {int(n) for n in re.findall(r"all (\d+) per-atom values", text)}
    counts |= {int(n) for n in re.findall(r"f_ID\[1\] to f_ID\[(\d+)\]", text) if int(n) > 9}
    assert len(counts) == 1, f"the page gives several column counts: {counts}"
    n = counts.pop()
    ok = SETUP_3D + PAIR + ["fix int all sph/exlo", "run 0"]
    assert accepts(ok, f"compute c all reduce max f_int[{n}]")
    assert not accepts(ok, f"compute c all reduce max f_int[{n + 1}]")
