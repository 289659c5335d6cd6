"""The four confidence classifiers, their one CasADi cost, cross-validation, training in MLflow,
and the planner export. Imports ``schemas``, ``foundation`` and ``vehicle`` only."""
