"""The four confidence classifiers of the paper, as scikit-learn estimators.

All four standardise the indices with the training data's mean and standard deviation, describe
themselves by plain parameters (:meth:`parameters`, the content of the planner export), and
evaluate everything through the one CasADi function of :mod:`models.cost`:

- :class:`TemplateMatchingClassifier`: the class of the nearest training sample (the templates);
- :class:`NearestCentreClassifier`: the class of the nearest class mean (Euclidean);
- :class:`MahalanobisClassifier`: the nearest class mean by Mahalanobis distance;
- :class:`MinimumRiskBayesClassifier`: Gaussian class densities and priors; the class that
  minimises the conditional risk under a loss matrix.

Covariances are shrunk towards the identity of the standardised space with a pseudo-count:
``S_shrunk = (n_k S_k + n_0 I) / (n_k + n_0)``, ``n_0`` = ``shrinkage_samples`` (default: the
number of features plus one). A class of a handful of runs is then close to Euclidean; a class
of hundreds keeps its own shape.

The confidence cost ``c(x) = sum_k u_k P(k | x)`` needs a cost u for each class; the default
``class_costs`` (good 0, normal 0.5, poor 1) covers drivefeel's labels.
"""

from __future__ import annotations

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, validate_data

from models import cost, domain

#: Expected unease per label: the default class costs of the confidence cost.
DEFAULT_CLASS_COSTS = {"good": 0.0, "normal": 0.5, "poor": 1.0}
#: Loss of deciding the row's class when the run's true class is the column's (good, normal, poor).
#: Calling a poor run good costs most (4): a planner that believes the occupant is fine when they
#: are not is the failure that matters; calling a good run poor (2) only makes a planner more
#: careful than needed; confusing a neighbouring class costs 1.
DEFAULT_LOSS = {
    "good": {"good": 0.0, "normal": 1.0, "poor": 4.0},
    "normal": {"good": 1.0, "normal": 0.0, "poor": 1.0},
    "poor": {"good": 2.0, "normal": 1.0, "poor": 0.0},
}


class _ConfidenceClassifier(ClassifierMixin, BaseEstimator):
    """What the four share: standardisation, the CasADi function, predict and the cost."""

    kind: str

    def _fit_standardisation(self, X, y):
        """Validate the training data, learn the classes and the standardisation; the standardised data."""
        X, y = validate_data(self, X, y)
        check_classification_targets(y)
        self.classes_, y_index = np.unique(y, return_inverse=True)
        self.mean_ = X.mean(axis=0)
        scale = X.std(axis=0)
        self.scale_ = np.where(scale > 0, scale, 1.0)
        self.domain_ = domain.learn(X, self.mean_, self.scale_, pseudo_count=X.shape[1] + 1.0)
        return (X - self.mean_) / self.scale_, y_index

    def _costs(self) -> list[float] | None:
        """Each class's confidence cost (keyed by the label or its text), or None if one has none."""
        costs = DEFAULT_CLASS_COSTS if self.class_costs is None else self.class_costs
        found = [costs.get(c, costs.get(str(c))) for c in self.classes_.tolist()]
        return None if any(v is None for v in found) else [float(v) for v in found]

    def parameters(self) -> dict:
        """The fitted classifier as plain data: what :func:`models.cost.build` needs."""
        check_is_fitted(self)
        return {
            "kind": self.kind,
            "classes": [str(c) for c in self.classes_],
            "mean": self.mean_.tolist(),
            "scale": self.scale_.tolist(),
            "class_costs": self._costs(),
            "domain": self.domain_,
            **self._kind_parameters(),
        }

    def _finish_fit(self):
        self._function = cost.build(self.parameters())
        return self

    def __getstate__(self):
        state = dict(super().__getstate__())  # a copy: object.__getstate__ returns the live __dict__
        state.pop("_function", None)  # rebuilt from the plain parameters on load
        return state

    def __setstate__(self, state):
        super().__setstate__(state)
        if hasattr(self, "classes_"):
            self._function = cost.build(self.parameters())

    def _evaluate(self, X):
        check_is_fitted(self)
        X = validate_data(self, X, reset=False)
        return cost.evaluate(self._function, X)

    def predict(self, X):
        scores, _, _ = self._evaluate(X)
        return self.classes_[np.argmin(scores, axis=1)]

    def predict_proba(self, X):
        _, probabilities, _ = self._evaluate(X)
        return probabilities

    def confidence_cost(self, X) -> np.ndarray:
        """c(x) >= 0 per row: the expected unease, low where the occupant is likely to feel good."""
        if self._costs() is None:
            raise ValueError(f"no confidence cost for classes {list(self.classes_)}: give class_costs for each")
        _, _, c = self._evaluate(X)
        return c


def _shrunk_covariance(Z: np.ndarray, pseudo_count: float) -> np.ndarray:
    """ML covariance of ``Z`` shrunk towards the identity with weight ``pseudo_count / (n + pseudo_count)``."""
    n, p = Z.shape
    centred = Z - Z.mean(axis=0)
    return (centred.T @ centred + pseudo_count * np.eye(p)) / (n + pseudo_count)


class TemplateMatchingClassifier(_ConfidenceClassifier):
    """The class of the nearest training sample (template matching, 1-NN on standardised indices).

    Parameters
    ----------
    temperature : float
        Of the soft-min over the templates' squared distances, for probabilities and the cost.
    class_costs : dict or None
        Confidence cost per class (default ``DEFAULT_CLASS_COSTS``).
    """

    kind = "template"

    def __init__(self, temperature: float = 1.0, class_costs: dict | None = None):
        self.temperature = temperature
        self.class_costs = class_costs

    def fit(self, X, y):
        Z, y_index = self._fit_standardisation(X, y)
        self.templates_, self.template_class_ = Z, y_index
        return self._finish_fit()

    def _kind_parameters(self) -> dict:
        return {"temperature": float(self.temperature), "templates": self.templates_.tolist(), "template_class": self.template_class_.tolist()}


class NearestCentreClassifier(_ConfidenceClassifier):
    """The class of the nearest class mean (Euclidean distance on standardised indices).

    Parameters
    ----------
    temperature : float
        Of the soft-min over the centres' squared distances.
    class_costs : dict or None
        Confidence cost per class (default ``DEFAULT_CLASS_COSTS``).
    """

    kind = "centre"

    def __init__(self, temperature: float = 1.0, class_costs: dict | None = None):
        self.temperature = temperature
        self.class_costs = class_costs

    def fit(self, X, y):
        Z, y_index = self._fit_standardisation(X, y)
        self.centres_ = np.array([Z[y_index == k].mean(axis=0) for k in range(len(self.classes_))])
        return self._finish_fit()

    def _kind_parameters(self) -> dict:
        return {"temperature": float(self.temperature), "centres": self.centres_.tolist()}


class MahalanobisClassifier(_ConfidenceClassifier):
    """The class of the nearest class mean by Mahalanobis distance.

    Parameters
    ----------
    covariance : {"pooled", "per_class"}
        One covariance shared by the classes (within-class, pooled) or one per class.
    shrinkage_samples : float or None
        Pseudo-count of the shrinkage towards the identity (default: number of features + 1).
    temperature : float
        Of the soft-min over the squared Mahalanobis distances.
    class_costs : dict or None
        Confidence cost per class (default ``DEFAULT_CLASS_COSTS``).
    """

    kind = "mahalanobis"

    def __init__(self, covariance: str = "pooled", shrinkage_samples: float | None = None, temperature: float = 1.0, class_costs: dict | None = None):
        self.covariance = covariance
        self.shrinkage_samples = shrinkage_samples
        self.temperature = temperature
        self.class_costs = class_costs

    def fit(self, X, y):
        if self.covariance not in ("pooled", "per_class"):
            raise ValueError(f"covariance must be 'pooled' or 'per_class', not {self.covariance!r}")
        Z, y_index = self._fit_standardisation(X, y)
        n0 = Z.shape[1] + 1.0 if self.shrinkage_samples is None else float(self.shrinkage_samples)
        groups = [Z[y_index == k] for k in range(len(self.classes_))]
        self.centres_ = np.array([g.mean(axis=0) for g in groups])
        if self.covariance == "pooled":
            within = np.vstack([g - g.mean(axis=0) for g in groups])
            shared = _shrunk_covariance(within, n0)
            self.covariances_ = np.array([shared] * len(groups))
        else:
            self.covariances_ = np.array([_shrunk_covariance(g, n0) for g in groups])
        return self._finish_fit()

    def _kind_parameters(self) -> dict:
        precisions = np.linalg.inv(self.covariances_)
        return {"temperature": float(self.temperature), "centres": self.centres_.tolist(), "precisions": precisions.tolist()}


class MinimumRiskBayesClassifier(_ConfidenceClassifier):
    """Gaussian class densities and priors; decides the class of least conditional risk.

    The risk of deciding class a is ``sum_k L[a, k] P(k | x)``. With a 0-1 loss this is the MAP
    (maximum posterior) rule.

    Parameters
    ----------
    loss : dict of dict or None
        ``loss[decision][true class]``. ``None``: ``DEFAULT_LOSS`` for drivefeel's three labels,
        the 0-1 loss for any other classes.
    priors : dict or None
        Prior per class; ``None``: the training frequencies.
    shrinkage_samples : float or None
        Pseudo-count of the covariance shrinkage (default: number of features + 1).
    class_costs : dict or None
        Confidence cost per class (default ``DEFAULT_CLASS_COSTS``).
    """

    kind = "bayes"

    def __init__(self, loss: dict | None = None, priors: dict | None = None, shrinkage_samples: float | None = None, class_costs: dict | None = None):
        self.loss = loss
        self.priors = priors
        self.shrinkage_samples = shrinkage_samples
        self.class_costs = class_costs

    def fit(self, X, y):
        Z, y_index = self._fit_standardisation(X, y)
        labels = [str(c) for c in self.classes_]
        n0 = Z.shape[1] + 1.0 if self.shrinkage_samples is None else float(self.shrinkage_samples)
        groups = [Z[y_index == k] for k in range(len(labels))]
        self.centres_ = np.array([g.mean(axis=0) for g in groups])
        self.covariances_ = np.array([_shrunk_covariance(g, n0) for g in groups])
        if self.priors is None:
            self.priors_ = np.bincount(y_index, minlength=len(labels)) / len(y_index)
        else:
            self.priors_ = np.array([float(self.priors[c]) for c in labels])
            self.priors_ = self.priors_ / self.priors_.sum()
        loss = self.loss if self.loss is not None else (DEFAULT_LOSS if set(labels) == set(DEFAULT_LOSS) else None)
        self.loss_ = np.array([[float(loss[a][k]) for k in labels] for a in labels]) if loss is not None else 1.0 - np.eye(len(labels))
        return self._finish_fit()

    def _kind_parameters(self) -> dict:
        _, log_dets = np.linalg.slogdet(self.covariances_)
        with np.errstate(divide="ignore"):
            log_priors = np.log(self.priors_)
        return {
            "centres": self.centres_.tolist(),
            "precisions": np.linalg.inv(self.covariances_).tolist(),
            "log_dets": log_dets.tolist(),
            "log_priors": np.maximum(log_priors, -1e300).tolist(),
            "loss": self.loss_.tolist(),
        }


CLASSIFIERS = {
    "template_matching": TemplateMatchingClassifier,
    "euclidean_centre": NearestCentreClassifier,
    "mahalanobis": MahalanobisClassifier,
    "minimum_risk_bayes": MinimumRiskBayesClassifier,
}
