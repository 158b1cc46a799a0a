#pragma once
// tinyobjloader fills a short vertex with zeros, skips faces that point past
// the vertices (or have fewer than three) and parses nan: it reports none of
// it with a line. This pass, before tinyobjloader, refuses those with file:line.
#include <string>
#include <string_view>

namespace litbench {

// InputError "<name>:<line>: ..." for the first malformed v, vn or f line.
// Returns the text for tinyobjloader: the same lines, with the material
// statements (mtllib, usemtl) emptied, since litbench reads no material file.
std::string check_obj_text(std::string_view text, const std::string& name);

}  // namespace litbench
