"""The application on top of the stages: the experiments (:mod:`drivefeel.experiments`), the
review in Rerun (:mod:`drivefeel.review`), the settings tree (:mod:`drivefeel.settings`) and the
``drivefeel`` command (:mod:`drivefeel.cli`). Nothing below imports it.
"""
