// Unit tests for the tensor helpers (sph_exlo_tensor.h)

#include "sph_exlo_tensor.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SPHExlo_NS;

namespace {

// full 3x3 from Voigt order xx, yy, zz, xy, xz, yz
void to_matrix(const double *s, double m[3][3])
{
  m[0][0] = s[XX];
  m[1][1] = s[YY];
  m[2][2] = s[ZZ];
  m[0][1] = m[1][0] = s[XY];
  m[0][2] = m[2][0] = s[XZ];
  m[1][2] = m[2][1] = s[YZ];
}

// Frobenius norm sqrt(S:S)
double norm(const double *s)
{
  return std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
                   2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

// one classical RK4 step of dS/dt = jaumann_deviator_rate(S, L, G)
void rk4_step(double *s, const double L[3][3], double g, double dt)
{
  double k1[6], k2[6], k3[6], k4[6], tmp[6];
  jaumann_deviator_rate(s, L, g, k1);
  for (int k = 0; k < 6; k++) tmp[k] = s[k] + 0.5 * dt * k1[k];
  jaumann_deviator_rate(tmp, L, g, k2);
  for (int k = 0; k < 6; k++) tmp[k] = s[k] + 0.5 * dt * k2[k];
  jaumann_deviator_rate(tmp, L, g, k3);
  for (int k = 0; k < 6; k++) tmp[k] = s[k] + dt * k3[k];
  jaumann_deviator_rate(tmp, L, g, k4);
  for (int k = 0; k < 6; k++) s[k] += dt / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
}

// one Heun (RK2) step
void heun_step(double *s, const double L[3][3], double g, double dt)
{
  double k1[6], k2[6], tmp[6];
  jaumann_deviator_rate(s, L, g, k1);
  for (int k = 0; k < 6; k++) tmp[k] = s[k] + dt * k1[k];
  jaumann_deviator_rate(tmp, L, g, k2);
  for (int k = 0; k < 6; k++) s[k] += 0.5 * dt * (k1[k] + k2[k]);
}

}    // namespace

TEST(Tensor, InvariantsHandValues)
{
  // s = [[1, 4, 5], [4, 2, 6], [5, 6, -3]]
  const double s[6] = {1.0, 2.0, -3.0, 4.0, 5.0, 6.0};
  // J2 = 1/2 (1 + 4 + 9) + 16 + 25 + 36 = 84
  EXPECT_DOUBLE_EQ(j2_invariant(s), 84.0);
  // von Mises sqrt(3 * 84) = sqrt(252)
  EXPECT_DOUBLE_EQ(von_mises(s), std::sqrt(252.0));
  // det = 1 (2*(-3) - 36) - 4 (4*(-3) - 6*5) + 5 (4*6 - 2*5) = -42 + 168 + 70 = 196
  EXPECT_DOUBLE_EQ(determinant(s), 196.0);

  // diagonal: det = product, J2 = 1/2 sum of squares
  const double d[6] = {2.0, -3.0, 5.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(determinant(d), -30.0);
  EXPECT_DOUBLE_EQ(j2_invariant(d), 19.0);
  // uniaxial deviator (2/3, -1/3, -1/3) sigma has von Mises = |sigma|
  const double u[6] = {2.0 / 3.0 * 7.0, -7.0 / 3.0, -7.0 / 3.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(von_mises(u), 7.0);
  // pure shear tau: von Mises sqrt(3) tau, det 0
  const double t[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(von_mises(t), 2.0 * std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(determinant(t), 0.0);
  // det of an asymmetric-in-index-order case: [[2, 1, 0], [1, 3, 1], [0, 1, 4]]
  //   = 2 (12 - 1) - 1 (4 - 0) + 0 = 18
  const double w[6] = {2.0, 3.0, 4.0, 1.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(determinant(w), 18.0);
  // the same with the off-diagonal pair moved to xz: [[2, 0, 1], [0, 3, 1], [1, 1, 4]]
  //   = 2 (12 - 1) - 0 + 1 (0 - 3) = 19
  const double w2[6] = {2.0, 3.0, 4.0, 0.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(determinant(w2), 19.0);
}

TEST(Tensor, ContractHandValues)
{
  const double a[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  const double b[6] = {6.0, 5.0, 4.0, 3.0, 2.0, 1.0};
  // a:b = 6 + 10 + 12 + 2 (12 + 10 + 6) = 84
  EXPECT_DOUBLE_EQ(contract(a, b), 84.0);
  EXPECT_DOUBLE_EQ(contract(b, a), 84.0);
  // s:s = 2 J2 for any symmetric tensor
  const double s[6] = {1.0, 2.0, -3.0, 4.0, 5.0, 6.0};
  EXPECT_DOUBLE_EQ(contract(s, s), 2.0 * j2_invariant(s));
}

TEST(Tensor, StrainRateIsSymmetricPart)
{
  const double L[3][3] = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}, {7.0, 8.0, 9.0}};
  double d[6];
  strain_rate(L, d);
  // d = (L + L^T) / 2
  EXPECT_EQ(d[XX], 1.0);
  EXPECT_EQ(d[YY], 5.0);
  EXPECT_EQ(d[ZZ], 9.0);
  EXPECT_EQ(d[XY], 3.0);
  EXPECT_EQ(d[XZ], 5.0);
  EXPECT_EQ(d[YZ], 7.0);
}

TEST(Jaumann, RigidRotationHasNoStrainRatePart)
{
  // rotation about z with angular rate Omega: v = (-Omega y, Omega x, 0),
  // L_ab = dv_a/dx_b = [[0, -Omega, 0], [Omega, 0, 0], [0, 0, 0]], d = 0, W = L
  const double omega = 1.0e4;
  const double L[3][3] = {{0.0, -omega, 0.0}, {omega, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const double zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double rate[6];
  jaumann_deviator_rate(zero, L, 80.0e9, rate);
  for (int k = 0; k < 6; k++) EXPECT_EQ(rate[k], 0.0) << k;

  // with a stress: the rate is W S - S W only, independent of G, traceless,
  // and orthogonal to S (so J2 is conserved): S : (W S - S W) = 0
  const double s[6] = {3.0e8, -1.0e8, -2.0e8, 0.5e8, 0.7e8, -0.4e8};
  double r1[6], r2[6];
  jaumann_deviator_rate(s, L, 80.0e9, r1);
  jaumann_deviator_rate(s, L, 1.0, r2);
  for (int k = 0; k < 6; k++) EXPECT_EQ(r1[k], r2[k]) << k;
  EXPECT_NEAR(r1[XX] + r1[YY] + r1[ZZ], 0.0, 1.0e-12 * omega * norm(s));
  EXPECT_NEAR(contract(s, r1), 0.0, 1.0e-12 * omega * norm(s) * norm(s));
  // hand value: (W S - S W) with W = [[0, -w, 0], [w, 0, 0], [0, 0, 0]]:
  //   xx: -2 w sxy,  yy: 2 w sxy,  zz: 0,  xy: w (sxx - syy),  xz: -w syz,  yz: w sxz
  EXPECT_DOUBLE_EQ(r1[XX], -2.0 * omega * s[XY]);
  EXPECT_DOUBLE_EQ(r1[YY], 2.0 * omega * s[XY]);
  EXPECT_DOUBLE_EQ(r1[ZZ], 0.0);
  EXPECT_DOUBLE_EQ(r1[XY], omega * (s[XX] - s[YY]));
  EXPECT_DOUBLE_EQ(r1[XZ], -omega * s[YZ]);
  EXPECT_DOUBLE_EQ(r1[YZ], omega * s[XZ]);
}

TEST(Jaumann, RigidRotationQuarterTurnRK4)
{
  const double omega = 2.0e4;    // rad/s
  const double L[3][3] = {{0.0, -omega, 0.0}, {omega, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const double s0[6] = {3.0e8, -1.0e8, -2.0e8, 0.5e8, 0.7e8, -0.4e8};
  const double t_end = 0.5 * M_PI / omega;
  const int nsteps = 2000;
  const double dt = t_end / nsteps;

  double s[6];
  for (int k = 0; k < 6; k++) s[k] = s0[k];
  for (int n = 0; n < nsteps; n++) rk4_step(s, L, 80.0e9, dt);

  const double scale = norm(s0);
  EXPECT_NEAR(s[XX] + s[YY] + s[ZZ], s0[XX] + s0[YY] + s0[ZZ], 1.0e-6 * scale);
  EXPECT_NEAR(j2_invariant(s), j2_invariant(s0), 1.0e-6 * j2_invariant(s0));
  EXPECT_NEAR(determinant(s), determinant(s0), 1.0e-6 * std::fabs(determinant(s0)));

  // exact solution S(t) = R S0 R^T with dR/dt = W R: R = rotation by theta = Omega t about z,
  // R = [[cos, -sin, 0], [sin, cos, 0], [0, 0, 1]]; here theta = pi/2
  const double theta = omega * t_end;
  const double c = std::cos(theta), sn = std::sin(theta);
  const double R[3][3] = {{c, -sn, 0.0}, {sn, c, 0.0}, {0.0, 0.0, 1.0}};
  double S0[3][3], ref[3][3];
  to_matrix(s0, S0);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      ref[a][b] = 0.0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) ref[a][b] += R[a][i] * S0[i][j] * R[b][j];
    }
  double S[3][3];
  to_matrix(s, S);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) EXPECT_NEAR(S[a][b], ref[a][b], 1.0e-6 * scale) << a << b;
  // a quarter turn about z swaps xx and yy and flips xy: closed form of R S0 R^T
  EXPECT_NEAR(s[XX], s0[YY], 1.0e-6 * scale);
  EXPECT_NEAR(s[YY], s0[XX], 1.0e-6 * scale);
  EXPECT_NEAR(s[XY], -s0[XY], 1.0e-6 * scale);
  EXPECT_NEAR(s[XZ], -s0[YZ], 1.0e-6 * scale);
  EXPECT_NEAR(s[YZ], s0[XZ], 1.0e-6 * scale);
}

TEST(Jaumann, RigidRotationQuarterTurnHeun)
{
  // rotation about x this time: v = (0, -Omega z, Omega y), L_yz = -Omega, L_zy = Omega
  const double omega = 1.0e3;
  const double L[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, -omega}, {0.0, omega, 0.0}};
  const double s0[6] = {-1.0e8, 2.5e8, -1.5e8, 0.3e8, -0.6e8, 0.9e8};
  const double t_end = 0.5 * M_PI / omega;
  const int nsteps = 20000;    // Heun: global error O(dt^2) ~ (pi/2 / 2e4)^2 ~ 6e-9
  const double dt = t_end / nsteps;
  double s[6];
  for (int k = 0; k < 6; k++) s[k] = s0[k];
  for (int n = 0; n < nsteps; n++) heun_step(s, L, 80.0e9, dt);

  const double scale = norm(s0);
  EXPECT_NEAR(s[XX] + s[YY] + s[ZZ], 0.0, 1.0e-6 * scale);
  EXPECT_NEAR(j2_invariant(s), j2_invariant(s0), 1.0e-6 * j2_invariant(s0));
  EXPECT_NEAR(determinant(s), determinant(s0), 1.0e-6 * std::fabs(determinant(s0)));
  // R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]] (quarter turn about x):
  //   yy <- zz, zz <- yy, yz <- -yz, xy <- -xz, xz <- xy
  EXPECT_NEAR(s[XX], s0[XX], 1.0e-6 * scale);
  EXPECT_NEAR(s[YY], s0[ZZ], 1.0e-6 * scale);
  EXPECT_NEAR(s[ZZ], s0[YY], 1.0e-6 * scale);
  EXPECT_NEAR(s[YZ], -s0[YZ], 1.0e-6 * scale);
  EXPECT_NEAR(s[XY], -s0[XZ], 1.0e-6 * scale);
  EXPECT_NEAR(s[XZ], s0[XY], 1.0e-6 * scale);
}

TEST(Jaumann, UniaxialStrainRate)
{
  // L = diag(d, 0, 0), no spin: dS/dt = 2G (d - tr(d)/3 I) = 2G (2/3 d, -1/3 d, -1/3 d, 0, 0, 0)
  // whatever the current S
  const double G = 80.0e9, rate = 1.0e3;
  const double L[3][3] = {{rate, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const double s[6] = {3.0e8, -1.0e8, -2.0e8, 0.5e8, 0.7e8, -0.4e8};
  double dsdt[6];
  jaumann_deviator_rate(s, L, G, dsdt);
  EXPECT_DOUBLE_EQ(dsdt[XX], 2.0 * G * 2.0 / 3.0 * rate);
  EXPECT_DOUBLE_EQ(dsdt[YY], -2.0 * G / 3.0 * rate);
  EXPECT_DOUBLE_EQ(dsdt[ZZ], -2.0 * G / 3.0 * rate);
  EXPECT_EQ(dsdt[XY], 0.0);
  EXPECT_EQ(dsdt[XZ], 0.0);
  EXPECT_EQ(dsdt[YZ], 0.0);
  // an isotropic compression rate gives no deviator rate
  const double Lv[3][3] = {{-rate, 0.0, 0.0}, {0.0, -rate, 0.0}, {0.0, 0.0, -rate}};
  jaumann_deviator_rate(s, Lv, G, dsdt);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(dsdt[k], 0.0, 1.0e-12 * G * rate) << k;
}

TEST(Jaumann, SimpleShearClosedForm)
{
  // simple shear v = (gdot y, 0, 0): L_xy = gdot, d_xy = gdot/2, W_xy = gdot/2.
  // Hypoelastic Jaumann solution from S = 0 with gamma = gdot t:
  //   sxy = G sin(gamma),  sxx = -syy = G (1 - cos(gamma)),  szz = 0
  const double G = 1.0, gdot = 1.0;
  const double L[3][3] = {{0.0, gdot, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  double rate[6];
  const double zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  jaumann_deviator_rate(zero, L, G, rate);
  EXPECT_DOUBLE_EQ(rate[XY], G * gdot);    // 2G d_xy
  EXPECT_EQ(rate[XX], 0.0);

  double s[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double t_end = 1.0;
  const int nsteps = 1000;
  for (int n = 0; n < nsteps; n++) rk4_step(s, L, G, t_end / nsteps);
  const double gamma = gdot * t_end;
  EXPECT_NEAR(s[XY], G * std::sin(gamma), 1.0e-10);
  EXPECT_NEAR(s[XX], G * (1.0 - std::cos(gamma)), 1.0e-10);
  EXPECT_NEAR(s[YY], -G * (1.0 - std::cos(gamma)), 1.0e-10);
  EXPECT_NEAR(s[ZZ], 0.0, 1.0e-14);
  EXPECT_NEAR(s[XZ], 0.0, 1.0e-14);
  EXPECT_NEAR(s[YZ], 0.0, 1.0e-14);
}

TEST(Tensor, SymmetricEigenReconstructs)
{
  const double s[6] = {3.0e8, -1.0e8, 2.0e8, 0.5e8, -0.7e8, 1.1e8};
  double eval[3], evec[3][3];
  SPHExlo_NS::symmetric_eigen(s, eval, evec);
  const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int c = 0; c < 6; c++) {
    const int i = idx[c][0], j = idx[c][1];
    double sum = 0.0;
    for (int k = 0; k < 3; k++) sum += eval[k] * evec[i][k] * evec[j][k];
    EXPECT_NEAR(sum, s[c], 1e-12 * 3.0e8);
  }
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      double dot = 0.0;
      for (int k = 0; k < 3; k++) dot += evec[k][a] * evec[k][b];
      EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-14);
    }
  // eigenvalues keep the invariants: trace and determinant
  EXPECT_NEAR(eval[0] + eval[1] + eval[2], s[0] + s[1] + s[2], 1e-12 * 3.0e8);
  EXPECT_NEAR(eval[0] * eval[1] * eval[2], SPHExlo_NS::determinant(s), 1e-12 * 2.7e25);
}

TEST(Tensor, ArtificialStressActsOnTensionOnly)
{
  const double rho = 7850.0, eps = 0.3;
  double R[6];
  // pure compression: nothing
  const double compression[6] = {-1.0e9, -2.0e9, -0.5e9, 1.0e8, 0.0, -2.0e8};
  SPHExlo_NS::artificial_stress(compression, rho, eps, R);
  for (double r : R) EXPECT_EQ(r, 0.0);
  // uniaxial tension T along x: R = -eps T / rho^2 along x only
  const double T = 4.0e8;
  const double tension[6] = {T, 0.0, 0.0, 0.0, 0.0, 0.0};
  SPHExlo_NS::artificial_stress(tension, rho, eps, R);
  EXPECT_NEAR(R[0], -eps * T / (rho * rho), 1e-12 * eps * T / (rho * rho));
  for (int k = 1; k < 6; k++) EXPECT_NEAR(R[k], 0.0, 1e-14 * eps * T / (rho * rho));
  // the same tension along the diagonal of the xy plane (rotated by 45 degrees):
  // R rotates with it, R_xx = R_yy = R_xy = -eps T / (2 rho^2)
  const double rotated[6] = {0.5 * T, 0.5 * T, 0.0, 0.5 * T, 0.0, 0.0};
  SPHExlo_NS::artificial_stress(rotated, rho, eps, R);
  const double half = -0.5 * eps * T / (rho * rho);
  EXPECT_NEAR(R[0], half, 1e-12 * std::fabs(half));
  EXPECT_NEAR(R[1], half, 1e-12 * std::fabs(half));
  EXPECT_NEAR(R[3], half, 1e-12 * std::fabs(half));
  EXPECT_NEAR(R[2], 0.0, 1e-12 * std::fabs(half));
}
