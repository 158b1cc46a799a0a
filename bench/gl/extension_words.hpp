#pragma once
// Words in the space-separated lists EGL and GL answer with, and names
// compared without case: shared by the context and the device choice.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace litbench {

inline bool has_word(const char* list, std::string_view word) {
    if (list == nullptr) return false;
    std::string_view all(list);
    for (std::size_t at = all.find(word); at != std::string_view::npos; at = all.find(word, at + 1)) {
        const bool starts = at == 0 || all[at - 1] == ' ';
        const bool ends = at + word.size() == all.size() || all[at + word.size()] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

inline std::string lower(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

}  // namespace litbench
