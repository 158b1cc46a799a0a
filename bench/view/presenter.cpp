#include "view/presenter.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench::view {
namespace {

constexpr const char* vertex_stage = "present.vert";
constexpr const char* fragment_stage = "present.frag";

// The shader's Mode uniform.
GLint mode_of(Layout layout) {
    switch (layout) {
        case Layout::single: return 0;
        case Layout::split: return 1;
        case Layout::difference: return 2;
    }
    return 0;
}

std::size_t index_of(Slot slot) { return slot == Slot::primary ? 0 : 1; }

}  // namespace

Presenter::Presenter(const DataPaths& paths, int width, int height)
    : width_(width),
      height_(height),
      program_({assemble_source(paths.shaders(), vertex_stage, {}, {}),
                assemble_source(paths.shaders(), fragment_stage, {}, {})}),
      empty_vertex_array_(generate<GlVertexArray>(glGenVertexArrays)) {
    for (SlotTarget& slot : slots_) {
        slot.texture = generate<GlTexture>(glGenTextures);
        glBindTexture(GL_TEXTURE_2D, slot.texture.id());
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
        // texelFetch needs no filter, but a float texture must not ask for a linear one.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        slot.framebuffer = generate<GlFramebuffer>(glGenFramebuffers);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, slot.framebuffer.id());
        glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, slot.texture.id(), 0);
        const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw DeviceError(fmt::format("viewer RGBA32F slot {}x{} incomplete (status 0x{:x})", width, height, status));
    }
    glUseProgram(program_.id());
    glUniform1i(program_.uniform("Primary").location, 0);
    glUniform1i(program_.uniform("Secondary").location, 1);
}

void Presenter::capture(Slot slot) {
    // Same size and format: a blit is an exact copy.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, slots_[index_of(slot)].framebuffer.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void Presenter::load_reference(const ReferenceImage& reference) {
    if (reference.width != width_ || reference.height != height_)
        throw DeviceError(fmt::format("reference is {}x{}, the viewer {}x{}", reference.width, reference.height, width_, height_));
    // Row 0 of the reference is the top, of a GL texture the bottom.
    std::vector<float> rows(reference.rgb.size());
    const std::size_t stride = static_cast<std::size_t>(width_) * 3;
    for (std::size_t y = 0; y < static_cast<std::size_t>(height_); ++y)
        std::copy_n(reference.rgb.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(height_) - 1 - y) * stride),
                    stride, rows.begin() + static_cast<std::ptrdiff_t>(y * stride));
    glBindTexture(GL_TEXTURE_2D, slots_[index_of(Slot::secondary)].texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGB, GL_FLOAT, rows.data());
}

void Presenter::present(Layout layout, float amplification, int window_width, int window_height) const {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, window_width, window_height);
    // The shader encodes; a fixed-function sRGB write on top would encode twice.
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glUseProgram(program_.id());
    glUniform1i(program_.uniform("Mode").location, mode_of(layout));
    glUniform1i(program_.uniform("SplitColumn").location, width_ / 2);
    glUniform1f(program_.uniform("Amplification").location, amplification);
    glUniform2i(program_.uniform("WindowSize").location, window_width, window_height);
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
        glBindTexture(GL_TEXTURE_2D, slots_[i].texture.id());
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(empty_vertex_array_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

EncodedImage Presenter::read_back_buffer(int window_width, int window_height) const {
    EncodedImage image{window_width, window_height, 4, {}};
    const std::size_t stride = static_cast<std::size_t>(window_width) * 4;
    std::vector<std::uint8_t> rows(stride * static_cast<std::size_t>(window_height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, window_width, window_height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    // GL's row 0 is the bottom.
    image.pixels.resize(rows.size());
    for (std::size_t y = 0; y < static_cast<std::size_t>(window_height); ++y)
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(window_height) - 1 - y) * stride),
                    stride, image.pixels.begin() + static_cast<std::ptrdiff_t>(y * stride));
    return image;
}

}  // namespace litbench::view
