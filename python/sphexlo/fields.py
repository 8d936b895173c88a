"""The per-atom fields of ``compute sph/exlo/atom``: one table for the whole package.

This module imports nothing of the package (a leaf): the run helper, the dump reader
and the command line take the field names from here. The table matches the field table
of ``src/SPH-EXLO/compute_sph_exlo_atom.cpp``; ``unittest/python/test_fields.py`` checks
that LAMMPS accepts every name of it and refuses a name that is not in it.

Dumps written with named columns carry these names in their header::

    compute   s all sph/exlo/atom rho p e sxx syy szz sxy sxz syz seqv epsp
    dump      d all custom 500 dump.taylor id type x y z c_s[*]
    dump_modify d colname c_s[1] rho colname c_s[2] p ...

:func:`colname_arguments` writes the ``colname`` part of such a command.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

from collections import namedtuple

Field = namedtuple("Field", "name description unit")
Field.__doc__ = """One field of ``compute sph/exlo/atom``.

Attributes
----------
name : str
    Keyword of the compute command, and the column name in dumps and in
    :meth:`sphexlo.run.Scene.fields`.
description : str
    What the field is.
unit : str
    Its SI unit (the input's own units otherwise).
"""

#: every field of ``compute sph/exlo/atom``, in the order of its field table
SCHEMA = (
    Field("rho", "mass density", "kg/m^3"),
    Field("p", "pressure (from the equation of state)", "Pa"),
    Field("e", "specific internal energy", "J/kg"),
    Field("sxx", "total stress sigma = -p I + S, xx", "Pa"),
    Field("syy", "total stress, yy", "Pa"),
    Field("szz", "total stress, zz", "Pa"),
    Field("sxy", "total stress, xy", "Pa"),
    Field("sxz", "total stress, xz", "Pa"),
    Field("syz", "total stress, yz", "Pa"),
    Field("seqv", "von Mises equivalent stress sqrt(3 J2) of the deviator", "Pa"),
    Field("epsp", "equivalent plastic strain", "1"),
    Field("cs", "bulk sound speed of the equation of state", "m/s"),
    Field("cl", "longitudinal elastic sound speed sqrt(cs^2 + 4G/(3 rho))", "m/s"),
    Field("damage", "0 for intact, 1 for failed material", "1"),
)

#: names of every field of the compute, in the order of its field table
FIELDS = tuple(f.name for f in SCHEMA)

#: the 11 fields the example inputs dump, in their order (``rho`` ... ``epsp``)
STANDARD = FIELDS[:11]

#: the six components of the total stress, in the order of the ``stress`` (N, 6) block
STRESS = ("sxx", "syy", "szz", "sxy", "sxz", "syz")

_BY_NAME = {f.name: f for f in SCHEMA}


def field(name: str) -> "Field":
    """The :data:`Field` record of a field name.

    Parameters
    ----------
    name : str
        Field keyword of ``compute sph/exlo/atom``.

    Returns
    -------
    Field

    Raises
    ------
    KeyError
        If the compute has no such field (the message lists the known ones).
    """
    try:
        return _BY_NAME[name]
    except KeyError:
        raise KeyError(f"compute sph/exlo/atom has no field {name!r} "
                       f"(known: {' '.join(FIELDS)})") from None


def colname_arguments(names: Sequence[str], compute_id: str = "s") -> str:
    """The ``colname`` arguments of ``dump_modify`` that name the columns of
    ``c_ID[*]`` after the fields of the compute.

    Parameters
    ----------
    names : sequence of str
        Fields of the compute command, in its order.
    compute_id : str, optional
        ID of the compute (default ``s``, as in the examples).

    Returns
    -------
    str
        ``colname c_s[1] rho colname c_s[2] p ...``.
    """
    for name in names:
        field(name)
    return " ".join(f"colname c_{compute_id}[{k}] {name}" for k, name in enumerate(names, 1))
