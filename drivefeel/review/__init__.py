"""Visual review in Rerun: sessions, classifiers and planner evaluations as ``.rrd`` recordings.

The review layer reads what the other stages wrote (the store, a model export, an evaluation's
folder) and imports them all; nothing imports it. Every recording has application id
``drivefeel``, one ``time`` timeline (seconds from the run's start, a duration) and no wall-clock
``log_time``, so the same input gives the same content. Planes (paths, roads, fields, index
spaces) are logged in 3D with z = 0 under ISO 8855 view coordinates (x forward, y left, z up)
and shown from above; heat maps are coloured meshes.

Entity layout (one for everything drivefeel logs)
-------------------------------------------------
Session recordings (:mod:`drivefeel.review.session`), recording id ``session:<session_id>``::

    /session                          TextDocument  the session's metadata (says SIMULATED when it is)
    /runs/<run_id>/info               TextDocument  run metadata, answers, AHP score, label, run-level indices
    /runs/<run_id>/questionnaire      BarChart      the five answers q1..q5
    /runs/<run_id>/signals/<column>   Scalars       each per-sample signal and index, on ``time``
    /runs/<run_id>/path               LineStrips3D  the path in the plane (static), when positions exist
    /runs/<run_id>/position           Points3D      the car's position, on ``time``

Classifier recordings (:mod:`drivefeel.review.classifier`), recording id ``classifier:<model sha256[:12]>``::

    /classifier/info                  TextDocument  model, training data, the plane's two indices and where it cuts the others
    /classifier/training/<label>      Points3D      training runs over the two indices, coloured by label
    /classifier/centres               Points3D      class centres, labelled
    /classifier/regions               Mesh3D        the champion's decision regions (class colour per grid vertex)
    /classifier/cost                  Mesh3D        the confidence cost as a heat map

Evaluation recordings (:mod:`drivefeel.review.evaluation`), recording id ``evaluation:<name>``::

    /evaluation/info                  TextDocument  the report's tables
    /runs/<run>/scene/road            LineStrips3D  road edges and lane boundaries
    /runs/<run>/scene/lanes           LineStrips3D  lane centre lines
    /runs/<run>/scene/obstacles       Boxes3D       obstacle footprints
    /runs/<run>/scene/field           Mesh3D        S * obstacle field + L * road field, heat map
    /runs/<run>/path                  LineStrips3D  the executed path (static)
    /runs/<run>/path_points           Points3D      every executed point coloured good / normal / poor (A and B)
    /runs/<run>/car                   Boxes3D       the car's footprint, on ``time``
    /runs/<run>/horizon               LineStrips3D  the plan made at each replanning step, on ``time``
    /runs/<run>/signals/<column>      Scalars       a_y, lateral jerk, yaw rate, sideslip, wheel angle, solve time, on ``time``
    /runs/<run>/limits/<column>       Scalars       the constraint on that signal (+ and - limit), on ``time``

:mod:`drivefeel.review.recording` holds what every recording shares: the stream, the atomic save, the
viewer, series and heat maps.
"""
