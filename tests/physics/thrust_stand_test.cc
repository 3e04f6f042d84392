// The thrust-stand fit against its generating truth: exact recovery without noise, and with
// noise, estimates whose spread over many seeded tables matches the reported standard errors.
#include "dodge/physics/thrust_stand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dodge/physics/errors.h"

namespace dodge {
namespace {

std::vector<ThrustStandSample> Table(double c0, double c1, double c2, double kappa, double noise,
                                     uint64_t seed, int rows = 120) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ThrustStandSample> out;
  for (int i = 0; i < rows; ++i) {
    const double w = 200.0 + 2400.0 * i / (rows - 1);
    const double thrust = c0 * w * w + c1 * w + c2;
    out.push_back({w, thrust + noise * n(rng), kappa * thrust + 0.02 * noise * n(rng), i + 2});
  }
  return out;
}

TEST(ThrustStand, RecoversExactDataExactly) {
  const auto table = Table(1.562522e-6, 0.0, 0.0, 0.022, 0.0, 1);
  const ThrustStandFit q = FitThrustStand(table, ThrustTerms::kQuadratic);
  EXPECT_NEAR(q.c0.value, 1.562522e-6, 1e-17);
  EXPECT_EQ(q.c1.value, 0.0);
  ASSERT_TRUE(q.yaw_torque_coefficient.has_value());
  EXPECT_NEAR(q.yaw_torque_coefficient->value, 0.022, 1e-14);
  const ThrustStandFit f =
      FitThrustStand(Table(2e-8, 3e-6, -0.002, 0.005, 0.0, 1), ThrustTerms::kFull);
  EXPECT_NEAR(f.c0.value, 2e-8, 1e-18);
  EXPECT_NEAR(f.c1.value, 3e-6, 1e-14);
  EXPECT_NEAR(f.c2.value, -0.002, 1e-11);
  EXPECT_LT(f.thrust_rms, 1e-12);
}

TEST(ThrustStand, StandardErrorsMatchTheSpreadOfEstimates) {
  // 300 tables with 0.02 N noise: the estimates' standard deviation should equal the reported
  // standard error (within sampling error of the deviation, ~4 % for 300 draws).
  const double c0 = 2.0e-8 * 100, c1 = 1e-4, c2 = -0.05, kappa = 0.01;
  std::vector<double> e0, e2, ek;
  double se0 = 0, se2 = 0, sek = 0;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const ThrustStandFit f =
        FitThrustStand(Table(c0, c1, c2, kappa, 0.02, seed + 10), ThrustTerms::kFull);
    e0.push_back(f.c0.value - c0);
    e2.push_back(f.c2.value - c2);
    ek.push_back(f.yaw_torque_coefficient->value - kappa);
    se0 += f.c0.standard_error / 300;
    se2 += f.c2.standard_error / 300;
    sek += f.yaw_torque_coefficient->standard_error / 300;
  }
  auto spread = [](const std::vector<double>& e) {
    double m = 0, v = 0;
    for (double x : e) m += x / static_cast<double>(e.size());
    for (double x : e) v += (x - m) * (x - m) / static_cast<double>(e.size() - 1);
    return std::sqrt(v);
  };
  EXPECT_NEAR(spread(e0) / se0, 1.0, 0.15);
  EXPECT_NEAR(spread(e2) / se2, 1.0, 0.15);
  EXPECT_NEAR(spread(ek) / sek, 1.0, 0.15);
}

TEST(ThrustStand, TooLittleDataIsAnInputError) {
  auto table = Table(1e-6, 0, 0, 0.01, 0.0, 1, 4);
  EXPECT_THROW(FitThrustStand(table, ThrustTerms::kFull), InputError);
  for (auto& s : table) s.speed = 0.0;
  EXPECT_THROW(FitThrustStand(table, ThrustTerms::kQuadratic), InputError);
}

}  // namespace
}  // namespace dodge
