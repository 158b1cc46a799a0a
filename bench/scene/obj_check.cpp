#include "scene/obj_check.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

std::vector<std::string_view> split(std::string_view line, std::string_view separators) {
    std::vector<std::string_view> out;
    for (std::size_t at = line.find_first_not_of(separators); at != std::string_view::npos;
         at = line.find_first_not_of(separators, at)) {
        const std::size_t end = std::min(line.find_first_of(separators, at), line.size());
        out.push_back(line.substr(at, end - at));
        at = end;
    }
    return out;
}

class LineChecker {
public:
    LineChecker(const std::string& name) : name_(name) {}

    // Whether tinyobjloader should see the line: material statements it
    // should not (litbench takes materials from the scene).
    bool check(std::string_view line) {
        ++line_;
        if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        // tinyobjloader's own separators: only space and tab (a form feed is part of a word).
        const auto words = split(line, " \t");
        if (words.empty()) return true;
        if (words[0] == "mtllib" || words[0] == "usemtl") return false;
        if (words[0] == "v") vertices_ += coordinates(words, "vertex", 3, 7);
        else if (words[0] == "vn") normals_ += coordinates(words, "normal", 3, 3);
        else if (words[0] == "vt") texcoords_ += coordinates(words, "texture coordinate", 1, 3);
        else if (words[0] == "f") face(words);
        return true;
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(fmt::format("{}:{}: {}", name_, line_, message));
    }

    // Returns 1: one more element defined.
    int coordinates(const std::vector<std::string_view>& words, const char* what, std::size_t minimum, std::size_t maximum) {
        const std::size_t count = words.size() - 1;
        if (count < minimum || count > maximum)
            fail(fmt::format("a {} needs {} numbers, this line has {}", what,
                             minimum == maximum ? fmt::format("{}", minimum) : fmt::format("{} to {}", minimum, maximum), count));
        double length = 0;
        for (std::size_t i = 1; i < words.size(); ++i) {
            // from_chars takes no '+' sign; OBJ writers sometimes do.
            const std::string_view number = words[i].starts_with('+') ? words[i].substr(1) : words[i];
            double value = 0;
            const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
            if (number.empty() || ec != std::errc() || end != number.data() + number.size() || !std::isfinite(value))
                fail(fmt::format("{} coordinate '{}' is not a finite number", what, words[i]));
            length += value * value;
        }
        if (words[0] == "vn" && length == 0) fail("a normal has zero length");
        return 1;
    }

    // 1-based, or negative counting back from the last one defined above.
    void reference(std::string_view text, long long defined, const char* what) {
        long long index = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
        if (ec != std::errc() || end != text.data() + text.size() || index == 0)
            fail(fmt::format("face {} index '{}' is not a non-zero integer", what, text));
        if (index > defined || -index > defined)
            fail(fmt::format("face refers to {} {}, but {} defined above", what, index,
                             defined == 0 ? "none is" : defined == 1 ? "only 1 is" : fmt::format("only {} are", defined)));
    }

    void face(const std::vector<std::string_view>& words) {
        if (words.size() < 4) fail(fmt::format("a face needs at least 3 vertices, this one has {}", words.size() - 1));
        for (std::size_t i = 1; i < words.size(); ++i) {
            const std::string_view corner = words[i];
            const auto first = corner.find('/');
            reference(corner.substr(0, first), vertices_, "vertex");
            if (first == std::string_view::npos) continue;
            const auto second = corner.find('/', first + 1);
            const auto texcoord = corner.substr(first + 1, second == std::string_view::npos ? corner.npos : second - first - 1);
            if (!texcoord.empty()) reference(texcoord, texcoords_, "texture coordinate");
            if (second != std::string_view::npos) reference(corner.substr(second + 1), normals_, "normal");
        }
    }

    const std::string& name_;
    long long line_ = 0;
    long long vertices_ = 0, normals_ = 0, texcoords_ = 0;
};

}  // namespace

// Lines end where tinyobjloader's end: at \n, \r or \r\n, so that both count
// the same vertices (a disagreement once let a relative index past the end).
std::string check_obj_text(std::string_view text, const std::string& name) {
    LineChecker checker(name);
    std::string geometry;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = std::min(text.find_first_of("\r\n", at), text.size());
        const std::size_t next = std::min(end + (text.substr(end, 2) == "\r\n" ? 2 : 1), text.size());
        if (checker.check(text.substr(at, end - at))) geometry += text.substr(at, end - at);
        geometry += text.substr(end, next - end);  // the line's end stays, so tinyobjloader counts lines alike
        at = next;
    }
    return geometry;
}

}  // namespace litbench
