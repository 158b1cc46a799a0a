#pragma once
// A closed set of names in the data files becomes an enum where it is read:
// one table of (value, name) per enum, through which it is parsed, listed in
// error messages and printed. Past the data boundary only the enum exists.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace litbench {

template <class Value>
struct NamedValue {
    Value value;
    const char* name;
};

template <class Value, std::size_t N>
std::optional<Value> value_named(const NamedValue<Value> (&table)[N], std::string_view name) {
    const auto it = std::ranges::find_if(table, [&](const NamedValue<Value>& e) { return name == e.name; });
    return it == std::end(table) ? std::nullopt : std::optional<Value>(it->value);
}

template <class Value, std::size_t N>
const char* name_of(const NamedValue<Value> (&table)[N], Value value) {
    const auto it = std::ranges::find_if(table, [&](const NamedValue<Value>& e) { return e.value == value; });
    return it == std::end(table) ? "?" : it->name;
}

// "a, b, c": what an error message offers.
template <class Value, std::size_t N>
std::string names_of(const NamedValue<Value> (&table)[N], std::string_view separator = ", ") {
    std::string out;
    for (const auto& e : table) out += (out.empty() ? "" : std::string(separator)) + e.name;
    return out;
}

}  // namespace litbench
