// The lecture's FogInfo, plus a density for the exponential forms.
uniform struct FogInfo {
    float MaxDist;
    float MinDist;
    vec3 Color;
    float Density;
} Fog;
