"""What runs the MPC and what is built on it: the closed loop (:mod:`~drivefeel.experiments.closedloop`),
the paper suite and its report (:mod:`~drivefeel.experiments.suite`, :mod:`~drivefeel.experiments.figures`),
the sweeps (:mod:`~drivefeel.experiments.sweep`), and their settings (:mod:`~drivefeel.experiments.settings`).
"""
