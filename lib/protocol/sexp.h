// Internal: a zero-allocation tokenizer for the server's s-expressions.
// Tokens are string_views into the input; the input must outlive them.
#pragma once

#include <cstddef>
#include <string_view>

namespace ss2d {
namespace sexp {

enum class Tok { LParen, RParen, Atom, String, End, Error };

struct Token {
    Tok kind = Tok::End;
    std::string_view text;  // atom text, or string contents without quotes
    std::size_t offset = 0;
};

class Lexer {
  public:
    explicit Lexer(std::string_view input) : s_(input) {}

    Token next();
    Token peek() {
        const std::size_t save = pos_;
        Token t = next();
        pos_ = save;
        return t;
    }
    std::size_t offset() const { return pos_; }
    std::string_view input() const { return s_; }
    // Reason of the last Error token.
    const char* errorReason() const { return error_; }

    // Consume tokens until the ')' closing a list whose '(' was already
    // consumed. False if the input ends first or a token is malformed.
    bool skipRest();
    // Consume one element (atom, string or whole list). False on error/end.
    bool skipElement();

  private:
    std::string_view s_;
    std::size_t pos_ = 0;
    const char* error_ = "";
};

// Strict number conversion: the whole token must be a number; no nan/inf,
// no leading '+', no hex. Accepts "-0", "1e-05", ".5", "3.".
bool toDouble(std::string_view tok, double& out);
// Decimal integer in int range ("-12"), nothing else.
bool toInt(std::string_view tok, int& out);

}  // namespace sexp
}  // namespace ss2d
