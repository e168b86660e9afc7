// Scene data as the shared integrator reads it, laid out for std430 storage buffers (all vec4
// members): the same arrays live in host memory for the CPU reference and in GPU buffers for
// the GPU path tracer (shading/scene_data.hpp builds them from the scene model).
#ifndef GLINT_SHADING_SCENE_LAYOUT_GLSL
#define GLINT_SHADING_SCENE_LAYOUT_GLSL

#include "shading/prelude.glsl"

GLINT_SHADING_BEGIN

// One per world triangle (instance triangles in world space, in instance order).
struct TriangleData {
    vec4 position0; // xyz world position of corner 0; w: u texture coordinate of corner 0
    vec4 position1;
    vec4 position2;
    vec4 normal0;   // xyz world shading normal of corner 0; w: v texture coordinate of corner 0
    vec4 normal1;
    vec4 normal2;
    vec4 tangent0;  // xyz world tangent of corner 0; w: bitangent sign, 0 without tangents
    vec4 tangent1;
    vec4 tangent2;
    vec4 info;      // x: material index, y: its LocalLight index or -1, z: instance index
};
const uint kTriangleDataTexels = 10u; // vec4s per TriangleData

struct MaterialTextures {
    ivec4 textures; // baseColor, roughness, metalness, normal: texture index or -1
    ivec4 coatAndEmission; // x: emission, y: clearcoat, z: clearcoat roughness texture or -1;
                           // w: 1 if layer 0 is a clearcoat (scene::Material::clearcoat)
    vec4 options; // x: normal scale, y: 1 if double sided, z: alpha cutoff (0: opaque, -1:
                  // blend), w: alpha factor
};
const uint kMaterialTexturesTexels = 3u; // 16-byte texels per MaterialTextures

struct TextureInfo {
    uvec4 placement; // x: first texel, y: width, z: height
};

// The lights next-event estimation chooses among by power (one CDF): emissive triangles and
// punctual lights (point, spot, directional).
const float kLightTriangle = 0.0f;
const float kLightPoint = 1.0f;
const float kLightSpot = 2.0f;
const float kLightDirectional = 3.0f;

struct LocalLight {
    vec4 emission; // rgb: radiance (triangle), intensity (point, spot) or irradiance
                   // (directional); w: area (triangle), cos of the inner cone (spot)
    vec4 info;     // x: cumulative selection probability, y: world triangle, z: 1 if double
                   // sided, w: kind (kLight*)
    vec4 position; // point, spot: xyz; w: range, 0 for none
    vec4 axis;     // spot, directional: unit direction the light travels; w: cos of the outer
                   // cone (spot)
};
const uint kLocalLightTexels = 4u; // vec4s per LocalLight

struct SceneLights {
    vec4 sunDirection;   // xyz: unit direction to the sun; w: cos of its angular radius
    vec4 sunRadiance;    // rgb: radiance of the disc; w: solid angle of the disc
    vec4 probabilities;  // x: distant-light class, y: sun within it, z: local light count,
                         // w: environment kind (0 constant, 1 gradient sky)
    vec4 environment;    // rgb: constant radiance
    vec4 skyZenith;
    vec4 skyHorizon;
    vec4 skyGround;
    vec4 punctual; // x: index of the first punctual light among the local lights, y: their count
};

GLINT_SHADING_END

#endif
