"""Convergence study of any scene: Richardson extrapolation and the grid convergence index.

How far is an answer from the converged one, and what would a finer run cost? The
engineering answer (Roache 1994, J. Fluids Eng. 116, 405; Roache 1998; the procedure
with worked examples of Celik et al. 2008, J. Fluids Eng. 130, 078001; ASME V&V 20) is to
run three or more resolutions, observe the order of convergence, extrapolate to zero
spacing and report the grid convergence index (GCI) as the error band. This module does
that for SPH-EXLO inputs, in two parts:

* the analysis (:func:`analyze`, :func:`observed_order`, :func:`fit_cost`), pure
  functions of the (spacing, value) pairs, which need no LAMMPS;
* the runner (:func:`run_series`, :func:`from_logs`, :func:`study`), which runs one input
  at each value of an index variable (``-var refine 1``, ``2``, ``4``) one after the
  other through :func:`sphexlo.launch.run_lmp`, records CPU time, particles and steps,
  and extracts the metrics from the output, the log or the final dump.

The module is callable, ``sphexlo.converge(...)`` is :func:`study`::

    import sphexlo
    result = sphexlo.converge("examples/taylor-rz/in.taylor-rz", vary=("refine", [2, 4, 8]),
                              metrics=["TAYLOR:footprint_mm"], target="1%")
    print("\\n".join(result.table()))

On the command line: ``sphexlo converge INPUT --vary refine 2 4 8``.

The spacing h of a run comes from the value v of the varied variable through a rule
(:func:`spacing_rule`): ``inverse`` (h = 1/v, for counts such as ``refine``, ``across``
or ``layers``: particles per length), ``direct`` (h = v, for a spacing such as ``dx``) or
an expression of ``v``. Only the ratios of the spacings enter the analysis, so the unit
of h does not matter.
"""

from __future__ import annotations

import csv
import importlib
import importlib.util
import inspect
import math
import os
import re
import sys
import time
import types
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple, Union

from . import launch, logs

#: Safety factor of the GCI with three or more resolutions (observed order)
FS_OBSERVED = 1.25
#: Safety factor of the GCI with two resolutions (assumed order)
FS_ASSUMED = 3.0
#: Order assumed with two resolutions and the reference of the plausibility warning.
#: The SPH-EXLO scheme is of first order in h where it matters for impacts: the
#: artificial viscosity is proportional to h, shocks are spread over a few h and the
#: kernel sums are truncated at free surfaces; smooth elastic fields can converge faster.
FORMAL_ORDER = 1.0
#: Celik et al. recommend refinement ratios above this
MIN_RATIO = 1.3
#: A relative change between the two finest runs below this is named as small in the
#: warnings of a divergent or oscillatory sequence (0.1 %)
SMALL_CHANGE = 1.0e-3

Number = Union[int, float]


class ConvergenceError(ValueError):
    """Input that a convergence analysis cannot use (the message says why)."""


class MetricError(ValueError):
    """A metric that a run's output, log or dump does not give."""


# ---------------------------------------------------------------------------- analysis


def observed_order(r21: float, r32: float, e21: float, e32: float,
                   start: Optional[float] = None, tol: float = 1.0e-15,
                   max_iter: int = 1000) -> Tuple[float, int]:
    """Observed order p of three resolutions with the fixed-point iteration of Celik et al.
    (2008, eqs. 3a-c), valid for a refinement ratio that changes between the pairs.

    ``p = |ln|e32/e21| + q(p)| / ln r21`` with ``q(p) = ln((r21^p - s)/(r32^p - s))`` and
    ``s = sign(e32/e21)``. With a constant ratio q = 0 and the first step is exact. The
    iteration contracts when r32 < r21^2; when it does not settle, the same equation is
    solved by bisection (it has one root for a converging sequence), so the answer does
    not depend on the spacings chosen.

    Parameters
    ----------
    r21, r32 : float
        Refinement ratios h2/h1 and h3/h2 (> 1; 1 is the finest resolution).
    e21, e32 : float
        Differences phi2 - phi1 and phi3 - phi2 (both non-zero).
    start : float, optional
        First guess (default: the constant-ratio value ln|e32/e21| / ln r21).
    tol : float, optional
        Relative change of p at which the iteration stops.
    max_iter : int, optional
        Iterations before the bisection takes over.

    Returns
    -------
    tuple of (float, int)
        p and the number of fixed-point iterations (-1 if the bisection gave p).
    """
    if not (r21 > 1.0 and r32 > 1.0):
        raise ConvergenceError(f"refinement ratios must exceed 1 (r21 = {r21}, r32 = {r32})")
    if e21 == 0.0 or e32 == 0.0:
        raise ConvergenceError("the observed order needs two non-zero differences")
    s = 1.0 if e32 / e21 > 0.0 else -1.0
    log_ratio = math.log(abs(e32 / e21))
    ln21 = math.log(r21)

    def q(p: float) -> float:
        return math.log((r21**p - s) / (r32**p - s))

    p = abs(log_ratio) / ln21 if start is None else float(start)
    last_change = math.inf
    for k in range(1, max_iter + 1):
        try:
            new = abs(log_ratio + q(p)) / ln21
        except (ValueError, OverflowError, ZeroDivisionError):
            break
        change = abs(new - p)
        p = new
        if change <= tol * max(1.0, abs(p)):
            return p, k
        if change >= last_change and k > 50:
            break  # not contracting (r32 > r21^2) or stuck in the last bits
        last_change = change

    def f(p: float) -> float:
        return log_ratio + q(p) - p * ln21

    lo, hi = 1.0e-9, 1.0
    if f(lo) <= 0.0:
        raise ConvergenceError("no positive order: the sequence does not converge")
    while f(hi) > 0.0:
        hi *= 2.0
        if hi > 1.0e3:
            raise ConvergenceError("no finite order found for the sequence")
    for _ in range(300):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if f(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi), -1


def classify(r21: float, r32: float, e21: float, e32: float) -> str:
    """Kind of convergence of three resolutions from their two differences.

    With phi_i = phi0 + C h_i^p and p > 0 the ratio e32/e21 is
    ``r21^p (r32^p - 1)/(r21^p - 1)``, larger than ``ln r32 / ln r21`` (1 for a constant
    refinement ratio); with errors of alternating sign (oscillatory) ``|e32/e21|`` is
    ``r21^p (r32^p + 1)/(r21^p + 1) > 1``. Data outside these ranges do not converge. This is
    Celik et al.'s rule R = e21/e32 in (0, 1) monotone, (-1, 0) oscillatory, beyond
    divergent, written so that it also holds for a changing refinement ratio.

    Parameters
    ----------
    r21, r32 : float
        Refinement ratios h2/h1 and h3/h2.
    e21, e32 : float
        Differences phi2 - phi1 and phi3 - phi2.

    Returns
    -------
    str
        ``monotone``, ``oscillatory``, ``divergent`` or ``constant`` (both differences 0;
        a zero difference of the finest pair alone is ``constant`` too, a zero of the
        coarser pair alone ``divergent``).
    """
    if e21 == 0.0:
        return "constant"
    if e32 == 0.0:
        return "divergent"
    rho = e32 / e21
    if rho > 0.0:
        return "monotone" if rho > math.log(r32) / math.log(r21) else "divergent"
    return "oscillatory" if abs(rho) > 1.0 else "divergent"


@dataclass
class Analysis:
    """Richardson extrapolation and GCI of one quantity (Celik et al. 2008, steps 1-5).

    Index 1 is the finest resolution, 2 the next, 3 the next; relative errors are
    fractions (0.01 is 1 %).

    Attributes
    ----------
    spacing, values : tuple of float
        All resolutions, finest first.
    order : float
        Observed order p of the three finest (or the assumed one with two resolutions;
        NaN when it cannot be observed).
    order_observed : bool
        False with two resolutions: p is then ``assumed_order``.
    convergence : str
        ``monotone``, ``oscillatory``, ``divergent``, ``constant`` (no change with the
        spacing) or ``unclassified`` (two resolutions).
    extrapolated : float
        phi_ext^21 = (r21^p phi1 - phi2)/(r21^p - 1); NaN if divergent.
    approximate_error : float
        ``e_a^21 = |(phi1 - phi2)/phi1|``.
    extrapolated_error : float
        ``e_ext^21 = |(phi_ext - phi1)/phi_ext|``.
    gci_fine : float
        GCI_fine^21 = Fs e_a^21/(r21^p - 1), relative to phi1.
    gci_coarse : float or None
        GCI^32 of the next pair (three or more resolutions).
    asymptotic_ratio : float or None
        GCI^32/(r21^p GCI^21); close to 1 in the asymptotic range.
    safety_factor : float
        Fs: 1.25 with an observed order, 3 with an assumed one.
    ratios : tuple of float
        Refinement ratios h_(i+1)/h_i, finest pair first.
    orders : tuple of float
        Observed order of every consecutive triple, finest first (a trend of p with
        more than three resolutions).
    iterations : int
        Fixed-point iterations of the observed order (-1: bisection, 0: none).
    assumed_order : float
        The order assumed with two resolutions and used for the plausibility warning.
    warnings : list of str
        Plain-language reasons why the result should not be trusted as it is.
    """

    spacing: Tuple[float, ...]
    values: Tuple[float, ...]
    order: float
    order_observed: bool
    convergence: str
    extrapolated: float
    approximate_error: float
    extrapolated_error: float
    gci_fine: float
    gci_coarse: Optional[float]
    asymptotic_ratio: Optional[float]
    safety_factor: float
    ratios: Tuple[float, ...]
    orders: Tuple[float, ...] = ()
    iterations: int = 0
    assumed_order: float = FORMAL_ORDER
    warnings: List[str] = field(default_factory=list)

    @property
    def valid(self) -> bool:
        """Whether the extrapolation is valid: monotone convergence at an observed order,
        or two resolutions at the assumed order (with its larger safety factor)."""
        if self.convergence == "monotone":
            return math.isfinite(self.extrapolated)
        return self.convergence == "unclassified" and math.isfinite(self.extrapolated)

    @property
    def band(self) -> Tuple[float, float]:
        """(low, high): the finest value plus and minus its GCI, the error band."""
        u = self.gci_fine * abs(self.values[0])
        return self.values[0] - u, self.values[0] + u

    def spacing_for(self, gci: float) -> float:
        """Spacing at which GCI_fine would reach ``gci`` (a fraction), from GCI ~ h^p.

        Parameters
        ----------
        gci : float
            Requested GCI, e.g. 0.01 for 1 %.

        Returns
        -------
        float
            The spacing, in the unit of :attr:`spacing`; NaN when the order or the GCI is
            not finite and positive (no estimate possible). A band already met gives a
            spacing at or above the finest one.
        """
        p, g = self.order, self.gci_fine
        if not (gci > 0.0 and math.isfinite(p) and p > 0.0 and math.isfinite(g)):
            return math.nan
        if g == 0.0:
            return math.inf
        return self.spacing[0] * (gci / g) ** (1.0 / p)


def _check_series(spacing: Sequence[Number], values: Sequence[Number]) -> Tuple[list, list]:
    """Spacings and values finest first, after the checks every analysis needs."""
    h = [float(x) for x in spacing]
    phi = [float(x) for x in values]
    if len(h) != len(phi):
        raise ConvergenceError(f"{len(h)} spacings but {len(phi)} values")
    if len(h) < 2:
        raise ConvergenceError(f"a convergence study needs at least two resolutions, got "
                               f"{len(h)}")
    for name, seq in (("spacing", h), ("value", phi)):
        bad = [x for x in seq if not math.isfinite(x)]
        if bad:
            raise ConvergenceError(f"every {name} must be a finite number (got {bad[0]})")
    if any(x <= 0.0 for x in h):
        raise ConvergenceError(f"spacings must be positive (got {h})")
    steps = [b - a for a, b in zip(h, h[1:])]
    if not (all(d > 0.0 for d in steps) or all(d < 0.0 for d in steps)):
        raise ConvergenceError(f"the spacings must be strictly monotone, finest to coarsest "
                               f"or the reverse, each once (got {h})")
    if steps[0] < 0.0:
        h.reverse()
        phi.reverse()
    return h, phi


def analyze(spacing: Sequence[Number], values: Sequence[Number],
            order: Optional[float] = None) -> Analysis:
    """Observed order, extrapolated value and GCI of one quantity at several resolutions.

    The procedure of Celik et al. (2008): with three or more resolutions the three finest
    give the observed order p (:func:`observed_order`), the extrapolated value, the
    relative errors and GCI_fine with the safety factor 1.25, and the asymptotic-range
    ratio; the kind of convergence is classified (:func:`classify`) and plain warnings
    say when the extrapolation is not valid. With two resolutions the order cannot be
    observed: p is ``order`` (the scheme's order, :data:`FORMAL_ORDER` by default) and the
    safety factor 3 (Roache).

    Parameters
    ----------
    spacing : sequence of float
        Spacing h of each resolution (any unit, strictly monotone in either order).
    values : sequence of float
        The quantity at each resolution, in the order of ``spacing``.
    order : float, optional
        Order assumed with two resolutions, and the order the observed one is compared
        with (default :data:`FORMAL_ORDER`).

    Returns
    -------
    Analysis

    Raises
    ------
    ConvergenceError
        Fewer than two resolutions, spacings that are not strictly monotone or not
        positive, values that are not finite.
    """
    h, phi = _check_series(spacing, values)
    formal = FORMAL_ORDER if order is None else float(order)
    if not (math.isfinite(formal) and formal > 0.0):
        raise ConvergenceError(f"the assumed order must be positive, got {order}")
    ratios = tuple(b / a for a, b in zip(h, h[1:]))
    notes: List[str] = []
    small = [f"{r:.3g}" for r in ratios[:2] if r < MIN_RATIO]
    if small:
        notes.append(f"refinement ratio {', '.join(small)} below {MIN_RATIO}: the differences "
                     "between resolutions are small against other errors (Celik et al. "
                     "recommend more than 1.3)")
    r21 = ratios[0]
    e21 = phi[1] - phi[0]
    e_a = abs(e21 / phi[0]) if phi[0] != 0.0 else math.inf

    def extrapolate(p: float, fs: float) -> Tuple[float, float, float]:
        rp = r21**p
        ext = (rp * phi[0] - phi[1]) / (rp - 1.0)
        e_ext = abs((ext - phi[0]) / ext) if ext != 0.0 else math.inf
        return ext, e_ext, fs * e_a / (rp - 1.0)

    if len(h) == 2:
        ext, e_ext, gci = extrapolate(formal, FS_ASSUMED)
        notes.insert(0, f"two resolutions: the order is assumed, p = {formal:g} (the scheme's "
                     "order; set it with order= or --order), not observed, and the GCI "
                     f"uses the safety factor {FS_ASSUMED:g}; add a third resolution to "
                     "observe p")
        return Analysis(tuple(h), tuple(phi), formal, False, "unclassified", ext, e_a, e_ext,
                        gci, None, None, FS_ASSUMED, ratios, (), 0, formal, notes)

    orders = []
    for k in range(len(h) - 2):
        a, b = phi[k + 1] - phi[k], phi[k + 2] - phi[k + 1]
        if classify(ratios[k], ratios[k + 1], a, b) in ("monotone", "oscillatory"):
            orders.append(observed_order(ratios[k], ratios[k + 1], a, b)[0])
        else:
            orders.append(math.nan)
    r32 = ratios[1]
    e32 = phi[2] - phi[1]
    kind = classify(r21, r32, e21, e32)
    nan = math.nan
    if kind == "constant":
        if e32 == 0.0:
            notes.insert(0, "the three finest values are equal: the metric does not change "
                         "with the resolution here (or the output rounds the change away); "
                         "no order can be observed, the band is zero")
        else:
            notes.insert(0, "the two finest values are equal: no order can be observed; the "
                         "band is zero, which may be an accident of the output's digits")
        return Analysis(tuple(h), tuple(phi), nan, True, kind, phi[0], 0.0, 0.0, 0.0, None,
                        None, FS_OBSERVED, ratios, tuple(orders), 0, formal, notes)
    if kind == "divergent":
        how = "oscillate with a growing amplitude" if e32 / e21 < 0.0 else "do not shrink"
        notes.insert(0, f"divergent: the differences between resolutions {how} as the "
                     "spacing falls; there is no extrapolated value and no GCI (refine "
                     "further, or check that the metric is resolved at these spacings)")
        if e_a < SMALL_CHANGE:
            notes.append(f"the changes are small ({100.0 * e_a:.2g} % of the value between "
                         "the two finest): at that level time-step, round-off or the "
                         "printed digits can decide their sign, so the metric may be "
                         "converged to about that much although no order can be observed")
        return Analysis(tuple(h), tuple(phi), nan, True, kind, nan, e_a, nan, nan, None, None,
                        FS_OBSERVED, ratios, tuple(orders), 0, formal, notes)

    p, iterations = observed_order(r21, r32, e21, e32)
    ext, e_ext, gci = extrapolate(p, FS_OBSERVED)
    e_a32 = abs(e32 / phi[1]) if phi[1] != 0.0 else math.inf
    gci32 = FS_OBSERVED * e_a32 / (r32**p - 1.0)
    ratio = gci32 / (r21**p * gci) if gci > 0.0 else nan
    if kind == "oscillatory":
        notes.insert(0, "oscillatory: the values alternate about the limit; Richardson "
                     "extrapolation assumes an error of one sign, so the extrapolated "
                     "value is not valid and the GCI band is indicative only")
        if e_a < SMALL_CHANGE:
            notes.append(f"the changes are small ({100.0 * e_a:.2g} % of the value between "
                         "the two finest): at that level time-step, round-off or the "
                         "printed digits can decide their sign")
    if p < 0.5 * formal or p > 2.5 * formal:
        notes.append(f"observed order p = {p:.3g} is far from the scheme's order "
                     f"{formal:g}: the runs are probably not in the asymptotic range, so the "
                     "extrapolation is uncertain (add a finer resolution)")
    if math.isfinite(ratio) and abs(ratio - 1.0) > 0.1:
        notes.append(f"asymptotic-range ratio {ratio:.3g} (1 in the asymptotic range): the "
                     "GCI band is indicative only")
    return Analysis(tuple(h), tuple(phi), p, True, kind, ext, e_a, e_ext, gci, gci32, ratio,
                    FS_OBSERVED, ratios, tuple(orders), iterations, formal, notes)


@dataclass
class CostFit:
    """CPU time against particles, CPU = a N^b, and particles against spacing, N = c h^-d,
    both least-squares lines in log-log.

    Attributes
    ----------
    a, b : float
        CPU seconds = a N^b.
    c, d : float
        N = c h^-d (d is the dimension of the particle lattice when the domain is fixed).
    """

    a: float
    b: float
    c: float
    d: float

    def cpu(self, particles: float) -> float:
        """CPU seconds predicted for ``particles`` particles."""
        return self.a * particles**self.b

    def particles(self, spacing: float) -> float:
        """Particles predicted at ``spacing`` (the unit of the study's spacings)."""
        return self.c * spacing ** (-self.d)


def fit_cost(spacing: Sequence[float], particles: Sequence[float],
             cpu: Sequence[float]) -> Optional[CostFit]:
    """Least-squares fits of log CPU against log N and of log N against log h.

    Parameters
    ----------
    spacing, particles, cpu : sequence of float
        One entry per successful run. Runs whose CPU time or particle count is unknown
        or not positive should be left out.

    Returns
    -------
    CostFit or None
        None with fewer than two runs of different particle counts.
    """
    import numpy as np

    h = np.asarray(spacing, dtype=float)
    n = np.asarray(particles, dtype=float)
    t = np.asarray(cpu, dtype=float)
    keep = (h > 0) & (n > 0) & (t > 0) & np.isfinite(t)
    h, n, t = h[keep], n[keep], t[keep]
    if len(np.unique(n)) < 2:
        return None
    b, log_a = np.polyfit(np.log(n), np.log(t), 1)
    slope, log_c = np.polyfit(np.log(h), np.log(n), 1)
    return CostFit(float(math.exp(log_a)), float(b), float(math.exp(log_c)), float(-slope))


def parse_fraction(text: Union[str, float]) -> float:
    """A relative error given as ``1%``, ``0.5 %`` or ``0.01`` as a fraction.

    Parameters
    ----------
    text : str or float

    Returns
    -------
    float

    Raises
    ------
    ConvergenceError
        If it is not a positive number below 100 %.
    """
    if isinstance(text, (int, float)):
        value = float(text)
    else:
        s = str(text).strip()
        try:
            value = float(s[:-1]) / 100.0 if s.endswith("%") else float(s)
        except ValueError:
            raise ConvergenceError(f"target {text!r}: give a relative error such as 1% or "
                                   "0.01") from None
    if not (0.0 < value < 1.0):
        raise ConvergenceError(f"target {text!r}: the relative error must lie between 0 and "
                               "100 %")
    return value


# ---------------------------------------------------------------------------- spacing


def spacing_rule(rule: Optional[str], variable: Optional[str] = None
                 ) -> Tuple[str, Callable[[float], float], Optional[Callable[[float], float]]]:
    """How the spacing follows from the value of the varied variable.

    Parameters
    ----------
    rule : str or None
        ``inverse`` (h = 1/v: particles per length such as ``refine``, ``across``,
        ``layers``), ``direct`` (h = v: a spacing such as ``dx``), or an expression of
        ``v`` with the functions of :mod:`math`, e.g. ``3.2e-3/v``. None: ``direct``
        for variables named ``dx``, ``spacing`` or ``h``, else ``inverse``.
    variable : str, optional
        Name of the varied variable (for the default).

    Returns
    -------
    tuple
        (description, h(v), v(h) or None when the expression cannot be inverted in
        closed form).
    """
    if rule is None:
        rule = "direct" if (variable or "").lower() in ("dx", "spacing", "h", "delta") \
            else "inverse"
    name = variable or "v"
    if rule == "inverse":
        return f"spacing ~ 1/{name}", lambda v: 1.0 / v, lambda h: 1.0 / h
    if rule == "direct":
        return f"spacing = {name}", lambda v: float(v), lambda h: float(h)
    return f"spacing = {rule} with v = {name}", expression(rule, "spacing rule"), None


def expression(text: str, what: str = "expression") -> Callable[[float], float]:
    """A function of ``v`` from an arithmetic expression with the functions of :mod:`math`
    (``3.2e-3/v``, ``67*v``). Nothing else is reachable from it: it only computes numbers.

    Raises
    ------
    ConvergenceError
        If the text is not such an expression.
    """
    namespace = {k: getattr(math, k) for k in dir(math) if not k.startswith("_")}
    try:
        code = compile(text, f"<{what}>", "eval")
    except SyntaxError as err:
        raise ConvergenceError(f"{what} {text!r}: not an expression of v ({err.msg})") \
            from None
    unknown = [n for n in code.co_names if n != "v" and n not in namespace]
    if unknown:
        raise ConvergenceError(f"{what} {text!r}: unknown name {unknown[0]!r} (use v for the "
                               "varied variable's value and functions of math)")

    def f(v: float) -> float:
        return float(eval(code, {"__builtins__": {}}, dict(namespace, v=float(v))))

    return f


# ---------------------------------------------------------------------------- metrics


@dataclass(frozen=True)
class Metric:
    """One quantity to extract from every run.

    Attributes
    ----------
    name : str
        Label of the metric in tables and plots.
    kind : str
        ``line`` (a word of a printed line), ``thermo`` (a thermo column of the last
        thermo row of the log) or ``py`` (a Python function of the final dump).
    key : str
        The line's first word, the thermo column, or the module (name or ``.py`` file).
    word : str
        The word after which the value follows, or the function name.
    """

    name: str
    kind: str
    key: str
    word: str

    @property
    def spec(self) -> str:
        """The SPEC string of the metric."""
        if self.kind == "thermo":
            return f"thermo:{self.key}"
        if self.kind == "py":
            return f"py:{self.key}:{self.word}"
        return f"{self.key}:{self.word}"


def parse_metric(text: str) -> Metric:
    """A metric from ``[NAME=]SPEC``.

    SPEC is ``PREFIX:word`` (the number after ``word`` on the last line that starts with
    ``PREFIX``, e.g. ``TAYLOR:footprint_mm`` of ``TAYLOR length_mm 23.3 footprint_mm
    17.4 ...``), ``thermo:COLUMN`` (the column of the last thermo row, by its header
    name, e.g. ``thermo:v_length``) or ``py:MODULE:FUNCTION`` (a function of an
    importable module or of a ``.py`` file, called with the path of the final dump, and
    with the run's ``-var`` values as a dict of strings as a second argument if it takes
    two; it returns a number).

    Parameters
    ----------
    text : str

    Returns
    -------
    Metric

    Raises
    ------
    ConvergenceError
        If the text is not of that form.
    """
    name, spec = (text.split("=", 1) if "=" in text else (None, text))
    spec = spec.strip()
    if spec.startswith("thermo:"):
        column = spec[len("thermo:"):]
        if not column:
            raise ConvergenceError(f"metric {text!r}: give the thermo column, thermo:COLUMN")
        return Metric(name or column, "thermo", column, "")
    if spec.startswith("py:"):
        rest = spec[len("py:"):]
        if ":" not in rest or not all(rest.rsplit(":", 1)):
            raise ConvergenceError(f"metric {text!r}: give py:MODULE:FUNCTION")
        module, function = rest.rsplit(":", 1)
        return Metric(name or function, "py", module, function)
    if spec.count(":") != 1 or not all(spec.split(":")):
        raise ConvergenceError(f"metric {text!r}: a SPEC is PREFIX:word (a printed line such as "
                               "TAYLOR:footprint_mm), thermo:COLUMN or py:MODULE:FUNCTION")
    prefix, word = spec.split(":")
    return Metric(name or word, "line", prefix, word)


def line_value(output: str, prefix: str, word: str) -> float:
    """The number after ``word`` on the last line of ``output`` that starts with ``prefix``.

    Unlike :func:`sphexlo.launch.print_values`, which reads a whole line of name-value
    pairs, this takes one value and accepts lines with other words in them.

    Raises
    ------
    MetricError
        No such line, no such word on it, or no number after it.
    """
    lines = [line.split() for line in output.splitlines()]
    lines = [w for w in lines if w and w[0] == prefix]
    if not lines:
        raise MetricError(f"no line starting with {prefix!r} in the output")
    words = lines[-1]
    if word not in words[1:]:
        have = " ".join(w for w in words[1:] if not _is_number(w))
        raise MetricError(f"the {prefix} line has no word {word!r} (it has: {have})")
    k = len(words) - 1 - words[::-1].index(word)
    if k + 1 >= len(words) or not _is_number(words[k + 1]):
        raise MetricError(f"no number after {word!r} on the {prefix} line")
    return float(words[k + 1])


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


_MODULES: Dict[Tuple[str, float], types.ModuleType] = {}


def _load_function(module: str, function: str, search: Sequence[str]) -> Callable:
    # a module file of the input's folder is loaded from that file under a name of its
    # own: the examples' helpers are all called run.py, and sys.modules would hand the
    # first one loaded to every later study of the process
    local = [os.path.join(d, module + ".py") for d in search if "." not in module]
    local = [p for p in local if os.path.isfile(p)]
    if module.endswith(".py") or local:
        candidates = local or [module] + [os.path.join(d, module) for d in search]
        path = next((c for c in candidates if os.path.isfile(c)), None)
        if path is None:
            raise MetricError(f"py metric: no file {module}")
        key = (os.path.abspath(path), os.path.getmtime(path))
        mod = _MODULES.get(key)
        if mod is None:
            spec = importlib.util.spec_from_file_location(
                "sphexlo_metric_" + re.sub(r"\W", "_", key[0]), path)
            if spec is None or spec.loader is None:
                raise MetricError(f"py metric: cannot load {path}")
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            _MODULES[key] = mod
    else:
        added = [d for d in search if d not in sys.path]
        sys.path[:0] = added
        try:
            mod = importlib.import_module(module)
        except ImportError as err:
            raise MetricError(f"py metric: cannot import {module} ({err})") from None
        finally:
            for d in added:
                sys.path.remove(d)
    fn = getattr(mod, function, None)
    if not callable(fn):
        raise MetricError(f"py metric: {module} has no function {function}")
    return fn


def extract(metric: Metric, output: str, log: Optional[str] = None, dump: Optional[str] = None,
            search: Sequence[str] = (), variables: Optional[Dict[str, str]] = None) -> float:
    """The value of a metric in one run.

    Parameters
    ----------
    metric : Metric
    output : str
        Screen output (or log text) of the run.
    log : str, optional
        Log file of the run (for ``thermo`` metrics).
    dump : str, optional
        Final dump of the run (for ``py`` metrics).
    search : sequence of str, optional
        Directories where the module of a ``py`` metric is looked for first.
    variables : dict, optional
        The run's ``-var`` values, the second argument of a ``py`` function that takes
        two (the spacing it needs, for example).

    Returns
    -------
    float

    Raises
    ------
    MetricError
        If the run does not give the metric; the message says what it has instead.
    """
    if metric.kind == "line":
        return line_value(output, metric.key, metric.word)
    if metric.kind == "thermo":
        if not log or not os.path.isfile(log):
            raise MetricError("no log file to read the thermo output from")
        try:
            thermo = logs.read_log(log)
        except Exception as err:  # the log reader's own errors: no thermo output
            raise MetricError(f"no thermo output in {log} ({err})") from None
        if metric.key not in thermo:
            raise MetricError(f"no thermo column {metric.key!r} (columns: {' '.join(thermo)})")
        column = thermo[metric.key]
        if len(column) == 0:
            raise MetricError(f"the thermo column {metric.key!r} has no rows")
        return float(column[-1])
    if not dump or not os.path.isfile(dump):
        raise MetricError(f"no final dump for py:{metric.key}:{metric.word} "
                          f"({dump or 'the input has no dump variable; give dump_var'})")
    fn = _load_function(metric.key, metric.word, search)
    try:
        takes_two = len([p for p in inspect.signature(fn).parameters.values()
                         if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]) >= 2
    except (TypeError, ValueError):
        takes_two = False
    value = fn(dump, dict(variables or {})) if takes_two else fn(dump)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise MetricError(f"py:{metric.key}:{metric.word} returned {value!r}, not a number") \
            from None


DEFAULT_METRICS = ("TAYLOR:length_mm", "TAYLOR:footprint_mm", "TAYLOR:diameter_mm")


def default_metrics(output: str) -> List[Metric]:
    """The metrics taken when none are given: the final length and the footprint (or
    impact-face diameter) of the ``TAYLOR`` line that the Taylor examples print.

    Returns
    -------
    list of Metric
        Empty if the output has no such words.
    """
    found = []
    for spec in DEFAULT_METRICS:
        metric = parse_metric(spec)
        try:
            line_value(output, metric.key, metric.word)
        except MetricError:
            continue
        found.append(metric)
    return found


# ---------------------------------------------------------------------------- runs


@dataclass
class Run:
    """One resolution of a study.

    Attributes
    ----------
    label : str
        ``NAME=VALUE`` of the varied variable, or the log's file name.
    value : str or None
        The value of the varied variable as given.
    spacing : float
        Spacing of the run (unit of the spacing rule).
    ok : bool
        Whether LAMMPS finished without an error.
    error : str
        Why the run failed (the LAMMPS ERROR line or the exit status), else "".
    particles, steps : int or None
        Atoms of the last run of the input and the steps of all its runs.
    cpu : float or None
        CPU seconds (user + system of all processes, measured with GNU time; from a log:
        loop time x processes x the CPU use LAMMPS reports).
    wall : float or None
        Wall-clock seconds.
    lattice : float or None
        The first lattice spacing that LAMMPS printed (input units).
    log, dump : str or None
        Log file and final dump of the run.
    output : str
        Screen output or log text.
    values : dict
        Metric name to value.
    missing : dict
        Metric name to the reason it was not found.
    variables : dict
        The ``-var`` values of the run (the varied one included).
    """

    label: str
    value: Optional[str]
    spacing: float
    ok: bool
    error: str = ""
    particles: Optional[int] = None
    steps: Optional[int] = None
    cpu: Optional[float] = None
    wall: Optional[float] = None
    lattice: Optional[float] = None
    log: Optional[str] = None
    dump: Optional[str] = None
    output: str = ""
    values: Dict[str, float] = field(default_factory=dict)
    missing: Dict[str, str] = field(default_factory=dict)
    variables: Dict[str, str] = field(default_factory=dict)


_LATTICE = re.compile(r"Lattice spacing in x,y,z = ([0-9.eE+-]+)")
_CPU_USE = re.compile(r"([0-9.]+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads")


def _error_line(output: str) -> str:
    errors = [line.strip() for line in output.splitlines() if line.startswith("ERROR")]
    return errors[-1] if errors else ""


def _fill_from_output(run: Run) -> None:
    """Particles, steps, loop-based CPU time and lattice spacing from the run's text."""
    loops = launch.loop_times(run.output)
    if loops:
        run.particles = loops[-1][2]
        run.steps = sum(n for _, n, _ in loops)
    uses = _CPU_USE.findall(run.output)
    if run.cpu is None and loops:
        cpu = 0.0
        for k, (seconds, _, _) in enumerate(loops):
            use, tasks, threads = uses[k] if k < len(uses) else ("100", "1", "1")
            cpu += seconds * int(tasks) * int(threads) * float(use) / 100.0
        run.cpu = cpu
    m = _LATTICE.search(run.output)
    if m:
        run.lattice = float(m.group(1))


def _has_index_variable(text: str, name: str) -> bool:
    return re.search(rf"^[ \t]*variable[ \t]+{re.escape(name)}[ \t]+index[ \t]", text,
                     re.MULTILINE) is not None


def _status_writer(stream=None) -> Callable[..., None]:
    stream = stream if stream is not None else sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()

    def write(text: str, final: bool = False) -> None:
        if tty:
            stream.write("\r\033[K" + text + ("\n" if final else ""))
        elif final:
            stream.write(text + "\n")
        stream.flush()

    return write


def run_series(input_file: str, variable: str, values: Sequence[Union[str, Number]],
               variables: Optional[Dict[str, str]] = None, nprocs: int = 1,
               spacing_from: Optional[str] = None, output: Optional[str] = None,
               dump_var: str = "dumpfile", progress: Union[bool, Callable] = True,
               timeout: Optional[float] = None, plugin: Optional[str] = None,
               linked: Optional[Dict[str, str]] = None) -> List[Run]:
    """Run an input once per value of an index variable, one run after the other.

    Each run is ``lmp -in INPUT -var VARIABLE VALUE -var NAME VALUE ...`` through
    :func:`sphexlo.launch.run_lmp`, started in the input's folder (so that its relative
    paths hold), with its log ``log.VARIABLE-VALUE`` and, if the input has the index
    variable ``dump_var``, its final dump ``dump.VARIABLE-VALUE`` in ``output``. CPU time
    is measured with GNU time when ``/usr/bin/time`` exists. A run that fails is kept,
    with its error, and the next one starts.

    Parameters
    ----------
    input_file : str
        LAMMPS input script.
    variable : str
        The index variable that sets the resolution (``refine``, ``across``, ``dx``).
    values : sequence
        Its values, coarsest to finest or the reverse.
    variables : dict, optional
        Further ``-var NAME VALUE`` of every run.
    nprocs : int, optional
        MPI processes of each run.
    spacing_from : str, optional
        Spacing rule, see :func:`spacing_rule`.
    output : str, optional
        Folder of the logs and dumps (default ``converge-<input name>`` in the current
        folder); created if missing.
    dump_var : str, optional
        Index variable of the input that names its final dump.
    progress : bool or callable, optional
        True: a status line on stderr (run, step, wall time); a callable gets
        ``(run index, run count, label, output line)``; False: silent.
    timeout : float, optional
        Seconds after which one run is stopped (and counted as failed).
    plugin : str, optional
        A plugin build to load instead of the installed one.
    linked : dict, optional
        Further variables that follow the varied one, ``{NAME: expression of v}``
        (:func:`expression`), for inputs whose resolution is set by several variables
        (``{"nlen": "67*v/20", "dx": "7.6e-3/v"}`` with ``nwid`` varied).

    Returns
    -------
    list of Run
        In the order of ``values``; the metrics are not yet extracted.
    """
    input_file = os.path.abspath(input_file)
    if not os.path.isfile(input_file):
        raise ConvergenceError(f"input file {input_file} not found")
    values = [str(v) for v in values]
    describe, h_of, _ = spacing_rule(spacing_from, variable)
    spacings = []
    for v in values:
        try:
            spacings.append(h_of(float(v)))
        except (ValueError, ZeroDivisionError, ArithmeticError) as err:
            raise ConvergenceError(f"{variable} {v}: no spacing from it ({describe}: {err})") \
                from None
    try:
        _check_series(spacings, [0.0] * len(spacings))
    except ConvergenceError as err:
        raise ConvergenceError(f"{variable} {' '.join(values)}: {err}") from None
    links = {name: expression(text, f"linked variable {name}")
             for name, text in (linked or {}).items()}
    with open(input_file, errors="replace") as f:
        text = f.read()
    if not _has_index_variable(text, variable):
        raise ConvergenceError(f"{os.path.basename(input_file)} has no 'variable {variable} "
                               "index ...': -var would not change the resolution")
    output = os.path.abspath(output or f"converge-{os.path.basename(input_file)}")
    os.makedirs(output, exist_ok=True)
    with_dump = _has_index_variable(text, dump_var)
    measure = os.access("/usr/bin/time", os.X_OK)
    status = _status_writer() if progress is True else None
    runs = []
    for k, (v, h) in enumerate(zip(values, spacings)):
        label = f"{variable}={v}"
        tag = re.sub(r"[^\w.+-]", "_", f"{variable}-{v}")
        log = os.path.join(output, f"log.{tag}")
        dump = os.path.join(output, f"dump.{tag}") if with_dump else None
        run_vars = dict(variables or {})
        run_vars[variable] = v
        for name, link in links.items():
            run_vars[name] = repr(link(float(v)))
        if dump:
            run_vars[dump_var] = dump
        start = time.perf_counter()
        step = ["-"]

        def on_line(line: str, k=k, label=label, start=start, step=step) -> None:
            words = line.split()
            if words and words[0].isdigit():
                step[0] = words[0]
            if callable(progress) and progress is not True:
                progress(k, len(values), label, line)
            elif status is not None:
                status(f"converge [{k + 1}/{len(values)}] {label}: step {step[0]}, "
                       f"{time.perf_counter() - start:.0f} s")

        try:
            result = launch.run_lmp(input_file, run_vars, nprocs=nprocs, plugin=plugin,
                                    measure=measure, args=["-log", log], check=False,
                                    timeout=timeout, progress=on_line if progress else None)
            out, code, wall, cpu = result.output, result.returncode, result.wall, result.cpu
        except Exception as err:  # timeout, no binary: the run failed, the study goes on
            out, code, wall, cpu = str(err), -1, time.perf_counter() - start, None
        run = Run(label, v, h, code == 0, output=out, wall=wall, cpu=cpu,
                  log=log if os.path.isfile(log) else None,
                  dump=dump if dump and os.path.isfile(dump) else None,
                  variables={k: str(x) for k, x in run_vars.items()})
        if not run.ok:
            run.error = _error_line(out) or f"exit status {code}" + (
                f": {out.strip().splitlines()[-1]}" if out.strip() else "")
        _fill_from_output(run)
        if status is not None:
            state = "ok" if run.ok else f"FAILED ({run.error})"
            status(f"converge [{k + 1}/{len(values)}] {label}: {state}, {run.particles or '-'} "
                   f"particles, {run.steps or '-'} steps, {wall:.1f} s", final=True)
        runs.append(run)
    return runs


def _dump_of_log(text: str, directory: str) -> Optional[str]:
    """The last dump file named by a dump or write_dump command of a log's echo."""
    found = None
    for line in text.splitlines():
        words = line.split()
        if len(words) >= 5 and words[0] == "write_dump":
            found = words[3]
        elif len(words) >= 6 and words[0] == "dump":
            found = words[5]
    if found is None or "$" in found:
        return None
    for path in (found, os.path.join(directory, found)):
        if os.path.isfile(path):
            return path
    return None


def from_logs(paths: Sequence[str], spacing: Optional[Sequence[float]] = None,
              variable: Optional[str] = None, values: Optional[Sequence[str]] = None,
              spacing_from: Optional[str] = None) -> List[Run]:
    """Runs that are already done, from their LAMMPS log files.

    The spacing of each log is, in this order: ``spacing`` (one per log), the spacing
    rule applied to ``values`` of ``variable`` (one per log), or the first lattice
    spacing that LAMMPS printed in the log (``Lattice spacing in x,y,z = ...``).
    Particles and steps come from the ``Loop time`` lines, the CPU time from the loop
    times and the CPU use that LAMMPS reports; the final dump (for ``py`` metrics) is the
    last file of a ``dump``/``write_dump`` command of the log, if it still exists.

    Parameters
    ----------
    paths : sequence of str
        Log files, one per resolution.
    spacing : sequence of float, optional
    variable : str, optional
    values : sequence of str, optional
    spacing_from : str, optional

    Returns
    -------
    list of Run
    """
    if spacing is not None and len(spacing) != len(paths):
        raise ConvergenceError(f"{len(paths)} logs but {len(spacing)} spacings")
    if values is not None and len(values) != len(paths):
        raise ConvergenceError(f"{len(paths)} logs but {len(values)} values of {variable}")
    runs = []
    for k, path in enumerate(paths):
        if not os.path.isfile(path):
            raise ConvergenceError(f"log file {path} not found")
        with open(path, errors="replace") as f:
            text = f.read()
        value = str(values[k]) if values is not None else None
        label = f"{variable}={value}" if value is not None and variable else os.path.basename(path)
        run = Run(label, value, math.nan, True, output=text, log=path,
                  dump=_dump_of_log(text, os.path.dirname(os.path.abspath(path))),
                  variables={variable: value} if variable and value is not None else {})
        run.error = _error_line(text)
        run.ok = not run.error and bool(launch.loop_times(text))
        if not run.ok and not run.error:
            run.error = "the log has no finished run (no 'Loop time' line)"
        _fill_from_output(run)
        if spacing is not None:
            run.spacing = float(spacing[k])
        elif value is not None:
            run.spacing = spacing_rule(spacing_from, variable)[1](float(value))
        elif run.lattice is not None:
            run.spacing = run.lattice
        else:
            raise ConvergenceError(f"{path}: no lattice spacing in the log; give the spacings "
                                   "(--spacing) or the varied values (--vary NAME V1 V2 ...)")
        runs.append(run)
    return runs


# ---------------------------------------------------------------------------- study


@dataclass
class Study:
    """A convergence study: its runs, the analysis of each metric and the cost fit.

    Attributes
    ----------
    runs : list of Run
    metrics : list of Metric
    analyses : dict
        Metric name to :class:`Analysis` (the metrics that could be analysed).
    errors : dict
        Metric name to the reason it could not be analysed.
    cost : CostFit or None
    target : float or None
        Requested GCI (fraction).
    variable : str or None
        The varied variable.
    rule : str
        Description of the spacing rule.
    inverse : callable or None
        Variable value for a spacing (None if the rule has no closed-form inverse).
    title : str
    """

    runs: List[Run]
    metrics: List[Metric]
    analyses: Dict[str, Analysis]
    errors: Dict[str, str]
    cost: Optional[CostFit]
    target: Optional[float]
    variable: Optional[str]
    rule: str
    inverse: Optional[Callable[[float], float]] = None
    title: str = ""

    @property
    def failed(self) -> List[Run]:
        """The runs that failed."""
        return [r for r in self.runs if not r.ok]

    def estimate(self, name: str) -> Optional[Dict[str, float]]:
        """Resolution and cost at which a metric's GCI would reach the target.

        Returns
        -------
        dict or None
            ``spacing``, ``value`` (of the varied variable; NaN without a closed-form
            inverse of the rule), ``particles`` and ``cpu`` (NaN without a cost fit);
            None without a target or without a finite order.
        """
        a = self.analyses.get(name)
        if a is None or self.target is None:
            return None
        h = a.spacing_for(self.target)
        if not math.isfinite(h):
            return None
        value = self.inverse(h) if self.inverse is not None else math.nan
        if self.cost is not None:
            particles = self.cost.particles(h)
            cpu = self.cost.cpu(particles)
        else:
            particles = cpu = math.nan
        return {"spacing": h, "value": value, "particles": particles, "cpu": cpu}

    def table(self) -> List[str]:
        """The study as lines of text: the runs, then per metric the analysis."""
        out = []
        if self.title:
            out.append(self.title)
        head = f"{'run':<16}{'spacing':>11}{'lattice dx':>12}{'particles':>11}{'steps':>9}" \
               f"{'CPU (s)':>10}{'wall (s)':>10}"
        names = [m.name for m in self.metrics]
        out.append(head + "".join(f"{n:>16}" for n in names) + "  status")
        for r in self.runs:
            cells = [f"{r.label:<16}", f"{r.spacing:>11.4g}", _cell(r.lattice, 12, ".4g"),
                     _cell(r.particles, 11, "d"), _cell(r.steps, 9, "d"), _cell(r.cpu, 10, ".1f"),
                     _cell(r.wall, 10, ".1f")]
            for n in names:
                cells.append(_cell(r.values.get(n), 16, ".6g"))
            state = "ok" if r.ok else f"FAILED: {r.error}"
            missing = [f"{n}: {why}" for n, why in r.missing.items()] if r.ok else []
            out.append("".join(cells) + "  " + state + ("; " if missing else "") +
                       "; ".join(missing))
        if self.cost is not None:
            out.append(f"cost fit: CPU = {self.cost.a:.3g} s x N^{self.cost.b:.3f}, "
                       f"N = {self.cost.c:.4g} h^-{self.cost.d:.3f} (log-log least squares, "
                       f"{sum(1 for r in self.runs if r.ok and r.cpu)} runs)")
        for m in self.metrics:
            out.append("")
            out.append(f"metric {m.name} ({m.spec})")
            if m.name in self.errors:
                out.append(f"  not analysed: {self.errors[m.name]}")
                continue
            a = self.analyses[m.name]
            out += ["  " + line for line in describe(a)]
            est = self.estimate(m.name)
            if self.target is not None:
                out.append("  " + _target_line(self, a, est))
            for w in a.warnings:
                out.append(f"  warning: {w}")
        for r in self.failed:
            out.append("")
            out.append(f"warning: run {r.label} failed ({r.error}); the others are analysed "
                       "without it")
        return out

    def write_csv(self, path: str) -> Tuple[str, str]:
        """Write the summary (one row per metric) to ``path`` and the runs (one row per
        run and metric) to the same name with ``_runs`` before the extension.

        Returns
        -------
        tuple of str
            The two file names.
        """
        stem, ext = os.path.splitext(path)
        runs_path = f"{stem}_runs{ext or '.csv'}"
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["metric", "spec", "resolutions", "convergence", "order_p",
                        "order_observed", "extrapolated", "finest", "e_a21", "e_ext21",
                        "gci_fine21", "safety_factor", "gci32", "asymptotic_ratio",
                        "band_low", "band_high", "valid", "target", "target_spacing",
                        "target_value", "target_particles", "target_cpu_s", "warnings",
                        "error"])
            for m in self.metrics:
                a = self.analyses.get(m.name)
                if a is None:
                    w.writerow([m.name, m.spec] + [""] * 21 + [self.errors.get(m.name, "")])
                    continue
                est = self.estimate(m.name) or {}
                lo, hi = a.band
                w.writerow([m.name, m.spec, len(a.spacing), a.convergence, _num(a.order),
                            a.order_observed, _num(a.extrapolated), _num(a.values[0]),
                            _num(a.approximate_error), _num(a.extrapolated_error),
                            _num(a.gci_fine), a.safety_factor, _num(a.gci_coarse),
                            _num(a.asymptotic_ratio), _num(lo), _num(hi), a.valid,
                            _num(self.target), _num(est.get("spacing")),
                            _num(est.get("value")), _num(est.get("particles")),
                            _num(est.get("cpu")), " | ".join(a.warnings), ""])
        with open(runs_path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["run", "variable", "value", "spacing", "lattice_spacing", "particles",
                        "steps", "cpu_s", "wall_s", "status", "metric", "metric_value",
                        "relative_error_to_extrapolated", "log"])
            for r in self.runs:
                listed: List[Optional[Metric]] = list(self.metrics) or [None]
                for metric in listed:
                    name = metric.name if metric else ""
                    v = r.values.get(name) if metric else None
                    a = self.analyses.get(name)
                    rel = abs(v - a.extrapolated) / abs(a.extrapolated) if (
                        v is not None and a is not None and math.isfinite(a.extrapolated)
                        and a.extrapolated != 0.0) else None
                    status = "ok" if r.ok else f"failed: {r.error}"
                    if r.ok and name in r.missing:
                        status = f"metric missing: {r.missing[name]}"
                    w.writerow([r.label, self.variable or "", r.value or "", _num(r.spacing),
                                _num(r.lattice), r.particles if r.particles is not None else "",
                                r.steps if r.steps is not None else "", _num(r.cpu),
                                _num(r.wall), status, name, _num(v), _num(rel), r.log or ""])
        return path, runs_path

    def plot(self, path: str,
             references: Optional[Dict[str, Tuple[float, str]]] = None) -> Optional[str]:
        """A PNG with one row per analysed metric: the metric against the spacing with the
        extrapolated value and the GCI band, and the error against CPU time.

        Parameters
        ----------
        path : str
            PNG file.
        references : dict, optional
            ``{metric name: (value, label)}``: a reference drawn as a line (an experiment,
            another code's result).

        Returns
        -------
        str or None
            ``path``, or None if matplotlib is not installed or nothing was analysed.
        """
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            return None
        names = [m.name for m in self.metrics if m.name in self.analyses]
        if not names:
            return None
        fig, axes = plt.subplots(len(names), 2, figsize=(10.0, 3.6 * len(names)), squeeze=False)
        for row, name in enumerate(names):
            a = self.analyses[name]
            ax = axes[row][0]
            ax.plot(a.spacing, a.values, "o-", color="C0", label="runs")
            if math.isfinite(a.extrapolated):
                lo, hi = a.band
                ax.axhspan(lo, hi, color="C1", alpha=0.2,
                           label=f"finest +- GCI ({100 * a.gci_fine:.2g} %)")
                ax.axhline(a.extrapolated, color="C1", ls="--", label="extrapolated")
                ax.plot([0.0], [a.extrapolated], "s", color="C1")
                if math.isfinite(a.order):
                    import numpy as np

                    hh = np.linspace(0.0, max(a.spacing), 100)
                    fitted = a.extrapolated + (a.values[0] - a.extrapolated) * \
                        (hh / a.spacing[0]) ** a.order
                    ax.plot(hh, fitted, ":", color="C0", lw=1,
                            label=f"h^p, p = {a.order:.3g}")
            if references and name in references:
                value, label = references[name]
                ax.axhline(value, color="C2", ls="-.", label=label)
            ax.set_xlim(left=0.0)
            ax.set_xlabel(f"spacing ({self.rule})")
            ax.set_ylabel(name)
            ax.set_title(f"{name}: {a.convergence}")
            ax.legend(fontsize=8)
            # the error band of each run as the finest run's GCI is defined: Fs times the
            # distance to the extrapolated value relative to the run's value, so that the
            # finest point is GCI_fine and the target line is on the same scale
            ax = axes[row][1]
            points = [(r.cpu, a.safety_factor * abs(r.values[name] - a.extrapolated)
                       / abs(r.values[name]))
                      for r in self.runs if r.ok and r.cpu and name in r.values
                      and r.values[name] != 0.0 and math.isfinite(a.extrapolated)]
            points = [(c, e) for c, e in points if e > 0.0]
            if not math.isfinite(a.extrapolated):
                ax.text(0.5, 0.5, f"{a.convergence}: no extrapolated value,\nno error band",
                        ha="center", va="center", transform=ax.transAxes)
                ax.set_axis_off()
                continue
            if points:
                ax.loglog(*zip(*sorted(points)), "o-", color="C0", label="runs")
            est = self.estimate(name)
            if self.target is not None:
                ax.axhline(self.target, color="C3", ls="--", label=f"target {100 * self.target:g} %")
                if est and math.isfinite(est["cpu"]) and a.gci_fine > self.target:
                    ax.loglog([est["cpu"]], [self.target], "*", color="C3", ms=10,
                              label="estimate (cost fit)")
            ax.set_xlabel("CPU time (s)")
            ax.set_ylabel("error band Fs |value - extrapolated| / |value|")
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        return path


def _cell(value, width: int, fmt: str) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return f"{'-':>{width}}"
    return f"{value:>{width}{fmt}}"


def _num(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    return str(value)


def describe(a: Analysis) -> List[str]:
    """Lines of text that report an :class:`Analysis`."""
    pct = lambda x: f"{100.0 * x:.3g} %" if x is not None and math.isfinite(x) else "-"  # noqa: E731
    out = [f"values (finest first): " + ", ".join(f"{v:.6g}" for v in a.values)]
    out.append(f"convergence: {a.convergence}")
    if a.order_observed:
        how = "Celik et al. 2008 fixed point" if a.iterations >= 0 else "bisection"
        order = f"{a.order:.4g} (observed, three finest, {how})" if math.isfinite(a.order) \
            else "- (not observable)"
    else:
        order = f"{a.order:.4g} (assumed: two resolutions)"
    out.append(f"order p: {order}")
    if len(a.orders) > 1:
        out.append("order of each triple, finest first: " +
                   ", ".join(f"{p:.3g}" for p in a.orders))
    if math.isfinite(a.extrapolated):
        lo, hi = a.band
        out.append(f"extrapolated value: {a.extrapolated:.6g}"
                   + ("" if a.valid else " (not valid, see the warnings)"))
        out.append(f"GCI_fine (Fs {a.safety_factor:g}): {pct(a.gci_fine)} of the finest: "
                   f"{a.values[0]:.6g} +- {a.gci_fine * abs(a.values[0]):.3g}, band "
                   f"[{lo:.6g}, {hi:.6g}]")
    else:
        out.append("extrapolated value: - (no extrapolation)")
    out.append(f"approximate relative error e_a21: {pct(a.approximate_error)}, extrapolated "
               f"relative error e_ext21: {pct(a.extrapolated_error)}")
    if a.asymptotic_ratio is not None:
        out.append(f"asymptotic-range ratio GCI32/(r21^p GCI21): {a.asymptotic_ratio:.4g} "
                   "(1 in the asymptotic range)")
    return out


def _target_line(s: Study, a: Analysis, est: Optional[Dict[str, float]]) -> str:
    assert s.target is not None, "a target line needs a target"
    target = f"target GCI {100.0 * s.target:g} %"
    if est is None:
        return f"{target}: no estimate (needs a finite order and band)"
    if a.gci_fine <= s.target:
        return f"{target}: met at the finest run (GCI {100.0 * a.gci_fine:.3g} %)"
    text = f"{target}: spacing {est['spacing']:.4g}"
    if math.isfinite(est["value"]):
        text += f" ({s.variable} {est['value']:.3g})"
    if math.isfinite(est["particles"]):
        text += f", about {est['particles']:.3g} particles and {est['cpu']:.3g} s of CPU " \
                "(cost fit)"
    return text + f", from GCI ~ h^p with p = {a.order:.3g}"


def analyze_runs(runs: List[Run], metrics: Optional[Sequence[Union[str, Metric]]] = None,
                 order: Optional[float] = None, target: Optional[Union[str, float]] = None,
                 variable: Optional[str] = None, rule: str = "",
                 inverse: Optional[Callable[[float], float]] = None,
                 search: Sequence[str] = (), title: str = "") -> Study:
    """Extract the metrics of finished runs and analyse each one.

    A failed run and a run without a metric are left out of that metric's analysis
    (and reported); a metric with fewer than two runs that give it is not analysed, and
    :attr:`Study.errors` says why.

    Parameters
    ----------
    runs : list of Run
        From :func:`run_series` or :func:`from_logs`.
    metrics : sequence of str or Metric, optional
        ``[NAME=]SPEC`` (see :func:`parse_metric`); default :func:`default_metrics` of
        the first successful run.
    order : float, optional
        Order assumed with two resolutions (default :data:`FORMAL_ORDER`).
    target : str or float, optional
        GCI to estimate the resolution and cost for (``1%`` or 0.01).
    variable, rule, inverse, title
        Labels of the study (see :class:`Study`).
    search : sequence of str, optional
        Folders where the modules of ``py`` metrics are looked for.

    Returns
    -------
    Study
    """
    goal = parse_fraction(target) if target is not None else None
    parsed = [m if isinstance(m, Metric) else parse_metric(m) for m in (metrics or [])]
    good = [r for r in runs if r.ok]
    if not parsed:
        parsed = default_metrics(good[0].output) if good else []
        if good and not parsed:
            raise ConvergenceError("no metric given and no TAYLOR line in the output: give "
                                   "--metric NAME=SPEC (PREFIX:word of a printed line, "
                                   "thermo:COLUMN or py:MODULE:FUNCTION)")
    seen = set()
    for m in parsed:
        if m.name in seen:
            raise ConvergenceError(f"two metrics are named {m.name!r}: name them NAME=SPEC")
        seen.add(m.name)
    for r in good:
        for m in parsed:
            try:
                r.values[m.name] = extract(m, r.output, r.log, r.dump, search, r.variables)
            except MetricError as err:
                r.missing[m.name] = str(err)
            except Exception as err:  # a user function that failed
                r.missing[m.name] = f"{type(err).__name__}: {err}"
    analyses, errors = {}, {}
    for m in parsed:
        have = [r for r in good if m.name in r.values]
        if len(have) < 2:
            why = [f"{r.label}: {r.missing[m.name]}" for r in good if m.name in r.missing]
            why += [f"{r.label}: run failed ({r.error})" for r in runs if not r.ok]
            errors[m.name] = (f"{len(have)} run{'s' if len(have) != 1 else ''} gave a value, "
                              "a study needs two or more" + (f" ({'; '.join(why)})" if why else ""))
            continue
        try:
            analyses[m.name] = analyze([r.spacing for r in have], [r.values[m.name] for r in have],
                                       order=order)
        except ConvergenceError as err:
            errors[m.name] = str(err)
    cost_runs = [r for r in good if r.cpu and r.particles]
    cost = fit_cost([r.spacing for r in cost_runs], [float(r.particles or 0) for r in cost_runs],
                    [float(r.cpu or 0.0) for r in cost_runs]) if len(cost_runs) >= 2 else None
    return Study(runs, parsed, analyses, errors, cost, goal, variable, rule, inverse, title)


def study(input_file: Optional[str] = None, vary: Optional[Tuple[str, Sequence]] = None,
          metrics: Optional[Sequence[Union[str, Metric]]] = None,
          variables: Optional[Dict[str, str]] = None, nprocs: int = 1,
          spacing_from: Optional[str] = None, order: Optional[float] = None,
          target: Optional[Union[str, float]] = None, output: Optional[str] = None,
          logs: Optional[Sequence[str]] = None, spacing: Optional[Sequence[float]] = None,
          dump_var: str = "dumpfile", progress: Union[bool, Callable] = True,
          timeout: Optional[float] = None, plugin: Optional[str] = None,
          linked: Optional[Dict[str, str]] = None) -> Study:
    """Run (or read) a series of resolutions and analyse it: ``sphexlo.converge(...)``.

    Parameters
    ----------
    input_file : str, optional
        LAMMPS input to run (not needed with ``logs``).
    vary : tuple of (str, sequence)
        The index variable and its values, e.g. ``("refine", [2, 4, 8])``. With
        ``logs``, optional: the values give the spacings of the logs.
    metrics : sequence of str or Metric, optional
        ``[NAME=]SPEC`` each (:func:`parse_metric`); default: the length and footprint
        (or diameter) of a TAYLOR line.
    variables : dict, optional
        Further ``-var NAME VALUE`` of every run.
    nprocs : int, optional
        MPI processes per run (the runs go one after the other).
    spacing_from : str, optional
        Spacing rule (:func:`spacing_rule`).
    order : float, optional
        Order assumed with two resolutions (default :data:`FORMAL_ORDER`).
    target : str or float, optional
        GCI for which to estimate the resolution and CPU time (``"1%"``).
    output : str, optional
        Folder of the runs' logs and dumps.
    logs : sequence of str, optional
        Analyse these logs of runs already done instead of running.
    spacing : sequence of float, optional
        Spacing of each log (with ``logs``).
    dump_var, progress, timeout, plugin, linked
        See :func:`run_series`.

    Returns
    -------
    Study
    """
    variable = vary[0] if vary else None
    values = list(vary[1]) if vary else None
    if logs:
        runs = from_logs(logs, spacing=spacing, variable=variable, values=values,
                         spacing_from=spacing_from)
        search = sorted({os.path.dirname(os.path.abspath(p)) for p in logs})
        title = f"sphexlo converge: {len(logs)} logs"
    else:
        if input_file is None or variable is None or values is None:
            raise ConvergenceError("give an input and the variable to vary, e.g. "
                                   "vary=('refine', [2, 4, 8]) (or logs=[...])")
        if len(values) < 2:
            raise ConvergenceError(f"a convergence study needs at least two resolutions, got "
                                   f"{len(values)} ({variable} {' '.join(map(str, values))})")
        runs = run_series(input_file, variable, values, variables=variables, nprocs=nprocs,
                          spacing_from=spacing_from, output=output, dump_var=dump_var,
                          progress=progress, timeout=timeout, plugin=plugin, linked=linked)
        search = [os.path.dirname(os.path.abspath(input_file)), os.getcwd()]
        title = (f"sphexlo converge: {os.path.basename(input_file)}, {variable} "
                 f"{' '.join(map(str, values))}, {nprocs} process{'es' if nprocs > 1 else ''}"
                 " per run")
    rule, _, inverse = spacing_rule(spacing_from, variable) if variable else ("lattice spacing",
                                                                              None, None)
    if logs and spacing is not None:
        rule, inverse = "spacing as given", None
    elif logs and not values:
        rule, inverse = "lattice spacing of the log", lambda h: h
    return analyze_runs(runs, metrics, order=order, target=target, variable=variable or
                        "lattice spacing", rule=rule, inverse=inverse, search=search,
                        title=title + f" ({rule})")


class _CallableModule(types.ModuleType):
    """This module's type: calling the module calls :func:`study`, so that
    ``sphexlo.converge(...)`` is the study while ``sphexlo.converge.analyze`` and the
    other functions stay reachable under the same name."""

    def __call__(self, *args, **kwargs) -> Study:
        return study(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
