#include <fourlegs/sweep/stats.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fourlegs::sweep {
namespace {

TEST(SweepStats, IncompleteBetaMatchesTheBinomialSum) {
  // I_x(a, b) for whole a, b is a binomial tail: I_0.4(2, 3) = P(at least 2 of 4 at p = 0.4).
  EXPECT_NEAR(incomplete_beta(2, 3, 0.4), 0.5248, 1e-12);
  EXPECT_NEAR(incomplete_beta(1, 1, 0.3), 0.3, 1e-12);                     // the uniform distribution
  EXPECT_NEAR(incomplete_beta(5, 1, 0.9), std::pow(0.9, 5), 1e-12);        // I_x(a, 1) = x^a
  EXPECT_NEAR(incomplete_beta(1, 7, 0.2), 1.0 - std::pow(0.8, 7), 1e-12);  // I_x(1, b) = 1 - (1 - x)^b
  EXPECT_EQ(incomplete_beta(2, 3, 0.0), 0.0);
  EXPECT_EQ(incomplete_beta(2, 3, 1.0), 1.0);
}

TEST(SweepStats, StudentCdfMatchesItsClosedForms) {
  for (const double t : {-30.0, -2.5, -0.3, 0.0, 0.7, 4.0, 100.0}) {
    // One degree of freedom is the Cauchy distribution; two have a closed form too.
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-12) << t;
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-12) << t;
  }
}

TEST(SweepStats, QuantilesMatchTheTable) {
  // Two-sided 95 % critical values of Student's t, as every statistics table prints them.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2622, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 19), 2.0930, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 1000), 1.9623, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.2622, 1e-4);
}

TEST(SweepStats, EstimateGivesTheMeanAndTheInterval) {
  const Estimate e = estimate({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(e.n, 8);
  EXPECT_DOUBLE_EQ(e.mean, 5.0);
  EXPECT_NEAR(e.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(e.half_width, 2.3646 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-3);
  EXPECT_TRUE(e.has_interval());
  const Estimate one = estimate({3});
  EXPECT_FALSE(one.has_interval());
  EXPECT_DOUBLE_EQ(one.mean, 3.0);
  EXPECT_EQ(estimate({}).n, 0);
}

TEST(SweepStats, PairedTestOnTheDifferences) {
  // Differences 1, 1, 2, 2, -1: mean 1, sd sqrt(1.5), t = 1 / (sqrt(1.5) / sqrt(5)) = 1.8257.
  const Comparison c = paired_t_test({1, 2, 3, 4, 5}, {0, 1, 1, 2, 6});
  ASSERT_TRUE(c.valid);
  EXPECT_TRUE(c.paired);
  EXPECT_EQ(c.n_a, 5);
  EXPECT_DOUBLE_EQ(c.difference, 1.0);
  EXPECT_NEAR(c.t, 1.0 / (std::sqrt(1.5) / std::sqrt(5.0)), 1e-12);
  EXPECT_DOUBLE_EQ(c.df, 4.0);
  EXPECT_NEAR(c.p, 2.0 * student_t_cdf(-c.t, 4), 1e-12);
  EXPECT_GT(c.p, 0.10);  // t(4) at 1.83 is not significant: the 5 % value is 2.78
  EXPECT_LT(c.p, 0.20);
  // A constant shift has no spread: as strong as evidence gets; no shift at all: none.
  EXPECT_EQ(paired_t_test({3, 4, 5}, {1, 2, 3}).p, 0.0);
  EXPECT_EQ(paired_t_test({3, 4, 5}, {3, 4, 5}).p, 1.0);
  EXPECT_FALSE(paired_t_test({1}, {2}).valid);
}

TEST(SweepStats, WelchTestWithUnequalVariances) {
  // va = (5/3) / 4, vb = 10 / 5: se = sqrt(2.41667), t = -3.5 / se, df by Welch-Satterthwaite.
  const Comparison c = welch_t_test({1, 2, 3, 4}, {2, 4, 6, 8, 10});
  ASSERT_TRUE(c.valid);
  EXPECT_FALSE(c.paired);
  EXPECT_DOUBLE_EQ(c.difference, -3.5);
  const double va = (5.0 / 3.0) / 4.0;
  const double vb = 2.0;
  EXPECT_NEAR(c.t, -3.5 / std::sqrt(va + vb), 1e-12);
  EXPECT_NEAR(c.df, (va + vb) * (va + vb) / (va * va / 3.0 + vb * vb / 4.0), 1e-12);
  EXPECT_GT(c.p, 0.05);
  EXPECT_LT(c.p, 0.10);
  EXPECT_FALSE(welch_t_test({1}, {1, 2}).valid);
}

}  // namespace
}  // namespace fourlegs::sweep
