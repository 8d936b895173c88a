"""Run an SPH-EXLO input script from Python and get its results as numpy arrays.

A :class:`Scene` is one LAMMPS input file plus the ``-var`` overrides of one run::

    from sphexlo.run import Scene

    with Scene("examples/taylor-3d/in.taylor3d", variables={"refine": 2},
               workdir="out") as scene:
        scene.run(progress=True)
        fields = scene.fields()        # per-atom arrays sorted by atom ID
        history = scene.energies()     # kinetic, internal, total energy against time

The input file runs unchanged, exactly as ``cd WORKDIR; lmp -in FILE -var ...`` would
run it, in one call of :meth:`lammps.lammps.file`. The progress display does not split
the run: a watcher thread reads the step, the time step and the simulated time of the
running LAMMPS every ``interval`` seconds (ctypes releases the Python lock while LAMMPS
runs). It only reads those three numbers, so the results are bitwise the same with or
without it, and inputs that stop themselves (``fix halt``), loop (``jump``) or run
several times work as they are.
"""

import atexit
import ctypes
import os
import re
import sys
import tempfile
import threading
import time as _time
import weakref
from collections import namedtuple
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, TextIO, Union

PathLike = Union[str, "os.PathLike[str]"]

import numpy as np

from . import logs
from .fields import FIELDS, STRESS

# FIELDS (from sphexlo.fields) is every field of compute sph/exlo/atom: Scene.fields returns them all

#: ID of the per-atom compute that :meth:`Scene.fields` adds to the finished run
FIELDS_COMPUTE = "sphexlo_fields"

Progress = namedtuple("Progress", "step time dt end_time fraction elapsed")
Progress.__doc__ = """State of a running scene, passed to progress callbacks.

Attributes
----------
step : int
    Current time step number.
time : float
    Simulated time (time units of the input).
dt : float
    Current time step size (the adaptive step of fix sph/exlo).
end_time : float or None
    The end time the fraction refers to, if known.
fraction : float or None
    ``time / end_time``, if the end time is known.
elapsed : float
    Wall-clock seconds since the run started.
"""


def _variable_value(text, name):
    """Number assigned to an index/equal/string variable in an input text, or None."""
    pattern = re.compile(rf"^[ \t]*variable[ \t]+{re.escape(name)}[ \t]+(?:index|equal|string)"
                         r"[ \t]+(\S+)", re.MULTILINE)
    match = pattern.search(text)
    if not match:
        return None
    try:
        return float(match.group(1))
    except ValueError:
        return None


def replace_pair_coeff(text: str, material_file: Optional[str] = None,
                       materials: Union[str, Sequence[str], None] = None) -> str:
    """Rewrite the ``pair_coeff * * FILE NAME ...`` commands of an input script.

    Parameters
    ----------
    text : str
        Input script.
    material_file : str, optional
        New material file (third argument of every ``pair_coeff`` command).
    materials : sequence of str, optional
        New material names, one per atom type (the arguments after the file).

    Returns
    -------
    str
        The script with every single-line ``pair_coeff`` command rewritten; other
        lines, including comments after the command, are kept as they are.

    Raises
    ------
    ValueError
        If the script has no ``pair_coeff`` command with a file argument.
    """
    count = 0

    def rewrite(match):
        nonlocal count
        head, body, comment = match.group(1), match.group(2), match.group(3) or ""
        words = body.split()
        if len(words) < 3:
            return match.group(0)
        count += 1
        if material_file is not None:
            words[2] = material_file
        if materials is not None:
            words = words[:3] + [str(m) for m in materials]
        return head + " ".join(words) + (" " + comment if comment else "")

    pattern = re.compile(r"^([ \t]*pair_coeff[ \t]+)([^#\n]*?)[ \t]*(#.*)?$", re.MULTILINE)
    result = pattern.sub(rewrite, text)
    if count == 0:
        raise ValueError("the input has no 'pair_coeff * * FILE NAME' command to rewrite")
    return result


def text_progress(stream: Optional[TextIO] = None) -> Any:
    """A progress callback that writes one status line per call.

    Parameters
    ----------
    stream : file-like, optional
        Where to write (default: ``sys.stderr``). On a terminal the line is redrawn in
        place; otherwise every call writes a new line.

    Returns
    -------
    callable
        ``callback(progress)`` taking a :data:`Progress` record.
    """
    stream = stream if stream is not None else sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()

    def callback(p):
        line = f"step {p.step:8d}   time {p.time:.4g}   dt {p.dt:.4g}"
        if p.fraction is not None:
            line += f"   {100.0 * p.fraction:5.1f} % of end time {p.end_time:.4g}"
        line += f"   wall {p.elapsed:7.1f} s"
        if tty:
            stream.write("\r" + line)
        else:
            stream.write(line + "\n")
        stream.flush()

    callback.finish = (  # type: ignore[attr-defined]
        (lambda: (stream.write("\n"), stream.flush())) if tty else (lambda: None))
    return callback


_OPEN_SCENES: "weakref.WeakSet[Any]" = weakref.WeakSet()
_FINALIZE_REGISTERED = False


def _finalize_mpi(lib):
    """Close the scenes still open, then finalize MPI (registered with atexit)."""
    for scene in list(_OPEN_SCENES):
        scene.close()
    lib.lammps_mpi_finalize()


def _register_mpi_finalize(lmp):
    # under mpirun, a rank that leaves Python without MPI_Finalize ends the job of the
    # other ranks at once (silently, with exit status 0, seen with the mpich wheel)
    global _FINALIZE_REGISTERED
    if not _FINALIZE_REGISTERED:
        atexit.register(_finalize_mpi, lmp.lib)
        _FINALIZE_REGISTERED = True


class _Watcher:
    """Polls step, dt and time of a running LAMMPS from a second thread."""

    def __init__(self, lmp, callback, interval, end_time):
        self.callback = callback
        self.interval = interval
        self.end_time = end_time
        self.handle = lmp.lmp
        # an own function object: the lammps wrapper changes the restype of its shared
        # one on every extract_global call, which must not race with this thread
        address = ctypes.cast(lmp.lib.lammps_extract_global, ctypes.c_void_p).value
        self.extract = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_void_p, ctypes.c_char_p)(address)
        # ntimestep and atimestep are bigint: 8 bytes in the smallbig and bigbig builds,
        # 4 in smallsmall; LAMMPS reports the size
        self.bigint = ctypes.c_int64 if lmp.extract_setting("bigint") == 8 else ctypes.c_int32
        self.stop = threading.Event()
        self.last_step = None
        self.thread = threading.Thread(target=self._loop, name="sphexlo-progress", daemon=True)
        self.start = _time.perf_counter()

    def _read(self, name, ctype):
        address = self.extract(self.handle, name)
        return ctypes.cast(address, ctypes.POINTER(ctype))[0] if address else 0

    def sample(self):
        step = self._read(b"ntimestep", self.bigint)
        dt = self._read(b"dt", ctypes.c_double)
        atime = self._read(b"atime", ctypes.c_double)
        atimestep = self._read(b"atimestep", self.bigint)
        now = atime + (step - atimestep) * dt
        fraction = now / self.end_time if self.end_time else None
        return Progress(int(step), now, dt, self.end_time, fraction,
                        _time.perf_counter() - self.start)

    def report(self):
        progress = self.sample()
        if progress.step != self.last_step:
            self.last_step = progress.step
            self.callback(progress)

    def _loop(self):
        while not self.stop.wait(self.interval):
            self.report()

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        self.thread.join()
        if exc[0] is None:
            self.report()
        finish = getattr(self.callback, "finish", None)
        if finish:
            finish()
        return False


class Scene:
    """One LAMMPS input script with ``-var`` overrides, run through the Python module.

    Parameters
    ----------
    input_file : str or path-like
        LAMMPS input script.
    variables : dict, optional
        ``{name: value}`` passed as ``-var name value`` (overriding the script's
        ``index`` variables). Values are converted with ``str``.
    workdir : str or path-like, optional
        Working directory of the run: relative paths in the script (material files,
        dump and log files) resolve against it, as when ``lmp`` is started there.
        Default: the directory of the input file. It is created if missing.
    log : str, optional
        LAMMPS log file, relative to ``workdir`` (default ``log.lammps``).
        :meth:`energies` reads the thermo output from it.
    material_file : str or path-like, optional
        Replace the material file of the script's ``pair_coeff * * FILE NAME ...``
        commands (see :func:`replace_pair_coeff`), e.g. with a modified copy of a file
        of ``potentials/``. The script is then run from a rewritten copy in ``workdir``.
    materials : sequence of str, optional
        Replace the material names of those ``pair_coeff`` commands (one per type).
    screen : bool, optional
        Let LAMMPS write its screen output to stdout (default: silent).
    end_time : float, optional
        End time that the progress display reports a percentage of. Default: the
        value of the variable ``t_end`` (from ``variables`` or the script), if any.
    cmdargs : sequence of str, optional
        Further LAMMPS command-line arguments.

    Notes
    -----
    Material files named with a relative path that does not exist from ``workdir``
    (like ``../../potentials/iron.sphexlo`` of the examples run elsewhere) are looked
    up by their base name in ``$LAMMPS_POTENTIALS``, which the scene points at the
    package's material files (:func:`sphexlo.potentials_dir`) unless it is set.

    The run changes the process's working directory while LAMMPS runs, so scenes must
    not run concurrently in threads of one process.

    Under ``mpirun`` every rank runs the same script and creates its part of the LAMMPS
    instance; :meth:`fields` gathers all atoms on every rank. The first parallel run
    registers an exit handler that closes the open scenes and finalizes MPI: a rank
    that leaves Python without ``MPI_Finalize`` would end the other ranks at once.
    """

    def __init__(self, input_file: PathLike, variables: Optional[Mapping[str, Any]] = None,
                 workdir: Optional[PathLike] = None, log: Optional[str] = None,
                 material_file: Optional[str] = None,
                 materials: Union[str, Sequence[str], None] = None, screen: bool = False,
                 end_time: Optional[float] = None, cmdargs: Sequence[str] = ()) -> None:
        self.input_file = _input_in(os.path.abspath(os.fspath(input_file)))
        self.variables = dict(variables or {})
        self.workdir = os.path.abspath(os.fspath(workdir)) if workdir is not None else \
            os.path.dirname(self.input_file)
        self.log = os.path.join(self.workdir, log if log is not None else "log.lammps")
        self.material_file = os.path.abspath(os.fspath(material_file)) if material_file else None
        self.materials = list(materials) if materials is not None else None
        self.screen = screen
        self.cmdargs = list(cmdargs)
        with open(self.input_file) as f:
            self._text = f.read()
        if end_time is None:
            if "t_end" in self.variables:
                try:
                    end_time = float(self.variables["t_end"])
                except ValueError:
                    end_time = None
            else:
                end_time = _variable_value(self._text, "t_end")
        self.end_time = end_time
        #: the ``lammps.lammps`` instance of the last run (None before :meth:`run`)
        self.lmp: Any = None
        #: wall-clock seconds of the last run
        self.wall_time: Optional[float] = None
        self._fields: Any = None

    # ------------------------------------------------------------------ running

    def _arguments(self):
        args = ["-log", self.log, "-nocite"]
        if not self.screen:
            args += ["-screen", "none"]
        for name, value in self.variables.items():
            values = value if isinstance(value, (list, tuple)) else [value]
            args += ["-var", str(name)] + [str(v) for v in values]
        return args + self.cmdargs

    def run(self, progress: Any = None, interval: float = 1.0) -> "Scene":
        """Run the input script from the start in a new LAMMPS instance.

        Parameters
        ----------
        progress : bool or callable, optional
            ``True`` writes a status line (step, time, time step, % of the end time) to
            stderr every ``interval`` seconds; a callable is called with a
            :data:`Progress` record instead. Default: no display.
        interval : float, optional
            Seconds between progress reports.

        Returns
        -------
        Scene
            ``self``, so that ``Scene(...).run().fields()`` works.

        Raises
        ------
        Exception
            The LAMMPS error (``lammps.MPIAbortException`` or ``Exception`` with the
            LAMMPS message) if the script fails.
        """
        import sphexlo

        self.close()
        os.makedirs(self.workdir, exist_ok=True)
        script = self.input_file
        copy = None
        if self.material_file is not None or self.materials is not None:
            text = replace_pair_coeff(self._text, self.material_file, self.materials)
            fd, copy = tempfile.mkstemp(prefix=".sphexlo-", suffix="-" + os.path.basename(script),
                                        dir=self.workdir, text=True)
            with os.fdopen(fd, "w") as f:
                f.write(text)
            script = copy
        callback = progress
        if progress is True:
            callback = text_progress()
        cwd = os.getcwd()
        potentials_set = "LAMMPS_POTENTIALS" in os.environ
        try:
            os.chdir(self.workdir)
            if not potentials_set:
                os.environ["LAMMPS_POTENTIALS"] = sphexlo.potentials_dir()
            self.lmp = sphexlo.lammps(cmdargs=self._arguments())
            _OPEN_SCENES.add(self)
            if self.lmp.extract_setting("world_size") > 1:
                _register_mpi_finalize(self.lmp)
            self._fields = None
            start = _time.perf_counter()
            if callback and self.lmp.extract_setting("world_rank") == 0:
                with _Watcher(self.lmp, callback, interval, self.end_time):
                    self.lmp.file(script)
            else:
                self.lmp.file(script)
            self.wall_time = _time.perf_counter() - start
            self.lmp.flush_buffers()
        finally:
            os.chdir(cwd)
            if not potentials_set:
                os.environ.pop("LAMMPS_POTENTIALS", None)
            if copy is not None:
                os.remove(copy)
        return self

    def _require_run(self):
        if self.lmp is None:
            raise RuntimeError("the scene has not been run (call run() first)")

    def close(self) -> None:
        """Close the LAMMPS instance of the last run (done by ``with`` on exit)."""
        if self.lmp is not None:
            self.lmp.close()
            self.lmp = None
            self._fields = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # ------------------------------------------------------------------ results

    @property
    def step(self) -> int:
        """Current time step number of the finished run (int)."""
        self._require_run()
        return int(self.lmp.extract_global("ntimestep"))

    @property
    def time(self) -> float:
        """Simulated time at the end of the run (time units of the input)."""
        self._require_run()
        lmp = self.lmp
        return (lmp.extract_global("atime")
                + (lmp.extract_global("ntimestep") - lmp.extract_global("atimestep"))
                * lmp.extract_global("dt"))

    @property
    def natoms(self) -> int:
        """Number of atoms (particles) of the finished run."""
        self._require_run()
        return int(self.lmp.get_natoms())

    def variable(self, name: str) -> Any:
        """Value of an equal-style (or string) variable of the finished run.

        Parameters
        ----------
        name : str
            Variable name, without the ``v_`` prefix.

        Returns
        -------
        float or str
            The evaluated variable.
        """
        self._require_run()
        return self.lmp.extract_variable(name)

    def fields(self) -> Dict[str, Any]:
        """Per-atom SPH fields at the end of the run, sorted by atom ID.

        The scene defines ``compute sphexlo_fields all sph/exlo/atom`` with every field
        of :data:`sphexlo.fields.FIELDS` and runs ``run 0 post no`` once so that it is initialised
        (no step is taken; the state is not changed, one thermo line is added to the
        log). With several MPI ranks the arrays of all atoms are gathered on every rank.

        Returns
        -------
        dict of numpy.ndarray
            ``id`` (N,) int, ``type`` (N,) int, ``x`` and ``v`` (N, 3), the fields of
            :data:`sphexlo.fields.FIELDS` (N,) each (density, pressure, specific
            internal energy, the six components of the total stress sigma = -p I + S,
            von Mises stress, equivalent plastic strain, bulk and longitudinal sound
            speeds and damage; see :data:`sphexlo.fields.SCHEMA`) and ``stress`` (N, 6)
            with the columns sxx, syy, szz, sxy, sxz, syz. Units are those of the input
            (SI: kg/m^3, Pa, J/kg, m, m/s).
        """
        self._require_run()
        lmp = self.lmp
        step = self.step
        if self._fields is not None and self._fields[0] == step:
            return self._fields[1]
        if not lmp.has_id("compute", FIELDS_COMPUTE):
            lmp.command(f"compute {FIELDS_COMPUTE} all sph/exlo/atom {' '.join(FIELDS)}")
        lmp.command("run 0 post no")
        lmp.flush_buffers()
        if lmp.extract_setting("world_size") == 1:
            from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY

            n = lmp.extract_setting("nlocal")
            ids = np.array(lmp.numpy.extract_atom("id")[:n], dtype=np.int64)
            types = np.array(lmp.numpy.extract_atom("type")[:n], dtype=np.int64)
            x = np.array(lmp.numpy.extract_atom("x")[:n], dtype=float)
            v = np.array(lmp.numpy.extract_atom("v")[:n], dtype=float)
            values = np.array(lmp.numpy.extract_compute(FIELDS_COMPUTE, LMP_STYLE_ATOM,
                                                        LMP_TYPE_ARRAY)[:n], dtype=float)
        else:
            n = self.natoms

            def gather(name, dtype, count):
                data = np.ctypeslib.as_array(lmp.gather_concat(name, dtype, count))
                return data.reshape(n, count) if count > 1 else data

            ids = gather("id", 0, 1).astype(np.int64)
            types = gather("type", 0, 1).astype(np.int64)
            x = gather("x", 1, 3).astype(float)
            v = gather("v", 1, 3).astype(float)
            values = gather(f"c_{FIELDS_COMPUTE}", 1, len(FIELDS)).astype(float)
        order = np.argsort(ids)
        result = {"id": ids[order], "type": types[order], "x": x[order], "v": v[order]}
        for k, name in enumerate(FIELDS):
            result[name] = values[order, k].copy()
        result["stress"] = np.column_stack([result[name] for name in STRESS])
        self._fields = (step, result)
        return result

    def energies(self) -> Dict[str, Any]:
        """Global energies against time, from the thermo output in the log file.

        Reads the log with :func:`sphexlo.logs.energy_history`: the columns
        ``f_ID[1]``, ``f_ID[2]`` and ``f_ID[3]`` of the script's fix sph/exlo (ID
        taken from the log) and its time column (``time`` or an equal-style variable
        defined as ``time``, like ``v_time`` of the examples). The thermo output
        interval of the script sets the resolution of the series. If the run ended
        after its last thermo line (``fix halt`` prints none for the step it stops
        at), the state at the end, read from the fix, is appended.

        Returns
        -------
        dict
            ``step``, ``time``, ``kinetic``, ``internal`` and ``total`` energy (numpy
            arrays, one entry per thermo output, in the input's units), ``units`` and
            ``fix_id``, as for :func:`sphexlo.logs.energy_history`.
        """
        self._require_run()
        from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR

        self.lmp.flush_buffers()
        history = logs.energy_history(self.log)
        step = self.step
        if history["step"][-1] < step:
            # a run stopped by fix halt prints no thermo line for its last step
            values = [self.lmp.extract_fix(history["fix_id"], LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, k)
                      for k in range(3)]
            for key, value in zip(("step", "time", "kinetic", "internal", "total"),
                                  [step, self.time] + values):
                history[key] = np.append(history[key], value)
        return history

def _input_in(path):
    """The input script at path; for a folder (an example's), its one in.* script."""
    if os.path.isdir(path):
        scripts = sorted(name for name in os.listdir(path)
                         if name.startswith("in.") and os.path.isfile(os.path.join(path, name)))
        if len(scripts) == 1:
            return os.path.join(path, scripts[0])
        if not scripts:
            raise FileNotFoundError(f"{path} is a folder with no input script (in.*) in it")
        raise FileNotFoundError(f"{path} is a folder with {len(scripts)} input scripts "
                                f"({', '.join(scripts)}): name one of them")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"input file {path} not found")
    return path


def run(input_file: PathLike, variables: Optional[Mapping[str, Any]] = None, progress: Any = None,
        **kwargs: Any) -> "Scene":
    """Run an input script and return the finished :class:`Scene`.

    Parameters
    ----------
    input_file : str or path-like
        LAMMPS input script.
    variables : dict, optional
        ``-var`` overrides.
    progress : bool or callable, optional
        See :meth:`Scene.run`.
    **kwargs
        Further arguments of :class:`Scene`.

    Returns
    -------
    Scene
        The scene, with its LAMMPS instance still open for :meth:`Scene.fields`; close
        it with :meth:`Scene.close` (or use it in a ``with`` block).
    """
    return Scene(input_file, variables=variables, **kwargs).run(progress=progress)
