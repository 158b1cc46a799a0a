#pragma once
// Puts float targets on the window through shaders/present.{vert,frag}: the
// same sRGB encoding as write_image's PNG path, so the window's 8-bit pixels
// are what `litbench render -o x.png` writes. Two slots: the viewed variant
// and what it is compared with (another variant or the float64 reference).
#include <array>

#include "gl/objects.hpp"
#include "image/encoded_image.hpp"
#include "program/program.hpp"
#include "reference/reference_shading.hpp"
#include "spec/catalogue.hpp"

namespace litbench::view {

enum class Slot { primary, secondary };

enum class Layout {
    single,      // the primary slot
    split,       // primary left, secondary right
    difference,  // |primary - secondary| times the amplification
};

class Presenter {
public:
    Presenter(const DataPaths& paths, int width, int height);

    // Copies the colour of the bound read framebuffer (a LiveCase just drawn) into `slot`.
    void capture(Slot slot);
    void load_reference(const ReferenceImage& reference);  // into the secondary slot

    // Draws into the window's back buffer.
    void present(Layout layout, float amplification, int window_width, int window_height) const;
    // The back buffer as presented, row 0 at the top; call before swapping.
    EncodedImage read_back_buffer(int window_width, int window_height) const;

private:
    struct SlotTarget {
        GlTexture texture;
        GlFramebuffer framebuffer;
    };

    int width_, height_;
    ShaderProgram program_;
    GlVertexArray empty_vertex_array_;  // core profile draws need one bound, even with no attributes
    std::array<SlotTarget, 2> slots_;
};

}  // namespace litbench::view
