// Deformation 2 of 3: landmark enhancement (thesis ch. 4), in the undeformed ENU frame after
// the LOA transition. The GLSL twin of runtime/src/landmarks/Landmarks.cpp (landmarkSqueeze).
// Include-only chunk; needs chunks/landmark_block.glsl and chunks/feature.glsl.

// Landmark vertices scale by s about the footprint centroid on the ground (height too), then
// move by the displacement. Other objects inside a zone move as a whole (computed at their
// centre, so they keep their shape) and shrink; several landmarks average the translations
// and multiply the scales. Blocks are left alone here (clipped in the fragment stage).
vec3 landmarkEnhance(vec3 positionEnu, Feature f, uint featureId) {
    int n = u_lmCount.x;
    if (n == 0 || f.kind == 3 || f.kind == 4 || f.kind == 5 || f.kind == 7 || f.kind == 8) return positionEnu;
    float id = float(featureId);
    if (f.kind == 2) {
        for (int k = 0; k < LOAMAP_MAX_LANDMARKS; ++k) {
            if (k >= n) break;
            if (abs(u_lmOrigin[k].x - id) < 0.5) {
                vec2 c0 = u_lmOrigin[k].yz;
                float s = u_lmCentre[k].w;
                return vec3(u_lmCentre[k].xy + s * (positionEnu.xy - c0), positionEnu.z * s);
            }
        }
        return positionEnu;
    }
    if (f.kind == 1 && u_lmCount.y == 1) return positionEnu;
    float zeta = u_lmParams.x;
    vec2 sumT = vec2(0.0);
    float scale = 1.0;
    float hits = 0.0;
    for (int k = 0; k < LOAMAP_MAX_LANDMARKS; ++k) {
        if (k >= n) break;
        vec4 c = u_lmCentre[k];
        float r = c.z, s = c.w;
        vec2 v = f.centreEnu - c.xy;
        float rho = length(v);
        float zone = zeta * s * r;
        if (s <= 1.0001 || r <= 0.0 || rho >= zone) continue;
        vec2 nrm = rho > 1e-4 ? v / rho : vec2(1.0, 0.0);
        float rho2 = rho <= r ? s * r : s * r + (rho - r) * s * (zeta - 1.0) / (zeta * s - 1.0);
        sumT += nrm * (rho2 - rho);
        scale *= clamp(rho / zone, 1.0 / (zeta * s), 1.0);
        hits += 1.0;
    }
    if (hits == 0.0) return positionEnu;
    vec2 t = sumT / hits;
    return vec3(f.centreEnu + t + (positionEnu.xy - f.centreEnu) * scale, positionEnu.z * scale);
}
