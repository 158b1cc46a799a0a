#include "draw/variant_mix.hpp"

namespace litbench {

ProgramMix variant_mix(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                                      const VariantSpec& variant) {
    const PreparedCase prepared =
        prepare_case(catalogue, paths, gl43_minimum_limits, {.scene = variant.scenes.front(), .variant = variant.id});
    return mixes.of(prepared.sources);
}

}  // namespace litbench
