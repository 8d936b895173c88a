"""SPH-EXLO: solid-mechanics SPH for extreme deformation, as a LAMMPS plugin.

Importing this package loads neither MPI nor LAMMPS: reading a dump needs neither. When a
LAMMPS instance is about to start, the package makes the ``lammps`` Python module usable
right away:

* it loads the MPI library of the ``mpich`` wheel into the process (the wheel's
  ``liblammps.so`` needs ``libmpi.so.12`` but carries no search path to it), from
  :func:`lammps` and from the ``lammps.plugins`` entry point (:func:`entry_point`, which
  ``import lammps`` calls), and
* that entry point makes every LAMMPS started by ``lmp`` or by ``import lammps`` find the
  SPH-EXLO styles without ``plugin load``.
"""

from __future__ import annotations

import ctypes
import glob
import os
import sys
from typing import TYPE_CHECKING, Any, Iterator, Optional

if TYPE_CHECKING:  # pragma: no cover
    import lammps as _lammps_module

__version__ = "0.1.0"

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def plugin_dir() -> str:
    """Directory holding ``sphexloplugin.so``."""
    return _PACKAGE_DIR


def entry_point() -> str:
    """The ``lammps.plugins`` entry point: :func:`plugin_dir`, after loading the MPI
    library of the ``mpich`` wheel (``import lammps`` calls it before it can start a
    LAMMPS instance, whose ``liblammps.so`` needs that library)."""
    preload_mpi()
    return plugin_dir()


def plugin_path() -> str:
    """Full path of the plugin shared object."""
    return os.path.join(_PACKAGE_DIR, "sphexloplugin.so")


def potentials_dir() -> str:
    """Directory of the material files shipped with the package."""
    return os.path.join(_PACKAGE_DIR, "potentials")


def _mpi_library_candidates() -> Iterator[str]:
    prefixes = [sys.prefix, getattr(sys, "base_prefix", sys.prefix)]
    for prefix in prefixes:
        yield from sorted(glob.glob(os.path.join(prefix, "lib", "libmpi.so.12*")))
    try:
        from importlib import metadata

        for f in metadata.files("mpich") or []:
            if "libmpi.so" in str(f):
                yield str(f.locate())
    except Exception:  # mpich wheel not installed: a system MPI is used instead
        return


_MPI_LIBRARY: Optional[str] = None
_MPI_TRIED = False


def preload_mpi() -> Optional[str]:
    """Load libmpi of the ``mpich`` wheel with global symbols, so that ``liblammps.so``
    resolves against it; once per process.

    Returns
    -------
    str or None
        Path of the library loaded, or None if there is none to load (a system MPI,
        found by the dynamic loader, is used then).
    """
    global _MPI_LIBRARY, _MPI_TRIED
    if _MPI_TRIED:
        return _MPI_LIBRARY
    _MPI_TRIED = True
    for path in _mpi_library_candidates():
        try:
            ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
            _MPI_LIBRARY = path
            return path
        except OSError:
            continue
    return None


def lammps(*args: Any, plugin: Optional[str] = None, **kwargs: Any) -> "_lammps_module.lammps":
    """Create a ``lammps.lammps`` instance with the SPH-EXLO plugin loaded.

    Arguments are passed to :class:`lammps.lammps`. The plugin is, in this order: the
    one LAMMPS already loaded by itself (``LAMMPS_PLUGIN_PATH``, or the ``lammps.plugins``
    entry point of the wheel), else ``plugin`` (the path of a ``sphexloplugin.so``, for
    example one built with CMake against your own LAMMPS), else the file named by the
    environment variable ``SPHEXLO_PLUGIN``, else the one installed in this package.
    Raises :class:`RuntimeError` when none of them gives the SPH-EXLO styles.
    """
    preload_mpi()
    import lammps as _lammps

    chosen = plugin or os.environ.get("SPHEXLO_PLUGIN") or None
    if chosen is not None and not os.path.isfile(chosen):
        where = "plugin=" if plugin else "SPHEXLO_PLUGIN="
        raise RuntimeError(f"sphexlo: {where}{chosen}: no such plugin file")
    lmp = _lammps.lammps(*args, **kwargs)
    if lmp.has_style("pair", "sph/exlo"):
        return lmp
    path = chosen or plugin_path()
    if os.path.isfile(path):
        lmp.command(f"plugin load {path}")
        if lmp.has_style("pair", "sph/exlo"):
            return lmp
    # (the loaded plugins are one list per process; older LAMMPS releases register their
    # styles only in the instance that loaded them first)
    elsewhere = ["pair", "sph/exlo"] in lmp.available_plugins(None)
    lmp.close()
    raise RuntimeError(_no_plugin_message(path, elsewhere))


def _no_plugin_message(path: str, elsewhere: bool = False) -> str:
    if elsewhere:
        return ("sphexlo: the SPH-EXLO plugin is loaded by another LAMMPS instance of this "
                "process, and this LAMMPS version gives its styles only to that instance: "
                "close it before creating a new one (LAMMPS 22 Jul 2025 shares them)")
    if not os.path.isfile(path):
        return (f"sphexlo: no SPH-EXLO plugin: {path} does not exist and LAMMPS loaded none "
                "from LAMMPS_PLUGIN_PATH. Install sphexlo with its plugin (pip install "
                "'sphexlo[wheel]'), or build the plugin with CMake against your LAMMPS and "
                "pass sphexlo.lammps(plugin=...) or set SPHEXLO_PLUGIN to its path.")
    try:
        ctypes.CDLL(path, mode=ctypes.RTLD_LOCAL)
        reason = "it loads, but registers no sph/exlo styles"
    except OSError as exc:
        reason = str(exc)
    return (f"sphexlo: LAMMPS could not load the plugin {path}: {reason}. The plugin must "
            "be built against this LAMMPS and its MPI library.")


# The run helper imports numpy: load it on first use, not with every LAMMPS start
# (the lammps.plugins entry point imports this package). sphexlo.converge is the module
# sphexlo.converge, which is callable: sphexlo.converge(...) runs a convergence study.
__all__ = ["Scene", "converge", "entry_point", "lammps", "plugin_dir", "plugin_path",
           "potentials_dir", "preload_mpi", "__version__"]


def __getattr__(name: str) -> Any:
    if name == "Scene":
        from .run import Scene

        return Scene
    if name == "converge":
        import importlib

        return importlib.import_module(".converge", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
