"""Schema for ``questionnaire.csv``: one row per run, five integer answers on the session's scale.

The file is read as text so that a bad answer is reported as it was written ("7.5", "x").
"""

from __future__ import annotations

import pandas as pd
import pandera.pandas as pa

from schemas.checks import id_check, required

ITEMS: tuple[str, ...] = ("q1", "q2", "q3", "q4", "q5")
COLUMNS: tuple[str, ...] = ("run_id", "driver_id") + ITEMS


def parse_answers(cells: pd.Series) -> pd.Series:
    """The integers answer cells hold ("7" or "7.0"); NaN where a cell holds no integer."""
    values = pd.to_numeric(cells, errors="coerce").astype(float)
    return values.where(values % 1 == 0)


def questionnaire_schema(scale: tuple[int, int], run_drivers: dict[str, str]) -> pa.DataFrameSchema:
    """Rows must name a run of the session, once, with its driver, and answer every item on ``scale``.

    The frame is indexed by (row, run_id), the row counted from 1 after the header.
    ``run_drivers`` maps each run id declared in ``session.toml`` to its driver id.
    """
    low, high = scale
    answer = [
        pa.Check(lambda s: parse_answers(s).notna(), name="answer_integer", error="must be an integer"),
        pa.Check(
            lambda s: parse_answers(s).isna() | parse_answers(s).between(low, high),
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
                    lambda s: pd.Series(s.index.get_level_values("run_id").map(run_drivers), index=s.index).fillna(s) == s,
                    name="driver_matches_run",
                    error="differs from the run's driver in session.toml",
                ),
            ),
            **{item: required(*answer) for item in ITEMS},
        },
        strict=True,
        name="questionnaire.csv",
    )
