// The cookbook's matrix uniforms. NormalMatrix is the inverse-transpose of
// mat3(ModelViewMatrix), so non-uniform scale keeps normals perpendicular.
uniform mat4 ModelViewMatrix;
uniform mat3 NormalMatrix;
uniform mat4 MVP;
