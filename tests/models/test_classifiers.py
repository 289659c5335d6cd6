"""The four confidence classifiers: scikit-learn's contract, agreement with scikit-learn's own
rules where they coincide, the minimum-risk decision, and the CasADi cost behind all of them."""

from __future__ import annotations

import pickle

import casadi
import numpy as np
import pytest
from scipy.special import softmax
from sklearn.base import clone
from sklearn.datasets import load_iris, load_wine
from sklearn.discriminant_analysis import (
    LinearDiscriminantAnalysis,
    QuadraticDiscriminantAnalysis,
)
from sklearn.model_selection import train_test_split
from sklearn.neighbors import KNeighborsClassifier, NearestCentroid
from sklearn.preprocessing import StandardScaler
from sklearn.utils.estimator_checks import parametrize_with_checks

from models import cost
from models.classifiers import (
    DEFAULT_CLASS_COSTS,
    DEFAULT_LOSS,
    MahalanobisClassifier,
    MinimumRiskBayesClassifier,
    NearestCentreClassifier,
    TemplateMatchingClassifier,
)

LABELS = ("good", "normal", "poor")
ZERO_ONE = {a: {k: float(a != k) for k in LABELS} for a in LABELS}


def all_classifiers():
    """One of each, plus the per-class Mahalanobis variant (a different covariance path)."""
    return [
        TemplateMatchingClassifier(),
        NearestCentreClassifier(),
        MahalanobisClassifier(),
        MahalanobisClassifier(covariance="per_class"),
        MinimumRiskBayesClassifier(),
    ]


def _expected_failures(estimator):
    # Template matching predicts by the single nearest template but its probabilities are a
    # soft-min summed over *all* templates of a class (a kernel vote, by design in models.cost),
    # so at temperature 1 argmax(predict_proba) can differ from predict near class borders.
    if isinstance(estimator, TemplateMatchingClassifier):
        return {"check_classifiers_train": "predict is 1-NN but predict_proba is a soft-min summed over all templates of a class; argmax can differ at temperature 1"}
    return {}


@parametrize_with_checks(all_classifiers(), expected_failed_checks=_expected_failures, xfail_strict=True)
def test_sklearn_estimator_contract(estimator, check):
    check(estimator)


def _dataset(load):
    X, y = load(return_X_y=True)
    return X, load().target_names[y]


def _splits(load):
    """Fit-and-predict on the same data, and on a stratified held-out split."""
    X, y = _dataset(load)
    X_train, X_test, y_train, _ = train_test_split(X, y, test_size=0.3, stratify=y, random_state=0)
    return [(X, y, X), (X_train, y_train, X_test)]


def _scaled(X_fit, X_eval):
    scaler = StandardScaler().fit(X_fit)  # mean and std with ddof=0, as the classifiers learn them
    return scaler.transform(X_fit), scaler.transform(X_eval)


@pytest.mark.parametrize("load", [load_iris, load_wine])
def test_template_matching_is_sklearn_1nn(load):
    for X_fit, y_fit, X_eval in _splits(load):
        Z_fit, Z_eval = _scaled(X_fit, X_eval)
        ours = TemplateMatchingClassifier().fit(X_fit, y_fit).predict(X_eval)
        theirs = KNeighborsClassifier(n_neighbors=1).fit(Z_fit, y_fit).predict(Z_eval)
        np.testing.assert_array_equal(ours, theirs)


@pytest.mark.parametrize("load", [load_iris, load_wine])
def test_nearest_centre_is_sklearn_nearest_centroid(load):
    for X_fit, y_fit, X_eval in _splits(load):
        Z_fit, Z_eval = _scaled(X_fit, X_eval)
        clf = NearestCentreClassifier().fit(X_fit, y_fit)
        reference = NearestCentroid().fit(Z_fit, y_fit)
        np.testing.assert_allclose(clf.centres_, reference.centroids_, atol=1e-12)
        np.testing.assert_array_equal(clf.predict(X_eval), reference.predict(Z_eval))


@pytest.mark.parametrize("solver", ["lsqr", "eigen"])
def test_pooled_mahalanobis_is_equal_prior_lda_on_iris(solver):
    # sklearn's LDA weights the class covariances by the priors, ours by the class counts: the two
    # coincide on iris (50 per class; the stratified split keeps 35 per class). Both use the ML
    # covariance, and a common scale of the covariance would not move the argmin anyway.
    for X_fit, y_fit, X_eval in _splits(load_iris):
        Z_fit, Z_eval = _scaled(X_fit, X_eval)
        ours = MahalanobisClassifier(covariance="pooled", shrinkage_samples=0).fit(X_fit, y_fit)
        lda = LinearDiscriminantAnalysis(solver=solver, priors=np.full(3, 1 / 3)).fit(Z_fit, y_fit)
        np.testing.assert_allclose(ours.covariances_[0], lda.covariance_, atol=1e-12)
        np.testing.assert_array_equal(ours.predict(X_eval), lda.predict(Z_eval))


@pytest.mark.parametrize("solver", ["lsqr", "eigen"])
def test_pooled_mahalanobis_distances_match_lda_on_unbalanced_wine(solver):
    # Wine's classes are unequal (59/71/48), so equal-prior LDA would weight the covariances
    # differently from our count-pooled one. With its default (empirical) priors LDA pools exactly
    # as we do, and -2 (decision - log prior) = d_k(x) - x' S^-1 x: our squared distances up to a
    # per-row constant.
    for X_fit, y_fit, X_eval in _splits(load_wine):
        Z_fit, Z_eval = _scaled(X_fit, X_eval)
        ours = MahalanobisClassifier(covariance="pooled", shrinkage_samples=0).fit(X_fit, y_fit)
        lda = LinearDiscriminantAnalysis(solver=solver).fit(Z_fit, y_fit)
        distances, _, _ = cost.evaluate(cost.build(ours.parameters()), X_eval)
        theirs = -2.0 * (lda.decision_function(Z_eval) - np.log(lda.priors_))
        np.testing.assert_allclose(distances - distances[:, :1], theirs - theirs[:, :1], atol=1e-8)
        np.testing.assert_array_equal(ours.predict(X_eval), ours.classes_[np.argmin(theirs, axis=1)])


@pytest.mark.parametrize("load", [load_iris, load_wine])
def test_zero_one_bayes_is_sklearn_qda(load):
    # Relabelled good/normal/poor so that only the explicit 0-1 loss (not DEFAULT_LOSS) gives MAP.
    # sklearn 1.9's QDA (svd solver) uses S^2 / n, the ML covariance, as we do with
    # shrinkage_samples=0: no ddof adjustment is needed. Empirical priors on both sides.
    for X_fit, y_fit, X_eval in _splits(load):
        y_fit = np.array(LABELS)[np.unique(y_fit, return_inverse=True)[1]]
        Z_fit, Z_eval = _scaled(X_fit, X_eval)
        ours = MinimumRiskBayesClassifier(loss=ZERO_ONE, priors=None, shrinkage_samples=0).fit(X_fit, y_fit)
        qda = QuadraticDiscriminantAnalysis(reg_param=0.0).fit(Z_fit, y_fit)
        np.testing.assert_array_equal(ours.predict(X_eval), qda.predict(Z_eval))
        np.testing.assert_allclose(ours.predict_proba(X_eval), qda.predict_proba(Z_eval), atol=1e-10)


def test_loss_matrix_changes_the_decision_by_hand():
    # 1-D: good N(0, 1), normal N(1.5, 3^2), poor N(3, 1), equal counts. Offsets -1,-1,1,1 times s
    # give exactly mean m and ML variance s^2. The posterior is invariant to the standardisation.
    means, sds = np.array([0.0, 1.5, 3.0]), np.array([1.0, 3.0, 1.0])
    offsets = np.array([-1.0, -1.0, 1.0, 1.0])
    X = np.concatenate([m + s * offsets for m, s in zip(means, sds)])[:, None]
    y = np.repeat(LABELS, len(offsets))
    x = 1.3
    density = np.exp(-0.5 * ((x - means) / sds) ** 2) / (sds * np.sqrt(2 * np.pi)) / 3
    posterior = density / density.sum()
    assert posterior.argmax() == 0 and posterior[0] < 0.5  # good is most likely, not by much
    loss = np.array([[DEFAULT_LOSS[a][k] for k in LABELS] for a in LABELS])
    risk = loss @ posterior
    assert LABELS[int(risk.argmin())] == "normal"  # calling a likely-poor run good is too costly

    drivefeel = MinimumRiskBayesClassifier(shrinkage_samples=0).fit(X, y)
    map_rule = MinimumRiskBayesClassifier(loss=ZERO_ONE, shrinkage_samples=0).fit(X, y)
    np.testing.assert_allclose(drivefeel.predict_proba([[x]])[0], posterior, rtol=1e-10)
    np.testing.assert_allclose(cost.evaluate(cost.build(drivefeel.parameters()), [[x]])[0][0], risk, rtol=1e-10)
    assert drivefeel.predict([[x]])[0] == "normal"
    assert map_rule.predict([[x]])[0] == "good"


def _synthetic(n_per_class: int = 30, seed: int = 0):
    """Five indices on very different scales, three labelled classes with different shapes."""
    rng = np.random.default_rng(seed)
    scale = np.array([1.0, 10.0, 0.1, 100.0, 3.0])
    X, y = [], []
    for k, label in enumerate(LABELS):
        mixing = np.eye(5) + 0.4 * (k + 1) * rng.standard_normal((5, 5)) / 5
        X.append((k * 1.2 + rng.standard_normal((n_per_class, 5)) @ mixing) * scale)
        y += [label] * n_per_class
    return np.vstack(X), np.array(y)


def _reference_probabilities(clf, X):
    """The classifiers' probabilities recomputed in numpy from the fitted attributes."""
    Z = (X - clf.mean_) / clf.scale_
    if isinstance(clf, TemplateMatchingClassifier):
        d = ((Z[:, None, :] - clf.templates_[None]) ** 2).sum(axis=-1)
        weights = softmax(-d / clf.temperature, axis=1)
        return np.stack([weights[:, clf.template_class_ == k].sum(axis=1) for k in range(len(clf.classes_))], axis=1)
    if isinstance(clf, NearestCentreClassifier):
        return softmax(-((Z[:, None, :] - clf.centres_[None]) ** 2).sum(axis=-1) / clf.temperature, axis=1)
    diff = Z[:, None, :] - clf.centres_[None]
    d = np.einsum("nki,nki->nk", diff, np.stack([np.linalg.solve(S, diff[:, k].T).T for k, S in enumerate(clf.covariances_)], axis=1))
    if isinstance(clf, MahalanobisClassifier):
        return softmax(-d / clf.temperature, axis=1)
    log_det = np.linalg.slogdet(clf.covariances_)[1]
    return softmax(np.log(clf.priors_) - 0.5 * d - 0.5 * log_det, axis=1)


@pytest.fixture(scope="module")
def fitted():
    X, y = _synthetic()
    return X, [clf.fit(X, y) for clf in all_classifiers()]


def test_cost_is_expected_class_cost(fitted):
    X, classifiers = fitted
    rng = np.random.default_rng(1)
    points = np.vstack([X, X.mean(axis=0) + X.std(axis=0) * rng.uniform(-4, 4, (50, 5))])
    for clf in classifiers:
        u = np.array([DEFAULT_CLASS_COSTS[c] for c in clf.classes_])
        P = _reference_probabilities(clf, points)
        np.testing.assert_allclose(clf.predict_proba(points), P, atol=1e-12, err_msg=type(clf).__name__)
        np.testing.assert_allclose(clf.confidence_cost(points), P @ u, atol=1e-12, err_msg=type(clf).__name__)


def test_cost_gradient_finite_and_cost_bounded_far_from_data(fitted):
    X, classifiers = fitted
    rng = np.random.default_rng(2)
    mean, std = X.mean(axis=0), X.std(axis=0)
    directions = rng.standard_normal((500, 5))
    far = mean + std * 50 * directions / np.linalg.norm(directions, axis=1, keepdims=True)
    near = mean + std * rng.uniform(-3, 3, (500, 5))
    points = np.vstack([near, far])
    x = casadi.SX.sym("x", 5)
    for clf in classifiers:
        _, _, c = cost.expressions(clf.parameters(), x)
        f = casadi.Function("cost_and_gradient", [x], [c, casadi.jacobian(c, x)])
        values, gradients = (np.array(out) for out in f.map(len(points))(points.T))
        assert np.isfinite(values).all() and np.isfinite(gradients).all(), type(clf).__name__
        assert values.min() >= -1e-12 and values.max() <= 1 + 1e-12, type(clf).__name__
        # the gradient is the cost's: central differences agree at a few points near the data
        for i in range(5):
            h = 1e-6 * std
            fd = [(float(f(near[i] + h * e)[0]) - float(f(near[i] - h * e)[0])) / (2 * h[j]) for j, e in enumerate(np.eye(5))]
            np.testing.assert_allclose(np.array(f(near[i])[1]).ravel(), fd, rtol=1e-4, atol=1e-8)


def test_cost_needs_class_costs_for_foreign_labels():
    X, y = _synthetic()
    y_int = np.unique(y, return_inverse=True)[1]
    clf = NearestCentreClassifier().fit(X, y_int)
    clf.predict(X)  # deciding needs no costs
    with pytest.raises(ValueError, match="class_costs"):
        clf.confidence_cost(X)
    with pytest.raises(ValueError, match="class_costs"):  # one class left without a cost
        NearestCentreClassifier(class_costs={"0": 0.0, "1": 1.0}).fit(X, y_int).confidence_cost(X)
    costed = NearestCentreClassifier(class_costs={"0": 0.0, "1": 0.5, "2": 1.0}).fit(X, y_int)
    np.testing.assert_allclose(costed.confidence_cost(X), costed.predict_proba(X) @ [0.0, 0.5, 1.0], atol=1e-12)


def test_class_costs_change_the_cost(fitted):
    X, classifiers = fitted
    y = _synthetic()[1]
    for clf in classifiers:
        flipped = clone(clf).set_params(class_costs={"good": 1.0, "normal": 0.5, "poor": 0.0}).fit(X, y).confidence_cost(X)
        default = clf.confidence_cost(X)
        np.testing.assert_allclose(flipped, 1.0 - default, atol=1e-12)
        assert np.ptp(default) > 0.5  # the cost really varies, so the identity above says something


def test_small_temperature_soft_min_concentrates_on_prediction():
    X, y = _dataset(load_iris)
    X_train, X_test, y_train, _ = train_test_split(X, y, test_size=0.3, stratify=y, random_state=0)
    for make in (TemplateMatchingClassifier, NearestCentreClassifier, MahalanobisClassifier, lambda **kw: MahalanobisClassifier(covariance="per_class", **kw)):
        confidence = []
        for temperature in (1.0, 0.1, 1e-3):
            clf = make(temperature=temperature).fit(X_train, y_train)
            P = clf.predict_proba(X_test)
            confidence.append(P.max(axis=1).mean())
        np.testing.assert_array_equal(clf.classes_[P.argmax(axis=1)], clf.predict(X_test))
        assert confidence[0] < confidence[1] <= confidence[2] and confidence[2] > 0.99


def test_pickle_round_trip(fitted):
    X, classifiers = fitted
    for clf in classifiers:
        before = clf.predict(X), clf.predict_proba(X), clf.confidence_cost(X)
        loaded = pickle.loads(pickle.dumps(clf))
        for original in (clf, loaded):  # pickling must not strip the original's CasADi function
            after = original.predict(X), original.predict_proba(X), original.confidence_cost(X)
            for a, b in zip(before, after):
                np.testing.assert_array_equal(a, b)
        assert loaded.parameters() == clf.parameters()
