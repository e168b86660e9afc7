// GPU side of the BVH: declares its three buffers at bindings GLINT_BVH_BINDING,
// +1 and +2 (define it before including) and includes the shared traversal.
#ifndef GLINT_ACCEL_BVH_BINDINGS_GLSL
#define GLINT_ACCEL_BVH_BINDINGS_GLSL

// Nodes and vertices are texel buffers (gpu::TexelView): lavapipe gathers a texel fetch but loops
// over the lanes for a storage-buffer load.
layout(binding = GLINT_BVH_BINDING) uniform usamplerBuffer bvhNodes;
layout(binding = GLINT_BVH_BINDING + 1) uniform samplerBuffer bvhVertices;
layout(binding = GLINT_BVH_BINDING + 2, std430) readonly buffer BvhIds { uvec2 bvhIds[]; };

#define GLINT_BVH_PARAMS
#define GLINT_BVH_ARGS
#define GLINT_BVH_NODE(i) texelFetch(bvhNodes, int(i))
#define GLINT_BVH_VERTEX(i) texelFetch(bvhVertices, int(i))
#define GLINT_BVH_ID(i) bvhIds[i]
#include "shading/bvh_traversal.glsl"

#endif
