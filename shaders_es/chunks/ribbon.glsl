// A ribbon along a polyline, as wide as widthPx on screen where the camera is and never
// narrower than minWidthM on the ground: each point is two vertices, one on each side; joins
// are mitred. The route overlay and the roads' minimum width draw with it. Include-only chunk;
// needs chunks/frame_block.glsl (the eye).
uniform float u_metresPerPxAt1M; // 2 tan(fov / 2) / viewport height: a pixel's size 1 m away

vec2 ribbonLeftNormal(vec2 d) {
    float l = length(d);
    return l > 1e-6 ? vec2(-d.y, d.x) / l : vec2(0.0);
}

// `point` moved to its side (-1 left, +1 right) of the line previous -> point -> next.
vec3 ribbonVertex(vec3 point, vec3 previous, vec3 next, float side, float widthPx,
                  float minWidthM) {
    vec2 n0 = ribbonLeftNormal(point.xy - previous.xy);
    vec2 n1 = ribbonLeftNormal(next.xy - point.xy);
    vec2 n = n0 + n1;
    n = length(n) > 1e-6 ? normalize(n) : (length(n1) > 0.0 ? n1 : n0);
    // Mitre: keep the ribbon's width across the join, at most twice it at sharp corners.
    float along = max(dot(n, length(n1) > 0.0 ? n1 : n0), 0.5);
    float widthM = max(widthPx * u_metresPerPxAt1M * distance(u_eyeEnu, point), minWidthM);
    return point + vec3(-side * n * (0.5 * widthM / along), 0.0);
}
