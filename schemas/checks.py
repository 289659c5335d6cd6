"""Element-wise predicates shared by the schemas (object columns hold values straight from TOML/CSV)."""

from __future__ import annotations

import datetime as dt
import math
import re

import pandas as pd
import pandera.pandas as pa

ID_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


def elementwise(predicate, name: str, error: str) -> pa.Check:
    """A check that applies ``predicate`` to each value of a column (missing values pass)."""

    def check(series: pd.Series) -> pd.Series:
        return series.map(lambda v: v is None or (isinstance(v, float) and math.isnan(v)) or bool(predicate(v)))

    return pa.Check(check, name=name, error=error)


def is_text(value) -> bool:
    return isinstance(value, str) and value.strip() != ""


def is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def is_integer(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def is_positive(value) -> bool:
    return is_number(value) and value > 0


def is_date(value) -> bool:
    if isinstance(value, dt.date):
        return True
    if not isinstance(value, str):
        return False
    try:
        dt.date.fromisoformat(value)
    except ValueError:
        return False
    return True


def id_check() -> pa.Check:
    def check(series: pd.Series) -> pd.Series:
        text = series.map(lambda v: v if isinstance(v, str) else "")  # non-text is no id
        return series.isna() | text.str.fullmatch(ID_PATTERN.pattern)

    return pa.Check(check, name="id_pattern", error=f"must match {ID_PATTERN.pattern}")


def required(*checks: pa.Check, required_: bool = True) -> pa.Column:
    """An object column that must be present and non-null, with the given element checks."""
    return pa.Column(object, checks=list(checks), nullable=False, required=required_)


def optional(*checks: pa.Check) -> pa.Column:
    return pa.Column(object, checks=list(checks), nullable=True, required=False)


def presence_schema(rule: str, error: str, name: str) -> pa.DataFrameSchema:
    """A frame with one row per thing that must exist and a boolean ``present`` column."""
    return pa.DataFrameSchema({"present": pa.Column(bool, pa.Check(lambda s: s, name=rule, error=error))}, name=name)
