"""The documentation in doc/ builds to HTML with Sphinx, warnings as errors, and covers
every style of the plugin and every public function of the sphexlo package."""

import ast
import os
import re
import subprocess
import sys

import pytest

pytest.importorskip("sphinx")

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(REPO, "doc")
DOC_SRC = os.path.join(DOC, "src")
PACKAGE = os.path.join(REPO, "python", "sphexlo")


# Imported first by the Python that runs Sphinx (through PYTHONPATH): every socket
# connection fails, so the build shows that the documentation needs no network.
NO_NETWORK = """
import socket


def _no_network(*args, **kwargs):
    raise OSError("test_docs: network access during the documentation build")


socket.socket.connect = _no_network
socket.socket.connect_ex = _no_network
socket.create_connection = _no_network
socket.getaddrinfo = _no_network
"""


@pytest.fixture(scope="module")
def html(tmp_path_factory):
    """Build the HTML once, with no network access; return the folder of the pages (the
    root document is src/index, so the pages are written to <out>/src)."""
    out = tmp_path_factory.mktemp("doc") / "html"
    offline = tmp_path_factory.mktemp("offline")
    (offline / "sitecustomize.py").write_text(NO_NETWORK)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(offline)] + [p for p in [env.get("PYTHONPATH")] if p])
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", DOC, str(out)]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0, (
        f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-6000:]}"
    )
    return out / "src"


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def toctree_pages(index_html):
    """Names of the pages listed in the toctree of the index page."""
    return set(re.findall(r'class="toctree-l1"><a class="reference internal" href="([^"#]+)\.html"',
                          index_html))


def plugin_styles():
    """(style, name) of every style that the plugin registers, e.g. ("pair", "sph/exlo"),
    as a LAMMPS instance with the plugin lists them."""
    import sphexlo

    lmp = sphexlo.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        styles = [(style, name) for style, name in lmp.available_plugins(None)
                  if style in ("pair", "fix", "compute") and "sph/exlo" in name]
    finally:
        lmp.close()
    assert styles, "the plugin registers no styles"
    return styles


def public_api():
    """{module: [qualified names]} of the public functions, classes and methods defined
    in the package sources (names without a leading underscore)."""
    api = {}
    for filename in sorted(os.listdir(PACKAGE)):
        if not filename.endswith(".py") or (filename.startswith("_") and filename != "__init__.py"):
            continue
        module = "sphexlo" if filename == "__init__.py" else f"sphexlo.{filename[:-3]}"
        tree = ast.parse(read(os.path.join(PACKAGE, filename)))
        names = []
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                if node.name.startswith("_"):
                    continue
                names.append((node.name, node))
                if isinstance(node, ast.ClassDef):
                    for item in node.body:
                        if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)) and not item.name.startswith("_"):
                            names.append((f"{node.name}.{item.name}", item))
        api[module] = names
    return api


def test_html_builds(html):
    """The build succeeds under -W and writes the index, the quick start with its plot
    and the Python API page."""
    for page in ["index", "quickstart", "python"]:
        assert (html / f"{page}.html").is_file(), page
    assert (html.parent / "_images" / "taylor3d_profile.png").is_file()
    assert "_images/taylor3d_profile.png" in read(html / "quickstart.html")


def test_every_page_is_in_the_toctree(html):
    """Every RST page of doc/src is listed in the toctree of the index page."""
    listed = toctree_pages(read(html / "index.html"))
    pages = {name[:-4] for name in os.listdir(DOC_SRC) if name.endswith(".rst")} - {"index"}
    assert pages - listed == set(), f"pages not in the toctree of index.rst: {sorted(pages - listed)}"
    for page in pages:
        assert (html / f"{page}.html").is_file(), page


def test_every_style_has_a_page(html):
    """Each style registered by sph_exlo_plugin.cpp has its page, named as in the LAMMPS
    manual (pair_style sph/exlo -> pair_sph_exlo), and the page is in the toctree."""
    listed = toctree_pages(read(html / "index.html"))
    for style, name in plugin_styles():
        page = f"{style}_{name.replace('/', '_')}"
        assert (html / f"{page}.html").is_file(), f"no page {page}.rst for {style} {name}"
        assert page in listed, f"{page} is not in the toctree"
        title = "pair_style" if style == "pair" else style
        assert f"{title} {name} command" in read(html / f"{page}.html"), page


def test_every_public_python_function_is_documented(html):
    """Every module of python/sphexlo has an automodule section in python.rst, and every
    public function, class and method has a docstring and appears in the HTML."""
    text = read(html / "python.html")
    missing_module, undocumented, absent = [], [], []
    for module, names in public_api().items():
        if f'id="module-{module}"' not in text:
            missing_module.append(module)
            continue
        for qualname, node in names:
            if not (ast.get_docstring(node) or "").strip():
                undocumented.append(f"{module}.{qualname}")
            elif f'id="{module}.{qualname}"' not in text:
                absent.append(f"{module}.{qualname}")
    assert not missing_module, f"modules without '.. automodule::' in doc/src/python.rst: {missing_module}"
    assert not undocumented, f"public functions without a docstring: {undocumented}"
    assert not absent, f"public functions missing from python.html: {absent}"


def test_equations_render_offline(html):
    """The pages typeset their equations with the local MathJax copy: a page with a
    ``.. math::`` block carries the TeX in MathJax's markup and loads a MathJax script
    that is part of the build output, and no page loads a script from the network."""
    page = html / "pair_sph_exlo.html"
    text = read(page)
    blocks = re.findall(r'<div class="math notranslate nohighlight">\s*(\\\[.*?\\\])\s*</div>',
                        text, re.S)
    assert blocks, "no displayed equation in MathJax markup in pair_sph_exlo.html"
    assert any("\\rho" in b for b in blocks), blocks[:2]
    scripts = re.findall(r'<script[^>]*\ssrc="([^"]+)"', text)
    mathjax = [s for s in scripts if "mathjax" in s.lower()]
    assert mathjax, f"pair_sph_exlo.html loads no MathJax script: {scripts}"
    for src in mathjax:
        assert not re.match(r"(https?:)?//", src), f"MathJax from the network: {src}"
        path = (page.parent / src.split("?")[0]).resolve()
        assert path.is_file(), f"{src} is not in the build output ({path})"
        assert path.stat().st_size > 100_000 and b"MathJax" in path.read_bytes(), path
    for name in os.listdir(html):
        if name.endswith(".html"):
            remote = [s for s in re.findall(r'<script[^>]*\ssrc="([^"]+)"', read(html / name))
                      if re.match(r"(https?:)?//", s)]
            assert not remote, f"{name} loads scripts from the network: {remote}"


def test_plots_of_the_pages_are_those_of_bench_results():
    """A plot that both the documentation and bench/results hold is the same file (the
    benchmark scripts write both), so the page cannot show an older measurement."""
    images = os.path.join(DOC_SRC, "img")
    results = os.path.join(REPO, "bench", "results")
    shared = sorted(set(os.listdir(images)) & set(os.listdir(results)))
    assert "speed_accuracy.png" in shared
    for name in shared:
        with open(os.path.join(images, name), "rb") as a, open(os.path.join(results, name), "rb") as b:
            assert a.read() == b.read(), f"doc/src/img/{name} differs from bench/results/{name}"


def test_our_pages_are_linked_with_doc_not_with_the_web_manual():
    """A link to the LAMMPS web manual names a LAMMPS page, never one of ours (those are
    linked with :doc:, so that they point at this manual's version)."""
    ours = {name[:-4] for name in os.listdir(DOC_SRC) if name.endswith(".rst")}
    for name in sorted(ours):
        text = read(os.path.join(DOC_SRC, name + ".rst"))
        for target in re.findall(r"docs\.lammps\.org/([A-Za-z0-9_]+)\.html", text):
            assert target not in ours, f"{name}.rst links to docs.lammps.org/{target}.html: use :doc:`{target}`"


STYLE_PAGES = ["pair_sph_exlo", "pair_sph_exlo_rz", "fix_sph_exlo", "fix_wall_sph_exlo",
               "compute_sph_exlo_atom", "compute_sph_exlo_footprint"]


@pytest.mark.parametrize("page", STYLE_PAGES)
def test_style_page_has_the_manual_form_and_size(page):
    """A style page has LAMMPS's sections in LAMMPS's order, no other section, and at most
    2000 words of RST (markup and references included); measurements belong on the
    validation and benchmark pages, design on developer.rst."""
    text = read(os.path.join(DOC_SRC, page + ".rst"))
    words = len(text.split())
    assert words <= 2000, f"{page}.rst has {words} words"
    sections = re.findall(r'^([A-Z][^\n]*)\n"{4,}\n', text, re.M)
    order = ["Syntax", "Examples", "Description"]
    assert sections[:3] == order, sections
    rest = sections[3:]
    allowed = ("Restart", "Mixing", "Output", "Citation", "Restrictions", "Related commands", "Default")
    assert all(s.startswith(allowed) for s in rest), f"{page}.rst: sections beyond the manual's: {rest}"
    assert rest[-2:] == ["Related commands", "Default"], rest
