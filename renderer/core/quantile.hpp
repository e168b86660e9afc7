#pragma once
// The one median and quantile of the tree: timings summaries, the harness's statistics and gate,
// the report and the history all summarise samples with these, so their numbers agree.

#include <vector>

namespace glint {

// The middle value, or the mean of the two middle values of an even count; NaN when empty.
double median(std::vector<double> values);

// median() reordering `values` in place instead of copying them (the bootstrap's inner loop).
double medianInPlace(std::vector<double>& values);

// Linear-interpolation quantile (NumPy's default), q clamped to [0, 1]; NaN when empty.
double quantile(std::vector<double> values, double q);

} // namespace glint
