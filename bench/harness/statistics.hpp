#pragma once
// Statistics for the gate: medians and spread, the Mann-Whitney U test (exact for small samples
// without ties, else the normal approximation with tie and continuity corrections, as SciPy and
// Google Benchmark's compare.py compute it), and a deterministic bootstrap confidence interval of
// the ratio of medians.

#include <cstdint>
#include <vector>

namespace glint::harness {

double median(std::vector<double> values);
// Median absolute deviation from the median (unscaled).
double medianAbsoluteDeviation(const std::vector<double>& values);
// Linear-interpolation quantile, q in [0, 1].
double quantile(std::vector<double> values, double q);

struct MannWhitney {
    double u = 0.0;      // U of the first sample
    double pValue = 1.0; // two-sided
    bool exact = false;
};

// Two-sided test of "the two samples come from one distribution". Empty samples give p = 1.
MannWhitney mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

struct RatioInterval {
    double ratio = 1.0; // median(head) / median(base)
    double low = 1.0;
    double high = 1.0;
};

// Percentile bootstrap of median(head)/median(base): both samples are resampled independently
// `resamples` times with a fixed seed, so the same samples always give the same interval.
RatioInterval bootstrapMedianRatio(const std::vector<double>& base, const std::vector<double>& head,
                                   double confidence = 0.99, int resamples = 2000,
                                   std::uint64_t seed = 0x5eedf00dull);

} // namespace glint::harness
