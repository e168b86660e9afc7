#include "report/pareto.hpp"

#include <cmath>
#include <cstddef>

namespace glint::report {

std::vector<bool> paretoFrontier(const std::vector<CostError>& points) {
    std::vector<bool> frontier(points.size(), false);
    const auto finite = [](const CostError& p) {
        return std::isfinite(p.cost) && std::isfinite(p.error);
    };
    // Quadratic, on purpose: a sweep has tens of configurations and this stays obviously right.
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!finite(points[i]))
            continue;
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
            if (j == i || !finite(points[j]))
                continue;
            const CostError& a = points[j];
            const CostError& b = points[i];
            dominated =
                a.cost <= b.cost && a.error <= b.error && (a.cost < b.cost || a.error < b.error);
        }
        frontier[i] = !dominated;
    }
    return frontier;
}

} // namespace glint::report
