#!/usr/bin/env bash
# Opt-in integration test: a full synch-mode game of our team against itself on a real
# rcssserver 19 (two start.sh, two team names). Passes when the game reaches its end with
# 11 players and a coach per side connected throughout, every process exits cleanly, and no
# client got an (error ...) reply or skipped a message.
#
# Needs the server: $RCSSSERVER, or rcssserver on PATH (its libraries via LD_LIBRARY_PATH).
# Exits 77 (ctest: skipped) without it. SS2D_GAME_HALF_TIME shortens the halves (seconds of
# simulated time; default 300, the full 6000-cycle game).
set -u
repo="$1"
bin_dir="$2"
server="${RCSSSERVER:-$(command -v rcssserver || true)}"
if [ -z "$server" ] || [ ! -x "$server" ]; then
    echo "no rcssserver (set RCSSSERVER): skipped"
    exit 77
fi
half_time="${SS2D_GAME_HALF_TIME:-300}"
port="${SS2D_GAME_PORT:-16200}"
work="$(mktemp -d)"
cleanup() { kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT
mkdir -p "$work/home"

start=$(date +%s)
RCSS_CONF_DIR="$work/home" HOME="$work/home" "$server" server::port=$port server::coach_port=$((port + 1)) \
    server::olcoach_port=$((port + 2)) server::synch_mode=true server::auto_mode=true \
    server::half_time="$half_time" server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
    server::game_log_dir="$work" server::text_log_dir="$work" server::keepaway_log_dir="$work" \
    > "$work/server.out" 2>&1 &
server_pid=$!
sleep 1
export SS2D_BIN_DIR="$bin_dir" SS2D_RUN_DIR="$work/run"
"$repo/start.sh" -p $port -P $((port + 2)) -t ss2dA --log-dir "$work/logA" > "$work/a.out" 2>&1 &
a_pid=$!
sleep 3
"$repo/start.sh" -p $port -P $((port + 2)) -t ss2dB --log-dir "$work/logB" > "$work/b.out" 2>&1 &
b_pid=$!
wait $server_pid
wait $a_pid; a_rc=$?
wait $b_pid; b_rc=$?
end=$(date +%s)

fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }
cycles=$((half_time * 10 * 2))
check "the game ran to time_over" "grep -aq 'referee time_over' $work/*.rcl"
check "the last cycle is $cycles" "grep -aq '^$cycles,' $work/*.rcl"
check "11 players and a coach per side connected" \
    "[ \$(grep -ac 'A new (v19) player' $work/server.out) -eq 22 ] && [ \$(grep -ac 'A new (v19) online coach' $work/server.out) -eq 2 ]"
check "nobody left before the end (every bye at cycle $cycles)" \
    "! grep -a ': (bye)' $work/*.rcl | grep -vq '^$cycles,'"
check "team A's processes exited cleanly" "[ $a_rc -eq 0 ]"
check "team B's processes exited cleanly" "[ $b_rc -eq 0 ]"
check "no (error ...) reply and no skipped message" \
    "! grep -aqE 'server error|unparsable|rejects' $work/a.out $work/b.out"
grep -a "Score" "$work/server.out" | tail -1
echo "wall time: $((end - start)) s for $cycles cycles; logs in $work"
exit $fail
