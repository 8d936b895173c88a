"""matplotlib PNG plots of SPH-EXLO results: energy histories and per-atom fields.

The inputs are the dicts of :mod:`sphexlo.logs` (energy histories) and of
:mod:`sphexlo.dumps` or :meth:`sphexlo.run.Scene.fields` (frames); this module reads no
file itself. matplotlib is imported on first use, with the file-only Agg backend.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

import numpy as np

from .profiles import layer_profile


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_energy(history: Mapping[str, Any], path: PathLike, title: str = "Energy history") -> PathLike:
    """PNG of kinetic, internal and total energy against time.

    Parameters
    ----------
    history : dict
        From :func:`sphexlo.logs.energy_history` or :meth:`sphexlo.run.Scene.energies`.
    path : str or path-like
        Output PNG file.
    title : str, optional
        Plot title.

    Returns
    -------
    str or path-like
        ``path``.
    """
    plt = _pyplot()
    si = history.get("units") == "si"
    scale, tlabel, elabel = (1.0e6, "time (us)", "energy (J)") if si else (1.0, "time", "energy")
    t = np.asarray(history["time"]) * scale
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    ax.plot(t, history["kinetic"], label="kinetic")
    ax.plot(t, history["internal"], label="internal")
    ax.plot(t, history["total"], "k--", label="total (kinetic + internal)")
    ax.set_xlabel(tlabel)
    ax.set_ylabel(elabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_field(frame: Mapping[str, Any], field: str, path: PathLike, axis: int = 0,
               spacing: Optional[float] = None, title: Optional[str] = None) -> PathLike:
    """PNG of a per-atom quantity against one coordinate.

    Every particle is drawn as a dot; with ``spacing`` the layer means of
    :func:`sphexlo.profiles.layer_profile` are drawn as a line on top.

    Parameters
    ----------
    frame : dict
        From :func:`sphexlo.dumps.read_dump` or :meth:`sphexlo.run.Scene.fields`.
    field : str
        Key of the quantity (``rho``, ``p``, ``sxx``, ``epsp``, a column name, ...).
    path : str or path-like
        Output PNG file.
    axis : int or str, optional
        Coordinate: 0/1/2 or ``"x"``/``"y"``/``"z"``.
    spacing : float, optional
        Layer thickness for the mean profile (the lattice spacing).
    title : str, optional
        Plot title.

    Returns
    -------
    str or path-like
        ``path``.

    Raises
    ------
    KeyError
        If the frame has no such field.
    """
    if isinstance(axis, str):
        axis = "xyz".index(axis)
    if field not in frame:
        raise KeyError(f"no field {field!r} (have: {' '.join(k for k in frame if k != 'step')})")
    values = np.asarray(frame[field], dtype=float)
    coord = np.asarray(frame["x"], dtype=float)[:, axis]
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    ax.plot(coord, values, ".", ms=2, alpha=0.4, color="tab:blue", label="particles")
    if spacing:
        xs, means = layer_profile(coord, values, spacing)
        ax.plot(xs, means, "-", color="tab:red", lw=1.5, label="layer mean")
    ax.set_xlabel("xyz"[axis])
    ax.set_ylabel(field)
    ax.set_title(title or f"{field} along {'xyz'[axis]}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
