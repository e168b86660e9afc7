#include "pipeline/pass_io.hpp"

namespace glint {

TargetRead required(std::string name) {
    return {std::move(name), false};
}

TargetRead optional(std::string name, Fallback fallback) {
    return {std::move(name), true, fallback};
}

PassIo combine(PassIo a, const PassIo& b) {
    a.creates.insert(a.creates.end(), b.creates.begin(), b.creates.end());
    a.reads.insert(a.reads.end(), b.reads.begin(), b.reads.end());
    a.modifies.insert(a.modifies.end(), b.modifies.begin(), b.modifies.end());
    return a;
}

} // namespace glint
