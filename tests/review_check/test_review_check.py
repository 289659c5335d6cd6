"""scripts/review_check.py: the blueprint tabs it finds and rewrites, the bytes it expects the
viewer to receive, its not-blank criterion on screenshots the viewer drew (tests/review_check/data/)
and its errors, on real recordings made here (no browser); and, marked ``browser``, the whole
check in Chromium on one such recording and on the same layout without data (run with
``pytest -m browser tests/review_check``; `make test` skips it: it needs scripts/install-browser.sh)."""

from __future__ import annotations

import importlib.util
import io
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
spec = importlib.util.spec_from_file_location("review_check", REPO / "scripts" / "review_check.py")
review_check = importlib.util.module_from_spec(spec)
sys.modules["review_check"] = review_check
spec.loader.exec_module(review_check)

TAB_NAMES = ["wave", "dots", "notes"]


def tabbed_blueprint():
    import rerun.blueprint as rrb

    return rrb.Blueprint(rrb.Tabs(rrb.TimeSeriesView(origin="/wave", name=TAB_NAMES[0]), rrb.Spatial2DView(origin="/dots", name=TAB_NAMES[1]), rrb.TextDocumentView(origin="/notes", name=TAB_NAMES[2])))


@pytest.fixture(scope="module")
def tabbed_recording(tmp_path_factory) -> Path:
    """A recording whose blueprint holds three tabs of different kinds, each with data to show."""
    import rerun as rr

    path = tmp_path_factory.mktemp("review-check") / "tabbed.rrd"
    stream = rr.RecordingStream("review-check-test", recording_id="tabbed")
    stream.save(path, default_blueprint=tabbed_blueprint())
    t = np.arange(200) * 0.05
    stream.send_columns("/wave", indexes=[rr.TimeColumn("t", duration=t)], columns=rr.Scalars.columns(scalars=np.sin(t)))
    stream.log("/dots", rr.Points2D(np.random.default_rng(0).uniform(0, 10, (300, 2)), radii=0.15, colors=[230, 120, 30]), static=True)
    # a text tab, so that every tab looks different; long enough to fill its view, as a report does
    notes = "# Notes\n\n" + "\n\n".join(f"{n}. A line of the notes, drawn across the text view's width so that it reads as a document." for n in range(1, 16))
    stream.log("/notes", rr.TextDocument(notes, media_type=rr.MediaType.MARKDOWN), static=True)
    stream.flush()
    return path


@pytest.fixture(scope="module")
def layout_only_recording(tmp_path_factory) -> Path:
    """The tabbed recording's blueprint with none of its data: the case that passed as not blank."""
    import rerun as rr

    path = tmp_path_factory.mktemp("review-check") / "layout-only.rrd"
    stream = rr.RecordingStream("review-check-test", recording_id="layout-only")
    stream.save(path, default_blueprint=tabbed_blueprint())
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
    variant = review_check.write_blueprint(store, chunks, tmp_path / "notes.rbl", tabs[2])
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


def test_the_bytes_expected_are_those_of_the_messages_the_data_adds(tmp_path):
    import rerun as rr
    from rerun.chunk import RrdReader

    path = tmp_path / "more.rrd"
    stream = rr.RecordingStream("review-check-test", recording_id="more")
    stream.save(path)
    noise = np.random.default_rng(1).uniform(0, 1, 250_000)  # 2 MB of float64 that LZ4 cannot shrink much
    stream.send_columns("/noise", indexes=[rr.TimeColumn("t", duration=np.arange(noise.size))], columns=rr.Scalars.columns(scalars=noise))
    stream.flush()
    stream.disconnect()
    without = review_check.write_without_data(path, None, [], tmp_path / "without.rrd")
    with_data, no_data = review_check.message_bytes(path), review_check.message_bytes(without)
    assert 0 < no_data < 10_000 and with_data - no_data >= 0.8 * (noise.nbytes + 8 * noise.size)
    # the footer (the chunk index) is in the file but not among the messages
    assert with_data < path.stat().st_size - 12
    assert [s.recording_id for s in RrdReader(without).recordings()] == ["more"]


def test_the_layout_without_data_keeps_the_blueprint_and_the_ids_and_drops_the_data(tabbed_recording, tmp_path):
    from rerun.chunk import RrdReader

    store, chunks, tabs = review_check.blueprint_tabs(tabbed_recording)
    without = review_check.write_without_data(tabbed_recording, store, chunks, tmp_path / "without.rrd")
    reader = RrdReader(without)
    assert [(s.application_id, s.recording_id) for s in reader.recordings()] == [("review-check-test", "tabbed")]
    _, _, again = review_check.blueprint_tabs(without)
    assert [(t.container, t.child, t.name) for t in again] == [(t.container, t.child, t.name) for t in tabs]
    entities = {chunk.entity_path for chunk in reader.stream(store=reader.recordings()[0]).to_chunks()}
    assert entities and not entities & {"/wave", "/dots", "/notes"}
    assert review_check.message_bytes(without) < review_check.message_bytes(tabbed_recording)


def test_a_truncated_or_foreign_file_is_named_with_its_fix(tabbed_recording, tmp_path):
    data = tabbed_recording.read_bytes()
    (tmp_path / "cut.rrd").write_bytes(data[: len(data) // 2])
    with pytest.raises(review_check.CheckError, match="cut.rrd: its messages run past the end"):
        review_check.message_bytes(tmp_path / "cut.rrd")
    (tmp_path / "other.rrd").write_bytes(b"PK\x03\x04" + data[4:])
    with pytest.raises(review_check.CheckError, match="other.rrd: not an .rrd of rerun-sdk 0.46"):
        review_check.message_bytes(tmp_path / "other.rrd")


def screenshot(name: str):
    """(PNG bytes, RGB pixels) of a screenshot the viewer drew (scripts/review_check.py, 1280x800,
    the demo's session recording as it opens): tests/review_check/data/README.md says which."""
    png = (DATA / f"{name}.png").read_bytes()
    return png, review_check.measure(png, None)[3]


def test_the_layout_without_data_fails_though_it_is_unlike_the_empty_viewer():
    _, empty = screenshot("empty-viewer")
    png, layout = screenshot("session-without-data")
    verdict = review_check.judge(png, empty, layout, received=1000, expected=1000)
    assert verdict.changed_tiles >= review_check.MIN_CHANGED_TILES and verdict.colours >= review_check.MIN_COLOURS  # the old criterion passed it
    assert verdict.blank and verdict.data_tiles == 0.0 and verdict.drawn_areas == 0 and verdict.areas >= 10
    assert len(verdict.failures) == 2 and "the data is not drawn" in verdict.failures[0] and "views left empty" in verdict.failures[1]


def test_the_screenshot_that_false_passed_fails_and_the_drawn_one_passes():
    _, empty = screenshot("empty-viewer")
    _, layout = screenshot("session-without-data")
    scenes_only, _ = screenshot("session-scenes-without-plots")
    partial = review_check.judge(scenes_only, empty, layout, received=1000, expected=1000)
    assert partial.changed_tiles >= review_check.MIN_CHANGED_TILES and partial.colours >= review_check.MIN_COLOURS
    assert partial.blank and partial.data_tiles < review_check.MIN_DATA_TILES / 2
    assert partial.drawn_areas == 2  # the two scenes, not the eight plots
    drawn, _ = screenshot("session-drawn")
    verdict = review_check.judge(drawn, empty, layout, received=1000, expected=1000)
    assert not verdict.blank, verdict.failures
    assert verdict.data_tiles >= 1.5 * review_check.MIN_DATA_TILES and verdict.drawn_areas >= verdict.areas - 1
    starved = review_check.judge(drawn, empty, layout, received=980, expected=1000)
    assert starved.blank and "received 980 of the 1,000 B" in starved.failures[0]
    unreferenced = review_check.judge(drawn, empty, None, received=1000, expected=1000)
    assert unreferenced.blank and "layout without data was not drawn" in unreferenced.failures[0]


def test_scenes_drawn_over_empty_plots_fail_even_where_they_fill_half_the_screen():
    """The evaluation as it opens with its scenes (heat map, road, paths) drawn and its six plots
    empty: 54 % of the tiles unlike the empty viewer, and its large scenes alone may change more
    of the tiles than MIN_DATA_TILES in another layout; the empty areas catch the empty plots."""
    _, empty = screenshot("empty-viewer")
    _, layout = screenshot("paper-without-data")
    scenes_only, _ = screenshot("paper-scenes-without-plots")
    verdict = review_check.judge(scenes_only, empty, layout, received=1000, expected=1000)
    assert verdict.changed_tiles >= 2 * review_check.MIN_CHANGED_TILES
    assert verdict.blank and verdict.drawn_areas == 2 and verdict.drawn_areas < review_check.MIN_DRAWN_AREAS * verdict.areas
    assert any("views left empty" in f for f in verdict.failures)


def test_a_missing_recording_is_named_with_its_fix(tmp_path, capsys):
    missing = tmp_path / "nowhere.rrd"
    assert review_check.main([str(missing), "--out", str(tmp_path / "shots")]) == 2
    error = capsys.readouterr().err
    assert str(missing) in error and "make demo" in error
    assert not (tmp_path / "shots").exists()


@pytest.mark.browser
def test_every_view_of_a_recording_shows_its_data_in_chromium(tabbed_recording, tmp_path):
    if not (shutil.which("chromium") and shutil.which("Xvfb")):
        pytest.skip("no Chromium or Xvfb: run scripts/install-browser.sh")
    shots = review_check.check([tabbed_recording], tmp_path, (800, 500), tabs_per_container=3, timeout_s=120, executable=review_check.CHROMIUM)
    assert [shot.view for shot in shots] == ["as it opens", f"tab {TAB_NAMES[1]!r}", f"tab {TAB_NAMES[2]!r}"]
    assert not [shot for shot in shots if shot.blank], shots
    for shot in shots:
        # every byte of the messages came, with no more than gRPC-web's framing on top
        assert shot.expected_bytes <= shot.received_bytes <= 1.01 * shot.expected_bytes + 1000, shot
    pictures = [(tmp_path / shot.png).read_bytes() for shot in shots]
    assert len(set(pictures)) == 3, "the tab variants did not change what the viewer shows"


@pytest.mark.browser
def test_a_layout_without_its_data_is_blank_in_chromium(layout_only_recording, tmp_path):
    if not (shutil.which("chromium") and shutil.which("Xvfb")):
        pytest.skip("no Chromium or Xvfb: run scripts/install-browser.sh")
    shots = review_check.check([layout_only_recording], tmp_path, (800, 500), tabs_per_container=1, timeout_s=90, executable=review_check.CHROMIUM)
    assert [shot.view for shot in shots] == ["as it opens", f"tab {TAB_NAMES[2]!r}"]
    for shot in shots:
        assert shot.blank and shot.received_bytes >= shot.expected_bytes, shot
        assert shot.data_tiles < review_check.MIN_DATA_TILES and any("the data is not drawn" in f for f in shot.failures), shot
    # what the old criterion alone would have said of the layout (its frames and tab names)
    assert any(shot.changed_tiles >= review_check.MIN_CHANGED_TILES and shot.colours >= review_check.MIN_COLOURS for shot in shots), shots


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
