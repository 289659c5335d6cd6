"""Vehicle and plant models, potential fields, the MPC planner and tracker, simulation and evaluation
and the driving styles."""
