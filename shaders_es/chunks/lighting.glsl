// Directional + ambient light (Lambert). Include-only chunk.
uniform vec3 u_lightDirEnu; // unit vector towards the light, ENU
uniform float u_ambient;    // ambient term in [0, 1]

vec3 loamapLight(vec3 normalEnu, vec3 albedo) {
    float diffuse = max(dot(normalize(normalEnu), u_lightDirEnu), 0.0);
    return albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
}
