// Kernel normalisation and gradients. Reference: the kernels' defining property int W dV = 1 and
// F(r) r = dW/dr (exact calculus); tolerances are those of the quadrature / finite difference used.
#include <gtest/gtest.h>

#include <cmath>

#include "shoal/physics/kernels.hpp"

namespace shoal {
namespace {

template <class K>
double integral(const K& k, int dim, double h) {
  // Midpoint rule on a grid of spacing h/100 over the support (error O(spacing^2) ~ 1e-5).
  const double s = h / 100, R = 2 * h;
  const int n = int(R / s);
  double sum = 0;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      const double x = (i + 0.5) * s, z = (j + 0.5) * s;
      if (dim == 2) {
        const double r = std::sqrt(x * x + z * z);
        if (r < R) sum += k.w(real(r)) * s * s;
      } else {
        for (int l = -n; l < n; ++l) {
          const double y = (l + 0.5) * s, r = std::sqrt(x * x + y * y + z * z);
          if (r < R) sum += k.w(real(r)) * s * s * s;
        }
      }
    }
  return sum;
}

TEST(Kernels, WendlandIntegratesToOne2D) { EXPECT_NEAR(integral(WendlandC2(0.1, 2), 2, 0.1), 1.0, 1e-3); }
TEST(Kernels, CubicIntegratesToOne2D) { EXPECT_NEAR(integral(CubicSpline(0.1, 2), 2, 0.1), 1.0, 1e-3); }

// 3D on a coarser grid (h/25): quadrature error ~1e-3.
template <class K>
double integral3(const K& k, double h) {
  const double s = h / 25, R = 2 * h;
  const int n = int(R / s);
  double sum = 0;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int l = -n; l < n; ++l) {
        const double x = (i + 0.5) * s, y = (l + 0.5) * s, z = (j + 0.5) * s, r = std::sqrt(x * x + y * y + z * z);
        if (r < R) sum += k.w(real(r)) * s * s * s;
      }
  return sum;
}
TEST(Kernels, WendlandIntegratesToOne3D) { EXPECT_NEAR(integral3(WendlandC2(0.1, 3), 0.1), 1.0, 3e-3); }
TEST(Kernels, CubicIntegratesToOne3D) { EXPECT_NEAR(integral3(CubicSpline(0.1, 3), 0.1), 1.0, 3e-3); }

template <class K>
void check_gradient(const K& k, double h) {
  for (double q = 0.05; q < 1.99; q += 0.05) {
    const double r = q * h, e = 1e-4 * h;
    const double dwdr = (double(k.w(real(r + e))) - double(k.w(real(r - e)))) / (2 * e);
    const double scale = std::abs(double(k.grad_factor(real(0.5 * h))) * 0.5 * h);
    EXPECT_NEAR(double(k.grad_factor(real(r))) * r, dwdr, 2e-3 * scale) << "q = " << q;
  }
  EXPECT_NEAR(k.w(real(2 * h)), 0.0, 1e-6 * k.w(0));
}

TEST(Kernels, WendlandGradientMatchesFiniteDifference) {
  check_gradient(WendlandC2(0.05, 2), 0.05);
  check_gradient(WendlandC2(0.05, 3), 0.05);
}
TEST(Kernels, CubicGradientMatchesFiniteDifference) {
  check_gradient(CubicSpline(0.05, 2), 0.05);
  check_gradient(CubicSpline(0.05, 3), 0.05);
}

TEST(Kernels, CubicIsContinuousAtQEqualOne) {
  const CubicSpline k(1.0, 3);
  EXPECT_NEAR(k.w(real(1 - 1e-6)), k.w(real(1 + 1e-6)), 1e-5);
  EXPECT_NEAR(k.grad_factor(real(1 - 1e-6)), k.grad_factor(real(1 + 1e-6)), 1e-5);
  EXPECT_NEAR(k.tensile_f4(real(1.0 / 1.5)), 1.0, 1e-5);  // f = W(r)/W(dp) = 1 at r = dp
}

}  // namespace
}  // namespace shoal
