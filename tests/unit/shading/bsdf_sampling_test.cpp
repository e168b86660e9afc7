// sampleBsdf against bsdfPdf, and sampleSpecularReflection against specularReflectionPdf: the
// pdf integrates to one minus the probability of an invalid sample, a histogram of samples
// matches the pdf integrated per bin (chi-square), and every sample's weight is the sampled
// lobes' f * |cos| / pdf.
#include "shading/sampling.glsl"
#include "sphere_statistics.hpp"
#include "test_materials.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace glint::shading::testing {
namespace {

constexpr int kSamplingStudySamples = kUnderSanitizers ? 100000 : 200000;
// Family-wise false-alarm rate over all cases; the Sidak correction gives each case's threshold.
constexpr double kFamilySignificance = 0.01;

struct SamplingStudy {
    std::vector<double> observed;
    std::vector<double> expected;
    double pdfIntegral = 0.0;
    double invalidFraction = 0.0;
    double worstWeightError = 0.0; // relative, over valid samples
    double worstPdfError = 0.0;    // relative: sample's pdf against bsdfPdf(wi)
    ChiSquareResult chiSquare;
};

double relativeError(double a, double b) {
    return std::abs(a - b) / std::max(std::max(std::abs(a), std::abs(b)), 1e-20);
}

// A sampling routine with its pdf and the part of f it samples.
struct Sampler {
    BsdfSample (*sample)(const Material&, const glm::vec3&, const glm::vec3&);
    float (*pdf)(const Material&, const glm::vec3&, const glm::vec3&);
    glm::vec3 (*f)(const Material&, const glm::vec3&, const glm::vec3&);
};

const Sampler kWholeBsdf{&sampleBsdf, &bsdfPdf, &evaluateBsdf};
const Sampler kSpecularReflection{&sampleSpecularReflection, &specularReflectionPdf,
                                  [](const Material& m, const glm::vec3& wo, const glm::vec3& wi) {
                                      return evaluateBsdfLobes(m, wo, wi).specular;
                                  }};

// Samples `sampled` and compares against the pdf of `claimed` (the same material, except in the
// test that shows the chi-square test rejects a wrong pdf).
SamplingStudy runStudy(const Sampler& sampler, const Material& sampled, const Material& claimed,
                       const glm::vec3& wo, uint seed) {
    const SphereBins bins;
    SamplingStudy study;
    study.observed.assign(std::size_t(bins.count()) + 1, 0.0); // last cell: invalid samples
    Rng rng = makeRng(0x5eedu, seed, 7u);
    int invalid = 0;
    for (int n = 0; n < kSamplingStudySamples; ++n) {
        const glm::vec3 u(nextFloat(rng), nextFloat(rng), nextFloat(rng));
        const BsdfSample s = sampler.sample(sampled, wo, u);
        if (!s.valid) {
            ++invalid;
            continue;
        }
        study.observed[std::size_t(bins.binOf(s.wi))] += 1.0;
        const double pdf = sampler.pdf(sampled, wo, s.wi);
        study.worstPdfError = std::max(study.worstPdfError, relativeError(s.pdf, pdf));
        const glm::vec3 expectedWeight =
            sampler.f(sampled, wo, s.wi) * std::abs(s.wi.z) / float(pdf);
        for (int k = 0; k < 3; ++k)
            study.worstWeightError =
                std::max(study.worstWeightError, relativeError(s.weight[k], expectedWeight[k]));
    }
    study.observed.back() = invalid;
    study.invalidFraction = double(invalid) / kSamplingStudySamples;
    const std::vector<double> probabilities = integratePerBin(
        bins, [&](const glm::vec3& wi) { return double(sampler.pdf(claimed, wo, wi)); });
    for (const double p : probabilities) {
        study.expected.push_back(p * kSamplingStudySamples);
        study.pdfIntegral += p;
    }
    study.expected.push_back(std::max(0.0, 1.0 - study.pdfIntegral) * kSamplingStudySamples);
    study.chiSquare = chiSquareTest(study.observed, study.expected);
    return study;
}

// The three checks on one set of samples, printed under `name`.
void checkSampler(const Sampler& sampler, const BsdfCase& c, const std::string& name) {
    const SamplingStudy study = runStudy(sampler, c.material, c.material, c.wo, uint(name.size()));
    const ChiSquareResult& chi = study.chiSquare;
    std::printf("[chi-square] %-45s chi2 %9.1f dof %5d p %.3f pooled %4d invalid %.4f "
                "integral %.5f\n",
                name.c_str(), chi.statistic, chi.degreesOfFreedom, chi.pValue, chi.pooledBins,
                study.invalidFraction, study.pdfIntegral);

    // The pdf integrates to one minus the probability of an invalid sample: quadrature error
    // (measured below 1e-4) plus 4 standard deviations of the invalid count.
    const double p = study.invalidFraction;
    const double tolerance = 1e-3 + 4.0 * std::sqrt(p * (1.0 - p) / kSamplingStudySamples);
    EXPECT_NEAR(study.pdfIntegral, 1.0 - p, tolerance) << "pdf integral against invalid samples";
    EXPECT_LE(study.pdfIntegral, 1.0 + 1e-3);

    // The histogram matches the pdf integrated per bin; both samplers' cases form the family.
    const double cases = 2.0 * double(samplingCases().size());
    const double threshold = 1.0 - std::pow(1.0 - kFamilySignificance, 1.0 / cases);
    EXPECT_EQ(chi.impossibleObservations, 0) << "samples where the pdf is zero";
    EXPECT_GT(chi.pValue, threshold) << "chi-square " << chi.statistic << ", dof "
                                     << chi.degreesOfFreedom << ": sampling does not match the pdf";

    // Each sample reports the pdf the pdf function gives and the weight f |cos| / pdf.
    EXPECT_LT(study.worstPdfError, 1e-5) << "sample pdf against the pdf function";
    EXPECT_LT(study.worstWeightError, 1e-4) << "weight against f * |cos| / pdf";
}

class BsdfSampling : public ::testing::TestWithParam<BsdfCase> {};

// One test per case runs all three checks on one set of samples: ctest runs every test in its
// own process, so separate tests would draw and integrate everything three times.
TEST_P(BsdfSampling, MatchesPdf) {
    checkSampler(kWholeBsdf, GetParam(), GetParam().name);
}

// The specular lobes alone, as the reflection pass samples them.
TEST_P(BsdfSampling, SpecularReflectionMatchesItsPdf) {
    checkSampler(kSpecularReflection, GetParam(), "specular " + GetParam().name);
}

// The test has power: it fails a pdf whose roughness is 10% off, and one that gives the coat of
// a stack half its share of directions.
TEST(ChiSquare, RejectsAWrongPdf) {
    const glm::vec3 gold(0.95f, 0.64f, 0.54f);
    const glm::vec3 wo = viewAt(30);
    const Material rough = packStack({conductorLayer(gold, 0.5f)});
    const Material rougher = packStack({conductorLayer(gold, 0.55f)});
    const double wrongRoughness = runStudy(kWholeBsdf, rough, rougher, wo, 1u).chiSquare.pValue;
    const Material coated = packStack({coatLayer(0.2f), diffuseLayer(glm::vec3(0.8f))});
    const Material halfCoated =
        packStack({coatLayer(0.2f, 1.5f, 0.5f), diffuseLayer(glm::vec3(0.8f))});
    const double wrongShare = runStudy(kWholeBsdf, coated, halfCoated, wo, 2u).chiSquare.pValue;
    std::printf("[chi-square] wrong pdfs: roughness p %.3g, layer share p %.3g\n", wrongRoughness,
                wrongShare);
    EXPECT_LT(wrongRoughness, 1e-6);
    EXPECT_LT(wrongShare, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Cases, BsdfSampling, ::testing::ValuesIn(samplingCases()),
                         [](const auto& info) { return info.param.name; });

} // namespace
} // namespace glint::shading::testing
