#version 430 core
// Float render targets into the 8-bit window. The encoding is write_image's
// PNG path (srgb_encode in bench/image/image.cpp) with GL_FRAMEBUFFER_SRGB
// off, so a screenshot equals `litbench render -o x.png` within rounding.
uniform sampler2D Primary;    // the variant being viewed
uniform sampler2D Secondary;  // the compared variant, or the float64 reference
uniform int Mode;             // 0: Primary; 1: split, Secondary right of SplitColumn; 2: difference
uniform int SplitColumn;      // in texels
uniform float Amplification;  // difference mode: |Primary - Secondary| times this
uniform ivec2 WindowSize;
out vec4 FragColor;

float srgb_encode(float linear) {
    const float c = clamp(linear, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

void main() {
    const ivec2 size = textureSize(Primary, 0);
    // Nearest texel: one window pixel per texel when the sizes agree.
    const ivec2 texel = ivec2(gl_FragCoord.xy) * size / WindowSize;
    vec4 colour = texelFetch(Primary, texel, 0);
    if (Mode == 1 && texel.x > SplitColumn) colour = texelFetch(Secondary, texel, 0);
    if (Mode == 1 && texel.x == SplitColumn) colour = vec4(1.0);  // the seam, so identical halves still show where it is
    if (Mode == 2) colour = vec4(abs(colour.rgb - texelFetch(Secondary, texel, 0).rgb) * Amplification, 1.0);
    // Alpha stays linear, as in write_image.
    FragColor = vec4(srgb_encode(colour.r), srgb_encode(colour.g), srgb_encode(colour.b), colour.a);
}
