"""The questionnaire's score and label: AHP-weighted answers, cut into good / normal / poor.

The five items are weighted by the analytic hierarchy process (:mod:`pipeline.ahp`). The project
ships a pairwise-comparison matrix on Saaty's scale whose weights round to the paper's
0.09 / 0.18 / 0.18 / 0.18 / 0.37 (CR 0.019); a configuration may give another matrix or the
weights themselves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from pipeline import ahp
from schemas.labels import LABELS
from schemas.questionnaire import ITEMS

#: Items q1..q5. Row i: how much more item i matters than each item j (Saaty's scale). The overall
#: safety item q5 dominates; q2-q4 (sideways push, smoothness, stability) matter about equally and
#: twice as much as q1 (speed). Weights 0.0889, 0.1775, 0.1775, 0.1827, 0.3734; lambda_max 5.083,
#: CR 0.0185. The paper publishes its weights, not its matrix: this is the closest consistent
#: matrix on Saaty's scale we found whose weights round to them.
DEFAULT_MATRIX = (
    (1.0, 1 / 2, 1 / 2, 1 / 3, 1 / 3),
    (2.0, 1.0, 1.0, 1.0, 1 / 2),
    (2.0, 1.0, 1.0, 1.0, 1 / 2),
    (3.0, 1.0, 1.0, 1.0, 1 / 3),
    (3.0, 2.0, 2.0, 3.0, 1.0),
)
WEIGHT_SUM_TOLERANCE = 1e-6
SCORE_DECIMALS = 9  # a weighted mean that is exactly on a threshold stays on it despite float error


@dataclass(frozen=True)
class QuestionnaireSettings:
    """How answers become a score (``[dataset.questionnaire]``).

    Attributes
    ----------
    matrix : tuple of tuple of float
        The items' pairwise-comparison matrix (q1..q5); its AHP weights are used.
    weights : tuple of float
        The weights themselves, instead of the matrix (empty: use the matrix). Positive, sum 1.
    cr_limit : float
        The largest consistency ratio accepted for the matrix.
    score_scale : tuple of float
        The scale the score is expressed on; each session's answers are mapped linearly from its
        own questionnaire scale onto it, so sessions with different scales compare.
    """

    matrix: tuple[tuple[float, ...], ...] = DEFAULT_MATRIX
    weights: tuple[float, ...] = ()
    cr_limit: float = ahp.DEFAULT_CR_LIMIT
    score_scale: tuple[float, float] = (1.0, 10.0)

    def __post_init__(self):
        if len(self.score_scale) != 2 or not self.score_scale[0] < self.score_scale[1]:
            raise ValueError(f"score_scale must be [lowest, highest], got {list(self.score_scale)}")
        item_weights(self)  # a bad matrix or bad weights fail when the settings load


@dataclass(frozen=True)
class LabelThresholds:
    """Where the score is cut into labels (``[dataset.labels]``), on the score scale.

    ``good`` from ``good_from`` up; ``poor`` below ``poor_below``; ``normal`` between. On the
    default 1-10 scale: 7 means the weighted answers sit in the top third of the scale (clear
    agreement that the run felt fine); below 5 they fall under the scale's midpoint of 5.5 (more
    unease than confidence). The paper does not publish its cut points.
    """

    good_from: float = 7.0
    poor_below: float = 5.0

    def __post_init__(self):
        if not self.poor_below <= self.good_from:
            raise ValueError(f"poor_below ({self.poor_below}) must not exceed good_from ({self.good_from})")


def item_weights(settings: QuestionnaireSettings) -> tuple[np.ndarray, ahp.AhpResult | None]:
    """The five item weights and, when they come from the matrix, its AHP analysis.

    Raises ``ValueError`` (:class:`pipeline.ahp.AhpError`, :class:`pipeline.ahp.InconsistentMatrix`)
    for a bad matrix and for weights that are not five positive numbers summing to 1.
    """
    if settings.weights:
        w = np.array(settings.weights, dtype=float)
        if len(w) != len(ITEMS) or not np.all(w > 0) or abs(w.sum() - 1.0) > WEIGHT_SUM_TOLERANCE:
            raise ValueError(f"weights must be {len(ITEMS)} positive numbers that sum to 1, got {list(settings.weights)}")
        return w, None
    if len(settings.matrix) != len(ITEMS):
        raise ValueError(f"the matrix must compare the {len(ITEMS)} items {', '.join(ITEMS)}: {len(ITEMS)} rows, got {len(settings.matrix)}")
    result = ahp.analyse(settings.matrix, settings.cr_limit)
    return np.array(result.weights), result


def scores(answers: pd.DataFrame, weights: np.ndarray, score_scale: tuple[float, float]) -> pd.Series:
    """Weighted sum of the items, each answer first mapped from its session's scale onto ``score_scale``.

    ``answers`` has columns q1..q5, ``scale_min`` and ``scale_max``.
    """
    low, high = score_scale
    span = (answers["scale_max"] - answers["scale_min"]).to_numpy(float)[:, None]
    mapped = low + (answers[list(ITEMS)].to_numpy(float) - answers["scale_min"].to_numpy(float)[:, None]) * (high - low) / span
    return pd.Series(np.round(mapped @ weights, SCORE_DECIMALS), index=answers.index, name="score")


def labels(score: pd.Series, thresholds: LabelThresholds) -> pd.Series:
    """``good`` / ``normal`` / ``poor`` per score."""
    label = np.where(score >= thresholds.good_from, "good", np.where(score < thresholds.poor_below, "poor", "normal"))
    return pd.Series(pd.Categorical(label, categories=LABELS), index=score.index, name="label")
