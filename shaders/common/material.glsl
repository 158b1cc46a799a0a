// The lecture's material: ambient, diffuse, specular reflectivity and the
// specular exponent f.
uniform struct MaterialInfo {
    vec3 Ka;
    vec3 Kd;
    vec3 Ks;
    float Shininess;
} Material;
