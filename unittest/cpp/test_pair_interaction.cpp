// Unit tests for the equations of one pair interaction (sph_exlo_pair_interaction.h)
// and the viscosity model (sph_exlo_viscosity.h)

#include "sph_exlo_kernel.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_viscosity.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SPHExlo_NS;

namespace {

constexpr double H = 1.2e-3, RHO = 7850.0, C = 4000.0;

struct Particle {
  double x[3], v[3], A[6], pr, rho;
  double L[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};    // velocity gradient of the last step
  PairSide side() const { return {x, v, rho, C, A, pr, nullptr, L}; }
};

// a pair with stress brackets A = sigma/rho^2 and p/rho^2 of its own per particle
Particle particle(double x, double y, double z, double vx, double vy, double vz, double p,
                  double sxy)
{
  Particle q{{x, y, z}, {vx, vy, vz}, {0, 0, 0, 0, 0, 0}, 0.0, RHO};
  const double inv = 1.0 / (RHO * RHO);
  q.pr = p * inv;
  for (int k = 0; k < 3; k++) q.A[k] = -p * inv;
  q.A[XY] = sxy * inv;
  return q;
}

template <int TERMS, class Viscosity = MonaghanViscosity>
PairRates interact(const Particle &a, const Particle &b, const Viscosity &visc)
{
  const Kernel kern(KernelType::CUBIC_SPLINE, 3, H);
  const double del[3] = {a.x[0] - b.x[0], a.x[1] - b.x[1], a.x[2] - b.x[2]};
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  PairRates r;
  pair_interaction<Cartesian, TERMS, Viscosity, KernelType::CUBIC_SPLINE>(
      kern, visc, a.side(), b.side(), del, rsq, 1.0, 0.0, 0, r);
  return r;
}

}    // namespace

// acc_ab = -acc_ba: the pair forces are equal and opposite (momentum is conserved)
TEST(PairInteraction, ForcesAreAntisymmetric)
{
  const MonaghanViscosity visc(1.0, 1.0, 0.01, H);
  const Particle a = particle(0, 0, 0, 10, 0, 0, 1e9, 2e8);
  const Particle b = particle(1e-3, 3e-4, -2e-4, -20, 5, 0, 3e8, -1e8);
  const PairRates ab = interact<0>(a, b, visc), ba = interact<0>(b, a, visc);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(ab.acc[k], -ba.acc[k], 1e-14 * std::fabs(ab.acc[k]));
}

// the kinetic energy the isotropic (pressure and viscous) terms take out of the pair,
// m_a m_b acc_ab . (v_a - v_b), is exactly what the energy equation puts into it
TEST(PairInteraction, PressureAndViscosityConserveEnergy)
{
  const MonaghanViscosity visc(1.0, 2.0, 0.01, H);
  const Particle a = particle(0, 0, 0, 50, 0, 0, 2e9, 0.0);
  const Particle b = particle(1e-3, 2e-4, 0, -50, 10, 0, 1e9, 0.0);
  const PairRates ab = interact<0>(a, b, visc), ba = interact<0>(b, a, visc);
  ASSERT_GT(ab.compression, 0.0);    // approaching: the viscosity acts
  const double kinetic = ab.acc[0] * ab.dv[0] + ab.acc[1] * ab.dv[1] + ab.acc[2] * ab.dv[2];
  const double internal = ab.ework + ba.ework;
  EXPECT_NEAR(kinetic + internal, 0.0, 1e-12 * std::fabs(internal));
}

// Pi = (-alpha cbar mu + beta mu^2) / rhobar with mu = h v.r / (r^2 + eta^2 h^2) for an
// approaching pair, 0 for a separating one (Monaghan 1992)
TEST(PairInteraction, MonaghanViscosityClosedForm)
{
  const double alpha = 1.0, beta = 2.0, eta2 = 0.01;
  const MonaghanViscosity visc(alpha, beta, eta2, H);
  const double r = 1.0e-3, dv = -100.0;    // head-on along x
  double compression;
  const Particle a = particle(0, 0, 0, 0, 0, 0, 0, 0), b = particle(r, 0, 0, 0, 0, 0, 0, 0);
  const double del[3] = {-r, 0.0, 0.0};
  const double pi = visc.pi<3>(a.side(), b.side(), del, dv * r, r * r, compression);
  const double mu = H * dv * r / (r * r + eta2 * H * H);
  EXPECT_NEAR(pi, (-alpha * C * mu + beta * mu * mu) / RHO, 1e-12 * std::fabs(pi));
  EXPECT_DOUBLE_EQ(compression, -mu);
  EXPECT_EQ(visc.pi<3>(a.side(), b.side(), del, -dv * r, r * r, compression), 0.0);
  EXPECT_EQ(compression, 0.0);
  EXPECT_DOUBLE_EQ(visc.signal(C, -mu), 1.2 * (alpha * C - beta * mu));
  EXPECT_EQ(visc.signal(C, 0.0), 0.0);
}

// the symmetric form with per-atom brackets and the pairwise form (wall mirrors) are
// the same equations
TEST(PairInteraction, PairwiseFormEqualsSymmetricForm)
{
  const MonaghanViscosity visc(1.0, 1.0, 0.01, H);
  const Particle a = particle(0, 0, 0, 10, 0, 0, 1e9, 2e8);
  const Particle b = particle(1e-3, 3e-4, -2e-4, -20, 5, 0, 3e8, -1e8);
  const PairRates sym = interact<0>(a, b, visc);
  // pairwise: the side carries the deviator S and the pressure p
  Particle as = a, bs = b;
  for (Particle *q : {&as, &bs}) {
    const double p = q->pr * RHO * RHO;
    for (int k = 0; k < 6; k++) q->A[k] = q->A[k] * RHO * RHO + (k < 3 ? p : 0.0);
    q->pr = p;
  }
  const PairRates pw = interact<TERM_PAIRWISE>(as, bs, visc);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(pw.acc[k], sym.acc[k], 1e-12 * std::fabs(sym.acc[k]));
  EXPECT_NEAR(pw.ework, sym.ework, 1e-12 * std::fabs(sym.ework));
}

// a uniform isotropic pressure: acc = -2 p/rho^2 grad_a W, pointing from b to a
TEST(PairInteraction, UniformPressurePushesApart)
{
  const MonaghanViscosity visc(0.0, 0.0, 0.01, H);
  const Particle a = particle(0, 0, 0, 0, 0, 0, 1e9, 0.0);
  const Particle b = particle(1e-3, 0, 0, 0, 0, 0, 1e9, 0.0);
  const PairRates r = interact<0>(a, b, visc);
  const Kernel kern(KernelType::CUBIC_SPLINE, 3, H);
  const double g = kern.dw_over_r(1e-3) * (-1e-3);
  EXPECT_NEAR(r.acc[0], -2.0 * 1e9 / (RHO * RHO) * g, 1e-12 * std::fabs(r.acc[0]));
  EXPECT_LT(r.acc[0], 0.0);
}

/* ----------------------------------------------------------------------
   the limited (reconstructed) viscosity
------------------------------------------------------------------------- */

namespace {

// a pair in the linear velocity field v = v0 + G x, both sides knowing G exactly
void linear_pair(const double G[9], Particle &a, Particle &b)
{
  const double v0[3] = {12.0, -3.0, 7.0};
  a = particle(0.1e-3, -0.2e-3, 0.05e-3, 0, 0, 0, 1e9, 0.0);
  b = particle(0.9e-3, 0.35e-3, -0.3e-3, 0, 0, 0, 8e8, 0.0);
  for (Particle *q : {&a, &b}) {
    for (int k = 0; k < 3; k++) {
      q->v[k] = v0[k];
      for (int l = 0; l < 3; l++) q->v[k] += G[3 * k + l] * q->x[l];
    }
    for (int k = 0; k < 9; k++) q->L[k] = G[k];
  }
}

double viscous_pi(const LimitedViscosity &visc, const Particle &a, const Particle &b)
{
  const double del[3] = {a.x[0] - b.x[0], a.x[1] - b.x[1], a.x[2] - b.x[2]};
  const double dv[3] = {a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]};
  const double vdotr = dv[0] * del[0] + dv[1] * del[1] + dv[2] * del[2];
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  double compression;
  return visc.pi<3>(a.side(), b.side(), del, vdotr, rsq, compression);
}

}    // namespace

// a linear velocity field has no jump at the pair midpoint: no viscosity, where Monaghan's
// acts with its full strength on the same compressed pair
TEST(LimitedViscosity, VanishesForLinearFields)
{
  const LimitedViscosity visc(1.0, 1.0, 0.01, H);
  const MonaghanViscosity monaghan(1.0, 1.0, 0.01, H);
  const double rate = 1.0e5;    // 1/s
  const double compression[9] = {-rate, 0, 0, 0, -rate, 0, 0, 0, -rate};
  const double uniaxial[9] = {0, 0, 0, 0, 0, 0, 0, 0, -rate};
  const double shear[9] = {0, rate, 0, 0, 0, 0, 0, 0, 0};
  const double rotation[9] = {0, -rate, 0, rate, 0, 0, 0, 0, 0};
  const double general[9] = {-rate,      0.3 * rate,  0.1 * rate,  -0.2 * rate, -0.5 * rate,
                             0.4 * rate, 0.05 * rate, -0.7 * rate, -0.9 * rate};
  for (const double *G : {compression, uniaxial, shear, rotation, general}) {
    Particle a, b;
    linear_pair(G, a, b);
    const PairRates r = interact<0>(a, b, visc);
    EXPECT_EQ(r.pi, 0.0);
    EXPECT_EQ(r.compression, 0.0);
    if (G == compression || G == general) {
      // the pair approaches, so the unlimited viscosity would act
      EXPECT_GT(interact<0>(a, b, monaghan).pi, 0.0);
    }
  }
}

// where the slopes of the two sides have opposite signs (an extremum of the velocity, a
// shock front) the limiter switches the reconstruction off: Monaghan's viscosity exactly
TEST(LimitedViscosity, FullMonaghanAtAnExtremum)
{
  const LimitedViscosity visc(1.0, 2.0, 0.01, H);
  const MonaghanViscosity monaghan(1.0, 2.0, 0.01, H);
  Particle a = particle(0, 0, 0, 100, 0, 0, 1e9, 0.0);
  Particle b = particle(1e-3, 0, 0, -100, 0, 0, 1e9, 0.0);
  a.L[0] = 1.0e5;     // expanding behind a
  b.L[0] = -1.0e5;    // compressing at b
  const double pi = interact<0>(a, b, visc).pi;
  EXPECT_GT(pi, 0.0);
  EXPECT_EQ(pi, interact<0>(a, b, monaghan).pi);
  // no gradient information at all: the same
  a.L[0] = b.L[0] = 0.0;
  EXPECT_EQ(interact<0>(a, b, visc).pi, interact<0>(a, b, monaghan).pi);
}

// equal slopes s on both sides: phi = 1 and the reconstructed approach speed is that of
// the pair less the linear part, v.r - s r^2, in Monaghan's formula
TEST(LimitedViscosity, ClosedFormOfTheReconstructedJump)
{
  const double alpha = 1.0, beta = 2.0, eta2 = 0.01;
  const LimitedViscosity visc(alpha, beta, eta2, H);
  const double r = 1.0e-3, dv = -100.0, s = -2.0e4;    // s r = -20 m/s of the 100 m/s jump
  Particle a = particle(0, 0, 0, 0, 0, 0, 0, 0), b = particle(r, 0, 0, 0, 0, 0, 0, 0);
  a.v[0] = -0.5 * dv;
  b.v[0] = 0.5 * dv;
  a.L[0] = b.L[0] = s;
  const double vdotr = (a.v[0] - b.v[0]) * (a.x[0] - b.x[0]);
  const double mu = H * (vdotr - s * r * r) / (r * r + eta2 * H * H);
  const double expected = (-alpha * C * mu + beta * mu * mu) / RHO;
  EXPECT_NEAR(viscous_pi(visc, a, b), expected, 1e-12 * expected);
  // unequal slopes 1:3 give phi = 4*3/16 = 3/4 on the mean slope 2 s
  a.L[0] = s;
  b.L[0] = 3.0 * s;
  const double mu2 = H * (vdotr - 0.5 * 0.75 * 4.0 * s * r * r) / (r * r + eta2 * H * H);
  const double expected2 = (-alpha * C * mu2 + beta * mu2 * mu2) / RHO;
  EXPECT_NEAR(viscous_pi(visc, a, b), expected2, 1e-12 * expected2);
}

// Pi_ab = Pi_ba, never negative, and the energy taken from the motion of the pair is the
// heat of the energy equation, to round-off
TEST(LimitedViscosity, SymmetricNonNegativeAndConservative)
{
  const LimitedViscosity visc(1.0, 1.0, 0.01, H);
  unsigned seed = 12345u;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * (seed / 4294967296.0);
  };
  int acting = 0;
  for (int n = 0; n < 200; n++) {
    // pressure only: the work of the deviator enters the energy through L (pair style)
    Particle a = particle(0, 0, 0, 0, 0, 0, uniform(0, 2e9), 0.0);
    Particle b = particle(uniform(-1.5e-3, 1.5e-3), uniform(-1.5e-3, 1.5e-3),
                          uniform(-1.5e-3, 1.5e-3), 0, 0, 0, uniform(0, 2e9), 0.0);
    for (Particle *q : {&a, &b}) {
      for (int k = 0; k < 3; k++) q->v[k] = uniform(-200.0, 200.0);
      for (int k = 0; k < 9; k++) q->L[k] = uniform(-2e5, 2e5);
    }
    const PairRates ab = interact<0>(a, b, visc), ba = interact<0>(b, a, visc);
    EXPECT_EQ(ab.pi, ba.pi);
    EXPECT_GE(ab.pi, 0.0);
    if (ab.pi > 0.0) acting++;
    for (int k = 0; k < 3; k++)
      EXPECT_NEAR(ab.acc[k], -ba.acc[k], 1e-13 * std::fabs(ab.acc[k]) + 1e-300);
    const double kinetic = ab.acc[0] * ab.dv[0] + ab.acc[1] * ab.dv[1] + ab.acc[2] * ab.dv[2];
    const double internal = ab.ework + ba.ework;
    EXPECT_NEAR(kinetic + internal, 0.0,
                1e-12 * (std::fabs(internal) + std::fabs(kinetic)) + 1e-300);
    // the viscous heat alone: 1/2 Pi (v_a - v_b).grad_a W for each side, never negative
    EXPECT_GE(ab.pi * ab.vdotg, 0.0);
  }
  EXPECT_GT(acting, 20);    // the sample exercises the viscosity
}

// the step of the limited viscosity adds only its compression speed
TEST(LimitedViscosity, SignalSpeed)
{
  const LimitedViscosity visc(1.0, 2.0, 0.01, H);
  EXPECT_DOUBLE_EQ(visc.signal(C, 50.0), 1.2 * 2.0 * 50.0);
  EXPECT_EQ(visc.signal(C, 0.0), 0.0);
  EXPECT_TRUE(viscosity_traits(ViscosityModel(visc)).needs_gradient);
  EXPECT_FALSE(
      viscosity_traits(ViscosityModel(MonaghanViscosity(1.0, 1.0, 0.01, H))).needs_gradient);
}

// the keyword table knows both models
TEST(LimitedViscosity, Keyword)
{
  ViscosityType type = ViscosityType::MONAGHAN;
  EXPECT_TRUE(viscosity_from_name("limited", type));
  EXPECT_EQ(type, ViscosityType::LIMITED);
  EXPECT_FALSE(viscosity_from_name("limted", type));
  EXPECT_TRUE(std::holds_alternative<LimitedViscosity>(
      make_viscosity(ViscosityType::LIMITED, 1.0, 1.0, 0.01, H)));
}

/* ----------------------------------------------------------------------
   the Balsara-limited viscosity
------------------------------------------------------------------------- */

// shear and rotation have no divergence: no viscosity; a uniform compression has no curl:
// Monaghan's term up to the floor 1e-4 c/h of the limiter
TEST(BalsaraViscosity, ShearAndRotationFreeCompressionFull)
{
  const BalsaraViscosity visc(1.0, 1.0, 0.01, H);
  const MonaghanViscosity monaghan(1.0, 1.0, 0.01, H);
  const double rate = 1.0e5;
  const double shear[9] = {0, rate, 0, 0, 0, 0, 0, 0, 0};
  const double rotation[9] = {0, -rate, 0, rate, 0, 0, 0, 0, 0};
  const double compression[9] = {-rate, 0, 0, 0, -rate, 0, 0, 0, -rate};
  for (const double *G : {shear, rotation}) {
    Particle a, b;
    linear_pair(G, a, b);
    // the pair is set moving towards each other on top of the linear field
    a.v[0] += 50.0;
    b.v[0] -= 50.0;
    ASSERT_GT(interact<0>(a, b, monaghan).pi, 0.0);
    EXPECT_EQ(interact<0>(a, b, visc).pi, 0.0);
  }
  Particle a, b;
  linear_pair(compression, a, b);
  const double full = interact<0>(a, b, monaghan).pi;
  const double f = 3.0 * rate / (3.0 * rate + 1.0e-4 * C / H);
  EXPECT_NEAR(interact<0>(a, b, visc).pi, f * full, 1e-12 * full);
  EXPECT_NEAR(BalsaraViscosity::factor<3>(compression, C, H), f, 1e-15);
  // in 2-D only the in-plane curl counts
  const double plane[9] = {-rate, 2.0 * rate, 0, 0, -rate, 0, 0, 0, 0};
  EXPECT_NEAR(BalsaraViscosity::factor<2>(plane, C, H),
              2.0 * rate / (2.0 * rate + 2.0 * rate + 1.0e-4 * C / H), 1e-15);
}

TEST(BalsaraViscosity, SymmetricNonNegativeAndConservative)
{
  const BalsaraViscosity visc(1.0, 1.0, 0.01, H);
  unsigned seed = 987u;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * (seed / 4294967296.0);
  };
  for (int n = 0; n < 100; n++) {
    Particle a = particle(0, 0, 0, 0, 0, 0, uniform(0, 2e9), 0.0);
    Particle b = particle(uniform(-1.5e-3, 1.5e-3), uniform(-1.5e-3, 1.5e-3),
                          uniform(-1.5e-3, 1.5e-3), 0, 0, 0, uniform(0, 2e9), 0.0);
    for (Particle *q : {&a, &b}) {
      for (int k = 0; k < 3; k++) q->v[k] = uniform(-200.0, 200.0);
      for (int k = 0; k < 9; k++) q->L[k] = uniform(-2e5, 2e5);
    }
    const PairRates ab = interact<0>(a, b, visc), ba = interact<0>(b, a, visc);
    EXPECT_EQ(ab.pi, ba.pi);
    EXPECT_GE(ab.pi, 0.0);
    const double kinetic = ab.acc[0] * ab.dv[0] + ab.acc[1] * ab.dv[1] + ab.acc[2] * ab.dv[2];
    const double internal = ab.ework + ba.ework;
    EXPECT_NEAR(kinetic + internal, 0.0,
                1e-12 * (std::fabs(internal) + std::fabs(kinetic)) + 1e-300);
  }
}

// in the meridian plane of an axisymmetric run (x = r, y = z) the reconstruction uses the
// in-plane gradient only: a linear field in r and z gives no viscosity, and the models
// run through the Axisymmetric interaction too
TEST(LimitedViscosity, VanishesForLinearFieldsInTheMeridianPlane)
{
  const LimitedViscosity visc(1.0, 1.0, 0.01, H);
  const Kernel kern(KernelType::CUBIC_SPLINE, 2, H);
  const double rate = 1.0e5;
  // compression in r and z, with shear; the hoop component L[8] is ignored
  const double G[9] = {-rate, 0.4 * rate, 0, -0.3 * rate, -2.0 * rate, 0, 0, 0, -rate};
  Particle a = particle(1.0e-3, 2.0e-3, 0, 0, 0, 0, 1e9, 0.0);
  Particle b = particle(1.7e-3, 2.5e-3, 0, 0, 0, 0, 1e9, 0.0);
  for (Particle *q : {&a, &b}) {
    q->v[0] = G[0] * q->x[0] + G[1] * q->x[1];
    q->v[1] = G[3] * q->x[0] + G[4] * q->x[1];
    q->v[2] = 0.0;
    for (int k = 0; k < 9; k++) q->L[k] = G[k];
  }
  const double del[3] = {a.x[0] - b.x[0], a.x[1] - b.x[1], 0.0};
  const double rsq = del[0] * del[0] + del[1] * del[1];
  PairRates r, m;
  pair_interaction<Axisymmetric, 0, LimitedViscosity, KernelType::CUBIC_SPLINE>(
      kern, visc, a.side(), b.side(), del, rsq, 1.0, 0.0, 0, r);
  pair_interaction<Axisymmetric, 0, MonaghanViscosity, KernelType::CUBIC_SPLINE>(
      kern, visc.base, a.side(), b.side(), del, rsq, 1.0, 0.0, 0, m);
  EXPECT_GT(m.pi, 0.0);    // the pair approaches: Monaghan's term acts
  EXPECT_NEAR(r.pi, 0.0, 1e-12 * m.pi);
}

// against wall mirrors the low-dissipation models act with their full Monaghan term
TEST(LimitedViscosity, FullTermAtWalls)
{
  const LimitedViscosity limited(1.0, 2.0, 0.01, H);
  const BalsaraViscosity balsara(0.5, 1.5, 0.01, H);
  EXPECT_EQ(limited.wall().alpha, 1.0);
  EXPECT_EQ(limited.wall().beta, 2.0);
  EXPECT_EQ(balsara.wall().alpha, 0.5);
  EXPECT_EQ(balsara.wall().beta, 1.5);
  Particle a = particle(0, 0, 0, 0, 0, -100, 1e9, 0.0),
           b = particle(0, 0, -1e-3, 0, 0, 100, 1e9, 0.0);
  a.L[8] = b.L[8] = -1.0e5;    // the same slope on both sides: the model alone gives less
  EXPECT_LT(interact<0>(a, b, limited).pi, interact<0>(a, b, limited.wall()).pi);
  EXPECT_EQ(interact<0>(a, b, limited.wall()).pi,
            interact<0>(a, b, MonaghanViscosity(1.0, 2.0, 0.01, H)).pi);
}

// tension yes: a pair that opens faster than the linear field of both sides gets the
// linear term alone, Pi = -alpha cbar mu / rhobar < 0 (it pulls the pair together), with
// Pi (v_a - v_b).grad W >= 0 (it heats); a linear field, opening or not, gets nothing
TEST(LimitedViscosity, TensionActsOnOpeningJumpsOnly)
{
  const double alpha = 1.0, beta = 2.0, eta2 = 0.01;
  const LimitedViscosity visc(alpha, beta, eta2, H, true);
  const LimitedViscosity off(alpha, beta, eta2, H, false);
  const double r = 1.0e-3;
  Particle a = particle(0, 0, 0, -50.0, 0, 0, 0, 0), b = particle(r, 0, 0, 50.0, 0, 0, 0, 0);
  // no gradient: the whole opening speed is a jump
  const double vdotr = (a.v[0] - b.v[0]) * (a.x[0] - b.x[0]);
  ASSERT_GT(vdotr, 0.0);
  const double mu = H * vdotr / (r * r + eta2 * H * H);
  const double expected = -alpha * C * mu / RHO;
  const PairRates rt = interact<0>(a, b, visc);
  EXPECT_NEAR(rt.pi, expected, 1e-12 * std::fabs(expected));
  EXPECT_EQ(rt.compression, 0.0);    // no compression: the time step is unchanged
  EXPECT_GE(rt.pi * rt.vdotg, 0.0);
  EXPECT_EQ(interact<0>(a, b, off).pi, 0.0);
  // the same opening as a uniform expansion of both sides: no jump, no viscosity
  a.L[0] = b.L[0] = 100.0 / r;
  EXPECT_EQ(interact<0>(a, b, visc).pi, 0.0);
  const double expansion[9] = {1e5, 0, 0, 0, 1e5, 0, 0, 0, 1e5};
  Particle c, d;
  linear_pair(expansion, c, d);
  EXPECT_EQ(interact<0>(c, d, visc).pi, 0.0);
}

// correction conservative: with K = I the corrected force is the symmetric one; with any
// K_a, K_b it stays antisymmetric, and the work of the pair's force equals the stress
// power m_a sigma_a/rho_a^2 : (v_b - v_a) x K_a grad_a W + (the same for b) that the
// pair style adds to the energy equation, so kinetic + internal energy are conserved
TEST(PairInteraction, CorrectedGradientIsAntisymmetricAndConservative)
{
  const MonaghanViscosity visc(1.0, 1.0, 0.01, H);
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double Ka[9] = {1.8, 0.1, -0.2, 0.05, 1.1, 0.3, -0.1, 0.2, 1.4};
  const double Kb[9] = {1.0, -0.3, 0.0, 0.2, 1.6, -0.1, 0.1, 0.0, 0.9};
  Particle a = particle(0, 0, 0, 10, -4, 2, 1e9, 2e8);
  Particle b = particle(1e-3, 3e-4, -2e-4, -20, 5, 1, 3e8, -1e8);
  a.A[XZ] = 5e7 / (RHO * RHO);
  b.A[YZ] = -3e7 / (RHO * RHO);
  const Kernel kern(KernelType::CUBIC_SPLINE, 3, H);
  auto run = [&](const Particle &p, const Particle &q, const double *Kp, const double *Kq) {
    PairSide sp = p.side(), sq = q.side();
    sp.K = Kp;
    sq.K = Kq;
    const double del[3] = {p.x[0] - q.x[0], p.x[1] - q.x[1], p.x[2] - q.x[2]};
    const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    PairRates r;
    pair_interaction<Cartesian, TERM_KGRAD, MonaghanViscosity, KernelType::CUBIC_SPLINE>(
        kern, visc, sp, sq, del, rsq, 1.0, 0.0, 0, r);
    return r;
  };
  const PairRates plain = interact<0>(a, b, visc), unit = run(a, b, I, I);
  for (int k = 0; k < 3; k++)
    EXPECT_NEAR(unit.acc[k], plain.acc[k], 1e-12 * std::fabs(plain.acc[k]));
  const PairRates ab = run(a, b, Ka, Kb), ba = run(b, a, Kb, Ka);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(ab.acc[k], -ba.acc[k], 1e-13 * std::fabs(ab.acc[k]));
  // the stress power of one side: A : (v_other - v_self) x K grad_self W
  auto power = [](const Particle &p, const double *K, const PairRates &r) {
    double kg[3];
    for (int k = 0; k < 3; k++)
      kg[k] = K[3 * k] * r.g[0] + K[3 * k + 1] * r.g[1] + K[3 * k + 2] * r.g[2];
    const double A[3][3] = {
        {p.A[XX], p.A[XY], p.A[XZ]}, {p.A[XY], p.A[YY], p.A[YZ]}, {p.A[XZ], p.A[YZ], p.A[ZZ]}};
    double sum = 0.0;
    for (int m = 0; m < 3; m++)
      for (int n = 0; n < 3; n++) sum += A[m][n] * (-r.dv[m]) * kg[n];
    return sum;
  };
  const double kinetic = ab.acc[0] * ab.dv[0] + ab.acc[1] * ab.dv[1] + ab.acc[2] * ab.dv[2];
  const double internal = power(a, Ka, ab) + power(b, Kb, ba) + ab.ework + ba.ework;
  EXPECT_NEAR(kinetic + internal, 0.0, 1e-12 * std::fabs(kinetic));
}
