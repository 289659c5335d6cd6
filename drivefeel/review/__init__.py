"""Visual review in Rerun: sessions, classifiers and planner evaluations as ``.rrd`` recordings.

The review layer reads what the other stages wrote (the store, a model export, an evaluation's
folder) and imports them all; nothing imports it. Every recording has application id
``drivefeel``, a ``time`` timeline (seconds from the run's start, a duration), for obstacle
manoeuvres a second one, ``past_obstacle_cm`` (how far the car is past the obstacle's near face
along the road, whole cm, negative before it: runs line up on it), and no wall-clock
``log_time``, so the same input gives the same content. Planes (paths, roads, fields, index
spaces) are logged in 3D with z = 0 under ISO 8855 view coordinates (x forward, y left, z up)
and shown from above, framed on the manoeuvre; heat maps are one rectangle textured with the map
(:func:`drivefeel.review.recording.grid_mesh`). A scene that may
be stretched across is logged a second time under ``/lateral_x5``, whose Transform3D scales y
by 5: the views of it say "lateral ×5". Plots have no legend; their names say how runs are
coloured (by label in sessions, by planner and run in evaluations).

Entity layout (one for everything drivefeel logs)
-------------------------------------------------
Session recordings (:mod:`drivefeel.review.session`), recording id ``session:<session_id>``::

    /session                          TextDocument  the session's metadata (says SIMULATED when it is), every run's label and score
    /runs/<run_id>/info               TextDocument  run metadata, answers, AHP score, label, run-level indices
    /runs/<run_id>/questionnaire      BarChart      the five answers q1..q5
    /runs/<run_id>/signals/<column>   Scalars       each per-sample signal and index in the label's colour, on ``time`` (and ``past_obstacle_cm``)
    /runs/<run_id>/path               LineStrips3D  the path in the plane (static) in the label's colour, when positions exist
    /runs/<run_id>/position           Points3D      the car's position, on ``time`` (and ``past_obstacle_cm``)
    /runs/<run_id>/obstacle           LineStrips3D  the obstacle's near face (obstacle-avoidance runs)
    /groups/<group>/last_points       Points3D      the group's (test and speed) last points to steer on the lane's centre
    /groups/<group>/markers/<point>   Scalars       the same as markers on ``past_obstacle_cm``
    /lateral_x5                       Transform3D   y scaled by 5; below it /runs/<run_id>/{path,position,obstacle} and /groups/<group>/last_points again

Classifier recordings (:mod:`drivefeel.review.classifier`), recording id ``classifier:<model sha256[:12]>``::

    /classifier/info                  TextDocument  model, training data, the plane's two indices and where it cuts the others
    /classifier/training/<label>      Points3D      training runs over the two indices, coloured by label
    /classifier/centres               Points3D      class centres, labelled
    /classifier/regions               Mesh3D        the champion's decision regions (class colour per grid node, a pixel each)
    /classifier/cost                  Mesh3D        the confidence cost as a heat map

Evaluation recordings (:mod:`drivefeel.review.evaluation`), recording id ``evaluation:<name>``::

    /evaluation/info                  TextDocument  the report's tables (a simulation's outcome)
    /runs/<run>/scene/road            LineStrips3D  road edges and lane boundaries (curved roads as they are)
    /runs/<run>/scene/lanes           LineStrips3D  lane centre lines
    /runs/<run>/scene/obstacles       Boxes3D       static obstacle footprints
    /runs/<run>/scene/moving          Boxes3D       moving obstacles where they are, on ``time``
    /runs/<run>/last_points           Points3D      where the car's front is at each last point to steer
    /runs/<run>/path                  LineStrips3D  the executed path (static), in the run's colour
    /runs/<run>/path_points           Points3D      every executed point coloured by category: a label, gentler_than_domain or out_of_domain (A and B)
    /runs/<run>/car                   Boxes3D       the car's footprint, on ``time``
    /runs/<run>/horizon               LineStrips3D  the plan made at each replanning step, on ``time``
    /runs/<run>/signals/<column>      Scalars       a_y, lateral jerk, yaw rate, sideslip, wheel angle, solve time, on ``time``
    /runs/<run>/limits/<column>       Scalars       the constraint on that signal (+ and - limit), on ``time``
    /runs/<run>/judges/<check>        Scalars       nuPlan's six comfort signals (10 Hz) and lateral_offset_m, on ``time``
    /runs/<run>/judges/settled        Scalars       a marker at the settling time
    /runs/<run>/markers/<point>       Scalars       the last points to steer as markers on ``past_obstacle_cm``
    /comfort_limits/<check>           Scalars       nuPlan's bound of that check (+ and -), over every run's times
    /settling_limits/lateral_offset_m Scalars       the settled band (+ and -)
    /groups/<group>/judges            TextDocument  the group's judges, a row per run
    /fields/<scenario>_S<S>_L<L>      Mesh3D        S * obstacle field + L * road field, heat map, one per straight-road scenario and S and L
    /lateral_x5                       Transform3D   y scaled by 5; below it /runs/<run>/{scene/road,scene/lanes,scene/obstacles,scene/moving,last_points,path,car,horizon} again (straight roads; the car at the planner's 10 Hz)

Every temporal entity of a run with an obstacle in its lane is on ``past_obstacle_cm`` too.

:mod:`drivefeel.review.recording` holds what every recording shares: the stream, the atomic save, the
viewer, series and heat maps.
"""
