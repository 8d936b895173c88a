"""LAMMPS text dumps, read through MDAnalysis: frames as dicts of numpy arrays.

Dumps are ``dump custom`` / ``write_dump custom`` text files with ``id``, the
coordinates and any per-atom columns, typically those of ``compute sph/exlo/atom``.
Columns are taken by the names of the dump header (``ITEM: ATOMS id type x y z rho p
...``), never by position: the example inputs name the compute columns with
``dump_modify colname`` (see :mod:`sphexlo.fields`). A dump whose compute columns are
unnamed (``c_s[1]`` ...) keeps those names unless the caller says which field each one
is (``fields=``): the header does not say in which order the compute listed its fields.

The file is checked before MDAnalysis reads it: a dump that ends inside a frame (a run
still writing it, or a copy cut short) gives a :class:`IncompleteFrameWarning` naming
the incomplete frame, and only its complete frames are read.

Every column is requested from MDAnalysis's LAMMPSDUMP reader as an additional column,
so values (coordinates included) come back in double precision exactly as written, in
the dump's own frame (the reader's ``positions`` are single precision and shifted so
that the box corner is at zero; they are not used). 2-D dumps without a ``z`` column
are read with ``z = 0``.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

import contextlib
import io
import re
import warnings
from collections import namedtuple

import numpy as np

from .fields import STRESS

_COMPUTE_COLUMN = re.compile(r"^c_([^\[\]]+)\[(\d+)\]$")


class IncompleteFrameWarning(UserWarning):
    """The last frame of a dump is incomplete (the file ends inside it)."""


FrameInfo = namedtuple("FrameInfo", "step natoms atoms complete")
FrameInfo.__doc__ = """One frame of a dump as found by :func:`scan`.

Attributes
----------
step : int or None
    Its time step (None if the file ends before the number).
natoms : int or None
    Its number of atoms (None if the file ends before the number).
atoms : int
    Number of complete atom lines present.
complete : bool
    Whether the frame has all its atom lines.
"""

DumpInfo = namedtuple("DumpInfo", "path columns frames")
DumpInfo.__doc__ = """The structure of a dump, from :func:`scan`.

Attributes
----------
path : str
    The file.
columns : list of str
    Per-atom column names of the first ``ITEM: ATOMS`` line.
frames : list of FrameInfo
    Every frame in the file, the incomplete last one included.
"""


def is_dump(path: PathLike) -> bool:
    """Whether a file is a LAMMPS text dump (it starts with an ``ITEM:`` line).

    Parameters
    ----------
    path : str or path-like
        File to test.

    Returns
    -------
    bool
    """
    with open(path, errors="replace") as f:
        return f.readline().startswith("ITEM:")


def scan(path: PathLike) -> "DumpInfo":
    """The frames of a dump and whether each is complete, without reading its values.

    Parameters
    ----------
    path : str or path-like
        Dump file.

    Returns
    -------
    DumpInfo

    Raises
    ------
    ValueError
        If the file is not a LAMMPS text dump.
    """
    path = str(path)
    frames, columns = [], None
    step = natoms = None
    atoms = 0
    state = None
    frame_columns = 0
    with open(path, errors="replace") as f:
        for lineno, line in enumerate(f, 1):
            if line.startswith("ITEM:"):
                if line.startswith("ITEM: TIMESTEP"):
                    if state not in (None, "done"):
                        frames.append(FrameInfo(step, natoms, atoms, False))
                    step = natoms = None
                    atoms = 0
                    state = "timestep"
                elif line.startswith("ITEM: NUMBER OF ATOMS"):
                    state = "natoms"
                elif line.startswith("ITEM: ATOMS"):
                    if columns is None:
                        columns = line.split()[2:]
                    frame_columns = len(line.split()) - 2
                    state = "atoms"
                    if natoms == 0:
                        frames.append(FrameInfo(step, natoms, 0, True))
                        state = "done"
                else:
                    state = "other"
                continue
            if state is None:
                raise ValueError(f"{path} is not a LAMMPS text dump: it does not start with "
                                 "an 'ITEM:' line")
            if state == "timestep" and step is None:
                step = _int(line)
            elif state == "natoms" and natoms is None:
                natoms = _int(line)
            elif state == "atoms":
                # a line cut short (the file ends inside it) is not an atom line
                if line.endswith("\n"):
                    values = len(line.split())
                    if values != frame_columns:
                        raise ValueError(f"{path}:{lineno}: atom line {atoms + 1} of the frame "
                                         f"of step {step} has {values} values, but the header "
                                         f"names {frame_columns} columns")
                    atoms += 1
                if natoms is not None and atoms == natoms:
                    frames.append(FrameInfo(step, natoms, atoms, True))
                    state = "done"
    if state is None:
        raise ValueError(f"{path} is not a LAMMPS text dump: the file is empty")
    if state != "done":
        frames.append(FrameInfo(step, natoms, atoms, False))
    return DumpInfo(path, columns or [], frames)


def _int(line):
    try:
        return int(line.split()[0])
    except (ValueError, IndexError):
        return None


def complete_frames(path: PathLike) -> Tuple["DumpInfo", List["FrameInfo"]]:
    """The complete frames of a dump; warns if the last one is incomplete.

    Parameters
    ----------
    path : str or path-like
        Dump file.

    Returns
    -------
    info : DumpInfo
        The structure of the dump (:func:`scan`).
    complete : list of FrameInfo
        Its complete frames, in order.

    Raises
    ------
    ValueError
        If the dump has no complete frame (a header only, or a single frame cut short).

    Warns
    -----
    IncompleteFrameWarning
        If the file ends inside its last frame (that frame is left out).
    """
    info = scan(path)
    complete = [fr for fr in info.frames if fr.complete]
    last = info.frames[-1]
    if not complete:
        raise ValueError(f"{info.path}: no complete frame: {_describe(last)}")
    if not last.complete:
        warnings.warn(f"{info.path}: the last frame is incomplete ({_describe(last)}); it is "
                      f"left out, the last complete frame is step {complete[-1].step}",
                      IncompleteFrameWarning, stacklevel=3)
    inside = [fr for fr in info.frames[:-1] if not fr.complete]
    if inside:
        raise ValueError(f"{info.path}: the file is damaged inside, not only at its end: "
                         f"{_describe(inside[0])}")
    # MDAnalysis's reader needs one atom count for the whole file
    changed = [fr for fr in complete if fr.natoms != complete[0].natoms]
    if changed:
        raise ValueError(f"{info.path}: the number of atoms changes between frames (step "
                         f"{complete[0].step}: {complete[0].natoms}, step {changed[0].step}: "
                         f"{changed[0].natoms}); a dump of a dynamic group or of a run that "
                         "lost or created atoms is not read: write one dump per atom count, "
                         "or dump a static group")
    return info, complete


def _describe(frame):
    step = "?" if frame.step is None else frame.step
    if frame.natoms is None:
        return f"the file ends in the header of the frame of step {step}"
    return f"the frame of step {step} has {frame.atoms} of its {frame.natoms} atom lines"


def dump_columns(path: PathLike) -> List[str]:
    """Per-atom column names of a LAMMPS text dump (from its first ``ITEM: ATOMS``).

    Parameters
    ----------
    path : str or path-like
        Dump file.

    Returns
    -------
    list of str
    """
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                return line.split()[2:]
    raise ValueError(f"{path} is not a LAMMPS dump: no 'ITEM: ATOMS' line")


def unnamed_compute_columns(columns: Sequence[str]) -> List[str]:
    """The columns of a header that are unnamed compute columns ``c_ID[k]``.

    Parameters
    ----------
    columns : sequence of str

    Returns
    -------
    list of str
    """
    return [c for c in columns if _COMPUTE_COLUMN.match(c)]


def field_names(columns: Sequence[str], fields: Union[Sequence[str], str, None] = None) -> Dict[str, str]:
    """Names for the unnamed compute columns ``c_ID[k]`` of a dump.

    Parameters
    ----------
    columns : sequence of str
        Column names of the dump header.
    fields : sequence of str or str, optional
        Names of the compute's fields in the order of the ``compute sph/exlo/atom``
        command (a string is split at blanks), one per ``c_ID[k]`` column. Default:
        none; the columns keep the names of the header. A dump written with
        ``dump_modify colname`` needs none (names it already has are accepted).

    Returns
    -------
    dict
        ``{column: name}`` for the renamed columns.

    Raises
    ------
    ValueError
        If ``fields`` does not have one name per ``c_ID[k]`` column, or names a column
        as another column of the header already is.
    """
    if fields is None:
        return {}
    compute_columns = unnamed_compute_columns(columns)
    if isinstance(fields, str):
        fields = fields.split()
    fields = list(fields)
    if not compute_columns and fields and all(f in columns for f in fields):
        return {}  # the header has these names already (dump_modify colname)
    if len(fields) != len(compute_columns):
        have = " ".join(compute_columns) if compute_columns else "none"
        raise ValueError(f"{len(fields)} field names for {len(compute_columns)} unnamed compute "
                         f"columns (the dump has: {have})")
    clash = [f for f in fields if f in columns]
    if clash:
        raise ValueError(f"field name {clash[0]!r} is already a column of the dump header")
    return dict(zip(compute_columns, fields))


def _dump_source(path, columns):
    """The dump itself, or an in-memory copy with a z column of zeros (2-D dumps)."""
    if "z" in columns:
        return path
    from MDAnalysis.lib.util import NamedStream

    out = io.StringIO()
    in_atoms = False
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("ITEM:"):
                in_atoms = line.startswith("ITEM: ATOMS")
                out.write(line + (" z\n" if in_atoms else "\n"))
            else:
                out.write(line + (" 0\n" if in_atoms else "\n"))
    out.seek(0)
    return NamedStream(out, str(path))


@contextlib.contextmanager
def _quiet_mdanalysis():
    with warnings.catch_warnings():
        # a dump carries no masses and no time step: MDAnalysis says so, harmlessly
        warnings.simplefilter("ignore", UserWarning)
        # MDAnalysis wraps the in-memory copy of a 2-D dump once more
        warnings.filterwarnings("ignore", message="Constructed NamedStream", category=RuntimeWarning)
        yield


def _universe(path, columns):
    import MDAnalysis as mda

    for needed in ("id", "x", "y"):
        if needed not in columns:
            raise ValueError(f"{path}: the dump needs an '{needed}' column (has {' '.join(columns)})")
    wanted = list(columns) + ([] if "z" in columns else ["z"])
    source = _dump_source(path, columns)
    universe = mda.Universe(source, format="LAMMPSDUMP", topology_format="LAMMPSDUMP",
                            lammps_coordinate_convention="unscaled", additional_columns=wanted)
    # an in-memory copy is closed when its NamedStream is collected: keep it alive
    return universe, source


def _frame(ts, columns, names):
    data = ts.data
    frame = {"step": int(data["step"]), "id": data["id"].astype(np.int64)}
    frame["x"] = np.column_stack([data["x"], data["y"], data["z"]]).astype(float)
    packed = ("id", "x", "y", "z")
    if "vx" in columns and "vy" in columns:
        vz = data["vz"] if "vz" in columns else np.zeros(len(frame["id"]))
        frame["v"] = np.column_stack([data["vx"], data["vy"], vz]).astype(float)
        packed += ("vx", "vy", "vz")
    for column in columns:
        if column in packed:
            continue
        values = np.array(data[column], dtype=float)
        if column == "type":
            values = values.astype(np.int64)
        frame[names.get(column, column)] = values
    if all(c in frame for c in STRESS):
        frame["stress"] = np.column_stack([frame[c] for c in STRESS])
    return frame


def _columns(ts, columns, names):
    data = ts.data
    frame = {}
    for column in columns:
        values = np.array(data[column], dtype=float)
        if column in ("id", "type"):
            values = values.astype(np.int64)
        frame[names.get(column, column)] = values
    return frame


def _frame_index(path, frame, count):
    """A frame index within the complete frames, negative from the end."""
    try:
        index = int(frame)
    except (TypeError, ValueError):
        raise ValueError(f"frame must be an integer, got {frame!r}") from None
    if not -count <= index < count:
        raise ValueError(f"{path}: frame {frame} out of range: the dump has {count} complete "
                         f"frame{'s' if count != 1 else ''} (0 to {count - 1}, or -{count} to -1)")
    return index % count


def frame_count(path: PathLike) -> int:
    """Number of complete frames of a dump (warns if the last one is incomplete).

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    int
    """
    return len(complete_frames(path)[1])


def iter_dump(path: PathLike, fields: Union[Sequence[str], str, None] = None) -> Iterator[Dict[str, Any]]:
    """Read every complete frame of a LAMMPS text dump with MDAnalysis.

    Parameters
    ----------
    path : str or path-like
        Dump file (``dump custom`` or ``write_dump custom``; it needs ``id`` and the
        unscaled coordinates ``x y`` and, in 3-D, ``z``). The number of atoms must not
        change between frames (an MDAnalysis restriction).
    fields : sequence of str or str, optional
        Names of unnamed compute columns, see :func:`field_names`.

    Yields
    ------
    dict
        One frame, atoms sorted by ID: ``step`` (int), ``id`` (N,) int, ``x`` (N, 3)
        coordinates as written (``z = 0`` for 2-D dumps without a z column), ``v``
        (N, 3) if the dump has ``vx`` and ``vy`` (``vz = 0`` if it has no ``vz``, as
        the 2-D examples write; a lone ``vx`` stays a column of its own),
        ``type`` (N,) int if present, every other column under its header name (or
        the name ``fields`` gives it), and ``stress`` (N, 6) = sxx syy szz sxy sxz syz
        if all six stress fields are present.

    Warns
    -----
    IncompleteFrameWarning
        If the file ends inside its last frame, which is then not read.
    """
    info, complete = complete_frames(path)
    names = field_names(info.columns, fields)
    with _quiet_mdanalysis():
        universe, _source = _universe(path, info.columns)
        for k in range(len(complete)):
            yield _frame(universe.trajectory[k], info.columns, names)


def read_dump(path: PathLike, frame: int = -1, fields: Union[Sequence[str], str, None] = None,
              packed: bool = True) -> Dict[str, Any]:
    """Read one complete frame of a LAMMPS text dump with MDAnalysis.

    This is the one dump reader of the package, its command line, the benchmarks and
    the tests.

    Parameters
    ----------
    path : str or path-like
        Dump file, as for :func:`iter_dump`.
    frame : int, optional
        Index among the complete frames (default: the last; negative counts from the
        end).
    fields : sequence of str or str, optional
        Names of unnamed compute columns, see :func:`field_names`.
    packed : bool, optional
        True (default): positions, velocities and stress packed as described in
        :func:`iter_dump`. False: every column under its header name and nothing
        else, one (N,) array each (``x``, ``y``, ``vx``, ``c_s[1]`` ...), as the
        tests compare them column by column.

    Returns
    -------
    dict
        The frame, with the keys described in :func:`iter_dump` (``packed=True``), or
        one key per header column (``packed=False``); atoms sorted by ID.

    Raises
    ------
    ValueError
        If the dump has no complete frame, or ``frame`` is out of range.

    Warns
    -----
    IncompleteFrameWarning
        If the file ends inside its last frame (it does not count as a frame).
    """
    info, complete = complete_frames(path)
    index = _frame_index(info.path, frame, len(complete))
    names = field_names(info.columns, fields)
    with _quiet_mdanalysis():
        universe, _source = _universe(path, info.columns)
        ts = universe.trajectory[index]
        if not packed:
            return _columns(ts, info.columns, names)
        return _frame(ts, info.columns, names)


def read_columns(path: PathLike, columns: Sequence[str], frame: int = -1) -> Dict[str, Any]:
    """Positions and named header columns of one complete frame of a dump.

    Parameters
    ----------
    path : str or path-like
        Dump file, as for :func:`iter_dump`.
    columns : sequence of str
        Column names exactly as in the dump header (``vx``, ``c_s[2]``, ``rho`` ...).
    frame : int, optional
        Index among the complete frames (default: the last).

    Returns
    -------
    dict
        ``step`` (int), ``id`` (N,), ``x`` (N, 3) and every requested column (N,),
        sorted by atom ID.

    Raises
    ------
    ValueError
        If a column is not in the header (the message lists the header), or as
        :func:`read_dump`.
    """
    info, complete = complete_frames(path)
    missing = [c for c in columns if c not in info.columns]
    if missing:
        raise ValueError(f"{info.path}: no column {missing[0]!r} in the dump header "
                         f"(columns: {' '.join(info.columns)})")
    index = _frame_index(info.path, frame, len(complete))
    with _quiet_mdanalysis():
        universe, _source = _universe(path, info.columns)
        data = universe.trajectory[index].data
        result = {"step": int(data["step"]), "id": data["id"].astype(np.int64),
                  "x": np.column_stack([data["x"], data["y"], data["z"]]).astype(float)}
        for c in columns:
            result[c] = np.array(data[c], dtype=float)
    return result


def dimension(frame: Mapping[str, Any]) -> int:
    """2 if the particles of a frame lie in a plane z = const, else 3.

    Parameters
    ----------
    frame : dict
        A frame with ``x`` (N, 3).

    Returns
    -------
    int
    """
    z = np.asarray(frame["x"], dtype=float)[:, 2]
    return 2 if len(z) == 0 or np.ptp(z) == 0.0 else 3


def summary(frame: Mapping[str, Any]) -> List[Tuple[str, float, float, float]]:
    """Minimum, mean and maximum of every per-atom quantity of a frame.

    Parameters
    ----------
    frame : dict
        A frame from :func:`read_dump` or :meth:`sphexlo.run.Scene.fields`.

    Returns
    -------
    list of tuple
        ``(name, min, mean, max)``; (N, 3) arrays give one row per component
        (``x[0]`` ...), the ``stress`` block is left out (its columns are listed by
        name).
    """
    rows = []
    for name, values in frame.items():
        if name in ("id", "step", "stress") or np.ndim(values) == 0:
            continue
        values = np.asarray(values, dtype=float)
        if values.ndim == 2:
            for k in range(values.shape[1]):
                col = values[:, k]
                rows.append((f"{name}[{k}]", col.min(), col.mean(), col.max()))
        else:
            rows.append((name, values.min(), values.mean(), values.max()))
    return rows
