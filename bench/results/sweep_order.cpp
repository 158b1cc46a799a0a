#include "results/sweep_order.hpp"

#include <algorithm>
#include <cctype>

namespace litbench {

namespace {

std::vector<double> numbers_in(const std::string& text) {
    std::vector<double> out;
    for (std::size_t i = 0; i < text.size();) {
        if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
            ++i;
            continue;
        }
        std::size_t used = 0;
        out.push_back(std::stod(text.substr(i), &used));
        i += used;
    }
    return out;
}

}  // namespace

bool axis_value_less(const std::string& a, const std::string& b) {
    const std::vector<double> x = numbers_in(a), y = numbers_in(b);
    if (x.empty() || y.empty() || x == y) return a < b;
    return std::ranges::lexicographical_compare(x, y);
}

bool place_less(const std::string& scene_a, const std::map<std::string, std::string>& axes_a, const std::string& scene_b,
                const std::map<std::string, std::string>& axes_b) {
    if (scene_a != scene_b) return scene_a < scene_b;
    for (auto ia = axes_a.begin(), ib = axes_b.begin(); ia != axes_a.end() && ib != axes_b.end(); ++ia, ++ib) {
        if (ia->first != ib->first) return ia->first < ib->first;
        if (ia->second != ib->second) return axis_value_less(ia->second, ib->second);
    }
    return axes_a.size() < axes_b.size();
}

std::vector<std::vector<const CaseResult*>> groups_in_sweep_order(const std::vector<CaseResult>& cases) {
    std::vector<std::vector<const CaseResult*>> groups;
    std::map<std::string, std::size_t> index;
    for (const CaseResult& c : cases) {
        const auto [at, added] = index.try_emplace(c.group, groups.size());
        if (added) groups.emplace_back();
        groups[at->second].push_back(&c);
    }
    std::ranges::stable_sort(groups, [](const auto& a, const auto& b) {
        const CaseResult &x = *a.front(), &y = *b.front();
        if (x.family != y.family) return x.family < y.family;
        return place_less(x.scene, x.axes, y.scene, y.axes);
    });
    return groups;
}

}  // namespace litbench
