"""The planner's solver backends: fatrop (interpreted and compiled) plans as IPOPT does, the
compiled library is cached and reused, and without a working compiler the planner falls back to
the interpreted solver and still plans."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planner import codegen, prediction
from planner.mpc_planner import PathPlanner, library_key
from planner.scenario import Goal, load_bundled
from planner.settings import PlannerSettings
from vehicle.params import vehicle

CAR = vehicle()
SCENARIO = load_bundled("single_obstacle_30kmh")
#: 6 s of replanning at 30 km/h: the approach, the last point to steer and the swerve.
STEPS = 60
#: The backends are compared at a tight tolerance, where both solve the same problem to 0.5 mm; at
#: the default 1e-4 each stops up to a few millimetres from the optimum, each at its own place.
TIGHT = 1e-6


def receding_horizon(planner: PathPlanner, steps: int = STEPS) -> tuple[np.ndarray, list]:
    """Replan every step from the predicted state, applying each plan's first input."""
    step = prediction.discrete(CAR, planner.step_times_s[0], planner.speed_mps)
    x = np.array([SCENARIO.ego.x_m, SCENARIO.ego.y_m, SCENARIO.ego.psi_rad, 0.0, 0.0, 0.0])
    states, plans = [x], []
    for _ in range(steps):
        plans.append(planner.plan(x))
        x = np.array(step(x, plans[-1].inputs[0])).ravel()
        states.append(x)
    return np.array(states), plans


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """One empty cache directory for the module, so the compiled library is built once here."""
    directory = tmp_path_factory.mktemp("casadi_cache")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv(codegen.CACHE_DIR_ENV, str(directory))
        yield directory


@pytest.fixture(scope="module")
def reference():
    """IPOPT's closed trajectory, interpreted: the plan every backend must reproduce."""
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(solver="ipopt", tolerance=TIGHT))
    assert planner.backend == "interpreted"
    return receding_horizon(planner)


@pytest.fixture(scope="module")
def compiled(cache):
    """A compiled fatrop planner, built into the empty cache, and its library's modification time."""
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(solver="fatrop", compile=True, tolerance=TIGHT))
    libraries = list(cache.glob("*.so"))
    return planner, libraries, {p: p.stat().st_mtime_ns for p in libraries}


def assert_same_plans(result, reference) -> None:
    """Same closed trajectory to 0.5 mm / 0.5 mrad, 0.5 mm/s and 0.5 mrad/s (measured 1.4e-4 m and
    2.2e-4 m/s on the long horizon with its coarse steps; 3e-7 on the old 3 s one), every solve
    successful, with iterations and time reported."""
    states, plans = result
    assert all(p.success for p in plans), {p.status for p in plans}
    assert all(p.iterations > 0 and p.solve_time_s > 0 and np.isfinite(p.cost) for p in plans)
    np.testing.assert_allclose(states, reference[0], atol=5e-4, rtol=0)
    np.testing.assert_allclose(plans[0].states, reference[1][0].states, atol=5e-4, rtol=0)


def test_interpreted_fatrop_plans_as_ipopt(reference):
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(solver="fatrop", tolerance=TIGHT))
    assert planner.backend == "interpreted" and planner.compile_time_s == 0.0
    assert_same_plans(receding_horizon(planner), reference)


def test_compiled_fatrop_plans_as_ipopt(compiled, reference):
    planner, libraries, _ = compiled
    assert planner.backend == "compiled", planner.backend_reason
    assert len(libraries) == 1 and planner.compile_time_s > 0
    assert_same_plans(receding_horizon(planner), reference)


def test_a_second_planner_reuses_the_cached_library(compiled, cache):
    _, libraries, mtimes = compiled
    again = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(solver="fatrop", compile=True, tolerance=TIGHT))
    assert again.backend == "compiled" and again.compile_time_s == 0.0
    assert "cache" in again.backend_reason
    assert list(cache.glob("*.so")) == libraries
    assert {p: p.stat().st_mtime_ns for p in libraries} == mtimes  # not rewritten
    assert again.plan(np.zeros(6)).success


@pytest.mark.skipif(codegen.find_compiler() is None, reason="no C compiler")
def test_the_cache_key_follows_the_source_and_the_flags(tmp_path):
    compiler = codegen.find_compiler()
    first = codegen.shared_library("int one(void) { return 1; }\n", "probe", compiler, ("-O1",), tmp_path)
    again = codegen.shared_library("int one(void) { return 1; }\n", "probe", compiler, ("-O1",), tmp_path)
    changed = codegen.shared_library("int one(void) { return 2; }\n", "probe", compiler, ("-O1",), tmp_path)
    flags = codegen.shared_library("int one(void) { return 1; }\n", "probe", compiler, ("-O2",), tmp_path)
    assert first.compiled and not again.compiled and again.path == first.path
    assert changed.compiled and flags.compiled and len({first.path, changed.path, flags.path}) == 3
    assert sorted(tmp_path.iterdir()) == sorted([first.path, changed.path, flags.path])  # no temporary files left


@pytest.mark.skipif(codegen.find_compiler() is None, reason="no C compiler")
def test_a_keyed_library_generates_its_source_only_where_the_cache_has_none(tmp_path):
    compiler, generated = codegen.find_compiler(), []

    def source(value: int):
        def generate() -> str:
            generated.append(value)
            return f"int one(void) {{ return {value}; }}\n"

        return generate

    first = codegen.shared_library(source(1), "probe", compiler, ("-O1",), tmp_path, key="one")
    again = codegen.shared_library(source(2), "probe", compiler, ("-O1",), tmp_path, key="one")
    other = codegen.shared_library(source(3), "probe", compiler, ("-O1",), tmp_path, key="three")
    assert first.compiled and not again.compiled and again.path == first.path
    assert other.compiled and other.path != first.path
    assert generated == [1, 3]  # the hit generated nothing
    with pytest.raises(ValueError, match="key"):
        codegen.shared_library(source(4), "probe", compiler, ("-O1",), tmp_path)


def test_the_library_key_names_the_problem_and_its_solver():
    """The compiled planner's library is named by its functions (:func:`planner.mpc_planner.library_key`):
    the same problem built twice has one key, another problem or another solver's options another."""
    settings = PlannerSettings(solver="fatrop")

    def key(planner: PathPlanner, solver: str = "fatrop") -> str:
        return library_key(planner._nlp, planner._derivatives, solver, planner._solver_options(solver))

    first, again = PathPlanner(SCENARIO, CAR, settings=settings), PathPlanner(SCENARIO, CAR, settings=settings)
    heavier = PathPlanner(dataclasses.replace(SCENARIO, weights=dataclasses.replace(SCENARIO.weights, S=SCENARIO.weights.S * 2)), CAR, settings=settings)
    tighter = PathPlanner(SCENARIO, CAR, settings=dataclasses.replace(settings, tolerance=TIGHT))
    assert key(first) == key(again)
    assert len({key(first), key(heavier), key(tighter), key(first, "ipopt")}) == 4


def test_missing_compiler_falls_back_and_still_plans(cache):
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(compile=True, compiler="/nonexistent/cc"))
    assert planner.backend == "interpreted"
    assert "no C compiler" in planner.backend_reason
    _, plans = receding_horizon(planner, steps=3)
    assert all(p.success for p in plans)


def test_failing_compiler_falls_back_and_still_plans(tmp_path, monkeypatch):
    monkeypatch.setenv(codegen.CACHE_DIR_ENV, str(tmp_path))
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(compile=True, compiler="false"))  # exits 1
    assert planner.backend == "interpreted"
    assert "compilation failed" in planner.backend_reason
    assert not list(tmp_path.glob("*.so"))
    assert planner.plan(np.zeros(6)).success


@pytest.mark.parametrize("solver", ["fatrop", "ipopt"])
def test_a_solver_failure_is_reported_not_raised(solver):
    planner = PathPlanner(SCENARIO, CAR, settings=PlannerSettings(solver=solver))
    plan = planner.plan(np.full(6, np.nan))
    assert not plan.success
    assert plan.status and plan.states.shape == (planner.settings.horizon_steps + 1, 6)


def test_an_unknown_solver_is_refused():
    with pytest.raises(ValueError, match="solver"):
        PlannerSettings(solver="sqpmethod")


@pytest.mark.parametrize("name, with_model", [("single_obstacle_30kmh", False), ("single_obstacle_30kmh", True), ("overtaking_curve_50m_53kmh", False), ("single_obstacle_30kmh with a goal", True)])
def test_the_stage_derivatives_are_casadis(name, with_model, fixture_champion):
    """The compiled fatrop solver's objective, gradient, constraint Jacobian and Lagrangian Hessian,
    assembled from each stage's own, equal CasADi's of the whole NLP (values and sparsity) at a
    point off the optimum with multipliers of both signs: straight and curved, with a confidence
    model, a moving obstacle and a goal's deadline."""
    import casadi

    scenario = load_bundled(name.split()[0])
    if name.endswith("with a goal"):
        scenario = dataclasses.replace(scenario, goal=Goal((((60.0, -1.0), (80.0, -1.0), (80.0, 1.5), (60.0, 1.5)),), time_s=(0.0, 8.0)))
    planner = PathPlanner(scenario, CAR, fixture_champion if with_model else None, PlannerSettings())
    symbolic = casadi.nlpsol("reference", "fatrop", planner._nlp, planner._solver_options())
    rng = np.random.default_rng(1)
    z = rng.normal(0.0, 0.3, planner._n_z)
    p = rng.uniform(0.0, 1.0, planner._nlp["p"].shape[0])
    lam = rng.normal(0.0, 1.0, planner._lbg.size)
    arguments = {"nlp_f": (z, p), "nlp_grad_f": (z, p), "nlp_jac_g": (z, p), "nlp_hess_l": (z, p, 0.7, lam)}
    for function, args in arguments.items():
        ours, theirs = planner._derivatives[function], symbolic.get_function(function)
        assert ours.name_in() == theirs.name_in() and ours.name_out() == theirs.name_out()
        for mine, reference in zip(ours.call(list(args)), theirs.call(list(args))):
            assert mine.sparsity() == reference.sparsity(), function
            np.testing.assert_allclose(np.array(mine.nonzeros()), np.array(reference.nonzeros()), rtol=1e-9, atol=1e-9)
