// Unit tests for the energy of a step from the work of its kicks
// (sph_exlo_compatible_energy.h)

#include "sph_exlo_compatible_energy.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SPHExlo_NS;

namespace {

TEST(CompatibleEnergy, HeatingAtAnotherVelocityClosedForm)
{
  // 2 - (1 * (0.5 - 0.1) + (-2) * (0.3 - 0.7)) = 2 - (0.4 + 0.8) = 0.8
  const double a[3] = {1.0, -2.0, 5.0}, u[3] = {0.5, 0.3, 9.0}, u_eval[3] = {0.1, 0.7, -9.0};
  EXPECT_DOUBLE_EQ(heating_at(2.0, a, u, u_eval, 2), 0.8);
  // the third component counts in 3-D: 0.8 - 5 * 18
  EXPECT_DOUBLE_EQ(heating_at(2.0, a, u, u_eval, 3), 0.8 - 90.0);
}

// Two particles on a line, mass m, with a pair force of the form of SPH: a pressure
// term from their internal energies, which falls as they separate, and a viscosity
// switched on only while they approach (as a limiter switches it). Each takes half the
// work of the pair as heat, so the total energy is conserved in continuous time.
struct TwoParticles {
  double m = 2.0, x[2] = {0.0, 1.0}, v[2] = {0.7, -0.9}, e[2] = {1.0, 0.5};
  double a[2] = {0.0, 0.0}, heating[2] = {0.0, 0.0};
  int viscous_steps = 0, free_steps = 0;

  // the acceleration and heating at the state (x, v, e)
  void evaluate(const double *pos, const double *vel, const double *energy)
  {
    const double r = pos[0] - pos[1], u = vel[0] - vel[1];
    double f = 0.3 * (energy[0] + energy[1]) / r;    // force on particle 0
    if (r * u < 0.0) {
      f -= 4.0 * u;
      viscous_steps++;
    } else {
      free_steps++;
    }
    a[0] = f / m;
    a[1] = -f / m;
    heating[0] = heating[1] = -0.5 * f * u / m;
  }
  double total() const { return 0.5 * m * (v[0] * v[0] + v[1] * v[1]) + m * (e[0] + e[1]); }
};

enum Integrator { KICK_DRIFT_KICK, PREDICTOR_CORRECTOR };

// 2000 steps of fix sph/exlo's two integrators with the energy update of the header;
// the largest relative change of the total energy
double largest_energy_change(Integrator integrator, TwoParticles &p)
{
  const double dt = 0.02;
  p.evaluate(p.x, p.v, p.e);
  double rate[2] = {p.heating[0], p.heating[1]};    // at the velocity of the start
  const double start = p.total();
  double largest = 0.0;
  for (int step = 0; step < 2000; step++) {
    double a0[2], v0[2], v_eval[2], e0[2], e_pred[2];
    for (int i = 0; i < 2; i++) {
      a0[i] = p.a[i];
      v0[i] = p.v[i];
      e0[i] = p.e[i];
      p.x[i] += dt * p.v[i] + 0.5 * dt * dt * p.a[i];
      p.v[i] += (integrator == KICK_DRIFT_KICK ? 0.5 : 1.0) * dt * p.a[i];
      v_eval[i] = p.v[i];
      e_pred[i] = p.e[i] + dt * rate[i];    // any predictor: the force's pressure only
    }
    p.evaluate(p.x, p.v, e_pred);
    for (int i = 0; i < 2; i++) {
      double first, second;
      if (integrator == KICK_DRIFT_KICK) {
        p.v[i] = v_eval[i] + 0.5 * dt * p.a[i];
        const double mean_first = 0.5 * (v0[i] + v_eval[i]);
        const double mean_second = 0.5 * (v_eval[i] + p.v[i]);
        first = heating_at(rate[i], &a0[i], &mean_first, &v0[i], 1);
        second = heating_at(p.heating[i], &p.a[i], &mean_second, &v_eval[i], 1);
      } else {
        p.v[i] = v0[i] + 0.5 * dt * (a0[i] + p.a[i]);
        const double mean = 0.5 * (v0[i] + p.v[i]);
        first = heating_at(rate[i], &a0[i], &mean, &v0[i], 1);
        second = heating_at(p.heating[i], &p.a[i], &mean, &v_eval[i], 1);
      }
      p.e[i] = e0[i] + 0.5 * dt * (first + second);
      rate[i] = heating_at(p.heating[i], &p.a[i], &p.v[i], &v_eval[i], 1);
    }
    largest = std::fmax(largest, std::fabs(p.total() / start - 1.0));
  }
  return largest;
}

TEST(CompatibleEnergy, BothIntegratorsConserveTheTotalEnergyToRoundOff)
{
  for (Integrator integrator : {KICK_DRIFT_KICK, PREDICTOR_CORRECTOR}) {
    TwoParticles p;
    const double largest = largest_energy_change(integrator, p);
    // the particles approached under the viscosity, then separated without it
    EXPECT_GT(p.viscous_steps, 10);
    EXPECT_GT(p.free_steps, 10);
    EXPECT_GT(p.x[1] - p.x[0], 1.0);
    // 2000 steps of a few operations each: round-off of order 1e-13 at most (taking the
    // rates at the evaluation velocities instead: 1.6e-2 and 5e-4)
    EXPECT_LT(largest, 1.0e-12) << "integrator " << integrator;
  }
}

}    // namespace
