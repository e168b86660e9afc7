// The sun's shadow map: an orthographic view along the sun direction, fitted across to the
// camera's view up to `shadows.map_distance` and along to the scene's bounding sphere (casters
// outside the view still cast). Light-space coordinates: xy in [-1, 1] across the map, z the
// distance from the sun-side plane of the sphere in scene units.
#ifndef GLINT_PASSES_SHADOW_MAP_GLSL
#define GLINT_PASSES_SHADOW_MAP_GLSL

struct SunView {
    vec4 tangent;   // xyz: unit, across the map's x
    vec4 bitangent; // xyz: unit, across the map's y
    vec4 direction; // xyz: unit direction to the sun, w: the scene's radius along it
    vec4 centre;    // xyz: centre of the map's box, w: half its width
};

vec3 sunLightSpace(SunView view, vec3 p) {
    vec3 d = p - view.centre.xyz;
    return vec3(dot(d, view.tangent.xyz) / view.centre.w, dot(d, view.bitangent.xyz) / view.centre.w,
                view.direction.w - dot(d, view.direction.xyz));
}

#endif
