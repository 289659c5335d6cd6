"""Failures found in raw input, and their translation from pandera's reports.

A failure names the file, the column, the row (or time), the rule and the offending value, so
that a test engineer can find it in the raw file without reading any code.
"""

from __future__ import annotations

import ast
import math
from dataclasses import asdict, dataclass
from typing import Any, Callable

import numpy as np
import pandas as pd

# pandera's own check names, as the rules the data-format page documents.
BUILTIN_RULES = {
    "column_in_dataframe": "required_column",
    "column_in_schema": "known_column",
    "not_nullable": "not_null",
}
RULE_MESSAGES = {
    "required_column": "a required column is missing",
    "known_column": "not a known key or column",
    "not_null": "a value is required here",
    "numeric": "must be a number",
    "dtype": "has the wrong type",
}
MAX_CASES_PER_RULE = 20


@dataclass(frozen=True)
class Failure:
    """One broken rule in one place of one raw file."""

    file: str
    rule: str
    message: str
    column: str | None = None
    row: int | None = None
    time_s: float | None = None
    value: Any = None
    run_id: str | None = None
    value_si: float | None = None

    def as_dict(self) -> dict:
        """The failure as JSON can hold it, without its empty fields."""
        found = {k: jsonable(v) for k, v in asdict(self).items()}
        return {k: v for k, v in found.items() if v is not None}

    def describe(self) -> str:
        """One readable line: where, which rule, what was found."""
        where = [self.file]
        if self.column is not None:
            where.append(f"column {self.column!r}")
        if self.row is not None:
            where.append(f"row {self.row}")
        if self.time_s is not None:
            where.append(f"t={self.time_s:g} s")
        found = ""
        if self.value is not None:
            si = "" if self.value_si is None or self.value_si == self.value else f", {self.value_si:g} in SI units"
            found = f" (found {self.value!r}{si})"
        return f"{', '.join(where)}: [{self.rule}] {self.message}{found}"


def jsonable(value: Any) -> Any:
    """A value as JSON can hold it: numpy scalars unwrapped, non-finite floats spelled out."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else str(value)
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)


def _schema_checks(schema) -> dict[str, tuple[str, str]]:
    """Each check of a schema, found by its name or by its error text (pandera reports either)."""
    checks = {}
    for check in [*schema.checks, *(c for column in schema.columns.values() for c in column.checks)]:
        checks[check.name] = checks[check.error] = (check.name, check.error)
    return checks


def _rule(check: str, checks: dict[str, tuple[str, str]]) -> tuple[str, str]:
    """The rule's name and message for a check as pandera reports it."""
    if check in checks:
        return checks[check]
    if check.startswith("coerce_dtype"):
        rule = "numeric"
    elif check.startswith("dtype("):
        rule = "dtype"
    else:
        rule = BUILTIN_RULES.get(check, check)
    return rule, RULE_MESSAGES.get(rule, check)


def _index(value: Any, multi: bool) -> Any:
    """The index entry of a failure case; pandera reports a MultiIndex entry as the text of its tuple."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if multi and isinstance(value, str):
        return ast.literal_eval(value)
    return value.item() if isinstance(value, np.generic) else value


def validate(schema, frame: pd.DataFrame, locate: Callable[[dict], Failure | list[Failure]]) -> list[Failure]:
    """Validate ``frame`` lazily and turn every failure case into a :class:`Failure`.

    ``locate`` receives ``{rule, message, column, index, value}`` and places it in a file (one
    failure, or a list where one case stands for several places). Past
    MAX_CASES_PER_RULE cases of one rule in one column of one run, the rest are counted in one
    more failure without a row.
    """
    import pandera.errors

    try:
        schema.validate(frame, lazy=True)
    except pandera.errors.SchemaErrors as errors:
        checks = _schema_checks(schema)
        cases = errors.failure_cases.copy()
        multi = isinstance(frame.index, pd.MultiIndex)
        cases["index"] = cases["index"].map(lambda value: _index(value, multi))
        # One group per run (a MultiIndex's first level) or per row (a flat index), column and
        # check: a run logged in the wrong unit breaks a range rule on every sample, and twenty of
        # them say it. A flat frame's rows are kept out one by one, so none of theirs is cut.
        cases["group"] = cases["index"].map(lambda i: i[0] if isinstance(i, tuple) else i)
        cases["column"] = cases["column"].where(cases["column"].map(lambda c: isinstance(c, str)), None)
        cases["check"] = cases["check"].astype(str)
        keys = ["group", "column", "check"]
        rank = cases.groupby(keys, sort=False, dropna=False).cumcount()
        found: list[Failure] = []

        def add(case: dict) -> None:
            failure = locate(case)
            found.extend(failure if isinstance(failure, list) else [failure])

        for case in cases[rank < MAX_CASES_PER_RULE].itertuples(index=False):
            rule, message = _rule(case.check, checks)
            column, value = case.column, case.failure_case
            if rule in ("required_column", "known_column"):
                column, value = str(value), None
            add({"rule": rule, "message": message, "column": column, "index": case.index, "value": jsonable(value)})
        rest = cases[rank >= MAX_CASES_PER_RULE].groupby(keys, sort=False, dropna=False).size()
        for (group, column, check), count in rest.items():
            add(
                {
                    "rule": _rule(check, checks)[0],
                    "message": f"{count} more rows break this rule",
                    "column": column,
                    "index": None if pd.isna(group) else (group, None) if multi else group,
                    "value": None,
                }
            )
        return sorted(set(found), key=lambda f: (f.file, f.run_id or "", f.row or 0, f.column or "", f.rule))
    return []
