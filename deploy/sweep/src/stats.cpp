#include <fourlegs/sweep/stats.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fourlegs::sweep {

namespace {

// The continued fraction of I_x(a, b) by the modified Lentz method; converges fast for
// x < (a + 1) / (a + b + 2), which the caller arranges by symmetry.
double beta_continued_fraction(double a, double b, double x) {
  constexpr int kMaxTerms = 300;
  constexpr double kEpsilon = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxTerms; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return h;
}

double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

double variance_of(const std::vector<double>& values, double mean) {
  if (values.size() < 2) return 0.0;
  double sum = 0.0;
  for (const double v : values) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(values.size() - 1);
}

double two_sided_p(double t, double df) { return std::clamp(2.0 * student_t_cdf(-std::fabs(t), df), 0.0, 1.0); }

}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double x = df / (df + t * t);
  const double tail = 0.5 * incomplete_beta(df / 2.0, 0.5, x);  // P(T > |t|)
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  // Bisection on the cdf: slow next to a series, but exact to 1e-12 for every df, and a summary
  // calls it a few dozen times.
  double low = -1.0;
  double high = 1.0;
  while (student_t_cdf(low, df) > p) low *= 2.0;
  while (student_t_cdf(high, df) < p) high *= 2.0;
  for (int i = 0; i < 200 && high - low > 1e-12; ++i) {
    const double mid = 0.5 * (low + high);
    (student_t_cdf(mid, df) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

Estimate estimate(const std::vector<double>& values) {
  Estimate e;
  e.n = static_cast<int>(values.size());
  e.mean = mean_of(values);
  if (e.n < 2) return e;
  e.sd = std::sqrt(variance_of(values, e.mean));
  e.half_width = student_t_quantile(0.975, e.n - 1) * e.sd / std::sqrt(static_cast<double>(e.n));
  return e;
}

Comparison paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  Comparison c;
  c.paired = true;
  c.n_a = c.n_b = static_cast<int>(std::min(a.size(), b.size()));
  std::vector<double> differences;
  differences.reserve(static_cast<std::size_t>(c.n_a));
  for (int i = 0; i < c.n_a; ++i) differences.push_back(a[i] - b[i]);
  const Estimate d = estimate(differences);
  c.difference = d.mean;
  c.half_width = d.half_width;
  c.df = c.n_a - 1;
  if (c.n_a < 2) return c;
  if (d.sd == 0.0) {
    // Every pair differs by the same amount: no spread to test against. Equal pairs give no
    // evidence of a difference (p = 1); a constant non-zero difference is as strong as it gets.
    c.t = d.mean == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), d.mean);
    c.p = d.mean == 0.0 ? 1.0 : 0.0;
    c.valid = true;
    return c;
  }
  c.t = d.mean / (d.sd / std::sqrt(static_cast<double>(c.n_a)));
  c.p = two_sided_p(c.t, c.df);
  c.valid = true;
  return c;
}

Comparison welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  Comparison c;
  c.n_a = static_cast<int>(a.size());
  c.n_b = static_cast<int>(b.size());
  const double mean_a = mean_of(a);
  const double mean_b = mean_of(b);
  c.difference = mean_a - mean_b;
  if (c.n_a < 2 || c.n_b < 2) return c;
  const double va = variance_of(a, mean_a) / c.n_a;
  const double vb = variance_of(b, mean_b) / c.n_b;
  const double se = std::sqrt(va + vb);
  if (se == 0.0) {
    c.t = c.difference == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), c.difference);
    c.p = c.difference == 0.0 ? 1.0 : 0.0;
    c.df = c.n_a + c.n_b - 2;
    c.valid = true;
    return c;
  }
  // Welch-Satterthwaite degrees of freedom.
  c.df = (va + vb) * (va + vb) / (va * va / (c.n_a - 1) + vb * vb / (c.n_b - 1));
  c.t = c.difference / se;
  c.p = two_sided_p(c.t, c.df);
  c.half_width = student_t_quantile(0.975, c.df) * se;
  c.valid = true;
  return c;
}

}  // namespace fourlegs::sweep
