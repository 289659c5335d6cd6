#!/usr/bin/env bash
# A throwaway team tracking server for the integration tests and for trying the setup out:
# PostgreSQL (backend store) and `mlflow server` (REST API, UI, served artifacts), both on
# 127.0.0.1 only, everything under .services/ in the repository.
#
#   scripts/services.sh start    # installs PostgreSQL with apt-get when missing; idempotent
#   scripts/services.sh status   # exits 0 when both answer
#   scripts/services.sh stop     # stops both and removes .services/; safe when nothing runs
#
# `start` writes the tracking URI (http://127.0.0.1:PORT) to .services/tracking_uri; point
# drivefeel at it with --tracking-uri or MLFLOW_TRACKING_URI. docs/scaling.md describes a
# permanent department server.
#
# Environment: VENV (default .venv, relative to the repository), PG_PORT and MLFLOW_PORT (default:
# the first free port from 55432 and 55500), PG_OS_USER (the system user PostgreSQL runs as when
# this runs as root; default postgres), START_TIMEOUT (seconds, default 60).
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$REPO"
VENV=${VENV:-.venv}
case "$VENV" in /*) ;; *) VENV="$REPO/$VENV" ;; esac
SERVICES="$REPO/.services"
STATE="$SERVICES/state.env"
ARTIFACTS="$SERVICES/artifacts"
MLFLOW_LOG="$SERVICES/mlflow.log"
URI_FILE="$SERVICES/tracking_uri"
START_TIMEOUT=${START_TIMEOUT:-60}
DB_NAME=mlflow
DB_ROLE=mlflow

say() { echo "services: $*" >&2; }
die() { say "error: $*"; exit 1; }

# --- helpers ---------------------------------------------------------------------------------

pg_bindir() {
    # The newest /usr/lib/postgresql/N/bin with a server in it (Debian's layout), else pg_config's.
    local dir
    dir=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | while read -r d; do [ -x "$d/initdb" ] && [ -x "$d/pg_ctl" ] && echo "$d"; done | tail -n 1)
    if [ -z "$dir" ] && command -v pg_config >/dev/null && [ -x "$(pg_config --bindir)/initdb" ]; then
        dir=$(pg_config --bindir)
    fi
    echo "$dir"
}

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo -n "$@"; fi; }

install_postgresql() {
    say "no PostgreSQL server binaries found: installing the Debian package postgresql"
    command -v apt-get >/dev/null || die "no PostgreSQL server and no apt-get: install PostgreSQL (initdb, pg_ctl) yourself"
    # the package's own cluster (15/main on port 5432) is not wanted: ask postgresql-common not to create it
    as_root mkdir -p /etc/postgresql-common/createcluster.d
    echo "create_main_cluster = off" | as_root tee /etc/postgresql-common/createcluster.d/drivefeel-no-main-cluster.conf >/dev/null
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-confold postgresql >/dev/null
}

port_free() {  # can 127.0.0.1:$1 be bound?
    "$PY" - "$1" <<'EOF'
import socket, sys
s = socket.socket()
s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as the servers bind: a port in TIME_WAIT is free
try:
    s.bind(("127.0.0.1", int(sys.argv[1])))
except OSError:
    sys.exit(1)
finally:
    s.close()
EOF
}

free_port() {  # the first free port from $1 (tries 100)
    local port=$1
    for _ in $(seq 100); do
        if port_free "$port"; then echo "$port"; return; fi
        port=$((port + 1))
    done
    die "no free port from $1 to $port"
}

# PostgreSQL refuses to run as root: as root its tools run as PG_OS_USER, else as yourself.
as_pg() { (cd / && if [ "$(id -u)" -eq 0 ]; then runuser -u "$PG_OS_USER" -- "$@"; else "$@"; fi); }

pg_running() { [ -n "${PG_DATA:-}" ] && [ -f "$PG_DATA/PG_VERSION" ] && as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" status >/dev/null 2>&1; }
mlflow_alive() {  # the recorded process is alive and still an mlflow server (not a reused pid)
    local pid
    pid=$(cat "$SERVICES/mlflow.pid" 2>/dev/null) || return 1
    [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && tr '\0' ' ' < "/proc/$pid/cmdline" 2>/dev/null | grep -q "mlflow server"
}
healthy() { "$PY" -c "import sys, urllib.request; sys.exit(urllib.request.urlopen(sys.argv[1] + '/health', timeout=2).status != 200)" "http://127.0.0.1:$MLFLOW_PORT" 2>/dev/null; }

load_state() { if [ -f "$STATE" ]; then . "$STATE"; fi; }

save_state() {
    (umask 077; cat > "$STATE" <<EOF
PG_BIN='$PG_BIN'
PG_OS_USER='$PG_OS_USER'
PG_ROOT='$PG_ROOT'
PG_DATA='$PG_DATA'
PG_SOCKET='$PG_SOCKET'
PG_LOG='$PG_LOG'
PG_PORT='$PG_PORT'
MLFLOW_PORT='$MLFLOW_PORT'
DB_PASSWORD='$DB_PASSWORD'
NEW_DATABASE=$NEW_DATABASE
EOF
    )
}

remove_cluster() {  # the cluster's folder: .services/pg, or the /tmp one start fell back to
    case "${PG_ROOT:-}" in
        "$SERVICES/pg" | /tmp/drivefeel-pg.*) rm -rf "$PG_ROOT" ;;
    esac
}

logs_tail() {
    for log in "${PG_LOG:-}" "$MLFLOW_LOG"; do
        if [ -n "$log" ] && [ -f "$log" ]; then echo "--- tail of $log" >&2; tail -n 30 "$log" >&2; fi
    done
}

# --- commands --------------------------------------------------------------------------------

start() {
    PY="$VENV/bin/python"
    [ -x "$PY" ] && [ -x "$VENV/bin/mlflow" ] || die "$VENV has no python and mlflow: run make venv (or set VENV)"
    "$PY" -c "import psycopg2" 2>/dev/null || die "psycopg2 missing from $VENV: pip install -e '.[team]'"
    mkdir -p "$SERVICES"
    load_state
    if [ -n "${MLFLOW_PORT:-}" ] && pg_running && mlflow_alive && healthy; then
        say "already running: $(cat "$URI_FILE")"
        cat "$URI_FILE"
        return 0
    fi

    # PostgreSQL
    PG_BIN=${PG_BIN:-$(pg_bindir)}
    if [ -z "$PG_BIN" ]; then
        install_postgresql
        PG_BIN=$(pg_bindir)
        [ -n "$PG_BIN" ] || die "apt-get installed postgresql but no initdb was found under /usr/lib/postgresql"
    fi
    PG_OS_USER=${PG_OS_USER:-postgres}
    if [ "$(id -u)" -eq 0 ] && ! id -u "$PG_OS_USER" >/dev/null 2>&1; then
        say "creating the system user $PG_OS_USER for PostgreSQL"
        useradd --system --user-group --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin "$PG_OS_USER"
    fi
    if [ -n "${PG_DATA:-}" ] && ! [ -f "$PG_DATA/PG_VERSION" ]; then
        say "the cluster in $PG_DATA is incomplete (an earlier start failed): creating it again"
        remove_cluster
        PG_DATA=
    fi
    if [ -z "${PG_DATA:-}" ]; then
        PG_ROOT="$SERVICES/pg"
        mkdir -p "$PG_ROOT"
        [ "$(id -u)" -ne 0 ] || chown "$PG_OS_USER:" "$PG_ROOT"
        # the server's user must reach the folder, and a unix socket path has at most 107 bytes
        if ! as_pg test -w "$PG_ROOT" || [ ${#PG_ROOT} -gt 80 ]; then
            rmdir "$PG_ROOT"
            PG_ROOT=$(mktemp -d /tmp/drivefeel-pg.XXXXXX)
            [ "$(id -u)" -ne 0 ] || chown "$PG_OS_USER:" "$PG_ROOT"
            say "$SERVICES is out of $PG_OS_USER's reach (or its path too long for a socket): the cluster goes to $PG_ROOT"
        fi
        PG_DATA="$PG_ROOT/data"
        PG_SOCKET="$PG_ROOT/socket"
        PG_LOG="$PG_ROOT/postgres.log"
        PG_PORT=${PG_PORT:-$(free_port 55432)}
        MLFLOW_PORT=${MLFLOW_PORT:-$(free_port 55500)}
        DB_PASSWORD=$("$PY" -c "import secrets; print(secrets.token_hex(16))")
        NEW_DATABASE=1
        save_state  # before anything can fail: stop then knows what to remove
        as_pg mkdir -p "$PG_SOCKET"
        # postgres writes its log in its own folder; .services/postgres.log points there
        ln -sfn "$PG_LOG" "$SERVICES/postgres.log"
        say "creating a PostgreSQL cluster in $PG_DATA ($PG_BIN)"
        (umask 077; echo "$DB_PASSWORD" > "$PG_ROOT/superuser.pw")  # initdb reads the password from a file
        [ "$(id -u)" -ne 0 ] || chown "$PG_OS_USER:" "$PG_ROOT/superuser.pw"
        as_pg "$PG_BIN/initdb" -D "$PG_DATA" -U postgres --pwfile="$PG_ROOT/superuser.pw" --auth-local=scram-sha-256 --auth-host=scram-sha-256 --encoding=UTF8 --no-locale >"$SERVICES/initdb.log" 2>&1 \
            || { rm -f "$PG_ROOT/superuser.pw"; cat "$SERVICES/initdb.log" >&2; die "initdb failed (scripts/services.sh stop removes what it left)"; }
        rm -f "$PG_ROOT/superuser.pw"
        as_pg tee -a "$PG_DATA/postgresql.conf" >/dev/null <<EOF
# drivefeel scripts/services.sh: loopback only, socket inside the cluster's folder
listen_addresses = '127.0.0.1'
port = $PG_PORT
unix_socket_directories = '$PG_SOCKET'
EOF
    fi
    if ! pg_running; then
        say "starting PostgreSQL on 127.0.0.1:$PG_PORT"
        as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -l "$PG_LOG" -w -t "$START_TIMEOUT" start >/dev/null \
            || { logs_tail; die "PostgreSQL did not start"; }
    fi
    if [ "${NEW_DATABASE:-0}" = 1 ]; then
        as_pg env PGPASSWORD="$DB_PASSWORD" "$PG_BIN/psql" -X -q -v ON_ERROR_STOP=1 -h "$PG_SOCKET" -p "$PG_PORT" -U postgres -d postgres \
            -c "CREATE ROLE $DB_ROLE LOGIN PASSWORD '$DB_PASSWORD'" -c "CREATE DATABASE $DB_NAME OWNER $DB_ROLE" \
            || die "could not create the database $DB_NAME"
        NEW_DATABASE=0
        save_state
    fi

    # MLflow
    if ! mlflow_alive; then
        mkdir -p "$ARTIFACTS"
        rm -f "$SERVICES/mlflow.pid"
        say "starting mlflow server on 127.0.0.1:$MLFLOW_PORT (artifacts in $ARTIFACTS)"
        # its own session and process group (its id in mlflow.pid), so that stop ends the server
        # and its workers together; the backend store URI (it holds the password) goes in through
        # the environment (MLFLOW_BACKEND_STORE_URI = --backend-store-uri), not the command line
        MLFLOW_BACKEND_STORE_URI="postgresql+psycopg2://$DB_ROLE:$DB_PASSWORD@127.0.0.1:$PG_PORT/$DB_NAME" \
        setsid bash -c 'echo $$ > "$0"; exec "$@"' "$SERVICES/mlflow.pid" "$VENV/bin/mlflow" server \
            --serve-artifacts --artifacts-destination "$ARTIFACTS" \
            --host 127.0.0.1 --port "$MLFLOW_PORT" --workers 1 \
            >"$MLFLOW_LOG" 2>&1 < /dev/null &
        for _ in $(seq 50); do [ -s "$SERVICES/mlflow.pid" ] && break; sleep 0.1; done
    fi
    local waited=0
    until healthy; do
        if ! mlflow_alive; then logs_tail; die "mlflow server exited"; fi
        if [ "$waited" -ge "$START_TIMEOUT" ]; then logs_tail; die "mlflow server did not answer /health within ${START_TIMEOUT} s"; fi
        sleep 1
        waited=$((waited + 1))
    done
    echo "http://127.0.0.1:$MLFLOW_PORT" > "$URI_FILE"
    say "running: MLFLOW_TRACKING_URI=$(cat "$URI_FILE")"
    cat "$URI_FILE"
}

stop() {
    load_state
    if [ -f "$SERVICES/mlflow.pid" ]; then
        local pid
        pid=$(cat "$SERVICES/mlflow.pid")
        if mlflow_alive; then
            say "stopping mlflow server (process group $pid)"
            kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
            kill -KILL -- "-$pid" 2>/dev/null || true
        fi
    fi
    if [ -n "${PG_DATA:-}" ] && [ -f "$PG_DATA/PG_VERSION" ]; then
        if as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" status >/dev/null 2>&1; then
            say "stopping PostgreSQL"
            as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -m fast -w -t 30 stop >/dev/null || as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -m immediate -w stop >/dev/null || true
        fi
    fi
    remove_cluster
    rm -rf "$SERVICES"
    say "stopped"
}

status() {
    load_state
    PY="$VENV/bin/python"
    local ok=0
    if pg_running; then say "PostgreSQL: running on 127.0.0.1:$PG_PORT ($PG_DATA)"; else say "PostgreSQL: not running"; ok=1; fi
    if [ -n "${MLFLOW_PORT:-}" ] && mlflow_alive && healthy; then say "mlflow server: running, $(cat "$URI_FILE")"; else say "mlflow server: not running"; ok=1; fi
    return $ok
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    status) status ;;
    *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
