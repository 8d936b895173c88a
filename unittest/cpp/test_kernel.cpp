// Unit tests for the smoothing kernels (sph_exlo_kernel.h)

#include "sph_exlo_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace SPHExlo_NS;

namespace {

const KernelType all_types[] = {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2,
                                KernelType::WENDLAND_C4};

struct KernelCase {
  KernelType type;
  int dim;
  double h;
};

// every kernel in both dimensions, at two smoothing lengths (one of SI size)
std::vector<KernelCase> all_cases()
{
  std::vector<KernelCase> cases;
  for (KernelType t : all_types)
    for (int d : {2, 3})
      for (double h : {1.0, 3.7e-4}) cases.push_back({t, d, h});
  return cases;
}

std::string label(const KernelCase &c)
{
  return std::string(kernel_name(c.type)) + " dim " + std::to_string(c.dim) + " h " +
      std::to_string(c.h);
}

// radial midpoint rule for the integral of W over the plane / space:
//   2-D: int_0^2h 2 pi r W(r) dr,   3-D: int_0^2h 4 pi r^2 W(r) dr
double radial_integral(const Kernel &k, int n)
{
  const double dr = k.support() / n;
  double sum = 0.0;
  for (int i = 0; i < n; i++) {
    const double r = (i + 0.5) * dr;
    const double shell = (k.dim == 2) ? 2.0 * M_PI * r : 4.0 * M_PI * r * r;
    sum += shell * k.w(r) * dr;
  }
  return sum;
}

// Cartesian lattice sum  sum_j W(|x_j - x0|) dx^d  over a square/cubic lattice with
// spacing dx, shifted by an arbitrary offset x0 so that no lattice point sits at r = 0
double lattice_sum(const Kernel &k, double dx, const double x0[3])
{
  const int n = static_cast<int>(std::ceil(k.support() / dx)) + 2;
  double sum = 0.0;
  const int nz = (k.dim == 3) ? n : 0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int l = -nz; l <= nz; l++) {
        const double x = i * dx - x0[0];
        const double y = j * dx - x0[1];
        const double z = (k.dim == 3) ? l * dx - x0[2] : 0.0;
        sum += k.w(std::sqrt(x * x + y * y + z * z));
      }
  return sum * std::pow(dx, k.dim);
}

}    // namespace

TEST(Kernel, RadialIntegralIsOne)
{
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    // midpoint error is O(n^-2), far below the 1e-3 the normalisation must meet
    EXPECT_NEAR(radial_integral(k, 20000), 1.0, 1.0e-6) << label(c);
  }
}

TEST(Kernel, LatticeSumIsOne)
{
  const double x0[3] = {0.123, -0.311, 0.057};
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    const double offset[3] = {x0[0] * c.h, x0[1] * c.h, x0[2] * c.h};
    // h/dx = 2.5, a typical SPH resolution
    EXPECT_NEAR(lattice_sum(k, c.h / 2.5, offset), 1.0, 1.0e-3) << label(c);
  }
}

TEST(Kernel, HandValues)
{
  // cubic B-spline, support 2h: W(q) = sigma/h^d (1 - 3/2 q^2 + 3/4 q^3) for q < 1,
  // sigma/h^d (2 - q)^3 / 4 for 1 <= q < 2; sigma = 10/(7 pi) in 2-D, 1/pi in 3-D
  {
    const double h = 0.5;
    const Kernel k3(KernelType::CUBIC_SPLINE, 3, h);
    const double n3 = 1.0 / (M_PI * h * h * h);
    EXPECT_DOUBLE_EQ(k3.w(0.0), n3);
    EXPECT_DOUBLE_EQ(k3.w(0.5 * h), n3 * (1.0 - 1.5 * 0.25 + 0.75 * 0.125));
    EXPECT_DOUBLE_EQ(k3.w(1.0 * h), n3 * 0.25);
    EXPECT_DOUBLE_EQ(k3.w(1.5 * h), n3 * 0.25 * 0.125);
    const Kernel k2(KernelType::CUBIC_SPLINE, 2, h);
    const double n2 = 10.0 / (7.0 * M_PI * h * h);
    EXPECT_DOUBLE_EQ(k2.w(0.0), n2);
    EXPECT_DOUBLE_EQ(k2.w(1.5 * h), n2 * 0.25 * 0.125);
  }
  // Wendland C2, support 2h: W(q) = sigma/h^d (1 - q/2)^4 (2q + 1),
  // sigma = 7/(4 pi) in 2-D, 21/(16 pi) in 3-D
  {
    const double h = 0.5;
    const Kernel k3(KernelType::WENDLAND_C2, 3, h);
    const double n3 = 21.0 / (16.0 * M_PI * h * h * h);
    EXPECT_DOUBLE_EQ(k3.w(0.0), n3);
    EXPECT_DOUBLE_EQ(k3.w(1.0 * h), n3 * 0.0625 * 3.0);    // (1/2)^4 * 3
    const Kernel k2(KernelType::WENDLAND_C2, 2, h);
    const double n2 = 7.0 / (4.0 * M_PI * h * h);
    EXPECT_DOUBLE_EQ(k2.w(0.0), n2);
    EXPECT_DOUBLE_EQ(k2.w(1.5 * h), n2 * std::pow(0.25, 4) * 4.0);    // (1/4)^4 * 4
  }
  // Wendland C4, support 2h: W(q) = sigma/h^d (1 - q/2)^6 (35/12 q^2 + 3 q + 1),
  // sigma = 9/(4 pi) in 2-D, 495/(256 pi) in 3-D
  {
    const double h = 0.5;
    const Kernel k3(KernelType::WENDLAND_C4, 3, h);
    const double n3 = 495.0 / (256.0 * M_PI * h * h * h);
    EXPECT_DOUBLE_EQ(k3.w(0.0), n3);
    EXPECT_DOUBLE_EQ(k3.w(1.0 * h), n3 * 83.0 / 768.0);    // (1/2)^6 * 83/12
    const Kernel k2(KernelType::WENDLAND_C4, 2, h);
    const double n2 = 9.0 / (4.0 * M_PI * h * h);
    EXPECT_DOUBLE_EQ(k2.w(0.0), n2);
    EXPECT_DOUBLE_EQ(k2.w(1.5 * h), n2 * 193.0 / 65536.0);    // (1/4)^6 * 193/16
  }
}

TEST(Kernel, RuntimeMatchesTemplate)
{
  // w() / dw_over_r() dispatch on the stored type to w_as<K>() / dw_over_r_as<K>()
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    for (double q : {0.0, 0.2, 0.9, 1.0, 1.4, 1.99, 2.0, 3.0}) {
      const double r = q * c.h;
      double w = 0.0, f = 0.0;
      switch (c.type) {
        case KernelType::CUBIC_SPLINE:
          w = k.w_as<KernelType::CUBIC_SPLINE>(r);
          f = k.dw_over_r_as<KernelType::CUBIC_SPLINE>(r);
          break;
        case KernelType::WENDLAND_C2:
          w = k.w_as<KernelType::WENDLAND_C2>(r);
          f = k.dw_over_r_as<KernelType::WENDLAND_C2>(r);
          break;
        case KernelType::WENDLAND_C4:
          w = k.w_as<KernelType::WENDLAND_C4>(r);
          f = k.dw_over_r_as<KernelType::WENDLAND_C4>(r);
          break;
      }
      EXPECT_EQ(k.w(r), w) << label(c) << " q " << q;
      EXPECT_EQ(k.dw_over_r(r), f) << label(c) << " q " << q;
    }
  }
}

TEST(Kernel, WendlandC4IsC4AtSupportEdge)
{
  // W ~ (2 - q)^6 near q = 2: W, W', ..., W'''' all vanish there, so (1/r) dW/dr falls
  // off like (2 - q)^5; check the power by halving the distance to the edge
  for (int d : {2, 3}) {
    const Kernel k(KernelType::WENDLAND_C4, d, 1.0);
    const double e = 1.0e-2;
    EXPECT_NEAR(k.w(2.0 - e) / k.w(2.0 - 0.5 * e), 64.0, 0.5) << "dim " << d;
    EXPECT_NEAR(k.dw_over_r(2.0 - e) / k.dw_over_r(2.0 - 0.5 * e), 32.0, 0.5) << "dim " << d;
  }
}

TEST(Kernel, ZeroOutsideSupport)
{
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    EXPECT_DOUBLE_EQ(k.support(), 2.0 * c.h) << label(c);
    for (double q : {2.0, 2.0000001, 2.5, 10.0, 1.0e6}) {
      EXPECT_EQ(k.w(q * c.h), 0.0) << label(c) << " q " << q;
      EXPECT_EQ(k.dw_over_r(q * c.h), 0.0) << label(c) << " q " << q;
    }
    // and the kernel goes continuously to zero at the edge of the support
    EXPECT_LT(k.w(1.999999 * c.h), 1.0e-15 * k.w(0.0)) << label(c);
    EXPECT_GT(k.w(1.99 * c.h), 0.0) << label(c);
  }
}

TEST(Kernel, ContinuousAtInnerJoin)
{
  // the cubic spline's two pieces meet at q = 1 with equal value and slope
  for (int d : {2, 3}) {
    const Kernel k(KernelType::CUBIC_SPLINE, d, 1.0);
    const double eps = 1.0e-9;
    EXPECT_NEAR(k.w(1.0 - eps), k.w(1.0 + eps), 1.0e-8 * k.w(1.0));
    EXPECT_NEAR(k.dwdr(1.0 - eps), k.dwdr(1.0 + eps), 1.0e-8 * std::fabs(k.dwdr(1.0)));
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifference)
{
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    const double step = 1.0e-5 * c.h;
    // stay away from r = 0 (dW/dr = 0), the cubic join at q = 1 and the edge q = 2
    for (double q : {0.05, 0.3, 0.7, 0.95, 1.05, 1.3, 1.6, 1.9}) {
      const double r = q * c.h;
      // central difference dW/dr ~ (W(r + d) - W(r - d)) / (2 d)
      const double fd = (k.w(r + step) - k.w(r - step)) / (2.0 * step);
      const double analytic = k.dw_over_r(r) * r;
      EXPECT_NEAR(analytic, fd, 1.0e-6 * std::fabs(fd)) << label(c) << " q " << q;
      EXPECT_DOUBLE_EQ(k.dwdr(r), analytic) << label(c) << " q " << q;
      EXPECT_LT(analytic, 0.0) << label(c) << " q " << q;    // W decreases monotonically
    }
  }
}

TEST(Kernel, DerivativeFiniteAtOrigin)
{
  // (1/r) dW/dr -> W''(0): cubic  sigma/h^(d+2) * (-3),  Wendland C2  sigma/h^(d+2) * (-5),
  // Wendland C4  sigma/h^(d+2) * (-14/3)  (dW/dq = -7/3 q (1 - q/2)^5 (5 q + 2) ~ -14/3 q)
  const double h = 0.8;
  const Kernel cubic(KernelType::CUBIC_SPLINE, 3, h);
  const Kernel wend(KernelType::WENDLAND_C2, 2, h);
  const Kernel wend4_2(KernelType::WENDLAND_C4, 2, h);
  const Kernel wend4_3(KernelType::WENDLAND_C4, 3, h);
  EXPECT_DOUBLE_EQ(cubic.dw_over_r(0.0), -3.0 / (M_PI * std::pow(h, 5)));
  EXPECT_DOUBLE_EQ(wend.dw_over_r(0.0), -5.0 * 7.0 / (4.0 * M_PI * std::pow(h, 4)));
  EXPECT_DOUBLE_EQ(wend4_2.dw_over_r(0.0), -14.0 / 3.0 * 9.0 / (4.0 * M_PI * std::pow(h, 4)));
  EXPECT_DOUBLE_EQ(wend4_3.dw_over_r(0.0), -14.0 / 3.0 * 495.0 / (256.0 * M_PI * std::pow(h, 5)));
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    EXPECT_TRUE(std::isfinite(k.dw_over_r(0.0))) << label(c);
    // and it is the limit of the values next to the origin
    EXPECT_NEAR(k.dw_over_r(1.0e-9 * c.h), k.dw_over_r(0.0), 1.0e-6 * std::fabs(k.dw_over_r(0.0)))
        << label(c);
    // gradient grad_i W_ij = dw_over_r(r) (x_i - x_j) at coincident points is exactly zero
    const double xi[3] = {0.25 * c.h, -1.5 * c.h, 3.0 * c.h};
    const double xj[3] = {0.25 * c.h, -1.5 * c.h, 3.0 * c.h};
    double r2 = 0.0;
    for (int a = 0; a < 3; a++) r2 += (xi[a] - xj[a]) * (xi[a] - xj[a]);
    const double f = k.dw_over_r(std::sqrt(r2));
    for (int a = 0; a < 3; a++) EXPECT_EQ(f * (xi[a] - xj[a]), 0.0) << label(c);
    EXPECT_EQ(k.dwdr(0.0), 0.0) << label(c);
  }
}

TEST(Kernel, GradientAntisymmetric)
{
  const double xi[3] = {0.31, -0.12, 0.77};
  const double xj[3] = {0.05, 0.41, 0.38};
  for (const auto &c : all_cases()) {
    const Kernel k(c.type, c.dim, c.h);
    // scale the pair into the support of this kernel
    double gi[3], gj[3];
    double rij2 = 0.0, rji2 = 0.0;
    double dij[3], dji[3];
    for (int a = 0; a < 3; a++) {
      dij[a] = (xi[a] - xj[a]) * c.h;
      dji[a] = (xj[a] - xi[a]) * c.h;
      rij2 += dij[a] * dij[a];
      rji2 += dji[a] * dji[a];
    }
    const double fij = k.dw_over_r(std::sqrt(rij2));
    const double fji = k.dw_over_r(std::sqrt(rji2));
    ASSERT_NE(fij, 0.0) << label(c);
    for (int a = 0; a < 3; a++) {
      gi[a] = fij * dij[a];    // grad_i W_ij
      gj[a] = fji * dji[a];    // grad_j W_ji
      EXPECT_EQ(gi[a], -gj[a]) << label(c) << " component " << a;
    }
    // grad_i W_ij points from j towards i with a negative factor: W falls with distance
    EXPECT_LT(gi[0] * dij[0] + gi[1] * dij[1] + gi[2] * dij[2], 0.0) << label(c);
  }
}

TEST(Kernel, NameLookup)
{
  KernelType t = KernelType::WENDLAND_C2;
  EXPECT_TRUE(kernel_from_name("cubic", t));
  EXPECT_EQ(t, KernelType::CUBIC_SPLINE);
  EXPECT_TRUE(kernel_from_name("wendland2", t));
  EXPECT_EQ(t, KernelType::WENDLAND_C2);
  EXPECT_TRUE(kernel_from_name("cubic-spline", t));
  EXPECT_EQ(t, KernelType::CUBIC_SPLINE);
  EXPECT_TRUE(kernel_from_name("wendland-c2", t));
  EXPECT_EQ(t, KernelType::WENDLAND_C2);
  EXPECT_TRUE(kernel_from_name("wendland4", t));
  EXPECT_EQ(t, KernelType::WENDLAND_C4);
  t = KernelType::CUBIC_SPLINE;
  EXPECT_TRUE(kernel_from_name("wendland-c4", t));
  EXPECT_EQ(t, KernelType::WENDLAND_C4);
  for (const char *bad : {"", "gaussian", "Cubic", "wendland", "quintic", "cubic ", "wendland6",
                          "wendland-c6", "Wendland4", "wendland4 ", "wendland-C4", "c4"})
    EXPECT_FALSE(kernel_from_name(bad, t)) << "'" << bad << "'";
  // the name of a type parses back to the same type
  for (KernelType type : all_types) {
    KernelType back;
    ASSERT_TRUE(kernel_from_name(kernel_name(type), back));
    EXPECT_EQ(back, type);
  }
  EXPECT_STREQ(kernel_name(KernelType::CUBIC_SPLINE), "cubic");
  EXPECT_STREQ(kernel_name(KernelType::WENDLAND_C2), "wendland2");
  EXPECT_STREQ(kernel_name(KernelType::WENDLAND_C4), "wendland4");
}

TEST(Kernel, ConstructorRejectsBadArguments)
{
  for (KernelType t : all_types) {
    EXPECT_THROW(Kernel(t, 4, 1.0), std::invalid_argument);
    EXPECT_THROW(Kernel(t, 1, 1.0), std::invalid_argument);
    EXPECT_THROW(Kernel(t, 0, 1.0), std::invalid_argument);
    EXPECT_THROW(Kernel(t, 3, 0.0), std::invalid_argument);
    EXPECT_THROW(Kernel(t, 3, -1.0), std::invalid_argument);
    EXPECT_THROW(Kernel(t, 2, std::nan("")), std::invalid_argument);
    EXPECT_NO_THROW(Kernel(t, 2, 1.0e-6));
    EXPECT_NO_THROW(Kernel(t, 3, 1.0e3));
  }
}
