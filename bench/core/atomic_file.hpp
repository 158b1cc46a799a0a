#pragma once
// Results are never half-written: write to a hidden sibling with the same
// extension (OpenImageIO picks the format from it), then rename over the target.
#include <filesystem>
#include <functional>

namespace litbench {

// Calls write(temporary_path); on success renames it to `file`, on any
// exception removes it and rethrows. Parent folders are created.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path&)>& write);

}  // namespace litbench
