"""Schema for ``questionnaire.csv``: one row per run, five integer answers on the session's scale.

The file is read as text so that a bad answer is reported as it was written ("7.5", "x").
"""

from __future__ import annotations

import pandas as pd
import pandera.pandas as pa

from schemas.checks import elementwise, id_check, required

ITEMS: tuple[str, ...] = ("q1", "q2", "q3", "q4", "q5")
COLUMNS: tuple[str, ...] = ("run_id", "driver_id") + ITEMS


def parse_answer(text) -> int | None:
    """The integer an answer cell holds ("7" or "7.0"), or None when it holds no integer."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return int(value) if value.is_integer() else None


def questionnaire_schema(scale: tuple[int, int], run_drivers: dict[str, str]) -> pa.DataFrameSchema:
    """Rows must name a run of the session, once, with its driver, and answer every item on ``scale``.

    The frame is indexed by (row, run_id), the row counted from 1 after the header.
    ``run_drivers`` maps each run id declared in ``session.toml`` to its driver id.
    """
    low, high = scale
    answer = [
        elementwise(lambda v: parse_answer(v) is not None, "answer_integer", "must be an integer"),
        elementwise(
            lambda v: parse_answer(v) is None or low <= parse_answer(v) <= high,
            "answer_on_scale",
            f"must be on the session's scale {low}..{high}",
        ),
    ]
    return pa.DataFrameSchema(
        {
            "run_id": required(
                id_check(),
                elementwise(lambda v: v in run_drivers, "has_run", "names no run of session.toml"),
                pa.Check(lambda s: ~s.duplicated(keep=False), name="one_row_per_run", error="a run has more than one row"),
            ),
            "driver_id": required(
                id_check(),
                pa.Check(
                    lambda s: pd.Series(
                        [run_drivers.get(r, d) == d for r, d in zip(s.index.get_level_values("run_id"), s)], index=s.index
                    ),
                    name="driver_matches_run",
                    error="differs from the run's driver in session.toml",
                ),
            ),
            **{item: required(*answer) for item in ITEMS},
        },
        strict=True,
        name="questionnaire.csv",
    )
