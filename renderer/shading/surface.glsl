// What a ray hit, ready for shading: position, geometric and shading frames, and the material
// with its textures applied. One function for every tracer (CPU reference, GPU path tracer,
// GPU hybrid passes). The includer provides GLINT_SCENE_PARAMS/ARGS and
//   GLINT_INSTANCE_FIRST_TRIANGLE(instance) -> uint
//   GLINT_TRIANGLE(worldTriangle) -> TriangleData
//   GLINT_MATERIAL(index) -> Material, GLINT_MATERIAL_TEXTURES(index) -> MaterialTextures
// plus texture.glsl's accessors.
#ifndef GLINT_SHADING_SURFACE_GLSL
#define GLINT_SHADING_SURFACE_GLSL

#include "shading/color.glsl"
#include "shading/material.glsl"
#include "shading/ray.glsl"
#include "shading/sampling.glsl"
#include "shading/scene_features.glsl"
#include "shading/texture.glsl"

GLINT_SHADING_BEGIN

struct Surface {
    vec3 position;
    vec3 geometricNormal; // unit; faces the incoming ray unless the material is transmissive
    vec3 normal;          // shading normal, same side
    vec3 tangent;
    vec3 bitangent;
    Material material;
    vec3 emission;
    bool emitting;     // the side hit emits (single-sided emitters emit from the front only)
    bool transmissive; // dielectric base: the frame keeps its orientation
    uint worldTriangle;
    float emissiveIndex; // index into the emissive triangles, or -1
};

GLINT_FN vec3 surfaceToLocal(IN(Surface) s, IN(vec3) v) {
    return vec3(dot(v, s.tangent), dot(v, s.bitangent), dot(v, s.normal));
}

GLINT_FN vec3 surfaceToWorld(IN(Surface) s, IN(vec3) v) {
    return v.x * s.tangent + v.y * s.bitangent + v.z * s.normal;
}

// Ray origin for leaving the surface towards `direction`, offset to the side it leaves on.
GLINT_FN vec3 surfaceSpawnOrigin(IN(Surface) s, IN(vec3) direction) {
    bool front = dot(direction, s.geometricNormal) >= 0.0f;
    return offsetRayOrigin(s.position, front ? s.geometricNormal : -s.geometricNormal);
}

GLINT_FN void applyMaterialTextures(GLINT_SCENE_PARAMS IN(MaterialTextures) textures,
                                    IN(vec2) uv, INOUT(Material) material) {
    uint baseIndex = baseLayerIndex(material);
    MaterialLayer base = layerAt(material, baseIndex);
    if (sceneUses(kUsesBaseColorTexture) && textures.textures.x >= 0) {
        vec4 colour = sampleTexture(GLINT_SCENE_ARGS textures.textures.x, uv);
        base.color = vec4(vec3(base.color) * vec3(colour), base.color.w);
    }
    if (sceneUses(kUsesMetalnessTexture) && textures.textures.z >= 0)
        base.base.x *= sampleTexture(GLINT_SCENE_ARGS textures.textures.z, uv).z;
    setLayerAt(material, baseIndex, base);
    // A clearcoat (layer 0) has textures of its own instead of the roughness texture.
    uint firstRough = textures.coatAndEmission.w != 0 ? 1u : 0u;
    if (sceneUses(kUsesRoughnessTexture) && textures.textures.y >= 0) {
        float roughness = sampleTexture(GLINT_SCENE_ARGS textures.textures.y, uv).y;
        // Every layer, so that the indices are constants (layerAt); unused ones are never read.
        for (uint i = 0u; i < kMaxLayers; ++i)
            if (i >= firstRough)
                material.layers[i].parameters.y *= roughness;
    }
    if (sceneUses(kUsesClearcoatTexture) && textures.coatAndEmission.y >= 0)
        material.layers[0].parameters.w *=
            sampleTexture(GLINT_SCENE_ARGS textures.coatAndEmission.y, uv).x;
    if (sceneUses(kUsesClearcoatRoughnessTexture) && textures.coatAndEmission.z >= 0)
        material.layers[0].parameters.y *=
            sampleTexture(GLINT_SCENE_ARGS textures.coatAndEmission.z, uv).y;
    if (sceneUses(kUsesEmissionTexture) && textures.coatAndEmission.x >= 0) {
        vec4 emission = sampleTexture(GLINT_SCENE_ARGS textures.coatAndEmission.x, uv);
        material.emission = vec4(vec3(material.emission) * vec3(emission), material.emission.w);
    }
}

// The surface at barycentrics (u, v) of a world triangle, seen along `direction`.
GLINT_FN Surface surfaceOfTriangle(GLINT_SCENE_PARAMS IN(vec3) direction, uint worldTriangle,
                                   IN(vec2) barycentrics) {
    Surface s;
    s.worldTriangle = worldTriangle;
    TriangleData triangle = GLINT_TRIANGLE(s.worldTriangle);
    float u = barycentrics.x;
    float v = barycentrics.y;
    float w = 1.0f - u - v;
    vec3 p0 = vec3(triangle.position0);
    vec3 p1 = vec3(triangle.position1);
    vec3 p2 = vec3(triangle.position2);
    s.position = w * p0 + u * p1 + v * p2;
    s.geometricNormal = normalize(cross(p1 - p0, p2 - p0));
    vec3 normal = normalize(w * vec3(triangle.normal0) + u * vec3(triangle.normal1) +
                            v * vec3(triangle.normal2));
    vec2 uv = triangleTexcoord(triangle, barycentrics);

    uint materialIndex = uint(triangle.info.x + 0.5f);
    s.material = GLINT_MATERIAL(materialIndex);
    MaterialTextures textures = GLINT_MATERIAL_TEXTURES(materialIndex);
    applyMaterialTextures(GLINT_SCENE_ARGS textures, uv, s.material);
    s.transmissive = materialIsTransmissive(s.material);

    // Normal mapping through the mesh's tangent frame.
    vec4 tangent4 = w * triangle.tangent0 + u * triangle.tangent1 + v * triangle.tangent2;
    bool hasTangents = tangent4.w != 0.0f;
    vec3 tangent = vec3(tangent4);
    if (sceneUses(kUsesNormalTexture) && hasTangents && textures.textures.w >= 0) {
        tangent = normalize(tangent - normal * dot(normal, tangent));
        vec3 bitangent = cross(normal, tangent) * (tangent4.w < 0.0f ? -1.0f : 1.0f);
        vec3 texel = vec3(sampleTexture(GLINT_SCENE_ARGS textures.textures.w, uv));
        vec3 n = texel * 2.0f - vec3(1.0f);
        float scale = textures.options.x;
        normal = normalize(n.x * scale * tangent + n.y * scale * bitangent + n.z * normal);
    }

    // Opaque surfaces are shaded from the side the ray arrives on.
    bool backFacing = dot(direction, s.geometricNormal) > 0.0f;
    if (backFacing && !s.transmissive) {
        s.geometricNormal = -s.geometricNormal;
        normal = -normal;
    }
    // A shading normal behind the surface would shade nothing useful.
    if (!s.transmissive && dot(normal, s.geometricNormal) < 0.0f)
        normal = s.geometricNormal;
    s.normal = normal;
    if (hasTangents && abs(dot(normalize(tangent), normal)) < 0.999f) {
        s.tangent = normalize(tangent - normal * dot(normal, tangent));
        s.bitangent = cross(normal, s.tangent);
    } else {
        orthonormalBasis(normal, s.tangent, s.bitangent);
    }
    s.emission = vec3(s.material.emission);
    s.emitting = luminance(s.emission) > 0.0f && (textures.options.y > 0.5f || !backFacing);
    s.emissiveIndex = triangle.info.y;
    return s;
}

GLINT_FN Surface surfaceAt(GLINT_SCENE_PARAMS IN(Ray) ray, IN(Hit) hit) {
    return surfaceOfTriangle(GLINT_SCENE_ARGS ray.direction,
                             GLINT_INSTANCE_FIRST_TRIANGLE(hit.instance) + hit.primitive,
                             hit.barycentrics);
}

GLINT_SHADING_END

#endif
