#pragma once

// Compact say messages for team communication.
//
// A message is a short string of symbols from a 64-character alphabet (6 bits each), all of
// them allowed by the server in a say ([-0-9a-zA-Z ().+*/?<>_]); space, parentheses and quotes
// are never used, so neither the server's scanner nor ours can split or mangle a message.
//
// Layout (bits are written most significant first, 6 to a symbol):
//
//   symbol 0        check: (23 + 17 * version + 29 * length + sum_i (2i - 1) * symbol_i) mod 64
//                   over the payload symbols i = 1 .. length-1 (length counts all symbols)
//   symbols 1..     payload: items back to back, then 0..5 zero bits of padding
//
//   item            tag (3 bits) + fields
//     tag 1  Ball     pos 20 bits, vel 17 bits, age 3 bits                 43 bits
//     tag 2  Pass     receiver 4 bits, target 16 bits                      23 bits
//     tag 3  Player   id 5 bits, pos 16 bits, age 3 bits                   27 bits
//     tag 4  Stamina  level 5 bits                                          8 bits
//     tags 0, 5, 6, 7 are not items: a decoder rejects the message
//
//   Ball pos    x in [-55, 55] and y in [-40, 40], step 0.1 m (error <= 0.05 m);
//               sent as ix * 801 + iy < 881901 <= 2^20
//   Ball vel    vx, vy in [-3, 3] (ball_speed_max), step 0.02 m/cycle (error <= 0.01);
//               sent as ivx * 301 + ivy < 90601 <= 2^17
//   Player pos  x in [-56, 56] and y in [-40, 40], step 0.4 m (error <= 0.2 m);
//   Pass target sent as ix * 201 + iy < 56481 <= 2^16
//   Player id   0..10: our 1..11, 11..21: their 1..11 (22..31 rejected)
//   receiver    0..10: our 1..11 (11..15 rejected)
//   age         0..7 cycles, how old the sender's knowledge was when it spoke
//   Stamina     level 0..31 = round(31 * stamina / stamina_max), step 1/31 (error <= 1/62)
//
// Values outside a range are clamped to it. Positions are in the team's frame (we attack
// toward +x), which sender and receiver share. With the default say_msg_size of 10 there are
// 54 payload bits: Ball + Stamina, Pass + Player, Pass + Stamina, or two Players fit.
//
// The check symbol makes a decoder reject text that is not ours: any single changed symbol is
// always caught (every weight is odd, hence invertible mod 64), as is a message of another
// format version (the seeds differ); a random string passes about once in 64 tries before the
// layout rules (known tags, valid ids and grid indices, exact length, zero padding) are applied.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "geom/vector2d.h"

namespace ss2d::comm {

inline constexpr int kFormatVersion = 1;
inline constexpr std::size_t kSymbolBits = 6;
// Longest text a decoder looks at (the server's say_msg_size is 10 by default).
inline constexpr std::size_t kMaxMessageChars = 512;

// A value range sampled every `step`: lo, lo + step, ..., lo + (count - 1) * step.
struct Grid {
    double lo;
    double step;
    int count;
    constexpr double hi() const { return lo + step * (count - 1); }
};

inline constexpr Grid kBallPosX{-55.0, 0.1, 1101};
inline constexpr Grid kBallPosY{-40.0, 0.1, 801};
inline constexpr Grid kBallVel{-3.0, 0.02, 301};
inline constexpr Grid kPlayerPosX{-56.0, 0.4, 281};
inline constexpr Grid kPlayerPosY{-40.0, 0.4, 201};
inline constexpr int kMaxAge = 7;
inline constexpr int kStaminaLevels = 32;

// The ball as the sender knew it `age` cycles before it spoke. To announce its own kick, a
// sender puts the velocity just after the kick (the receiver steps the ball forward).
struct BallItem {
    Vector2D pos;
    Vector2D vel;
    int age = 0;
};

// "I am passing to `receiver` (our unum), the ball will go to `target`."
struct PassItem {
    int receiver = 0;
    Vector2D target;
};

// A player the sender knew about `age` cycles before it spoke (it may be the sender itself).
struct PlayerItem {
    bool ours = true;
    int unum = 0;
    Vector2D pos;
    int age = 0;
};

// The sender's stamina as a fraction of stamina_max, in [0, 1].
struct StaminaItem {
    double fraction = 1.0;
};

using Item = std::variant<BallItem, PassItem, PlayerItem, StaminaItem>;

// The 64 symbols, in order of their value.
std::string_view alphabet();
// The value of a symbol, or -1 for a character outside the alphabet.
int symbolValue(char c);

// Bits the item takes in a message (tag included); 0 for an item that cannot be sent
// (a non-finite number, a unum outside 1..11).
std::size_t itemBits(const Item& item);
// Characters a message with `payload_bits` of items takes (the check symbol included).
std::size_t messageChars(std::size_t payload_bits);

struct EncodeResult {
    std::string text;                   // empty when nothing was sent
    std::vector<std::size_t> included;  // indices into the input of the items in `text`
};

// Packs the items, highest priority first, into at most `max_chars` characters: each item goes
// in if it still fits, otherwise it is left out and the next (possibly smaller) one is tried,
// so an item never loses its place to a lower-priority one. Items that cannot be sent
// (itemBits() == 0) are left out.
EncodeResult encode(const std::vector<Item>& items, std::size_t max_chars = 10,
                    int version = kFormatVersion);

// The items of a message made by encode() with the same version, in their order; nullopt for
// anything else (another format, another team's text, a changed, cut or padded message).
std::optional<std::vector<Item>> decode(std::string_view text, int version = kFormatVersion);

}  // namespace ss2d::comm
