"""The AHP against published cases, its refusals, and the `drivefeel ahp` command."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from pipeline import ahp
from pipeline.scores import DEFAULT_MATRIX

# Saaty (2008), "Decision making with the analytic hierarchy process", Int. J. Services Sciences
# 1(1): relative consumption of drinks in the US. Published: lambda_max 7.18, CR 0.02, and the
# derived scale below.
DRINKS = ["coffee", "wine", "tea", "beer", "soda", "milk", "water"]
DRINK_JUDGEMENTS = {
    ("coffee", "wine"): 9, ("coffee", "tea"): 5, ("coffee", "beer"): 2, ("coffee", "soda"): 1, ("coffee", "milk"): 1,
    ("water", "coffee"): 2, ("tea", "wine"): 3, ("beer", "wine"): 9, ("beer", "tea"): 3, ("beer", "milk"): 1,
    ("soda", "wine"): 9, ("soda", "tea"): 4, ("soda", "beer"): 2, ("soda", "milk"): 2, ("milk", "wine"): 9,
    ("milk", "tea"): 3, ("water", "wine"): 9, ("water", "tea"): 9, ("water", "beer"): 3, ("water", "soda"): 2,
    ("water", "milk"): 3,
}  # fmt: skip
DRINK_WEIGHTS = [0.177, 0.019, 0.042, 0.116, 0.190, 0.129, 0.327]

# Saaty (2005), Theory and Applications of the Analytic Network Process: criteria for choosing a
# city to live in. Published weights: family 0.434, jobs 0.305, culture 0.152, housing 0.072,
# transportation 0.038.
CITY_CRITERIA = ["culture", "family", "housing", "jobs", "transportation"]
CITY_JUDGEMENTS = {
    ("culture", "housing"): 3, ("culture", "transportation"): 5, ("family", "culture"): 5, ("family", "housing"): 7,
    ("family", "transportation"): 7, ("housing", "transportation"): 3, ("jobs", "culture"): 2, ("jobs", "housing"): 4,
    ("jobs", "transportation"): 7, ("family", "jobs"): 1,
}  # fmt: skip
CITY_WEIGHTS = {"family": 0.434, "jobs": 0.305, "culture": 0.152, "housing": 0.072, "transportation": 0.038}


def matrix(items: list[str], judgements: dict) -> np.ndarray:
    a = np.ones((len(items), len(items)))
    for (i, j), value in judgements.items():
        a[items.index(i), items.index(j)] = value
        a[items.index(j), items.index(i)] = 1 / value
    return a


def test_saaty_drinks_example():
    result = ahp.analyse(matrix(DRINKS, DRINK_JUDGEMENTS))
    assert result.lambda_max == pytest.approx(7.18, abs=0.005)
    assert result.cr == pytest.approx(0.02, abs=0.005)
    # the published scale has three decimals
    assert np.allclose(result.weights, DRINK_WEIGHTS, atol=0.0015)


def test_city_choice_criteria_example():
    result = ahp.analyse(matrix(CITY_CRITERIA, CITY_JUDGEMENTS))
    weights = dict(zip(CITY_CRITERIA, result.weights))
    for name, published in CITY_WEIGHTS.items():
        assert weights[name] == pytest.approx(published, abs=0.0015), name
    assert sum(result.weights) == pytest.approx(1.0)


def test_a_consistent_matrix_has_cr_zero_and_gives_back_its_weights():
    w = np.array([0.4, 0.3, 0.2, 0.1])
    result = ahp.analyse(np.outer(w, 1 / w))
    assert result.lambda_max == pytest.approx(4.0)
    assert result.ci == pytest.approx(0.0, abs=1e-12) and result.cr == pytest.approx(0.0, abs=1e-12)
    assert np.allclose(result.weights, w)


def test_a_random_reciprocal_matrix_is_rejected_as_inconsistent():
    rng = np.random.default_rng(3)
    scale = np.array([1 / 9, 1 / 7, 1 / 5, 1 / 3, 1, 3, 5, 7, 9])
    a = np.ones((6, 6))
    for i in range(6):
        for j in range(i + 1, 6):
            a[i, j] = rng.choice(scale)
            a[j, i] = 1 / a[i, j]
    with pytest.raises(ahp.InconsistentMatrix) as caught:
        ahp.analyse(a)
    assert caught.value.result.cr > 0.10
    assert "exceeds 0.10" in str(caught.value)
    assert ahp.analyse(a, cr_limit=None).cr == caught.value.result.cr  # the analysis itself is available


@pytest.mark.parametrize(
    "bad, message",
    [
        ([[1, 2, 3], [0.5, 1, 2]], "square"),
        ([[1, -2], [-0.5, 1]], "positive number: row 1, column 2"),
        ([[1, 0], [0, 1]], "positive number"),
        ([[1, 2], [3, 1]], "not reciprocal"),
        ([[2, 1], [1, 1]], "the diagonal must be 1"),
        ([[1, 2], [0.5]], "square table"),
        ([], "square"),
    ],
)
def test_a_matrix_that_is_not_positive_square_and_reciprocal_is_refused(bad, message):
    with pytest.raises(ahp.AhpError, match=message):
        ahp.analyse(bad)


def test_two_decimal_reciprocals_are_accepted():
    result = ahp.analyse([[1, 3, 8], [0.33, 1, 3], [0.13, 0.33, 1]])  # 0.33 for 1/3, 0.13 for 1/8
    assert result.cr < 0.05


def test_the_default_questionnaire_matrix_gives_the_papers_weights():
    result = ahp.analyse(DEFAULT_MATRIX)
    assert [round(w, 2) for w in result.weights] == [0.09, 0.18, 0.18, 0.18, 0.37]
    assert result.cr == pytest.approx(0.0185, abs=5e-4) and result.cr <= ahp.DEFAULT_CR_LIMIT


def test_read_matrix_from_csv_with_names_and_fractions_and_from_toml(tmp_path):
    csv_file = tmp_path / "m.csv"
    csv_file.write_text("speed,push,smooth\n1,1/2,1/3\n2,1,1/2\n3,2,1\n\n")
    items, m = ahp.read_matrix(csv_file)
    assert items == ["speed", "push", "smooth"]
    assert m[0] == pytest.approx([1, 0.5, 1 / 3])
    toml_file = tmp_path / "m.toml"
    toml_file.write_text('items = ["a", "b"]\nmatrix = [[1, 4], [0.25, 1]]\n')
    assert ahp.read_matrix(toml_file) == (["a", "b"], [[1, 4], [0.25, 1]])
    nameless = tmp_path / "n.csv"
    nameless.write_text("1,4\n0.25,1\n")
    assert ahp.read_matrix(nameless) == (None, [[1.0, 4.0], [0.25, 1.0]])


@pytest.mark.parametrize(
    "name, text, message",
    [
        ("cells.csv", "1,2\n0.5,x\n", "line 2"),
        ("count.csv", "a,b,c\n1,2\n0.5,1\n", "3 item names for 2 rows"),
        ("broken.toml", "matrix = [[1, 2]\n", "not TOML"),
        ("nokey.toml", "items = ['a']\n", "no 'matrix' key"),
    ],
)
def test_unreadable_matrix_files_are_named(tmp_path, name, text, message):
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(ahp.AhpError, match=message):
        ahp.read_matrix(path)


def drivefeel(*args, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "drivefeel.cli", *args], capture_output=True, text=True, cwd=cwd)


def test_cli_prints_weights_and_json(tmp_path):
    path = tmp_path / "cities.csv"
    a = matrix(CITY_CRITERIA, CITY_JUDGEMENTS)
    path.write_text(",".join(CITY_CRITERIA) + "\n" + "\n".join(",".join(f"{v:.12g}" for v in row) for row in a) + "\n")
    done = drivefeel("ahp", str(path), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "family" in done.stdout and "0.433" in done.stdout and "CR 0.05" in done.stdout
    document = json.loads(drivefeel("ahp", str(path), "--json", cwd=tmp_path).stdout)
    assert set(document) >= {"weights", "lambda_max", "ci", "cr"}
    assert document["weights"][CITY_CRITERIA.index("family")] == pytest.approx(0.434, abs=0.0015)
    assert document["consistent"] is True


def test_cli_exit_codes_for_inconsistent_and_invalid_matrices(tmp_path):
    cycle = tmp_path / "cycle.csv"
    cycle.write_text("1,9,1/9\n1/9,1,9\n9,1/9,1\n")
    done = drivefeel("ahp", str(cycle), cwd=tmp_path)
    assert done.returncode == 1
    assert "CR" in done.stdout and "exceeds 0.10" in done.stderr
    assert drivefeel("ahp", str(cycle), "--cr-limit", "10", cwd=tmp_path).returncode == 0
    invalid = tmp_path / "invalid.csv"
    invalid.write_text("1,2\n3,1\n")
    done = drivefeel("ahp", str(invalid), cwd=tmp_path)
    assert done.returncode == 2
    assert "not reciprocal" in done.stderr and "invalid.csv" in done.stderr and "Traceback" not in done.stderr
    done = drivefeel("ahp", str(tmp_path / "missing.csv"), cwd=tmp_path)
    assert done.returncode == 2 and "Traceback" not in done.stderr
