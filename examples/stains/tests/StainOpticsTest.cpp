// The stain film's optics against closed forms and Monte Carlo.
#include "StainOptics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace opal::stains;

TEST(StainOptics, ExponentialIntegralsMatchTabulatedValues) {
    // Abramowitz and Stegun, table 5.1.
    EXPECT_NEAR(exponentialIntegral(1, 1.0), 0.219383934395520, 1e-13);
    EXPECT_NEAR(exponentialIntegral(2, 1.0), 0.148495506775922, 1e-13);
    EXPECT_NEAR(exponentialIntegral(3, 1.0), 0.109691967197760, 1e-13);  // (exp(-1) - E2(1)) / 2
    EXPECT_NEAR(exponentialIntegral(1, 0.1), 1.822923958419390, 1e-12);
    EXPECT_NEAR(exponentialIntegral(1, 5.0), 1.148295591275e-3, 1e-14);
    EXPECT_NEAR(exponentialIntegral(3, 0.5), 0.221604364, 1e-9);
}

TEST(StainOptics, DiffuseTransmittanceIsTheCosineWeightedAverageOfTheDirectionalOne) {
    EXPECT_DOUBLE_EQ(diffuseTransmittance(0.0), 1.0);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (const double tau : {0.05, 0.3, 1.0, 2.5}) {
        // Directions from a Lambertian sky: the cosine mu has density 2 mu, so mu = sqrt(u).
        const int samples = 400000;
        double sum = 0.0, sum_squares = 0.0;
        for (int i = 0; i < samples; ++i) {
            const double t = directionalTransmittance(tau, std::sqrt(uniform(random)));
            sum += t;
            sum_squares += t * t;
        }
        const double mean = sum / samples;
        const double error = std::sqrt((sum_squares / samples - mean * mean) / samples);
        EXPECT_NEAR(diffuseTransmittance(tau), mean, 4.0 * error + 1e-12) << "tau " << tau;
    }
}

TEST(StainOptics, TheSalivaReflectionStaysAndWhatIsBeneathIsAttenuated) {
    const glm::dvec3 radiance(0.8, 0.7, 0.6), saliva(0.1, 0.1, 0.1), enamel(0.05, 0.05, 0.05);
    const glm::dvec3 clean = stainedRadiance(radiance, saliva, enamel, glm::dvec3(0.0), 0.7);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(clean[c], radiance[c], 1e-15);
    const glm::dvec3 tau(0.1, 0.3, 0.9);
    const double mu = 0.6;
    const glm::dvec3 out = stainedRadiance(radiance, saliva, enamel, tau, mu);
    for (int c = 0; c < 3; ++c) {
        const double leaving = std::exp(-tau[c] / mu);
        const double beneath = radiance[c] - 0.15;
        const double expected = 0.1 + 0.05 * leaving * leaving + beneath * 2.0 * exponentialIntegral(3, tau[c]) * leaving;
        EXPECT_NEAR(out[c], expected, 1e-15);
        EXPECT_GT(out[c], saliva[c]);
    }
    EXPECT_GT(out.r, out.g);
    EXPECT_GT(out.g, out.b) << "a film that absorbs blue most leaves the tooth yellow-brown";
}

TEST(StainOptics, StainIsFullAtTheMarginAndFadesOverTheBand) {
    EXPECT_DOUBLE_EQ(stainAmount(0.0, 0.0, 0.4, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(stainAmount(0.2, 0.0, 0.4, 0.0), 0.5);
    EXPECT_DOUBLE_EQ(stainAmount(0.4, 0.0, 0.4, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(stainAmount(0.9, 0.0, 0.4, 0.1), 0.1);
    EXPECT_DOUBLE_EQ(stainAmount(0.1, 0.0, 0.4, 0.5), 1.0);
    // A whole tooth: nothing on the roots, full at the gum line.
    EXPECT_DOUBLE_EQ(stainAmount(0.3, 0.4, 0.4, 0.2), 0.0);
    EXPECT_DOUBLE_EQ(stainAmount(0.4, 0.4, 0.4, 0.2), 1.0);
    EXPECT_DOUBLE_EQ(stainAmount(0.6, 0.4, 0.4, 0.0), 0.5);
}
