#pragma once
// `litbench check`: every variant on each of its scenes through the image
// gates and against the float64 reference, then every declared relation
// between variants that share a scene.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compare/image_diff.hpp"
#include "compare/image_gates.hpp"
#include "gl/context.hpp"
#include "reference/reference_shading.hpp"
#include "spec/catalogue.hpp"

namespace litbench {

struct CheckOptions {
    std::string filter;  // regex on variant ids; empty: all
    std::string family;  // only this family's variants; empty: all
    int width = 800, height = 600;
    std::optional<std::filesystem::path> images_dir;  // --images: PNG, EXR and heatmaps go here
};

struct VariantCheck {
    std::string variant, scene;
    ImageGates gates;
    ReferenceError error;
};

struct PairCheck {
    std::string a, b, scene;
    RelationKind kind;
    PairVerdict verdict;
    bool gated() const { return kind != RelationKind::approximates; }
};

struct CheckReport {
    std::vector<VariantCheck> variants;
    std::vector<PairCheck> pairs;
    bool pass() const;
};

using Progress = std::function<void(const std::string& line)>;

// The variants --filter and --family select; InputError for a malformed filter.
std::vector<const VariantSpec*> checked_variants(const Catalogue& catalogue, const CheckOptions& options);

CheckReport check_catalogue(GlContext& context, const Catalogue& catalogue, const DataPaths& paths,
                            const CheckOptions& options, const Progress& progress = {});

}  // namespace litbench
