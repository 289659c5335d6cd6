"""The MPC: the prediction model, the potential fields, the path planner, the path tracker, and
the scenarios they plan on (TOML and CommonRoad XML).

Its settings live in :mod:`planner.settings` (no CasADi). It imports ``schemas``, ``foundation``
and ``vehicle``; what runs it (the closed loop) and the experiments built on it live in
:mod:`drivefeel.experiments`. The confidence model reaches it as an object from the export's
loader, never as an import of ``models``.
"""
