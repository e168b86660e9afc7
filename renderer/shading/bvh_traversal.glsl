// Closest-hit and any-hit traversal of the 4-wide BVH (layout in bvh_layout.glsl) with a
// watertight ray-triangle test. Shared by the GPU (compute shaders) and C++ (tests, tools).
//
// The includer provides the data, since shared code cannot touch descriptors:
//   GLINT_BVH_PARAMS   leading parameter declaration (C++: the view; GLSL: empty)
//   GLINT_BVH_ARGS     the matching argument
//   GLINT_BVH_NODE(i)   -> uvec4, node word i
//   GLINT_BVH_VERTEX(i) -> vec4, vertex i of the leaf-ordered triangle references
//   GLINT_BVH_ID(i)     -> uvec2, (instance, primitive) of triangle reference i
#ifndef GLINT_SHADING_BVH_TRAVERSAL_GLSL
#define GLINT_SHADING_BVH_TRAVERSAL_GLSL

#include "shading/bvh_layout.glsl"
#include "shading/ray.glsl"

// GLINT_SURFACE_PRESENT(id, barycentrics, ray): whether a hit of the ray on the triangle with
// BVH id `id` (instance, primitive) counts, and GLINT_SCENE_HAS_ALPHA_MASKS, the same for every
// ray, whether any might not; an includer with the scene's materials provides the alpha test
// (gpu_scene_bindings.glsl), the BVH alone counts every hit.
#ifndef GLINT_SURFACE_PRESENT
#define GLINT_SURFACE_PRESENT(id, barycentrics, ray) true
#define GLINT_SCENE_HAS_ALPHA_MASKS false
#endif

GLINT_SHADING_BEGIN

// Per-ray constants of the watertight test (Woop, Benthin and Wald, JCGT 2013): the axis kz of
// largest direction magnitude becomes z, and a shear maps the ray onto +z. The permutation and
// shear are kept as three rows, x' = p[kx] - Sx p[kz], y' = p[ky] - Sy p[kz], z' = Sz p[kz], so a
// vertex is transformed by three dot products instead of per-lane component indexing (which
// SIMD compilers turn into selects or memory); the products with the rows' zeros are exact.
struct RayShear {
    vec3 rowX;
    vec3 rowY;
    vec3 rowZ;
};

GLINT_FN vec3 axisVector(int axis) {
    return vec3(axis == 0 ? 1.0f : 0.0f, axis == 1 ? 1.0f : 0.0f, axis == 2 ? 1.0f : 0.0f);
}

GLINT_FN RayShear makeRayShear(IN(vec3) direction) {
    vec3 a = abs(direction);
    int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int kx = (kz + 1) % 3;
    int ky = (kx + 1) % 3;
    if (direction[kz] < 0.0f) {
        int swap = kx;
        kx = ky;
        ky = swap;
    }
    vec3 ez = axisVector(kz);
    RayShear s;
    s.rowX = axisVector(kx) - (direction[kx] / direction[kz]) * ez;
    s.rowY = axisVector(ky) - (direction[ky] / direction[kz]) * ez;
    s.rowZ = (1.0f / direction[kz]) * ez;
    return s;
}

// Edge functions are evaluated in the sheared 2D space, so neighbouring triangles agree exactly
// on shared edges: no ray slips between them. A zero edge function counts as inside.
GLINT_FN bool intersectTriangle(IN(vec3) origin, IN(RayShear) s, IN(vec3) p0, IN(vec3) p1,
                                IN(vec3) p2, float tMin, float tMax, OUT(float) tHit,
                                OUT(vec2) barycentrics) {
    vec3 a = p0 - origin;
    vec3 b = p1 - origin;
    vec3 c = p2 - origin;
    float ax = dot(s.rowX, a), ay = dot(s.rowY, a);
    float bx = dot(s.rowX, b), by = dot(s.rowY, b);
    float cx = dot(s.rowX, c), cy = dot(s.rowY, c);
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f))
        return false;
    float determinant = u + v + w;
    if (determinant == 0.0f)
        return false;
    float t = (u * dot(s.rowZ, a) + v * dot(s.rowZ, b) + w * dot(s.rowZ, c)) / determinant;
    if (!(t > tMin && t < tMax))
        return false;
    tHit = t;
    barycentrics = vec2(v, w) / determinant;
    return true;
}

// Reciprocal direction with zero components replaced by a tiny value of the right sign, so the
// slab test never computes 0 * inf.
GLINT_FN vec3 safeReciprocal(IN(vec3) d) {
    const float kTiny = 1e-30f;
    vec3 safe = vec3(abs(d.x) < kTiny ? (d.x < 0.0f ? -kTiny : kTiny) : d.x,
                     abs(d.y) < kTiny ? (d.y < 0.0f ? -kTiny : kTiny) : d.y,
                     abs(d.z) < kTiny ? (d.z < 0.0f ? -kTiny : kTiny) : d.z);
    return vec3(1.0f) / safe;
}

// Orders two (distance, child) pairs so the nearer comes first.
GLINT_FN void sortPair(INOUT(float) da, INOUT(uint) ca, INOUT(float) db, INOUT(uint) cb) {
    if (db < da) {
        float d = da;
        da = db;
        db = d;
        uint c = ca;
        ca = cb;
        cb = c;
    }
}

GLINT_FN Hit traverseBvhOnce(GLINT_BVH_PARAMS IN(Ray) ray, bool anyHit) {
    Hit hit;
    hit.t = ray.tMax;
    hit.instance = kNoHit;
    hit.primitive = kNoHit;
    hit.barycentrics = vec2(0.0f);
    hit.nodesVisited = 0u;
    uint hitReference = kNoHit;

    RayShear shear = makeRayShear(ray.direction);
    vec3 inverse = safeReciprocal(ray.direction);
    // Slab distances are rounded; widening the far distance by 1 + 2 gamma(3) keeps the box
    // test conservative (Ize, "Robust BVH Ray Traversal", JCGT 2013).
    const float kFarScale = 1.0f + 2.0f * 3.0f * 5.96046448e-8f;

    uint stack[kBvhStackSize];
    uint stackSize = 0u;
    uint current = 0u; // the root is always an inner node
    bool pending = true; // a node is left to visit
    while (pending) {
        // Down through inner nodes until this ray holds a leaf: a vector of rays runs each
        // loop until all its rays leave it, so the leaf test below runs once the vector's
        // rays have their leaves, not once per node step of any of them.
        while (!bvhIsLeaf(current)) {
            hit.nodesVisited++;
            uint base = current * kBvhNodeWords;
            vec4 x0 = (uintBitsToFloat(GLINT_BVH_NODE(base + 0u)) - ray.origin.x) * inverse.x;
            vec4 x1 = (uintBitsToFloat(GLINT_BVH_NODE(base + 1u)) - ray.origin.x) * inverse.x;
            vec4 y0 = (uintBitsToFloat(GLINT_BVH_NODE(base + 2u)) - ray.origin.y) * inverse.y;
            vec4 y1 = (uintBitsToFloat(GLINT_BVH_NODE(base + 3u)) - ray.origin.y) * inverse.y;
            vec4 z0 = (uintBitsToFloat(GLINT_BVH_NODE(base + 4u)) - ray.origin.z) * inverse.z;
            vec4 z1 = (uintBitsToFloat(GLINT_BVH_NODE(base + 5u)) - ray.origin.z) * inverse.z;
            uvec4 children = GLINT_BVH_NODE(base + 6u);
            vec4 tNear = max(max(min(x0, x1), min(y0, y1)), max(min(z0, z1), vec4(ray.tMin)));
            vec4 tFar = min(min(max(x0, x1), max(y0, y1)), min(max(z0, z1), vec4(hit.t))) *
                        kFarScale;
            // Visit hit children nearest first. Missed children sort last at infinity; a
            // sorting network in registers avoids per-lane indexed local arrays, which are slow
            // on SIMD CPU implementations.
            const float kMissed = 1e38f;
            float d0 = (children.x != kBvhEmptyChild && tNear.x <= tFar.x) ? tNear.x : kMissed;
            float d1 = (children.y != kBvhEmptyChild && tNear.y <= tFar.y) ? tNear.y : kMissed;
            float d2 = (children.z != kBvhEmptyChild && tNear.z <= tFar.z) ? tNear.z : kMissed;
            float d3 = (children.w != kBvhEmptyChild && tNear.w <= tFar.w) ? tNear.w : kMissed;
            uint c0 = children.x, c1 = children.y, c2 = children.z, c3 = children.w;
            sortPair(d0, c0, d1, c1);
            sortPair(d2, c2, d3, c3);
            sortPair(d0, c0, d2, c2);
            sortPair(d1, c1, d3, c3);
            sortPair(d1, c1, d2, c2);
            if (d0 < kMissed) {
                if (d3 < kMissed)
                    stack[stackSize++] = c3;
                if (d2 < kMissed)
                    stack[stackSize++] = c2;
                if (d1 < kMissed)
                    stack[stackSize++] = c1;
                current = c0;
            } else if (stackSize == 0u) {
                pending = false;
                break;
            } else {
                current = stack[--stackSize];
            }
        }
        if (!pending)
            break;
        uint first = bvhLeafFirst(current);
        uint end = first + bvhLeafCount(current);
        for (uint reference = first; reference < end; ++reference) {
            float t;
            vec2 barycentrics;
            vec3 p0 = vec3(GLINT_BVH_VERTEX(3u * reference));
            vec3 p1 = vec3(GLINT_BVH_VERTEX(3u * reference + 1u));
            vec3 p2 = vec3(GLINT_BVH_VERTEX(3u * reference + 2u));
            if (intersectTriangle(ray.origin, shear, p0, p1, p2, ray.tMin, hit.t, t,
                                  barycentrics)) {
                hit.t = t;
                hit.barycentrics = barycentrics;
                hitReference = reference;
                if (anyHit)
                    break;
            }
        }
        if ((anyHit && hitReference != kNoHit) || stackSize == 0u)
            break;
        current = stack[--stackSize];
    }
    if (hitReference != kNoHit) {
        uvec2 id = GLINT_BVH_ID(hitReference);
        hit.instance = id.x;
        hit.primitive = id.y;
    } else {
        hit.t = ray.tMax;
    }
    return hit;
}

// With alpha masks: the nearest hit on a present surface, found by tracing again beyond each
// hole (an any-hit query too, since the first hit found need not be the nearest). The test
// stays out of the traversal loop, which costs llvmpipe a third of its speed when it is inside
// even if it never runs.
const uint kMaxAlphaHoles = 64u;

GLINT_FN Hit traverseBvh(GLINT_BVH_PARAMS IN(Ray) ray, bool anyHit) {
    // One traversal in the loop, not two copies: inlined twice it slows llvmpipe down as much.
    bool masks = GLINT_SCENE_HAS_ALPHA_MASKS;
    Ray beyond = ray;
    uint nodesVisited = 0u;
    Hit hit;
    for (uint hole = 0u; hole <= kMaxAlphaHoles; ++hole) {
        hit = traverseBvhOnce(GLINT_BVH_ARGS beyond, anyHit && !masks);
        nodesVisited += hit.nodesVisited;
        if (!masks || hit.instance == kNoHit ||
            GLINT_SURFACE_PRESENT(uvec2(hit.instance, hit.primitive), hit.barycentrics, ray))
            break;
        beyond.tMin = hit.t;
        hit.instance = kNoHit; // a ray through more holes than that ends as a miss
        hit.primitive = kNoHit;
        hit.t = ray.tMax;
    }
    hit.nodesVisited = nodesVisited;
    return hit;
}

GLINT_FN Hit traceClosest(GLINT_BVH_PARAMS IN(Ray) ray) {
    return traverseBvh(GLINT_BVH_ARGS ray, false);
}

GLINT_FN bool traceAny(GLINT_BVH_PARAMS IN(Ray) ray) {
    return traverseBvh(GLINT_BVH_ARGS ray, true).instance != kNoHit;
}

GLINT_SHADING_END

#endif
