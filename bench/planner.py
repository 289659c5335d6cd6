"""Planner speed: the MPC planner's solve per backend, the tracker's step and the closed loop.

At 30 and 60 km/h (the bundled ``single_obstacle_30kmh`` and ``single_obstacle_60kmh``) this
script times

* the planner, :meth:`planner.mpc_planner.PathPlanner.plan`, over a receding-horizon run on its
  own prediction model (each plan's first input applied), for each backend: fatrop compiled (the
  one the bench measures targets on), fatrop interpreted, IPOPT interpreted and IPOPT compiled.
  It prints the median, p95 and max solve time (``Plan.solve_time_s``, the solver call), the
  cold first solve, the iterations, the construction time and the compiler's share of it (the
  cache is a temporary directory, so the compile is measured every run);
* the same OCP posed the plain way, CasADi Opti with IPOPT and no expansion, and with do-mpc
  (the ``bench`` extra), as ratios of their median solve to the chosen backend's, with the
  largest deviation of their run from the chosen backend's (a check that they solve the same
  problem);
* the tracker, one whole :meth:`planner.mpc_tracker.PathTracker.step` call (linearising,
  building and solving its QP) along the planner's paths;
* the closed loop with the single-track plant, :func:`drivefeel.experiments.closedloop.run_closed_loop`, as a
  real-time factor (scenario seconds per wall second).

Targets are printed beside the figures as pass/fail text; the exit code is 0 whatever they are.
Run from the repository root: ``.venv/bin/python bench/planner.py``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import casadi  # noqa: E402
import numpy as np  # noqa: E402

from bench.timing import timed  # noqa: E402
from planner import codegen, fields, prediction  # noqa: E402
from planner.mpc_planner import SLACK_GROUPS, PathPlanner  # noqa: E402
from planner.mpc_tracker import PathTracker, ReferencePath  # noqa: E402
from planner.scenario import load_bundled  # noqa: E402
from planner.settings import PlannerSettings
from vehicle.params import vehicle  # noqa: E402

SCENARIOS = ("single_obstacle_30kmh", "single_obstacle_60kmh")
BACKENDS = {
    "fatrop compiled": PlannerSettings(solver="fatrop", compile=True),
    "fatrop interpreted": PlannerSettings(solver="fatrop"),
    "ipopt interpreted": PlannerSettings(solver="ipopt"),
    "ipopt compiled": PlannerSettings(solver="ipopt", compile=True),
}
CHOSEN = "fatrop compiled"
TARGETS = {"median_ms": 2.5, "p95_ms": 5.0, "cold_ms": 50.0, "horizon_s": 2.0, "tracker_ms": 0.3, "rtf": 20.0, "vs_do_mpc": 5.0}
CAR = vehicle()


def verdict(ok: bool) -> str:
    return "pass" if ok else "FAIL"


def receding_horizon(planner: PathPlanner, scenario) -> tuple[np.ndarray, list]:
    """Replan every step from the predicted state for the scenario's duration."""
    step = prediction.discrete(CAR, planner.dt_s, planner.speed_mps)
    x = np.array([scenario.ego.x_m, scenario.ego.y_m, scenario.ego.psi_rad, 0.0, 0.0, 0.0])
    states, plans = [x], []
    for _ in range(int(round(scenario.duration_s / planner.dt_s))):
        plans.append(planner.plan(x))
        x = np.array(step(x, plans[-1].inputs[0])).ravel()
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


class OptiIpopt:
    """The planner's OCP restated with CasADi Opti and IPOPT, MX without expansion.

    A deliberate restatement for comparison only: it is the plain way to pose the problem, which
    the planner's stage-wise SX assembly replaces. It takes the planner's decision layout, bounds,
    parameters and warm start through the same call as the planner's own solver, so that only the
    formulation differs. Its multipliers are warm-started from its own previous solve.
    """

    def __init__(self, planner: PathPlanner):
        s, v, w, sc = planner.settings, vehicle.params, planner.scenario.weights, planner.scenario
        n, n_obstacles = s.horizon_steps, len(sc.obstacles)
        opti = casadi.Opti()
        z, p = opti.variable(planner._n_z), opti.parameter(6 + 2 * (n + 1) + n_obstacles * (n + 1))
        X = [z[planner._x_index[:, k].tolist()] for k in range(n + 1)]
        U = [z[int(planner._u_index[0, k])] for k in range(n)]
        slack_rows = np.flatnonzero((planner._lbx == 0) & (planner._ubx == np.inf))
        S = casadi.reshape(z[slack_rows.tolist()], len(SLACK_GROUPS), n + 1)
        step, out = prediction.discrete(v, planner.dt_s, planner.speed_mps), prediction.outputs(v)
        beside = casadi.reshape(p[8 + 2 * n :], n_obstacles, n + 1)
        opti.subject_to(X[0] == p[:6])
        cost = s.slack_weight * (casadi.sum1(casadi.sum2(S)) + casadi.sumsqr(S))
        for k in range(n + 1):
            x, u, sl = X[k], (U[k] if k < n else 0), S[:, k]
            if k < n:
                opti.subject_to(X[k + 1] == step(x, u))
            indices, sideslip = out(x, u, planner.speed_mps)
            cost += w.Q * ((x[1] - planner.lane_y_m) ** 2 + s.heading_weight * x[2] ** 2 + s.steer_rate_weight * u**2)
            cost += w.S * sum(fields.obstacle_potential(x[0], x[1], o, v.length_m, v.width_m, s.fields) for o in sc.obstacles)
            cost += w.L * fields.road_potential(x[1], planner.right_edge_y_m, planner.left_edge_y_m, v.width_m, s.fields)
            for value, bound in ((indices[1], s.max_lateral_acceleration_mps2), (sideslip, s.max_sideslip_rad), (indices[2], s.max_yaw_rate_radps)):
                slack = sl[0] * bound / s.max_lateral_acceleration_mps2
                opti.subject_to(value - slack <= bound)
                opti.subject_to(value + slack >= -bound)
            for corner in (v.length_m / 2 * x[2], -v.length_m / 2 * x[2]):
                opti.subject_to(x[1] + v.width_m / 2 + corner - sl[1] <= planner.left_edge_y_m - s.fields.edge_margin_m)
                opti.subject_to(x[1] - v.width_m / 2 - corner + sl[1] >= planner.right_edge_y_m + s.fields.edge_margin_m)
            for i, o in enumerate(sc.obstacles):
                opti.subject_to(beside[i, k] * (planner.obstacle_sides[i] * (x[1] - o.y_m) - planner._half_extents(o)[1]) + sl[2] >= 0)
            opti.subject_to(p[6 + k] * (planner.side * x[5] - s.onset_steer_rad) + sl[2] >= 0)
            opti.subject_to(p[7 + n + k] * (planner.side * x[2] + s.approach_heading_tolerance_rad) + sl[2] >= 0)
        finite = np.flatnonzero(np.isfinite(planner._lbx) | np.isfinite(planner._ubx)).tolist()
        opti.subject_to(opti.bounded(planner._lbx[finite], z[finite], planner._ubx[finite]))
        opti.minimize(cost)
        opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes", "max_iter": s.max_iterations, "tol": s.tolerance, "warm_start_init_point": "yes"})
        self.opti, self.z, self.p, self._lam = opti, z, p, None

    def __call__(self, x0, p, **_):
        self.opti.set_value(self.p, p)
        self.opti.set_initial(self.z, x0)
        if self._lam is not None:
            self.opti.set_initial(self.opti.lam_g, self._lam)
        try:
            solution = self.opti.solve()
        except RuntimeError:
            solution = self.opti.debug
        self._lam = solution.value(self.opti.lam_g)
        return {"x": solution.value(self.z), "f": solution.value(self.opti.f), "lam_g": np.zeros(0)}

    def stats(self) -> dict:
        return self.opti.stats()


def do_mpc_planner(planner: PathPlanner):
    """The planner's OCP restated with do-mpc (discrete model, IPOPT), for comparison only.

    do-mpc poses a stage cost of (x_k, u_k) for k < N and a terminal cost of x_N alone (the
    planner too takes the last point's steering rate as zero), so the last point's path
    constraints are left out; the
    slacks are extra inputs, bounded below by 0 and penalised in the stage cost as in the
    planner; the masks are time-varying parameters. Returns ``None`` when do-mpc is missing.
    """
    try:
        import do_mpc
    except ImportError:
        return None
    s, v, w, sc = planner.settings, vehicle.params, planner.scenario.weights, planner.scenario
    n, n_obstacles, n_slack = s.horizon_steps, len(sc.obstacles), len(SLACK_GROUPS)
    model = do_mpc.model.Model("discrete")
    x = model.set_variable("_x", "x", (6, 1))
    u = model.set_variable("_u", "rate")
    sl = model.set_variable("_u", "slack", (n_slack, 1))
    mask = model.set_variable("_tvp", "mask", (2 + n_obstacles, 1))  # onset, approach, beside per obstacle
    model.set_rhs("x", prediction.discrete(v, planner.dt_s, planner.speed_mps)(x, u))
    indices, sideslip = prediction.outputs(v)(x, u, planner.speed_mps)
    track = (x[1] - planner.lane_y_m) ** 2 + s.heading_weight * x[2] ** 2
    potential = w.S * sum(fields.obstacle_potential(x[0], x[1], o, v.length_m, v.width_m, s.fields) for o in sc.obstacles)
    potential += w.L * fields.road_potential(x[1], planner.right_edge_y_m, planner.left_edge_y_m, v.width_m, s.fields)
    model.set_expression("lterm", w.Q * (track + s.steer_rate_weight * u**2) + potential + s.slack_weight * (casadi.sum1(sl) + casadi.sumsqr(sl)))
    model.set_expression("mterm", w.Q * track + potential)
    limits = (s.max_lateral_acceleration_mps2, s.max_sideslip_rad, s.max_yaw_rate_radps)
    rows, bounds = [], []
    for value, bound in zip((indices[1], sideslip, indices[2]), limits):
        rows += [value - sl[0] * bound / limits[0], -value - sl[0] * bound / limits[0]]
        bounds += [bound, bound]
    for corner in (v.length_m / 2 * x[2], -v.length_m / 2 * x[2]):
        rows += [x[1] + v.width_m / 2 + corner - sl[1], -(x[1] - v.width_m / 2 - corner + sl[1])]
        bounds += [planner.left_edge_y_m - s.fields.edge_margin_m, -(planner.right_edge_y_m + s.fields.edge_margin_m)]
    rows += [-(mask[2 + i] * (planner.obstacle_sides[i] * (x[1] - o.y_m) - planner._half_extents(o)[1]) + sl[2]) for i, o in enumerate(sc.obstacles)]
    rows += [-(mask[0] * (planner.side * x[5] - s.onset_steer_rad) + sl[2]), -(mask[1] * (planner.side * x[2] + s.approach_heading_tolerance_rad) + sl[2])]
    bounds += [0.0] * (n_obstacles + 2)
    for i, row in enumerate(rows):  # as the model's expressions: setup() replaces the symbols
        model.set_expression(f"c{i}", row)
    model.setup()
    mpc = do_mpc.controller.MPC(model)
    mpc.settings.n_horizon, mpc.settings.t_step, mpc.settings.store_full_solution = n, planner.dt_s, False
    mpc.settings.nlpsol_opts = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.max_iter": s.max_iterations, "ipopt.tol": s.tolerance}
    mpc.set_objective(lterm=model.aux["lterm"], mterm=model.aux["mterm"])
    for i, bound in enumerate(bounds):
        mpc.set_nl_cons(f"c{i}", model.aux[f"c{i}"], ub=bound)
    mpc.bounds["lower", "_x", "x"] = [-np.inf] * 5 + [-v.max_steer_rad]
    mpc.bounds["upper", "_x", "x"] = [np.inf] * 5 + [v.max_steer_rad]
    mpc.bounds["lower", "_u", "rate"], mpc.bounds["upper", "_u", "rate"] = -v.max_steer_rate_radps, v.max_steer_rate_radps
    mpc.bounds["lower", "_u", "slack"] = np.zeros(n_slack)
    template, current = mpc.get_tvp_template(), {"mask": np.zeros((2 + n_obstacles, n + 1))}

    def tvp(_t):
        for k in range(n + 1):
            template["_tvp", k, "mask"] = current["mask"][:, k]
        return template

    mpc.set_tvp_fun(tvp)
    mpc.setup()
    return mpc, current


def do_mpc_run(planner: PathPlanner, scenario) -> tuple[np.ndarray, list[float]] | None:
    """A receding-horizon run of the do-mpc restatement with the planner's masks; (states, solve seconds)."""
    built = do_mpc_planner(planner)
    if built is None:
        return None
    mpc, current = built
    n = planner.settings.horizon_steps
    step = prediction.discrete(CAR, planner.dt_s, planner.speed_mps)
    x = np.array([scenario.ego.x_m, scenario.ego.y_m, scenario.ego.psi_rad, 0.0, 0.0, 0.0])
    mpc.x0 = x
    mpc.set_initial_guess()
    states, times = [x], []
    for _ in range(int(round(scenario.duration_s / planner.dt_s))):
        predicted_x = x[0] + planner.speed_mps * planner.dt_s * np.arange(n + 1)
        current["mask"] = np.vstack([planner._onset_mask(x), planner._approach(predicted_x), planner._beside(predicted_x)])
        u, seconds, _ = timed(mpc.make_step, x)
        times.append(seconds)
        x = np.array(step(x, float(np.ravel(u)[0]))).ravel()
        states.append(x)
    return np.array(states), times


def tracker_step_times(plans: list, speed_mps: float) -> np.ndarray:
    """Seconds per whole :meth:`PathTracker.step` along each plan's path, from its first point."""
    tracker, times = PathTracker(CAR), []
    for plan in plans:
        X = plan.states
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(X[:, 0]), np.diff(X[:, 1])))])
        reference = ReferencePath(X[:, 0], X[:, 1], X[:, 2], np.gradient(X[:, 2], s))
        measurement = {"x_m": X[0, 0], "y_m": X[0, 1], "psi_rad": X[0, 2], "vx_mps": speed_mps, "vy_mps": X[0, 3], "yaw_rate_radps": X[0, 4]}
        _, seconds, _ = timed(tracker.step, measurement, reference)
        times.append(seconds)
    return np.array(times)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-closed-loop", action="store_true", help="leave out the closed loop (it needs drivefeel.experiments.closedloop)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="drivefeel_bench_cache_") as cache:
        os.environ[codegen.CACHE_DIR_ENV] = cache
        print(f"planner benchmark: {CAR.name}; compiled with {codegen.find_compiler() or 'no compiler'} into a fresh cache; chosen backend: {CHOSEN}")
        for name in SCENARIOS:
            scenario = load_bundled(name)
            print(f"\n{name} ({scenario.ego.speed_mps * 3.6:g} km/h, {scenario.duration_s:g} s)")
            print(f"  {'backend':<20} {'build':>7} {'compile':>8} {'cold':>8} {'median':>8} {'p95':>8} {'max':>8} {'iter':>5} {'fail':>5}  {'x median':>8}")
            runs = {}
            for label, settings in BACKENDS.items():
                planner, build_s, _ = timed(PathPlanner, scenario, CAR, None, settings)
                states, plans = receding_horizon(planner, scenario)
                runs[label] = (planner, states, plans, solve_figures(plans), build_s)
            chosen_planner, chosen_states, chosen_plans, chosen, _ = runs[CHOSEN]
            for label, (planner, _, _, f, build_s) in runs.items():
                shown = label if planner.backend in label else f"{label} [{planner.backend}]"  # a failed compile shows
                print(
                    f"  {shown:<20} {build_s:>5.2f} s {planner.compile_time_s:>6.2f} s {f['cold_ms']:>5.1f} ms {f['median_ms']:>5.2f} ms {f['p95_ms']:>5.2f} ms "
                    f"{f['max_ms']:>5.2f} ms {f['iterations']:>3}/{f['max_iterations']:<3} {f['failures']:>3}  {f['median_ms'] / chosen['median_ms']:>7.2f}x"
                )
            for label, run in (("Opti + IPOPT (MX)", "opti"), ("do-mpc + IPOPT", "do_mpc")):
                if run == "opti":
                    planner = PathPlanner(scenario, CAR, settings=BACKENDS[CHOSEN])
                    planner._solver = OptiIpopt(planner)  # same masks and warm start, the plain formulation
                    states, plans = receding_horizon(planner, scenario)
                    times = np.array([p.solve_time_s for p in plans])
                else:
                    result = do_mpc_run(chosen_planner, scenario)
                    if result is None:
                        print(f"  {label:<20} not installed (pip install -e '.[bench]')")
                        continue
                    states, times = result[0], np.array(result[1])
                warm = times[1:] * 1e3
                deviation = np.abs(states[:, 1] - chosen_states[:, 1]).max()
                ratio = np.median(warm) / chosen["median_ms"]
                print(
                    f"  {label:<20} {'':>7} {'':>8} {times[0] * 1e3:>5.1f} ms {np.median(warm):>5.2f} ms {np.percentile(warm, 95):>5.2f} ms {warm.max():>5.2f} ms {'':>9}  {ratio:>7.2f}x"
                    f"  (max |y - chosen y| {deviation:.1e} m)" + (f"; target >= {TARGETS['vs_do_mpc']:g}x: {verdict(ratio >= TARGETS['vs_do_mpc'])}" if run == "do_mpc" else "")
                )
            horizon_s = chosen_planner.settings.horizon_steps * chosen_planner.dt_s
            print(
                f"  targets ({CHOSEN}, horizon {horizon_s:g} s): median <= {TARGETS['median_ms']:g} ms {verdict(chosen['median_ms'] <= TARGETS['median_ms'])}, "
                f"p95 <= {TARGETS['p95_ms']:g} ms {verdict(chosen['p95_ms'] <= TARGETS['p95_ms'])}, cold <= {TARGETS['cold_ms']:g} ms (compile excluded) "
                f"{verdict(chosen['cold_ms'] <= TARGETS['cold_ms'])}, horizon >= {TARGETS['horizon_s']:g} s {verdict(horizon_s >= TARGETS['horizon_s'])}"
            )
            tracker = tracker_step_times(chosen_plans, scenario.ego.speed_mps) * 1e3
            print(
                f"  tracker step (linearise, build and solve its QP): median {np.median(tracker):.3f} ms, p95 {np.percentile(tracker, 95):.3f} ms, "
                f"max {tracker.max():.3f} ms; target median <= {TARGETS['tracker_ms']:g} ms: {verdict(np.median(tracker) <= TARGETS['tracker_ms'])}"
            )
            if not args.skip_closed_loop:
                from drivefeel.experiments.closedloop import run_closed_loop
                from drivefeel.experiments.settings import LoopSettings
                from vehicle.plant import PlantSettings

                loop = LoopSettings(plant=PlantSettings(model="st"), planner=BACKENDS[CHOSEN])
                run_closed_loop(scenario, CAR, settings=loop)  # warm-up: the library is cached now
                _, seconds, _ = timed(run_closed_loop, scenario, CAR, None, loop)
                rtf = scenario.duration_s / seconds
                print(f"  closed loop, st plant, {CHOSEN}: {seconds:.2f} s wall, {rtf:.1f}x real time; target >= {TARGETS['rtf']:g}x: {verdict(rtf >= TARGETS['rtf'])}")
        print("\n  build: construction incl. compile; compile: the C compiler's share (0 on a cache hit); cold: the first solve;")
        print("  median/p95/max: the warm solves of the run; iter: median/max iterations; x median: median / the chosen backend's")


if __name__ == "__main__":
    main()
