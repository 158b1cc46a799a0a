#pragma once
// Offscreen framebuffer: GL_RGBA32F colour (numerics, not display) plus a
// 32-bit float depth buffer. No MSAA, no dithering, so identical arithmetic
// gives identical pixels.
#include "gl/objects.hpp"
#include "image/image.hpp"

namespace litbench {

class RenderTarget {
public:
    RenderTarget(int width, int height);

    // Binds, sets the viewport and the fixed-function state every draw assumes.
    void bind() const;
    Image read() const;  // row 0 at the top

    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    GlTexture colour_;
    GlRenderbuffer depth_;
    GlFramebuffer framebuffer_;
};

}  // namespace litbench
