// Deformation 3 of 3: non-linear projection (bird's-eye / pedestrian, issue 6; identity for
// now). Include-only chunk.
vec3 nonLinearProject(vec3 positionEnu) {
    return positionEnu;
}
