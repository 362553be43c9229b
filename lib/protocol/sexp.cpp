#include "protocol/sexp.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace ss2d {
namespace sexp {
namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool isAtomChar(char c) {
    // Anything printable that is not a delimiter; control bytes (incl. '\0')
    // end the atom and are then reported as errors by next().
    return c != '(' && c != ')' && c != '"' && !isSpace(c) &&
           static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
}

}  // namespace

Token Lexer::next() {
    while (pos_ < s_.size() && isSpace(s_[pos_])) ++pos_;
    Token t;
    t.offset = pos_;
    if (pos_ >= s_.size()) {
        t.kind = Tok::End;
        return t;
    }
    const char c = s_[pos_];
    if (c == '(') {
        ++pos_;
        t.kind = Tok::LParen;
        return t;
    }
    if (c == ')') {
        ++pos_;
        t.kind = Tok::RParen;
        return t;
    }
    if (c == '"') {
        // The server never escapes quotes: a string ends at the next '"'.
        const std::size_t close = s_.find('"', pos_ + 1);
        if (close == std::string_view::npos) {
            t.kind = Tok::Error;
            error_ = "unterminated quoted string";
            return t;
        }
        t.kind = Tok::String;
        t.text = s_.substr(pos_ + 1, close - pos_ - 1);
        pos_ = close + 1;
        return t;
    }
    if (!isAtomChar(c)) {
        t.kind = Tok::Error;
        error_ = "unexpected control character";
        return t;
    }
    std::size_t end = pos_;
    while (end < s_.size() && isAtomChar(s_[end])) ++end;
    t.kind = Tok::Atom;
    t.text = s_.substr(pos_, end - pos_);
    pos_ = end;
    return t;
}

bool Lexer::skipRest() {
    int depth = 1;
    while (true) {
        const Token t = next();
        switch (t.kind) {
            case Tok::LParen:
                ++depth;
                break;
            case Tok::RParen:
                if (--depth == 0) return true;
                break;
            case Tok::Atom:
            case Tok::String:
                break;
            case Tok::End:
                error_ = "unbalanced parentheses (input ended inside a list)";
                return false;
            case Tok::Error:
                return false;
        }
    }
}

bool Lexer::skipElement() {
    const Token t = next();
    switch (t.kind) {
        case Tok::LParen:
            return skipRest();
        case Tok::Atom:
        case Tok::String:
            return true;
        case Tok::RParen:
            error_ = "unexpected ')'";
            return false;
        case Tok::End:
            error_ = "unexpected end of input";
            return false;
        case Tok::Error:
            return false;
    }
    return false;
}

bool toDouble(std::string_view tok, double& out) {
    if (tok.empty()) return false;
    const char c0 = tok[0];
    // from_chars would accept "nan"/"inf"; the server never sends them.
    if (!(c0 == '-' || c0 == '.' || (c0 >= '0' && c0 <= '9'))) return false;
    if (c0 == '-' && tok.size() > 1 && !(tok[1] == '.' || (tok[1] >= '0' && tok[1] <= '9')))
        return false;
    double v = 0.0;
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    const auto res = std::from_chars(first, last, v);
    if (res.ec != std::errc() || res.ptr != last) return false;
    if (!std::isfinite(v)) return false;
    out = v;
    return true;
}

bool toInt(std::string_view tok, int& out) {
    if (tok.empty()) return false;
    int v = 0;
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    const auto res = std::from_chars(first, last, v);
    if (res.ec != std::errc() || res.ptr != last) return false;
    out = v;
    return true;
}

}  // namespace sexp
}  // namespace ss2d
