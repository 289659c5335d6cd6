"""The Dask cluster drivefeel's parallel commands run on: a local one, or a running scheduler.

``--workers N`` starts a local cluster of N worker processes (one thread each: the closed loop
and the validation are CPU-bound Python); ``--scheduler tcp://HOST:8786`` connects to a cluster
someone already runs (``dask scheduler`` and ``dask worker`` on each machine, see
docs/scaling.md). The workers import drivefeel themselves and read input files by the paths the
client gives, so every machine needs the same install and the same files at the same paths.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator


class ClusterError(RuntimeError):
    """A scheduler that cannot be reached: its ``address`` and the ``reason``."""

    def __init__(self, address: str, reason: str):
        super().__init__(f"{address}: {reason}")
        self.address, self.reason = address, reason


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None, timeout_s: float = 20.0) -> Iterator:
    """A ``distributed.Client`` on ``scheduler``, or on a local cluster of ``workers`` processes
    (closed again on exit). The client is not made the default one: pass it on (and
    ``loop=client.loop`` to ``as_completed``)."""
    import distributed

    if scheduler:
        try:
            client = distributed.Client(scheduler, timeout=f"{timeout_s:g}s", set_as_default=False)
        except (OSError, TimeoutError) as error:
            raise ClusterError(scheduler, f"cannot connect to the Dask scheduler: {error}") from None
        with client:
            yield client
        return
    # dashboard ":0": any free port for the scheduler's HTTP server (None still takes 8787)
    with (
        distributed.LocalCluster(n_workers=workers or 1, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs="ERROR") as cluster,
        distributed.Client(cluster, set_as_default=False) as client,
    ):
        yield client
