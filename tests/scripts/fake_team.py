"""A stand-in team for the match runner's tests; it misbehaves on request.

Takes agent2d-style options (-h HOST -p PORT -P COACH_PORT -t NAME) plus --mode:
  play     11 players that answer every (think) with (done) and leave at time_over (exit 0)
  crash    like play, then the whole team dies with exit 1 at cycle --cycles
  exit     exits 3 at once without connecting
  one      connects one player, then exits 1
  silent   never connects; leaves a setsid'ed child behind and sleeps (must be killed)
The players never move: the runner is under test, not the team. With --goals PLAN (mode
play, server::coach_w_referee=true) a trainer on PORT+1 rolls the ball into a goal at given
cycles: PLAN is e.g. "f@5,a@20", 'f' into the goal this team attacks at kick-off, 'a' into
the other one. That gives short recorded games a score.
"""

import argparse
import os
import select
import socket
import sys
import time


def parse_args():
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("-h", "--host", default="127.0.0.1")
    p.add_argument("-p", "--port", type=int, default=6000)
    p.add_argument("-P", "--coach-port", type=int, default=6002)
    p.add_argument("-t", "--teamname", default="FAKE")
    p.add_argument("--mode", default="play",
                   choices=["play", "crash", "exit", "one", "silent"])
    p.add_argument("--cycles", type=int, default=30)
    p.add_argument("--goals", default="")
    return p.parse_args()


def connect(host, port, team, goalie, msg=None):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    if msg is None:
        msg = "(init %s (version 19)%s)" % (team, " (goalie)" if goalie else "")
    s.sendto(msg.encode() + b"\0", (host, port))
    s.settimeout(5.0)
    data, addr = s.recvfrom(65536)
    if not data.startswith(b"(init "):
        raise SystemExit("fake_team: server refused: %r" % data[:80])
    s.setblocking(False)
    return s, addr, data


def shots(args, our_side):
    """Ball placements for the trainer: (x, vx) toward the goal each goal needs."""
    ahead = 1.0 if our_side == "l" else -1.0  # direction of the goal we attack
    out = {}
    for item in filter(None, args.goals.split(",")):
        kind, _, cycle = item.partition("@")
        d = {"f": ahead, "a": -ahead}[kind]
        out[int(cycle)] = (48.0 * d, 3.0 * d)
    return out


def play(args, crash_after):
    players = []
    for i in range(11):
        s, addr, reply = connect(args.host, args.port, args.teamname, i == 0)
        players.append((s, addr))
        time.sleep(0.05)
    side = reply.split()[1].decode()
    plan = shots(args, side)
    trainer = None
    if plan:
        t, taddr, _ = connect(args.host, args.port + 1, "", False, "(init (version 19))")
        trainer = t
    mode = "before_kick_off"  # the last play mode the referee announced
    last = time.monotonic()
    socks = {s: addr for s, addr in players}
    while socks:
        ready, _, _ = select.select(list(socks), [], [], 1.0)
        if not ready and time.monotonic() - last > 10.0:
            return 0  # the server is gone
        for s in ready:
            try:
                data, addr = s.recvfrom(65536)
            except OSError:
                continue
            last = time.monotonic()
            socks[s] = addr
            if data.startswith(b"(think)"):
                s.sendto(b"(done)\0", addr)
            elif data.startswith(b"(sense_body ") and s is players[0][0]:
                cycle = int(data.split()[1])
                if crash_after is not None and cycle >= crash_after:
                    print("fake_team: crashing at cycle %d" % cycle, flush=True)
                    os._exit(1)
                # The ball goes in front of a goal, rolling in; play_on first (outside the
                # shoot-out), so that the referee judges the goal.
                if trainer is not None and cycle in plan:
                    x, vx = plan.pop(cycle)
                    if not mode.startswith("penalty"):
                        trainer.sendto(b"(change_mode play_on)\0", taddr)
                    trainer.sendto(("(move (ball) %.1f 0 0 %.1f 0)" % (x, vx)).encode() +
                                   b"\0", taddr)
            elif data.startswith(b"(hear ") and b" referee " in data:
                mode = data.split()[3].rstrip(b")\0").decode("ascii", "replace")
                if mode == "time_over":
                    s.sendto(b"(bye)\0", addr)
                    del socks[s]
    return 0


def main():
    args = parse_args()
    if args.mode == "exit":
        print("fake_team: exiting at once", flush=True)
        return 3
    if args.mode == "one":
        connect(args.host, args.port, args.teamname, True)
        print("fake_team: one player connected, dying", flush=True)
        return 1
    if args.mode == "silent":
        if os.fork() == 0:
            os.setsid()  # out of the runner's process group: only the pid sweep finds it
            time.sleep(600)
            os._exit(0)
        print("fake_team: not connecting", flush=True)
        time.sleep(600)
        return 0
    return play(args, args.cycles if args.mode == "crash" else None)


if __name__ == "__main__":
    sys.exit(main())
