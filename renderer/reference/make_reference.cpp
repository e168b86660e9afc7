#include "reference/make_reference.hpp"

#include "core/progress.hpp"

namespace glint::reference {

MadeReference makeReference(const scene::Scene& scene, ReferenceInfo info,
                            const ReferenceOptions& options) {
    const RenderScene prepared(scene);
    MadeReference made;
    {
        const bool timed = options.timeSeconds > 0.0;
        ProgressBar progress("reference " + info.scene + " " + std::to_string(options.width) + "x" +
                                 std::to_string(options.height),
                             timed ? static_cast<std::uint64_t>(options.timeSeconds * 10)
                                   : options.spp);
        std::uint32_t reported = 0;
        made.image = renderReference(prepared, options, made.statistics, [&](std::uint32_t spp) {
            progress.setDetail(std::to_string(spp) + " spp");
            progress.advance(timed ? 0 : spp - reported);
            reported = spp;
        });
    }
    info.width = options.width;
    info.height = options.height;
    info.seed = options.seed;
    info.rendererVersion = kReferenceRendererVersion;
    info.spp = made.statistics.spp;
    info.seconds = made.statistics.seconds;
    info.noiseFloor = measureNoiseFloor(made.image, made.statistics.quarterMeans);
    stampReference(made.image, info);
    made.image.attributes["glint:seconds"] = static_cast<float>(made.statistics.seconds);
    made.info = std::move(info);
    return made;
}

} // namespace glint::reference
