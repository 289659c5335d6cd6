"""Evaluation sweeps: a grid of closed loops (scenarios x speeds x styles x weights x models) on Dask.

A sweep is a TOML file::

    name = "styles"                    # [A-Za-z0-9][A-Za-z0-9_-]*; names the output folder
    description = "..."                # optional free text
    plant = "st"                       # optional: "mb" (CommonRoad multi-body, default) or "st"
    compile = false                    # optional: compile each planner to C (planner.codegen)

    [grid]
    scenarios = ["single_obstacle_30kmh", "tracks/my_track.toml", "cr/ZAM.xml"]  # required
    speeds_kmh = [30, 60]              # optional: overrides the ego's speed (see below)
    styles = ["prudent", "brisk"]      # optional: driving styles (planner.settings)
    Q = [1.0]                          # optional weight axes Q, S, L, R; each overrides the
    S = [30, 50, 80]                   #   style's and the scenario's value of that weight
    L = [10.0]
    R = [0, 10]
    models = ["data/processed/confidence-model.json", "models:/drivefeel-confidence@champion", "none"]

An axis left out is not varied: the scenario's own value (its speed, its weights, no style) is
used, and ``models`` defaults to ``["none"]``. A scenario is a bundled name, a scenario TOML or a
CommonRoad XML file (:func:`drivefeel.experiments.closedloop.resolve_scenario`); paths are relative to the
current directory. A model is an export ``FILE.json``, a registered ``models:/NAME@ALIAS`` (or
``/VERSION``) or ``none``. The sweep file says what runs: ``[planner]`` settings of
``drivefeel.toml`` do not apply. The closed loop is the base
:class:`~drivefeel.experiments.settings.LoopSettings` given to
:func:`~drivefeel.experiments.sweep.run.run_sweep` (the defaults unless given) with the file's
``plant`` and ``compile`` (:func:`~drivefeel.experiments.sweep.spec.loop_settings`).

The points are the Cartesian product of the axes in the order scenarios, speeds_kmh, styles,
Q, S, L, R, models (the last varying fastest), each axis in the order written; the point's
``index`` is its place in that order. A speed override keeps the scenario's stretch of road:
the run lasts ``duration_s * own_speed / speed``, so it ends where the scenario's own run ends
(never past the road's end) and the car passes the same obstacles at any speed.

Each point has a ``key``: the SHA-256 of the canonical JSON of its parameters, the content
hashes of its inputs (the scenario's file, a bundled scenario's TOML, the model's export) and
the hash of the closed loop's settings and vehicle
(:func:`~drivefeel.experiments.sweep.grid.settings_sha256`, which also covers
:data:`~drivefeel.experiments.sweep.grid.FORMAT`, so a change of defaults in the code or of this
package's meaning invalidates).

:func:`~drivefeel.experiments.sweep.run.run_sweep` writes ``<out>/<name>/``:

``points/<key>.json``
    One record per finished point (:func:`~drivefeel.experiments.sweep.point.run_point`), written
    by the client, atomically, as soon as the point's future completes.
``results.parquet``
    Every point of the grid in grid order (:data:`~drivefeel.experiments.sweep.table.COLUMNS`),
    whether it ran now or before.
``sweep.json``
    The spec, the counts of the last invocation and the MLflow parent run per tracking URI (its
    password left out).
``models/<name>.json``
    The export of each ``models:/`` reference, made once by the client before anything is
    submitted, so that workers only read files.

and records the sweep in MLflow experiment
:data:`~drivefeel.experiments.sweep.tracking.EXPERIMENT`: one parent run per output folder and
tracking store, one child per point record (its parameters and key as params, its numbers as
metrics, status and error as tags).

Failure and resumption. A point that raises on its worker (a scenario file that does not load,
a model file that is not an export, a worker that does not have the same files: their hashes
are checked) is a record with ``status = "failed"`` and its ``error``; the other points go on.
So is a point that no worker could run: Dask reruns the task of a worker that dies on another
worker, and gives up after ``distributed.scheduler.allowed-failures`` deaths (3; a point that
kills every worker it runs on), or a worker that cannot import drivefeel. What the client can
check without reading the inputs is refused before anything runs, as a
:class:`~drivefeel.experiments.sweep.spec.SweepError` (a bad sweep file, a scenario name that is
not bundled, a file or a registered model that does not exist). A re-run skips the points whose
record says ``ok`` and runs the rest, failed ones included (a failure may have been the
worker's). A client killed mid-sweep loses nothing but the points that were running; its re-run
completes the rest and logs to MLflow what the killed run could not (a child per record not yet
in the store). Points of an earlier grid that the current one no longer has stay in ``points/``
but not in the table. Only one sweep at a time may write a folder (a lock beside it,
``<out>/.<name>.sweep.lock``); a second one is refused.

The results do not depend on the number of workers: each point is a pure function of its
inputs. Only :data:`~drivefeel.experiments.sweep.table.VOLATILE_COLUMNS` (solve and wall times,
which worker, when) differ.

The package, one module per job (nothing is re-exported here):

- :mod:`~drivefeel.experiments.sweep.spec`: the sweep file: :class:`SweepSpec`, :class:`Grid`,
  :func:`load_sweep`, :class:`SweepError`, the loop settings of a sweep;
- :mod:`~drivefeel.experiments.sweep.grid`: the grid's points: :func:`expand`,
  :class:`SweepPoint`, the input hashes and keys;
- :mod:`~drivefeel.experiments.sweep.point`: one point's closed loop and its record
  (:func:`run_point`, on a worker);
- :mod:`~drivefeel.experiments.sweep.table`: the record's columns and ``results.parquet``;
- :mod:`~drivefeel.experiments.sweep.run`: :func:`run_sweep`, the Dask orchestration, the lock
  and the resumption;
- :mod:`~drivefeel.experiments.sweep.tracking`: the MLflow parent and child runs.
"""
