#pragma once
// Offscreen framebuffer: GL_RGBA32F colour (numerics, not display) plus a
// 32-bit float depth buffer. No MSAA, no dithering, so identical arithmetic
// gives identical pixels.
#include <vector>

#include "gl/objects.hpp"
#include "image/image.hpp"

namespace litbench {

class RenderTarget {
public:
    // More than one colour attachment: a G-buffer (location N writes attachment N).
    RenderTarget(int width, int height, int colour_attachments = 1);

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
