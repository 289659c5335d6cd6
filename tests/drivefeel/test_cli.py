"""The ``drivefeel`` command as a user meets it: start-up, exit codes, summary, progress bar."""

from __future__ import annotations

import fcntl
import os
import pty
import struct
import subprocess
import sys
import termios

from fieldsim import closedform
from tests.support import REPO

DRIVEFEEL = [sys.executable, "-m", "drivefeel.cli"]


def drivefeel(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([*DRIVEFEEL, *args], capture_output=True, text=True, timeout=120, **kwargs)


def test_help_imports_no_heavy_library():
    probe = (
        "import sys\n"
        "from drivefeel.cli import main\n"
        "try:\n"
        "    main(['--help'])\n"
        "except SystemExit:\n"
        "    pass\n"
        "heavy = {'mlflow', 'rerun', 'casadi', 'sklearn', 'pandas', 'pandera', 'pyarrow'}\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "Commands:" in done.stdout and "ingest" in done.stdout
    assert done.stdout.strip().splitlines()[-1] == "[]"


def test_loading_the_settings_imports_no_model_or_viewer_library():
    """Ingest and simulate load every setting; they must not pay for scikit-learn, MLflow or CasADi."""
    probe = (
        "import sys\n"
        "from drivefeel.settings import load_settings\n"
        "load_settings()\n"
        "print(sorted({m.split('.')[0] for m in sys.modules} & {'mlflow', 'rerun', 'casadi', 'sklearn'}))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "[]"


def test_clean_ingest_exits_zero(tmp_path):
    closedform.write_session(tmp_path / "raw")
    done = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    assert "s1: ingested - 3 runs in, 0 quarantined" in done.stdout
    assert "nothing quarantined" in done.stdout
    again = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "out"))
    assert again.returncode == 0 and "1 session(s) up to date - nothing to do" in again.stdout


def test_quarantine_exits_non_zero_with_a_readable_summary(tmp_path):
    answers = closedform.questionnaire(closedform.session_document()).astype(object)
    answers.loc[2, "q4"] = "12"
    closedform.write_session(tmp_path / "raw", answers=answers)
    done = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "out"))
    assert done.returncode == 1
    assert "s1: partial - 2 runs in, 1 quarantined" in done.stdout
    assert "questionnaire.csv, column 'q4', row 3: [answer_on_scale] must be on the session's scale 1..10 (found '12')" in done.stdout
    assert f"report: {tmp_path / 'out' / 'quarantine' / 's1' / 'report.json'}" in done.stdout
    assert "Traceback" not in done.stdout + done.stderr
    again = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "out"))
    assert again.returncode == 1 and "quarantined sessions: s1" in again.stdout


def test_usage_errors(tmp_path):
    missing = drivefeel("ingest", str(tmp_path / "nowhere"))
    assert missing.returncode == 2 and "does not exist" in missing.stderr
    unknown = drivefeel("--set", "ingest.rules.max_speed=3", "ingest", str(tmp_path))
    assert unknown.returncode == 2 and "unknown setting 'ingest.rules.max_speed'" in unknown.stderr
    wrong_type = drivefeel("--set", "ingest.rules.max_gap_s=soon", "ingest", str(tmp_path))
    assert wrong_type.returncode == 2 and "max_gap_s" in wrong_type.stderr


def test_settings_file_and_override(tmp_path):
    frame = closedform.run_signals("turning", 30.0)
    frame = frame.drop(index=range(100, 115))  # a 0.15 s time gap
    closedform.write_session(tmp_path / "raw", signals={"r1": frame})
    strict = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "a"))
    assert strict.returncode == 1 and "[max_gap]" in strict.stdout
    (tmp_path / "drivefeel.toml").write_text("[ingest.rules]\nmax_gap_s = 0.2\n")
    relaxed = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "b"), cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert relaxed.returncode == 0, relaxed.stdout
    assert "15 missing samples interpolated" in relaxed.stdout
    overridden = drivefeel(
        "--set", "ingest.rules.max_gap_s=0.1", "ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "c"),
        cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    assert overridden.returncode == 1


def test_progress_bar_only_on_a_terminal(tmp_path):
    for k in range(3):
        closedform.write_session(tmp_path / "raw", closedform.session_document(f"s{k}"))
    piped = drivefeel("ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "piped"))
    assert piped.returncode == 0 and piped.stderr == ""

    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal's size
    process = subprocess.Popen(
        [*DRIVEFEEL, "ingest", str(tmp_path / "raw"), "--out", str(tmp_path / "tty")],
        stdout=subprocess.DEVNULL, stderr=follower, stdin=follower,
    )
    os.close(follower)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:
            break
        if not chunk:
            break
        seen += chunk
    assert process.wait(timeout=120) == 0
    os.close(leader)
    assert b"ingest:" in seen and b"/3 [" in seen  # tqdm draws at least its first frame
