"""Game-log analysis (scripts/match/analysis.py) on hand-written logs whose touches, shots
and outcomes are known, and on a recorded game."""

import os
import tempfile
import unittest

from match import analysis
from match.logs import LogError

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def player(side, unum, x, y, kick=0, catch=0, tackle=0, goalie=False, vx=0.0, vy=0.0):
    state = "0x9" if goalie else "0x1"
    return ("((%s %d) 0 %s %g %g %g %g 0 0 (v h 120) (s 8000 1 1 130600) "
            "(c %d 0 0 %d 0 0 0 0 %d 0 0))" % (side, unum, state, x, y, vx, vy, kick, catch,
                                               tackle))


def show(cycle, ball, players):
    return "(show %d ((b) %g %g %g %g) %s)" % (cycle, *ball, " ".join(players))


class Log:
    """A text game log written to a temporary file."""

    def __init__(self, lines):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "game.rcg")
        with open(self.path, "w") as f:
            f.write("ULG6\n(team 1 ss2d helios 0 0)\n" + "\n".join(lines) + "\n")

    def __enter__(self):
        return analysis.read_game(self.path)

    def __exit__(self, *exc):
        self.dir.cleanup()


def scripted_game():
    """l9 shoots from (40, 0) at cycle 2 and scores (goal_l at 5); r2 tackles at cycle 7;
    l3 plays the ball back at 8; r9 shoots at 9 from (-40, 5) and the l goalie catches it at
    11; at 12 l3 kicks it wide of the post."""
    gk = player("l", 1, -50, 0, goalie=True)
    lines = ["(playmode 1 play_on)",
             show(1, (40, 0, 0, 0), [gk, player("l", 9, 39.5, 0), player("r", 2, 30, 5)]),
             show(2, (42.82, 0.28, 2.65, 0.26),
                  [gk, player("l", 9, 39.6, 0, kick=1), player("r", 2, 30, 5)]),
             show(3, (45.5, 0.5, 2.5, 0.25), [gk, player("l", 9, 40, 0, kick=1),
                                               player("r", 2, 30, 5)]),
             "(playmode 5 goal_l)",
             show(5, (0, 0, 0, 0), [gk, player("l", 9, -1, 0, kick=1), player("r", 2, 30, 5)]),
             "(playmode 6 play_on)",
             show(6, (-30, 5, 0, 0), [gk, player("l", 3, -29, 5, kick=0),
                                      player("r", 2, -30.5, 5), player("r", 9, -39, 5)]),
             show(7, (-30, 6, 0, 0.5), [gk, player("l", 3, -29, 5),
                                        player("r", 2, -30.5, 5, tackle=1),
                                        player("r", 9, -39, 5)]),
             show(8, (-39.5, 5, -1.0, 0), [gk, player("l", 3, -29, 5, kick=1),
                                           player("r", 2, -30.5, 5, tackle=1),
                                           player("r", 9, -39, 5)]),
             show(9, (-42.5, 4.6, -2.6, -0.4), [gk, player("l", 3, -29, 5, kick=1),
                                                player("r", 2, -30.5, 5, tackle=1),
                                                player("r", 9, -39, 5, kick=1)]),
             show(10, (-45, 4.2, -2.4, -0.38), [gk, player("l", 3, -29, 5, kick=1),
                                                player("r", 2, -30.5, 5, tackle=1),
                                                player("r", 9, -39, 5, kick=1)]),
             show(11, (-47.3, 3.8, 0, 0), [player("l", 1, -48, 3, catch=1, goalie=True),
                                           player("l", 3, -29, 5, kick=1),
                                           player("r", 2, -30.5, 5, tackle=1),
                                           player("r", 9, -39, 5, kick=1)]),
             show(12, (30, 10, 2.6, 0.4), [gk, player("l", 3, 28, 10, kick=2),
                                           player("r", 2, -30.5, 5, tackle=1),
                                           player("r", 9, -39, 5, kick=1)]),
             # Named after the side that infringed: a foul by r, a back pass by l, then a
             # drop ball.
             "(playmode 13 foul_charge_r)", "(playmode 14 free_kick_l)",
             "(playmode 20 back_pass_l)", "(playmode 21 indirect_free_kick_r)",
             "(playmode 30 drop_ball)",
             ]
    return lines


def turnover_goal_game():
    """l3 passes at cycle 2 from (-30, 5); r9 cuts it out 3.9 m on at 4 and shoots; goal_r at
    8. Before it, r scores straight from the kick-off spell (goal_r at 1 after r10's kick)."""
    gk = player("l", 1, -50, 0, goalie=True)
    return ["(playmode 0 play_on)",
            show(0, (-45, 0, 0, 0), [gk, player("r", 10, -44.5, 0), player("l", 3, -30.5, 5),
                                     player("r", 9, -36, 5)]),
            show(1, (-48, 0, -3, 0), [gk, player("r", 10, -44.5, 0, kick=1),
                                      player("l", 3, -30.5, 5), player("r", 9, -36, 5)]),
            "(playmode 1 goal_r)", "(playmode 2 play_on)",
            show(2, (-32, 5, -2, 0), [gk, player("l", 3, -30.5, 5, kick=1),
                                      player("r", 9, -36, 5, kick=0)]),
            show(3, (-33.9, 5, -1.88, 0), [gk, player("l", 3, -30.5, 5, kick=1),
                                           player("r", 9, -36, 5)]),
            show(4, (-36.5, 5, -2.6, 0), [gk, player("l", 3, -30.5, 5, kick=1),
                                          player("r", 9, -36, 5, kick=1)]),
            show(5, (-39, 5, -2.4, 0), [gk, player("l", 3, -30.5, 5, kick=1),
                                        player("r", 9, -36, 5, kick=1)]),
            "(playmode 8 goal_r)"]


class GoalOrigins(unittest.TestCase):
    def test_where_and_how_the_scorers_spell_began(self):
        with Log(turnover_goal_game()) as g:
            origins = analysis.goal_origins(g, "l")
            left = analysis.summary(g, "l")
            right = analysis.goal_origins(g, "r")
        self.assertEqual([(o.goal_cycle, o.start.unum, o.zone, o.how, o.cycles)
                          for o in origins],
                         [(1, 10, "own_third", "restart", 0),
                          (8, 9, "own_third", "pass", 4)])
        self.assertEqual(left["goals_against_won_own_third"], 2)
        self.assertEqual(right, [])  # l scored none


class TouchesAndShots(unittest.TestCase):
    def test_touches_come_from_the_counters(self):
        with Log(scripted_game()) as g:
            t = [(x.cycle, x.side, x.unum, x.kind) for x in analysis.touches(g)]
        self.assertEqual(t, [(2, "l", 9, "kick"), (7, "r", 2, "tackle"), (8, "l", 3, "kick"),
                             (9, "r", 9, "kick"), (11, "l", 1, "catch"), (12, "l", 3, "kick")])

    def test_shots_and_their_outcomes(self):
        with Log(scripted_game()) as g:
            s = analysis.shots(g)
        # l3's back pass at 8 is too slow (1.0) and the kick at 12 goes wide: 0.4 / 2.6 of
        # the 22.5 m to the line puts it at y = 13.5.
        self.assertEqual([(x.cycle, x.side, x.unum, x.outcome) for x in s],
                         [(2, "l", 9, "goal"), (9, "r", 9, "caught")])
        # From where the ball was kicked, and where it crosses the line: 0.26 / 2.65 of the
        # 9.68 m from (42.82, 0.28).
        self.assertEqual((s[0].x, s[0].y), (40.0, 0.0))
        self.assertAlmostEqual(s[0].y_at_line, 0.28 + 0.26 / 2.65 * 9.68, places=6)

    def test_the_goals_opening_angle_by_hand(self):
        # From the penalty spot, 11 m straight out: 2 atan(7.01 / 11).
        self.assertAlmostEqual(analysis.goal_angle("l", 41.5, 0.0), 65.02, places=2)
        self.assertAlmostEqual(analysis.goal_angle("r", -41.5, 0.0), 65.02, places=2)
        # From the byline 20 m wide, 1.5 m out: atan(27.01 / 1.5) - atan(12.99 / 1.5).
        self.assertAlmostEqual(analysis.goal_angle("l", 51.0, -20.0), 3.41, places=2)
        # The same spot seen by the other side, whose goal is 103.5 m away.
        self.assertLess(analysis.goal_angle("r", 51.0, -20.0), 8.0)

    def test_shots_by_the_goals_opening_angle(self):
        def shot(side, x, y, outcome):
            return analysis.Shot(1, side, 9, x, y, 2.7, 0.0, outcome)
        shots = [shot("l", 51.0, -20.0, "caught"), shot("l", 51.0, 20.0, "goal"),
                 shot("l", 36.0, 0.0, "goal"), shot("l", 30.0, 15.0, "saved"),
                 shot("r", -40.0, 0.0, "goal")]
        self.assertEqual(analysis.shots_by_angle(shots, "l"),
                         {"<10": (2, 1), "10-20": (0, 0), "20-35": (1, 0), "35+": (1, 1)})
        self.assertEqual(analysis.shots_by_angle(shots, "r")["35+"], (1, 1))
        with Log(scripted_game()) as g:
            by_l = analysis.shots_by_angle(analysis.shots(g), "l")
        self.assertEqual(by_l["35+"], (1, 1))  # l9's goal from (40, 0): 58.6 degrees

    def test_how_the_shooter_got_the_ball(self):
        def t(cycle, side, unum, x, y, kind="kick"):
            return analysis.Touch(cycle, side, unum, kind, x, y)

        def shot(cycle, side, unum, outcome="goal"):
            return analysis.Shot(cycle, side, unum, 40.0, 0.0, 2.7, 0.0, outcome)
        # l7 cuts it back from 4.5 m off their goal line, 15 m wide; l9 shoots on his first
        # touch, then on his second (a cycle to control it), then after three cycles with it.
        cut_back = [t(2, "l", 7, 48.0, -15.0), t(5, "l", 9, 40.0, 0.0)]
        self.assertEqual(analysis.shot_setup(shot(5, "l", 9), cut_back), "first-time, cut-back")
        controlled = cut_back + [t(7, "l", 9, 40.5, 0.0)]
        self.assertEqual(analysis.shot_setup(shot(7, "l", 9), controlled),
                         "first-time, cut-back")
        carried = cut_back + [t(8, "l", 9, 41.0, 0.0)]
        self.assertEqual(analysis.shot_setup(shot(8, "l", 9), carried), "pass, then on")
        # From 22 m out, or from by the goal line but in front of the goal: no cut-back.
        self.assertEqual(analysis.shot_setup(shot(5, "l", 9),
                                             [t(2, "l", 7, 30.0, -15.0), t(5, "l", 9, 40, 0)]),
                         "first-time, other pass")
        self.assertEqual(analysis.shot_setup(shot(5, "l", 9),
                                             [t(2, "l", 7, 48.0, -5.0), t(5, "l", 9, 40, 0)]),
                         "first-time, other pass")
        # The right side attacks x = -52.5.
        self.assertEqual(analysis.shot_setup(shot(5, "r", 9),
                                             [t(2, "r", 7, -48.0, 15.0), t(5, "r", 9, -40, 0)]),
                         "first-time, cut-back")
        # Won off them, a teammate's tackle, or nobody before him: his own ball.
        for before in (t(2, "r", 4, 39.0, 0.0), t(2, "l", 7, 48.0, -15.0, "tackle")):
            self.assertEqual(analysis.shot_setup(shot(5, "l", 9), [before, t(5, "l", 9, 40, 0)]),
                             "own ball")
        self.assertEqual(analysis.shot_setup(shot(5, "l", 9), [t(5, "l", 9, 40, 0)]), "own ball")
        # Counted by side, with the goals.
        shots = [shot(5, "l", 9), shot(5, "l", 9, "saved")]
        by = analysis.shots_by_setup(shots, cut_back, "l")
        self.assertEqual(by["first-time, cut-back"], (2, 1))
        self.assertEqual(sum(n for n, _ in by.values()), 2)
        self.assertEqual(sum(n for n, _ in analysis.shots_by_setup(shots, cut_back,
                                                                    "r").values()), 0)
        # The setups handed in (as analyze --shots has them) count the same.
        self.assertEqual(analysis.shots_by_setup(shots, cut_back, "l",
                                                 analysis.shot_setups(shots, cut_back)), by)
        self.assertEqual(analysis.shots_by_setup(shots, cut_back, "l",
                                                 ["pass, then on"] * 2)["pass, then on"], (2, 1))
        with Log(scripted_game()) as g:
            tl = analysis.touches(g)
            setups = [analysis.shot_setup(s, tl) for s in analysis.shots(g, tl)]
        # l9's shot is the first touch of the game; r9's follows l3's kick.
        self.assertEqual(setups, ["own ball", "own ball"])

    def test_a_defender_on_the_shots_path_blocks_it(self):
        def pl(x, y, goalie=False):
            return analysis.Player(x, y, 0.0, 0.0, 0.0, 8000.0, 0, 0, 0, goalie)
        # l9 shoots from (40, 0) at y = 3 on the line. In the frame before the kick r2 stands
        # 1 m off the path, r3 3 m off it, r4 on its line but behind the shooter, and the goalie
        # (r1) on it, who does not count.
        before = analysis.Frame(9, "play_on", (40.0, 0.0, 0.0, 0.0), {
            ("l", 9): pl(40.0, 0.0), ("r", 1): pl(51.0, 2.7, goalie=True),
            ("r", 2): pl(46.0, 2.4), ("r", 3): pl(46.0, 4.5), ("r", 4): pl(36.0, -1.0)})
        game = analysis.Game([before], [(0, "play_on")])
        blocked = analysis.Shot(10, "l", 9, 40.0, 0.0, 2.7, 3.0, "goal")
        self.assertEqual(analysis.shot_blockers(game, [blocked]), [1])
        # Without r2 the path is clear; a shot with no frame before it counts none.
        del before.players[("r", 2)]
        missed = analysis.Shot(10, "l", 9, 40.0, 0.0, 2.7, 3.0, "free_kick_r")
        orphan = analysis.Shot(30, "l", 9, 40.0, 0.0, 2.7, 3.0, "goal")
        self.assertEqual(analysis.shot_blockers(game, [missed, orphan]), [0, 0])
        # The right side shoots at x = -52.5: r's shot from (-40, 0) past l9 at (-46, 1).
        before.players[("l", 9)] = pl(-46.0, 1.0)
        theirs = analysis.Shot(10, "r", 9, -40.0, 0.0, 2.7, 2.0, "goal")
        self.assertEqual(analysis.shot_blockers(game, [theirs]), [1])
        by = analysis.shots_by_path([blocked, missed, theirs], [1, 0, 1], "l")
        self.assertEqual(by, {"clear": (1, 0), "blocked": (1, 1)})
        self.assertEqual(analysis.shots_by_path([blocked, theirs], [1, 1], "r")["blocked"], (1, 1))

    def test_summary_for_each_side(self):
        with Log(scripted_game()) as g:
            left = analysis.summary(g, "l")
            right = analysis.summary(g, "r")
        self.assertEqual((left["goals_for"], left["goals_against"]), (1, 0))
        self.assertEqual((left["shots_for"], left["shots_against"]), (1, 1))
        self.assertEqual((right["tackles"], left["opp_tackles"]), (1, 1))
        self.assertEqual(left["kicks"], 3)
        # play_on frames: 1, 2, 3, 6-12 (10); the ball in l's own third (x < -17.5) at 6-11.
        self.assertAlmostEqual(left["own_third"], 0.6)
        self.assertAlmostEqual(right["their_third"], 0.6)
        self.assertAlmostEqual(left["their_third"], 0.4)  # 1, 2, 3 and 12
        self.assertEqual((left["fouls"], left["back_passes"], left["kick_faults"]), (0, 1, 0))
        self.assertEqual((right["fouls"], right["back_passes"]), (1, 0))
        self.assertEqual((left["drop_balls"], right["drop_balls"]), (1, 1))

    def test_balls_lost_where_and_how(self):
        with Log(scripted_game()) as g:
            left = analysis.summary(g, "l")
            right = analysis.summary(g, "r")
        # l loses it at 2 (then the goal; r2 wins it at (-30, 5), in l's third) and at 8
        # (l3 at (-30, 6), r9 next cycle 9.5 m away: not contested).
        self.assertEqual((left["losses"], left["losses_own_third"], left["opp_wins_own_third"],
                          left["contested_losses"]), (2, 1, 2, 0))
        # r2's tackle at 7 is l3's the next cycle 1 m away: contested; r9's shot is caught.
        self.assertEqual((right["losses"], right["losses_own_third"],
                          right["opp_wins_own_third"], right["contested_losses"]), (2, 0, 0, 1))

    def test_how_each_ball_was_lost(self):
        with Log(scripted_game()) as g:
            left = analysis.turnovers(g, "l")
            right = analysis.turnovers(g, "r")
            # l9's shot at 2 and r2's touch at 7 have the goal and a kick-off between: no kind.
            # l3's kick at 8 (1 m/cycle) went 9.5 m to r9: too far for a dribble, a pass.
            self.assertEqual([analysis.loss_kind(g, t) for t in left], [None, "pass"])
            # r2's tackle is l3's at once; r9's shot (2.6 m/cycle) is caught 5.6 m on.
            self.assertEqual([analysis.loss_kind(g, t) for t in right], ["contested", "pass"])
            row = analysis.summary(g, "l")
        self.assertEqual((row["losses_tackled"], row["losses_long"], row["losses_dribble"],
                          row["losses_pass"]), (0, 0, 0, 1))

    def test_a_clear_and_a_dribble_lost(self):
        # l4 clears at 2 (2.6 m/cycle), r7 gets it 30 m on at 14; l4 then takes the ball
        # back, pushes it at 16 (0.9 m/cycle) and r7 takes it 3 cycles later, 2.4 m on.
        lines = ["(playmode 1 play_on)",
                 show(1, (-30, 0, 0, 0), [player("l", 4, -30.5, 0), player("r", 7, 0, 0)]),
                 show(2, (-27.4, 0, 2.6, 0), [player("l", 4, -30.5, 0, kick=1),
                                              player("r", 7, 0, 0)]),
                 show(13, (0, 0, 0.5, 0), [player("l", 4, -10, 0, kick=1),
                                           player("r", 7, 0.5, 0)]),
                 show(14, (-1, 0, -1, 0), [player("l", 4, -10, 0, kick=1),
                                           player("r", 7, 0.5, 0, kick=1)]),
                 show(15, (-5, 0, 0, 0), [player("l", 4, -5.5, 0, kick=1),
                                          player("r", 7, -1, 0, kick=1)]),
                 show(16, (-4.1, 0, 0.9, 0), [player("l", 4, -5.5, 0, kick=2),
                                              player("r", 7, -1, 0, kick=1)]),
                 show(17, (-3.25, 0, 0.85, 0), [player("l", 4, -4.8, 0, kick=2),
                                                player("r", 7, -1.5, 0, kick=1)]),
                 show(18, (-2.6, 0, 0.8, 0), [player("l", 4, -4.0, 0, kick=2),
                                              player("r", 7, -2.0, 0, kick=1)]),
                 show(19, (-3.5, 0, -0.9, 0), [player("l", 4, -3.4, 0, kick=2),
                                               player("r", 7, -2.2, 0, kick=2)])]
        with Log(lines) as g:
            row = analysis.summary(g, "l")
        self.assertEqual((row["losses"], row["losses_long"], row["losses_dribble"],
                          row["losses_pass"], row["contested_losses"]), (2, 1, 1, 0, 0))

    def test_passes_completed_lost_and_forward(self):
        # l4 passes forward at 2 (2.0 m/cycle) and l7 takes it at 8 (his stop, touched next by
        # himself, is no pass); l7 passes square at 9 (1.5 m/cycle, straight across) and r5 cuts
        # it out at 12; at 13 r5 pushes the ball on (no pass of l's).
        def frame(c, ball, k4, k7, k5):
            return show(c, ball, [player("l", 4, -20, 0, kick=k4), player("l", 7, -8, 0, kick=k7),
                                  player("r", 5, -8, 6, kick=k5)])
        lines = ["(playmode 1 play_on)",
                 frame(1, (-19.5, 0, 0, 0), 0, 0, 0),
                 frame(2, (-17.5, 0, 2.0, 0), 1, 0, 0),
                 frame(8, (-8.5, 0, 0.2, 0), 1, 1, 0),
                 frame(9, (-8.5, 1.5, 0, 1.5), 1, 2, 0),
                 frame(12, (-8.2, 5.5, 0, 0.3), 1, 2, 1),
                 frame(13, (-7.0, 6.0, 1.0, 0), 1, 2, 2)]
        with Log(lines) as g:
            ps = analysis.passes(g, "l")
            theirs = analysis.passes(g, "r")
            row = analysis.summary(g, "l")
        self.assertEqual([(p.kick.unum, p.next.unum, p.completed, p.forward) for p in ps],
                         [(4, 7, True, True), (7, 5, False, False)])
        self.assertEqual(theirs, [])  # r5's push at 13 has no next touch
        self.assertEqual((row["passes"], row["passes_completed"], row["passes_forward"],
                          row["passes_forward_completed"]), (2, 1, 1, 1))

    def test_possessions_by_where_they_start_and_carry_speed(self):
        # l5 twice at (-40, 0) and (-36, 0), l7 at (-10, 0): out of l's third. r2 at (-5, 0).
        # l8 twice at (0, 0) and (3, 0), l9 at (20, 0): from midfield into r's third. r3. l4 at
        # (-30, 0), r2; l7 at (-5, 0), r3: neither got anywhere. Each touch is where the ball
        # was in the frame before it.
        order = ["l5", "l7", "l8", "l9", "l4", "r2", "r3"]
        touched = [(2, "l5", -40), (6, "l5", -36), (10, "l7", -10), (14, "r2", -5),
                   (18, "l8", 0), (20, "l8", 3), (24, "l9", 20), (28, "r3", 25),
                   (32, "l4", -30), (36, "r2", -28), (40, "l7", -5), (44, "r3", -3)]
        counts = {k: 0 for k in order}
        lines = ["(playmode 1 play_on)"]
        for cycle, who, x in touched:
            lines.append(show(cycle - 1, (x, 0, 0, 0),
                              [player(k[0], int(k[1:]), x, 0, kick=counts[k]) for k in order]))
            counts[who] += 1
            lines.append(show(cycle, (x + 1, 0, 0, 0),
                              [player(k[0], int(k[1:]), x, 0, kick=counts[k]) for k in order]))
        with Log(lines) as g:
            row = analysis.summary(g, "l")
            carry = analysis.carry_speed(g, "l")
        self.assertEqual(row["possessions"], 4)
        self.assertAlmostEqual(row["poss_own_out"], 1 / 2)
        self.assertAlmostEqual(row["poss_mid_to_their_third"], 1 / 2)
        # l5's run: 4 m in 4 cycles; l8's: 3 m in 2; the single touches are no runs.
        self.assertAlmostEqual(carry, 7 / 6)
        self.assertAlmostEqual(row["carry_speed"], carry)

    def test_pushes_in_midfield(self):
        # l8 kicks at (0, 0) and touches it next at (3, 0): a push forward; at (3.5, 0) two
        # cycles on: a short touch; at (3.5, 3): a push across. Then a kick a cycle before his
        # next touch (one kick sequence), and l5's push in our third: neither counts. r2's
        # touch ends l8's run.
        order = ["l8", "l5", "r2"]
        touched = [(2, "l8", 0, 0), (6, "l8", 3, 0), (8, "l8", 3.5, 0), (12, "l8", 3.5, 3),
                   (13, "l8", 3.5, 3.5), (16, "r2", 8, 3.5), (20, "l5", -40, 0),
                   (24, "l5", -36, 0), (30, "r2", -30, 0)]
        counts = {k: 0 for k in order}
        lines = ["(playmode 1 play_on)"]
        for cycle, who, x, y in touched:
            lines.append(show(cycle - 1, (x, y, 0, 0),
                              [player(k[0], int(k[1:]), x, y, kick=counts[k]) for k in order]))
            counts[who] += 1
            lines.append(show(cycle, (x + 1, y, 0, 0),
                              [player(k[0], int(k[1:]), x, y, kick=counts[k]) for k in order]))
        with Log(lines) as g:
            got = analysis.pushes(g, "l")
            row = analysis.summary(g, "l")
            theirs = analysis.pushes(g, "r")
        self.assertEqual((got.on, got.forward, got.short), (2, 1, 1))
        self.assertEqual((row["pushes_mid"], row["pushes_mid_forward"],
                          row["short_touches_mid"]), (2, 0.5, 1))
        self.assertEqual((theirs.on, theirs.forward, theirs.short), (0, 0, 0))

    def test_possessions_and_depth(self):
        with Log(scripted_game()) as g:
            left = analysis.summary(g, "l")
            right = analysis.summary(g, "r")
            spells = analysis.possessions(g, "l")
        # l: l9 at 2 (from x = 40, their third), l3 at 8, then the goalie's catch and l3's
        # kick from beside him (both at the ball's x before them, -45 and -47.3).
        self.assertEqual([[t.cycle for t in r] for r in spells], [[2], [8], [11, 12]])
        self.assertEqual(left["possessions"], 3)
        self.assertAlmostEqual(left["poss_to_their_third"], 1 / 3)
        # r: r2's tackle at (-30, 5) and r9's shot from (-39.5, 5), both in l's third.
        self.assertEqual((right["possessions"], right["poss_to_their_third"]), (2, 1.0))
        # Field players' mean x, toward the opponent goal, by who touched last (goalies out;
        # nothing before the first touch, nothing outside play_on). l with the ball at 2, 3,
        # 6, 8, 11, 12: 39.6, 40, -29 (three times), 28; without it at 7, 9, 10: -29.
        self.assertAlmostEqual(left["depth_with_ball"], (39.6 + 40 - 3 * 29 + 28) / 6)
        self.assertAlmostEqual(left["depth_without_ball"], -29.0)
        # r (x negated): r2 alone at -30 in frames 2 and 3, then r2 and r9 at 30.5 and 39.
        self.assertAlmostEqual(right["depth_with_ball"], 34.75)
        self.assertAlmostEqual(right["depth_without_ball"], (-60.0 + 4 * 34.75) / 6)

    def test_a_kick_by_both_in_one_cycle_is_lost_by_the_side_that_had_the_ball(self):
        # l5 has the ball (kick at 2); at 3 r7 and l5 kick together (r7 listed first); r7
        # kicks again at 4: l lost it once, contested; r never had it to lose.
        def frame(c, lk, rk):
            return show(c, (0.0, 0.0, 0.0, 0.0),
                        [player("r", 7, 0.5, 0.5, kick=rk), player("l", 5, -0.5, 0, kick=lk)])
        lines = ["(playmode 1 play_on)", frame(1, 0, 0), frame(2, 1, 0), frame(3, 2, 1),
                 frame(4, 2, 2)]
        with Log(lines) as g:
            lost = analysis.turnovers(g, "l")
            self.assertEqual([(a.cycle, b.cycle, c) for a, b, c in lost], [(3, 3, True)])
            self.assertEqual(analysis.turnovers(g, "r"), [])

    def test_depth_in_a_cycle_both_kicked_counts_for_the_side_that_took_the_ball(self):
        # As above, with l5 stepping back 1 m a frame (x = -1 - c): l has the ball in frame 2
        # only; from the shared kick at 3 it is r's (listed first, r7 would otherwise leave
        # frame 3 to l).
        def frame(c, lk, rk):
            return show(c, (0.0, 0.0, 0.0, 0.0),
                        [player("r", 7, 0.5, 0.5, kick=rk), player("l", 5, -1.0 - c, 0, kick=lk)])
        lines = ["(playmode 1 play_on)", frame(1, 0, 0), frame(2, 1, 0), frame(3, 2, 1),
                 frame(4, 2, 2)]
        with Log(lines) as g:
            self.assertEqual(analysis.team_depth(g, "l"), (-3.0, (-4.0 - 5.0) / 2))

    def test_team_names_give_the_side(self):
        with Log(scripted_game()) as g:
            self.assertEqual(analysis.side_of_team(g, "helios"), "r")
            with self.assertRaises(LogError):
                analysis.side_of_team(g, "nobody")


class Calibration(unittest.TestCase):
    """The "whose ball" estimates of the players' debug logs against the next touch."""

    LOG = ["6,0 4 M icpt self 7 mate 3@2/pc0 opp 11@4/pc3 bvel 0.0 0.0 bpc 0 bvc 0",
           "6,0 8 M position -20.0 3.0 power 45.0",
           "6,1 4 M icpt self 1 mate - opp 2@9/pc0 bvel 0 0 bpc 0 bvc 0",  # stopped time
           "1,0 4 M icpt self 3 mate - opp 9@6/pc0 bvel 0 0 bpc 0 bvc 0",
           "3,0 4 M icpt self 5 mate 2@9/pc1 opp - bvel 0 0 bpc 0 bvc 0",
           "5,0 4 M icpt self 1 mate - opp 2@3/pc0 bvel 0 0 bpc 0 bvc 0",  # goal_l
           "7,0 4 M icpt self 0 mate 3@4/pc0 opp 2@2/pc0 bvel 0 0 bpc 0 bvc 0",  # at the ball
           "8,0 4 M icpt self 6 mate 3@2/pc0 opp 9@1/pc0 bvel 0 0 bpc 0 bvc 0",
           "12,0 4 M icpt self 1 mate - opp - bvel 0 0 bpc 0 bvc 0"]  # no touch after it

    def test_the_estimates_are_read_from_the_world_lines(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "ss2d-3.log")
            with open(path, "w") as f:
                f.write("\n".join(self.LOG) + "\n")
            got = analysis.read_judgments(path)
        self.assertEqual(got, [(6, 2, 4), (1, 3, 6), (3, 5, analysis.NOBODY), (5, 1, 3),
                               (7, 0, 2), (8, 2, 1), (12, 1, analysis.NOBODY)])

    def test_each_estimate_counts_for_the_side_of_the_next_touch(self):
        judgments = [(6, 2, 4), (1, 3, 6), (3, 5, analysis.NOBODY), (5, 1, 3), (7, 0, 2),
                     (8, 2, 1), (12, 1, analysis.NOBODY)]
        with Log(scripted_game()) as g:
            table = analysis.calibration(g, "l", judgments)
        # Cycle 6, ball at x = -30: two cycles ahead, and r2 tackled at 7.
        self.assertEqual(table[("own", 2)], [0, 1])
        # Cycle 1 in their third: l9 kicked next.
        self.assertEqual(table[("opp", 3)], [1, 0])
        # Nobody of theirs in sight: the lead is clamped; r2 touched next all the same.
        self.assertEqual(table[("opp", 9)], [0, 1])
        # Cycle 8: r9 a cycle ahead, and he kicked at 9.
        self.assertEqual(table[("own", -1)], [0, 1])
        # Cycle 5 (goal_l), cycle 7 (ours at the ball) and cycle 12 (no touch after it) count
        # for nothing.
        self.assertEqual(sum(sum(v) for v in table.values()), 4)
        # From r's side the same touches count the other way round.
        with Log(scripted_game()) as g:
            self.assertEqual(analysis.calibration(g, "r", [(6, 4, 2)])[("opp", -2)], [1, 0])


class BadInput(unittest.TestCase):
    def test_a_log_without_frames_is_an_error(self):
        with self.assertRaises(LogError):
            with Log(["(playmode 1 play_on)"]):
                pass

    def test_a_broken_show_line_names_its_line(self):
        with self.assertRaises(LogError) as e:
            with Log(["(show 1 nothing here)"]):
                pass
        self.assertIn(":3:", str(e.exception))


class RecordedGame(unittest.TestCase):
    def test_a_real_game_reads_whole(self):
        g = analysis.read_game(os.path.join(DATA, "real_l_0-0.rcg.gz"))
        self.assertEqual(g.teams, ("ss2d", "OPP"))
        self.assertTrue(all(len(f.players) == 22 for f in g.frames))
        s = analysis.summary(g, "l")
        self.assertEqual((s["goals_for"], s["goals_against"]), (0, 0))
        self.assertGreater(s["kicks"], 0)

    def test_snapshot_writes_a_png(self):
        g = analysis.read_game(os.path.join(DATA, "real_l_0-0.rcg.gz"))
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "s.png")
            analysis.snapshot(g, [g.frames[0].cycle, g.frames[-1].cycle], out)
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with self.assertRaises(LogError):
                analysis.snapshot(g, [99999], out)


if __name__ == "__main__":
    unittest.main()
