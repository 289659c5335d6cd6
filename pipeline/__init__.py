"""Ingestion and the labelled dataset: raw test-track sessions in, the processed store out.

Readers (:mod:`pipeline.readers`), the session contract and its checks (:mod:`pipeline.session`,
:mod:`pipeline.runlog`, :mod:`pipeline.failures`), the ingest itself (:mod:`pipeline.ingest`), the
questionnaire's AHP weights and scores (:mod:`pipeline.ahp`, :mod:`pipeline.scores`), the
labelled runs (:mod:`pipeline.dataset`) and the screening of candidate indices
(:mod:`pipeline.screen`). Its settings: :mod:`pipeline.settings`. It imports only
``schemas``, ``foundation`` and ``vehicle`` (the index formulas).
"""
