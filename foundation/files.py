"""The processed store's mechanics: atomic writes, the lock, content hashes and the manifest.

Every file in the store is written to a temporary name beside its target and renamed over it, so a
reader (or a crash) sees the old file or the new one, never half of one.
"""

from __future__ import annotations

import hashlib
import json
import os
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator

LOCK = ".ingest.lock"
TMP_SUFFIX = ".tmp"


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def atomic_write(path: Path, write: Callable[[Path], None]) -> None:
    """Call ``write`` on a temporary path beside ``path``, flush it to disk, then rename it over ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}{TMP_SUFFIX}")
    try:
        write(tmp)
        with open(tmp, "rb+") as handle:
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def json_ready(value):
    """``value`` as plain JSON data: dict keys as text, tuples as lists, numpy scalars as Python's,
    NaN and infinities as None (so ``write_json`` can refuse NaN)."""
    import numpy as np

    if isinstance(value, dict):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    return value


def read_parquet_metadata(path: Path) -> dict:
    """The metadata :func:`write_parquet` stored in ``path`` ({} when there is none)."""
    import pyarrow.parquet as pq

    found = (pq.read_schema(path).metadata or {}).get(PARQUET_METADATA_KEY)
    return json.loads(found) if found else {}


def write_json(path: Path, document: dict) -> None:
    text = json.dumps(document, indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


#: The key of drivefeel's own metadata in a Parquet file's schema (JSON).
PARQUET_METADATA_KEY = b"drivefeel"


def write_parquet(path: Path, frame, metadata: dict | None = None) -> None:
    """Write a frame without its index; only text columns are dictionary-encoded (ids repeat,
    measured floats do not, and trying costs most of the write). ``metadata`` (JSON) travels in
    the file's schema under :data:`PARQUET_METADATA_KEY`."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(frame, preserve_index=False)
    if metadata is not None:
        table = table.replace_schema_metadata({**(table.schema.metadata or {}), PARQUET_METADATA_KEY: json.dumps(metadata, sort_keys=True).encode()})
    text = [f.name for f in table.schema if pa.types.is_string(f.type) or pa.types.is_large_string(f.type)]
    atomic_write(path, lambda tmp: pq.write_table(table, tmp, use_dictionary=text))


def remove_stale_temporaries(root: Path) -> None:
    """Temporary files a crashed writer left behind (only called under the lock)."""
    for tmp in root.rglob(f".*{TMP_SUFFIX}"):
        tmp.unlink(missing_ok=True)


class LockTimeout(RuntimeError):
    """Another ingest held the store's lock for longer than we were willing to wait."""


@contextmanager
def locked(root: Path, timeout_s: float, on_wait: Callable[[], None] | None = None) -> Iterator[None]:
    """Hold the store's lock; a second process waits here until the first is done."""
    from filelock import FileLock, Timeout

    root.mkdir(parents=True, exist_ok=True)
    lock = FileLock(root / LOCK)
    try:
        lock.acquire(timeout=0)
    except Timeout:
        if on_wait is not None:
            on_wait()
        try:
            lock.acquire(timeout=timeout_s)
        except Timeout:
            raise LockTimeout(f"{root / LOCK} is held by another ingest for more than {timeout_s:g} s") from None
    try:
        yield
    finally:
        lock.release()


def read_manifest(path: Path) -> dict:
    """A store's manifest, or an empty one where there is none yet."""
    if not path.exists():
        return {"sessions": {}}
    return json.loads(path.read_text(encoding="utf-8"))


def hash_tree(folder: Path) -> dict[str, tuple[str, bytes | None]]:
    """Every file below ``folder`` (relative posix path) with its content hash and its bytes.

    A symbolic link is hashed by its target's name, not followed: where it leads is the
    session's rules' business, and reading it must not reach outside the folder.
    """
    found = {}
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if any(part.startswith(".") for part in Path(name).parts):
            continue
        if path.is_symlink():
            found[name] = (sha256(b"link:" + os.readlink(path).encode()), None)
        elif path.is_file():
            with open(path, "rb") as handle:
                data = handle.read()
            found[name] = (sha256(data), data)
    return found
