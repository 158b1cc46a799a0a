#include "shipped_data.hpp"

namespace litbench::testing {

const DataPaths& data() {
    static const DataPaths paths = data_paths(LITBENCH_DATA_DIR);
    return paths;
}

const Catalogue& catalogue() {
    static const Catalogue loaded = load_catalogue(data());
    return loaded;
}

}  // namespace litbench::testing
