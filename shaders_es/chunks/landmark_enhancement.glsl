// Deformation 2 of 3: landmark enhancement (thesis ch. 4), in the undeformed ENU frame after
// the LOA transition. Include-only chunk; needs chunks/feature.glsl.
//
// Every deformation of this stage is per object, "computed at its centre" (thesis 4.5.2): a
// landmark scales by s about its footprint centroid and moves by its displacement; another
// object inside a distortion zone moves as a whole and shrinks. The CPU computes one
// (translation, scale) per affected feature each frame (runtime/src/landmarks/Landmarks.cpp,
// the single definition) into u_deform, so a vertex costs one texel fetch however many
// landmarks are active.
//   texel id: translation x, y (m), uniform scale, and for a block a zone may clip: 1 + that
//   zone, or LOAMAP_ANY_ZONE where several may (0: none)
uniform highp sampler2D u_deform;

vec3 landmarkEnhance(vec3 positionEnu, Feature f, uint featureId, out float clipCandidate) {
    vec4 d = texelFetch(u_deform, featureTexelAt(int(featureId)), 0);
    clipCandidate = d.w;
    if (d.z == 1.0 && d.x == 0.0 && d.y == 0.0) return positionEnu;
    return vec3(f.centreEnu + d.xy + (positionEnu.xy - f.centreEnu) * d.z, f.groundM + (positionEnu.z - f.groundM) * d.z);
}
