#pragma once
// One table per record drives both directions of its JSON, so a field cannot
// be written and forgotten on reading, or read under another name than it was
// written. A table is a list of fields, each a key and a member; the member's
// type says how it is coded:
//   double               a number; infinity is written as null (JSON has none)
//   integers             checked to fit, never cast unchecked
//   std::optional<T>     the key is absent where there is no value
//   std::vector, map     arrays and objects of the above
//   a record with fields_of(std::type_identity<T>)  a nested object
// A field `since` a version of the format may be absent on reading: older
// files keep the member's default.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/name_table.hpp"

namespace litbench::json_fields {

using nlohmann::json;

// "results.json: benchmarks[3]: key 'ratio'": where a value is, for messages.
inline std::string key_at(const std::string& where, const std::string& key) { return fmt::format("{}: key '{}'", where, key); }

// "results.json: benchmarks[3]: noise_history[0]": an element of the value at `what`.
inline std::string element_at(const std::string& what, std::size_t i) {
    const std::size_t key = what.rfind(": key '");
    if (key == std::string::npos || what.back() != '\'') return fmt::format("{}[{}]", what, i);
    return fmt::format("{}: {}[{}]", what.substr(0, key), what.substr(key + 7, what.size() - key - 8), i);
}

template <class T>
struct Coder;

template <class T>
concept Record = requires(std::type_identity<T> t) { fields_of(t); };

template <class T>
    requires std::is_floating_point_v<T>
struct Coder<T> {
    static json write(T v) { return std::isfinite(v) ? json(v) : json(nullptr); }
    static T read(const json& v, const std::string& what) {
        if (v.is_null()) return std::numeric_limits<T>::infinity();
        if (!v.is_number()) throw InputError(fmt::format("{} has the wrong type ({}), expected a number", what, v.type_name()));
        const T x = v.get<T>();
        // A number overflowing double parses as inf.
        if (!std::isfinite(x)) throw InputError(fmt::format("{} must be a finite number", what));
        return x;
    }
};

// nlohmann would cast a float or a negative number to an integer unchecked.
template <class T>
    requires(std::is_integral_v<T> && !std::is_same_v<T, bool>)
struct Coder<T> {
    static json write(T v) { return v; }
    static T read(const json& v, const std::string& what) {
        if (!v.is_number()) throw InputError(fmt::format("{} has the wrong type ({}), expected a number", what, v.type_name()));
        const bool fits = v.is_number_unsigned() ? std::in_range<T>(v.get<std::uint64_t>())
                                                 : v.is_number_integer() && std::in_range<T>(v.get<std::int64_t>());
        if (!fits)
            throw InputError(fmt::format("{} must be an integer within [{}, {}], got {}", what, std::numeric_limits<T>::min(),
                                         std::numeric_limits<T>::max(), v.dump()));
        return static_cast<T>(v.is_number_unsigned() ? v.get<std::uint64_t>() : v.get<std::int64_t>());
    }
};

template <class T>
struct TypedCoder {
    static json write(const T& v) { return v; }
    static T read(const json& v, const std::string& what) {
        if (!matches(v)) throw InputError(fmt::format("{} has the wrong type ({})", what, v.type_name()));
        return v.get<T>();
    }
    static bool matches(const json& v) {
        if constexpr (std::is_same_v<T, bool>) return v.is_boolean();
        else if constexpr (std::is_same_v<T, std::string>) return v.is_string();
        else return true;  // json: any value
    }
};
template <>
struct Coder<bool> : TypedCoder<bool> {};
template <>
struct Coder<std::string> : TypedCoder<std::string> {};
template <>
struct Coder<json> : TypedCoder<json> {};

template <class T>
struct Coder<std::vector<T>> {
    static json write(const std::vector<T>& v) {
        json out = json::array();
        for (const T& x : v) out.push_back(Coder<T>::write(x));
        return out;
    }
    static std::vector<T> read(const json& v, const std::string& what) {
        if (!v.is_array()) throw InputError(fmt::format("{} has the wrong type ({}), expected an array", what, v.type_name()));
        std::vector<T> out;
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(Coder<T>::read(v[i], element_at(what, i)));
        return out;
    }
};

template <class T>
struct Coder<std::map<std::string, T>> {
    static json write(const std::map<std::string, T>& v) {
        json out = json::object();
        for (const auto& [k, x] : v) out[k] = Coder<T>::write(x);
        return out;
    }
    static std::map<std::string, T> read(const json& v, const std::string& what) {
        if (!v.is_object()) throw InputError(fmt::format("{} has the wrong type ({}), expected an object", what, v.type_name()));
        std::map<std::string, T> out;
        for (const auto& [k, x] : v.items()) out[k] = Coder<T>::read(x, fmt::format("{}.{}", what, k));
        return out;
    }
};

template <class A, class B>
struct Coder<std::pair<A, B>> {
    static json write(const std::pair<A, B>& v) { return json::array({Coder<A>::write(v.first), Coder<B>::write(v.second)}); }
    static std::pair<A, B> read(const json& v, const std::string& what) {
        if (!v.is_array() || v.size() != 2) throw InputError(what + " must be a pair [a, b]");  // noise_history's [seconds, noise]
        return {Coder<A>::read(v[0], what), Coder<B>::read(v[1], what)};
    }
};

template <class Owner>
struct Field {
    std::vector<std::string> keys;  // what it writes: its key, or each of a flat record's
    std::function<void(const Owner&, json&)> write;
    std::function<void(Owner&, const json&, const std::string&)> read;  // given the object that holds the key
};

template <class Owner>
using Fields = std::vector<Field<Owner>>;

template <class Owner>
json write_fields(const Owner& owner, const Fields<Owner>& fields) {
    json out = json::object();
    for (const Field<Owner>& f : fields) f.write(owner, out);
    return out;
}

template <class Owner>
void read_fields(Owner& owner, const json& object, const Fields<Owner>& fields, const std::string& where) {
    if (!object.is_object()) throw InputError(fmt::format("{}: expected an object, got {}", where, object.type_name()));
    for (const Field<Owner>& f : fields) f.read(owner, object, where);
}

template <Record T>
struct Coder<T> {
    static json write(const T& v) { return write_fields(v, fields_of(std::type_identity<T>{})); }
    static T read(const json& v, const std::string& what) {
        T out{};
        read_fields(out, v, fields_of(std::type_identity<T>{}), what);
        return out;
    }
};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

// Whether a reader must find the key: `required` since the format began,
// `since` a later version (older files lack it and keep the default).
enum class Presence { required, since };

template <class Owner, class T>
Field<Owner> field(const char* key, T Owner::*member, Presence presence = Presence::required) {
    const auto write = [key, member](const Owner& o, json& j) {
        if constexpr (is_optional<T>::value) {
            if (o.*member) j[key] = Coder<typename T::value_type>::write(*(o.*member));
        } else {
            j[key] = Coder<T>::write(o.*member);
        }
    };
    const auto read = [key, member, presence](Owner& o, const json& j, const std::string& where) {
        if (!j.contains(key)) {
            if (presence == Presence::required && !is_optional<T>::value)
                throw InputError(fmt::format("{}: missing key '{}'", where, key));
            return;
        }
        if constexpr (is_optional<T>::value) o.*member = Coder<typename T::value_type>::read(j.at(key), key_at(where, key));
        else o.*member = Coder<T>::read(j.at(key), key_at(where, key));
    };
    return {{key}, write, read};
}

// A closed set's name, read through its table.
template <class Owner, class Value, std::size_t N>
Field<Owner> named_field(const char* key, Value Owner::*member, const NamedValue<Value> (&names)[N],
                         Presence presence = Presence::required) {
    const auto write = [key, member, &names](const Owner& o, json& j) { j[key] = name_of(names, o.*member); };
    const auto read = [key, member, presence, &names](Owner& o, const json& j, const std::string& where) {
        if (!j.contains(key)) {
            if (presence == Presence::required) throw InputError(fmt::format("{}: missing key '{}'", where, key));
            return;
        }
        const std::string name = Coder<std::string>::read(j.at(key), key_at(where, key));
        const std::optional<Value> value = value_named(names, name);
        if (!value) throw InputError(fmt::format("{} is '{}', expected one of: {}", key_at(where, key), name, names_of(names)));
        o.*member = *value;
    };
    return {{key}, write, read};
}

// An optional record's fields flat in its owner's object, not nested (as
// Google Benchmark's readers and older files have them): all absent where
// there is none, and one there where the first field's key is.
template <class Owner, class Part>
Field<Owner> flat_record(std::optional<Part> Owner::*member, Fields<Part> parts) {
    const std::string marker = parts.at(0).keys.at(0);
    const auto write = [member, parts](const Owner& o, json& j) {
        if (o.*member) j.update(write_fields(*(o.*member), parts));
    };
    const auto read = [member, parts, marker](Owner& o, const json& j, const std::string& where) {
        if (!j.contains(marker)) return;
        Part part{};
        read_fields(part, j, parts, where);
        o.*member = part;
    };
    std::vector<std::string> keys;
    for (const Field<Part>& p : parts) keys.insert(keys.end(), p.keys.begin(), p.keys.end());
    return {keys, write, read};
}

// Written for other tools (Google Benchmark's schema) from what the table
// already holds, so never read back.
template <class Owner>
Field<Owner> derived_field(const char* key, std::function<json(const Owner&)> value) {
    return {{key}, [key, value](const Owner& o, json& j) { j[key] = value(o); }, [](Owner&, const json&, const std::string&) {}};
}

}  // namespace litbench::json_fields
