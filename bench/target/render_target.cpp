#include "target/render_target.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {

RenderTarget::RenderTarget(int width, int height, int colour_attachments, ColourFormat format)
    : width_(width),
      height_(height),
      depth_(generate<GlRenderbuffer>(glGenRenderbuffers)),
      framebuffer_(generate<GlFramebuffer>(glGenFramebuffers)) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width <= 0 || height <= 0 || width > max_size || height > max_size)
        throw InputError(fmt::format("size {}x{} is outside 1..{} on this device", width, height, max_size));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    std::vector<GLenum> draw_buffers;
    for (int i = 0; i < colour_attachments; ++i) {
        colours_.push_back(generate<GlTexture>(glGenTextures));
        glBindTexture(GL_TEXTURE_2D, colours_.back().id());
        glTexStorage2D(GL_TEXTURE_2D, 1, format == ColourFormat::rgba8 ? GL_RGBA8 : GL_RGBA32F, width, height);
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
        glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, colours_.back().id(), 0);
        draw_buffers.push_back(attachment);
    }
    glDrawBuffers(static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw DeviceError(fmt::format("{} framebuffer {}x{} incomplete (status 0x{:x})", to_string(format), width, height, status));
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // the teapot and planes are open surfaces, seen from both sides
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

Image RenderTarget::read(int attachment) const {
    Image image{width_, height_, 4, std::vector<float>(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<float> rows(image.pixels.size());
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
    // GL's row 0 is the bottom.
    const std::size_t stride = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y)
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height_ - 1 - y) * stride), stride,
                    image.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * stride));
    return image;
}

}  // namespace litbench
