// Parsers for server -> client messages. Never throw, never read out of bounds:
// every failure comes back as a ParseError with a reason and the byte offset.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "protocol/messages.h"

namespace ss2d {

// Messages longer than this are rejected (the server's own buffer is 8192 bytes).
inline constexpr std::size_t kMaxMessageSize = 8192;

struct ParseError {
    std::string reason;      // empty when ok
    std::size_t offset = 0;  // byte offset in the input where the problem was found
};

template <class T>
struct ParseResult {
    std::optional<T> value;
    ParseError error;
    bool ok() const { return value.has_value(); }
};

// One message as received from the server (a trailing '\0' and whitespace are
// accepted). Unknown top-level messages are errors; unknown sub-fields inside a
// known message are skipped.
ParseResult<PlayerMessage> parsePlayerMessage(std::string_view text);
ParseResult<CoachMessage> parseCoachMessage(std::string_view text);

// The message keyword ("see", "sense_body", ...) or empty if the text does not
// start with "(word". Cheap: for logging and dispatch.
std::string_view messageKeyword(std::string_view text);

// Lower-level helpers, exposed for reuse and tests.

// The referee text classified (event, play mode, side, number); see HearMessage.
struct RefereeInfo {
    RefereeEvent event = RefereeEvent::Other;
    std::optional<PlayMode> play_mode;
    Side side = Side::Neutral;
    std::optional<int> number;
};
RefereeInfo classifyRefereeMessage(std::string_view text);

}  // namespace ss2d
