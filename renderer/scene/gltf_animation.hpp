#pragma once
// glTF node animations as instance motion: the channels of the file's first animation that move
// a node (translation, rotation, scale; morph-target weights are not imported) become keyframed
// poses of that node's local transform. LINEAR and STEP samplers are kept exactly (a step as
// two keys at one time); CUBICSPLINE ones are sampled at every 1/30 s frame time.

#include "scene/gltf_accessor.hpp"
#include "scene/motion.hpp"

#include <map>

namespace glint::scene {

// Per animated node index, its keys (the node's own translation, rotation and scale where a
// part is not animated). Empty when the file has no animation.
std::map<int, std::vector<MotionKey>> readNodeAnimations(const tinygltf::Model& model,
                                                         const GltfErrors& errors);

} // namespace glint::scene
