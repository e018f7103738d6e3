// Deformation 3 of 3: non-linear projection (thesis 4.5.3): the ground bends along a curve
// C(d) of ground distance d ahead of the origin. The GLSL twin of
// runtime/src/render/NonLinearView.cpp (tested to agree to 1e-4 m). Include-only chunk.
#include "chunks/bend_block.glsl"

// Curve point (xy) and normal (zw) at ground distance d; theta out.
vec4 bendCurve(float d, out float theta) {
    float s0 = u_bendParams.x, R = u_bendParams.y, alpha = u_bendParams.z, sigma = u_bendParams.w;
    theta = 0.0;
    if (d <= s0) return vec4(d, 0.0, 0.0, 1.0);
    float len = R * alpha;
    if (d <= s0 + len) {
        theta = (d - s0) / R;
        return vec4(s0 + R * sin(theta), sigma * R * (1.0 - cos(theta)), -sigma * sin(theta), cos(theta));
    }
    theta = alpha;
    vec2 end = vec2(s0 + R * sin(alpha), sigma * R * (1.0 - cos(alpha)));
    vec2 c = end + vec2(cos(alpha), sigma * sin(alpha)) * (d - s0 - len);
    return vec4(c, -sigma * sin(alpha), cos(alpha));
}

// WITHOUT_BEND: a program for frames without a bend (render/MapPrograms.h) has no code for it.
vec3 nonLinearProject(vec3 positionEnu, inout vec3 normalEnu) {
#ifdef WITHOUT_BEND
    return positionEnu;
#else
    if (u_bendEnabled == 0) return positionEnu;
    vec3 rel = positionEnu - u_bendOrigin;
    vec3 right = cross(u_bendForward, vec3(0.0, 0.0, 1.0));
    float d = dot(rel, u_bendForward);
    if (d <= u_bendParams.x) return positionEnu; // behind the camera or in the focus section
    float l = dot(rel, right), h = rel.z;
    float theta;
    vec4 cn = bendCurve(d, theta);
    float fx = cn.x + h * cn.z, uz = cn.y + h * cn.w;
    // Shading normals rotate by sigma*theta about r̂.
    float a = u_bendParams.w * theta;
    float nf = dot(normalEnu, u_bendForward), nr = dot(normalEnu, right), nu = normalEnu.z;
    float c = cos(a), s = sin(a);
    normalEnu = nr * right + (c * nf - s * nu) * u_bendForward + vec3(0.0, 0.0, s * nf + c * nu);
    return u_bendOrigin + l * right + fx * u_bendForward + vec3(0.0, 0.0, uz);
#endif
}
