"""Start the LAMMPS executable of the ``lammps`` wheel: the ``sphexlo-lmp`` command and
the run helper of the benchmarks.

The wheel's ``lmp`` is a Python launcher that starts the real binary
(``site-packages/lammps/lmp``) as a child process and waits for it. ``kill -9`` of the
launcher (or ``kill`` of it, since it does not forward signals) leaves that binary
running as an orphan. ``sphexlo-lmp`` sets up the same environment (the MPI library of
the ``mpich`` wheel on ``LD_LIBRARY_PATH``, the directories of the ``lammps.plugins``
entry points on ``LAMMPS_PLUGIN_PATH``) and then *replaces itself* with the binary
(``exec``): the process that you see, signal or kill is LAMMPS itself::

    sphexlo-lmp -in in.taylor3d -var refine 2
    mpirun -np 2 sphexlo-lmp -in in.taylor3d

:func:`run_lmp` runs an input script with ``-var`` overrides in a subprocess the same way
and returns its output; :func:`loop_time`, :func:`loop_times`, :func:`section_time` and
:func:`print_values` parse that output.
"""

from __future__ import annotations

import os
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, "os.PathLike[str]"]

import os
import re
import shlex
import subprocess
import sys
import tempfile
import threading
import time
from collections import namedtuple


def binary() -> str:
    """Path of the real LAMMPS executable of the ``lammps`` wheel.

    Returns
    -------
    str

    Raises
    ------
    FileNotFoundError
        If the installed ``lammps`` package has no ``lmp`` executable.
    """
    import importlib.util

    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError("sphexlo-lmp: no 'lammps' Python package installed")
    path = os.path.join(list(spec.submodule_search_locations)[0], "lmp")
    if not os.access(path, os.X_OK):
        raise FileNotFoundError(f"sphexlo-lmp: no LAMMPS executable at {path} (the lammps "
                                "wheel ships it; a LAMMPS built by hand has its own lmp)")
    return path


def lmp_command() -> List[str]:
    """The LAMMPS command line of :func:`run_lmp`: ``$SPHEXLO_LMP`` if set (for example the
    ``lmp`` of a LAMMPS built with Open MPI, run in the environment as it is), else the
    binary of the ``lammps`` wheel (:func:`binary`).

    Returns
    -------
    list of str
    """
    if os.environ.get("SPHEXLO_LMP"):
        return shlex.split(os.environ["SPHEXLO_LMP"])
    return [binary()]


def mpirun_command() -> List[str]:
    """The MPI launcher of :func:`run_lmp`: ``$SPHEXLO_MPIRUN`` if set (for example
    ``mpirun.openmpi --oversubscribe``; it must match the MPI of the LAMMPS run), else the
    ``mpirun`` of this Python environment.

    Returns
    -------
    list of str
    """
    if os.environ.get("SPHEXLO_MPIRUN"):
        return shlex.split(os.environ["SPHEXLO_MPIRUN"])
    return [os.path.join(os.path.dirname(sys.executable), "mpirun")]


def _mpi_library_dir():
    try:
        from importlib import metadata

        for f in metadata.files("mpich") or []:
            if "libmpi.so" in str(f):
                return str(f.locate().parent)
    except Exception:  # no mpich wheel: the system's MPI is found by the loader
        return None
    return None


def _plugin_dirs():
    from importlib import metadata

    try:
        eps = metadata.entry_points(group="lammps.plugins")
    except TypeError:  # Python < 3.10
        eps = metadata.entry_points().get("lammps.plugins", [])
    return [str(ep.load()()) for ep in eps]


def environment(plugin: Optional[PathLike] = None,
                base: Optional[Mapping[str, str]] = None) -> Dict[str, str]:
    """The environment the real LAMMPS binary needs, as the wheel's launcher sets it.

    Parameters
    ----------
    plugin : str or path-like, optional
        A plugin shared object to load instead of the installed ones: a directory of its
        own with a link ``sphexloplugin.so`` to it becomes the only entry of
        ``LAMMPS_PLUGIN_PATH`` (LAMMPS auto-loads the files ending in ``plugin.so`` of
        those directories).
    base : dict, optional
        Environment to start from (default: ``os.environ``).

    Returns
    -------
    dict
    """
    env = dict(os.environ if base is None else base)
    mpi = _mpi_library_dir()
    if mpi:
        old = env.get("LD_LIBRARY_PATH", "")
        env["LD_LIBRARY_PATH"] = f"{old}:{mpi}" if old else mpi
    if plugin is not None:
        directory = tempfile.mkdtemp(prefix="sphexlo-plugin-")
        os.symlink(os.path.abspath(os.fspath(plugin)), os.path.join(directory, "sphexloplugin.so"))
        env["LAMMPS_PLUGIN_PATH"] = directory
    else:
        dirs = _plugin_dirs()
        if env.get("LAMMPS_PLUGIN_PATH"):
            dirs.append(env["LAMMPS_PLUGIN_PATH"])
        if dirs:
            env["LAMMPS_PLUGIN_PATH"] = ":".join(dirs)
    return env


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of ``sphexlo-lmp``: exec the LAMMPS binary with the arguments.

    Parameters
    ----------
    argv : list of str, optional
        LAMMPS command-line arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Only if the binary cannot be started: 1 (the message is on stderr). On success
        this process becomes LAMMPS and does not return.
    """
    args = sys.argv[1:] if argv is None else list(argv)
    try:
        exe = binary()
        env = environment()
        sys.stdout.flush()
        sys.stderr.flush()
        os.execve(exe, [exe] + args, env)
    except OSError as err:
        print(f"sphexlo-lmp: {err}", file=sys.stderr)
        return 1


Result = namedtuple("Result", "output wall peak_mb cpu returncode command")
Result.__doc__ = """The outcome of :func:`run_lmp`.

Attributes
----------
output : str
    stdout and stderr of the run.
wall : float
    Wall-clock seconds.
peak_mb : float or None
    Peak resident memory of the LAMMPS process (the largest rank's), if measured.
cpu : float or None
    User + system CPU seconds of all its processes, if measured.
returncode : int
command : list of str
"""


def run_lmp(input_file: PathLike, variables: Optional[Mapping[str, Any]] = None,
            workdir: Optional[PathLike] = None, nprocs: int = 1, plugin: Optional[PathLike] = None,
            measure: bool = False, args: Sequence[str] = (), check: bool = True,
            timeout: Optional[float] = None,
            progress: Optional[Callable[[str], None]] = None) -> "Result":
    """Run an input script with the LAMMPS binary in a subprocess.

    Parameters
    ----------
    input_file : str or path-like
        LAMMPS input script (run unchanged); a relative path is taken in ``workdir``
        if that is given.
    variables : dict, optional
        ``-var NAME VALUE`` overrides (values converted with ``str``; a value with
        blanks is one argument, e.g. further keywords for a string of the script).
    workdir : str or path-like, optional
        Working directory (default: that of the input, so its relative paths hold).
    nprocs : int, optional
        MPI ranks; more than one runs under the ``mpirun`` of this Python environment.
    plugin : str or path-like, optional
        Load this plugin build instead of the installed one (see :func:`environment`).
    measure : bool, optional
        Measure peak memory and CPU time with GNU time (``/usr/bin/time``).
    args : sequence of str, optional
        Further LAMMPS arguments.
    check : bool, optional
        Raise RuntimeError (with the tail of the output) if LAMMPS fails.
    timeout : float, optional
        Seconds before the run is stopped.
    progress : callable, optional
        Called with each line of the output as LAMMPS writes it (a progress display
        of a long run; ``sphexlo converge`` uses it). The output is read line by line
        instead of at the end; the result is the same.

    Returns
    -------
    Result
    """
    input_file = os.fspath(input_file)
    if workdir is not None and not os.path.isabs(input_file):
        input_file = os.path.join(os.fspath(workdir), input_file)
    input_file = os.path.abspath(input_file)
    workdir = os.fspath(workdir) if workdir is not None else os.path.dirname(input_file)
    cmd = lmp_command() + ["-in", input_file, "-log", "none", "-nocite"]
    for name, value in (variables or {}).items():
        cmd += ["-var", str(name), str(value)]
    cmd += list(args)
    if nprocs > 1:
        cmd = mpirun_command() + ["-np", str(nprocs)] + cmd
    # a LAMMPS of one's own ($SPHEXLO_LMP) runs in the environment given to it
    own = bool(os.environ.get("SPHEXLO_LMP")) and plugin is None
    env = dict(os.environ) if own else environment(plugin=plugin)
    usage = None
    if measure:
        usage = tempfile.NamedTemporaryFile("r", suffix=".time")
        # GNU time reports the peak memory of lmp (or of its largest rank) itself
        cmd = ["/usr/bin/time", "-f", "%M %U %S", "-o", usage.name] + cmd
    start = time.perf_counter()
    try:
        if progress is None:
            proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True, cwd=workdir, env=env, timeout=timeout)
        else:
            proc = _run_streamed(cmd, workdir, env, timeout, progress)
        wall = time.perf_counter() - start
        peak = cpu = None
        if usage is not None:
            values = usage.read().split()[-3:]
            if len(values) == 3:
                peak, cpu = float(values[0]) / 1024.0, float(values[1]) + float(values[2])
    finally:
        if usage is not None:
            usage.close()
        if plugin is not None:
            directory = env["LAMMPS_PLUGIN_PATH"]
            os.remove(os.path.join(directory, "sphexloplugin.so"))
            os.rmdir(directory)
    if check and proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-40:])
        raise RuntimeError(f"{' '.join(cmd)} failed (exit status {proc.returncode}):\n{tail}")
    return Result(proc.stdout, wall, peak, cpu, proc.returncode, cmd)


def _run_streamed(cmd, workdir, env, timeout, progress):
    """subprocess.run for :func:`run_lmp`, passing each output line to ``progress``."""
    lines = []
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          cwd=workdir, env=env, bufsize=1) as proc:
        # a timer, not a timeout of the read: the read blocks until LAMMPS writes a line
        timer = None
        if timeout is not None:
            timer = threading.Timer(timeout, proc.kill)
            timer.start()
        try:
            for line in proc.stdout:
                lines.append(line)
                progress(line.rstrip("\n"))
            returncode = proc.wait()
        finally:
            if timer is not None:
                expired = not timer.is_alive()
                timer.cancel()
        if timer is not None and expired and returncode != 0:
            raise subprocess.TimeoutExpired(cmd, timeout, output="".join(lines))
    return subprocess.CompletedProcess(cmd, returncode, "".join(lines))


_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms")


def loop_time(output: str, index: int = 0) -> Tuple[float, int, int]:
    """(loop seconds, steps, atoms) of one run of a LAMMPS output.

    Parameters
    ----------
    output : str
        LAMMPS screen output.
    index : int, optional
        Which run (default: the first, the main run of the examples; -1: the last).

    Returns
    -------
    tuple of (float, int, int)
    """
    loops = _LOOP.findall(output)
    if not loops:
        raise ValueError("no 'Loop time' line in the LAMMPS output")
    seconds, steps, atoms = loops[index]
    return float(seconds), int(steps), int(atoms)


def loop_times(output: str) -> List[Tuple[float, int, int]]:
    """(loop seconds, steps, atoms) of every run of a LAMMPS output or log, in order.

    An input often ends with ``run 0`` to evaluate its results; its zero-step loop is
    in the list too, so that the sums over the list are the cost of the whole input.

    Parameters
    ----------
    output : str
        LAMMPS screen output or log file text.

    Returns
    -------
    list of tuple of (float, int, int)
        Empty if the output has no ``Loop time`` line (a run that failed before its
        first ``run``).
    """
    return [(float(s), int(n), int(a)) for s, n, a in _LOOP.findall(output)]


def section_time(output: str, section: str, index: int = 0) -> float:
    """Seconds of one section (``Pair``, ``Neigh`` ...) of the timing breakdown of a run.

    Parameters
    ----------
    output : str
        LAMMPS screen output.
    section : str
        Section name of the MPI task timing breakdown.
    index : int, optional
        Which run (default: the first).

    Returns
    -------
    float
        The average time over the ranks.
    """
    values = re.findall(rf"^{re.escape(section)}\s+\|\s+([0-9.eE+-]+)\s+\|\s+([0-9.eE+-]+)",
                        output, re.M)
    if not values:
        raise ValueError(f"no '{section}' line in the timing breakdown of the LAMMPS output")
    return float(values[index][1])


def print_values(output: str, tag: str) -> Dict[str, float]:
    """The ``NAME VALUE`` pairs of the last line that starts with ``tag`` (the result
    lines of the examples: ``TAYLOR length_mm 23.1 ...``), as floats.

    Parameters
    ----------
    output : str
        LAMMPS screen output.
    tag : str
        First word of the line.

    Returns
    -------
    dict
    """
    lines = [line for line in output.splitlines() if line.startswith(tag + " ")]
    if not lines:
        raise ValueError(f"no '{tag}' line in the LAMMPS output")
    words = lines[-1].split()
    return dict(zip(words[1::2], map(float, words[2::2])))


if __name__ == "__main__":
    sys.exit(main())
