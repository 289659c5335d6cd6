"""Settings of the models stage (``[models]``, ``[models.cv]``): plain dataclasses, cheap to import.

Loading drivefeel's settings must not import scikit-learn; the estimators are imported only when
:meth:`ModelSettings.factories` builds them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from schemas.labels import LABELS
from schemas.signals import INDEX_COLUMNS

SCHEMES = ("group", "stratified", "loo")


@dataclass(frozen=True)
class CrossValidation:
    """How the classifiers are cross-validated, scored and compared.

    Attributes
    ----------
    scheme : {"group", "stratified", "loo"}
        ``"group"`` (default): stratified folds grouped by ``driver_id``, no driver in both the
        training and the test folds, so a score says how a classifier rates a driver it has not
        seen. ``"stratified"``: stratified folds over the runs. ``"loo"``: leave one run out.
    n_splits : int
        Folds per repeat (5). With fewer drivers than that, ``"group"`` makes one fold per driver.
    repeats : int
        Repeats of ``"group"`` and ``"stratified"`` with different shuffles (10). Leave-one-out
        is deterministic and runs once.
    seed : int
        Repeat ``r`` shuffles with ``seed + r``; the bootstrap draws from ``seed`` (0).
    bootstrap : int
        Resamples of the runs for each interval (1000).
    confidence : float
        Level of the percentile intervals (0.95).
    significance : float
        McNemar p-value below which a simpler classifier counts as worse than the best (0.05).
    """

    scheme: str = "group"
    n_splits: int = 5
    repeats: int = 10
    seed: int = 0
    bootstrap: int = 1000
    confidence: float = 0.95
    significance: float = 0.05

    def __post_init__(self):
        if self.scheme not in SCHEMES:
            raise ValueError(f"scheme must be one of {', '.join(SCHEMES)}, not {self.scheme!r}")
        if self.n_splits < 2 or self.repeats < 1 or self.bootstrap < 1:
            raise ValueError(f"n_splits must be >= 2, repeats and bootstrap >= 1, not {self.n_splits}, {self.repeats} and {self.bootstrap}")
        if not (0 < self.confidence < 1 and 0 < self.significance < 1):
            raise ValueError(f"confidence and significance must be in (0, 1), not {self.confidence} and {self.significance}")



@dataclass(frozen=True)
class ModelSettings:
    """How the classifiers are built and trained (``[models]``).

    Attributes
    ----------
    temperature : float
        Soft-min temperature of the distance classifiers' probabilities and cost, in squared
        standardised distance.
    class_costs : tuple of float
        Confidence cost of good, normal, poor: the cost is the expected value over the classes.
    loss : tuple of tuple of float
        Minimum-risk Bayes loss, ``loss[decision][true]`` in the order good, normal, poor (see
        ``models.classifiers.DEFAULT_LOSS``: calling a poor run good costs most).
    covariance : {"pooled", "per_class"}
        Mahalanobis covariance.
    shrinkage_samples : float
        Pseudo-count of the covariance shrinkage towards the identity (6 = features + 1).
    cv : CrossValidation
        The folds, repeats, bootstrap and the champion rule's significance.
    extra_features : tuple of str
        Candidate indices of ``drivefeel screen`` (``pipeline.screen.EXTRA_CANDIDATES``, e.g.
        ``"ax_mps2_peak_abs"``) that join the five in extra rows of Table 2: every classifier is
        also cross-validated on the five and these, on the same folds. Empty (default): the
        paper's five only. The champion and its export stay five-index models whatever this
        says, because the planner feeds the five (``drivefeel train`` checks the names).
    experiment, registered_model, alias : str
        MLflow names.
    """

    temperature: float = 1.0
    class_costs: tuple[float, float, float] = (0.0, 0.5, 1.0)
    loss: tuple[tuple[float, ...], ...] = ((0.0, 1.0, 4.0), (1.0, 0.0, 1.0), (2.0, 1.0, 0.0))
    covariance: str = "pooled"
    shrinkage_samples: float = 6.0
    cv: CrossValidation = field(default_factory=CrossValidation)
    extra_features: tuple[str, ...] = ()
    experiment: str = "drivefeel-confidence"
    registered_model: str = "drivefeel-confidence"
    alias: str = "champion"

    def __post_init__(self):
        if self.temperature <= 0:
            raise ValueError(f"temperature must be > 0, got {self.temperature}")
        if len(self.class_costs) != 3 or any(c < 0 for c in self.class_costs):
            raise ValueError(f"class_costs must be three numbers >= 0 (good, normal, poor), got {list(self.class_costs)}")
        if len(self.loss) != 3 or any(len(row) != 3 for row in self.loss):
            raise ValueError("loss must be a 3x3 matrix (decision x true class: good, normal, poor)")
        if self.covariance not in ("pooled", "per_class"):
            raise ValueError(f"covariance must be pooled or per_class, not {self.covariance!r}")
        if not all(isinstance(name, str) and name for name in self.extra_features):
            raise ValueError(f"extra_features must be names of candidate indices, got {list(self.extra_features)}")
        repeated = sorted({name for name in self.extra_features if self.extra_features.count(name) > 1})
        already = [name for name in self.extra_features if name in INDEX_COLUMNS]
        if repeated or already:
            raise ValueError(f"extra_features: {', '.join(repeated + already)} " + ("named twice" if repeated else "already one of the five indices"))

    def factories(self) -> dict:
        """A fresh estimator per classifier name, configured by these settings."""
        from models.classifiers import CLASSIFIERS

        costs = dict(zip(LABELS, self.class_costs))
        loss = {a: dict(zip(LABELS, row)) for a, row in zip(LABELS, self.loss)}
        return {
            "template_matching": lambda: CLASSIFIERS["template_matching"](temperature=self.temperature, class_costs=costs),
            "euclidean_centre": lambda: CLASSIFIERS["euclidean_centre"](temperature=self.temperature, class_costs=costs),
            "mahalanobis": lambda: CLASSIFIERS["mahalanobis"](covariance=self.covariance, shrinkage_samples=self.shrinkage_samples, temperature=self.temperature, class_costs=costs),
            "minimum_risk_bayes": lambda: CLASSIFIERS["minimum_risk_bayes"](loss=loss, shrinkage_samples=self.shrinkage_samples, class_costs=costs),
        }


