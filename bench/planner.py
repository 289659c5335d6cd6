"""Planner speed: the MPC planner's solve per backend, the tracker's step and the closed loop.

On the bundled ``single_obstacle_30kmh`` and ``single_obstacle_60kmh`` (straight), and on
``curve_50m_53kmh_obstacle`` (an obstacle halfway round a 50 m curve) and
``overtaking_curve_50m_53kmh`` (the same with an oncoming car: a moving obstacle), with the
planner's default horizon (N steps, the first ``fine_steps`` of ``dt_s``, then coarser ones up to
the perception range, at most ``max_horizon_s``; :meth:`planner.settings.PlannerSettings.step_times_s`),
this script times two planners:

* **A**, without a confidence model;
* **B**, with a fixed confidence model: minimum-risk Bayes fitted on a deterministic synthetic set
  (the tests' stand-in champion, built here from :mod:`models.classifiers` and
  :mod:`models.export`), so its cost carries the epigraph of the manoeuvre's peaks and the
  planner cost at the last stage.

For each it times

* the planner, :meth:`planner.mpc_planner.PathPlanner.plan`, over a receding-horizon run on its
  own prediction model: every replan advances by the horizon's first step
  (``planner.step_times_s[0]``) with the plan's first input, and B gets the past peaks (the
  largest |lateral index| so far of the run's own executed points, from
  :func:`planner.prediction.outputs`). Backends: fatrop compiled (the one the targets are on),
  fatrop interpreted, IPOPT interpreted, and for A also IPOPT compiled (B's problem takes some
  100 s of gcc per compile, so its compiled IPOPT row is left out; ``--all-backends`` adds it).
  Beside each other backend's row and Opti's it prints the largest deviation of the run's
  lateral position from the chosen backend's run and the ratio of their median plan costs
  (with a model, IPOPT can stop at another local optimum than fatrop, see below). It
  prints the median, p95 and max solve time (``Plan.solve_time_s``, the solver call), the cold
  first solve, the iterations, the construction time and the compiler's share of it (the cache
  is a temporary directory, so the compile is measured every run);
* the same OCP posed the plain way, CasADi Opti with IPOPT and no expansion (on the default,
  non-uniform horizon, through the planner's own ``plan``), and with do-mpc (the ``bench``
  extra), as ratios of their median solve to the compiled fatrop planner's, with the largest
  deviation of their run's lateral position from that planner's run (a check that they solve the
  same problem). Both state what the planner poses: the vehicle and comfort tiers of soft limits,
  the road edges, keep-outs, last point to steer and approach masks, the obstacles' visibility
  (perception range), the stage weights dt_k / mean(dt), and for B the peaks' epigraph and the
  planner's own confidence term of the last stage's peaks (``PathPlanner.confidence_term``). Opti restates the
  road's per-stage edges and curvature too, so it runs on the curve; neither is posed with moving
  obstacles, and do-mpc (whose restatement has constant edges) only on the straight roads.

  do-mpc has one ``t_step`` for the whole horizon, and its discrete model one right-hand side, so
  it cannot pose the non-uniform horizon's different step lengths (a time-varying blend of the
  step functions could, at the price of evaluating every step length at every stage). It is
  therefore compared on the **uniform-step variant** of the same problem:
  ``PlannerSettings(fine_steps=horizon_steps)``, N equal steps over the same horizon time
  (0.2 s at both speeds), replanned at that step (``replan_period_s`` set to it, so that the
  planner's warm start is shifted by what the run advances). The compiled fatrop planner is run on
  that variant too (its row is printed), and the do-mpc ratio and deviation are against it.
  Two more differences of form: do-mpc fixes the initial state, so B's peaks start at the past
  peaks and may rise through an extra non-negative input per peak (``peak_{k+1} = peak_k + r_k``,
  ``|index_k| <= peak_k + r_k``), which has the same optimum as the planner's
  ``peak_0 >= past``; and do-mpc has no nonlinear constraints on the terminal state, so the last
  point's slackened path constraints are left out (the epigraph's rows on it are kept, written on
  the last stage's input through a mask).

  With a model the problem is not convex, and IPOPT may stop elsewhere than fatrop from the same
  warm start: beyond the training domain the planner cost rises towards the worst class cost and
  flattens there, so the peaks can escape upwards (to 1e5 in a trial at 60 km/h) where the
  confidence term no longer depends on the path. Measured on the planner's own NLP, its IPOPT
  backend's first solve at 60 km/h ended at a cost of 528.5 against fatrop's 228.1, and the
  Opti restatement reached the same 528.5: the same problem, another local optimum. The other
  backends' and Opti's deviations are therefore printed with their median cost ratio: a large
  deviation with a cost ratio above 1 is IPOPT's local optimum, not a different problem (do-mpc
  is IPOPT too, and its deviation for B is to be read the same way).
* the tracker, one whole :meth:`planner.mpc_tracker.PathTracker.step` call (linearising,
  building and solving its QP) along the planner's paths, the least of three calls from the same
  state;
* the closed loop with the single-track plant,
  :func:`drivefeel.experiments.closedloop.run_closed_loop`, as a real-time factor (scenario seconds
  per wall second).

Targets (issue 16, on fatrop compiled with the default horizon, for A and B): median <= 5 ms,
p95 <= 10 ms, do-mpc's median >= 5x the planner's on the same problem, closed loop >= 20x real
time; and, kept from before, a cold first solve <= 50 ms and a tracker step median <= 0.3 ms. They
are printed beside the figures as pass/fail text; the exit code is 0 whatever they are.
Run from the repository root: ``.venv/bin/python bench/planner.py`` (some 15-20 minutes on 2
cores, most of it gcc on B's problem).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import casadi  # noqa: E402
import numpy as np  # noqa: E402

from bench.timing import timed  # noqa: E402
from models import export  # noqa: E402
from models.classifiers import CLASSIFIERS  # noqa: E402
from planner import codegen, fields, prediction  # noqa: E402
from planner.mpc_planner import PEAK_INDICES, RESCUED, SLACK_GROUPS, PathPlanner  # noqa: E402
from planner.mpc_tracker import PathTracker, ReferencePath  # noqa: E402
from planner.scenario import load_bundled  # noqa: E402
from planner.settings import PlannerSettings  # noqa: E402
from schemas.signals import INDEX_COLUMNS  # noqa: E402
from vehicle.params import vehicle  # noqa: E402

SCENARIOS = ("single_obstacle_30kmh", "single_obstacle_60kmh", "curve_50m_53kmh_obstacle", "overtaking_curve_50m_53kmh")
BACKENDS = {
    "fatrop compiled": PlannerSettings(solver="fatrop", compile=True),
    "fatrop interpreted": PlannerSettings(solver="fatrop"),
    "ipopt interpreted": PlannerSettings(solver="ipopt"),
    "ipopt compiled": PlannerSettings(solver="ipopt", compile=True),
}
CHOSEN = "fatrop compiled"
#: B's backends unless ``--all-backends``: each compile of its problem is some 100 s of gcc.
MODEL_BACKENDS = (CHOSEN, "fatrop interpreted", "ipopt interpreted")
TARGETS = {"median_ms": 5.0, "p95_ms": 10.0, "vs_do_mpc": 5.0, "rtf": 20.0, "cold_ms": 50.0, "tracker_ms": 0.3}
CAR = vehicle()
PEAK_ROWS = [INDEX_COLUMNS.index(name) for name in PEAK_INDICES]


def verdict(ok: bool) -> str:
    return "pass" if ok else "FAIL"


def fixture_model():
    """Minimum-risk Bayes fitted on synthetic indices whose labels depend on them (the tests'
    stand-in champion: the same set as ``tests/support.py``'s ``labelled_indices``), exported and loaded."""
    rng = np.random.default_rng(0)
    n = 90
    level = np.arange(n) % 3
    y = np.array(["good", "normal", "poor"])[level]
    X = np.column_stack([10 + 5 * rng.random(n), 2 + 2 * level + rng.normal(0, 0.7, n), 0.2 + 0.1 * level + rng.normal(0, 0.05, n), 5 + 5 * level + rng.normal(0, 2, n), 0.5 + 0.5 * level + rng.normal(0, 0.2, n)])
    return export.load(export.document(CLASSIFIERS["minimum_risk_bayes"]().fit(X, y), "minimum_risk_bayes", {"data_sha256": "bench fixture"}))


def add_scenario_options(parser: argparse.ArgumentParser) -> None:
    """``--scenarios`` and ``--planners``, as the planner's benchmarks take them."""
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), help=f"bundled scenarios (default: {' '.join(SCENARIOS)})")
    parser.add_argument("--planners", nargs="+", default=["A", "B"], choices=["A", "B"], help="A (no model), B (the fixture model); default both")


@contextlib.contextmanager
def fresh_compile_cache():
    """A temporary cache of compiled planners for the duration, so that a run measures its compiles."""
    with tempfile.TemporaryDirectory(prefix="drivefeel_bench_cache_") as cache:
        os.environ[codegen.CACHE_DIR_ENV] = cache
        yield


def uniform_variant(settings: PlannerSettings, speed_mps: float) -> PlannerSettings:
    """The same horizon time in N equal steps, replanned at that step (what do-mpc can pose)."""
    uniform = dataclasses.replace(settings, fine_steps=settings.horizon_steps)
    return dataclasses.replace(uniform, replan_period_s=uniform.step_times_s(speed_mps)[0])


def start_state(scenario) -> np.ndarray:
    return np.array([scenario.ego.x_m, scenario.ego.y_m, scenario.ego.psi_rad, 0.0, 0.0, 0.0])


class PastPeaks:
    """The largest |lateral index| (:data:`PEAK_INDICES`) so far over a run's executed points."""

    def __init__(self, speed_mps: float):
        self.out, self.speed_mps, self.value = prediction.outputs(CAR), speed_mps, np.zeros(len(PEAK_INDICES))

    def add(self, x: np.ndarray, u: float) -> None:
        indices = np.array(self.out(x, u, self.speed_mps)[0]).ravel()
        self.value = np.maximum(self.value, np.abs(indices[PEAK_ROWS]))


def receding_horizon(planner: PathPlanner, scenario) -> tuple[np.ndarray, list]:
    """Replan every first step from the predicted state for the scenario's duration (with the past peaks if B)."""
    dt = planner.step_times_s[0]
    step = prediction.discrete(CAR, dt, planner.speed_mps)
    x, past = start_state(scenario), PastPeaks(planner.speed_mps)
    states, plans = [x], []
    for k in range(int(round(scenario.duration_s / dt))):
        plans.append(planner.plan(x, past.value if planner.uses_confidence else None, k * dt))
        u = float(plans[-1].inputs[0])
        past.add(x, u)
        x = np.array(step(x, u)).ravel()
        states.append(x)
    return np.array(states), plans


def solve_figures(plans: list) -> dict:
    """Median, p95 and max of the warm solves, the cold first solve (ms), iterations, failures."""
    warm = np.array([p.solve_time_s for p in plans[1:]]) * 1e3
    return {
        "median_ms": float(np.median(warm)),
        "p95_ms": float(np.percentile(warm, 95)),
        "max_ms": float(warm.max()),
        "cold_ms": plans[0].solve_time_s * 1e3,
        "iterations": int(np.median([p.iterations for p in plans])),
        "max_iterations": max(p.iterations for p in plans),
        "failures": sum(not p.success for p in plans),
    }


def scene_cost(planner: PathPlanner, px, py, seen, right, left):
    """S J_obstacle (each obstacle's field times its visibility) + L J_road at one point, in the
    planner's frame (``px, py`` as ``s, d``; the road's edges there ``right, left``)."""
    s, v, w = planner.settings, CAR, planner.scenario.weights
    obstacle = sum(seen[i] * fields.obstacle_potential(px, py, o, v.length_m, v.width_m, s.fields) for i, o in enumerate(planner.obstacles))
    return w.S * obstacle + w.L * fields.road_potential(py, right, left, v.width_m, s.fields)


def limit_rows(planner: PathPlanner, indices, sideslip, vehicle_slack, comfort_slack) -> list:
    """``(value, bound, slack)`` of the two tiers of soft limits, each slack scaled to its limit's
    share of the tier's lateral acceleration, as the planner states them (|value| <= bound + slack)."""
    s, c = planner.settings, planner.settings.comfort
    a, ca = s.max_lateral_acceleration_mps2, c.lateral_acceleration_mps2
    rows = [(indices[1], a, vehicle_slack), (sideslip, s.max_sideslip_rad, vehicle_slack * s.max_sideslip_rad / a), (indices[2], s.max_yaw_rate_radps, vehicle_slack * s.max_yaw_rate_radps / a)]
    for value, bound in ((indices[1], ca), (indices[2], c.yaw_rate_radps), (indices[3], c.lateral_jerk_mps3), (indices[4], c.yaw_acceleration_radps2)):
        rows.append((value, bound, comfort_slack * bound / ca))
    return rows


def penalty(planner: PathPlanner, sl):
    """The slacks' penalty: the three heavy groups at ``slack_weight``, comfort at its own weight."""
    s = planner.settings
    return s.slack_weight * (casadi.sum1(sl[:3]) + casadi.sumsqr(sl[:3])) + s.comfort.slack_weight * (sl[3] + sl[3] ** 2)


class OptiIpopt:
    """The planner's OCP restated with CasADi Opti and IPOPT, MX without expansion.

    A deliberate restatement for comparison only: it is the plain way to pose the problem, which
    the planner's stage-wise SX assembly replaces. It takes the planner's decision layout, bounds,
    parameters and warm start through the same call as the planner's own solver, so that only the
    formulation differs. Its multipliers are warm-started from its own previous solve.

    It poses the leading blocks of the planner's parameter vector (the state and past peaks, the
    masks, the road, the obstacles' sides and visibility) and reads no further: the planner's
    rows' dual start, which follows them, scales rows without changing the optimum, and IPOPT
    takes multipliers instead. Moving obstacles and a goal region, whose rows come between, are
    refused (ValueError).
    """

    def __init__(self, planner: PathPlanner):
        if planner.moving or planner._goal_band is not None:
            raise ValueError("the Opti restatement poses neither moving obstacles nor a goal region")
        s, v, w = planner.settings, CAR, planner.scenario.weights
        n, n_obstacles = s.horizon_steps, len(planner.obstacles)
        n_x = planner._x_index.shape[0]
        n_peaks = n_x - 6
        opti = casadi.Opti()
        z, p = opti.variable(planner._n_z), opti.parameter(6 + n_peaks + 6 * (n + 1) + n + n_obstacles * (n + 1) + n_obstacles)
        X = [z[planner._x_index[:, k].tolist()] for k in range(n + 1)]
        U = [z[int(planner._u_index[0, k])] for k in range(n)]
        S = [z[planner._slack_index[:, k].tolist()] for k in range(n + 1)]
        dts = np.asarray(planner.step_times_s)
        steps = {dt: prediction.road_discrete(v, dt, planner.speed_mps, s.prediction) for dt in set(dts.tolist())}
        out = prediction.outputs(v)
        weights = dts / dts.mean()
        rest = p[6 + n_peaks :]
        onset, approach = rest[: n + 1], rest[n + 1 : 2 * n + 2]
        right, left, curvature = rest[2 * n + 2 : 3 * n + 3], rest[3 * n + 3 : 4 * n + 4], rest[4 * n + 4 : 5 * n + 5]
        station, step_curvature = rest[5 * n + 5 : 6 * n + 6], rest[6 * n + 6 : 7 * n + 6]
        beside = casadi.reshape(rest[7 * n + 6 : 7 * n + 6 + n_obstacles * (n + 1)], n_obstacles, n + 1)
        visible = rest[7 * n + 6 + n_obstacles * (n + 1) :]
        opti.subject_to(X[0][:6] == p[:6])
        if n_peaks:
            opti.subject_to(X[0][6:] >= p[6 : 6 + n_peaks])
        cost = 0
        for k in range(n + 1):
            x, u, sl = X[k], (U[k] if k < n else 0), S[k]
            if k < n:
                opti.subject_to(X[k + 1][:6] == steps[float(dts[k])](x[:6], u, step_curvature[k]))
                if n_peaks:
                    opti.subject_to(X[k + 1][6:] == x[6:])
            indices, sideslip = out(x[:6], u, planner.speed_mps)
            psi_steady, steer_steady = planner._heading_per_curvature * curvature[k], planner._steer_per_curvature * curvature[k]
            track = x[1] ** 2 + s.heading_weight * (x[2] - psi_steady) ** 2 + s.steer_rate_weight * u**2
            cost += float(weights[min(k, n - 1)]) * (w.Q * track + scene_cost(planner, x[0], x[1], visible, right[k], left[k])) + penalty(planner, sl)
            for value, bound, slack in limit_rows(planner, indices, sideslip, sl[0], sl[3]):
                opti.subject_to(value - slack <= bound)
                opti.subject_to(value + slack >= -bound)
            for corner in (v.length_m / 2 * x[2], -v.length_m / 2 * x[2]):
                opti.subject_to(x[1] + v.width_m / 2 + corner - sl[1] <= left[k] - s.fields.edge_margin_m)
                opti.subject_to(x[1] - v.width_m / 2 - corner + sl[1] >= right[k] + s.fields.edge_margin_m)
            for i, o in enumerate(planner.obstacles):
                for clear in planner._side_clearances(o, planner.obstacle_sides[i], x[1], x[2], station[k]):
                    opti.subject_to(beside[i, k] * clear + sl[2] >= 0)
            opti.subject_to(onset[k] * (planner.side * (x[5] - steer_steady) - s.onset_steer_rad) + sl[2] >= 0)
            opti.subject_to(approach[k] * (planner.side * (x[2] - psi_steady) + s.approach_heading_tolerance_rad) + sl[2] >= 0)
            if n_peaks:
                lateral = casadi.vertcat(*[indices[j] for j in PEAK_ROWS])
                opti.subject_to(x[6:] - lateral >= 0)
                opti.subject_to(x[6:] + lateral >= 0)
        if n_peaks:
            cost += planner.confidence_term(X[n][6:])
        finite = np.flatnonzero(np.isfinite(planner._lbx) | np.isfinite(planner._ubx)).tolist()
        opti.subject_to(opti.bounded(planner._lbx[finite], z[finite], planner._ubx[finite]))
        opti.minimize(cost)
        opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes", "max_iter": s.max_iterations, "tol": s.tolerance, "warm_start_init_point": "yes"})
        self.opti, self.z, self.p, self._lam, self._n_g = opti, z, p, None, len(planner._lbg)

    def __call__(self, x0, p, **_):
        self.opti.set_value(self.p, np.asarray(p, float).ravel()[: self.p.shape[0]])
        self.opti.set_initial(self.z, x0)
        if self._lam is not None:
            self.opti.set_initial(self.opti.lam_g, self._lam)
        try:
            solution = self.opti.solve()
        except RuntimeError:
            solution = self.opti.debug
        self._lam = solution.value(self.opti.lam_g)
        return {"x": solution.value(self.z), "f": solution.value(self.opti.f), "lam_g": np.zeros(self._n_g)}  # not the planner's rows: its dual start, which Opti does not read, stays at the floor

    def stats(self) -> dict:
        return self.opti.stats()


def do_mpc_planner(planner: PathPlanner):
    """The planner's OCP (its uniform-step variant) restated with do-mpc (discrete model, IPOPT), for comparison only.

    do-mpc poses a stage cost of (x_k, u_k, tvp_k) for k < N and a terminal cost of (x_N, tvp_N),
    and nonlinear constraints on (x_k, u_k) for k < N only (the planner too takes the last point's
    steering rate as zero): the last point's slackened path constraints are left out, its
    epigraph rows are written on (x_{N-1}, u_{N-1}) through the model's step and a mask. The
    slacks are extra inputs, bounded below by 0 and penalised in the stage cost as in the
    planner; the masks, the obstacles' visibility and the stage weights are time-varying
    parameters. With a model, the peaks are states fixed at the past peaks at the start that
    rise through non-negative inputs (see the module). Returns ``None`` when do-mpc is missing.
    """
    try:
        import do_mpc
    except ImportError:
        return None
    s, v, w = planner.settings, CAR, planner.scenario.weights
    n, n_obstacles, n_slack = s.horizon_steps, len(planner.obstacles), len(SLACK_GROUPS)
    dts = np.asarray(planner.step_times_s)
    if not np.allclose(dts, dts[0]):
        raise ValueError("do-mpc has one t_step: pose the uniform-step variant")
    if np.abs(planner.frame.curvature_1pm).max() > 1e-9:
        raise ValueError("the do-mpc restatement poses straight roads only (its edges are constants)")
    right, left = (float(e) for e in planner.edges_at(0.0))
    n_peaks = len(PEAK_INDICES) if planner.uses_confidence else 0
    model = do_mpc.model.Model("discrete")
    x = model.set_variable("_x", "x", (6, 1))
    u = model.set_variable("_u", "rate")
    sl = model.set_variable("_u", "slack", (n_slack, 1))
    # onset, approach, beside per obstacle, visible per obstacle, the stage's weight, 1 at the last stage, the warm start's station
    mask = model.set_variable("_tvp", "mask", (5 + 2 * n_obstacles, 1))
    beside, seen, weight, last = mask[2 : 2 + n_obstacles], mask[2 + n_obstacles : 2 + 2 * n_obstacles], mask[2 + 2 * n_obstacles], mask[3 + 2 * n_obstacles]
    station = mask[4 + 2 * n_obstacles]
    step, out = prediction.discrete(v, float(dts[0]), planner.speed_mps, s.prediction), prediction.outputs(v)
    model.set_rhs("x", step(x, u))
    indices, sideslip = out(x, u, planner.speed_mps)
    track = x[1] ** 2 + s.heading_weight * x[2] ** 2
    scene = scene_cost(planner, x[0], x[1], seen, right, left)
    model.set_expression("lterm", weight * (w.Q * (track + s.steer_rate_weight * u**2) + scene) + penalty(planner, sl))
    terminal = weight * (w.Q * track + scene)
    rows, bounds = [], []
    for value, bound, slack in limit_rows(planner, indices, sideslip, sl[0], sl[3]):
        rows += [value - slack, -value - slack]
        bounds += [bound, bound]
    for corner in (v.length_m / 2 * x[2], -v.length_m / 2 * x[2]):
        rows += [x[1] + v.width_m / 2 + corner - sl[1], -(x[1] - v.width_m / 2 - corner + sl[1])]
        bounds += [left - s.fields.edge_margin_m, -(right + s.fields.edge_margin_m)]
    for i, o in enumerate(planner.obstacles):
        rows += [-(beside[i] * clear + sl[2]) for clear in planner._side_clearances(o, planner.obstacle_sides[i], x[1], x[2], station)]
    rows += [-(mask[0] * (planner.side * x[5] - s.onset_steer_rad) + sl[2]), -(mask[1] * (planner.side * x[2] + s.approach_heading_tolerance_rad) + sl[2])]
    bounds += [0.0] * (2 * n_obstacles + 2)
    if n_peaks:
        peaks = model.set_variable("_x", "peaks", (n_peaks, 1))
        rise = model.set_variable("_u", "rise", (n_peaks, 1))
        model.set_rhs("peaks", peaks + rise)
        lateral = casadi.vertcat(*[indices[j] for j in PEAK_ROWS])
        following = casadi.vertcat(*[out(step(x, u), 0, planner.speed_mps)[0][j] for j in PEAK_ROWS])  # at x_N, with u_N = 0
        for row in (lateral - peaks - rise, -lateral - peaks - rise, last * (following - peaks - rise), last * (-following - peaks - rise)):
            rows += [row[i] for i in range(n_peaks)]
            bounds += [0.0] * n_peaks
        terminal += planner.confidence_term(peaks)
    model.set_expression("mterm", terminal)
    for i, row in enumerate(rows):  # as the model's expressions: setup() replaces the symbols
        model.set_expression(f"c{i}", row)
    model.setup()
    mpc = do_mpc.controller.MPC(model)
    mpc.settings.n_horizon, mpc.settings.t_step, mpc.settings.store_full_solution = n, float(dts[0]), False
    mpc.settings.nlpsol_opts = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.max_iter": s.max_iterations, "ipopt.tol": s.tolerance}
    mpc.set_objective(lterm=model.aux["lterm"], mterm=model.aux["mterm"])
    for i, bound in enumerate(bounds):
        mpc.set_nl_cons(f"c{i}", model.aux[f"c{i}"], ub=bound)
    mpc.bounds["lower", "_x", "x"] = [-np.inf] * 5 + [-v.max_steer_rad]
    mpc.bounds["upper", "_x", "x"] = [np.inf] * 5 + [v.max_steer_rad]
    mpc.bounds["lower", "_u", "rate"], mpc.bounds["upper", "_u", "rate"] = -v.max_steer_rate_radps, v.max_steer_rate_radps
    mpc.bounds["lower", "_u", "slack"] = np.zeros(n_slack)
    if n_peaks:
        mpc.bounds["lower", "_u", "rise"] = np.zeros(n_peaks)
    template, current = mpc.get_tvp_template(), {"mask": np.zeros((5 + 2 * n_obstacles, n + 1))}

    def tvp(_t):
        for k in range(n + 1):
            template["_tvp", k, "mask"] = current["mask"][:, k]
        return template

    mpc.set_tvp_fun(tvp)
    mpc.setup()
    return mpc, current


def do_mpc_run(planner: PathPlanner, scenario) -> tuple[np.ndarray, list[float]] | None:
    """A receding-horizon run of the do-mpc restatement of ``planner`` (uniform steps) with the
    planner's masks, made by the planner's rules from do-mpc's own previous solution; (states, solve seconds)."""
    built = do_mpc_planner(planner)
    if built is None:
        return None
    mpc, current = built
    n, dt = planner.settings.horizon_steps, planner.step_times_s[0]
    weights = np.asarray(planner.step_times_s) / np.mean(planner.step_times_s)
    step = prediction.discrete(CAR, dt, planner.speed_mps)  # on a straight road, the frame's step too
    x, past = planner.to_frame(start_state(scenario)), PastPeaks(planner.speed_mps)
    mpc.x0 = np.concatenate([x, past.value]) if planner.uses_confidence else x
    mpc.set_initial_guess()
    states, times, previous = [x], [], None
    for _ in range(int(round(scenario.duration_s / dt))):
        if previous is None:  # the planner's first guess: straight on at speed
            predicted_x = x[0] + planner.speed_mps * planner.times_s
        else:  # the planner's warm start: the previous solution shifted by a replanning period
            shifted = planner._shifted(previous[0][None, :], previous[1][None, :])[0][0]
            predicted_x = shifted - shifted[0] + x[0]
        visible = planner._visible(x)
        current["mask"] = np.vstack([
            planner._onset_mask(x), planner._approach(predicted_x, visible), planner._beside(predicted_x) * visible[:, None],
            np.repeat(visible[:, None], n + 1, axis=1), np.append(weights, weights[-1]), np.eye(1, n + 1, n - 1).ravel(), predicted_x,
        ])  # fmt: skip
        x0 = np.concatenate([x, past.value]) if planner.uses_confidence else x
        u, seconds, _ = timed(mpc.make_step, x0)
        times.append(seconds)
        opt = mpc.opt_x_num
        previous = (np.array([float(opt["_x", k, 0, -1][0]) for k in range(n + 1)]), np.array([float(opt["_u", k, 0][0]) for k in range(n)]))
        u = float(np.ravel(u)[0])
        past.add(x, u)
        x = np.array(step(x, u)).ravel()
        states.append(x)
    return planner.from_frame(np.array(states).T), times


def tracker_step_times(plans: list, speed_mps: float, repeats: int = 3) -> np.ndarray:
    """Seconds per whole :meth:`PathTracker.step` along each plan's path, from its first point:
    the least of ``repeats`` steps from the same command in force (this virtual machine's wall
    times of the same step vary by up to 2 times from call to call). The first step builds the
    condensed prediction at the speed, which the later ones reuse, so the max leaves that out."""
    tracker, times = PathTracker(CAR), []
    for plan in plans:
        X = plan.states
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(X[:, 0]), np.diff(X[:, 1])))])
        reference = ReferencePath(X[:, 0], X[:, 1], X[:, 2], np.gradient(X[:, 2], s))
        measurement = {"x_m": X[0, 0], "y_m": X[0, 1], "psi_rad": X[0, 2], "vx_mps": speed_mps, "vy_mps": X[0, 3], "yaw_rate_radps": X[0, 4]}
        in_force, seconds = tracker.steer_cmd_rad, []
        for _ in range(repeats):
            tracker.steer_cmd_rad = in_force
            seconds.append(timed(tracker.step, measurement, reference)[1])
        times.append(min(seconds))
    return np.array(times)


def timed_runs(scenario, confidence, labels) -> dict:
    """A receding-horizon run per backend label: (planner, states, plans, figures, build seconds)."""
    runs = {}
    for label in labels:
        planner, build_s, _ = timed(PathPlanner, scenario, CAR, confidence, BACKENDS[label])
        states, plans = receding_horizon(planner, scenario)
        runs[label] = (planner, states, plans, solve_figures(plans), build_s)
    return runs


def row(label: str, f: dict, reference_ms: float, build_s: float | None = None, compile_s: float | None = None) -> str:
    build = f"{build_s:>5.2f} s {compile_s:>6.2f} s" if build_s is not None else f"{'':>7} {'':>8}"
    return (
        f"  {label:<30} {build} {f['cold_ms']:>6.1f} ms {f['median_ms']:>6.2f} ms {f['p95_ms']:>6.2f} ms "
        f"{f['max_ms']:>6.2f} ms {f['iterations']:>3}/{f['max_iterations']:<3} {f['failures']:>3}  {f['median_ms'] / reference_ms:>7.2f}x"
    )


def time_figures(times_s) -> dict:
    warm = np.asarray(times_s[1:]) * 1e3
    return {"cold_ms": times_s[0] * 1e3, "median_ms": float(np.median(warm)), "p95_ms": float(np.percentile(warm, 95)), "max_ms": float(warm.max())}


def restated_row(label: str, times_s, reference: dict, deviation: float, suffix: str = "") -> tuple[str, float]:
    f = time_figures(times_s)
    ratio = f["median_ms"] / reference["median_ms"]
    text = (
        f"  {label:<30} {'':>7} {'':>8} {f['cold_ms']:>6.1f} ms {f['median_ms']:>6.2f} ms {f['p95_ms']:>6.2f} ms {f['max_ms']:>6.2f} ms {'':>9}  "
        f"{ratio:>7.2f}x  (max |y - chosen y| {deviation:.1e} m){suffix}"
    )
    return text, ratio


def bench_planner(name: str, scenario, confidence, labels, skip_closed_loop: bool) -> None:
    """Every figure of one planner (A: ``confidence`` None, B: the fixture model) on one scenario."""
    runs = timed_runs(scenario, confidence, labels)
    chosen_planner, chosen_states, chosen_plans, chosen, _ = runs[CHOSEN]
    print(
        f"\n {name} {'(with the fixture confidence model, R = ' + format(scenario.weights.R, 'g') + ')' if chosen_planner.uses_confidence else '(no confidence model)'}: "
        f"horizon {chosen_planner.times_s[-1]:g} s / {chosen_planner.horizon_m:.0f} m (perception range {chosen_planner.settings.perception_range_m:g} m), "
        f"N = {chosen_planner.settings.horizon_steps}, steps {chosen_planner.step_times_s[0]:g} s x {chosen_planner.settings.fine_steps} then "
        f"{chosen_planner.step_times_s[-1]:.3g} s; {len(chosen_plans)} solves; fatrop's BLASFEO {chosen_planner.linear_algebra}"
    )
    print(f"  {'backend':<30} {'build':>7} {'compile':>8} {'cold':>9} {'median':>9} {'p95':>9} {'max':>9} {'iter':>7} {'fail':>3}  {'x median':>8}")
    chosen_cost = np.median([p.cost for p in chosen_plans])
    for label, (planner, states, plans, f, build_s) in runs.items():
        shown = label if planner.backend in label else f"{label} [{planner.backend}]"  # a failed compile shows
        other = f"  (max |y - chosen y| {np.abs(states[:, 1] - chosen_states[:, 1]).max():.1e} m, median cost {np.median([p.cost for p in plans]) / chosen_cost:.3f}x)" if label != CHOSEN else ""
        print(row(shown, f, chosen["median_ms"], build_s, planner.compile_time_s) + other)
    ratio = None
    if scenario.moving:
        print(f"  {'Opti, do-mpc restatements':<30} not posed with moving obstacles (their per-stage rows are the planner's alone)")
    else:
        ratio = restatements(scenario, confidence, chosen, chosen_states, chosen_cost)
    print(
        f"  targets ({CHOSEN}, default horizon): median <= {TARGETS['median_ms']:g} ms {verdict(chosen['median_ms'] <= TARGETS['median_ms'])}, "
        f"p95 <= {TARGETS['p95_ms']:g} ms {verdict(chosen['p95_ms'] <= TARGETS['p95_ms'])}, "
        f"do-mpc >= {TARGETS['vs_do_mpc']:g}x (uniform variant) {verdict(ratio >= TARGETS['vs_do_mpc']) if ratio is not None else 'not measured'}, "
        f"cold <= {TARGETS['cold_ms']:g} ms (compile excluded) {verdict(chosen['cold_ms'] <= TARGETS['cold_ms'])}"
    )
    tracker = tracker_step_times(chosen_plans, scenario.ego.speed_mps) * 1e3
    print(
        f"  tracker step (linearise, build and solve its QP; least of 3): median {np.median(tracker):.3f} ms, p95 {np.percentile(tracker, 95):.3f} ms, "
        f"max {tracker.max():.3f} ms; target median <= {TARGETS['tracker_ms']:g} ms: {verdict(np.median(tracker) <= TARGETS['tracker_ms'])}"
    )
    if not skip_closed_loop:
        from drivefeel.experiments.closedloop import run_closed_loop
        from drivefeel.experiments.settings import LoopSettings
        from vehicle.plant import PlantSettings

        loop = LoopSettings(plant=PlantSettings(model="st"), planner=BACKENDS[CHOSEN])
        run_closed_loop(scenario, CAR, confidence, loop)  # warm-up: the library is cached now
        result, seconds, _ = timed(run_closed_loop, scenario, CAR, confidence, loop)
        rtf = scenario.duration_s / seconds
        print(
            f"  closed loop, st plant, {CHOSEN}: {seconds:.2f} s wall, {rtf:.1f}x real time (planner solves: median {result.summary['planner_solve_median_ms']:.2f} ms, "
            f"p95 {result.summary['planner_solve_p95_ms']:.2f} ms); target >= {TARGETS['rtf']:g}x: {verdict(rtf >= TARGETS['rtf'])}"
        )


def restated(plan) -> bool:
    """Whether a plan is its solver's own: not solved again by the planner's insistent twin or by IPOPT's rescue."""
    return not plan.safety_insisted and RESCUED not in plan.status


def restatements(scenario, confidence, chosen: dict, chosen_states: np.ndarray, chosen_cost: float) -> float | None:
    """Opti's and do-mpc's rows (do-mpc on straight roads only); do-mpc's median over the uniform planner's, if measured."""
    # Opti: the default (non-uniform) horizon, through the planner's own plan()
    planner = PathPlanner(scenario, CAR, confidence, BACKENDS[CHOSEN])
    planner._solver = OptiIpopt(planner)  # same masks and warm start, the plain formulation
    states, plans = receding_horizon(planner, scenario)
    fell_back = [p for p in plans if not restated(p)]
    if fell_back:
        # the planner's fallbacks (its insistent twin, IPOPT's rescue) solve what the restatement
        # did not: their times are not the restatement's
        print(f"  {'Opti + IPOPT (MX)':<30} not measured: {len(fell_back)} of {len(plans)} solves fell back to the planner's own solvers (first: {fell_back[0].status[:160]})")
    else:
        text, _ = restated_row("Opti + IPOPT (MX)", np.array([p.solve_time_s for p in plans]), chosen, np.abs(states[:, 1] - chosen_states[:, 1]).max())
        print(text + f"; median {np.median([p.iterations for p in plans[1:]]):g} iterations; median cost {np.median([p.cost for p in plans]) / chosen_cost:.3f}x; failures {sum(not p.success for p in plans)}")
    # do-mpc: the uniform-step variant, against the planner on the same variant
    uniform_settings = uniform_variant(BACKENDS[CHOSEN], scenario.ego.speed_mps)
    uniform_planner, build_s, _ = timed(PathPlanner, scenario, CAR, confidence, uniform_settings)
    uniform_states, uniform_plans = receding_horizon(uniform_planner, scenario)
    uniform = solve_figures(uniform_plans)
    print(row(f"uniform {uniform_planner.step_times_s[0]:g} s: {CHOSEN}", uniform, chosen["median_ms"], build_s, uniform_planner.compile_time_s) + f"  ({len(uniform_plans)} solves)")
    if np.abs(uniform_planner.frame.curvature_1pm).max() > 1e-9:
        print(f"  {'uniform: do-mpc + IPOPT':<30} not posed on a curved road (its restatement's edges are constants)")
        return None
    result = do_mpc_run(uniform_planner, scenario)
    ratio = None
    if result is None:
        print(f"  {'uniform: do-mpc + IPOPT':<30} not installed (pip install -e '.[bench]')")
    else:
        states, times = result
        deviation = np.abs(states[:, 1] - uniform_states[:, 1]).max()
        f = time_figures(times)
        ratio = f["median_ms"] / uniform["median_ms"]
        print(
            f"  {'uniform: do-mpc + IPOPT':<30} {'':>7} {'':>8} {f['cold_ms']:>6.1f} ms {f['median_ms']:>6.2f} ms {f['p95_ms']:>6.2f} ms {f['max_ms']:>6.2f} ms {'':>9}  "
            f"{f['median_ms'] / chosen['median_ms']:>7.2f}x  ({ratio:.2f}x the uniform planner's median; max |y - uniform y| {deviation:.1e} m)"
        )
    return ratio


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-closed-loop", action="store_true", help="leave out the closed loop (it needs drivefeel.experiments.closedloop)")
    parser.add_argument("--all-backends", action="store_true", help="time B on IPOPT too (two more compiles of some 100 s each per scenario)")
    add_scenario_options(parser)
    args = parser.parse_args(argv)
    model = fixture_model()
    with fresh_compile_cache():
        print(f"planner benchmark: {CAR.name}; compiled with {codegen.find_compiler() or 'no compiler'} into a fresh cache; chosen backend: {CHOSEN}; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
        print(f"B's model: minimum_risk_bayes fitted on 90 synthetic runs (the tests' stand-in champion), planner cost {model.planner_spec['method']}")
        for name in args.scenarios:
            scenario = load_bundled(name)
            print(f"\n{name} ({scenario.ego.speed_mps * 3.6:g} km/h, {scenario.duration_s:g} s)")
            for planner_name in args.planners:
                confidence = model if planner_name == "B" else None
                labels = list(BACKENDS) if confidence is None or args.all_backends else list(MODEL_BACKENDS)
                bench_planner(f"planner {planner_name}", scenario, confidence, labels, args.skip_closed_loop)
        print("\n  build: construction incl. compile; compile: the C compiler's share (0 on a cache hit); cold: the first solve;")
        print("  median/p95/max: the warm solves of the run; iter: median/max iterations; x median: median / the chosen backend's (default horizon);")
        print("  Opti: the default horizon through the planner's plan(); uniform: fine_steps = N over the same horizon time, replanned at its step,")
        print("  the problem do-mpc can pose (one t_step); do-mpc's deviation is against the uniform planner's run")


if __name__ == "__main__":
    main()
