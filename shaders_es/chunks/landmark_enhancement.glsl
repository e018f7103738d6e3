// Deformation 2 of 3: landmark enhancement (issue 5 fills this in; identity for now).
// Works in the undeformed ENU frame, after the LOA transition. Include-only chunk.
vec3 landmarkEnhance(vec3 positionEnu, Feature f) {
    return positionEnu;
}
