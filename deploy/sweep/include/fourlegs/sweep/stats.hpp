#pragma once
// The statistics of a sweep's summary: a mean with its 95 % confidence interval (Student's t),
// and the tests that compare two variants: the paired t-test where the matches pair by seed,
// Welch's t-test where they do not. Two-sided p-values.

#include <optional>
#include <vector>

namespace fourlegs::sweep {

// Regularised incomplete beta function I_x(a, b), for a, b > 0 and x in [0, 1].
double incomplete_beta(double a, double b, double x);
// P(T <= t) for Student's t with `df` degrees of freedom (df > 0, not necessarily whole).
double student_t_cdf(double t, double df);
// The t with P(T <= t) = p, for p in (0, 1).
double student_t_quantile(double p, double df);

struct Estimate {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation; 0 for n < 2
  double half_width = 0.0;  // of the 95 % interval; nullopt-like: valid only when n >= 2
  bool has_interval() const { return n >= 2; }
  double low() const { return mean - half_width; }
  double high() const { return mean + half_width; }
};

// Mean and 95 % interval of the values (t with n - 1 degrees of freedom).
Estimate estimate(const std::vector<double>& values);

struct Comparison {
  bool paired = false;
  int n_a = 0;
  int n_b = 0;            // paired: both the number of pairs
  double difference = 0;  // mean of a minus mean of b (paired: mean of the differences)
  double half_width = 0;  // 95 % interval of the difference
  double t = 0;
  double df = 0;
  double p = 1;        // two-sided
  bool valid = false;  // false with too few values, or none varying
};

// Paired t-test on a[i] - b[i] (same length, at least 2 pairs).
Comparison paired_t_test(const std::vector<double>& a, const std::vector<double>& b);
// Welch's t-test (at least 2 values each).
Comparison welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace fourlegs::sweep
