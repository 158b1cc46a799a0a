// The lecture's toon input: sDotN = max(dot(s, n), 0). At exactly 1 it
// reaches a (levels+1)-th band.
float toon_input(float s_dot_n) { return max(s_dot_n, 0.0); }
