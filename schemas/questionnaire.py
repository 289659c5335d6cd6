"""Schema for the questionnaire (``questionnaire.csv`` or ``.xlsx``): one row per run, five
integer answers on the session's scale.

The file is read as text so that a bad answer is reported as it was written ("7.5", "x").
"""

from __future__ import annotations

import math

import pandas as pd
import pandera.pandas as pa

from schemas.checks import id_check, required

ITEMS: tuple[str, ...] = ("q1", "q2", "q3", "q4", "q5")
COLUMNS: tuple[str, ...] = ("run_id", "driver_id") + ITEMS


def _answer(text) -> float:
    try:
        value = float(text)
    except (TypeError, ValueError):
        return math.nan
    return value if value.is_integer() else math.nan


def parse_answers(cells: pd.Series, decimal: str = ".") -> pd.Series:
    """The integers answer cells hold ("7" or "7.0", "7,0" with a decimal comma); NaN where a cell holds no integer."""
    if decimal != ".":
        cells = cells.map(lambda v: v.replace(decimal, ".") if isinstance(v, str) else v)
    return cells.map(_answer).astype(float)


def _on_scale(values: pd.Series, low: int, high: int) -> pd.Series:
    """An integer answer lies on the scale; a cell without one is answer_integer's to report."""
    return values.isna() | values.between(low, high)


def questionnaire_schema(
    scale: tuple[int, int], run_drivers: dict[str, str], expected_drivers: pd.Series, decimal: str = "."
) -> pa.DataFrameSchema:
    """Rows must name a run of the session, once, with its driver, and answer every item on ``scale``.

    The frame is indexed by row, counted from 1 after the header. ``run_drivers`` maps each run id
    declared in ``session.toml`` to its driver id; ``expected_drivers`` is, per row, the driver of
    the run the row names (missing where it names none). ``decimal`` is the file's decimal separator.
    """
    low, high = scale
    answer = [
        pa.Check(lambda s: parse_answers(s, decimal).notna(), name="answer_integer", error="must be an integer"),
        pa.Check(
            lambda s: _on_scale(parse_answers(s, decimal), low, high),
            name="answer_on_scale",
            error=f"must be on the session's scale {low}..{high}",
        ),
    ]
    return pa.DataFrameSchema(
        {
            "run_id": required(
                id_check(),
                pa.Check(lambda s: s.isin(list(run_drivers)), name="has_run", error="names no run of session.toml"),
                pa.Check(lambda s: ~s.duplicated(keep=False), name="one_row_per_run", error="a run has more than one row"),
            ),
            "driver_id": required(
                id_check(),
                pa.Check(
                    lambda s: expected_drivers.reindex(s.index).isna() | (expected_drivers.reindex(s.index) == s),
                    name="driver_matches_run",
                    error="differs from the run's driver in session.toml",
                ),
            ),
            **{item: required(*answer) for item in ITEMS},
        },
        strict=True,
        name="questionnaire",
    )
