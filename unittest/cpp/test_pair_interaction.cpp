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
  PairSide side() const { return {x, v, rho, C, A, pr, nullptr}; }
};

// a pair with stress brackets A = sigma/rho^2 and p/rho^2 of its own per particle
Particle particle(double x, double y, double z, double vx, double vy, double vz, double p, double sxy)
{
  Particle q{{x, y, z}, {vx, vy, vz}, {0, 0, 0, 0, 0, 0}, 0.0, RHO};
  const double inv = 1.0 / (RHO * RHO);
  q.pr = p * inv;
  for (int k = 0; k < 3; k++) q.A[k] = -p * inv;
  q.A[XY] = sxy * inv;
  return q;
}

template <int TERMS>
PairRates interact(const Particle &a, const Particle &b, const MonaghanViscosity &visc)
{
  const Kernel kern(KernelType::CUBIC_SPLINE, 3, H);
  const double del[3] = {a.x[0] - b.x[0], a.x[1] - b.x[1], a.x[2] - b.x[2]};
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  PairRates r;
  pair_interaction<Cartesian, TERMS, MonaghanViscosity, KernelType::CUBIC_SPLINE>(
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
  const double pi = visc.pi(dv * r, r * r, 2.0 * C, 2.0 * RHO, compression);
  const double mu = H * dv * r / (r * r + eta2 * H * H);
  EXPECT_NEAR(pi, (-alpha * C * mu + beta * mu * mu) / RHO, 1e-12 * std::fabs(pi));
  EXPECT_DOUBLE_EQ(compression, -mu);
  EXPECT_EQ(visc.pi(-dv * r, r * r, 2.0 * C, 2.0 * RHO, compression), 0.0);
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
