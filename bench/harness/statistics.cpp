#include "harness/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace glint::harness {

double medianAbsoluteDeviation(const std::vector<double>& values) {
    const double m = median(values);
    std::vector<double> deviations;
    for (double v : values)
        deviations.push_back(std::abs(v - m));
    return median(deviations);
}

namespace {

// Number of arrangements of m and n items with U = u, for every u: the exact null distribution.
std::vector<double> exactUCounts(int m, int n) {
    // counts[i][j][u] via the recurrence f(m,n,u) = f(m-1,n,u-n) + f(m,n-1,u).
    const int maxU = m * n;
    std::vector<std::vector<std::vector<double>>> f(
        m + 1, std::vector<std::vector<double>>(n + 1, std::vector<double>(maxU + 1, 0.0)));
    for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= n; ++j) {
            if (i == 0 || j == 0) {
                f[i][j][0] = 1.0;
                continue;
            }
            for (int u = 0; u <= i * j; ++u)
                f[i][j][u] = (u >= j ? f[i - 1][j][u - j] : 0.0) + f[i][j - 1][u];
        }
    return f[m][n];
}

} // namespace

MannWhitney mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
    MannWhitney result;
    const std::size_t m = a.size(), n = b.size();
    if (m == 0 || n == 0)
        return result;
    // Midranks of the pooled sample.
    std::vector<std::pair<double, int>> pooled;
    for (double v : a)
        pooled.emplace_back(v, 0);
    for (double v : b)
        pooled.emplace_back(v, 1);
    std::sort(pooled.begin(), pooled.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    const std::size_t total = pooled.size();
    double rankSumA = 0.0;
    double tieTerm = 0.0; // sum of t^3 - t over tie groups
    bool ties = false;
    for (std::size_t i = 0; i < total;) {
        std::size_t j = i;
        while (j + 1 < total && pooled[j + 1].first == pooled[i].first)
            ++j;
        const double rank = 0.5 * double(i + j) + 1.0;
        const double t = double(j - i + 1);
        if (t > 1) {
            ties = true;
            tieTerm += t * t * t - t;
        }
        for (std::size_t k = i; k <= j; ++k)
            if (pooled[k].second == 0)
                rankSumA += rank;
        i = j + 1;
    }
    const double mm = double(m), nn = double(n);
    result.u = rankSumA - mm * (mm + 1.0) / 2.0;
    const double meanU = mm * nn / 2.0;

    if (!ties && m <= 20 && n <= 20) {
        const std::vector<double> counts = exactUCounts(static_cast<int>(m), static_cast<int>(n));
        const double all = std::accumulate(counts.begin(), counts.end(), 0.0);
        // Two-sided: twice the smaller tail, capped at 1.
        const int u = static_cast<int>(std::lround(result.u));
        double lower = 0.0, upper = 0.0;
        for (int k = 0; k <= u; ++k)
            lower += counts[k];
        for (int k = u; k < static_cast<int>(counts.size()); ++k)
            upper += counts[k];
        result.pValue = std::min(1.0, 2.0 * std::min(lower, upper) / all);
        result.exact = true;
        return result;
    }
    const double variance =
        mm * nn / 12.0 * ((mm + nn + 1.0) - tieTerm / ((mm + nn) * (mm + nn - 1.0)));
    if (variance <= 0.0)
        return result; // every value equal: no evidence of a difference
    const double z = (std::abs(result.u - meanU) - 0.5) / std::sqrt(variance);
    result.pValue = std::min(1.0, std::erfc(std::max(z, 0.0) / std::sqrt(2.0)));
    return result;
}

namespace {

// SplitMix64: small, fast and the same everywhere, so intervals are reproducible.
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
};

double resampledMedian(const std::vector<double>& sample, SplitMix64& random,
                       std::vector<double>& scratch) {
    scratch.resize(sample.size());
    for (double& v : scratch)
        v = sample[random.next() % sample.size()];
    return medianInPlace(scratch);
}

RatioInterval percentileInterval(double ratio, std::vector<double>& resampled, double confidence) {
    const double tail = 0.5 * (1.0 - confidence);
    return {ratio, quantile(resampled, tail), quantile(resampled, 1.0 - tail)};
}

// Number of subsets of the ranks 1..n with each sum w: the exact null distribution of W+.
std::vector<double> exactSignedRankCounts(int n) {
    std::vector<double> counts(n * (n + 1) / 2 + 1, 0.0);
    counts[0] = 1.0;
    for (int rank = 1; rank <= n; ++rank)
        for (int w = rank * (rank + 1) / 2; w >= rank; --w)
            counts[w] += counts[w - rank];
    return counts;
}

} // namespace

SignedRank wilcoxonSignedRank(const std::vector<double>& differences) {
    SignedRank result;
    std::vector<double> nonZero;
    for (double d : differences)
        if (d != 0.0)
            nonZero.push_back(d);
    const std::size_t n = nonZero.size();
    result.pairs = static_cast<int>(n);
    if (n == 0)
        return result;
    std::sort(nonZero.begin(), nonZero.end(),
              [](double a, double b) { return std::abs(a) < std::abs(b); });
    double tieTerm = 0.0; // sum of t^3 - t over groups of equal |d|
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && std::abs(nonZero[j + 1]) == std::abs(nonZero[i]))
            ++j;
        const double rank = 0.5 * double(i + j) + 1.0;
        const double t = double(j - i + 1);
        tieTerm += t * t * t - t;
        for (std::size_t k = i; k <= j; ++k)
            if (nonZero[k] > 0.0)
                result.wPlus += rank;
        i = j + 1;
    }
    const double nn = double(n);
    if (tieTerm == 0.0 && n <= 20) {
        const std::vector<double> counts = exactSignedRankCounts(static_cast<int>(n));
        const double all = std::ldexp(1.0, static_cast<int>(n));
        const int w = static_cast<int>(std::lround(result.wPlus));
        double lower = 0.0, upper = 0.0;
        for (int k = 0; k <= w; ++k)
            lower += counts[k];
        for (int k = w; k < static_cast<int>(counts.size()); ++k)
            upper += counts[k];
        result.pValue = std::min(1.0, 2.0 * std::min(lower, upper) / all);
        result.exact = true;
        return result;
    }
    const double mean = nn * (nn + 1.0) / 4.0;
    const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tieTerm / 48.0;
    if (variance <= 0.0)
        return result;
    const double z = (std::abs(result.wPlus - mean) - 0.5) / std::sqrt(variance);
    result.pValue = std::min(1.0, std::erfc(std::max(z, 0.0) / std::sqrt(2.0)));
    return result;
}

RatioInterval bootstrapMedianRatio(const std::vector<double>& base, const std::vector<double>& head,
                                   double confidence, int resamples, std::uint64_t seed) {
    if (base.empty() || head.empty())
        return {std::nan(""), std::nan(""), std::nan("")};
    SplitMix64 random{seed};
    std::vector<double> ratios, scratchA, scratchB;
    ratios.reserve(resamples);
    for (int i = 0; i < resamples; ++i) {
        const double b = resampledMedian(base, random, scratchA);
        const double h = resampledMedian(head, random, scratchB);
        ratios.push_back(h / b);
    }
    return percentileInterval(median(head) / median(base), ratios, confidence);
}

RatioInterval bootstrapPairedMedianRatio(const std::vector<double>& base,
                                         const std::vector<double>& head, double confidence,
                                         int resamples, std::uint64_t seed) {
    if (base.empty() || base.size() != head.size())
        return {std::nan(""), std::nan(""), std::nan("")};
    std::vector<double> pairRatios;
    for (std::size_t i = 0; i < base.size(); ++i)
        pairRatios.push_back(head[i] / base[i]);
    SplitMix64 random{seed};
    std::vector<double> medians, scratch;
    medians.reserve(resamples);
    for (int i = 0; i < resamples; ++i)
        medians.push_back(resampledMedian(pairRatios, random, scratch));
    return percentileInterval(median(pairRatios), medians, confidence);
}

namespace {

// Inverse of the standard normal distribution function (bisection on erfc: exact enough for
// quantiles of a power calculation and free of tables).
double normalQuantile(double p) {
    double low = -10.0, high = 10.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (low + high);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

} // namespace

double smallestPValue(int m, int n, bool paired) {
    if (m <= 0 || n <= 0)
        return 1.0;
    if (paired)
        return std::min(1.0, 2.0 * std::ldexp(1.0, -std::min(m, n)));
    double arrangements = 1.0; // C(m + n, m)
    for (int i = 1; i <= m; ++i)
        arrangements = arrangements * double(n + i) / double(i);
    return std::min(1.0, 2.0 / arrangements);
}

double detectableSlowdown(const std::vector<double>& base, const std::vector<double>& head,
                          bool paired, const RatioInterval& interval, double confidence,
                          double alpha, double power) {
    const int m = static_cast<int>(base.size()), n = static_cast<int>(head.size());
    if (smallestPValue(m, n, paired) >= alpha || !(interval.low > 0.0) ||
        !std::isfinite(interval.high))
        return INFINITY;
    // The median's standard error from the MAD, sqrt(pi / 2) * 1.4826 * MAD / sqrt(n), or the
    // mean's, SD / sqrt(n), whichever is larger: the rank tests lose power to one far-off
    // repetition, which the MAD does not see.
    const auto medianError = [](const std::vector<double>& logs) {
        const double n = double(logs.size());
        double mean = 0.0, squares = 0.0;
        for (double v : logs)
            mean += v / n;
        for (double v : logs)
            squares += (v - mean) * (v - mean);
        const double sd = n > 1.0 ? std::sqrt(squares / (n - 1.0)) : 0.0;
        return std::max(1.2533 * 1.4826 * medianAbsoluteDeviation(logs), sd) / std::sqrt(n);
    };
    const auto logs = [](const std::vector<double>& values) {
        std::vector<double> out;
        for (double v : values)
            out.push_back(std::log(v));
        return out;
    };
    double robustError = 0.0;
    if (paired) {
        std::vector<double> logRatios;
        for (std::size_t i = 0; i < base.size() && i < head.size(); ++i)
            logRatios.push_back(std::log(head[i] / base[i]));
        robustError = medianError(logRatios);
    } else {
        robustError = std::hypot(medianError(logs(base)), medianError(logs(head)));
    }
    const double zInterval = normalQuantile(0.5 + 0.5 * confidence);
    const double intervalError = std::log(interval.high / interval.low) / (2.0 * zInterval);
    return std::expm1((zInterval + normalQuantile(power)) * std::max(intervalError, robustError));
}

} // namespace glint::harness
