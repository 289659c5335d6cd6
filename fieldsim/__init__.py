"""The field-test simulator: simulated drivers, logger and questionnaire, written as raw sessions.

Everything it writes says ``simulated = true``; ``docs/simulated-data.md`` describes the models.
"""
