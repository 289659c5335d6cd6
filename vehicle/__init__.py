"""Shared physics, below both the field-test simulator and the planner: the vehicle's parameters
(:mod:`vehicle.params`), the plants (:mod:`vehicle.plant`), footprints (:mod:`vehicle.footprint`),
plane curves from their curvature (:mod:`vehicle.curves`), the last points to steer (:mod:`vehicle.steering_point`) and the index formulas
(:mod:`vehicle.indices`). Imports ``schemas`` only.
"""
