"""Taylor-impact post-processing: final length, footprint diameter and the deformed
profile of a bar that hit a rigid wall, read from a LAMMPS dump with MDAnalysis.

Conventions (the same for every resolution): the wall is the plane ``axis = wall``;
each particle stands for a cell of side ``dx``, so the material surface lies dx/2
beyond the outermost particle centre. The final length is the distance from the wall
to the top surface; the footprint diameter is measured over the particles within one
spacing of the wall. In 3-D it is the diameter of the outline of that layer with each
particle a disk of diameter dx, as the median over 360 azimuths of where a ray from the
centroid leaves the last disk (:func:`face_outline`, the measure of compute
sph/exlo/footprint, free of the cubic lattice's bias); ``rmax`` = 2 r_max + dx is the
measure of earlier versions. In 2-D it is the width x_max - x_min + dx.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

from numpy.typing import ArrayLike

PathLike = Union[str, "os.PathLike[str]"]

import math
from collections import namedtuple

import numpy as np

from . import dumps

# the experiment and the source paper's SPH (Armco iron, 221 m/s, L0 30 mm, D0 10 mm)
EXPERIMENT_LENGTH_MM = (23.13, 23.59)
EXPERIMENT_FOOTPRINT_MM = (16.70, 17.04)
PAPER_SPH_LENGTH_MM = 22.75
PAPER_SPH_FOOTPRINT_MM = 16.12

Reference = namedtuple("Reference", "material case experiment_length experiment_footprint "
                       "sph_length sph_footprint")
Reference.__doc__ = """Measured final shape of a Taylor test, for the rows of :func:`report`.

Attributes
----------
material : str
    The material the numbers belong to.
case : str
    The test: impact speed and bar size.
experiment_length, experiment_footprint : tuple of float
    Experimental bands (mm).
sph_length, sph_footprint : float
    The source paper's SPH result (mm).
"""

#: reference results by material-name prefix: every ArmcoIron* model of
#: potentials/iron.sphexlo is Armco iron, compared with the same experiment
REFERENCES = {
    "ArmcoIron": Reference("Armco iron", "221 m/s, L0 30 mm, D0 10 mm", EXPERIMENT_LENGTH_MM,
                           EXPERIMENT_FOOTPRINT_MM, PAPER_SPH_LENGTH_MM, PAPER_SPH_FOOTPRINT_MM),
}


def reference(materials: Union[str, Sequence[str], None]) -> Optional["Reference"]:
    """The :data:`Reference` that belongs to the material(s) of a run, or None.

    Parameters
    ----------
    materials : str or sequence of str or None
        Material name(s) of the run (the names of its ``pair_coeff`` command).

    Returns
    -------
    Reference or None
        The reference of the material, if every name belongs to the same one.
    """
    if materials is None:
        return None
    if isinstance(materials, str):
        materials = [materials]
    found = {key for key in REFERENCES for m in materials if m.startswith(key)}
    matched = all(any(m.startswith(key) for key in REFERENCES) for m in materials)
    if len(found) != 1 or not matched:
        return None
    return REFERENCES[found.pop()]


def check_spacing(positions: ArrayLike, dx: float, dimension: int = 3, axis: Optional[int] = None,
                  option: str = "dx") -> None:
    """Refuse a spacing or dimension that cannot belong to these particles.

    Parameters
    ----------
    positions : array_like, shape (N, 3)
        Particle coordinates.
    dx : float
        The initial particle spacing given by the user.
    dimension : int, optional
        2 or 3.
    axis : int, optional
        Bar axis (default: z in 3-D, y in 2-D).
    option : str, optional
        Name of the option the spacing came from, for the messages.

    Raises
    ------
    ValueError
        If ``dx`` is not a positive finite number, is not smaller than the extent of
        the particles along the bar axis, or differs from the median nearest-neighbour
        distance of the particles by more than a factor 10 (the spacing of another
        run, or in other units); if ``dimension`` is not 2 or 3, or is 2 for particles
        that are not in a plane z = const, or 3 for particles that are.
    """
    try:
        value = float(dx)
    except (TypeError, ValueError):
        raise ValueError(f"{option} must be a number, got {dx!r}") from None
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{option} must be a positive particle spacing, got {dx}")
    if dimension not in (2, 3):
        raise ValueError(f"dimension must be 2 or 3, got {dimension}")
    positions = np.asarray(positions, dtype=float)
    if len(positions) < 2:
        raise ValueError(f"the frame has {len(positions)} particle(s): nothing to measure")
    planar = np.ptp(positions[:, 2]) == 0.0
    if dimension == 2 and not planar:
        raise ValueError(f"dimension 2, but the particles are 3-D (z spans "
                         f"{np.ptp(positions[:, 2]):.6g})")
    if dimension == 3 and planar:
        raise ValueError("dimension 3, but the particles lie in the plane z = "
                         f"{positions[0, 2]:.6g} (a 2-D run: use dimension 2)")
    if axis is None:
        axis = 2 if dimension == 3 else 1
    extent = np.ptp(positions[:, axis])
    if value >= extent:
        raise ValueError(f"{option} {dx} is not smaller than the extent {extent:.6g} of the "
                         f"particles along the bar axis {'xyz'[axis]}: give the initial "
                         "particle spacing")
    spacing = _median_neighbour_distance(positions[:, :dimension])
    if spacing > 0.0 and not 0.1 <= value / spacing <= 10.0:
        raise ValueError(f"{option} {dx} differs by more than a factor 10 from the median "
                         f"nearest-neighbour distance {spacing:.6g} of the particles: give the "
                         "initial particle spacing of this run, in the dump's length unit")


def _median_neighbour_distance(points, sample=2000):
    """Median distance from (a sample of) the particles to their nearest neighbour."""
    from scipy.spatial import cKDTree

    tree = cKDTree(points)
    step = max(1, len(points) // sample)
    distances, _ = tree.query(points[::step], k=2)
    return float(np.median(distances[:, 1]))


def face_outline(u, v, dx, nrays=360):
    """Exit radius of the union of disks of diameter ``dx`` centred at (u, v), along
    ``nrays`` rays from the origin at half-step offsets (the outline of compute
    sph/exlo/footprint).

    Parameters
    ----------
    u, v : array_like
        In-plane coordinates of the particles, relative to the axis.
    dx : float
        Particle spacing: the diameter each particle stands for.
    nrays : int, optional
        Number of rays.

    Returns
    -------
    ndarray, shape (nrays,)
        The radius at which each ray leaves the last disk it crosses (0 for a ray that
        meets none).
    """
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    a = 0.5 * dx
    angles = (np.arange(nrays) + 0.5) * 2.0 * math.pi / nrays
    radii = np.zeros(nrays)
    for k, t in enumerate(angles):
        c, s = math.cos(t), math.sin(t)
        along = u * c + v * s
        across = np.abs(v * c - u * s)
        hit = (across < a) & (along > 0.0)
        if np.any(hit):
            radii[k] = np.max(along[hit] + np.sqrt(a * a - across[hit] ** 2))
    return radii


def face_layer(height, dx):
    """Particles of the layer next to the wall: within one spacing of it, or of the
    lowest particle plus dx/2 once the bar has left the wall (compute sph/exlo/footprint)."""
    height = np.asarray(height, dtype=float)
    return height < max(dx, height.min() + 0.5 * dx)


def metrics(positions: ArrayLike, dx: float, dimension: int = 3, axis: Optional[int] = None,
            wall: float = 0.0) -> Dict[str, Any]:
    """Final length, footprint diameter (both in the units of ``positions``) and the
    profile: radius (3-D) or half width (2-D) of the outermost particles per layer.

    ``axis`` is the bar axis (default: z in 3-D, y in 2-D)."""
    positions = np.asarray(positions, dtype=float)
    if axis is None:
        axis = 2 if dimension == 3 else 1
    height = positions[:, axis] - wall
    length = height.max() + 0.5 * dx
    lateral = [k for k in range(dimension) if k != axis]
    if not np.any(height < dx):
        raise ValueError(f"no particle within {dx:g} of the wall plane {'xyz'[axis]} = {wall:g} "
                         f"(the lowest is at {height.min() + wall:.6g}): no footprint to measure")
    rmax = None
    if dimension == 3:
        radius = np.hypot(positions[:, lateral[0]], positions[:, lateral[1]])
        foot = face_layer(height, dx)
        u = positions[foot, lateral[0]]
        v = positions[foot, lateral[1]]
        footprint = 2.0 * float(np.median(face_outline(u - u.mean(), v - v.mean(), dx)))
        rmax = 2.0 * radius[foot].max() + dx
    else:
        xlat = positions[:, lateral[0]]
        foot = height < dx
        footprint = xlat[foot].max() - xlat[foot].min() + dx
        radius = np.abs(xlat - np.median(xlat[foot]))
    layer = np.floor(height / dx).astype(int)
    levels = np.unique(layer)
    profile_z = (levels + 0.5) * dx
    profile_r = np.array([radius[layer == k].max() + 0.5 * dx for k in levels])
    return {"length": length, "footprint": footprint, "rmax": rmax, "profile_z": profile_z,
            "profile_r": profile_r}


def measure(frame: Union[Mapping[str, Any], PathLike], dx: float, dimension: Optional[int] = None,
            axis: Optional[int] = None, wall: float = 0.0) -> Dict[str, Any]:
    """Taylor-impact metrics of a frame or dump, with the inputs checked.

    Parameters
    ----------
    frame : dict or str or path-like
        A frame (with ``x``, from :func:`sphexlo.dumps.read_dump` or
        :meth:`sphexlo.run.Scene.fields`) or the path of a dump, whose last complete
        frame is used.
    dx : float
        Initial particle spacing.
    dimension : int, optional
        2 or 3 (default: 2 if the particles lie in a plane z = const, else 3).
    axis : int, optional
        Bar axis (default: z in 3-D, y in 2-D).
    wall : float, optional
        Position of the wall plane along the axis.

    Returns
    -------
    dict
        ``length``, ``footprint``, ``profile_z`` and ``profile_r`` (see
        :func:`metrics`), in the dump's length unit, and ``step``, the step of the
        frame (None if the frame has none).

    Raises
    ------
    ValueError
        See :func:`check_spacing`.
    """
    if not isinstance(frame, Mapping):
        frame = dumps.read_dump(frame)
    if dimension is None:
        dimension = dumps.dimension(frame)
    check_spacing(frame["x"], dx, dimension=dimension, axis=axis)
    result = metrics(frame["x"], dx, dimension=dimension, axis=axis, wall=wall)
    result["step"] = frame.get("step")
    return result


def plot_profile(result, path, title="Taylor impact", unit_scale=1.0e3):
    """PNG of the deformed profile against the experimental length and footprint bands
    and the source paper's SPH values (all in mm for SI input)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.0, 6.0))
    r = result["profile_r"] * unit_scale
    z = result["profile_z"] * unit_scale
    ax.plot(r, z, "o-", color="tab:blue", ms=3, label="SPH-EXLO profile")
    ax.plot(-r, z, "o-", color="tab:blue", ms=3)
    lo, hi = EXPERIMENT_LENGTH_MM
    ax.axhspan(lo, hi, color="tab:green", alpha=0.3, label="experiment: final length")
    flo, fhi = EXPERIMENT_FOOTPRINT_MM
    for sign in (-1, 1):
        ax.axvspan(sign * flo / 2, sign * fhi / 2, color="tab:orange", alpha=0.3,
                   label="experiment: footprint" if sign > 0 else None)
    ax.axhline(PAPER_SPH_LENGTH_MM, color="k", ls="--", lw=1, label="paper SPH: length")
    ax.axvline(PAPER_SPH_FOOTPRINT_MM / 2, color="k", ls=":", lw=1, label="paper SPH: footprint")
    ax.axvline(-PAPER_SPH_FOOTPRINT_MM / 2, color="k", ls=":", lw=1)
    ax.set_xlabel("radius (mm)")
    ax.set_ylabel("height above the wall (mm)")
    ax.set_title(title)
    ax.set_aspect("equal")
    ax.set_ylim(0, max(32.0, z.max() + 2))
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def report(result: Mapping[str, Any], unit_scale: float = 1.0e3,
           material: str = "ArmcoIron") -> List[str]:
    """Lines of a result, with the reference rows of its material.

    Parameters
    ----------
    result : dict
        From :func:`metrics` or :func:`measure`.
    unit_scale : float, optional
        Factor from the result's length unit to mm (1e3 for SI input).
    material : str or sequence of str or None, optional
        Material(s) of the run. The experiment and the paper's SPH are printed only
        when they belong to it (see :data:`REFERENCES`); None prints no reference rows.

    Returns
    -------
    list of str
    """
    length = result["length"] * unit_scale
    foot = result["footprint"] * unit_scale
    lines = [
        f"{'':22s}{'final length (mm)':>20s}{'footprint diameter (mm)':>26s}",
        f"{'SPH-EXLO':22s}{length:20.2f}{foot:26.2f}",
    ]
    ref = reference(material)
    if ref is not None:
        lo, hi = ref.experiment_length
        flo, fhi = ref.experiment_footprint
        lines += [
            f"{'experiment':22s}{f'{lo:.2f}-{hi:.2f}':>20s}{f'{flo:.2f}-{fhi:.2f}':>26s}",
            f"{'paper SPH':22s}{ref.sph_length:20.2f}{ref.sph_footprint:26.2f}",
            f"(reference: {ref.material}, {ref.case})",
        ]
    return lines
