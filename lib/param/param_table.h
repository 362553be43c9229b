// Name -> member binding used by ServerParam, PlayerParam and PlayerType.
//
// Every parameter struct owns one static BindingTable that maps the server's
// parameter name to a pointer-to-member. set/get/apply/forEach all go through
// that single table, so adding a parameter means adding one field and one row.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace ss2d {

// Outcome of assigning one textual value to a named parameter.
enum class SetResult {
    Ok,           // value parsed and stored
    UnknownName,  // no parameter of that name; nothing changed
    BadValue,     // value not parseable for the parameter's type; nothing changed
};

const char* toString(SetResult r);

// (name, value) pairs as they come out of a "(server_param (name value)...)" message.
using ParamList = std::vector<std::pair<std::string, std::string>>;

// Callback for iterating a parameter struct: (name, value rendered as text).
using ParamVisitor = std::function<void(std::string_view, const std::string&)>;

namespace param_detail {

// Strict parsers: the whole (whitespace-trimmed) text must be consumed.
// They leave `out` untouched on failure.
bool parseInt(std::string_view text, int& out);
bool parseDouble(std::string_view text, double& out);       // rejects nan/inf
bool parseBool(std::string_view text, bool& out);           // 0/1, true/false, on/off
bool parseString(std::string_view text, std::string& out);  // strips one pair of "..."

// Shortest text that reads back to the same value.
std::string formatInt(int v);
std::string formatDouble(double v);
std::string formatBool(bool v);                  // "1"/"0", as the server sends it
std::string formatString(const std::string& v);  // quoted, as the server sends it

template <class Owner>
struct Binding {
    using Member = std::variant<int Owner::*, double Owner::*, bool Owner::*, std::string Owner::*>;
    std::string_view name;
    Member member;
};

template <class Owner>
class BindingTable {
  public:
    BindingTable(std::initializer_list<Binding<Owner>> rows) : rows_(rows) {
        sorted_.resize(rows_.size());
        for (std::size_t i = 0; i < sorted_.size(); ++i) sorted_[i] = i;
        std::sort(sorted_.begin(), sorted_.end(),
                  [this](std::size_t a, std::size_t b) { return rows_[a].name < rows_[b].name; });
    }

    std::size_t size() const { return rows_.size(); }

    const Binding<Owner>* find(std::string_view name) const {
        auto it = std::lower_bound(
            sorted_.begin(), sorted_.end(), name,
            [this](std::size_t i, std::string_view n) { return rows_[i].name < n; });
        if (it == sorted_.end() || rows_[*it].name != name) return nullptr;
        return &rows_[*it];
    }

    SetResult set(Owner& owner, std::string_view name, std::string_view value) const {
        const Binding<Owner>* b = find(name);
        if (!b) return SetResult::UnknownName;
        const bool ok = std::visit(
            [&](auto member) {
                using T = std::decay_t<decltype(owner.*member)>;
                if constexpr (std::is_same_v<T, int>) {
                    return parseInt(value, owner.*member);
                } else if constexpr (std::is_same_v<T, double>) {
                    return parseDouble(value, owner.*member);
                } else if constexpr (std::is_same_v<T, bool>) {
                    return parseBool(value, owner.*member);
                } else {
                    return parseString(value, owner.*member);
                }
            },
            b->member);
        return ok ? SetResult::Ok : SetResult::BadValue;
    }

    std::optional<std::string> get(const Owner& owner, std::string_view name) const {
        const Binding<Owner>* b = find(name);
        if (!b) return std::nullopt;
        return render(owner, *b);
    }

    // Returns the names that were unknown or carried a bad value.
    std::vector<std::string> apply(Owner& owner, const ParamList& values) const {
        std::vector<std::string> failed;
        for (const auto& [name, value] : values) {
            if (set(owner, name, value) != SetResult::Ok) failed.push_back(name);
        }
        return failed;
    }

    // Visits in declaration order.
    void forEach(const Owner& owner, const ParamVisitor& visit) const {
        for (const auto& row : rows_) visit(row.name, render(owner, row));
    }

    std::vector<std::string_view> names() const {
        std::vector<std::string_view> out;
        out.reserve(rows_.size());
        for (const auto& row : rows_) out.push_back(row.name);
        return out;
    }

  private:
    static std::string render(const Owner& owner, const Binding<Owner>& b) {
        return std::visit(
            [&](auto member) {
                using T = std::decay_t<decltype(owner.*member)>;
                if constexpr (std::is_same_v<T, int>) {
                    return formatInt(owner.*member);
                } else if constexpr (std::is_same_v<T, double>) {
                    return formatDouble(owner.*member);
                } else if constexpr (std::is_same_v<T, bool>) {
                    return formatBool(owner.*member);
                } else {
                    return formatString(owner.*member);
                }
            },
            b.member);
    }

    std::vector<Binding<Owner>> rows_;
    std::vector<std::size_t> sorted_;  // indices into rows_, ordered by name
};

}  // namespace param_detail
}  // namespace ss2d
