"""LAMMPS log files: thermo output (through ``lammps.formats.LogFile``) and the energy
history of fix sph/exlo.

Columns renamed with ``thermo_modify colname`` are found under both names: the log's
command echo says which thermo keyword each new name stands for, so the energy history
finds ``f_ID[1]`` even when the header calls it ``ke``.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

import os
import re
import tempfile

import numpy as np

_THERMO_STYLE = re.compile(r"^\s*thermo_style\s+(\S+)(.*?)\s*(#.*)?$")
_THERMO_MODIFY = re.compile(r"^\s*thermo_modify\s+(.*?)\s*(#.*)?$")
# the keywords of thermo_modify and the number of values each takes
_MODIFY_VALUES = {"lost": 1, "lost/bond": 1, "warn": 1, "norm": 1, "flush": 1, "line": 1,
                  "universe": 1, "temp": 1, "press": 1, "triclinic/general": 1, "format": 2,
                  "colname": 2}
_STYLE_KEYWORDS = {"one": "step temp epair emol etotal press".split(),
                   "multi": None, "yaml": None}
# header names of the thermo keywords whose header is not the keyword itself
_HEADER = {"step": "Step", "elapsed": "Elapsed", "elaplong": "Elaplong", "dt": "Dt",
           "time": "Time", "cpu": "CPU", "temp": "Temp", "press": "Press", "pe": "PotEng",
           "ke": "KinEng", "etotal": "TotEng", "enthalpy": "Enthalpy", "evdwl": "E_vdwl",
           "ecoul": "E_coul", "epair": "E_pair", "emol": "E_mol", "vol": "Volume",
           "atoms": "Atoms"}


def _thermo_columns(style, args):
    """The thermo keywords of a thermo_style command (None if unknown)."""
    if style == "custom":
        return args.split()
    return _STYLE_KEYWORDS.get(style)


def colname_map(path):
    """Thermo header names set by ``thermo_modify colname``, from a log's command echo.

    Parameters
    ----------
    path : str or path-like
        LAMMPS log file.

    Returns
    -------
    dict
        ``{new name: thermo keyword}`` of the last ``thermo_style`` command and the
        ``thermo_modify colname`` commands after it (``colname default`` clears them).
        Keywords whose default header differs (``step`` is ``Step``, ``time`` is
        ``Time``) are returned under their default header name.
    """
    maps = colname_maps(path)
    return maps[-1] if maps else {}


def colname_maps(path):
    """The ``thermo_modify colname`` renaming in force at each run command of a log.

    Parameters
    ----------
    path : str or path-like
        LAMMPS log file.

    Returns
    -------
    list of dict
        One ``{new name: thermo keyword}`` (as :func:`colname_map`) per ``run``,
        ``rerun`` or ``minimize`` command of the command echo, in order, and one more
        for the state at the end of the log. A ``thermo_style`` command clears the
        renaming, so each run's header is read with its own names.
    """
    columns, renamed = None, {}
    maps = []
    run_command = re.compile(r"^\s*(run|rerun|minimize)\s")

    def snapshot():
        header = {new: _HEADER.get(old, old) for new, old in renamed.items()}
        return {new: old for new, old in header.items() if new != old}

    with open(path, errors="replace") as f:
        for line in f:
            if run_command.match(line):
                maps.append(snapshot())
                continue
            m = _THERMO_STYLE.match(line)
            if m:
                columns = _thermo_columns(m.group(1), m.group(2))
                renamed = {}
                continue
            m = _THERMO_MODIFY.match(line)
            if not m or columns is None:
                continue
            words = m.group(1).split()
            i = 0
            while i < len(words):
                key = words[i]
                if key == "colname" and i + 1 < len(words) and words[i + 1] == "default":
                    renamed = {}
                    i += 2
                    continue
                if key == "colname" and i + 2 < len(words):
                    ident, name = words[i + 1], words[i + 2]
                    keyword = _column_keyword(columns, ident)
                    if keyword is not None:
                        renamed = {k: v for k, v in renamed.items() if v != keyword}
                        renamed[name] = keyword
                    i += 3
                    continue
                if key == "format" and i + 1 < len(words) and words[i + 1] in ("none",):
                    i += 2
                    continue
                i += 1 + _MODIFY_VALUES.get(key, 0)
    maps.append(snapshot())
    return maps


def _column_keyword(columns, ident):
    """The keyword of a colname ID: a 1-based or negative column number, or a keyword."""
    try:
        k = int(ident)
    except ValueError:
        return ident if ident in columns else None
    if 1 <= k <= len(columns):
        return columns[k - 1]
    if -len(columns) <= k <= -1:
        return columns[k]
    return None


def _logfile_runs(path, maps):
    from lammps.formats import LogFile

    step_names = sorted({new for renamed in maps for new, old in renamed.items() if old == "Step"})
    if not step_names:
        return LogFile(str(path)).runs
    # LogFile finds the thermo header by its first word 'Step': give it that word
    header = re.compile(rf"^(\s*)(?:{'|'.join(re.escape(n) for n in step_names)})(\s)")
    fd, copy = tempfile.mkstemp(prefix="sphexlo-log-", suffix=".lammps", text=True)
    try:
        with os.fdopen(fd, "w") as out, open(path, errors="replace") as f:
            for line in f:
                out.write(header.sub(r"\1Step\2", line, count=1))
        return LogFile(copy).runs
    finally:
        os.remove(copy)


def read_log(path: PathLike) -> Dict[str, Any]:
    """Thermo output of a LAMMPS log file, all runs joined.

    Parameters
    ----------
    path : str or path-like
        Log file (thermo style ``one``/``custom``, ``multi`` or ``yaml``).

    Returns
    -------
    dict of numpy.ndarray
        One array per thermo column (keys as in the thermo header, e.g. ``Step``,
        ``Time``, ``f_int[1]``). A column renamed by ``thermo_modify colname`` is also
        found under its thermo keyword (the same array). Runs are joined in order; a
        row whose step is not after the previous row's (the first line of a run repeats
        the last of the run before it) is dropped. A column missing from some runs
        (another ``thermo_style``) is NaN in their rows.

    Raises
    ------
    ValueError
        If the log has no thermo output.
    """
    maps = colname_maps(path)
    runs = [r for r in _logfile_runs(path, maps) if r.get("Step")]
    if not runs:
        raise ValueError(f"{path}: no thermo output found")
    # each run's renamed columns also under their thermo keywords, with the renaming in
    # force at that run (a log without run commands in its echo: the last renaming)
    for k, r in enumerate(runs):
        renamed = maps[k] if len(maps) > len(runs) else maps[-1]
        for new, old in renamed.items():
            if new in r and old not in r:
                r[old] = r[new]
    keys = list(dict.fromkeys(k for r in runs for k in r))
    rows: Dict[str, List[float]] = {k: [] for k in keys}
    last = None
    for r in runs:
        for i, step in enumerate(r["Step"]):
            if last is not None and step <= last:
                continue
            last = step
            for k in keys:
                column = r.get(k)
                rows[k].append(column[i] if column is not None and i < len(column) else np.nan)
    return {k: np.asarray(v, dtype=float) for k, v in rows.items()}


def _log_definitions(path):
    """(fix sph/exlo IDs, equal-style variables defined as 'time', units) from a log."""
    fixes, time_vars, units = [], [], None
    fix_re = re.compile(r"^\s*fix\s+(\S+)\s+\S+\s+sph/exlo(\s|$)")
    var_re = re.compile(r"^\s*variable\s+(\S+)\s+equal\s+\"?time\"?\s*(#.*)?$")
    units_re = re.compile(r"^\s*units\s+(\S+)")
    with open(path, errors="replace") as f:
        for line in f:
            m = fix_re.match(line)
            if m and m.group(1) not in fixes:
                fixes.append(m.group(1))
            m = var_re.match(line)
            if m and m.group(1) not in time_vars:
                time_vars.append(m.group(1))
            m = units_re.match(line)
            if m:
                units = m.group(1)
    return fixes, time_vars, units


def energy_history(path: PathLike, fix_id: Optional[str] = None,
                   time_column: Optional[str] = None) -> Dict[str, Any]:
    """Kinetic, internal and total energy against time from a LAMMPS log.

    Parameters
    ----------
    path : str or path-like
        Log file of a run whose thermo output has the kinetic and internal energy of
        fix sph/exlo (``f_ID[1]`` and ``f_ID[2]``; ``f_ID[3]`` is used for the total if
        present) and the time, under these names or names given by ``thermo_modify
        colname``.
    fix_id : str, optional
        ID of the fix sph/exlo (default: found in the command echo of the log).
    time_column : str, optional
        Thermo column of the time (default: ``Time``, else ``v_NAME`` of a variable
        defined as ``variable NAME equal time`` in the log).

    Returns
    -------
    dict of numpy.ndarray
        ``step``, ``time``, ``kinetic``, ``internal``, ``total`` (numpy arrays, one
        entry per thermo line); ``units`` (str or None), the unit style of the run, and
        ``fix_id``, the ID of the fix sph/exlo. A run stopped by ``fix halt`` prints
        no thermo line for its last step; :meth:`sphexlo.run.Scene.energies` adds it.

    Raises
    ------
    ValueError
        If a needed column is missing from the thermo output.
    """
    thermo = read_log(path)
    fixes, time_vars, units = _log_definitions(path)
    if fix_id is None:
        candidates = [f for f in fixes if f"f_{f}[1]" in thermo and f"f_{f}[2]" in thermo]
        if not candidates:
            raise ValueError(f"{path}: no thermo columns f_ID[1] f_ID[2] of a fix sph/exlo "
                             f"(fixes found: {' '.join(fixes) or 'none'}; columns: "
                             f"{' '.join(thermo)})")
        fix_id = candidates[0]
    if time_column is None:
        options = ["Time"] + [f"v_{v}" for v in time_vars]
        found = [c for c in options if c in thermo]
        if not found:
            raise ValueError(f"{path}: no time column in the thermo output (add 'time' to "
                             f"thermo_style; columns: {' '.join(thermo)})")
        time_column = found[0]
    kinetic = thermo[f"f_{fix_id}[1]"]
    internal = thermo[f"f_{fix_id}[2]"]
    total = thermo.get(f"f_{fix_id}[3]", kinetic + internal)
    return {"step": thermo["Step"].astype(np.int64), "time": thermo[time_column],
            "kinetic": kinetic, "internal": internal, "total": total, "units": units,
            "fix_id": fix_id}


def materials(path):
    """Material names of the last ``pair_coeff * * FILE NAME ...`` command of a log.

    Parameters
    ----------
    path : str or path-like
        LAMMPS log file (its command echo, with variables substituted).

    Returns
    -------
    list of str or None
        One name per atom type, or None if the log has no such command.
    """
    found = None
    pattern = re.compile(r"^\s*pair_coeff\s+\S+\s+\S+\s+\S+\s+([^#]+)")
    with open(path, errors="replace") as f:
        for line in f:
            m = pattern.match(line)
            if m and "$" not in m.group(1):
                found = m.group(1).split()
    return found


def log_for_dump(dump):
    """The log of the run that wrote a dump: ``log.lammps`` or another ``log.*`` file
    next to it whose command echo has a ``dump`` or ``write_dump`` command with the
    dump's file name.

    Parameters
    ----------
    dump : str or path-like
        Dump file.

    Returns
    -------
    str or None
    """
    import glob

    directory = os.path.dirname(os.path.abspath(dump))
    base = os.path.basename(dump)
    pattern = re.compile(r"^\s*(dump|write_dump)\s.*?(\S*/)?" + re.escape(base) + r"(\s|$)")
    candidates = [os.path.join(directory, "log.lammps")]
    candidates += sorted(p for p in glob.glob(os.path.join(directory, "log.*"))
                         if p not in candidates)
    for log in candidates:
        if not os.path.isfile(log) or log == os.path.abspath(dump):
            continue
        with open(log, errors="replace") as f:
            if any(pattern.match(line) for line in f):
                return log
    return None
