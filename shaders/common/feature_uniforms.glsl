// The scene's feature set as uniforms (SceneFeatures on the host), for the
// uber-shader: every branch on it takes the same way for a whole draw.
uniform struct FeatureFlags {
    int Spot;
    int Attenuation;
    int Fog;
    int Specular;
} Features;
