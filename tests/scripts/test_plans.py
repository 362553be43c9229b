"""The planner's decisions joined with the game (scripts/match/plans.py), on a hand-written
game log and debug logs whose outcomes are known."""

import contextlib
import io
import os
import tempfile
import unittest

from match import plans
from match.logs import LogError
from test_analysis import Log, player, show


def frames(kicks_at, last=24, modes=None, ball=lambda c: (0, 0, 0, 0), at=None):
    """Frames 1..last in play_on but where `modes` (cycle -> play mode) says otherwise (by
    default a free kick at 20); `kicks_at`: (frame, 'l7') -> that player's kick count goes up
    by one there; `ball`: cycle -> its (x, y, vx, vy); `at`: where l7, l9 and r5 stand."""
    modes = {20: "free_kick_r", 21: "play_on"} if modes is None else modes
    at = {"l7": (0, 0), "l9": (10, 0), "r5": (5, 5)} if at is None else at
    counts = {who: 0 for who in at}
    lines = ["(playmode 1 play_on)"]
    for c in range(1, last + 1):
        if c in modes:
            lines.append("(playmode %d %s)" % (c, modes[c]))
        for who in counts:
            if (c, who) in kicks_at:
                counts[who] += 1
        lines.append(show(c, ball(c), [player(who[0], int(who[1:]), *at[who], kick=counts[who])
                                       for who in at]))
    return lines


class PlansTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def logs(self, texts):
        out = {}
        for unum, lines in texts.items():
            path = os.path.join(self.dir.name, "ss2d-%d.log" % unum)
            with open(path, "w") as f:
                f.write("\n".join(lines) + "\n")
            out[unum] = path
        return out

    def test_each_decision_gets_its_kicks_and_the_next_touch(self):
        # l7 plans a lead pass to 9 at 1 (5 cycles): kicks, l9 touches at 6, on time. l9 plans
        # a pass to 7 at 10 (4 cycles) and kicks twice (11, 12); r5 cuts it out at 15; his
        # same plan again at 12 is that pass. l7 plans a dribble at 16 and never kicks; a hold
        # at 19 is out of play_on by the time (20 is a free kick).
        kicks = {(2, "l7"), (6, "l9"), (11, "l9"), (12, "l9"), (15, "r5")}
        logs = self.logs({
            7: ["1,0 1048576 M chain lead_pass to 9 value 3.0 nodes 9 work 9 ms 0.1 cycles 5 "
                "speed 2.0 margin 995 depth 2",
                "1,0 1048576 l 0 0 10 0 red",
                "16,0 1048576 M chain dribble to 7 value 1.0 nodes 9 work 9 ms 0.1 cycles 4 "
                "speed 0.8 margin 3 depth 1",
                "20,0 1048576 M chain hold to 7 value 1.0 nodes 1 work 1 ms 0.1"],
            9: ["10,0 1048576 M chain pass to 7 value 2.0 nodes 9 work 9 ms 0.1 cycles 4 "
                "speed 2.0 margin 995 depth 1",
                "12,0 1048576 M chain pass to 7 value 2.0 nodes 9 work 9 ms 0.1 cycles 3 "
                "speed 2.0 margin 995 depth 1",
                "13,0 4 M icpt self 0"]})
        with Log(frames(kicks)) as g:
            found = plans.plans(g, "l", logs)
        got = [(p.unum, p.cycle, p.kind, p.kicks, p.outcome, p.next_cycle) for p in found]
        self.assertEqual(got, [(7, 1, "lead_pass", 1, "receiver", 6),
                               (7, 16, "dribble", 0, "not_kicked", None),
                               (9, 10, "pass", 2, "opp", 15)])
        self.assertEqual(plans.lateness(found), [0])
        text = "\n".join(plans.report(found))
        self.assertIn("lead_pass      n     1  receiver 1.00", text)
        self.assertIn("median 0", text)

    def test_a_restart_before_the_next_touch_ends_the_plan_there(self):
        kicks = {(18, "l7"), (22, "l9")}
        logs = self.logs({7: ["17,0 1048576 M chain clear to 0 value 0.0 nodes 1 work 1 ms 0.1 "
                              "cycles 20 speed 2.7 margin 0 depth 1"]})
        with Log(frames(kicks)) as g:
            found = plans.plans(g, "l", logs)
        self.assertEqual([(p.kind, p.outcome) for p in found], [("clear", "restart")])

    def test_a_goal_soon_after_a_decision_is_counted_with_it_by_the_balls_third(self):
        # l7 clears at 1 with the ball in our third (x = -30); r5 takes it at 3 and they score
        # at 120, within FOLLOW_CYCLES of the clear; l9's pass at 130 (the ball at the centre
        # spot after the kick-off) has no goal after it. Played from the right, the same
        # ball is in their third.
        lines = frames({(2, "l7"), (3, "r5"), (131, "l9")}, last=199,
                       modes={120: "goal_r", 125: "play_on"},
                       ball=lambda c: (-30, 0, 0, 0) if c < 120 else (0, 0, 0, 0),
                       at={"l7": (-30, 0), "l9": (0, 0), "r5": (-28, 0)})
        logs = self.logs({
            7: ["1,0 1048576 M chain clear to 0 value 0.0 nodes 1 work 1 ms 0.1 cycles 20 "
                "speed 2.7 margin 0 depth 1"],
            9: ["130,0 1048576 M chain pass to 7 value 2.0 nodes 9 work 9 ms 0.1 cycles 4 "
                "speed 2.0 margin 995 depth 1"]})
        with Log(lines) as g:
            found = plans.plans(g, "l", logs)
            mirrored = plans.plans(g, "r", logs)
        self.assertEqual([(p.kind, p.third, p.outcome, p.goal) for p in found],
                         [("clear", "own", "opp", "against"), ("pass", "mid", "none", "")])
        self.assertEqual([(p.third, p.goal) for p in mirrored if p.kind == "clear"],
                         [("opp", "for")])
        text = "\n".join(plans.report(found))
        self.assertIn("own  clear         n     1  lost 1.00  goal against 1.000  goal for 0.000",
                      text)
        self.assertIn("mid  pass          n     1  lost 0.00  goal against 0.000", text)

    def test_shots_are_tabled_by_the_planned_margin_against_goals_soon_after(self):
        # l7 shoots at 1 with a margin of 1 and it is in at 12 (within SHOT_CYCLES); l9's shot at
        # 30 goes in only at 56, too late to count. After that l7 shoots at 60 with 3 (decided
        # again at 62 with 0: the same shot) and at 70 with -3 (pooled at <= -2), and nothing
        # follows; at 80 he decides a shot (4) but never kicks it: no shot.
        kicks = {(2, "l7"), (31, "l9"), (61, "l7"), (71, "l7")}
        lines = frames(kicks, last=99, modes={12: "goal_l", 13: "play_on", 56: "goal_l",
                                              57: "play_on"})
        shot = ("%d,0 1048576 M chain shoot to 0 value 90.0 nodes 9 work 9 ms 0.1 cycles 5 "
                "speed 3.0 margin %d depth 1")
        logs = self.logs({7: [shot % (1, 1), shot % (60, 3), shot % (62, 0), shot % (70, -3),
                              shot % (80, 4)],
                          9: [shot % (30, 2)]})
        with Log(lines) as g:
            found = plans.plans(g, "l", logs)
        self.assertEqual([(p.unum, p.cycle, p.margin, p.goal, p.goal_in) for p in found],
                         [(7, 1, 1, "for", 11), (7, 60, 3, "", None), (7, 70, -3, "", None),
                          (7, 80, 4, "", None), (9, 30, 2, "for", 26)])
        text = "\n".join(plans.report(found))
        self.assertIn("margin <=-2 n    1  scored    0  (0.00)", text)
        self.assertIn("margin 1    n    1  scored    1  (1.00)", text)
        self.assertIn("margin 2    n    1  scored    0  (0.00)", text)
        self.assertIn("margin >=3  n    1  scored    0  (0.00)", text)
        self.assertNotIn("margin 0 ", text)

    def test_the_command_wants_pairs_of_game_and_logs(self):
        from match import cli
        err = io.StringIO()
        with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as e:
            cli.main(["plans", "a.rcg", "logs", "b.rcg"])
        self.assertNotEqual(e.exception.code, 0)
        self.assertIn("pairs of a game log and its debug-log directory", err.getvalue())

    def test_no_debug_logs_is_a_clear_error(self):
        with self.assertRaises(LogError):
            plans.team_logs(self.dir.name, "ss2d")


if __name__ == "__main__":
    unittest.main()
