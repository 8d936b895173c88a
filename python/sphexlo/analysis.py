"""One namespace for the post-processing helpers: a thin alias, defining nothing.

Every name here *is* the function of the module that defines it (``analysis.read_dump is
dumps.read_dump``), re-exported for scripts that want one import; the modules are split
by what they depend on, and new code can import the one it needs:

* :mod:`sphexlo.profiles` (numpy only): :func:`layer_profile`, :func:`front_position`;
* :mod:`sphexlo.dumps` (MDAnalysis): :func:`read_dump`, :func:`iter_dump`,
  :func:`read_columns`, :func:`dump_columns`, :func:`field_names`, :func:`is_dump`,
  :func:`summary`;
* :mod:`sphexlo.logs` (``lammps.formats``): :func:`read_log`, :func:`energy_history`;
* :mod:`sphexlo.plots` (matplotlib): :func:`plot_energy`, :func:`plot_field`;
* :mod:`sphexlo.taylor`: :func:`taylor_metrics` (:func:`sphexlo.taylor.measure`).

Importing it imports all of them (MDAnalysis and matplotlib included).
"""

from .dumps import (IncompleteFrameWarning, dump_columns, field_names, is_dump, iter_dump,
                    read_columns, read_dump, summary)
from .logs import energy_history, read_log
from .plots import plot_energy, plot_field
from .profiles import front_position, layer_profile
from .taylor import measure as taylor_metrics

__all__ = ["IncompleteFrameWarning", "dump_columns", "energy_history", "field_names",
           "front_position", "is_dump", "iter_dump", "layer_profile", "plot_energy",
           "plot_field", "read_columns", "read_dump", "read_log", "summary", "taylor_metrics"]
