"""Turns a parsed game log into a result seen from our team's side.

Result rules: the score after normal and extra time decides; when it is level and a penalty
shoot-out was played, the shoot-out decides (its winner from the referee, which also covers a
coin toss when the shoot-out itself ended level); otherwise the game is a draw.
end_reason for a completed game: full_time, extra_time, penalties, or no_opponent (the referee
stopped the game with a team missing).
"""

from dataclasses import asdict, dataclass
from typing import Optional

from .logs import GameLog, RefereeLog

WIN, DRAW, LOSS, FAILED = "W", "D", "L", "failed"


@dataclass
class Outcome:
    our_score: int
    their_score: int
    pen_our: Optional[int]
    pen_their: Optional[int]
    result: str  # W, D or L (the caller turns faulted games into "failed")
    end_reason: str
    our_name: Optional[str]
    their_name: Optional[str]
    cycles: int

    def to_dict(self) -> dict:
        return asdict(self)


def end_reason(log: GameLog, ref: Optional[RefereeLog]) -> str:
    if not log.complete:
        return "incomplete"
    if ref is not None and ref.has("time_up_without_a_team"):
        return "no_opponent"
    if log.had_penalties or (ref is not None and ref.penalty_winner() is not None):
        return "penalties"
    if ref is not None:
        return "extra_time" if ref.has("time_extended") else "full_time"
    normal = log.normal_time_cycles()
    if normal is not None and log.last_cycle > normal:
        return "extra_time"
    return "full_time"


def outcome(log: GameLog, ref: Optional[RefereeLog], our_side: str) -> Outcome:
    """our_side is 'l' or 'r', the side our team played on."""
    if our_side not in ("l", "r"):
        raise ValueError("our_side must be 'l' or 'r', not %r" % our_side)
    left = our_side == "l"
    ours, theirs = (log.score_l, log.score_r) if left else (log.score_r, log.score_l)
    pl, pr = log.pen_score_l, log.pen_score_r
    pen_our, pen_their = (pl, pr) if left else (pr, pl)
    if ours > theirs:
        res = WIN
    elif ours < theirs:
        res = LOSS
    else:
        res = DRAW
        winner = ref.penalty_winner() if ref is not None else None
        if winner in ("l", "r"):
            res = WIN if winner == our_side else LOSS
        elif winner is None and pen_our is not None and pen_their is not None:
            # No .rcl: the shoot-out score alone decides.
            if pen_our != pen_their:
                res = WIN if pen_our > pen_their else LOSS
    return Outcome(our_score=ours, their_score=theirs, pen_our=pen_our, pen_their=pen_their,
                   result=res, end_reason=end_reason(log, ref),
                   our_name=log.team_l if left else log.team_r,
                   their_name=log.team_r if left else log.team_l, cycles=log.last_cycle)
