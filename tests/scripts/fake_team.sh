#!/usr/bin/env bash
# Start script of the fake team (see fake_team.py); options as agent2d's start.sh plus --mode.
exec /usr/bin/python3 "$(dirname "$0")/fake_team.py" "$@"
