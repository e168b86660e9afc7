// The share of the sky's light that reaches a surface, from the AO signal (ao_trace.comp): its
// open rays weighted by the sky's luminance in their directions (.y) over all rays so weighted
// (.z). Under a sky brighter above than below, the directions a floor or wall blocks are mostly
// the dark ones, and the unweighted open fraction (.x) would dim the sky light by them all.
// Where no ray carried any sky light (a black environment), the open fraction stands in.
#ifndef GLINT_PASSES_AO_SKY_VISIBILITY_GLSL
#define GLINT_PASSES_AO_SKY_VISIBILITY_GLSL

float skyVisibility(vec4 occlusion) {
    return occlusion.z > 0.0 ? occlusion.y / occlusion.z : occlusion.x;
}

#endif
