#include "protocol/parser.h"

#include <string>
#include <utility>

#include "protocol/markers.h"
#include "protocol/sexp.h"

namespace ss2d {
namespace {

using sexp::Lexer;
using sexp::Tok;
using sexp::Token;

bool isSpaceOrNul(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpaceOrNul(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpaceOrNul(s.back())) s.remove_suffix(1);
    return s;
}

Card cardFromAtom(std::string_view a) {
    if (a == "yellow") return Card::Yellow;
    if (a == "red") return Card::Red;
    return Card::None;
}

// Common machinery: a lexer over the trimmed message plus error bookkeeping.
// Every read* helper returns false after recording the first error.
class Reader {
  public:
    explicit Reader(std::string_view text) : lex_(text), text_(text) {}

    std::string_view text() const { return text_; }
    Lexer& lex() { return lex_; }
    ParseError& error() { return err_; }

    bool fail(std::string reason, std::size_t offset) {
        if (err_.reason.empty()) {
            err_.reason = std::move(reason);
            err_.offset = offset;
        }
        return false;
    }
    bool failTok(const Token& t, const char* what) {
        if (t.kind == Tok::Error) return fail(lex_.errorReason(), t.offset);
        if (t.kind == Tok::End) return fail(std::string("truncated: expected ") + what, t.offset);
        return fail(std::string("expected ") + what, t.offset);
    }

    bool expect(Tok kind, const char* what) {
        const Token t = lex_.next();
        if (t.kind != kind) return failTok(t, what);
        return true;
    }
    bool atom(std::string_view& out, const char* what) {
        const Token t = lex_.next();
        if (t.kind != Tok::Atom) return failTok(t, what);
        out = t.text;
        return true;
    }
    bool number(double& out, const char* what) {
        const Token t = lex_.next();
        if (t.kind != Tok::Atom) return failTok(t, what);
        if (!sexp::toDouble(t.text, out))
            return fail(std::string("bad number for ") + what + ": '" + std::string(t.text) + "'",
                        t.offset);
        return true;
    }
    bool integer(int& out, const char* what) {
        const Token t = lex_.next();
        if (t.kind != Tok::Atom) return failTok(t, what);
        if (!sexp::toInt(t.text, out))
            return fail(std::string("bad integer for ") + what + ": '" + std::string(t.text) + "'",
                        t.offset);
        return true;
    }
    // Skip whatever is left of the current list (future fields), including its ')'.
    bool closeList() {
        if (!lex_.skipRest()) return fail(lex_.errorReason(), lex_.offset());
        return true;
    }
    // After the message's final ')': only whitespace may follow.
    bool finish() {
        const Token t = lex_.next();
        if (t.kind != Tok::End) return fail("trailing data after message", t.offset);
        return true;
    }
    // Raw text from offset `from` to the message's final ')' (exclusive), trimmed.
    // Validates that the rest is balanced so truncation is still detected.
    bool rawRest(std::string_view& out) {
        const std::size_t from = lex_.offset();
        if (!closeList()) return false;
        const std::size_t close = lex_.offset() - 1;  // the ')' just consumed
        out = trim(text_.substr(from, close - from));
        return true;
    }
    // Raw text of one element (atom, string contents, or whole list with parens).
    bool rawElement(std::string_view& out, bool& was_rparen) {
        was_rparen = false;
        const Token t = lex_.next();
        switch (t.kind) {
            case Tok::Atom:
            case Tok::String:
                out = t.text;
                return true;
            case Tok::LParen:
                if (!closeList()) return false;
                out = text_.substr(t.offset, lex_.offset() - t.offset);
                return true;
            case Tok::RParen:
                was_rparen = true;
                return true;
            default:
                return failTok(t, "element");
        }
    }

  private:
    Lexer lex_;
    std::string_view text_;
    ParseError err_;
};

// Up to kMaxVals numbers followed by single-letter state flags, until ')'.
struct ObjectValues {
    static constexpr int kMaxVals = 10;
    double v[kMaxVals] = {};
    int n = 0;
    bool t = false, k = false, f = false;
    Card card = Card::None;
};

bool readObjectValues(Reader& r, ObjectValues& out) {
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) return true;
        if (t.kind == Tok::Atom) {
            double d = 0.0;
            if (sexp::toDouble(t.text, d)) {
                if (out.n < ObjectValues::kMaxVals) out.v[out.n] = d;
                ++out.n;
                continue;
            }
            if (t.text == "t") {
                out.t = true;
            } else if (t.text == "k") {
                out.k = true;
            } else if (t.text == "f") {
                out.f = true;
            } else if (t.text == "y") {
                out.card = Card::Yellow;
            } else if (t.text == "r") {
                out.card = Card::Red;
            } else {
                return r.fail("unexpected value '" + std::string(t.text) + "' in object", t.offset);
            }
            continue;
        }
        if (t.kind == Tok::LParen) {
            // Future sub-field inside an object: skip it.
            if (!r.closeList()) return false;
            continue;
        }
        return r.failTok(t, "object value or ')'");
    }
}

// ---------------------------------------------------------------------------
// Parameter messages: (server_param (name value)...)

bool readParams(Reader& r, ParamValues& out) {
    out.reserve(64);
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) return true;
        if (t.kind != Tok::LParen) return r.failTok(t, "'(' of a parameter");
        std::string_view name;
        if (!r.atom(name, "parameter name")) return false;
        const Token v = r.lex().next();
        if (v.kind == Tok::RParen) {
            out.emplace_back(std::string(name), std::string());
            continue;
        }
        if (v.kind != Tok::Atom && v.kind != Tok::String) return r.failTok(v, "parameter value");
        out.emplace_back(std::string(name), std::string(v.text));
        if (!r.closeList()) return false;
    }
}

// ---------------------------------------------------------------------------
// Arm block shared by sense_body and fullstate: (arm (movable n) (expires n) ...)

bool readArm(Reader& r, ArmState& arm) {
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) return true;
        if (t.kind != Tok::LParen) return r.failTok(t, "arm field");
        std::string_view name;
        if (!r.atom(name, "arm field name")) return false;
        if (name == "movable") {
            if (!r.integer(arm.movable, "arm movable")) return false;
        } else if (name == "expires") {
            if (!r.integer(arm.expires, "arm expires")) return false;
        } else if (name == "target") {
            if (!r.number(arm.target_dist, "arm target dist") ||
                !r.number(arm.target_dir, "arm target dir"))
                return false;
        } else if (name == "count") {
            if (!r.integer(arm.count, "arm count")) return false;
        }
        if (!r.closeList()) return false;
    }
}

// ---------------------------------------------------------------------------
// sense_body

bool readViewMode(Reader& r, ViewQuality& q, ViewWidth& w) {
    std::string_view qs, ws;
    if (!r.atom(qs, "view quality") || !r.atom(ws, "view width")) return false;
    if (qs == "high") {
        q = ViewQuality::High;
    } else if (qs == "low") {
        q = ViewQuality::Low;
    } else {
        return r.fail("unknown view quality '" + std::string(qs) + "'", r.lex().offset());
    }
    if (ws == "narrow") {
        w = ViewWidth::Narrow;
    } else if (ws == "normal") {
        w = ViewWidth::Normal;
    } else if (ws == "wide") {
        w = ViewWidth::Wide;
    } else {
        return r.fail("unknown view width '" + std::string(ws) + "'", r.lex().offset());
    }
    return true;
}

bool parseSenseBody(Reader& r, SenseBodyMessage& m) {
    if (!r.integer(m.time, "sense_body time")) return false;
    bool seen_view = false, seen_stamina = false, seen_speed = false, seen_head = false;
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) break;
        if (t.kind != Tok::LParen) return r.failTok(t, "sense_body field");
        std::string_view name;
        if (!r.atom(name, "sense_body field name")) return false;
        bool closed = false;  // set when a handler consumed the field's ')'
        if (name == "view_mode") {
            if (!readViewMode(r, m.view_quality, m.view_width)) return false;
            seen_view = true;
        } else if (name == "stamina") {
            if (!r.number(m.stamina, "stamina") || !r.number(m.effort, "effort")) return false;
            const Token c = r.lex().peek();
            if (c.kind == Tok::Atom) {
                double cap = 0.0;
                if (!r.number(cap, "stamina capacity")) return false;
                m.capacity = cap;
            }
            seen_stamina = true;
        } else if (name == "speed") {
            if (!r.number(m.speed_amount, "speed amount")) return false;
            if (r.lex().peek().kind == Tok::Atom && !r.number(m.speed_dir, "speed dir"))
                return false;
            seen_speed = true;
        } else if (name == "head_angle") {
            if (!r.number(m.head_angle, "head_angle")) return false;
            seen_head = true;
        } else if (name == "kick") {
            if (!r.integer(m.kick_count, "kick count")) return false;
        } else if (name == "dash") {
            if (!r.integer(m.dash_count, "dash count")) return false;
        } else if (name == "turn") {
            if (!r.integer(m.turn_count, "turn count")) return false;
        } else if (name == "say") {
            if (!r.integer(m.say_count, "say count")) return false;
        } else if (name == "turn_neck") {
            if (!r.integer(m.turn_neck_count, "turn_neck count")) return false;
        } else if (name == "catch") {
            if (!r.integer(m.catch_count, "catch count")) return false;
        } else if (name == "move") {
            if (!r.integer(m.move_count, "move count")) return false;
        } else if (name == "change_view") {
            if (!r.integer(m.change_view_count, "change_view count")) return false;
        } else if (name == "change_focus") {
            int c = 0;
            if (!r.integer(c, "change_focus count")) return false;
            m.change_focus_count = c;
        } else if (name == "arm") {
            if (!readArm(r, m.arm)) return false;
            closed = true;
        } else if (name == "focus") {
            while (true) {
                const Token f = r.lex().next();
                if (f.kind == Tok::RParen) break;
                if (f.kind != Tok::LParen) return r.failTok(f, "focus field");
                std::string_view fname;
                if (!r.atom(fname, "focus field name")) return false;
                if (fname == "target") {
                    std::string_view who;
                    if (!r.atom(who, "focus target")) return false;
                    if (who == "none") {
                        m.focus_side = Side::Neutral;
                        m.focus_unum = 0;
                    } else if (who == "l" || who == "r") {
                        m.focus_side = sideFromChar(who[0]);
                        if (!r.integer(m.focus_unum, "focus target unum")) return false;
                    } else {
                        return r.fail("unknown focus target '" + std::string(who) + "'",
                                      r.lex().offset());
                    }
                } else if (fname == "count") {
                    if (!r.integer(m.focus_count, "focus count")) return false;
                }
                if (!r.closeList()) return false;
            }
            closed = true;
        } else if (name == "tackle") {
            while (true) {
                const Token f = r.lex().next();
                if (f.kind == Tok::RParen) break;
                if (f.kind != Tok::LParen) return r.failTok(f, "tackle field");
                std::string_view fname;
                if (!r.atom(fname, "tackle field name")) return false;
                if (fname == "expires") {
                    if (!r.integer(m.tackle_expires, "tackle expires")) return false;
                } else if (fname == "count") {
                    if (!r.integer(m.tackle_count, "tackle count")) return false;
                }
                if (!r.closeList()) return false;
            }
            closed = true;
        } else if (name == "collision") {
            while (true) {
                const Token f = r.lex().next();
                if (f.kind == Tok::RParen) break;
                if (f.kind == Tok::Atom) continue;  // "none"
                if (f.kind != Tok::LParen) return r.failTok(f, "collision item");
                std::string_view what;
                if (!r.atom(what, "collision item")) return false;
                if (what == "ball") m.collision_ball = true;
                if (what == "player") m.collision_player = true;
                if (what == "post") m.collision_post = true;
                if (!r.closeList()) return false;
            }
            closed = true;
        } else if (name == "foul") {
            while (true) {
                const Token f = r.lex().next();
                if (f.kind == Tok::RParen) break;
                if (f.kind != Tok::LParen) return r.failTok(f, "foul field");
                std::string_view fname;
                if (!r.atom(fname, "foul field name")) return false;
                if (fname == "charged") {
                    if (!r.integer(m.foul_charged, "foul charged")) return false;
                } else if (fname == "card") {
                    std::string_view c;
                    if (!r.atom(c, "card")) return false;
                    m.card = cardFromAtom(c);
                }
                if (!r.closeList()) return false;
            }
            closed = true;
        } else if (name == "focus_point") {
            double d = 0.0, a = 0.0;
            if (!r.number(d, "focus_point dist") || !r.number(a, "focus_point dir")) return false;
            m.focus_dist = d;
            m.focus_dir = a;
        }
        if (!closed && !r.closeList()) return false;
    }
    if (!seen_view || !seen_stamina || !seen_speed || !seen_head)
        return r.fail("sense_body lacks view_mode/stamina/speed/head_angle", 0);
    return true;
}

// ---------------------------------------------------------------------------
// see (player)

bool parseSee(Reader& r, SeeMessage& m) {
    if (!r.integer(m.time, "see time")) return false;
    m.flags.reserve(24);
    m.players.reserve(12);
    while (true) {
        Token t = r.lex().next();
        if (t.kind == Tok::RParen) return true;
        if (t.kind != Tok::LParen) return r.failTok(t, "'(' of a seen object");
        if (!r.expect(Tok::LParen, "'(' of an object name")) return false;
        std::string_view kind;
        const Token k = r.lex().next();
        if (k.kind != Tok::Atom) return r.failTok(k, "object kind");
        kind = k.text;
        if (kind == "f" || kind == "g" || kind == "F" || kind == "G") {
            SeenFlag fl;
            fl.is_goal = kind[0] == 'g' || kind[0] == 'G';
            fl.behind = kind[0] == 'F' || kind[0] == 'G';
            std::size_t end = k.offset + k.text.size();
            while (true) {
                const Token p = r.lex().next();
                if (p.kind == Tok::RParen) break;
                if (p.kind != Tok::Atom) return r.failTok(p, "flag name part");
                end = p.offset + p.text.size();
            }
            const std::string_view name = r.text().substr(k.offset, end - k.offset);
            fl.name.assign(name.data(), name.size());
            if (!fl.behind) fl.id = markerIndex(name);
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n == 1) {
                fl.has_dist = false;
                fl.dir = v.v[0];
            } else if (v.n >= 2) {
                fl.dist = v.v[0];
                fl.dir = v.v[1];
                if (v.n >= 4) {
                    fl.dist_change = v.v[2];
                    fl.dir_change = v.v[3];
                }
            } else {
                return r.fail("seen flag without values", r.lex().offset());
            }
            m.flags.push_back(std::move(fl));
        } else if (kind == "l") {
            SeenLine ln;
            std::string_view which;
            if (!r.atom(which, "line side")) return false;
            ln.which = which.empty() ? '?' : which[0];
            if (!r.closeList()) return false;
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n == 1) {
                ln.has_dist = false;
                ln.dir = v.v[0];
            } else if (v.n >= 2) {
                ln.dist = v.v[0];
                ln.dir = v.v[1];
                if (v.n >= 4) {
                    ln.dist_change = v.v[2];
                    ln.dir_change = v.v[3];
                }
            } else {
                return r.fail("seen line without values", r.lex().offset());
            }
            m.lines.push_back(ln);
        } else if (kind == "b" || kind == "B") {
            SeenBall b;
            b.behind = kind[0] == 'B';
            if (!r.closeList()) return false;
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n == 1) {
                b.has_dist = false;
                b.dir = v.v[0];
            } else if (v.n >= 2) {
                b.dist = v.v[0];
                b.dir = v.v[1];
                if (v.n >= 4) {
                    b.dist_change = v.v[2];
                    b.dir_change = v.v[3];
                }
            } else {
                return r.fail("seen ball without values", r.lex().offset());
            }
            m.ball = b;
        } else if (kind == "p" || kind == "P") {
            SeenPlayer pl;
            pl.behind = kind[0] == 'P';
            // (p "team" unum [goalie])
            while (true) {
                const Token p = r.lex().next();
                if (p.kind == Tok::RParen) break;
                if (p.kind == Tok::String) {
                    pl.team = std::string(p.text);
                } else if (p.kind == Tok::Atom) {
                    int u = 0;
                    if (p.text == "goalie") {
                        pl.goalie = true;
                    } else if (sexp::toInt(p.text, u)) {
                        pl.unum = u;
                    } else {
                        return r.fail("bad player name part '" + std::string(p.text) + "'",
                                      p.offset);
                    }
                } else {
                    return r.failTok(p, "player name part");
                }
            }
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            pl.tackling = v.t;
            pl.kicking = v.k;
            pl.fouling = v.f;
            pl.card = v.card;
            switch (v.n) {
                case 0:
                    return r.fail("seen player without values", r.lex().offset());
                case 1:
                    pl.has_dist = false;
                    pl.dir = v.v[0];
                    break;
                case 2:
                    pl.dist = v.v[0];
                    pl.dir = v.v[1];
                    break;
                case 3:
                    pl.dist = v.v[0];
                    pl.dir = v.v[1];
                    pl.point_dir = v.v[2];
                    break;
                case 4:
                case 5:
                    pl.dist = v.v[0];
                    pl.dir = v.v[1];
                    pl.dist_change = v.v[2];
                    pl.dir_change = v.v[3];
                    break;
                default:  // 6 or more
                    pl.dist = v.v[0];
                    pl.dir = v.v[1];
                    pl.dist_change = v.v[2];
                    pl.dir_change = v.v[3];
                    pl.body_dir = v.v[4];
                    pl.head_dir = v.v[5];
                    if (v.n >= 7) pl.point_dir = v.v[6];
                    break;
            }
            m.players.push_back(std::move(pl));
        } else {
            // Unknown object kind (future server): skip name rest and values.
            if (!r.closeList() || !r.closeList()) return false;
        }
    }
}

// ---------------------------------------------------------------------------
// hear

void applyReferee(const RefereeInfo& info, RefereeEvent& ev, std::optional<PlayMode>& pm,
                  Side& side, std::optional<int>& num) {
    ev = info.event;
    pm = info.play_mode;
    side = info.side;
    num = info.number;
}

// Unquotes a raw message text: "..." -> contents; anything else unchanged.
bool unquoteRaw(Reader& r, std::string_view raw, std::string& out) {
    if (!raw.empty() && raw.front() == '"') {
        if (raw.size() < 2 || raw.back() != '"' ||
            raw.substr(1, raw.size() - 2).find('"') != std::string_view::npos)
            return r.fail("malformed quoted message", 0);
        raw = raw.substr(1, raw.size() - 2);
    }
    out.assign(raw.data(), raw.size());
    return true;
}

bool parseHear(Reader& r, HearMessage& m) {
    if (!r.integer(m.time, "hear time")) return false;
    const Token t = r.lex().next();
    if (t.kind != Tok::Atom) return r.failTok(t, "hear source");
    std::string_view src = t.text;
    double dir = 0.0;
    if (sexp::toDouble(src, dir)) {
        m.dir = dir;
        const Token s = r.lex().peek();
        if (s.kind == Tok::Atom && (s.text == "our" || s.text == "opp")) {
            r.lex().next();
            src = s.text;
        } else {
            // Pre-v8 form: (hear T dir "msg")
            m.source = HearSource::Player;
            std::string_view raw;
            if (!r.rawRest(raw)) return false;
            if (raw.empty()) return r.fail("hear without message", r.lex().offset());
            return unquoteRaw(r, raw, m.text);
        }
    }
    if (src == "our" || src == "opp") {
        m.source = src == "our" ? HearSource::Teammate : HearSource::Opponent;
        if (src == "our") {
            int u = 0;
            if (!r.integer(u, "teammate unum")) return false;
            m.unum = u;
        }
        const Token msg = r.lex().next();
        if (msg.kind == Tok::RParen) {
            m.has_text = false;  // (hear T our 3) / (hear T opp): heard but not understood
            return true;
        }
        if (msg.kind != Tok::String) return r.failTok(msg, "quoted player message");
        m.text.assign(msg.text.data(), msg.text.size());
        return r.expect(Tok::RParen, "')' after player message");
    }
    if (src == "referee") {
        m.source = HearSource::Referee;
    } else if (src == "self") {
        m.source = HearSource::Self;
    } else if (src == "online_coach_left") {
        m.source = HearSource::OnlineCoachLeft;
    } else if (src == "online_coach_right") {
        m.source = HearSource::OnlineCoachRight;
    } else if (src == "coach") {
        m.source = HearSource::Coach;
    } else {
        return r.fail("unknown hear source '" + std::string(src) + "'", t.offset);
    }
    std::string_view raw;
    if (!r.rawRest(raw)) return false;
    if (raw.empty()) return r.fail("hear without message", r.lex().offset());
    if (!unquoteRaw(r, raw, m.text)) return false;
    if (m.source == HearSource::Referee) {
        applyReferee(classifyRefereeMessage(m.text), m.event, m.play_mode, m.event_side,
                     m.event_number);
    }
    return true;
}

// ---------------------------------------------------------------------------
// fullstate

bool parseFullStatePlayer(Reader& r, FullStatePlayer& p) {
    // name: (p l 1 [g] type)
    std::string_view side;
    if (!r.atom(side, "fullstate player side")) return false;
    if (side != "l" && side != "r")
        return r.fail("bad fullstate player side '" + std::string(side) + "'", r.lex().offset());
    p.side = sideFromChar(side[0]);
    if (!r.integer(p.unum, "fullstate player unum")) return false;
    std::string_view a;
    if (!r.atom(a, "fullstate player type")) return false;
    if (a == "g") {
        p.goalie = true;
        if (!r.atom(a, "fullstate player type")) return false;
    }
    if (!sexp::toInt(a, p.type))
        return r.fail("bad fullstate player type '" + std::string(a) + "'", r.lex().offset());
    if (!r.closeList()) return false;
    double nums[8] = {};
    int n = 0;
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) break;
        if (t.kind == Tok::Atom) {
            double d = 0.0;
            if (sexp::toDouble(t.text, d)) {
                if (n < 8) nums[n] = d;
                ++n;
            } else if (t.text == "t") {
                p.tackling = true;
            } else if (t.text == "k") {
                p.kicking = true;
            } else if (t.text == "f") {
                p.fouling = true;
            } else if (t.text == "y") {
                p.card = Card::Yellow;
            } else if (t.text == "r") {
                p.card = Card::Red;
            } else {
                return r.fail("unexpected fullstate player value '" + std::string(t.text) + "'",
                              t.offset);
            }
            continue;
        }
        if (t.kind != Tok::LParen) return r.failTok(t, "fullstate player value");
        std::string_view name;
        if (!r.atom(name, "fullstate player field")) return false;
        if (name == "stamina") {
            if (!r.number(p.stamina, "stamina") || !r.number(p.effort, "effort") ||
                !r.number(p.recovery, "recovery"))
                return false;
            if (r.lex().peek().kind == Tok::Atom) {
                double c = 0.0;
                if (!r.number(c, "capacity")) return false;
                p.capacity = c;
            }
        } else if (name == "focus_point") {
            double d = 0.0, a2 = 0.0;
            if (!r.number(d, "focus dist") || !r.number(a2, "focus dir")) return false;
            p.focus_dist = d;
            p.focus_dir = a2;
        }
        if (!r.closeList()) return false;
    }
    if (n < 6) return r.fail("fullstate player with fewer than 6 numbers", r.lex().offset());
    p.x = nums[0];
    p.y = nums[1];
    p.vx = nums[2];
    p.vy = nums[3];
    p.body = nums[4];
    p.neck = nums[5];
    if (n >= 8) {
        p.point_dist = nums[6];
        p.point_dir = nums[7];
    }
    return true;
}

bool parseFullState(Reader& r, FullStateMessage& m) {
    if (!r.integer(m.time, "fullstate time")) return false;
    m.players.reserve(22);
    bool seen_ball = false;
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) break;
        if (t.kind != Tok::LParen) return r.failTok(t, "fullstate field");
        const Token h = r.lex().next();
        if (h.kind == Tok::LParen) {
            std::string_view kind;
            if (!r.atom(kind, "fullstate object kind")) return false;
            if (kind == "b") {
                if (!r.closeList()) return false;
                if (!r.number(m.ball_x, "ball x") || !r.number(m.ball_y, "ball y") ||
                    !r.number(m.ball_vx, "ball vx") || !r.number(m.ball_vy, "ball vy"))
                    return false;
                if (!r.closeList()) return false;
                seen_ball = true;
            } else if (kind == "p") {
                FullStatePlayer p;
                if (!parseFullStatePlayer(r, p)) return false;
                m.players.push_back(p);
            } else {
                if (!r.closeList() || !r.closeList()) return false;
            }
            continue;
        }
        if (h.kind != Tok::Atom) return r.failTok(h, "fullstate field name");
        const std::string_view name = h.text;
        bool closed = false;
        if (name == "pmode") {
            std::string_view pm;
            if (!r.atom(pm, "play mode")) return false;
            m.play_mode.assign(pm.data(), pm.size());
            m.mode = playModeFromName(pm);
        } else if (name == "vmode") {
            if (!readViewMode(r, m.view_quality, m.view_width)) return false;
        } else if (name == "count") {
            while (true) {
                const Token c = r.lex().next();
                if (c.kind == Tok::RParen) break;
                int v = 0;
                if (c.kind != Tok::Atom || !sexp::toInt(c.text, v)) return r.failTok(c, "count");
                m.counts.push_back(v);
            }
            closed = true;
        } else if (name == "arm") {
            if (!readArm(r, m.arm)) return false;
            closed = true;
        } else if (name == "score") {
            if (!r.integer(m.score_our, "score our") || !r.integer(m.score_opp, "score opp"))
                return false;
        }
        if (!closed && !r.closeList()) return false;
    }
    if (!seen_ball) return r.fail("fullstate without ball", 0);
    return true;
}

// ---------------------------------------------------------------------------
// small messages

// (player_type (id N) (name value)...): every pair kept, the id also as a number.
bool parsePlayerType(Reader& rd, PlayerTypeMessage& m) {
    if (!readParams(rd, m.values)) return false;
    for (const auto& kv : m.values) {
        if (kv.first == "id") {
            if (!sexp::toInt(kv.second, m.id)) return rd.fail("bad player_type id", 0);
            return true;
        }
    }
    return rd.fail("player_type without id", 0);
}

bool parseChangePlayerType(Reader& r, ChangePlayerTypeMessage& m) {
    std::string_view first;
    if (!r.atom(first, "unum")) return false;
    if (first == "l" || first == "r") {
        m.side = sideFromChar(first[0]);
        if (!r.integer(m.unum, "unum")) return false;
        std::string_view g;
        if (!r.atom(g, "goalie")) return false;
        if (g != "goalie") return r.fail("expected 'goalie'", r.lex().offset());
        m.goalie = true;
        return r.expect(Tok::RParen, "')'");
    }
    if (!sexp::toInt(first, m.unum)) return r.fail("bad unum", r.lex().offset());
    const Token t = r.lex().next();
    if (t.kind == Tok::RParen) return true;
    int type = 0;
    if (t.kind != Tok::Atom) return r.failTok(t, "player type");
    if (t.text == "goalie") {
        m.goalie = true;
    } else {
        if (!sexp::toInt(t.text, type)) return r.fail("bad player type", t.offset);
        m.type = type;
    }
    return r.expect(Tok::RParen, "')'");
}

bool parseOk(Reader& r, OkMessage& m) {
    std::string_view cmd;
    if (!r.atom(cmd, "ok command")) return false;
    m.command.assign(cmd.data(), cmd.size());
    while (true) {
        std::string_view el;
        bool end = false;
        if (!r.rawElement(el, end)) return false;
        if (end) return true;
        m.args.emplace_back(el);
    }
}

bool parseText(Reader& r, std::string& out) {
    std::string_view raw;
    if (!r.rawRest(raw)) return false;
    out.assign(raw.data(), raw.size());
    return true;
}

bool parseInitSide(Reader& r, Side& side) {
    std::string_view s;
    if (!r.atom(s, "side")) return false;
    if (s != "l" && s != "r") return r.fail("bad side '" + std::string(s) + "'", r.lex().offset());
    side = sideFromChar(s[0]);
    return true;
}

// ---------------------------------------------------------------------------
// coach

// Name of a player as the coach sees it: (p "team" 3 [goalie]); '(' consumed.
bool readCoachPlayerName(Reader& r, std::string& team, int& unum, bool& goalie) {
    std::string_view k;
    if (!r.atom(k, "player name")) return false;
    if (k != "p") return r.fail("expected player name (p ...)", r.lex().offset());
    const Token t = r.lex().next();
    if (t.kind != Tok::String) return r.failTok(t, "quoted team name");
    team.assign(t.text.data(), t.text.size());
    if (!r.integer(unum, "player unum")) return false;
    while (true) {
        const Token g = r.lex().next();
        if (g.kind == Tok::RParen) return true;
        if (g.kind == Tok::Atom && g.text == "goalie") {
            goalie = true;
            continue;
        }
        return r.failTok(g, "'goalie' or ')'");
    }
}

bool parseSeeGlobal(Reader& r, SeeGlobalMessage& m) {
    if (!r.integer(m.time, "see_global time")) return false;
    m.players.reserve(22);
    while (true) {
        const Token t = r.lex().next();
        if (t.kind == Tok::RParen) return true;
        if (t.kind != Tok::LParen) return r.failTok(t, "'(' of an object");
        if (!r.expect(Tok::LParen, "'(' of an object name")) return false;
        const Token k = r.lex().next();
        if (k.kind != Tok::Atom) return r.failTok(k, "object kind");
        if (k.text == "g") {
            GlobalGoal g;
            std::string_view s;
            if (!r.atom(s, "goal side")) return false;
            g.side = sideFromChar(s.empty() ? '?' : s[0]);
            if (!r.closeList()) return false;
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n < 2) return r.fail("goal needs x y", r.lex().offset());
            g.x = v.v[0];
            g.y = v.v[1];
            m.goals.push_back(g);
        } else if (k.text == "b") {
            if (!r.closeList()) return false;
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n < 4) return r.fail("ball needs x y vx vy", r.lex().offset());
            m.ball = GlobalBall{v.v[0], v.v[1], v.v[2], v.v[3]};
        } else if (k.text == "p") {
            GlobalPlayer p;
            const Token tn = r.lex().next();
            if (tn.kind != Tok::String) return r.failTok(tn, "quoted team name");
            p.team.assign(tn.text.data(), tn.text.size());
            if (!r.integer(p.unum, "player unum")) return false;
            while (true) {
                const Token g = r.lex().next();
                if (g.kind == Tok::RParen) break;
                if (g.kind == Tok::Atom && g.text == "goalie") {
                    p.goalie = true;
                    continue;
                }
                return r.failTok(g, "'goalie' or ')'");
            }
            ObjectValues v;
            if (!readObjectValues(r, v)) return false;
            if (v.n < 6) return r.fail("player needs x y vx vy body neck", r.lex().offset());
            p.x = v.v[0];
            p.y = v.v[1];
            p.vx = v.v[2];
            p.vy = v.v[3];
            p.body = v.v[4];
            p.neck = v.v[5];
            if (v.n >= 7) p.point_dir = v.v[6];
            p.tackling = v.t;
            p.kicking = v.k;
            p.fouling = v.f;
            p.card = v.card;
            m.players.push_back(std::move(p));
        } else {
            if (!r.closeList() || !r.closeList()) return false;
        }
    }
}

bool parseCoachHear(Reader& r, CoachHearMessage& m) {
    if (!r.integer(m.time, "hear time")) return false;
    const Token t = r.lex().next();
    if (t.kind == Tok::LParen) {
        m.source = CoachHearSource::Player;
        if (!readCoachPlayerName(r, m.team, m.unum, m.goalie)) return false;
    } else if (t.kind == Tok::Atom) {
        if (t.text == "referee") {
            m.source = CoachHearSource::Referee;
        } else if (t.text == "online_coach_left") {
            m.source = CoachHearSource::OnlineCoachLeft;
        } else if (t.text == "online_coach_right") {
            m.source = CoachHearSource::OnlineCoachRight;
        } else if (t.text == "coach") {
            m.source = CoachHearSource::Coach;
        } else {
            return r.fail("unknown hear source '" + std::string(t.text) + "'", t.offset);
        }
    } else {
        return r.failTok(t, "hear source");
    }
    std::string_view raw;
    if (!r.rawRest(raw)) return false;
    if (raw.empty()) return r.fail("hear without message", r.lex().offset());
    if (!unquoteRaw(r, raw, m.text)) return false;
    if (m.source == CoachHearSource::Referee) {
        applyReferee(classifyRefereeMessage(m.text), m.event, m.play_mode, m.event_side,
                     m.event_number);
    }
    return true;
}

bool parseClang(Reader& r, ClangVersionMessage& m) {
    // (clang (ver (p "team" 3) min max))
    if (!r.expect(Tok::LParen, "'(ver'")) return false;
    std::string_view ver;
    if (!r.atom(ver, "ver")) return false;
    if (ver != "ver") return r.fail("expected 'ver'", r.lex().offset());
    if (!r.expect(Tok::LParen, "player name")) return false;
    bool goalie = false;
    if (!readCoachPlayerName(r, m.team, m.unum, goalie)) return false;
    if (!r.integer(m.min, "clang min") || !r.integer(m.max, "clang max")) return false;
    return r.expect(Tok::RParen, "')'") && r.expect(Tok::RParen, "')'");
}

// Shared front: size check, trailing trim, "(keyword". Leading bytes are kept
// so error offsets index the caller's text.
bool openMessage(std::string_view& text, ParseError& err, std::string_view& keyword) {
    if (text.size() > kMaxMessageSize) {
        err.reason = "message too long (" + std::to_string(text.size()) + " > " +
                     std::to_string(kMaxMessageSize) + " bytes)";
        return false;
    }
    while (!text.empty() && isSpaceOrNul(text.back())) text.remove_suffix(1);
    if (trim(text).empty()) {
        err.reason = "empty message";
        return false;
    }
    Lexer lx(text);
    const Token open = lx.next();
    const Token kw = lx.next();
    if (open.kind != Tok::LParen || kw.kind != Tok::Atom) {
        err.reason = "message does not start with '(keyword'";
        err.offset = open.kind != Tok::LParen ? open.offset : kw.offset;
        return false;
    }
    keyword = kw.text;
    return true;
}

template <class Msg, class Fn>
bool run(Reader& r, Msg& msg, Fn fn) {
    return fn(r, msg) && r.finish();
}

}  // namespace

std::string_view messageKeyword(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n')) ++i;
    if (i >= text.size() || text[i] != '(') return {};
    ++i;
    const std::size_t start = i;
    while (i < text.size()) {
        const char c = text[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_'))
            break;
        ++i;
    }
    return text.substr(start, i - start);
}

RefereeInfo classifyRefereeMessage(std::string_view text) {
    RefereeInfo info;
    if (auto pm = playModeFromName(text)) {
        info.event = RefereeEvent::PlayMode;
        info.play_mode = pm;
        info.side = playModeSide(*pm);
        return info;
    }
    if (text == "half_time") {
        info.event = RefereeEvent::HalfTime;
        return info;
    }
    if (text == "time_up") {
        info.event = RefereeEvent::TimeUp;
        return info;
    }
    if (text == "time_up_without_a_team") {
        info.event = RefereeEvent::TimeUpWithoutATeam;
        return info;
    }
    if (text == "time_extended") {
        info.event = RefereeEvent::TimeExtended;
        return info;
    }
    if (text == "penalty_draw") {
        info.event = RefereeEvent::PenaltyDraw;
        return info;
    }
    // "<prefix>_<l|r>" with an optional "_<number>" suffix.
    struct Prefixed {
        std::string_view prefix;
        RefereeEvent event;
        bool numbered;
    };
    static constexpr Prefixed kPrefixed[] = {
        {"goal_", RefereeEvent::Goal, true},
        {"yellow_card_", RefereeEvent::YellowCard, true},
        {"red_card_", RefereeEvent::RedCard, true},
        {"penalty_onfield_", RefereeEvent::PenaltyOnfield, false},
        {"penalty_foul_", RefereeEvent::PenaltyFoul, false},
        {"penalty_winner_", RefereeEvent::PenaltyWinner, false},
    };
    for (const auto& p : kPrefixed) {
        if (text.size() < p.prefix.size() + 1 || text.substr(0, p.prefix.size()) != p.prefix)
            continue;
        std::string_view rest = text.substr(p.prefix.size());
        const char s = rest[0];
        if (s != 'l' && s != 'r') continue;
        rest.remove_prefix(1);
        if (p.numbered) {
            int n = 0;
            if (rest.size() < 2 || rest[0] != '_' || !sexp::toInt(rest.substr(1), n)) continue;
            info.number = n;
        } else if (!rest.empty()) {
            continue;
        }
        info.event = p.event;
        info.side = sideFromChar(s);
        // The server announces its after-goal mode with this message alone (never "goal_l"),
        // and only in that mode may players move to their kick-off places.
        if (p.event == RefereeEvent::Goal) {
            info.play_mode = info.side == Side::Left ? PlayMode::GoalLeft : PlayMode::GoalRight;
        }
        return info;
    }
    info.event = RefereeEvent::Other;
    return info;
}

namespace {

// The messages a player and an online coach both receive.
template <class Emit>
bool dispatchCommon(std::string_view kw, Emit& emit) {
    if (kw == "server_param") {
        emit(ServerParamMessage{},
             [](Reader& rd, ServerParamMessage& m) { return readParams(rd, m.values); });
    } else if (kw == "player_param") {
        emit(PlayerParamMessage{},
             [](Reader& rd, PlayerParamMessage& m) { return readParams(rd, m.values); });
    } else if (kw == "player_type") {
        emit(PlayerTypeMessage{}, parsePlayerType);
    } else if (kw == "change_player_type") {
        emit(ChangePlayerTypeMessage{}, parseChangePlayerType);
    } else if (kw == "error") {
        emit(ErrorMessage{}, [](Reader& rd, ErrorMessage& m) { return parseText(rd, m.text); });
    } else if (kw == "warning") {
        emit(WarningMessage{}, [](Reader& rd, WarningMessage& m) { return parseText(rd, m.text); });
    } else if (kw == "think") {
        emit(ThinkMessage{}, [](Reader& rd, ThinkMessage&) { return rd.closeList(); });
    } else {
        return false;
    }
    return true;
}

// One message: open it, let `dispatch` (the role's own keywords) or dispatchCommon parse the
// body, and report an unknown keyword or a malformed body with the keyword in the reason.
template <class Variant, class Dispatch>
ParseResult<Variant> parseMessage(std::string_view text, const char* role, Dispatch dispatch) {
    ParseResult<Variant> res;
    std::string_view kw;
    if (!openMessage(text, res.error, kw)) return res;
    Reader r(text);
    r.lex().next();  // '('
    r.lex().next();  // keyword
    bool ok = false;
    auto emit = [&](auto&& msg, auto fn) {
        ok = run(r, msg, fn);
        if (ok) res.value.emplace(std::move(msg));
    };
    if (!dispatch(kw, r, emit) && !dispatchCommon(kw, emit)) {
        res.error.reason = "unknown " + std::string(role) + " message '" + std::string(kw) + "'";
        res.error.offset = 1;
        return res;
    }
    if (!ok) {
        res.value.reset();
        res.error = r.error();
        if (res.error.reason.empty()) res.error.reason = "malformed message";
        res.error.reason = std::string(kw) + ": " + res.error.reason;
    }
    return res;
}

}  // namespace

ParseResult<PlayerMessage> parsePlayerMessage(std::string_view text) {
    return parseMessage<PlayerMessage>(
        text, "player", [](std::string_view kw, Reader&, auto& emit) {
            if (kw == "see") {
                emit(SeeMessage{}, parseSee);
            } else if (kw == "sense_body") {
                emit(SenseBodyMessage{}, parseSenseBody);
            } else if (kw == "hear") {
                emit(HearMessage{}, parseHear);
            } else if (kw == "fullstate") {
                emit(FullStateMessage{}, parseFullState);
            } else if (kw == "init") {
                emit(InitMessage{}, [](Reader& rd, InitMessage& m) {
                    std::string_view pm;
                    if (!parseInitSide(rd, m.side) || !rd.integer(m.unum, "unum") ||
                        !rd.atom(pm, "play mode"))
                        return false;
                    m.play_mode.assign(pm.data(), pm.size());
                    m.mode = playModeFromName(pm);
                    return rd.expect(Tok::RParen, "')'");
                });
            } else if (kw == "reconnect") {
                emit(ReconnectMessage{}, [](Reader& rd, ReconnectMessage& m) {
                    std::string_view pm;
                    if (!parseInitSide(rd, m.side) || !rd.atom(pm, "play mode")) return false;
                    m.play_mode.assign(pm.data(), pm.size());
                    m.mode = playModeFromName(pm);
                    return rd.expect(Tok::RParen, "')'");
                });
            } else if (kw == "score") {
                emit(ScoreMessage{}, [](Reader& rd, ScoreMessage& m) {
                    return rd.integer(m.time, "score time") && rd.integer(m.our, "our score") &&
                           rd.integer(m.opp, "opp score") && rd.expect(Tok::RParen, "')'");
                });
            } else if (kw == "ok") {
                emit(OkMessage{}, parseOk);
            } else {
                return false;
            }
            return true;
        });
}

ParseResult<CoachMessage> parseCoachMessage(std::string_view text) {
    return parseMessage<CoachMessage>(
        text, "coach", [](std::string_view kw, Reader& r, auto& emit) {
            if (kw == "see_global") {
                emit(SeeGlobalMessage{}, parseSeeGlobal);
            } else if (kw == "hear") {
                emit(CoachHearMessage{}, parseCoachHear);
            } else if (kw == "ok") {
                const Token t = r.lex().peek();
                if (t.kind == Tok::Atom && t.text == "look") {
                    r.lex().next();
                    SeeGlobalMessage m;
                    m.from_look = true;
                    emit(std::move(m), parseSeeGlobal);
                } else {
                    emit(OkMessage{}, parseOk);
                }
            } else if (kw == "init") {
                emit(CoachInitMessage{}, [](Reader& rd, CoachInitMessage& m) {
                    std::string_view a;
                    if (!rd.atom(a, "side or ok")) return false;
                    if (a == "l" || a == "r") {
                        m.side = sideFromChar(a[0]);
                        if (!rd.atom(a, "ok")) return false;
                    }
                    if (a != "ok") return rd.fail("expected 'ok'", rd.lex().offset());
                    return rd.expect(Tok::RParen, "')'");
                });
            } else if (kw == "clang") {
                emit(ClangVersionMessage{}, parseClang);
            } else {
                return false;
            }
            return true;
        });
}

}  // namespace ss2d
