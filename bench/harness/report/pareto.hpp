#pragma once
// The Pareto frontier of quality against cost: both are minimised (frame time, error metric).

#include <vector>

namespace glint::report {

struct CostError {
    double cost;
    double error;
};

// frontier[i] is true when no other point is at least as good in both and better in one.
// Points with a non-finite coordinate are never on the frontier. Ties in both are all kept.
std::vector<bool> paretoFrontier(const std::vector<CostError>& points);

} // namespace glint::report
