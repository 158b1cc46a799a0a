#pragma once
// The shipped data tree and its catalogue, loaded once per process: shared by
// the tests and the fuzz targets, which need no GL context.
#include "spec/catalogue.hpp"

namespace litbench::testing {

const DataPaths& data();
const Catalogue& catalogue();

}  // namespace litbench::testing
