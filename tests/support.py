"""What the tests share: paths, and (built once per test run) the expensive fixtures' builders."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"
