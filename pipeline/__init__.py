"""drivefeel's data pipeline: ingestion of raw test-track sessions, and the CLI."""
