"""Profiles of per-particle quantities along one axis: layer means and wave fronts.

Plain numpy on arrays; no file format, no LAMMPS (used by :mod:`sphexlo.plots` and by
the plate-impact example).
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

from numpy.typing import ArrayLike

PathLike = Union[str, "os.PathLike[str]"]

import numpy as np


def layer_profile(x: ArrayLike, values: ArrayLike, spacing: float) -> Tuple[np.ndarray, np.ndarray]:
    """Average a per-particle quantity over lattice layers normal to one axis.

    Parameters
    ----------
    x : array_like
        Particle coordinates along the axis.
    values : array_like
        The per-particle quantity.
    spacing : float
        Layer thickness (the lattice spacing), positive.

    Returns
    -------
    positions : numpy.ndarray
        Layer positions (multiples of ``spacing``), sorted.
    means : numpy.ndarray
        Mean of ``values`` over the particles of each layer.

    Raises
    ------
    ValueError
        If ``spacing`` is not a positive finite number.
    """
    if not (np.isfinite(spacing) and spacing > 0.0):
        raise ValueError(f"layer spacing must be a positive number, got {spacing}")
    x = np.asarray(x)
    values = np.asarray(values)
    layer = np.rint(x / spacing).astype(int)
    keys = np.unique(layer)
    means = np.array([values[layer == k].mean() for k in keys])
    return keys * spacing, means


def front_position(xs: ArrayLike, profile: ArrayLike, level: float) -> float:
    """Position of the leading front of a profile.

    Parameters
    ----------
    xs : array_like
        Sample positions, increasing.
    profile : array_like
        Sampled values.
    level : float
        Level that defines the front.

    Returns
    -------
    float
        The largest x at which ``profile`` still reaches ``level``, refined by linear
        interpolation towards the next sample.

    Raises
    ------
    ValueError
        If the profile never reaches ``level``.
    """
    xs = np.asarray(xs)
    profile = np.asarray(profile)
    above = np.nonzero(profile >= level)[0]
    if len(above) == 0:
        raise ValueError(f"the profile never reaches {level}")
    k = above[-1]
    if k + 1 >= len(xs):
        return float(xs[k])
    return float(xs[k] + (profile[k] - level) / (profile[k] - profile[k + 1]) * (xs[k + 1] - xs[k]))
