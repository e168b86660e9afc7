#pragma once
// Statistics for the gate: spread (the median and quantiles are core/quantile.hpp's), the
// Mann-Whitney U test (exact for small samples without ties, else the normal approximation with
// tie and continuity corrections, as SciPy and Google Benchmark's compare.py compute it), and a
// deterministic bootstrap confidence interval of the ratio of medians. For paired samples (the A/B
// gate's interleaved runs): the Wilcoxon signed-rank test and a bootstrap of the median of the
// pairs' ratios.

#include "core/quantile.hpp"

#include <cstdint>
#include <vector>

namespace glint::harness {

// Median absolute deviation from the median (unscaled).
double medianAbsoluteDeviation(const std::vector<double>& values);

struct MannWhitney {
    double u = 0.0;      // U of the first sample
    double pValue = 1.0; // two-sided
    bool exact = false;
};

// Two-sided test of "the two samples come from one distribution". Empty samples give p = 1.
MannWhitney mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

struct SignedRank {
    double wPlus = 0.0;  // sum of the ranks of |d| over the positive differences
    double pValue = 1.0; // two-sided
    bool exact = false;
    int pairs = 0; // non-zero differences used
};

// Two-sided Wilcoxon signed-rank test of "the differences are symmetric about 0". Zero
// differences are dropped (Wilcoxon's method, SciPy's default); exact up to 20 pairs without
// ties in |d|, else the normal approximation with tie and continuity corrections.
SignedRank wilcoxonSignedRank(const std::vector<double>& differences);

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

// Paired samples (head[i] measured beside base[i]): the ratio is the median of head[i]/base[i]
// and the percentile bootstrap resamples pairs, so what the pairs share (the machine's load at
// the time) cancels. Needs equal sizes.
RatioInterval bootstrapPairedMedianRatio(const std::vector<double>& base,
                                         const std::vector<double>& head, double confidence = 0.99,
                                         int resamples = 2000, std::uint64_t seed = 0x5eedf00dull);

// The smallest rank-test p-value `m` and `n` samples can reach (unpaired: 2 / C(m+n, m);
// paired, m == n pairs: 2 / 2^n): below `alpha` is needed to call any change at all.
double smallestPValue(int m, int n, bool paired);

// The smallest relative slowdown (0.08 = 8%) that a comparison of these samples would call with
// probability `power`: the standard error of the log median ratio, the largest of the one the
// bootstrap interval's width implies (at `confidence`), the one the samples' MAD implies (the
// percentile bootstrap of a median runs narrow at a few samples) and SD / sqrt(n) (one far-off
// repetition costs the rank tests power), times the quantiles of both; +infinity when the rank
// test with these sample counts cannot reach `alpha`.
double detectableSlowdown(const std::vector<double>& base, const std::vector<double>& head,
                          bool paired, const RatioInterval& interval, double confidence,
                          double alpha, double power = 0.95);

} // namespace glint::harness
