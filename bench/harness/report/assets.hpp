#pragma once
// The report's static files (page template, script, style sheet, Chart.js and its licence),
// embedded into the binary at build time so `glint report` needs nothing installed beside it.

#include <string_view>
#include <vector>

namespace glint::report {

struct Asset {
    std::string_view name; // path inside the report folder, e.g. "lib/chart.min.js"
    std::string_view bytes;
};

const std::vector<Asset>& embeddedAssets();

} // namespace glint::report
