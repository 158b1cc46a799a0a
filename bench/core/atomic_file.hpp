#pragma once
// Results are never half-written: write to a hidden sibling with the same
// extension (OpenImageIO picks the format from it), sync it to disk, rename
// it over the target, and sync the folder.
#include <filesystem>
#include <functional>

namespace litbench {

// Calls write(temporary_path); on success syncs and renames it to `file`, on
// any exception (a failed sync included) removes it and rethrows. Parent
// folders are created.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path&)>& write);

}  // namespace litbench
