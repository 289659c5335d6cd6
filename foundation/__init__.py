"""Foundations every stage builds on, and nothing of drivefeel's above them.

- :mod:`foundation.files`: atomic writes, the store's lock, content hashes, JSON-ready values;
- :mod:`foundation.catalog`: every dataset of the store and of an evaluation, by name;
- :mod:`foundation.config`: the settings loader (``drivefeel.toml``, ``--set``) over any dataclass tree;
- :mod:`foundation.tracking`: MLflow helpers (the default tracking URI, experiments, quiet imports);
- :mod:`foundation.cluster`: the Dask client of ``--workers`` and ``--scheduler``.

It imports only :mod:`schemas` and third-party libraries.
"""

from importlib.metadata import version

__version__ = version("drivefeel")
