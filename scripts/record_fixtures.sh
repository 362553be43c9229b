#!/usr/bin/env bash
# Records the offline-log fixtures: our team against itself on a local rcssserver 19 in synch
# mode, fullstate on for both sides (the true state beside the noisy one), default noise, and
# packs the chosen logs into tests/data/fixtures.tar.xz (xz compresses the repeated fullstate
# of teammates across files). The tests unpack it into the build tree.
#
#   scripts/record_fixtures.sh [--server PATH] [--half-time SECONDS] [--keep "NAME..."] [--out FILE]
#
# Re-run it after a change of behaviour: the replay test compares the commands a replay
# produces with those recorded live, byte for byte. The server binary comes from --server,
# $RCSSSERVER or PATH; its shared libraries from LD_LIBRARY_PATH as usual.
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
server="${RCSSSERVER:-$(command -v rcssserver || true)}"
half_time=125
keep="ss2dA-1 ss2dA-2 ss2dA-3 ss2dA-4 ss2dA-6 ss2dA-8 ss2dA-10 ss2dA-11 ss2dB-1 ss2dB-3 ss2dB-5 ss2dB-7 ss2dB-9 ss2dB-11 ss2dA-coach"
out="$here/tests/data/fixtures.tar.xz"
port=${FIXTURE_PORT:-16100}

while [ $# -gt 0 ]; do
    case "$1" in
        --server) server="$2"; shift 2 ;;
        --half-time) half_time="$2"; shift 2 ;;
        --keep) keep="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --help) sed -n '2,13p' "$0"; exit 0 ;;
        *) echo "record_fixtures.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done
[ -n "$server" ] && [ -x "$server" ] || { echo "record_fixtures.sh: no rcssserver (use --server or RCSSSERVER)" >&2; exit 2; }

work="$(mktemp -d)"
# After the waits there are no jobs left: kill fails, and under set -e that was the exit status.
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
mkdir -p "$work/home" "$work/logs"
RCSS_CONF_DIR="$work/home" HOME="$work/home" "$server" server::port=$port server::coach_port=$((port + 1)) \
    server::olcoach_port=$((port + 2)) server::synch_mode=true server::auto_mode=true \
    server::half_time="$half_time" server::kick_off_wait=20 server::nr_extra_halfs=0 \
    server::penalty_shoot_outs=false server::fullstate_l=true server::fullstate_r=true \
    server::game_log_dir="$work" server::text_log_dir="$work" server::keepaway_log_dir="$work" \
    > "$work/server.out" 2>&1 &
server_pid=$!
sleep 1
export SS2D_RUN_DIR="$work/run"
"$here/start.sh" -p $port -P $((port + 2)) -t ss2dA --log-dir "$work/logs" --offline-logging > "$work/a.out" 2>&1 &
sleep 3
"$here/start.sh" -p $port -P $((port + 2)) -t ss2dB --log-dir "$work/logs" --offline-logging > "$work/b.out" 2>&1 &
wait "$server_pid" || true
wait || true

files=()
for name in $keep; do
    [ -f "$work/logs/$name.ocl" ] || { echo "record_fixtures.sh: $name.ocl was not recorded" >&2; exit 1; }
    files+=("$name.ocl")
done
mkdir -p "$(dirname "$out")"
# Sorted by uniform number within a team, so teammates' identical fullstates sit close.
tar -C "$work/logs" --sort=name --owner=0 --group=0 --mtime=@0 -cf - "${files[@]}" | xz -9 -T2 > "$out"
grep -ah "Score" "$work/server.out" | tail -1 || true
ls -la "$out"
