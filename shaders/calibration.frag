#version 430 core
// GPU-bound by construction: the timer is validated on this pass, whose cost
// per pixel grows with Iterations while its submission (one draw) does not.
uniform int Iterations;
out vec4 FragColor;

void main() {
    vec2 x = gl_FragCoord.xy * 1e-3;
    for (int i = 0; i < Iterations; ++i) x = fract(x * 1.618034 + vec2(0.318, 0.577));
    FragColor = vec4(x, 0.0, 1.0);
}
