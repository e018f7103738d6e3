// The city's colour fragment stage (map.frag, map_plain.frag): lit, shaded by the depth cues
// and fogged (WITHOUT_DEPTH_CUES and WITHOUT_FOG leave them out; WITHOUT_LENSES the lenses). With CUT_PER_PIXEL it also
// cuts per pixel: lenses (LensCut::Fragment), the pass a lensed fragment belongs to, and blocks
// inside a landmark's zone. A fragment stage that may discard costs a software rasterizer its
// early depth test, so the tiles nothing cuts per pixel take the plain program. Include-only
// chunk.
#include "interface.h"
#include "chunks/lighting.glsl"
#include "chunks/shadow.glsl"
#ifdef CUT_PER_PIXEL
#include "chunks/landmark_block.glsl"
#include "chunks/lens.glsl"
uniform mediump int u_blendPass;  // LOAMAP_PASS_*
uniform mediump int u_blockFloor; // 1: a block's floor (shows where a zone clips the block)
flat in int v_kind;
flat in float v_clipCandidate;
flat in highp vec3 v_lens;
#endif

#ifdef LIGHT_PER_VERTEX
in vec4 v_color; // lit
#else
in vec3 v_normalEnu;
flat in vec4 v_color;
#endif
in highp vec3 v_positionEnu;
flat in highp uint v_featureId;
in float v_aboveGroundM;
out vec4 o_color;

void main() {
    vec4 colour = v_color;
#ifdef CUT_PER_PIXEL
#ifndef WITHOUT_LENSES // else no feature is weighed per fragment: the vertex stage chose its pass
    if (v_lens.z >= 0.0) { // lenses cut per fragment
        colour.a = v_lens.x * lensFragmentAlpha(v_lens.y, int(v_lens.z + 0.5), v_positionEnu.xy);
        if (colour.a <= 0.0) discard;
    }
    bool opaque = colour.a >= 0.999;
    if (u_blendPass == LOAMAP_PASS_OPAQUE && !opaque ||
        u_blendPass == LOAMAP_PASS_TRANSLUCENT && opaque)
        discard;
#endif
    bool clipped =
        v_kind == LOAMAP_KIND_BLOCK && v_clipCandidate > 0.5 &&
        landmarkClips(v_positionEnu.xy, v_clipCandidate);
    if (clipped && u_blockFloor == 0) discard; // the floor stays (under the roof: hidden)
#endif
#ifdef LIGHT_PER_VERTEX // no cues: lit in the vertex stage
    vec3 lit = colour.rgb;
#else
    float sun = loamapSunlight(v_positionEnu, v_normalEnu);
    vec3 lit = loamapLightSun(v_normalEnu, colour.rgb, sun) * loamapContact(v_aboveGroundM, v_normalEnu);
#endif
    o_color = vec4(loamapFog(lit, v_positionEnu), colour.a);
}
