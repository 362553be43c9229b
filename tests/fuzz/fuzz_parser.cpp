// libFuzzer entry: any byte string fed to both parsers must return (ok or a
// reasoned error) without crashing, leaking or hitting UB. Seeds: run with
// tests/protocol/data/ lines, e.g. `fuzz_parser -max_len=9000 corpus/`.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "protocol/offline_log.h"
#include "protocol/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto p = ss2d::parsePlayerMessage(text);
    if (!p.ok() && p.error.reason.empty()) std::abort();  // errors must say why
    const auto c = ss2d::parseCoachMessage(text);
    if (!c.ok() && c.error.reason.empty()) std::abort();
    if (p.ok() && p.error.offset > size) std::abort();
    (void)ss2d::parseOfflineLine(text, nullptr);
    (void)ss2d::classifyRefereeMessage(text);
    return 0;
}
