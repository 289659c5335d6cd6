"""scripts/review_check.py: the blueprint tabs it finds and rewrites, its not-blank measure and its
errors on real recordings made here (no browser); and, marked ``browser``, the whole check in
Chromium on one such recording (run with ``pytest -m browser tests/review_check``; `make test`
skips it: it needs scripts/install-browser.sh)."""

from __future__ import annotations

import importlib.util
import io
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("review_check", REPO / "scripts" / "review_check.py")
review_check = importlib.util.module_from_spec(spec)
sys.modules["review_check"] = review_check
spec.loader.exec_module(review_check)

TAB_NAMES = ["wave", "dots", "notes"]


@pytest.fixture(scope="module")
def tabbed_recording(tmp_path_factory) -> Path:
    """A recording whose blueprint holds three tabs of different kinds, each with data to show."""
    import rerun as rr
    import rerun.blueprint as rrb

    path = tmp_path_factory.mktemp("review-check") / "tabbed.rrd"
    stream = rr.RecordingStream("review-check-test", recording_id="tabbed")
    blueprint = rrb.Blueprint(rrb.Tabs(rrb.TimeSeriesView(origin="/wave", name=TAB_NAMES[0]), rrb.Spatial2DView(origin="/dots", name=TAB_NAMES[1]), rrb.TextDocumentView(origin="/notes", name=TAB_NAMES[2])))
    stream.save(path, default_blueprint=blueprint)
    t = np.arange(200) * 0.05
    stream.send_columns("/wave", indexes=[rr.TimeColumn("t", duration=t)], columns=rr.Scalars.columns(scalars=np.sin(t)))
    stream.log("/dots", rr.Points2D(np.random.default_rng(0).uniform(0, 10, (300, 2)), radii=0.15, colors=[230, 120, 30]), static=True)
    stream.log("/notes", rr.TextDocument("# Notes\n\nA text tab, so that every tab looks different.", media_type=rr.MediaType.MARKDOWN), static=True)
    stream.flush()
    return path


def test_the_tabs_of_the_blueprint_are_found_in_order(tabbed_recording):
    store, chunks, tabs = review_check.blueprint_tabs(tabbed_recording)
    assert store.kind == "blueprint" and chunks
    assert [tab.name for tab in tabs] == TAB_NAMES
    assert len({tab.container for tab in tabs}) == 1


def test_a_tab_variant_makes_that_tab_active_and_keeps_the_rest(tabbed_recording, tmp_path):
    from rerun.chunk import RrdReader

    store, chunks, tabs = review_check.blueprint_tabs(tabbed_recording)
    variant = review_check.write_tab_variant(store, chunks, tabs[2], tmp_path / "notes.rbl")
    reader = RrdReader(variant)
    assert [s.kind for s in reader.blueprints()] == ["blueprint"] and not reader.recordings()
    active = [
        value
        for chunk in reader.stream(store=reader.blueprints()[0]).to_chunks()
        if chunk.entity_path == tabs[2].container and "ContainerBlueprint:active_tab" in (batch := chunk.to_record_batch()).schema.names
        for value in batch.column("ContainerBlueprint:active_tab").to_pylist()
    ]
    assert active == [[tabs[2].child]] or active == [tabs[2].child]
    _, _, again = review_check.blueprint_tabs(variant)
    assert [tab.name for tab in again] == TAB_NAMES


def png(rgb: np.ndarray) -> bytes:
    from PIL import Image

    out = io.BytesIO()
    Image.fromarray(rgb.astype(np.uint8)).save(out, format="PNG")
    return out.getvalue()


def test_the_measure_counts_the_tiles_unlike_the_empty_viewer():
    tile = review_check.TILE
    empty = np.full((2 * tile, 4 * tile, 3), 13)
    _, _, colours, empty_rgb = review_check.measure(png(empty), None)
    assert colours == 1
    assert review_check.measure(png(empty), empty_rgb)[:2] == (0.0, 0.0)
    line = empty.copy()
    line[tile // 2, :] = [200, 60, 10]  # one pixel row across the top tiles: a thin plotted line
    tiles, pixels, colours, _ = review_check.measure(png(line), empty_rgb)
    assert tiles == pytest.approx(0.5) and pixels == pytest.approx(1 / (2 * tile)) and colours == 2
    faint = empty + review_check.PIXEL_TOLERANCE // 3 - 1  # under the tolerance: no content
    assert review_check.measure(png(faint), empty_rgb)[:2] == (0.0, 0.0)


def test_a_missing_recording_is_named_with_its_fix(tmp_path, capsys):
    missing = tmp_path / "nowhere.rrd"
    assert review_check.main([str(missing), "--out", str(tmp_path / "shots")]) == 2
    error = capsys.readouterr().err
    assert str(missing) in error and "make demo" in error
    assert not (tmp_path / "shots").exists()


@pytest.mark.browser
def test_every_view_of_a_recording_shows_something_in_chromium(tabbed_recording, tmp_path):
    if not (shutil.which("chromium") and shutil.which("Xvfb")):
        pytest.skip("no Chromium or Xvfb: run scripts/install-browser.sh")
    shots = review_check.check([tabbed_recording], tmp_path, (800, 500), tabs_per_container=3, timeout_s=90, executable=review_check.CHROMIUM)
    assert [shot.view for shot in shots] == ["as it opens", f"tab {TAB_NAMES[1]!r}", f"tab {TAB_NAMES[2]!r}"]
    assert not [shot for shot in shots if shot.blank], shots
    pictures = [(tmp_path / shot.png).read_bytes() for shot in shots]
    assert len(set(pictures)) == 3, "the tab variants did not change what the viewer shows"


def test_a_new_run_removes_the_shots_the_last_one_listed(tmp_path):
    (tmp_path / "empty-viewer.png").write_bytes(b"old")
    (tmp_path / "old-0-as-it-opens.png").write_bytes(b"old")
    (tmp_path / "notes.md").write_text("not ours")
    (tmp_path / "index.json").write_text('{"empty_viewer": {"png": "empty-viewer.png"}, "shots": [{"png": "old-0-as-it-opens.png"}]}')
    review_check.remove_previous_shots(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.md"]
    (tmp_path / "index.json").write_text('{"pages": []}')
    with pytest.raises(review_check.CheckError, match="index.json is not an index"):
        review_check.remove_previous_shots(tmp_path)
