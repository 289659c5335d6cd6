"""The simulated data logger: its own channel names and units, noise, bias, quantisation, files.

The logger records what the plant did the way a test-track logger would: speed in km/h,
accelerations in g from an IMU whose y axis points right, yaw rate in deg/s, the steering-wheel
angle in degrees, and GNSS position and heading. ``session.toml`` declares all of it, so
ingestion converts once, as it would for a real logger.
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from fieldsim.settings import Logger
from foundation import __version__

G = 9.80665


@dataclass(frozen=True)
class LoggerChannel:
    """One logged channel: how it maps to a canonical signal and how it is measured."""

    name: str
    canonical: str
    unit: str
    per_si: float  # logger units per SI unit, sign included
    noise: float
    bias: float
    quantum: float
    gnss: bool = False  # in MDF4, the GNSS group at its own rate
    sign: int = 1
    scale: float = 1.0

    @property
    def decimals(self) -> int:
        return max(0, -math.floor(math.log10(self.quantum) + 1e-9))

    def toml_entry(self) -> dict:
        entry: dict = {"canonical": self.canonical, "unit": self.unit}
        if self.sign != 1:
            entry["sign"] = self.sign
        if self.scale != 1.0:
            entry["scale"] = self.scale
        return entry


TIME_CHANNEL = "Time"


def channels(logger: Logger) -> list[LoggerChannel]:
    """The logger's channels (after ``Time``), in file order."""
    deg = 180 / math.pi
    return [
        LoggerChannel("VehicleSpeed", "vx_mps", "km/h", 3.6, logger.speed_noise_kmh, 0.0, logger.speed_quantum_kmh),
        LoggerChannel("AccX", "ax_mps2", "g", 1 / G, logger.acceleration_noise_g, logger.acceleration_bias_g, logger.acceleration_quantum_g),
        # the IMU's y axis points to the right: the logger records -a_y
        LoggerChannel("AccY", "ay_mps2", "g", -1 / G, logger.acceleration_noise_g, logger.acceleration_bias_g, logger.acceleration_quantum_g, sign=-1),
        LoggerChannel("YawRate", "yaw_rate_radps", "deg/s", deg, logger.yaw_rate_noise_degps, logger.yaw_rate_bias_degps, logger.yaw_rate_quantum_degps),
        LoggerChannel(
            "SteeringWheelAngle", "steer_rad", "deg", deg * logger.steering_ratio, logger.steering_wheel_noise_deg, 0.0, logger.steering_wheel_quantum_deg, scale=1 / logger.steering_ratio
        ),
        LoggerChannel("PosX", "x_m", "m", 1.0, logger.position_noise_m, 0.0, logger.position_quantum_m, gnss=True),
        LoggerChannel("PosY", "y_m", "m", 1.0, logger.position_noise_m, 0.0, logger.position_quantum_m, gnss=True),
        LoggerChannel("Heading", "psi_rad", "deg", deg, logger.heading_noise_deg, 0.0, logger.heading_quantum_deg, gnss=True),
    ]


def channel_map(logger: Logger) -> dict[str, dict]:
    """The ``[channels]`` table of ``session.toml``."""
    return {TIME_CHANNEL: {"canonical": "t_s", "unit": "s"}, **{c.name: c.toml_entry() for c in channels(logger)}}


def biases(logger: Logger, rng: np.random.Generator) -> dict[str, float]:
    """One session's sensor biases, in logger units (uniform within ± each channel's bias)."""
    return {c.name: float(rng.uniform(-c.bias, c.bias)) for c in channels(logger)}


def record(truth: pd.DataFrame, logger: Logger, session_biases: dict[str, float], rng: np.random.Generator) -> pd.DataFrame:
    """The logger's record of ``truth`` (plant signals at the logger's rate): noisy, biased, quantised."""
    out = {TIME_CHANNEL: np.round(truth["t_s"].to_numpy(), 6)}
    for c in channels(logger):
        measured = truth[c.canonical].to_numpy() * c.per_si + session_biases[c.name] + rng.normal(0.0, c.noise, len(truth))
        out[c.name] = np.round(measured / c.quantum) * c.quantum + 0.0  # + 0.0: no "-0.0"
    return pd.DataFrame(out)


def write_csv(path: Path, record_frame: pd.DataFrame, logger: Logger) -> None:
    """CSV with each channel at its quantum's decimals (so files are the same on every machine)."""
    decimals = {TIME_CHANNEL: math.ceil(math.log10(logger.rate_hz) - 1e-9), **{c.name: c.decimals for c in channels(logger)}}
    columns = [[f"{v:.{decimals[name]}f}" for v in record_frame[name].to_numpy()] for name in record_frame.columns]
    lines = [",".join(record_frame.columns), *(",".join(row) for row in zip(*columns))]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def write_mdf(path: Path, record_frame: pd.DataFrame, logger: Logger, start_time: dt.datetime) -> None:
    """MDF4 with two channel groups: dynamics at the logger's rate, GNSS at its own (lower) rate.

    The header's start time and the file-history entry carry ``start_time`` rather than the clock,
    so the same record gives the same bytes.
    """
    from asammdf import MDF, Signal
    from asammdf.blocks.v4_blocks import FileHistory

    time = record_frame[TIME_CHANNEL].to_numpy()
    step = int(round(logger.rate_hz / logger.gnss_rate_hz))
    mdf = MDF(version="4.10")
    mdf.header.start_time = start_time
    history = FileHistory()
    history.abs_time = int(start_time.timestamp()) * 10**9
    history.comment = (
        "<FHcomment><TX>simulated by drivefeel simulate-sessions</TX><tool_id>drivefeel</tool_id>"
        f"<tool_vendor>drivefeel</tool_vendor><tool_version>{__version__}</tool_version></FHcomment>"
    )
    mdf.file_history.append(history)
    for gnss in (False, True):
        rows = slice(None, None, step) if gnss else slice(None)
        mdf.append(
            [Signal(record_frame[c.name].to_numpy()[rows], time[rows], name=c.name, unit=c.unit) for c in channels(logger) if c.gnss == gnss],
            comment="GNSS receiver" if gnss else "vehicle dynamics",
        )
    mdf.save(path, overwrite=True, compression=2, add_history_block=False)
    mdf.close()
