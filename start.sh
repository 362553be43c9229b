#!/usr/bin/env bash
# Starts the team: 11 players (unum 1 is the goalie) and the online coach, against a running
# rcssserver. Options follow agent2d's start.sh. The script stays in the foreground until every
# process it started has ended; Ctrl-C or kill.sh stops them all. Pids go to run/<team>.pids.
set -u

here="$(cd "$(dirname "$0")" && pwd)"
bin_dir="${SS2D_BIN_DIR:-$here/build/bin}"
player="$bin_dir/sample_player"
coach="$bin_dir/sample_coach"

host="127.0.0.1"
port=6000
coach_port=6002
team="ss2d"
number=11
unum=1
use_coach=1
formation_dir="$here/formations-dt"
log_dir="$here/logs"
debug=0
offline_logging=0
offline_client_mode=0
fullstate=0
think_log=0
extra=()

usage() {
    cat <<USAGE
Usage: $0 [options] [-- extra player options]
  -h, --host HOST           server host (default $host)
  -p, --port PORT           server player port (default $port)
  -P, --coach-port PORT     server online-coach port (default $coach_port)
  -t, --teamname NAME       team name (default $team)
  -n, --number N            number of players to start (default $number)
  -u, --unum UNUM           uniform number of the first player (default $unum; 1 = goalie)
  -C, --without-coach       do not start the coach
  -f, --formation DIR       formation directory (default $formation_dir)
      --log-dir DIR         directory for debug and offline logs (default $log_dir)
      --debug               write soccerwindow2 debug logs <team>-<unum>.log
      --offline-logging     record every message and command to <team>-<unum>.ocl
      --offline-client-mode replay <log-dir>/<team>-<unum>.ocl instead of connecting
      --fullstate           use fullstate messages when the server sends them
      --think-log           write per-cycle think time to <log-dir>/<team>-<unum>-think.csv
      --help                this help
USAGE
}

die() { echo "start.sh: $*" >&2; exit 2; }
need_value() { [ $# -ge 2 ] && [ -n "$2" ] || die "option $1 needs a value"; }

while [ $# -gt 0 ]; do
    case "$1" in
        -h|--host) need_value "$@"; host="$2"; shift 2 ;;
        -p|--port) need_value "$@"; port="$2"; shift 2 ;;
        -P|--coach-port) need_value "$@"; coach_port="$2"; shift 2 ;;
        -t|--teamname) need_value "$@"; team="$2"; shift 2 ;;
        -n|--number) need_value "$@"; number="$2"; shift 2 ;;
        -u|--unum) need_value "$@"; unum="$2"; shift 2 ;;
        -C|--without-coach) use_coach=0; shift ;;
        -f|--formation) need_value "$@"; formation_dir="$2"; shift 2 ;;
        --log-dir) need_value "$@"; log_dir="$2"; shift 2 ;;
        --debug) debug=1; shift ;;
        --offline-logging) offline_logging=1; shift ;;
        --offline-client-mode) offline_client_mode=1; shift ;;
        --fullstate) fullstate=1; shift ;;
        --think-log) think_log=1; shift ;;
        --help) usage; exit 0 ;;
        --) shift; extra=("$@"); break ;;
        *) usage >&2; die "unknown option '$1'" ;;
    esac
done

is_int() { [[ "$1" =~ ^[0-9]+$ ]]; }
is_int "$port" && [ "$port" -ge 1 ] && [ "$port" -le 65535 ] || die "bad port '$port'"
is_int "$coach_port" && [ "$coach_port" -ge 1 ] && [ "$coach_port" -le 65535 ] || die "bad coach port '$coach_port'"
is_int "$number" && [ "$number" -ge 0 ] && [ "$number" -le 11 ] || die "bad number '$number' (0..11)"
is_int "$unum" && [ "$unum" -ge 1 ] && [ "$unum" -le 11 ] || die "bad unum '$unum' (1..11)"
[ $((unum + number - 1)) -le 11 ] || die "unum $unum + number $number goes past 11"
[[ "$team" =~ ^[-_a-zA-Z0-9]{1,15}$ ]] || die "bad team name '$team'"
[ -x "$player" ] || die "no player binary at $player (build first: see README.md)"
[ "$use_coach" = 0 ] || [ -x "$coach" ] || die "no coach binary at $coach"
[ -d "$formation_dir" ] || die "no formation directory '$formation_dir'"
mkdir -p "$log_dir" || die "cannot create log directory '$log_dir'"

run_dir="${SS2D_RUN_DIR:-$here/run}"
mkdir -p "$run_dir" || die "cannot create $run_dir"
pid_file="$run_dir/$team-$port.pids"
: > "$pid_file"

common=(--host "$host" --team "$team" --log-dir "$log_dir")
[ "$debug" = 1 ] && common+=(--debug)
[ "$offline_logging" = 1 ] && common+=(--offline-logging)
[ "$offline_client_mode" = 1 ] && common+=(--offline-client-mode)

pids=()
stop_all() {
    trap - INT TERM
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    wait
    rm -f "$pid_file"
    exit 130
}
trap stop_all INT TERM

for ((i = unum; i < unum + number; i++)); do
    opts=("${common[@]}" --port "$port" --formation-dir "$formation_dir" --unum "$i")
    [ "$i" = 1 ] && opts+=(--goalie)
    [ "$fullstate" = 1 ] && opts+=(--use-fullstate)
    [ "$think_log" = 1 ] && opts+=(--think-log)
    "$player" "${opts[@]}" "${extra[@]}" &
    pids+=($!)
    echo "$! sample_player" >> "$pid_file"
    # The server numbers players in the order they connect.
    [ "$offline_client_mode" = 1 ] || sleep 0.2
done

if [ "$use_coach" = 1 ]; then
    "$coach" "${common[@]}" --port "$coach_port" &
    pids+=($!)
    echo "$! sample_coach" >> "$pid_file"
fi

status=0
for p in "${pids[@]}"; do
    wait "$p" || status=$?
done
rm -f "$pid_file"
exit "$status"
