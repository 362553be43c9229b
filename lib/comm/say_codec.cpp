#include "comm/say_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ss2d::comm {

namespace {

// Digits, capitals, small letters and two signs: all plain in a say and in our parser.
constexpr std::string_view kAlphabet =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz+-";
static_assert(kAlphabet.size() == 64);

constexpr int kSymbols = 64;
constexpr std::size_t kTagBits = 3;
constexpr std::size_t kAgeBits = 3;

enum Tag : std::uint32_t { kTagBall = 1, kTagPass = 2, kTagPlayer = 3, kTagStamina = 4 };

// Smallest number of bits that can hold the values 0 .. n-1.
constexpr std::size_t bitsFor(std::uint64_t n) {
    std::size_t b = 0;
    while ((std::uint64_t{1} << b) < n) ++b;
    return b;
}

// A point on two grids, sent as one number: ix * ny + iy.
struct Grid2 {
    Grid x, y;
    constexpr std::uint64_t count() const {
        return static_cast<std::uint64_t>(x.count) * static_cast<std::uint64_t>(y.count);
    }
    constexpr std::size_t bits() const { return bitsFor(count()); }
};

constexpr Grid2 kBallPos{kBallPosX, kBallPosY};
constexpr Grid2 kBallVel2{kBallVel, kBallVel};
constexpr Grid2 kPlayerPos{kPlayerPosX, kPlayerPosY};

constexpr std::size_t kUnumBits = 4;      // receiver 0..10
constexpr std::size_t kPlayerIdBits = 5;  // 22 ids: ours and theirs
constexpr std::size_t kStaminaBits = bitsFor(kStaminaLevels);

constexpr std::size_t kBallBits = kTagBits + kBallPos.bits() + kBallVel2.bits() + kAgeBits;
constexpr std::size_t kPassBits = kTagBits + kUnumBits + kPlayerPos.bits();
constexpr std::size_t kPlayerBits = kTagBits + kPlayerIdBits + kPlayerPos.bits() + kAgeBits;
constexpr std::size_t kStaminaItemBits = kTagBits + kStaminaBits;
// The layout promised in the header.
static_assert(kBallPos.bits() == 20 && kBallVel2.bits() == 17 && kPlayerPos.bits() == 16);
static_assert(kBallBits == 43 && kPassBits == 23 && kPlayerBits == 27 && kStaminaItemBits == 8);
// Padding is shorter than a symbol, and every item is at least a symbol long, so a decoder
// knows an item follows while a whole symbol's worth of bits is left.
static_assert(kStaminaItemBits >= kSymbolBits);

class BitWriter {
  public:
    void put(std::uint64_t value, std::size_t bits) {
        for (std::size_t i = bits; i-- > 0;) bits_.push_back(((value >> i) & 1u) != 0);
    }
    std::size_t size() const { return bits_.size(); }
    const std::vector<bool>& bits() const { return bits_; }

  private:
    std::vector<bool> bits_;
};

class BitReader {
  public:
    explicit BitReader(const std::vector<bool>& bits) : bits_(bits) {}
    std::size_t left() const { return bits_.size() - pos_; }
    // Reads `bits` bits, or nullopt past the end.
    std::optional<std::uint64_t> get(std::size_t bits) {
        if (bits > left()) return std::nullopt;
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < bits; ++i) v = (v << 1) | (bits_[pos_++] ? 1u : 0u);
        return v;
    }

  private:
    const std::vector<bool>& bits_;
    std::size_t pos_ = 0;
};

bool finite(const Vector2D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}

int clampAge(int age) {
    return std::clamp(age, 0, kMaxAge);
}

std::uint64_t quantize(double v, const Grid& g) {
    const double i = std::round((v - g.lo) / g.step);
    return static_cast<std::uint64_t>(std::clamp(i, 0.0, static_cast<double>(g.count - 1)));
}

double dequantize(std::uint64_t i, const Grid& g) {
    return g.lo + g.step * static_cast<double>(i);
}

void putPoint(BitWriter& w, const Vector2D& p, const Grid2& g) {
    w.put(quantize(p.x, g.x) * static_cast<std::uint64_t>(g.y.count) + quantize(p.y, g.y),
          g.bits());
}

std::optional<Vector2D> getPoint(BitReader& r, const Grid2& g) {
    const auto v = r.get(g.bits());
    if (!v || *v >= g.count()) return std::nullopt;
    const auto ny = static_cast<std::uint64_t>(g.y.count);
    return Vector2D(dequantize(*v / ny, g.x), dequantize(*v % ny, g.y));
}

bool validUnum(int unum) {
    return unum >= 1 && unum <= 11;
}

void putItem(BitWriter& w, const Item& item) {
    if (const auto* b = std::get_if<BallItem>(&item)) {
        w.put(kTagBall, kTagBits);
        putPoint(w, b->pos, kBallPos);
        putPoint(w, b->vel, kBallVel2);
        w.put(static_cast<std::uint64_t>(clampAge(b->age)), kAgeBits);
    } else if (const auto* p = std::get_if<PassItem>(&item)) {
        w.put(kTagPass, kTagBits);
        w.put(static_cast<std::uint64_t>(p->receiver - 1), kUnumBits);
        putPoint(w, p->target, kPlayerPos);
    } else if (const auto* q = std::get_if<PlayerItem>(&item)) {
        w.put(kTagPlayer, kTagBits);
        w.put(static_cast<std::uint64_t>((q->ours ? 0 : 11) + q->unum - 1), kPlayerIdBits);
        putPoint(w, q->pos, kPlayerPos);
        w.put(static_cast<std::uint64_t>(clampAge(q->age)), kAgeBits);
    } else if (const auto* s = std::get_if<StaminaItem>(&item)) {
        w.put(kTagStamina, kTagBits);
        const double level = std::round(std::clamp(s->fraction, 0.0, 1.0) * (kStaminaLevels - 1));
        w.put(static_cast<std::uint64_t>(level), kStaminaBits);
    }
}

// One item, or nullopt if the bits are not one of ours.
std::optional<Item> getItem(BitReader& r) {
    const auto tag = r.get(kTagBits);
    if (!tag) return std::nullopt;
    switch (*tag) {
        case kTagBall: {
            const auto pos = getPoint(r, kBallPos);
            if (!pos) return std::nullopt;
            const auto vel = getPoint(r, kBallVel2);
            if (!vel) return std::nullopt;
            const auto age = r.get(kAgeBits);
            if (!age) return std::nullopt;
            return BallItem{*pos, *vel, static_cast<int>(*age)};
        }
        case kTagPass: {
            const auto receiver = r.get(kUnumBits);
            if (!receiver || *receiver > 10) return std::nullopt;
            const auto target = getPoint(r, kPlayerPos);
            if (!target) return std::nullopt;
            return PassItem{static_cast<int>(*receiver) + 1, *target};
        }
        case kTagPlayer: {
            const auto id = r.get(kPlayerIdBits);
            if (!id || *id > 21) return std::nullopt;
            const auto pos = getPoint(r, kPlayerPos);
            if (!pos) return std::nullopt;
            const auto age = r.get(kAgeBits);
            if (!age) return std::nullopt;
            const bool ours = *id < 11;
            return PlayerItem{ours, static_cast<int>(*id % 11) + 1, *pos, static_cast<int>(*age)};
        }
        case kTagStamina: {
            const auto level = r.get(kStaminaBits);
            if (!level) return std::nullopt;
            return StaminaItem{static_cast<double>(*level) / (kStaminaLevels - 1)};
        }
        default:
            return std::nullopt;  // padding where an item belongs, or a tag we do not know
    }
}

int checkSymbol(int version, const std::vector<int>& payload) {
    // Seeds of two versions differ by 17 * (v1 - v2), an odd multiple: never 0 mod 64 for
    // versions less than 64 apart, so another version's message always fails the check.
    long sum = 23L + 17L * version + 29L * static_cast<long>(payload.size() + 1);
    for (std::size_t i = 0; i < payload.size(); ++i) {
        sum += static_cast<long>(2 * i + 1) * payload[i];
    }
    return static_cast<int>(((sum % kSymbols) + kSymbols) % kSymbols);
}

}  // namespace

std::string_view alphabet() {
    return kAlphabet;
}

int symbolValue(char c) {
    const std::size_t i = kAlphabet.find(c);
    return i == std::string_view::npos ? -1 : static_cast<int>(i);
}

std::size_t itemBits(const Item& item) {
    if (const auto* b = std::get_if<BallItem>(&item)) {
        return finite(b->pos) && finite(b->vel) ? kBallBits : 0;
    }
    if (const auto* p = std::get_if<PassItem>(&item)) {
        return validUnum(p->receiver) && finite(p->target) ? kPassBits : 0;
    }
    if (const auto* q = std::get_if<PlayerItem>(&item)) {
        return validUnum(q->unum) && finite(q->pos) ? kPlayerBits : 0;
    }
    const auto& s = std::get<StaminaItem>(item);
    return std::isfinite(s.fraction) ? kStaminaItemBits : 0;
}

std::size_t messageChars(std::size_t payload_bits) {
    return 1 + (payload_bits + kSymbolBits - 1) / kSymbolBits;
}

EncodeResult encode(const std::vector<Item>& items, std::size_t max_chars, int version) {
    EncodeResult out;
    if (max_chars < 2) return out;
    const std::size_t budget = (std::min(max_chars, kMaxMessageChars) - 1) * kSymbolBits;
    BitWriter w;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::size_t bits = itemBits(items[i]);
        if (bits == 0 || w.size() + bits > budget) continue;
        putItem(w, items[i]);
        out.included.push_back(i);
    }
    if (w.size() == 0) return out;
    w.put(0, (kSymbolBits - w.size() % kSymbolBits) % kSymbolBits);

    std::vector<int> payload;
    const std::vector<bool>& bits = w.bits();
    for (std::size_t at = 0; at < bits.size(); at += kSymbolBits) {
        int s = 0;
        for (std::size_t k = 0; k < kSymbolBits; ++k) s = (s << 1) | (bits[at + k] ? 1 : 0);
        payload.push_back(s);
    }
    out.text.push_back(kAlphabet[static_cast<std::size_t>(checkSymbol(version, payload))]);
    for (int s : payload) out.text.push_back(kAlphabet[static_cast<std::size_t>(s)]);
    return out;
}

std::optional<std::vector<Item>> decode(std::string_view text, int version) {
    if (text.size() < 2 || text.size() > kMaxMessageChars) return std::nullopt;
    std::vector<int> payload;
    for (std::size_t i = 1; i < text.size(); ++i) {
        const int s = symbolValue(text[i]);
        if (s < 0) return std::nullopt;
        payload.push_back(s);
    }
    if (symbolValue(text[0]) != checkSymbol(version, payload)) return std::nullopt;

    BitWriter all;
    for (int s : payload) all.put(static_cast<std::uint64_t>(s), kSymbolBits);
    BitReader r(all.bits());
    std::vector<Item> items;
    while (r.left() >= kSymbolBits) {
        auto item = getItem(r);
        if (!item) return std::nullopt;
        items.push_back(*item);
    }
    // What is left is padding: shorter than a symbol and all zero.
    const auto pad = r.get(r.left());
    if (!pad || *pad != 0) return std::nullopt;
    return items;
}

}  // namespace ss2d::comm
