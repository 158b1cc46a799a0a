#include "draw/variant_mix.hpp"

namespace litbench {

ProgramMix variant_mix(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                                      const VariantSpec& variant) {
    const PreparedCase prepared =
        prepare_case(catalogue, paths, gl43_minimum_limits, {.scene = variant.scenes.front(), .variant = variant.id});
    return mixes.of(prepared.sources);
}

bool light_count_in_code(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                         const VariantSpec& variant) {
    const auto code_at = [&](int lights) {
        const RenderCase request{.scene = variant.scenes.front(), .variant = variant.id, .light_count = lights};
        return mixes.fragment_code(prepare_case(catalogue, paths, gl43_minimum_limits, request).sources);
    };
    return code_at(2) != code_at(3);
}

}  // namespace litbench
