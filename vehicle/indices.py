"""The five objective indices, per sample and per run.

The evaluation model rates a run by five indices: longitudinal speed ``vx_mps``, lateral
acceleration ``ay_mps2``, yaw rate ``yaw_rate_radps``, the rate of change of lateral acceleration
``lateral_jerk_mps3`` and the yaw angular acceleration ``yaw_acc_radps2``. The first three are
canonical signals as logged; the two derivatives come from a zero-phase smoothing differentiator,
because differencing a noisy logger signal amplifies its noise by 1 / dt. Per-sample values are
written with the samples at ingestion (the planner evaluates its paths point by point with the
same names); the run-level value is an aggregate of the run, one run being one manoeuvre.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, fields
from typing import Literal

import numpy as np
import pandas as pd

from schemas.signals import INDEX_COLUMNS
from vehicle.conditioning import (
    on_uniform_grid,
    run_blocks,
    settled_after_low_pass,
    zero_phase_low_pass,
)

#: Derived per-sample indices: name -> the canonical signal differentiated.
DERIVED = {"lateral_jerk_mps3": "ay_mps2", "yaw_acc_radps2": "yaw_rate_radps"}


@dataclass(frozen=True)
class DerivativeFilter:
    """How a signal is smoothed before it is differentiated (``[ingest.derivatives]``).

    Attributes
    ----------
    method : {"savgol", "butterworth"}
        Savitzky-Golay smoothing (a local polynomial fit; keeps peaks) or a Butterworth low-pass
        run forwards and backwards (:func:`vehicle.conditioning.zero_phase_low_pass`). Both are zero-phase: a peak stays where it was.
    window_s, polyorder : float, int
        Savitzky-Golay window (0.2 s: 21 samples at 100 Hz) and polynomial order (3). The
        smoothing passes the few hertz of a lane change and removes the logger's white noise.
    cutoff_hz, order : float, int
        Butterworth cut-off (5 Hz) and order (4).

    The signal is taken onto a uniform time base at its median interval (linear interpolation;
    the identity for a uniformly logged run), smoothed, differenced centrally, and read back at the
    logged times, so a jittered time base is differentiated over its real intervals.
    """

    method: Literal["savgol", "butterworth"] = "savgol"
    window_s: float = 0.2
    polyorder: int = 3
    cutoff_hz: float = 5.0
    order: int = 4

    def __post_init__(self):
        if self.method not in ("savgol", "butterworth"):
            raise ValueError(f"method must be savgol or butterworth, not {self.method!r}")
        if not (self.window_s > 0 and self.cutoff_hz > 0 and self.polyorder >= 1 and self.order >= 1):
            raise ValueError("window_s and cutoff_hz must be > 0, polyorder and order >= 1")


AGGREGATES = ("mean", "peak_abs", "rms", "p95_abs", "median")


@dataclass(frozen=True)
class Aggregates:
    """How each index is summarised over a run (``[dataset.aggregates]``).

    One of ``mean``, ``peak_abs`` (largest absolute value), ``rms``, ``p95_abs`` (95th percentile
    of the absolute value, robust to a single spike) or ``median``. Defaults: the paper's peaks,
    and the speed as its mean (the tests are driven at constant speed).
    """

    vx_mps: str = "mean"
    ay_mps2: str = "peak_abs"
    yaw_rate_radps: str = "peak_abs"
    lateral_jerk_mps3: str = "peak_abs"
    yaw_acc_radps2: str = "peak_abs"

    def __post_init__(self):
        for f in fields(self):
            if getattr(self, f.name) not in AGGREGATES:
                raise ValueError(f"{f.name} must be one of {', '.join(AGGREGATES)}, not {getattr(self, f.name)!r}")


def _window(n: int, dt: float, settings: DerivativeFilter) -> int:
    """The Savitzky-Golay window in samples: odd, above the polynomial order, no longer than the run."""
    window = max(settings.polyorder + 2, int(round(settings.window_s / dt)))
    window += 1 - window % 2
    return min(window, n if n % 2 else n - 1)


@functools.lru_cache(maxsize=32)
def _savgol_operators(window: int, polyorder: int) -> tuple[np.ndarray, np.ndarray]:
    """The Savitzky-Golay smoothing kernel, and the edge operator of scipy's ``mode="interp"``.

    Inside, the smoothed value is the convolution with the kernel; in the first half window it is
    the polynomial fitted to the first window of samples, evaluated there: a fixed linear map of
    those samples (the last half window likewise, reversed). Built once per window, it gives
    ``scipy.signal.savgol_filter(..., mode="interp")``'s values without its per-call edge fits.
    """
    from scipy import signal

    vandermonde = np.vander(np.arange(window, dtype=float), polyorder + 1)
    edge = vandermonde[: window // 2] @ np.linalg.pinv(vandermonde)
    return signal.savgol_coeffs(window, polyorder, use="conv"), edge


def smooth(values: np.ndarray, dt: float, settings: DerivativeFilter) -> np.ndarray:
    """Zero-phase smoothing of a uniformly sampled signal."""
    n = len(values)
    if settings.method == "savgol":
        window = _window(n, dt, settings)
        if window <= settings.polyorder:
            return values.copy()
        kernel, edge = _savgol_operators(window, settings.polyorder)
        half = window // 2
        out = np.convolve(values, kernel, mode="same")
        out[:half] = edge @ values[:window]
        out[n - half :] = (edge @ values[::-1][:window])[::-1]
        return out
    return zero_phase_low_pass(values, dt, settings.cutoff_hz, settings.order)


def derivative(t_s: np.ndarray, values: np.ndarray, settings: DerivativeFilter) -> np.ndarray:
    """d(values)/dt of a noisy signal: on a uniform time base, smoothed (zero-phase), central differences."""
    t_s, values = np.asarray(t_s, float), np.asarray(values, float)
    if len(values) < 2:
        return np.zeros(len(values))
    return on_uniform_grid(t_s, values, lambda uniform, dt: np.gradient(smooth(uniform, dt, settings), dt))


def kinematic_lateral_acceleration(vx_mps: np.ndarray, yaw_rate_radps: np.ndarray) -> np.ndarray:
    """v_x·r: the lateral acceleration of steady cornering without side slip, from speed and yaw rate."""
    return np.asarray(vx_mps, dtype=float) * np.asarray(yaw_rate_radps, dtype=float)


def settled_samples(n: int, dt: float, settings: DerivativeFilter) -> int:
    """How many leading samples of an ``n``-sample signal have a derivative that later samples
    cannot change: all but the last half window of Savitzky-Golay's (0.1 s by default) and the
    one sample the central difference reads beyond, all but the last three time constants of the
    Butterworth cut-off. A derivative read while a run is
    still going (the closed loop's executed past) takes only these, so it agrees with the
    derivative of the finished run at every sample it reads."""
    if settings.method == "savgol":
        return max(0, n - _window(n, dt, settings) // 2 - 1) if n > settings.polyorder + 1 else 0
    return settled_after_low_pass(n, dt, settings.cutoff_hz)


def with_sample_indices(samples: pd.DataFrame, settings: DerivativeFilter) -> pd.DataFrame:
    """``samples`` (runs as contiguous blocks of ``run_id``) with the derived per-sample indices added."""
    out = samples.copy(deep=False)
    t = samples["t_s"].to_numpy()
    bounds = np.append(run_blocks(samples), len(samples)) if len(samples) else np.array([0])
    for name, source in DERIVED.items():
        values = samples[source].to_numpy(dtype=float)
        derived = np.concatenate([derivative(t[a:b], values[a:b], settings) for a, b in zip(bounds[:-1], bounds[1:])] or [values[:0]])
        out.insert(out.columns.get_loc("interpolated"), name, derived)
    return out


def running(values, how: str) -> np.ndarray:
    """``how`` over the first k samples, for every k: the aggregate of a manoeuvre so far.

    The one definition of an aggregate: a run's index is the last value (:func:`aggregate`), a
    point of a path is judged on the value at that point (the manoeuvre up to it).
    """
    values = np.asarray(values, dtype=float)
    counts = np.arange(1, len(values) + 1)
    if how == "mean":
        return np.cumsum(values) / counts
    if how == "rms":
        return np.sqrt(np.cumsum(values**2) / counts)
    if how == "peak_abs":
        return np.maximum.accumulate(np.abs(values))
    expanding = pd.Series(np.abs(values) if how == "p95_abs" else values).expanding()
    return (expanding.quantile(0.95) if how == "p95_abs" else expanding.median()).to_numpy()


def _aggregate(values: np.ndarray, starts: np.ndarray, how: str) -> np.ndarray:
    """``how`` over each block of ``values`` beginning at ``starts``: each block's last running value."""
    return np.array([running(block, how)[-1] for block in np.split(values, starts[1:])])


def aggregate(values, how: str) -> float:
    """One run-level number from one run's per-sample values."""
    return float(running(values, how)[-1])


def running_indices(indices: pd.DataFrame, aggregates: Aggregates) -> pd.DataFrame:
    """The five indices of the manoeuvre so far at every row of one run's per-sample ``indices``."""
    return pd.DataFrame({name: running(indices[name].to_numpy(dtype=float), getattr(aggregates, name)) for name in INDEX_COLUMNS}, index=indices.index)


def run_indices(samples: pd.DataFrame, aggregates: Aggregates) -> pd.DataFrame:
    """The five run-level indices, one row per run of ``samples`` (runs as contiguous blocks)."""
    if not len(samples):
        return pd.DataFrame(columns=["session_id", "run_id", *INDEX_COLUMNS])
    starts = run_blocks(samples)
    rows = {k: samples[k].iloc[starts].astype(str).to_numpy() for k in ("session_id", "run_id")}
    rows |= {name: _aggregate(samples[name].to_numpy(dtype=float), starts, getattr(aggregates, name)) for name in INDEX_COLUMNS}
    return pd.DataFrame(rows).sort_values(["session_id", "run_id"], ignore_index=True)
