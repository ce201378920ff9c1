"""drillcosim from Python: run and sweep co-simulation scenarios, analyse series.

The functions call the Rust master's library directly (the native module
``drillcosim._drillcosim``, built with pyo3), so ``run`` computes exactly what
``drillcosim run scenario.toml`` writes to its CSV, bit for bit, and the analysis functions are
the ones ``drillcosim analyze`` uses.

    >>> import drillcosim
    >>> r = drillcosim.run("scenarios/seed002_baseline.toml", set={"tool.c_t": 40.0})
    >>> r["bit.omega"], r.units["bit.omega"]          # numpy array, "rad/s"
    >>> df = r.to_pandas()                            # with pandas installed

Errors are exceptions carrying the master's message: ``ScenarioError`` (bad scenario, FMU,
start value or option; the CLI's exit code 2), ``SimulationError`` (the run failed; the CLI's
exit code 1; ``.results`` holds the rows recorded before the failure), ``AnalysisError``.
"""
from __future__ import annotations

import math
import os
import tempfile
import warnings
from dataclasses import dataclass, field
from typing import Any, Iterator, Mapping, Optional, Sequence

import numpy as np

from . import _drillcosim as _native

try:
    from importlib.metadata import version as _version

    __version__ = _version("drillcosim")
except Exception:  # pragma: no cover - metadata missing in an unusual install
    __version__ = "unknown"
from ._drillcosim import AnalysisError, DrillcosimError, ScenarioError, SimulationError

__all__ = [
    "run", "sweep", "read_csv", "Results", "SweepResult", "SweepRun",
    "spectrum", "Spectrum", "Peak", "band_energy", "spectrogram", "Spectrogram",
    "derivative", "stroboscopic_section", "crossing_section", "crossing_times", "Section",
    "classify_motion", "Motion", "poincare", "Poincare", "bifurcation", "BifurcationBranch",
    "chaos", "ChaosReport", "largest_lyapunov", "lle", "Lyapunov", "LineFit",
    "correlation_dimension", "CorrelationDimension", "zero_one_test", "ZeroOne",
    "mutual_information", "find_delay", "mean_period", "cao", "kaplan_glass_test", "severity",
    "DrillcosimError", "ScenarioError", "SimulationError", "AnalysisError",
]


# ----------------------------------------------------------------------------- results


class Results(Mapping[str, np.ndarray]):
    """One run's recorded columns: ``time`` (s) and one float64 array per recorded variable.

    A mapping from column name (``"instance.variable"``; also the CSV header
    ``"instance.variable [unit]"``, and ``"time"``) to numpy arrays, with per column the unit
    and description of the FMU's modelDescription (``units``, ``descriptions``, ``types``).
    Integer, Boolean and Enumeration columns hold their exact values as floats, as the CLI's CSV
    (written as integers there) reads back; String columns are object arrays of their texts.
    """

    def __init__(self, d: dict, *, file: Optional[str] = None):
        self.time: np.ndarray = d["time"]
        self.names: list[str] = list(d["names"])
        self.headers: list[str] = list(d["headers"])
        self.units: dict[str, str] = dict(zip(self.names, d["units"]))
        self.units["time"] = "s"
        self.descriptions: dict[str, str] = dict(zip(self.names, d["descriptions"]))
        self.descriptions["time"] = "communication point"
        self.types: dict[str, str] = dict(zip(self.names, d["types"]))
        self.types["time"] = "Real"
        # String columns come as lists of their texts: object arrays here.
        self.columns: dict[str, np.ndarray] = {
            n: np.array(v, dtype=object) if isinstance(v, list) else v
            for n, v in zip(self.names, d["values"])}
        self._by_header = dict(zip(self.headers, self.names))
        self._by_header["time [s]"] = "time"
        self.stats: dict[str, Any] = dict(d.get("stats") or {})
        self.end_state: dict[str, float] = dict(d.get("end_state") or [])
        self.scenario: Optional[str] = d.get("scenario")
        self.file = file

    # Mapping protocol: "time" first, then the recorded columns in the scenario's order.
    def __getitem__(self, key: str) -> np.ndarray:
        if key == "time":
            return self.time
        name = self._by_header.get(key, key)
        if name == "time":
            return self.time
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column {key!r}; columns: {', '.join(self.names)}") from None

    def __iter__(self) -> Iterator[str]:
        yield "time"
        yield from self.names

    def __len__(self) -> int:
        return 1 + len(self.names)

    def __repr__(self) -> str:
        cols = ", ".join(f"{n} [{self.units[n]}]" for n in self.names)
        return f"<drillcosim.Results {len(self.time)} rows: time [s], {cols}>"

    @property
    def stopped(self) -> Optional[tuple[str, float]]:
        """``(instance, t)`` when an FMU ended the simulation early (fmi2Terminated)."""
        return self.stats.get("stopped")

    def label(self, name: str) -> str:
        """``name [unit]``, as the CSV header and the plots have it."""
        name = self._by_header.get(name, name)
        return f"{name} [{self.units[name]}]"

    def to_numpy(self) -> np.ndarray:
        """All columns as one (rows, 1 + columns) float64 array, time first (the CSV's layout)."""
        return np.column_stack([self.time, *self.columns.values()])

    def to_pandas(self, index: bool = False):
        """A pandas DataFrame: column ``time`` then one per variable (``index=True``: time as the
        index). Units and descriptions are in ``df.attrs["units"]`` / ``["descriptions"]``.
        Needs pandas (``pip install pandas``)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Results.to_pandas needs pandas: pip install pandas") from e
        data = {"time": self.time, **self.columns}
        df = pd.DataFrame(data, copy=False)
        if index:
            df = df.set_index("time")
        df.attrs["units"] = dict(self.units)
        df.attrs["descriptions"] = dict(self.descriptions)
        df.attrs["scenario"] = self.scenario
        return df


_WARNINGS = (
    ("constraint_unconverged", "the constraint solver ended {n} of {steps} steps above its tolerance"),
    ("delay_truncated", "{n} delay buffer(s) hit their memory cap and dropped history a lookup may have needed"),
    ("unconverged", "the iterative coupling hit its cap of {iterations} sweeps without converging in {n} of {steps} steps"),
)


def _warn(d: dict) -> None:
    s = d["stats"]
    for key, text in _WARNINGS:
        if s.get(key):
            warnings.warn(text.format(n=s[key], steps=s["steps"], iterations=d["iterations"]),
                          RuntimeWarning, stacklevel=3)


def _set_items(set: Optional[Mapping[str, "float | str"]]) -> list[tuple[str, "float | str"]]:
    """Numbers as floats; text (for String variables) as it is."""
    if set is None:
        return []
    items = set.items() if isinstance(set, Mapping) else set
    return [(str(k), v if isinstance(v, str) else float(v)) for k, v in items]


def run(scenario: "str | os.PathLike", set: Optional[Mapping[str, "float | str"]] = None, *,
        stop: Optional[float] = None, step: Optional[float] = None) -> Results:
    """Run a scenario (TOML) as ``drillcosim run`` does and return its recorded columns.

    ``set``: start values overriding the scenario's, ``{"instance.variable": value}`` (the CLI's
    ``--set``, applied in order; a ``str`` value for a String variable); ``stop``, ``step``: stop time and communication step in place
    of the scenario's (``--stop``, ``--step``). The results are those the CLI writes to its CSV,
    bit for bit; nothing is written to disk. The master's warnings (unconverged coupling,
    truncated delay buffers) become ``RuntimeWarning``s. Ctrl-C stops the run
    (``KeyboardInterrupt``).
    """
    try:
        d = _native.run(os.fspath(scenario), _set_items(set), stop, step)
    except SimulationError as e:
        partial = getattr(e, "partial", None)
        e.results = Results(partial) if partial is not None else None
        raise
    _warn(d)
    return Results(d)


def read_csv(path: "str | os.PathLike") -> Results:
    """Read a results CSV written by ``drillcosim run`` or ``sweep`` exactly (every value as the
    f64 the master computed). Units come from the ``name [unit]`` headers; no descriptions."""
    d = _native.read_csv(os.fspath(path))
    headers = d["headers"][1:]
    names, units = [], []
    for h in headers:
        n, sep, u = h.rpartition(" [")
        names.append(n if sep else h)
        units.append(u[:-1] if sep and u.endswith("]") else "")
    return Results({"time": d["time"], "values": d["values"], "names": names, "headers": headers,
                    "units": units, "descriptions": [""] * len(names),
                    "types": ["Real"] * len(names)}, file=os.fspath(path))


@dataclass
class SweepRun:
    """One run of a sweep: the parameter's ``value`` (``index`` into the sweep's values), its
    ``branch`` (``fixed``, ``up`` or ``down``) and ensemble ``member``, the CSV ``file``, the
    master's ``error`` message if it failed, and its ``results`` (``None`` when not loaded)."""
    index: int
    value: float
    branch: str
    member: int
    file: str
    error: Optional[str]
    results: Optional[Results] = None


@dataclass
class SweepResult:
    """A sweep: its ``parameter``, the ``values`` swept, and the ``runs`` in the order of the
    CLI's ``index.csv`` (by branch, member, then sweep order). ``out``: the folder with the CSVs
    and ``index.csv`` (``None`` when a temporary folder was used and removed)."""
    parameter: str
    values: np.ndarray
    runs: list[SweepRun]
    out: Optional[str]
    units: dict[str, str] = field(default_factory=dict)

    def __iter__(self):
        return iter(self.runs)

    def __len__(self):
        return len(self.runs)

    @property
    def failed(self) -> list[SweepRun]:
        return [r for r in self.runs if r.error is not None]

    def branch(self, name: str = "fixed", member: int = 0) -> list[SweepRun]:
        """The runs of one branch and member, in sweep order."""
        return [r for r in self.runs if r.branch == name and r.member == member]


def sweep(scenario: "str | os.PathLike", parameter: str, from_: Optional[float] = None,
          to: Optional[float] = None, count: int = 11, *, values: Optional[Sequence[float]] = None,
          out: "str | os.PathLike | None" = None, jobs: Optional[int] = None,
          continuation: str = "none", ensemble: int = 1,
          perturb: Optional[Mapping[str, tuple[float, float]]] = None, seed: int = 1,
          periods: Optional[int] = None, steps_per_period: int = 50,
          load: bool = True) -> SweepResult:
    """Run a scenario once per value of one start value, in parallel: ``drillcosim sweep``.

    ``parameter``: ``"instance.variable"``; the values are ``count`` points from ``from_`` to
    ``to`` (the CLI's ``--from/--to/--count``), or any ``values``. ``continuation``: ``none``,
    ``up``, ``down`` or ``both`` (each point from the previous one's end state); ``ensemble``
    initial states per point, members ≥ 1 drawing each ``perturb`` variable uniformly in its
    ``(lo, hi)`` from ``seed``; ``periods``: the parameter is an angular frequency ω and each
    run lasts that many periods 2π/ω with ``steps_per_period`` steps (in place of the
    scenario's stop and step); ``jobs``: parallel runs (default all cores).

    The runs write their CSVs and ``index.csv`` to ``out`` as the CLI does (default: a temporary
    folder, removed afterwards); with ``load`` every run's results are read back exactly into
    ``SweepRun.results``. A failed run has its ``error`` (and the rows it recorded).
    """
    if values is None:
        if from_ is None or to is None:
            raise ScenarioError("sweep: give from_ and to (and count), or values")
        if not 1 <= count <= 100_000:
            raise ScenarioError(f"count {count}: a sweep has 1 to 100000 points")
        vals = _native.linspace(float(from_), float(to), int(count))  # the CLI's points
    else:
        vals = [float(v) for v in values]
    ranges = [(str(k), float(lo), float(hi)) for k, (lo, hi) in (perturb or {}).items()]
    tmp = None
    if out is None:
        tmp = tempfile.TemporaryDirectory(prefix="drillcosim_sweep_")
        folder = tmp.name
    else:
        folder = os.fspath(out)
    try:
        d = _native.sweep_runs(os.fspath(scenario), parameter, vals, folder, jobs, continuation,
                               ensemble, ranges, seed, periods, steps_per_period)
        units = dict(zip(d["names"], d["units"]))
        runs = []
        for r in d["runs"]:
            run_ = SweepRun(r["index"], r["value"], r["branch"], r["member"], r["file"], r["error"])
            if load and os.path.exists(r["file"]):
                res = _native.read_csv(r["file"])
                meta = dict(d)
                meta.update(time=res["time"], values=res["values"], stats=None, end_state=None)
                run_.results = Results(meta, file=None if tmp else r["file"])
            runs.append(run_)
    finally:
        if tmp is not None:
            tmp.cleanup()
    return SweepResult(parameter, np.array(vals), runs, None if tmp else folder, units)


# ----------------------------------------------------------------------------- spectra


def _f64(x) -> np.ndarray:
    return np.ascontiguousarray(x, dtype=np.float64)


@dataclass(frozen=True)
class Peak:
    """A spectral peak: its bin, the frequency refined between bins (Hz), the amplitude as read
    and corrected for the window's scalloping."""
    bin: int
    frequency: float
    amplitude: float
    amplitude_corrected: float


@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum: ``frequency`` (Hz) and ``amplitude`` (the signal's unit: a
    sine of amplitude A on a bin reads A)."""
    frequency: np.ndarray
    amplitude: np.ndarray
    window: str
    n_samples: int
    nfft: int
    dt: float
    resolution: float
    bin_width: float

    def power(self) -> np.ndarray:
        return self.amplitude ** 2

    def peaks(self, min_fraction: float = 0.05, max_count: int = 8) -> list[Peak]:
        """Local maxima above ``min_fraction`` of the largest, largest first (``analyze
        spectrum`` prints those of 0.05, 8)."""
        return [Peak(*p) for p in _native.spectrum_peaks(
            self.frequency, self.amplitude, self.window, self.n_samples, self.nfft, self.dt,
            min_fraction, max_count)]


def spectrum(x, dt: float, *, window: str = "hann", detrend: str = "mean",
             nfft: Optional[int] = None) -> Spectrum:
    """One-sided amplitude spectrum of ``x`` sampled every ``dt`` s. ``window``: hann, hamming,
    blackman, flattop or rectangular; ``detrend``: none, mean or linear; ``nfft``: zero-pad to
    this length."""
    return Spectrum(**_native.spectrum(_f64(x), float(dt), window, detrend, nfft))


def band_energy(spec: Spectrum, bands: Optional[Sequence[tuple[str, float, float]]] = None
                ) -> list[dict]:
    """Fraction of the spectrum's energy in each band ``(name, low_Hz, high_Hz)``; default seed
    000's bands (stick-slip < 1 Hz, bit loading 1–5 Hz, axial 1–10 Hz)."""
    b = None if bands is None else [(str(n), float(lo), float(hi)) for n, lo, hi in bands]
    rows = _native.band_energy(spec.frequency, spec.amplitude, spec.window, spec.n_samples,
                               spec.nfft, spec.dt, b)
    return [dict(name=n, low=lo, high=hi, power=p, fraction=f) for n, lo, hi, p, f in rows]


@dataclass(frozen=True)
class Spectrogram:
    """Short-time spectra: ``amplitude[i, k]`` of the segment centred at ``time[i]`` and
    ``frequency[k]``."""
    time: np.ndarray
    frequency: np.ndarray
    amplitude: np.ndarray
    segment: int
    hop: int
    dt: float
    window: str


def spectrogram(x, dt: float, segment: float, *, overlap: float = 0.5, t0: float = 0.0,
                window: str = "hann", detrend: str = "mean") -> Spectrogram:
    """Short-time Fourier transform: segments of ``segment`` s overlapping by ``overlap``."""
    return Spectrogram(**_native.spectrogram(_f64(x), float(dt), float(segment), float(overlap),
                                             float(t0), window, detrend))


# ----------------------------------------------------------------------------- Poincaré


def derivative(t, x) -> np.ndarray:
    """Time derivative by central differences (one-sided at the ends)."""
    return _native.derivative(_f64(t), _f64(x))


@dataclass(frozen=True)
class Section:
    """Poincaré section: ``points`` (n, 2) in the plane of two variables, at ``time`` (n,)."""
    time: np.ndarray
    points: np.ndarray


def stroboscopic_section(t, x, y, t0: float, period: float) -> Section:
    """``(x, y)`` interpolated at ``t0 + k·period`` within the series (a forced system's
    stroboscopic map)."""
    return Section(**_native.stroboscopic_section(_f64(t), _f64(x), _f64(y), float(t0),
                                                  float(period)))


def crossing_section(t, x, y, s, level: float, direction: str = "rising") -> Section:
    """``(x, y)`` interpolated where ``s`` crosses ``level`` (rising, falling or both)."""
    return Section(**_native.crossing_section(_f64(t), _f64(x), _f64(y), _f64(s), float(level),
                                              direction))


def crossing_times(t, s, level: float, direction: str = "rising") -> np.ndarray:
    """Interpolated times at which ``s`` crosses ``level``."""
    return _native.crossing_times(_f64(t), _f64(s), float(level), direction)


@dataclass(frozen=True)
class Motion:
    """What a section shows: ``period`` n for period-n motion (n clusters visited cyclically,
    the cycle seen twice), else ``None``; ``distinct`` clusters."""
    period: Optional[int]
    distinct: int

    @property
    def periodic(self) -> bool:
        return self.period is not None


def classify_motion(points, tolerance: "float | tuple[float, float]" = 1e-3, *,
                    extent: Optional[tuple] = None, max_period: int = 64) -> Motion:
    """Classify a section's ``points`` (n, 2). ``tolerance``: absolute ``(tol_x, tol_y)``, or a
    fraction of the extent of ``extent = (x, y)`` (the trajectory; default the points')."""
    pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    tx, ty = _tolerance(tolerance, pts, extent)
    return Motion(*_native.classify_motion(pts, tx, ty, max_period))


def _tolerance(tolerance, pts, extent):
    if isinstance(tolerance, tuple):
        return float(tolerance[0]), float(tolerance[1])
    ex, ey = extent if extent is not None else (pts[:, 0], pts[:, 1])
    return _native.relative_tolerance(float(tolerance), _f64(ex), _f64(ey))


@dataclass(frozen=True)
class Poincare:
    """``poincare``'s result: the section, the motion, and the verdict ``analyze poincare``
    prints (``kind``: periodic, quasi-periodic, chaotic, tentative or too-few; ``text``;
    the 0–1 test's ``k`` when it was run)."""
    section: Section
    motion: Motion
    kind: str
    text: str
    k: Optional[float]


def poincare(t, x, v=None, *, period: Optional[float] = None,
             plane: Optional[tuple] = None, direction: str = "rising",
             tolerance: float = 1e-3, max_period: int = 64) -> Poincare:
    """``drillcosim analyze poincare`` on arrays: the section of ``(x, v)`` (``v`` default: the
    derivative of ``x``), stroboscopic at ``period`` from ``t[0] + period`` on, or where
    ``plane = (s, level)`` is crossed; classified with ``tolerance`` × the extent of ``x`` and
    ``v``; the 0–1 test on the section when non-periodic."""
    t, x = _f64(t), _f64(x)
    v = derivative(t, x) if v is None else _f64(v)
    if (period is None) == (plane is None):
        raise AnalysisError("give either period (stroboscopic) or plane=(s, level)")
    if not 0.0 < tolerance < 1.0:
        raise AnalysisError(f"tolerance {tolerance}: a fraction in (0, 1)")
    if period is not None:
        sec = stroboscopic_section(t, x, v, t[0] + period, period)
    else:
        s, level = plane
        sec = crossing_section(t, x, v, s, level, direction)
    tx, ty = _native.relative_tolerance(float(tolerance), x, v)
    kind, text, k, _ = _native.verdict(sec.points, tx, ty, max_period)
    motion = Motion(*_native.classify_motion(sec.points, tx, ty, max_period))
    return Poincare(sec, motion, kind, text, k)


@dataclass(frozen=True)
class BifurcationBranch:
    """One run of a sweep in a bifurcation diagram: the swept ``value``, the run's ``branch``
    and ``member``, the ``points`` (the column at the Poincaré points after the transient), the
    ``motion`` and the ``verdict`` ``analyze bifurcation`` prints (period-n, quasi-periodic or
    chaotic by the 0–1 test, …)."""
    value: float
    branch: str
    member: int
    points: np.ndarray
    motion: Motion
    verdict: str


def bifurcation(sweep: "SweepResult", column: str, *, period: Optional[float] = None,
                angular_frequency: bool = False, transient: float = 0.0,
                transient_periods: Optional[float] = None, tolerance: float = 1e-3
                ) -> list[BifurcationBranch]:
    """``drillcosim analyze bifurcation`` on a loaded sweep: each run's ``column`` sampled
    stroboscopically at ``period`` (from t = 0), at its own 2π/ω with ``angular_frequency``
    (the swept parameter is ω), or else at its local maxima; ``transient`` s dropped (or
    ``transient_periods`` forcing periods with ``angular_frequency``); ``tolerance`` a
    fraction of the run's range of the column."""
    if angular_frequency and period is not None:
        raise AnalysisError("give period or angular_frequency, not both")
    if transient_periods is not None and not angular_frequency:
        raise AnalysisError("transient_periods needs angular_frequency")
    out = []
    for run in sweep.runs:
        if run.results is None:
            raise AnalysisError(f"{run.file}: not loaded (sweep(..., load=True))")
        p = period
        skip = transient
        if angular_frequency:
            if not (run.value > 0 and math.isfinite(run.value)):
                raise AnalysisError("angular_frequency: every swept value must be finite and > 0")
            p = math.tau / run.value
            if transient_periods is not None:
                skip = transient_periods * math.tau / run.value
        pts, per, distinct, verdict = _native.bifurcation_branch(
            run.results.time, run.results[column], run.value, p, skip, tolerance)
        out.append(BifurcationBranch(run.value, run.branch, run.member, pts,
                                     Motion(per, distinct), verdict))
    return out


# ----------------------------------------------------------------------------- chaos


@dataclass(frozen=True)
class LineFit:
    """A least-squares line over indices ``lo ..= hi``."""
    slope: float
    intercept: float
    rms_residual: float
    lo: int
    hi: int


@dataclass(frozen=True)
class Lyapunov:
    """Rosenstein's largest Lyapunov exponent: ``per_sample`` (1/sample), ``per_second`` (1/s,
    when ``dt`` was given), the mean log-divergence ``curve``, the ``fit`` over its linear
    region, the number of reference points ``refs``, and what kind of fit ``window`` it is."""
    per_sample: float
    per_second: Optional[float]
    refs: int
    fit: LineFit
    window: Optional[str]
    curve: np.ndarray
    tau: Optional[int] = None
    m: Optional[int] = None


def _lyap(d: dict) -> Lyapunov:
    d = dict(d)
    d["fit"] = LineFit(**d["fit"])
    return Lyapunov(**d)


@dataclass(frozen=True)
class CorrelationDimension:
    """Grassberger–Procaccia: ``c`` = C(r) at ``radii`` (``pairs`` of ``total_pairs``), the
    ``local_slope``, the ``scaling`` region's fit and ``d2`` (``None`` without one)."""
    d2: Optional[float]
    scaling: Optional[LineFit]
    total_pairs: int
    refs: int
    radii: np.ndarray
    pairs: np.ndarray
    c: np.ndarray
    local_slope: np.ndarray


def _d2(d: dict) -> CorrelationDimension:
    d = dict(d)
    d["scaling"] = LineFit(**d["scaling"]) if d["scaling"] is not None else None
    return CorrelationDimension(**d)


@dataclass(frozen=True)
class ChaosReport:
    """Everything ``drillcosim analyze chaos`` reports (see ``chaos``)."""
    n: int
    tau: int
    mi_minimum: Optional[int]
    acf_lag: Optional[int]
    m: int
    cao_settled: bool
    theiler: int
    mean_period: float
    low_dimensional: bool
    lyapunov: Lyapunov
    d2: CorrelationDimension
    d2_check: CorrelationDimension
    stationarity: dict
    kaplan_glass: dict


def chaos(x, dt: Optional[float] = None, *, tau: Optional[int] = None, m: Optional[int] = None,
          theiler: Optional[int] = None) -> ChaosReport:
    """Chaos identification as ``drillcosim analyze chaos`` (seed 002): delay τ (mutual
    information / autocorrelation), embedding m (Cao), Theiler window, Rosenstein's LLE, D2 at m
    and m + 2 (saturation ⇒ low-dimensional), cross-prediction stationarity and Kaplan–Glass
    determinism. Anything not given is chosen from the data; at least 500 samples."""
    d = _native.chaos_report(_f64(x), dt, tau, m, theiler)
    d["lyapunov"] = _lyap(d["lyapunov"])
    d["d2"] = _d2(d["d2"])
    d["d2_check"] = _d2(d["d2_check"])
    return ChaosReport(**d)


def largest_lyapunov(x, dt: Optional[float] = None, *, m: int = 10, tau: int = 1,
                     theiler: int = 0, traj_len: int = 20, max_refs: Optional[int] = None,
                     fit: Optional[tuple[int, int]] = None, min_len: int = 5,
                     rel_tol: float = 0.1, subsample: bool = False) -> Lyapunov:
    """Rosenstein's largest Lyapunov exponent with explicit parameters (nolds' ``lyap_r``
    semantics): embedding ``m``, delay ``tau``, ``theiler`` window, divergence curve of
    ``traj_len`` steps, fitted over steps ``fit = (lo, hi)`` or over the linear region found
    (``min_len``, ``rel_tol``)."""
    return _lyap(_native.largest_lyapunov(_f64(x), dt, m, tau, theiler, traj_len, max_refs, fit,
                                          min_len, rel_tol, subsample))


def lle(x, dt: Optional[float] = None) -> Lyapunov:
    """The largest Lyapunov exponent with every choice from the data (τ, Theiler window, Cao's
    m, horizon, linear region), as ``analyze bifurcation --lle``; ``tau`` and ``m`` set."""
    return _lyap(_native.lle_auto(_f64(x), dt))


def correlation_dimension(x, *, m: int = 4, tau: int = 1, theiler: int = 0,
                          radii: Optional[Sequence[float]] = None,
                          max_refs: Optional[int] = 2000, rel_tol: float = 0.1,
                          min_len: int = 8, min_pairs: int = 1000,
                          max_c: float = 0.2) -> CorrelationDimension:
    """Correlation sum C(r) and dimension D2 (Grassberger–Procaccia) at embedding ``m``."""
    r = None if radii is None else [float(v) for v in radii]
    return _d2(_native.correlation_dimension(_f64(x), m, tau, theiler, r, max_refs, rel_tol,
                                             min_len, min_pairs, max_c))


@dataclass(frozen=True)
class ZeroOne:
    """The 0–1 test: ``k`` ≈ 0 regular, ≈ 1 chaotic (median of ``per_c``)."""
    k: float
    per_c: np.ndarray

    @property
    def chaotic(self) -> bool:
        return self.k > 0.5


def zero_one_test(x, n_c: int = 32, seed: int = 1) -> ZeroOne:
    """Gottwald & Melbourne's 0–1 test (correlation method) over ``n_c`` seeded frequencies."""
    return ZeroOne(*_native.zero_one_test(_f64(x), n_c, seed))


def mutual_information(x, max_lag: int = 100, bins: int = 16) -> np.ndarray:
    """Mutual information (bits) between ``x`` and itself lagged by 0 … ``max_lag`` samples."""
    return _native.mutual_information(_f64(x), max_lag, bins)


def find_delay(x) -> dict:
    """The delay τ ``analyze chaos`` picks: the smaller of the first mutual-information minimum
    and the first lag with autocorrelation below 1/e."""
    tau, mi, acf = _native.find_delay(_f64(x))
    return dict(tau=tau, mi_minimum=mi, acf_lag=acf)


def mean_period(x) -> float:
    """Mean period in samples."""
    return _native.mean_period(_f64(x))


def cao(x, tau: int = 1, d_max: int = 10, theiler: int = 0, tol: float = 0.05) -> dict:
    """Cao's E1(d), E2(d) and the embedding dimension m where E1 settles (``None`` if never)."""
    d, e1, e2, m = _native.cao(_f64(x), tau, d_max, theiler, tol)
    return dict(d=np.array(d), e1=e1, e2=e2, m=m)


def kaplan_glass_test(x, m: int = 3, tau: int = 1, boxes_per_dim: int = 8, seed: int = 1
                      ) -> dict:
    """Kaplan–Glass determinism κ of ``x`` and of a shuffled surrogate, and the excess."""
    k, ks, ex = _native.kaplan_glass_test(_f64(x), m, tau, boxes_per_dim, seed)
    return dict(kappa=k, surrogate_kappa=ks, excess=ex)


def severity(a, dt: float) -> dict:
    """Vibration severity of an acceleration record: a_rms, t_d and I_c = a_rms^1.5 · t_d^0.5."""
    a_rms, t_d, i_c = _native.severity(_f64(a), float(dt))
    return dict(a_rms=a_rms, t_d=t_d, i_c=i_c)
