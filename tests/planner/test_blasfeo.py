"""fatrop on the BLASFEO built for this processor (planner/blasfeo.py): `make venv` builds it, the
planner loads it in place of CasADi's generic build, the plans are those of the generic build,
and where it cannot be used the planner keeps the bundled one and says why.

Each check runs in a fresh interpreter: which BLASFEO fatrop uses is settled once per process,
by whichever solver is created first."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from planner import blasfeo

ROOT = Path(__file__).resolve().parents[2]
CAN_RUN_NATIVE = set(blasfeo.CPU_FLAGS) <= blasfeo._cpu_flags()

#: Builds planners A and B (the fixture champion) on the 30 km/h obstacle, replans each 40 times
#: from its own predicted state (test_planner_solver's receding horizon), and prints which BLASFEO
#: fatrop ran on, the libraries the process mapped and both runs' states.
RUN = """
import json, sys
from pathlib import Path
sys.path.insert(0, {root!r})
from models import export
from planner.mpc_planner import PathPlanner
from planner.settings import PlannerSettings
from tests.planner.test_planner_solver import CAR, SCENARIO, receding_horizon
from tests.support import fixture_champion_document

runs = {{}}
for name, model in (("A", None), ("B", export.load(fixture_champion_document()))):
    planner = PathPlanner(SCENARIO, CAR, model, PlannerSettings())
    runs[name] = receding_horizon(planner, 40)[0][1:].tolist()
maps = sorted({{str(Path(line.split()[-1]).resolve()) for line in open("/proc/self/maps") if "libblasfeo" in line}})
print(json.dumps({{"linear_algebra": planner.linear_algebra, "mapped": maps, "runs": runs}}))
"""


def run(**env) -> dict:
    environment = {**os.environ, **env}
    done = subprocess.run([sys.executable, "-c", RUN.format(root=str(ROOT))], capture_output=True, text=True, env=environment, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def bundled():
    return run(**{blasfeo.NATIVE_ENV: "bundled"})


@pytest.mark.skipif(not CAN_RUN_NATIVE, reason=f"this processor lacks {' or '.join(blasfeo.CPU_FLAGS)}: the native build is never made or used here")
def test_make_venv_built_the_native_library_and_the_planner_runs_on_it_alone(bundled):
    native = run()
    assert blasfeo.native_path().is_file(), "make venv (scripts/build-blasfeo.sh) did not build the native BLASFEO"
    assert native["linear_algebra"] == f"native ({blasfeo.native_path()})"
    assert native["mapped"] == [str(blasfeo.native_path().resolve())]
    # the same plans as on the generic build: A to rounding, B (its confidence term) to 1e-4 m
    for name, tolerance in (("A", 1e-9), ("B", 1e-4)):
        deviation = np.abs(np.array(native["runs"][name]) - np.array(bundled["runs"][name]))[:, :2].max()
        assert deviation <= tolerance, (name, deviation)


def test_without_the_native_library_the_planner_keeps_the_bundled_one_and_says_why(bundled, tmp_path):
    assert bundled["linear_algebra"] == f"bundled (${blasfeo.NATIVE_ENV}=bundled)"
    assert bundled["mapped"] == [str(blasfeo.bundled_path().resolve())]
    missing = tmp_path / "libblasfeo.so.0"
    elsewhere = run(**{blasfeo.NATIVE_ENV: str(missing)})
    assert elsewhere["linear_algebra"] == f"bundled (no native build at {missing} (make venv builds it))"
    assert elsewhere["runs"] == bundled["runs"]


def test_the_vendored_blasfeo_is_the_version_casadi_bundles():
    """The native build replaces the bundled library only if they are the same version; a CasADi
    that bundles another one makes this fail, so that the vendored tree is updated with it."""
    assert blasfeo.bundles_vendored_version(), f"CasADi no longer bundles BLASFEO {blasfeo.VENDORED_VERSION}: update third_party/blasfeo"
    assert f"BLASFEO {blasfeo.VENDORED_VERSION} (" in (ROOT / "third_party" / "README.md").read_text()
