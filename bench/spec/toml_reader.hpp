#pragma once
// Typed, validated reads from a TOML table. Every key must be read or it is
// reported as unknown (finish()); every error names file:line and the dotted key.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/ext/vector_double3.hpp>
#include <glm/vec3.hpp>
#include <toml++/toml.h>

#include "core/name_table.hpp"

namespace litbench {

class TableReader {
public:
    TableReader(const toml::table& table, std::filesystem::path file, std::string prefix = {});

    static toml::table parse_file(const std::filesystem::path& file);

    bool has(std::string_view key) const { return table_->contains(key); }
    double number(std::string_view key) const;
    double number(std::string_view key, double fallback) const;
    int integer(std::string_view key) const;
    int integer(std::string_view key, int fallback) const;
    bool boolean(std::string_view key, bool fallback) const;
    std::string string(std::string_view key) const;
    std::string string(std::string_view key, std::string fallback) const;
    std::vector<std::string> strings(std::string_view key) const;  // absent: empty
    // The value `key` names in `table` (`fallback` when absent; without one
    // the key is required). An unknown name fails with the known ones.
    template <class Value, std::size_t N>
    Value named(std::string_view key, const NamedValue<Value> (&table)[N], std::string_view what,
                std::type_identity_t<std::optional<Value>> fallback = std::nullopt) const {
        const std::string name = fallback ? string(key, name_of(table, *fallback)) : string(key);
        if (const auto value = value_named(table, name)) return *value;
        fail_unknown(key, what, name, names_of(table));
    }
    // An array of such names; absent: `fallback`.
    template <class Value, std::size_t N>
    std::vector<Value> nameds(std::string_view key, const NamedValue<Value> (&table)[N], std::string_view what,
                              std::vector<Value> fallback = {}) const {
        if (!has(key)) return fallback;
        std::vector<Value> values;
        for (const std::string& name : strings(key)) {
            const auto value = value_named(table, name);
            if (!value) fail_unknown(key, what, name, names_of(table));
            values.push_back(*value);
        }
        return values;
    }
    // A 3-array, or one number meaning all three components.
    glm::vec3 vec3(std::string_view key) const;
    glm::dvec3 dvec3(std::string_view key) const;
    glm::dvec3 dvec3(std::string_view key, glm::dvec3 fallback) const;
    glm::vec3 vec3(std::string_view key, glm::vec3 fallback) const;
    std::vector<glm::vec3> vec3s(std::string_view key) const;
    std::optional<TableReader> table(std::string_view key) const;
    std::vector<TableReader> tables(std::string_view key) const;  // array of tables; absent: empty
    // Keys of a free-form table (e.g. defines), marking them used.
    std::vector<std::string> keys() const;
    const toml::node& node(std::string_view key) const;
    // A number node read under `key`: finite and within float range, or fail_at.
    double number_at(const toml::node& node, std::string_view key) const;
    glm::dvec3 dvec3_at(const toml::node& node, std::string_view key) const;

    // Unknown keys are errors: a typo must never silently fall back to a default.
    void finish() const;

    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    // "unknown <what> '<name>'; known: <known>"
    [[noreturn]] void fail_unknown(std::string_view key, std::string_view what, const std::string& name, const std::string& known) const {
        fail(key, "unknown " + std::string(what) + " '" + name + "'; known: " + known);
    }
    [[noreturn]] void fail_at(const toml::node& node, std::string_view key, const std::string& message) const;
    std::string where(std::string_view key) const;  // "file:line: key 'a.b'"

    const std::filesystem::path& file() const { return file_; }
    std::string dotted(std::string_view key) const;

private:
    const toml::node* find(std::string_view key) const;
    std::string line_of(const toml::node& node) const;

    const toml::table* table_;
    std::filesystem::path file_;
    std::string prefix_;
    mutable std::set<std::string, std::less<>> used_;
};

}  // namespace litbench
