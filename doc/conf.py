# Sphinx configuration of the SPH-EXLO documentation.
# Build with:  python -m sphinx -W --keep-going -b html doc doc/_build/html
# (unittest/python/test_docs.py runs the same command in the test suite)

import os
import sys

# autodoc imports the sphexlo package from this checkout (python/sphexlo) rather than
# the copy installed with pip, so the API page documents the sources next to it even
# before they are re-installed. Importing sphexlo only preloads the MPI library of the
# mpich wheel (ctypes); it does not start LAMMPS and does not need the built plugin.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(_HERE), "python"))

project = "SPH-EXLO"
author = "SPH-EXLO developers"

# Equations are typeset by MathJax 3 from a local copy, so the pages render with no
# network: the PyPI package sphinx-mathjax-offline (in the "test" extra) ships MathJax
# 3.2.2, copies it to _static/mathjax of the build and points mathjax_path at it. The
# extension's module name has hyphens, as its package installs it.
extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",
]

root_doc = "src/index"
master_doc = root_doc  # name of the same setting before Sphinx 4.0
exclude_patterns = ["_build"]
nitpicky = False

# docstrings of the Python package are numpy style
napoleon_google_docstring = False
napoleon_numpy_docstring = True
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "description"

html_theme = "alabaster"


def _skip_namedtuple_fields(app, what, name, obj, skip, options):
    """Leave out the field accessors of namedtuples ("Alias for field number N").

    A namedtuple documents its fields in an Attributes section of its docstring, which
    napoleon turns into attribute entries; the accessors would describe the same names
    a second time (a duplicate object description, an error under -W).
    """
    if what == "class" and (getattr(obj, "__doc__", None) or "").startswith("Alias for field number"):
        return True
    return None


def setup(app):
    """Register a small lexer for ``.. code-block:: LAMMPS`` and the autodoc filter.

    The pages follow the LAMMPS manual, whose code blocks name the language
    LAMMPS; Pygments has no lexer of that name, and an unknown lexer is a
    warning (an error under -W).
    """
    from pygments.lexer import RegexLexer, bygroups
    from pygments.token import Comment, Keyword, Name, Number, Text

    class LAMMPSLexer(RegexLexer):
        name = "LAMMPS"
        aliases = ["lammps"]
        tokens = {
            "root": [
                (r"#.*?$", Comment),
                (r"^(\s*)([A-Za-z_][A-Za-z0-9_/]*)", bygroups(Text, Keyword)),
                (r"\$\{\w+\}|\$\w", Name.Variable),
                (r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", Number),
                (r"\s+", Text),
                (r"\S", Text),
            ]
        }

    app.add_lexer("LAMMPS", LAMMPSLexer)
    app.connect("autodoc-skip-member", _skip_namedtuple_fields)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
