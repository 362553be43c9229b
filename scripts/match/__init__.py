"""Match runner for the ss2d team: plays games on a local rcssserver and reports results.

Modules:
  logs     parse .rcg / .rcl game logs (score, penalties, how the game ended)
  serverout  follow the server's console output (connects, disconnects, end of game)
  stats    Wilson interval, means and standard errors, the W/D/L summary
  game     run one game with fault handling (each process in its own session)
  report   table, CSV and PNG
  cli      the command line (scripts/match.sh)
"""
