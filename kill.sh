#!/usr/bin/env bash
# Stops the processes start.sh started, from its pid files (run/<team>-<port>.pids); never by
# process name, so other teams and other users' players are left alone.
#   kill.sh            every team started from this directory
#   kill.sh -t NAME    only team NAME
set -u
here="$(cd "$(dirname "$0")" && pwd)"
run_dir="${SS2D_RUN_DIR:-$here/run}"
team=""
while [ $# -gt 0 ]; do
    case "$1" in
        -t|--teamname) [ $# -ge 2 ] || { echo "kill.sh: -t needs a value" >&2; exit 2; }; team="$2"; shift 2 ;;
        --help) echo "Usage: $0 [-t TEAM]"; exit 0 ;;
        *) echo "kill.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
done

shopt -s nullglob
files=("$run_dir"/${team:+$team-}*.pids)
[ ${#files[@]} -gt 0 ] || { echo "kill.sh: nothing to stop (no pid files in $run_dir)"; exit 0; }
for f in "${files[@]}"; do
    while read -r pid name; do
        [ -n "${pid:-}" ] || continue
        # Only a live process of ours with the recorded name: a pid may have been reused.
        if [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = "$name" ]; then
            kill "$pid" 2>/dev/null && echo "stopped $name ($pid)"
        fi
    done < "$f"
    rm -f "$f"
done
