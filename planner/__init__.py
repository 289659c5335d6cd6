"""Vehicle and plant models, potential fields, the MPC planner and tracker, simulation and evaluation
(arrive with the plant and planner issues)."""
