#!/usr/bin/env bash
# match.sh - play N games of our team against an opponent on a local rcssserver 19.
#
# Usage:
#   scripts/match.sh --opponent START_SCRIPT --games N [-j J] [--out DIR]
#                    [--server-opt OPT]... [--seed S] [options]
#   scripts/match.sh report DIR        re-make the table, CSV and PNG of a finished run
#   scripts/match.sh analyze DIR|RCG... [--team NAME] [--shots] [--goals] [--csv FILE]
#                                      goals, shots (and how each ended), where each goal
#                                      against began (--goals), the ball's share
#                                      of play in each third, kicks, tackles, fouls, back
#                                      passes, free-kick faults, drop balls per game
#   scripts/match.sh snapshot RCG OUT.png CYCLE...   the field at those cycles, as a PNG
#   scripts/match.sh calibrate RCG LOGDIR [--team NAME]
#                                      how often the players' "whose ball" estimates came
#                                      true, from their debug logs (--debug, world level)
#   scripts/match.sh plans RCG LOGDIR [--team NAME]
#                                      the planner's decisions (debug logs, action-chain
#                                      level) against the game: who got each pass, how late
#   scripts/match.sh decisions LOGDIR_A LOGDIR_B [--team NAME]
#                                      two sets of debug logs of the same recorded sessions
#                                      (replayed with two builds or option sets) compared
#                                      cycle by cycle: same decisions by third, top changes
#
# Each game runs a server in synch + auto mode and both teams, each process in its own
# session; sides alternate (odd games: we are left). A game whose team does not connect
# 11 players, loses a player or coach before time_over, or whose script exits non-zero
# during the game is stopped at once and recorded as failed with the reason; the next
# game starts. Ctrl-C / SIGTERM stops every game's processes (by process group and pid)
# before exiting with 130.
#
# Options:
#   --opponent SCRIPT     opponent's agent2d-style start script (required)
#   --games N             number of games (required)
#   -j, --jobs J          games at once, on distinct ports (default 1; 2 cores: use 1-2)
#   --out DIR             where game-NNN/, summary.csv, summary.png, summary.txt go
#                         (default match-out/<date-time>)
#   --server-opt OPT      server option passed through, repeatable, e.g.
#                         server::half_time=30 (300-cycle halves), server::fullstate_l=true,
#                         server::nr_extra_halfs=0 server::penalty_shoot_outs=false
#   --seed S              game k gets player::random_seed=S+k-1 (heterogeneous player
#                         types). rcssserver 19 has no server::random_seed: its simulator
#                         seed is the start time; it is recorded per game (sim_seed)
#   --server PATH         rcssserver binary (else $RCSSSERVER, else rcssserver on PATH)
#   --server-lib-path DIRS  colon-separated dirs prepended to LD_LIBRARY_PATH for the
#                         server only (default $RCSSSERVER_LIBRARY_PATH); needed for a
#                         server run from its build tree
#   --team-script SCRIPT  our start script (default <repo>/start.sh)
#   --team-name NAME      our team name (default ss2d)
#   --opponent-name NAME  default: the opponent script's folder name, or OPP
#   --team-args ARGS, --opponent-args ARGS
#                         start script arguments, with {host} {port} {coach_port} {team}
#                         (default "-h {host} -p {port} -P {coach_port} -t {team}")
#   --base-port P         first server port (default 16000; games use P, P+1, P+2, then
#                         P+10... skipping ports in use)
#   --connect-timeout S   seconds for a team to connect its 11 players (default 60)
#   --game-timeout S      seconds before a game counts as hung (default 1200)
#   --sshloginfile FILE   run the games with GNU parallel on the hosts of FILE (":" is
#                         this machine); J is the number of games per host. Every host
#                         needs this repository, the team binaries and rcssserver at the
#                         same paths (or --remote-match PATH for match.sh there)
#   --no-plot             skip the PNG
#
# Environment: SS2D_BIN_DIR (team binaries for start.sh, passed to each game),
#   RCSSSERVER, RCSSSERVER_LIBRARY_PATH (see above), LD_LIBRARY_PATH (inherited).
#
# Output: per game a line while running, then the table, W/D/L, win rate with its 95%
# Wilson interval, goals for/against (mean +- standard error), failed games, and last
#   games=N wins=W draws=D losses=L win_rate=R[LO,HI] goals_for=M+-SE goals_against=M+-SE failed=F
set -u
here="$(cd "$(dirname "$0")" && pwd)"
# Debian's Python only: the first python3 on PATH may be another installation.
export PYTHONPATH="$here${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONDONTWRITEBYTECODE=1
exec /usr/bin/python3 -m match "$@"
