#pragma once
// Offscreen framebuffer: GL_RGBA32F colour (numerics, not display) plus a
// 32-bit float depth buffer. No MSAA, no dithering, so identical arithmetic
// gives identical pixels. A run on a GPU times into RGBA8 instead: there
// 128-bit pixels clear and write at a reduced rate that can dominate a
// cheap shader and compress its ratios; the frame it scores is RGBA32F.
#include <vector>

#include "core/name_table.hpp"
#include "gl/objects.hpp"
#include "image/image.hpp"

namespace litbench {

enum class ColourFormat { rgba32f, rgba8 };
inline constexpr NamedValue<ColourFormat> colour_format_names[] = {{ColourFormat::rgba32f, "RGBA32F"}, {ColourFormat::rgba8, "RGBA8"}};
inline const char* to_string(ColourFormat format) { return name_of(colour_format_names, format); }

class RenderTarget {
public:
    // More than one colour attachment: a G-buffer (location N writes attachment N).
    RenderTarget(int width, int height, int colour_attachments = 1, ColourFormat format = ColourFormat::rgba32f);

    // Binds, sets the viewport and the fixed-function state every draw assumes.
    void bind() const;
    Image read(int attachment = 0) const;  // row 0 at the top

    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    std::vector<GlTexture> colours_;
    GlRenderbuffer depth_;
    GlFramebuffer framebuffer_;
};

}  // namespace litbench
