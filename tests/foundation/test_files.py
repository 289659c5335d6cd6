"""foundation.files: a failed atomic write leaves the old file (the store's other guarantees are
tests/pipeline/test_store.py's)."""

from __future__ import annotations

from pathlib import Path

import pytest

from foundation.files import atomic_write


def test_failed_write_keeps_the_old_file(tmp_path):
    target = tmp_path / "table.json"
    target.write_text("old")

    def half_then_fail(tmp: Path):
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError):
        atomic_write(target, half_then_fail)
    assert target.read_text() == "old"
    assert list(tmp_path.iterdir()) == [target]
