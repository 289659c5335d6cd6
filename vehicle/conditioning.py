"""Signal conditioning before the indices: the IMU's mounting, gravity, a zero-phase low-pass.

The run-level indices are peaks of a car's lateral motion, and a peak of a raw IMU signal is a
peak of its vibration: on a real highway log (``docs/data-format.md``, "Signal conditioning") the
raw lateral acceleration peaks at 3.18 m/s² where v_x·r, the lateral acceleration of the path
the car drove, peaks at 0.64 m/s². Three steps, in this order, each defined once here:

1. **Mounting**: an IMU whose frame is rotated against the vehicle's (roll, pitch, yaw of the
   sensor frame in ISO 8855 vehicle axes, ``[logger] imu_mounting_deg``) has its acceleration and
   yaw rate rotated into the vehicle's axes (:func:`imu_to_vehicle`).
2. **Gravity**: where the body's roll and pitch angles are logged (``roll_rad``, ``pitch_rad``),
   the part of gravity that a tilted accelerometer reads is taken out (:func:`gravity_removed`).
3. **Low-pass**: a Butterworth low-pass run forwards and backwards (zero-phase, so a peak stays
   where it was) on the dynamic signals (:data:`LOW_PASSED`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np
import pandas as pd

from schemas.units import si_factor

GRAVITY_MPS2 = si_factor("g")
#: The signals the low-pass conditions: the inertial signals the indices and the plausibility
#: rules read. The speed (its index is its mean, which a low-pass leaves as it is), positions,
#: heading and steering are left as logged.
LOW_PASSED = ("ax_mps2", "ay_mps2", "yaw_rate_radps")
#: The IMU's canonical signals, in the sensor's axes before :func:`imu_to_vehicle`.
IMU_SIGNALS = ("ax_mps2", "ay_mps2", "az_mps2", "yaw_rate_radps")
#: A coefficient of the mounting rotation below this is an exact zero (cos 90° is 6e-17).
_NEGLIGIBLE = 1e-9
#: Below this |cos| between the sensor's z axis and the vehicle's, the z gyro no longer sees the
#: yaw rate well, nor can a missing vertical accelerometer be stood in for (z axis over 60° off).
_MIN_VERTICAL_COSINE = 0.5


@dataclass(frozen=True)
class Conditioning:
    """How the canonical signals are conditioned before the indices (``[ingest.conditioning]``).

    Attributes
    ----------
    low_pass : bool
        Low-pass the dynamic signals (:data:`LOW_PASSED`) before the per-sample indices and the
        run-level peaks (default on). Mounting and gravity are always applied where declared.
    cutoff_hz : float
        The Butterworth cut-off, 3 Hz by default: where a car's lateral motion ends and the
        vibration of body, wheels and engine begins. On the real log a_y follows v_x·r up to 2 Hz
        (coherence 0.3–0.8) and no longer above 3 Hz (0.1–0.2, v_x·r's power 30–200× below
        a_y's); at 3 Hz the filter keeps 96 % at 2 Hz and 2 % at 5 Hz. It brings the real log's
        peak |a_y| from 5× v_x·r's to within 1 % of it and moves the simulated sessions' peak
        |a_y| by 0.5 % (median); 2 Hz would cut the simulated 30 km/h lane change's true peak
        lateral jerk by 40 % (3 Hz: 25 %), 5 Hz leave the real log's peak |a_y| at 1.6× v_x·r's.
    order : int
        The Butterworth order, 4: run forwards and backwards, the magnitude response is
        1 / (1 + (f / cutoff)^8), flat (> 99.6 %) to half the cut-off and 1/2 at the cut-off.
    """

    low_pass: bool = True
    cutoff_hz: float = 3.0
    order: int = 4

    def __post_init__(self):
        if not (self.cutoff_hz > 0 and self.order >= 1):
            raise ValueError(f"cutoff_hz must be > 0 and order >= 1, not {self.cutoff_hz!r} and {self.order!r}")


def run_blocks(samples: pd.DataFrame) -> np.ndarray:
    """Start row of each run: runs are contiguous blocks of ``run_id`` (and ``session_id``, if there)."""
    keys = [pd.factorize(samples[k])[0] for k in ("session_id", "run_id") if k in samples]
    change = np.zeros(len(samples), dtype=bool)
    change[0] = True
    for key in keys:
        change[1:] |= key[1:] != key[:-1]
    return np.flatnonzero(change)


def on_uniform_grid(t_s: np.ndarray, values: np.ndarray, operation: Callable[[np.ndarray, float], np.ndarray]) -> np.ndarray:
    """``operation(values, dt)`` of a uniformly sampled signal, for a signal logged at ``t_s``
    (``values`` one signal, or one per column, each along the time axis 0).

    The signal is taken onto a uniform time base at its median interval (linear interpolation;
    the identity for a uniformly logged run), operated on, and read back at the logged times, so
    that a filter's frequencies are those of the real intervals of a jittered time base.
    """
    t_s, values = np.asarray(t_s, float), np.asarray(values, float)
    dt = float(np.median(np.diff(t_s)))
    grid = t_s[0] + dt * np.arange(int(round((t_s[-1] - t_s[0]) / dt)) + 1)
    if len(grid) == len(t_s) and np.allclose(grid, t_s, rtol=0.0, atol=1e-6 * dt):
        return operation(values, dt)  # logged uniformly: nothing to resample

    def interp(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
        return np.interp(x, xp, fp) if fp.ndim == 1 else np.column_stack([np.interp(x, xp, column) for column in fp.T])

    return interp(t_s, grid, operation(interp(grid, t_s, values), dt))


def zero_phase_low_pass(values: np.ndarray, dt: float, cutoff_hz: float, order: int) -> np.ndarray:
    """A Butterworth low-pass of ``order`` at ``cutoff_hz``, run forwards and backwards along axis 0.

    The magnitude response is 1 / (1 + (f / cutoff_hz)^(2 order)) and the phase zero. A cut-off at
    or above the Nyquist frequency leaves the signal as it is (it holds nothing above it).
    """
    from scipy import signal

    values = np.asarray(values, float)
    if cutoff_hz >= 0.5 / dt or len(values) < 2:
        return values.copy()
    sos = _butterworth(order, cutoff_hz, dt)
    return signal.sosfiltfilt(sos, values, axis=0, padlen=min(3 * (2 * len(sos) + 1), len(values) - 1))


def settled_after_low_pass(n: int, dt: float, cutoff_hz: float) -> int:
    """How many leading samples of an ``n``-sample signal a zero-phase low-pass at ``cutoff_hz``
    of later samples leaves as they will be: all but the last three time constants of the
    cut-off (0.16 s at 3 Hz)."""
    return max(0, n - int(np.ceil(3.0 / (2 * np.pi * cutoff_hz * dt))))


def settled_low_pass_samples(n: int, dt: float, settings: Conditioning) -> int:
    """:func:`settled_after_low_pass` for the conditioning's low-pass (all ``n`` when it is off)."""
    return settled_after_low_pass(n, dt, settings.cutoff_hz) if settings.low_pass else n


@functools.lru_cache(maxsize=64)
def _butterworth(order: int, cutoff_hz: float, dt: float) -> np.ndarray:
    """The filter's second-order sections, designed once per sample interval (the design takes
    ten times as long as filtering a 20 s run)."""
    from scipy import signal

    return signal.butter(order, cutoff_hz, fs=1.0 / dt, output="sos")


def mounting_rotation(roll_deg: float = 0.0, pitch_deg: float = 0.0, yaw_deg: float = 0.0) -> np.ndarray:
    """The sensor frame's orientation in the vehicle frame: v_vehicle = R · v_sensor.

    R = R_z(yaw) R_y(pitch) R_x(roll), ISO 8855 angles (roll positive right side down, pitch
    positive nose down, yaw positive counter-clockwise seen from above). A sensor with y right and
    z down (x forward) is ``roll_deg = 180``.
    """
    roll, pitch, yaw = np.radians([roll_deg, pitch_deg, yaw_deg])
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    r_x = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    r_y = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    r_z = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return r_z @ r_y @ r_x


def mounting_problem(rotation: np.ndarray, mapped: set[str]) -> str | None:
    """Why ``rotation`` cannot bring the mapped IMU signals into vehicle axes, or None.

    The vehicle's a_y (and a_x, where mapped) mixes every sensor axis with a coefficient of R; a
    missing ``az_mps2`` is stood in for while the sensor's z axis stays within 60° of the
    vehicle's, which the z gyro needs as well to see the yaw rate.
    """
    axes = IMU_SIGNALS[:3]
    if abs(rotation[2, 2]) < _MIN_VERTICAL_COSINE:
        return "the sensor's z axis is more than 60° from the vehicle's: its z gyro does not measure the yaw rate"
    needed = {axes[k] for row in (0, 1) if axes[row] in mapped for k in range(3) if abs(rotation[row, k]) > _NEGLIGIBLE}
    if "az_mps2" in needed and "az_mps2" not in mapped:
        needed |= {axes[k] for k in (0, 1) if abs(rotation[2, k]) > _NEGLIGIBLE}
        needed.discard("az_mps2")
    missing = sorted(needed - mapped)
    return f"the rotation mixes {', '.join(missing)} into the vehicle's acceleration: map the sensor's {', '.join(missing)}" if missing else None


def imu_to_vehicle(samples: pd.DataFrame, rotation: np.ndarray) -> pd.DataFrame:
    """``samples`` with the IMU's signals (:data:`IMU_SIGNALS`, sensor axes) in vehicle axes.

    The accelerometer's reading f is rotated, f_vehicle = R · f_sensor. Where ``az_mps2`` is not
    logged, the vehicle's vertical specific force is taken as g (level driving, no heave) and the
    sensor's z reading solved from it. Only the sensor's z gyro is logged: with the car's roll and
    pitch rates taken as zero, it reads R_zz · r, so r = r_sensor / R_zz. A rotation that is the
    identity returns ``samples`` unchanged; :func:`mounting_problem` says first whether it can be applied.
    """
    if np.allclose(rotation, np.eye(3), rtol=0.0, atol=_NEGLIGIBLE):
        return samples
    out = samples.copy()
    n = len(samples)
    f = [samples[name].to_numpy(float) if name in samples else np.full(n, np.nan) for name in IMU_SIGNALS[:3]]

    def mixed(row: int, readings: list[np.ndarray]) -> np.ndarray:
        return sum((rotation[row, k] * readings[k] for k in range(3) if abs(rotation[row, k]) > _NEGLIGIBLE), np.zeros(n))

    if "az_mps2" not in samples:
        f[2] = (GRAVITY_MPS2 - mixed(2, [f[0], f[1], np.zeros(n)])) / rotation[2, 2]
    for row, name in enumerate(IMU_SIGNALS[:3]):
        if name in samples:
            out[name] = mixed(row, f)
    if "yaw_rate_radps" in samples:
        out["yaw_rate_radps"] = samples["yaw_rate_radps"].to_numpy(float) / rotation[2, 2]
    return out


def gravity_removed(samples: pd.DataFrame) -> pd.DataFrame:
    """``samples`` with gravity taken out of ``ax_mps2`` and ``ay_mps2`` where roll and pitch are logged.

    A body at roll φ and pitch θ (ISO 8855) reads the specific force f = a + g · up, with the
    earth's up in body axes (−sin θ, sin φ cos θ, cos φ cos θ): a_x = f_x + g sin θ,
    a_y = f_y − g sin φ cos θ. A missing angle counts as zero; ``az_mps2`` stays as measured.
    """
    if "roll_rad" not in samples and "pitch_rad" not in samples:
        return samples
    out = samples.copy()
    n = len(samples)
    roll = np.nan_to_num(samples["roll_rad"].to_numpy(float)) if "roll_rad" in samples else np.zeros(n)
    pitch = np.nan_to_num(samples["pitch_rad"].to_numpy(float)) if "pitch_rad" in samples else np.zeros(n)
    if "ax_mps2" in samples:
        out["ax_mps2"] = samples["ax_mps2"].to_numpy(float) + GRAVITY_MPS2 * np.sin(pitch)
    out["ay_mps2"] = samples["ay_mps2"].to_numpy(float) - GRAVITY_MPS2 * np.sin(roll) * np.cos(pitch)
    return out


def low_passed(samples: pd.DataFrame, settings: Conditioning) -> pd.DataFrame:
    """``samples`` (runs as contiguous blocks) with :data:`LOW_PASSED` low-passed run by run
    (:func:`low_passed_run`)."""
    names = [n for n in LOW_PASSED if n in samples]
    if not settings.low_pass or not len(samples) or not names:
        return samples
    out = samples.copy()
    t = samples["t_s"].to_numpy(float)
    values = samples[names].to_numpy(float)
    bounds = np.append(run_blocks(samples), len(samples))
    filtered = values.copy()
    for a, b in zip(bounds[:-1], bounds[1:]):
        filtered[a:b] = low_passed_run(t[a:b], values[a:b], settings)
    out[names] = filtered
    return out


def low_passed_run(t_s: np.ndarray, values: np.ndarray, settings: Conditioning) -> np.ndarray:
    """One run's signals (a column each, logged at ``t_s``) low-passed, as :func:`low_passed`
    does run by run. A signal the run lacks (missing throughout: an optional channel its file
    does not have) stays missing."""
    values = np.asarray(values, float)
    filtered = values.copy()
    present = np.isfinite(values).all(axis=0)
    if settings.low_pass and len(values) > 1 and present.any():

        def low_pass(block: np.ndarray, dt: float) -> np.ndarray:
            return zero_phase_low_pass(block, dt, settings.cutoff_hz, settings.order)

        filtered[:, present] = on_uniform_grid(t_s, values[:, present], low_pass)
    return filtered


def conditioned(samples: pd.DataFrame, settings: Conditioning, mounting_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> pd.DataFrame:
    """The canonical ``samples`` in vehicle axes, without gravity, low-passed: what the indices read."""
    return low_passed(gravity_removed(imu_to_vehicle(samples, mounting_rotation(*mounting_deg))), settings)
