"""pandera schemas for what a raw test-track session must be: its metadata, run logs and questionnaire.

The rules live here and nowhere else; ``pipeline.ingest`` applies them and turns their failures
into reports.
"""
