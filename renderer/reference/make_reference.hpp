#pragma once
// One reference from a scene to a stamped image: render with a progress bar, measure the noise
// floor, write the provenance. `glint reference` and the harness's on-demand references both
// come through here, so a reference means the same wherever it was made.

#include "image/image.hpp"
#include "reference/path_tracer.hpp"
#include "reference/reference_store.hpp"

namespace glint::reference {

struct MadeReference {
    image::Image image; // stamped: stampReference attributes and glint:seconds
    ReferenceInfo info;
    ReferenceStatistics statistics;
};

// `info` names the scene and its content hash; size, seed and the rest come from `options`.
MadeReference makeReference(const scene::Scene& scene, ReferenceInfo info,
                            const ReferenceOptions& options);

} // namespace glint::reference
