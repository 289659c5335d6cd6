"""The review check of issue 19: each recording opened in Rerun's web viewer in a real Chromium.

For every recording, ``rerun --serve-web`` serves it and a Chromium window on an Xvfb screen
opens the viewer (``--use-angle=swiftshader``: a ``--headless`` Chromium draws the viewer blank on
these machines). The check screenshots the layout the recording opens on and then the first and
the last tabs of its blueprint (one variant of the blueprint per tab, its ``active_tab`` changed, sent
alongside the recording). A view passes only when the page received the recording's bytes from
the server and its screenshot differs both from the empty viewer's and from the same layout with
no data (the criterion: docs/review.md). It writes the PNGs and ``index.json`` (what was shot,
the measures) to --out.

    make review-check                         # the demo's three recordings, into docs/review/
    .venv/bin/python scripts/review_check.py A.rrd B.rrd --out /tmp/shots --tabs 2

Needs Chromium and Xvfb (scripts/install-browser.sh) and the venv's ``review`` extra
(websocket-client, for Chromium's DevTools protocol).
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import io
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
from dataclasses import asdict, dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEMO_RECORDINGS = (
    "data/processed/evaluations/paper/recording.rrd",
    "data/processed/recordings/session-sim2026-obstacle.rrd",
    "data/processed/recordings/classifier.rrd",
)
CHROMIUM = "/usr/bin/chromium"
# Chromium as root on a machine whose network is closed: no sandbox, no calls home, its own profile.
CHROMIUM_FLAGS = (
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-quic",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-features=Translate,MediaRouter",
    "--password-store=basic",
)
# A screenshot counts as showing something when at least MIN_CHANGED_TILES of its TILE x TILE pixel
# tiles differ from the empty viewer's (1% or more of a tile's pixels by more than PIXEL_TOLERANCE,
# the sum of the three 0-255 channel differences) and it has at least MIN_COLOURS distinct colours.
# Tiles, not pixels: a clear line plot changes 5% of the pixels but half the tiles. docs/review.md
# gives the values measured.
TILE = 32
TILE_SHARE = 0.01
PIXEL_TOLERANCE = 48
MIN_CHANGED_TILES = 0.25
MIN_COLOURS = 64
# ... and the data is there and drawn: the page received at least MIN_RECEIVED of the bytes of the
# served files' messages on the viewer's gRPC-web stream, and at least MIN_DATA_TILES of the tiles
# differ from the same layout without data (the blueprint beside a recording of the same ids that
# holds nothing): the layout's frames, titles and empty plots alone change 0 of those tiles.
MIN_RECEIVED = 0.99
MIN_DATA_TILES = 0.20
# ... and drawn in most of the layout's views, not one: of the empty areas of the layout without
# data (empty_areas), at least MIN_DRAWN_AREAS must each have MIN_AREA_SHARE of their tiles changed.
MIN_AREA_TILES = 6
# The layout without data is taken once its bytes are in and it is not the welcome screen: at
# least MIN_LAYOUT_TILES unlike the empty viewer (the evaluation's report tab, one empty text
# view, measures 24 %; the welcome screen 0 %).
MIN_LAYOUT_TILES = 0.05
MIN_AREA_SHARE = 0.10
MIN_DRAWN_AREAS = 0.5  # measured: 2 of 12 and 2 of 9 for scenes over empty plots (false passes of
# the old criterion); drawn, 11 of 12 for the session, 9 of 9 for the evaluation, 3 of 3 for the
# classifier (4 of 8 while its side panels were open: their empty parts stay empty)
# The web viewer reads a `rerun+http://.../proxy` URL with one gRPC-web call over fetch (seen in
# Chromium's Network events: POST .../ReadMessages, application/grpc-web+proto).
STREAM_PATH = "/rerun.sdk_comms.v1alpha1.MessageProxyService/ReadMessages"


class CheckError(Exception):
    """A prerequisite or an input that the check cannot use, said with its fix."""


@dataclass
class Verdict:
    """What a screenshot shows, measured against the references, and why it fails (if it does)."""

    changed_tiles: float  # unlike the empty viewer
    changed_pixels: float
    data_tiles: float  # unlike the same layout without data
    areas: int  # the empty areas of that layout
    drawn_areas: int  # of which the data changed MIN_AREA_SHARE of the tiles
    colours: int
    received_bytes: int
    expected_bytes: int
    failures: list[str]

    @property
    def blank(self) -> bool:
        return bool(self.failures)


@dataclass
class Shot:
    recording: str
    view: str
    png: str
    layout_png: str
    changed_tiles: float
    changed_pixels: float
    data_tiles: float
    areas: int
    drawn_areas: int
    colours: int
    received_bytes: int
    expected_bytes: int
    file_bytes: int
    settled_s: float
    blank: bool
    failures: list[str]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(predicate, timeout_s: float, what: str, step_s: float = 0.2):
    """Poll ``predicate`` until it returns something truthy; CheckError naming ``what`` on timeout."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(step_s)
    raise CheckError(f"timed out after {timeout_s:.0f} s waiting for {what}")


@contextlib.contextmanager
def process(args: list[str], log: Path, env: dict | None = None):
    """Run ``args`` for the duration of the block, output to ``log``; ended (then killed) after it."""
    with open(log, "wb") as out:
        proc = subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env, start_new_session=True)
    try:
        yield proc
    finally:
        # The whole process group: the venv's `rerun` is a Python wrapper around rerun_cli's binary.
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


@contextlib.contextmanager
def xvfb(size: tuple[int, int], workdir: Path):
    """An Xvfb screen of ``size`` on a display number it picks itself; yields the DISPLAY value."""
    read_fd, write_fd = os.pipe()
    args = ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", f"{size[0]}x{size[1]}x24", "-nolisten", "tcp"]
    with open(workdir / "xvfb.log", "wb") as out:
        proc = subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, pass_fds=(write_fd,), start_new_session=True)
    os.close(write_fd)
    try:
        with os.fdopen(read_fd) as pipe:
            number = pipe.readline().strip()
        if not number:
            raise CheckError(f"Xvfb did not start (see {workdir / 'xvfb.log'})")
        yield f":{number}"
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait()


class DevTools:
    """The few DevTools-protocol calls the check needs, on one page target of a Chromium."""

    def __init__(self, ws_url: str):
        import websocket

        self._ws = websocket.create_connection(ws_url, timeout=60, suppress_origin=True)
        self._next_id = 0
        self._streams: set[str] = set()  # the requests of the viewer's ReadMessages calls
        self.stream_bytes = 0  # the bytes the page received on them so far (decoded body bytes)

    def call(self, method: str, **params):
        self._next_id += 1
        self._ws.send(json.dumps({"id": self._next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self._ws.recv())
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise CheckError(f"Chromium refused {method}: {message['error'].get('message')}")
                return message.get("result", {})
            self._count(message)

    def _count(self, event: dict):
        """Network events (after Network.enable) arrive between the answers: add up the bytes of
        the ReadMessages stream. ``dataLength``, not ``encodedDataLength``: Chromium reports the
        latter late and in lumps (10.5 of 15.5 MB when the body had all come)."""
        params = event.get("params", {})
        if event.get("method") == "Network.requestWillBeSent" and urllib.parse.urlsplit(params["request"]["url"]).path == STREAM_PATH:
            self._streams.add(params["requestId"])
        elif event.get("method") == "Network.dataReceived" and params.get("requestId") in self._streams:
            self.stream_bytes += params["dataLength"]

    def close(self):
        self._ws.close()


@contextlib.contextmanager
def chromium(display: str, size: tuple[int, int], workdir: Path, executable: str):
    """A Chromium window on ``display`` with a fresh profile; yields a DevTools client on its page."""
    profile = workdir / "chromium-profile"
    args = [executable, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--remote-debugging-port=0", f"--window-size={size[0]},{size[1]}", "--window-position=0,0", "about:blank"]
    env = {**os.environ, "DISPLAY": display}
    with process(args, workdir / "chromium.log", env=env):
        port_file = profile / "DevToolsActivePort"
        port = wait_for(lambda: port_file.exists() and port_file.read_text().split("\n")[0].strip(), 60, f"Chromium's DevTools port (see {workdir / 'chromium.log'})")

        def page_target():
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=5) as answer:
                return next((t["webSocketDebuggerUrl"] for t in json.load(answer) if t.get("type") == "page"), None)

        tools = DevTools(wait_for(page_target, 30, "Chromium's page"))
        try:
            tools.call("Emulation.setDeviceMetricsOverride", width=size[0], height=size[1], deviceScaleFactor=1, mobile=False)
            yield tools
        finally:
            tools.close()


def pixels(png: bytes):
    """The RGB array (int16) of a PNG screenshot."""
    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


def tiles_of(values):
    """``values`` (rows x columns [x channels]) cut into whole TILE x TILE tiles: (tile rows, tile
    columns, TILE, TILE[, channels])."""
    rows, columns = values.shape[0] // TILE, values.shape[1] // TILE
    cut = values[: rows * TILE, : columns * TILE]
    return cut.reshape(rows, TILE, columns, TILE, *values.shape[2:]).swapaxes(1, 2)


def changed_tiles(rgb, reference):
    """Per tile, whether it differs from ``reference``'s: 1 % or more of its pixels by more than
    PIXEL_TOLERANCE; and the per-pixel map."""
    import numpy as np

    changed = np.abs(rgb - reference).sum(axis=2) > PIXEL_TOLERANCE
    return tiles_of(changed).mean(axis=(2, 3)) >= TILE_SHARE, changed


def measure(png: bytes, empty):
    """(share of tiles unlike the empty viewer's, share of pixels unlike it, distinct colours, the
    RGB array) of a PNG screenshot; ``empty`` None or of another size: both shares 1."""
    import numpy as np

    rgb = pixels(png)
    colours = len(np.unique(rgb.reshape(-1, 3) @ np.array([1 << 16, 1 << 8, 1]), axis=0))
    if empty is None or empty.shape != rgb.shape:
        return 1.0, 1.0, colours, rgb
    tiles, changed = changed_tiles(rgb, empty)
    return float(tiles.mean()), float(changed.mean()), colours, rgb


def empty_areas(layout) -> list:
    """The empty areas of a layout drawn without data: each a list of (row, column) tiles, a
    4-connected group of uniform tiles (every channel's spread within PIXEL_TOLERANCE / 3) at least
    two tiles high and MIN_AREA_TILES in all. The panels' separators, titles and bars are not
    uniform, so each empty view is one area or more; the strips between the top bar's items, one
    tile high, are none."""
    import numpy as np

    spread = np.ptp(tiles_of(layout).reshape(*tiles_of(layout).shape[:2], -1, 3), axis=2).max(axis=2)
    uniform = spread <= PIXEL_TOLERANCE // 3
    seen = np.zeros_like(uniform)
    areas = []
    for start in zip(*np.nonzero(uniform)):
        if seen[start]:
            continue
        seen[start] = True
        area, todo = [], [start]
        while todo:
            row, column = todo.pop()
            area.append((row, column))
            for next_ in ((row + 1, column), (row - 1, column), (row, column + 1), (row, column - 1)):
                if 0 <= next_[0] < uniform.shape[0] and 0 <= next_[1] < uniform.shape[1] and uniform[next_] and not seen[next_]:
                    seen[next_] = True
                    todo.append(next_)
        if len(area) >= MIN_AREA_TILES and len({row for row, _ in area}) >= 2:
            areas.append(sorted(area))
    return areas


def judge(png: bytes, empty, layout, received: int, expected: int) -> Verdict:
    """The criterion (docs/review.md) on one screenshot: ``empty`` the empty viewer's pixels,
    ``layout`` those of the same layout without data (None: not taken), ``received`` the bytes the
    page had on the stream when the screenshot was taken, ``expected`` the served files' messages."""
    tiles, pixels, colours, rgb = measure(png, empty)
    data_tiles, areas, drawn = 0.0, [], 0
    if layout is not None and layout.shape == rgb.shape:
        changed, _ = changed_tiles(rgb, layout)
        data_tiles, areas = float(changed.mean()), empty_areas(layout)
        drawn = sum(sum(changed[tile] for tile in area) >= MIN_AREA_SHARE * len(area) for area in areas)
    failures = []
    if received < MIN_RECEIVED * expected:
        failures.append(f"the page received {received:,} of the {expected:,} B of messages served (under {MIN_RECEIVED:.0%})")
    if tiles < MIN_CHANGED_TILES:
        failures.append(f"{tiles:.0%} of the tiles unlike the empty viewer (under {MIN_CHANGED_TILES:.0%})")
    if colours < MIN_COLOURS:
        failures.append(f"{colours} colours (under {MIN_COLOURS})")
    if layout is None:
        failures.append("the layout without data was not drawn (its screenshot is like the empty viewer's): nothing to compare with")
    else:
        if data_tiles < MIN_DATA_TILES:
            failures.append(f"{data_tiles:.0%} of the tiles unlike the layout without data (under {MIN_DATA_TILES:.0%}): the data is not drawn")
        if drawn < MIN_DRAWN_AREAS * len(areas) or not areas:
            failures.append(f"the data drawn in {drawn} of the layout's {len(areas)} empty areas (under {MIN_DRAWN_AREAS:.0%}): views left empty")
    return Verdict(round(tiles, 3), round(pixels, 4), round(data_tiles, 3), len(areas), int(drawn), colours, received, expected, failures)


def settled_screenshot(tools: DevTools, url: str, timeout_s: float, ready, quiet_s: float = 30.0):
    """Open ``url`` and return the PNG once ``ready(png, bytes received)`` holds and the page has
    stopped changing for ``quiet_s``, and the seconds that took; after ``timeout_s``, the last
    screenshot, whatever it shows.

    The viewer shows its welcome screen until the recording has streamed in, then may hold its
    layout with only part of the data drawn for minutes: the session's layout with its scenes but
    empty plots stayed unchanged from 68 s to 152 s after all 15.5 MB had arrived at 17 s."""
    tools.call("Network.enable")
    tools.call("Page.navigate", url=url)
    start = time.monotonic()
    last, since = None, start
    while True:
        time.sleep(1.0)
        png = base64.b64decode(tools.call("Page.captureScreenshot", format="png")["data"])
        now = time.monotonic()
        if now - start > timeout_s:
            return png, now - start
        if not ready(png, tools.stream_bytes):
            last, since = None, now
        elif png != last:
            last, since = png, now
        elif now - since >= quiet_s:
            return png, now - start


def message_bytes(path: Path) -> int:
    """The bytes of the messages in an .rrd or .rbl file: what ``rerun --serve-web`` streams of it.

    Rerun's file framing (rerun-sdk 0.46, "RRF2"): a 12-byte header, then per message a kind and a
    length (little-endian u64 each) and the message; kind 0 ends the stream and carries the
    file's footer (its chunk index), which is not streamed. The classifier's 742,086 B file holds
    698,001 B of messages; the page received 698,292 B (gRPC-web's 5-byte frames added)."""
    import struct

    data = path.read_bytes()
    if data[:4] != b"RRF2":
        raise CheckError(f"{path}: not an .rrd of rerun-sdk 0.46's format (its first bytes {data[:4]!r}, expected b'RRF2'); update message_bytes in scripts/review_check.py for the installed Rerun")
    total, position = 0, 12
    while position + 16 <= len(data):
        kind, length = struct.unpack_from("<QQ", data, position)
        if kind == 0:
            return total
        total += length
        position += 16 + length
    raise CheckError(f"{path}: its messages run past the end of the file or have no end marker (kind 0): a truncated .rrd; write it again")


@contextlib.contextmanager
def served(paths: list[Path], workdir: Path, name: str):
    """``rerun --serve-web`` on free loopback ports, serving ``paths``; yields the viewer's URL."""
    grpc_port, web_port = free_port(), free_port()
    rerun = str(Path(sys.executable).with_name("rerun"))
    log = workdir / f"serve-{name}.log"
    args = [rerun, "--serve-web", "--bind", "127.0.0.1", "--port", str(grpc_port), "--web-viewer-port", str(web_port), *map(str, paths)]
    with process(args, log) as proc:

        def ready():
            if proc.poll() is not None:
                raise CheckError(f"rerun --serve-web stopped with exit code {proc.returncode}: {log.read_text(errors='replace')[-2000:]}")
            with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", web_port), timeout=1):
                return True
            return False

        wait_for(ready, 60, f"rerun --serve-web on port {web_port} (see {log})")
        proxy = urllib.parse.quote(f"rerun+http://127.0.0.1:{grpc_port}/proxy", safe="")
        yield f"http://127.0.0.1:{web_port}/?url={proxy}&persist=0&hide_welcome_screen"


TABS_KIND = 1  # rerun.blueprint.components.ContainerKind.Tabs, as stored in a blueprint's chunks


@dataclass
class Tab:
    container: str  # the Tabs container's entity in the blueprint store
    child: str  # the tab's view or container, as the container's contents name it
    name: str


def blueprint_tabs(path: Path):
    """The recording's blueprint store (or None) and the tabs of its Tabs containers, in order."""
    import rerun.chunk as rrc

    reader = rrc.RrdReader(path)
    stores = reader.blueprints()
    if not stores:
        return None, [], []
    chunks = reader.stream(store=stores[0]).to_chunks()
    latest: dict[tuple[str, str], object] = {}  # (entity, component) -> its last value in blueprint order
    for chunk in chunks:
        batch = chunk.to_record_batch()
        order = batch.column("blueprint").to_pylist() if "blueprint" in batch.schema.names else [0] * batch.num_rows
        for name in batch.schema.names:
            if ":" in name:
                values = batch.column(name).to_pylist()
                for when, value in sorted(zip(order, values), key=lambda pair: pair[0]):
                    if value is not None:
                        latest[(chunk.entity_path, name)] = value
    # only the outermost Tabs containers: a Tabs container inside another's tab is not on screen
    # unless that tab is (a variant of it opened on the outer container's first tab, unchanged)
    nested = {f"/{child}" for (entity, component), children in latest.items() if component == "ContainerBlueprint:contents" for child in children or []}
    tabs = []
    for (entity, component), kind in latest.items():
        if component == "ContainerBlueprint:container_kind" and kind == [TABS_KIND] and entity not in nested:
            for child in latest.get((entity, "ContainerBlueprint:contents"), []):
                name = latest.get((f"/{child}", "ViewBlueprint:display_name")) or latest.get((f"/{child}", "ContainerBlueprint:display_name")) or [child]
                tabs.append(Tab(entity, child, name[0]))
    return stores[0], chunks, tabs


def write_blueprint(store, chunks, out: Path, tab: Tab | None = None) -> Path:
    """A copy of the blueprint as an .rbl file; with ``tab``, that tab made its container's active one.

    Rerun's Python SDK has no public call for a blueprint stream built from chunks; this uses the
    one behind ``rerun.blueprint.Blueprint.save`` (rerun-sdk 0.46)."""
    import rerun as rr
    import rerun.blueprint as rrb
    import rerun_bindings

    stream = rr.RecordingStream._from_native(rerun_bindings.new_blueprint(application_id=store.application_id, make_default=False, make_thread_default=False, default_enabled=True))
    rr.send_chunks(chunks, recording=stream)
    if tab is not None:
        stream.set_time("blueprint", sequence=1 << 40)
        stream.log(tab.container, rrb.archetypes.ContainerBlueprint.from_fields(active_tab=tab.child))
    rerun_bindings.save_blueprint(str(out), stream.to_native())
    return out


def write_without_data(path: Path, store, chunks, out: Path) -> Path:
    """An .rrd of the recording's application and recording ids that holds no data (only what the
    SDK sends by itself: the store's info and properties) and, as its default blueprint, the
    recording's blueprint (``store``, ``chunks``; None: none): the viewer draws that layout with
    every view empty. The blueprint goes inside, as in the recording: served as a separate .rbl
    beside it, the evaluation's once lost the race to the viewer's own default layout."""
    import rerun as rr
    import rerun.chunk as rrc
    import rerun_bindings

    recordings = rrc.RrdReader(path).recordings()
    if not recordings:
        raise CheckError(f"{path}: holds no recording store (only a blueprint?): name the .rrd of a recording")
    stream = rr.RecordingStream(recordings[0].application_id, recording_id=recordings[0].recording_id)
    blueprint = None
    if store is not None:
        blueprint_stream = rr.RecordingStream._from_native(rerun_bindings.new_blueprint(application_id=store.application_id, make_default=False, make_thread_default=False, default_enabled=True))
        rr.send_chunks(chunks, recording=blueprint_stream)
        blueprint = blueprint_stream.memory_recording().storage
    rerun_bindings.save(path=str(out), default_blueprint=blueprint, recording=stream.to_native())
    stream.flush()
    stream.disconnect()
    return out


def slug(text: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in text.lower()).strip("-").replace("--", "-")[:40]


def shot_name(path: Path) -> str:
    """A file-name stem for the recording: its own, or its folder's too when that says more."""
    return f"{path.parent.name}-{path.stem}" if path.stem == "recording" else path.stem


@dataclass
class View:
    name: str
    extra: list[Path]  # served beside the recording (a tab variant of its blueprint)
    layout: list[Path]  # served instead, for the same layout without data


def views_of(path: Path, tabs_per_container: int, workdir: Path) -> list[View]:
    """The recording as it opens, then the first ``tabs_per_container`` tabs and the last tab of
    each Tabs container of its blueprint; each with the files that show its layout without data."""
    store, chunks, tabs = blueprint_tabs(path)
    without_data = write_without_data(path, store, chunks, workdir / f"{shot_name(path)}-without-data.rrd")
    views = [View("as it opens", [], [without_data])]
    by_container: dict[str, list[Tab]] = {}
    for tab in tabs:
        by_container.setdefault(tab.container, []).append(tab)
    for number, children in enumerate(by_container.values()):
        # The first tab is the one the recordings open on (their Tabs have active_tab 0 or none).
        chosen = sorted({*range(1, min(tabs_per_container, len(children))), len(children) - 1} - {0})
        for index in chosen:
            out = write_blueprint(store, chunks, workdir / f"{shot_name(path)}-{number}-{index}.rbl", children[index])
            views.append(View(f"tab {children[index].name!r}", [out], [without_data, out]))
    return views


def shown_path(path: Path) -> str:
    """The recording's path as index.json gives it: relative to the repository when inside it."""
    path = path.resolve()
    return str(path.relative_to(REPO)) if path.is_relative_to(REPO) else str(path)


def remove_previous_shots(out: Path) -> None:
    """Delete the PNGs that the last run's index.json lists, so that no stale view stays behind."""
    index = out / "index.json"
    if not index.is_file():
        return
    try:
        previous = json.loads(index.read_text())
        names = [previous["empty_viewer"]["png"], *(shot[key] for shot in previous["shots"] for key in ("png", "layout_png") if key in shot)]
    except (ValueError, KeyError, TypeError):
        raise CheckError(f"{index} is not an index this script wrote (keys empty_viewer, shots): remove it or choose another --out") from None
    for name in names:
        (out / Path(name).name).unlink(missing_ok=True)
    index.unlink()


def fresh(workdir: Path, name: str) -> Path:
    """An empty folder of its own under ``workdir``, for one browser's profile and log."""
    folder = workdir / f"browser-{name}"
    folder.mkdir()
    return folder


def check(recordings: list[Path], out: Path, size: tuple[int, int], tabs_per_container: int, timeout_s: float, executable: str) -> list[Shot]:
    """Screenshot every view of every recording, and the same layout without data, into ``out``;
    the list of shots, the blank ones (docs/review.md's criterion) flagged with why."""
    out.mkdir(parents=True, exist_ok=True)
    remove_previous_shots(out)
    shots: list[Shot] = []
    with tempfile.TemporaryDirectory(prefix="review-check-") as tmp:
        workdir = Path(tmp)
        with xvfb(size, workdir) as display:

            def screenshot(files: list[Path], name: str, ready):
                """(PNG, seconds, bytes received) of ``files`` served, in a browser of its own: in
                one window the sixth page opened showed its layout with no data ("Size 0 B")."""
                with served(files, workdir, name) as url, chromium(display, size, fresh(workdir, name), executable) as tools:
                    png, settled = settled_screenshot(tools, url, timeout_s, ready)
                    return png, settled, tools.stream_bytes

            png, settled, _ = screenshot([], "empty", lambda png, received: True)
            (out / "empty-viewer.png").write_bytes(png)
            _, _, empty_colours, empty = measure(png, None)
            print(f"empty viewer: {empty_colours} colours, settled in {settled:.0f} s", flush=True)
            for path in recordings:
                for number, view in enumerate(views_of(path, tabs_per_container, workdir)):
                    stem = f"{shot_name(path)}-{number}-{slug(view.name)}"
                    # the same layout without data: ready once drawn (unlike the empty viewer) and its bytes are in
                    layout_expected = sum(map(message_bytes, view.layout))
                    png, layout_settled, received = screenshot(view.layout, f"{stem}-without-data", lambda png, received: received >= MIN_RECEIVED * layout_expected and measure(png, empty)[0] >= MIN_LAYOUT_TILES)
                    (out / f"{stem}-without-data.png").write_bytes(png)
                    layout_tiles, _, _, layout = measure(png, empty)
                    drawn = layout_tiles >= MIN_LAYOUT_TILES
                    print(f"       {path} {view.name} without data: {layout_tiles:.0%} of tiles unlike the empty viewer, {received:,} of {layout_expected:,} B received, settled in {layout_settled:.0f} s", flush=True)
                    files = [path, *view.extra]
                    expected = sum(map(message_bytes, files))
                    reference = layout if drawn else None
                    png, settled, received = screenshot(files, stem, lambda png, received: not judge(png, empty, reference, received, expected).blank)
                    (out / f"{stem}.png").write_bytes(png)
                    verdict = judge(png, empty, reference, received, expected)
                    file_bytes = sum(f.stat().st_size for f in files)
                    shots.append(Shot(shown_path(path), view.name, f"{stem}.png", f"{stem}-without-data.png", verdict.changed_tiles, verdict.changed_pixels, verdict.data_tiles, verdict.areas, verdict.drawn_areas, verdict.colours, received, expected, file_bytes, round(settled, 1), verdict.blank, verdict.failures))
                    print(
                        f"{'BLANK' if verdict.blank else 'ok   '} {path} {view.name}: {verdict.data_tiles:.0%} of tiles unlike the layout without data, drawn in {verdict.drawn_areas} of its {verdict.areas} empty areas, {verdict.changed_tiles:.0%} unlike the empty viewer ({verdict.changed_pixels:.1%} of pixels), {verdict.colours} colours, {received:,} of {expected:,} B of messages received (files {file_bytes:,} B), settled in {settled:.0f} s -> {out / stem}.png"
                        + "".join(f"\n      {failure}" for failure in verdict.failures),
                        flush=True,
                    )
    index = {
        "criterion": {"min_changed_tiles": MIN_CHANGED_TILES, "min_data_tiles": MIN_DATA_TILES, "min_area_tiles": MIN_AREA_TILES, "min_area_share": MIN_AREA_SHARE, "min_layout_tiles": MIN_LAYOUT_TILES, "min_drawn_areas": MIN_DRAWN_AREAS, "min_received": MIN_RECEIVED, "tile_px": TILE, "tile_share": TILE_SHARE, "pixel_tolerance": PIXEL_TOLERANCE, "min_colours": MIN_COLOURS},
        "viewport": list(size),
        "empty_viewer": {"png": "empty-viewer.png", "colours": empty_colours},
        "shots": [asdict(s) for s in shots],
    }
    (out / "index.json").write_text(json.dumps(index, indent=2) + "\n")
    return shots


def parse_size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size {text!r}: expected WIDTHxHEIGHT in pixels, e.g. 1280x800") from None
    return width, height


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("recordings", nargs="*", type=Path, help="the .rrd files (default: the three `make demo` writes)")
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "review", help="where the PNGs and index.json go (default docs/review)")
    parser.add_argument("--size", type=parse_size, default=(1280, 800), help="the browser's viewport, WIDTHxHEIGHT (default 1280x800)")
    parser.add_argument("--tabs", type=int, default=2, help="how many of the first tabs of each Tabs container to screenshot, the one it opens on included; the last tab is shot too (default 2)")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds to wait for a view to load, show its data and stop changing (default 600)")
    parser.add_argument("--chromium", default=CHROMIUM, help=f"the browser (default {CHROMIUM})")
    args = parser.parse_args(argv)
    # Killed (make's timeout, Ctrl-C in make): unwind, so that Xvfb, Chromium and the servers end too.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    recordings = args.recordings or [REPO / p for p in DEMO_RECORDINGS]
    try:
        missing = [str(p) for p in recordings if not p.is_file()]
        if missing:
            raise CheckError(f"no recording at {', '.join(missing)}: run `make demo` first, or name existing .rrd files")
        for tool, fix in ((args.chromium, "scripts/install-browser.sh"), ("Xvfb", "scripts/install-browser.sh"), (str(Path(sys.executable).with_name("rerun")), "make venv")):
            if not shutil.which(tool):
                raise CheckError(f"{tool} not found: run {fix}")
        try:
            import websocket  # noqa: F401
        except ImportError:
            raise CheckError("the Python package websocket-client is missing: pip install -e '.[review]' in the venv (make review-check does)") from None
        shots = check(recordings, args.out, args.size, args.tabs, args.timeout, args.chromium)
    except CheckError as error:
        print(f"review-check: {error}", file=sys.stderr)
        return 2
    blank = [s for s in shots if s.blank]
    print(f"review-check: {len(shots) - len(blank)} of {len(shots)} views show their data (criterion: docs/review.md)")
    return 1 if blank else 0


if __name__ == "__main__":
    sys.exit(main())
