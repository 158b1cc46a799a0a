#include "spec/toml_reader.hpp"

#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

std::string type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        default: return "a date or time";
    }
}

}  // namespace

TableReader::TableReader(const toml::table& table, std::filesystem::path file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

toml::table TableReader::parse_file(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) throw InputError(fmt::format("{}: no such file", file.string()));
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                     e.source().begin.column, e.description()));
    }
}

std::string TableReader::dotted(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::string TableReader::line_of(const toml::node& node) const {
    const auto line = node.source().begin.line;
    // A node moved in from another file (a stress case's override) names that file.
    const std::string file = node.source().path ? *node.source().path : file_.string();
    return line > 0 ? fmt::format("{}:{}", file, line) : file;
}

std::string TableReader::where(std::string_view key) const {
    const toml::node* n = find(key);
    return fmt::format("{}: key '{}'", line_of(n ? *n : static_cast<const toml::node&>(*table_)), dotted(key));
}

void TableReader::fail(std::string_view key, const std::string& message) const {
    throw InputError(fmt::format("{}: {}", where(key), message));
}

void TableReader::fail_at(const toml::node& node, std::string_view key, const std::string& message) const {
    throw InputError(fmt::format("{}: key '{}': {}", line_of(node), dotted(key), message));
}

const toml::node* TableReader::find(std::string_view key) const { return table_->get(key); }

const toml::node& TableReader::node(std::string_view key) const {
    const toml::node* n = find(key);
    if (n == nullptr) fail(key, "is required");
    used_.emplace(key);
    return *n;
}

double TableReader::number_at(const toml::node& n, std::string_view key) const {
    const auto v = n.value<double>();
    if (!v || !(n.is_integer() || n.is_floating_point())) fail_at(n, key, "expected a number, got " + type_name(n));
    // TOML allows nan and inf; every number here ends up a GPU float, so the
    // float range is the limit (1e38 still passes: stress cases need it).
    if (!std::isfinite(*v) || std::abs(*v) > std::numeric_limits<float>::max())
        fail_at(n, key, fmt::format("must be a finite number within float range (|x| <= {:.3g}), got {}",
                                    std::numeric_limits<float>::max(), *v));
    return *v;
}

double TableReader::number(std::string_view key) const { return number_at(node(key), key); }

double TableReader::number(std::string_view key, double fallback) const { return has(key) ? number(key) : fallback; }

int TableReader::integer(std::string_view key) const {
    const toml::node& n = node(key);
    // Type first: toml++ converts a float node to int64 unchecked (undefined past its range; found by fuzzing).
    if (!n.is_integer()) fail_at(n, key, "expected an integer, got " + type_name(n));
    const std::int64_t v = *n.value<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        fail_at(n, key, fmt::format("{} is out of range for an integer", v));
    return static_cast<int>(v);
}

int TableReader::integer(std::string_view key, int fallback) const { return has(key) ? integer(key) : fallback; }

bool TableReader::boolean(std::string_view key, bool fallback) const {
    if (!has(key)) return fallback;
    const toml::node& n = node(key);
    if (auto v = n.value<bool>()) return *v;
    fail_at(n, key, "expected true or false, got " + type_name(n));
}

std::string TableReader::string(std::string_view key) const {
    const toml::node& n = node(key);
    if (auto v = n.value<std::string>(); v && n.is_string()) return *v;
    fail_at(n, key, "expected a string, got " + type_name(n));
}

std::string TableReader::string(std::string_view key, std::string fallback) const {
    return has(key) ? string(key) : fallback;
}

std::vector<std::string> TableReader::strings(std::string_view key) const {
    if (!has(key)) return {};
    const toml::node& n = node(key);
    if (n.is_string()) return {*n.value<std::string>()};
    const toml::array* array = n.as_array();
    if (array == nullptr) fail_at(n, key, "expected a string or an array of strings, got " + type_name(n));
    std::vector<std::string> out;
    for (const toml::node& item : *array) {
        if (!item.is_string()) fail_at(item, key, "expected strings only, found " + type_name(item));
        out.push_back(*item.value<std::string>());
    }
    return out;
}

glm::dvec3 TableReader::dvec3_at(const toml::node& n, std::string_view key) const {
    if (n.is_integer() || n.is_floating_point()) return glm::dvec3(number_at(n, key));
    const toml::array* array = n.as_array();
    if (array == nullptr || array->size() != 3)
        fail_at(n, key, "expected three numbers [x, y, z] or one number, got " + type_name(n));
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        const toml::node& c = *array->get(static_cast<std::size_t>(i));
        if (!(c.is_integer() || c.is_floating_point())) fail_at(c, key, "expected numbers only, found " + type_name(c));
        out[i] = number_at(c, key);
    }
    return out;
}

glm::dvec3 TableReader::dvec3(std::string_view key) const { return dvec3_at(node(key), key); }

glm::dvec3 TableReader::dvec3(std::string_view key, glm::dvec3 fallback) const { return has(key) ? dvec3(key) : fallback; }

glm::vec3 TableReader::vec3(std::string_view key) const { return glm::vec3(dvec3(key)); }

glm::vec3 TableReader::vec3(std::string_view key, glm::vec3 fallback) const { return has(key) ? vec3(key) : fallback; }

std::vector<glm::vec3> TableReader::vec3s(std::string_view key) const {
    if (!has(key)) return {};
    const toml::node& n = node(key);
    const toml::array* array = n.as_array();
    if (array == nullptr) fail_at(n, key, "expected an array of [x, y, z], got " + type_name(n));
    std::vector<glm::vec3> out;
    for (std::size_t i = 0; i < array->size(); ++i)
        out.emplace_back(dvec3_at(*array->get(i), fmt::format("{}[{}]", key, i)));
    return out;
}

std::optional<TableReader> TableReader::table(std::string_view key) const {
    if (!has(key)) return std::nullopt;
    const toml::node& n = node(key);
    const toml::table* t = n.as_table();
    if (t == nullptr) fail_at(n, key, "expected a table, got " + type_name(n));
    return TableReader(*t, file_, dotted(key));
}

std::vector<TableReader> TableReader::tables(std::string_view key) const {
    if (!has(key)) return {};
    const toml::node& n = node(key);
    const toml::array* array = n.as_array();
    // `key = []` is zero tables (a stress case removing every light).
    if (array == nullptr || !(array->empty() || array->is_array_of_tables()))
        fail_at(n, key, fmt::format("expected [[{}]] tables, got {}", key, type_name(n)));
    std::vector<TableReader> out;
    for (std::size_t i = 0; i < array->size(); ++i)
        out.emplace_back(*array->get(i)->as_table(), file_, fmt::format("{}[{}]", dotted(key), i));
    return out;
}

std::vector<std::string> TableReader::keys() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : *table_) {
        out.emplace_back(k.str());
        used_.emplace(k.str());
    }
    return out;
}

void TableReader::finish() const {
    for (const auto& [k, v] : *table_)
        if (!used_.contains(k.str()))
            throw InputError(fmt::format("{}: unknown key '{}'", line_of(v), dotted(k.str())));
}

}  // namespace litbench
