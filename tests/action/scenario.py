#!/usr/bin/python3
"""Real-server scenarios for the skills (opt-in: exits 77 unless $RCSSSERVER is set).

A synch-mode rcssserver 19 with the offline trainer on. The trainer places ball and players,
switches to play_on and watches every cycle through (eye on) see_global:
  dribble    ball at the centre, our player next to it, a passive opponent near the way:
             our player must dribble into the penalty area and score, the ball never within
             the opponent's kickable area;
  intercept  a ball rolling across, our player intercepts it (its last predictions within a
             cycle of what happens, all of them within 1.5 cycles on average) and holds it for
             30 cycles, away from the passive opponent nearby.
$SS2D_SCENARIO_SERVER_ARGS / $SS2D_SCENARIO_PLAYER_ARGS add server / player options.
Usage: scenario.py PLAYER_BINARY [SCENARIO...]   (ports 17100-17102, or $SS2D_SCENARIO_PORT)
"""
import os
import re
import socket
import subprocess
import sys
import tempfile
import time

KICKABLE = 1.085  # default type: player_size + kickable_margin + ball_size
GOAL_HALF = 7.01
NUM = r"(-?[\d.]+(?:e-?\d+)?)"
BALL_RE = re.compile(r"\(\(b\) " + " ".join([NUM] * 4) + r"\)")
PLAYER_RE = re.compile(r'\(\(p "([^"]+)" (\d+)(?: goalie)?\) ' + " ".join([NUM] * 4))
TIME_RE = re.compile(r"\(see_global (\d+)")


class Trainer:
    def __init__(self, port):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(5.0)
        self.addr = ("127.0.0.1", port)
        self.send("(init (version 19))")
        reply = self.recv()
        if not reply.startswith("(init ok"):
            raise RuntimeError("trainer init failed: " + reply)

    def send(self, text):
        self.sock.sendto((text + "\0").encode(), self.addr)

    def recv(self):
        data, addr = self.sock.recvfrom(65536)
        self.addr = addr  # the server answers from the client's own port
        return data.decode(errors="replace").rstrip("\0")

    def cycle(self):
        """Returns (time, ball, players) of the next see_global; answers (think) with (done)."""
        while True:
            msg = self.recv()
            if msg.startswith("(think"):
                self.send("(done)")
                continue
            if msg.startswith("(see_global"):
                t = int(TIME_RE.match(msg).group(1))
                b = BALL_RE.search(msg)
                ball = tuple(float(v) for v in b.groups()) if b else None
                players = {}
                for m in PLAYER_RE.finditer(msg):
                    players[(m.group(1), int(m.group(2)))] = tuple(float(v) for v in m.groups()[2:])
                return t, ball, players


def dist(a, b):
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5


def run(server, player_bin, scenario, port, work):
    env = dict(os.environ)
    home = os.path.join(work, "home")
    os.makedirs(home, exist_ok=True)
    env["HOME"] = home
    procs = []
    out_path = os.path.join(work, scenario + "-player.out")
    try:
        procs.append(subprocess.Popen(
            [server, "server::port=%d" % port, "server::coach_port=%d" % (port + 1),
             "server::olcoach_port=%d" % (port + 2), "server::synch_mode=true",
             "server::coach=true", "server::game_logging=false", "server::text_logging=false",
             "server::keepaway_logging=false", "server::half_time=3000"] + os.environ.get("SS2D_SCENARIO_SERVER_ARGS", "").split(),
            stdout=open(os.path.join(work, scenario + "-server.out"), "w"),
            stderr=subprocess.STDOUT, env=env, cwd=work))
        time.sleep(1.0)
        trainer = Trainer(port + 1)
        trainer.send("(eye on)")
        ours = open(out_path, "w")
        common = ["--port", str(port), "--server-wait", "20", "--log-dir", work] + os.environ.get("SS2D_SCENARIO_PLAYER_ARGS", "").split()
        procs.append(subprocess.Popen([player_bin, "--scenario", scenario, "--team", "ss2dT"] + common,
                                      stdout=ours, stderr=subprocess.STDOUT, cwd=work))
        time.sleep(0.5)
        procs.append(subprocess.Popen([player_bin, "--scenario", "passive", "--team", "ss2dP"] + common,
                                      stdout=open(os.path.join(work, scenario + "-passive.out"), "w"),
                                      stderr=subprocess.STDOUT, cwd=work))
        # Wait for both players.
        for _ in range(200):
            t, ball, players = trainer.cycle()
            if ("ss2dT", 1) in players and ("ss2dP", 1) in players:
                break
        else:
            return False, "players did not connect"
        if scenario == "dribble":
            trainer.send("(move (ball) 0 0 0 0)")
            trainer.send("(move (player ss2dT 1) -0.6 0 0 0 0)")
            opp_pos = (22.0, 3.0)
        else:
            trainer.send("(move (ball) 10 -12 0 -0.2 1.8)")
            trainer.send("(move (player ss2dT 1) 0 0 0 0 0)")
            opp_pos = (9.0, 9.0)
        trainer.send("(move (player ss2dP 1) %g %g 180 0 0)" % opp_pos)
        for _ in range(3):
            trainer.cycle()
        trainer.send("(change_mode play_on)")
        start = None
        first_control = None
        last_control_ball = None
        held = 0
        for _ in range(400):
            t, ball, players = trainer.cycle()
            if ball is None or ("ss2dT", 1) not in players:
                continue
            if start is None:
                start = t
            me = players[("ss2dT", 1)]
            opp = players[("ss2dP", 1)]
            if dist(opp, ball) <= KICKABLE:
                return False, "cycle %d: the ball came within the passive opponent's reach at (%.1f %.1f)" % (
                    t, ball[0], ball[1])
            control = dist(me, ball) <= KICKABLE
            if control:
                last_control_ball = ball
                if first_control is None:
                    first_control = t
            if scenario == "dribble":
                if ball[0] > 52.5 and abs(ball[1]) < GOAL_HALF:
                    shot_x = last_control_ball[0] if last_control_ball else -99
                    if shot_x < 52.5 - 16.5:
                        return False, "goal, but the last touch was at x=%.1f, outside the area" % shot_x
                    return True, "goal at cycle %d (%d cycles after play_on), shot from (%.1f %.1f)" % (
                        t, t - start, last_control_ball[0], last_control_ball[1])
                if abs(ball[0]) > 52.5 or abs(ball[1]) > 34.0:
                    return False, "cycle %d: the ball went out at (%.1f %.1f)" % (t, ball[0], ball[1])
            else:
                if first_control is not None:
                    held = held + 1 if dist(me, ball) <= KICKABLE + 0.5 else 0
                    if t - first_control >= 30:
                        if held < 25:
                            return False, "the ball was not kept (%d of the last cycles)" % held
                        break
                elif start is not None and t - start > 40:
                    return False, "no intercept within 40 cycles"
        else:
            return False, "timed out"
        ours.flush()
        # The prediction once the ball has been seen for a few cycles (its velocity is then
        # known from several sights), compared with the cycle of the first real control.
        plans = {}
        for line in open(out_path):
            m = re.match(r"plan (-?\d+) at (\d+)", line)
            if m:
                plans.setdefault(int(m.group(2)), int(m.group(1)))
        when = [t for t in sorted(plans) if t >= start + 3 and t < first_control]
        if not when:
            return False, "the player printed no intercept plan"
        t0 = when[0]
        errors = [plans[t] - (first_control - t) for t in when]
        # Early on the ball is 15 m away and its velocity comes from few sights: the last
        # plans of the chase must be right, the whole chase close.
        mean_abs = sum(abs(e) for e in errors) / len(errors)
        ok = all(abs(e) <= 1 for e in errors[-5:]) and mean_abs <= 1.5
        return ok, ("intercepted %d cycles after the plan at %d (predicted %d); prediction - actual "
                    "over the chase: %s (mean |err| %.2f); held it 30 cycles") % (
                        first_control - t0, t0, plans[t0], errors, mean_abs)
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def main():
    server = os.environ.get("RCSSSERVER", "")
    if not server or not os.access(server, os.X_OK):
        print("no rcssserver (set RCSSSERVER): skipped")
        return 77
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    player_bin = sys.argv[1]
    scenarios = sys.argv[2:] or ["dribble", "intercept"]
    port = int(os.environ.get("SS2D_SCENARIO_PORT", "17100"))
    failed = 0
    work = tempfile.mkdtemp(prefix="ss2d-action-")
    for s in scenarios:
        ok, why = run(server, player_bin, s, port, work)
        print("%s: %s: %s" % ("ok" if ok else "FAIL", s, why))
        failed += 0 if ok else 1
    print("logs in " + work)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
