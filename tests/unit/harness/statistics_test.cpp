#include "harness/statistics.hpp"

#include <gtest/gtest.h>
#include <random>

namespace glint::harness {
namespace {

TEST(Statistics, MedianSpreadAndQuantile) {
    EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
    EXPECT_DOUBLE_EQ(median({4, 1, 2, 3}), 2.5);
    EXPECT_DOUBLE_EQ(medianAbsoluteDeviation({1, 2, 3, 4, 100}), 1.0);
    EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.25), 2.5);
}

// Reference values from SciPy 1.10 (scipy.stats.mannwhitneyu, two-sided).
TEST(MannWhitneyU, MatchesSciPy) {
    const MannWhitney separated = mannWhitneyU({1, 2, 3}, {4, 5, 6});
    EXPECT_TRUE(separated.exact);
    EXPECT_DOUBLE_EQ(separated.u, 0.0);
    EXPECT_NEAR(separated.pValue, 0.1, 1e-12);
    const MannWhitney exact =
        mannWhitneyU({1.1, 2.5, 3.2, 0.4, 7.7, 5.5}, {4.1, 5.2, 6.3, 8.8, 9.1});
    EXPECT_DOUBLE_EQ(exact.u, 5.0);
    EXPECT_NEAR(exact.pValue, 0.08225108225108226, 1e-12);
    const MannWhitney ties = mannWhitneyU({1, 2, 2, 3, 4}, {2, 3, 4, 4, 5, 6});
    EXPECT_FALSE(ties.exact);
    EXPECT_DOUBLE_EQ(ties.u, 5.5);
    EXPECT_NEAR(ties.pValue, 0.09337724360511554, 1e-9);
    EXPECT_DOUBLE_EQ(mannWhitneyU({2, 2, 2}, {2, 2, 2}).pValue, 1.0);
    EXPECT_DOUBLE_EQ(mannWhitneyU({}, {1.0}).pValue, 1.0);
}

// Identical distributions: the test rejects at about its level (the exact test is conservative).
TEST(MannWhitneyU, FalseAlarmRateNearAlphaOnIdenticalDistributions) {
    std::mt19937_64 random(7);
    std::lognormal_distribution<double> timing(std::log(10.0), 0.05);
    int rejected = 0;
    const int trials = 2000;
    for (int t = 0; t < trials; ++t) {
        std::vector<double> a(10), b(10);
        for (double& v : a)
            v = timing(random);
        for (double& v : b)
            v = timing(random);
        rejected += mannWhitneyU(a, b).pValue < 0.05;
    }
    const double rate = double(rejected) / trials;
    EXPECT_GT(rate, 0.025);
    EXPECT_LT(rate, 0.065);
}

TEST(MannWhitneyU, DetectsATwentyPercentShift) {
    std::mt19937_64 random(11);
    std::normal_distribution<double> noise(1.0, 0.05);
    int detected = 0;
    for (int t = 0; t < 200; ++t) {
        std::vector<double> a(6), b(6);
        for (double& v : a)
            v = 10.0 * noise(random);
        for (double& v : b)
            v = 12.0 * noise(random);
        detected += mannWhitneyU(a, b).pValue < 0.01;
    }
    EXPECT_GE(detected, 196);
}

TEST(Bootstrap, IntervalOfTheMedianRatioIsDeterministicAndCoversTheShift) {
    const std::vector<double> base = {10.0, 10.2, 9.9, 10.1, 10.3, 9.8, 10.0};
    std::vector<double> head;
    for (double v : base)
        head.push_back(1.2 * v);
    const RatioInterval interval = bootstrapMedianRatio(base, head);
    EXPECT_NEAR(interval.ratio, 1.2, 1e-12);
    EXPECT_LT(interval.low, 1.2);
    EXPECT_GT(interval.high, 1.2);
    EXPECT_GT(interval.low, 1.1);
    const RatioInterval again = bootstrapMedianRatio(base, head);
    EXPECT_EQ(interval.low, again.low);
    EXPECT_EQ(interval.high, again.high);
    const RatioInterval same = bootstrapMedianRatio(base, base);
    EXPECT_LE(same.low, 1.0);
    EXPECT_GE(same.high, 1.0);
}

// Reference values from SciPy 1.10 (scipy.stats.wilcoxon, two-sided; with ties mode="approx",
// correction=True), and the closed form: n positive differences give p = 2 / 2^n.
TEST(WilcoxonSignedRank, MatchesSciPyAndTheClosedForm) {
    const SignedRank allPositive = wilcoxonSignedRank({1, 2, 3, 4, 5});
    EXPECT_TRUE(allPositive.exact);
    EXPECT_DOUBLE_EQ(allPositive.wPlus, 15.0);
    EXPECT_DOUBLE_EQ(allPositive.pValue, 2.0 / 32.0);
    EXPECT_DOUBLE_EQ(wilcoxonSignedRank({3, 1, 4, 1.5, 9, 2.6, 5, 3.5, 8, 7}).pValue, 2.0 / 1024.0);
    const SignedRank mixed = wilcoxonSignedRank({-1, 2, 3, 4, 5, 6});
    EXPECT_DOUBLE_EQ(mixed.wPlus, 20.0);
    EXPECT_DOUBLE_EQ(mixed.pValue, 0.0625);
    // A zero difference is dropped, and the rest tested exactly (SciPy would switch to the
    // normal approximation).
    const SignedRank withZero = wilcoxonSignedRank({0, -1, 2, 3, 4, 5, 6});
    EXPECT_EQ(withZero.pairs, 6);
    EXPECT_DOUBLE_EQ(withZero.pValue, 0.0625);
    const SignedRank ties = wilcoxonSignedRank({1, -1, 2, 2, -3, 4, 5});
    EXPECT_FALSE(ties.exact);
    EXPECT_DOUBLE_EQ(ties.wPlus, 21.5);
    EXPECT_NEAR(ties.pValue, 0.2350444507531182, 1e-9);
    EXPECT_NEAR(wilcoxonSignedRank({1, -1, 2, 2, -3, 4, 5, 6, -2, 7}).pValue, 0.11295248068727633,
                1e-9);
    EXPECT_DOUBLE_EQ(wilcoxonSignedRank({0, 0}).pValue, 1.0);
}

// Symmetric differences: the test rejects at about its level.
TEST(WilcoxonSignedRank, FalseAlarmRateNearAlphaOnSymmetricDifferences) {
    std::mt19937_64 random(5);
    std::normal_distribution<double> difference(0.0, 1.0);
    int rejected = 0;
    const int trials = 2000;
    for (int t = 0; t < trials; ++t) {
        std::vector<double> d(12);
        for (double& v : d)
            v = difference(random);
        rejected += wilcoxonSignedRank(d).pValue < 0.05;
    }
    const double rate = double(rejected) / trials;
    EXPECT_GT(rate, 0.03);
    EXPECT_LT(rate, 0.065);
}

TEST(Bootstrap, PairedIntervalIsTheSpreadOfThePairsRatios) {
    // Pairs share a load that halves the speed for the second half; their ratio stays 1.1.
    std::vector<double> base, head;
    for (int i = 0; i < 10; ++i) {
        const double load = i < 5 ? 1.0 : 2.0;
        base.push_back(10.0 * load * (1.0 + 0.01 * (i % 3)));
        head.push_back(11.0 * load * (1.0 + 0.01 * ((i + 1) % 3)));
    }
    const RatioInterval paired = bootstrapPairedMedianRatio(base, head);
    EXPECT_NEAR(paired.ratio, 1.1, 0.015);
    EXPECT_GT(paired.low, 1.07);
    EXPECT_LT(paired.high, 1.13);
    // Unpaired, the load's two levels make the interval span no change.
    const RatioInterval unpaired = bootstrapMedianRatio(base, head);
    EXPECT_LT(unpaired.low, 1.0);
    EXPECT_TRUE(std::isnan(bootstrapPairedMedianRatio(base, {1.0}).ratio));
}

} // namespace
} // namespace glint::harness
