// GPU side of PixelList (pipeline/pixel_list.hpp): the list at binding GLINT_PIXEL_LIST_BINDING
// (define it before including), appended to by a select stage and read by the stage dispatched
// over it.
#ifndef GLINT_PIPELINE_PIXEL_LIST_GLSL
#define GLINT_PIPELINE_PIXEL_LIST_GLSL

#extension GL_KHR_shader_subgroup_ballot : require

layout(binding = GLINT_PIXEL_LIST_BINDING, std430) buffer PixelListData {
    uvec4 pixelListHeader; // x: workgroups of 64 to dispatch, y, z: 1, w: pixel count
    uint pixelList[];
};

// Appends `pixel` where `selected`: one pair of atomics per subgroup, each selected lane writing
// at its rank among them. Every invocation of the subgroup that is still running must call it.
void appendPixel(bool selected, ivec2 pixel) {
    uvec4 ballot = subgroupBallot(selected);
    uint count = subgroupBallotBitCount(ballot);
    uint first = 0u;
    if (subgroupElect() && count > 0u) {
        first = atomicAdd(pixelListHeader.w, count);
        atomicMax(pixelListHeader.x, (first + count + 63u) / 64u);
    }
    first = subgroupBroadcastFirst(first);
    if (selected)
        pixelList[first + subgroupBallotExclusiveBitCount(ballot)] =
            uint(pixel.x) | uint(pixel.y) << 16u;
}

// The pixel of invocation `index` of the stage dispatched over the list; false past its end.
bool listedPixel(uint index, out ivec2 pixel) {
    if (index >= pixelListHeader.w)
        return false;
    uint packed = pixelList[index];
    pixel = ivec2(packed & 0xFFFFu, packed >> 16u);
    return true;
}

#endif
