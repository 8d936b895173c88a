// Unit tests for the Coulomb stick-slip force (sph_exlo_friction.h) and the normal
// force that a mirror plane records per particle (sph_exlo_mirror.h)

#include "sph_exlo_friction.h"
#include "sph_exlo_mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace SPHExlo_NS;

namespace {

double norm(const double *a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

TEST(Friction, BelowTheConeStopsTheMotionWithinTheStep)
{
  const double m = 2.0, dt = 1.0e-3, w[3] = {0.3e-3, -0.4e-3, 0.0};
  double F[3];
  // stopping force m |w| / dt = 1.0, bound mu fn = 1.5
  EXPECT_TRUE(coulomb_force(0.5, 3.0, m, dt, w, F));
  for (int k = 0; k < 3; k++) EXPECT_DOUBLE_EQ(w[k] + dt * F[k] / m, 0.0);
}

TEST(Friction, AboveTheConeSlidesAtTheBoundAgainstTheMotion)
{
  const double m = 2.0, dt = 1.0e-3, w[3] = {3.0, 0.0, -4.0};
  double F[3];
  EXPECT_FALSE(coulomb_force(0.25, 8.0, m, dt, w, F));
  EXPECT_DOUBLE_EQ(norm(F), 2.0);
  // antiparallel to w
  const double dot = F[0] * w[0] + F[1] * w[1] + F[2] * w[2];
  EXPECT_DOUBLE_EQ(dot, -norm(F) * norm(w));
}

TEST(Friction, NoCompressionOrNoMotionGivesNoForce)
{
  const double w[3] = {1.0, 2.0, 0.0}, still[3] = {0.0, 0.0, 0.0};
  double F[3];
  for (double fn : {0.0, -5.0}) {
    coulomb_force(0.3, fn, 1.0, 1.0e-3, w, F);
    for (double c : F) EXPECT_EQ(c, 0.0);
  }
  EXPECT_TRUE(coulomb_force(0.3, 1.0, 1.0, 1.0e-3, still, F));
  for (double c : F) EXPECT_EQ(c, 0.0);
  coulomb_force(0.0, 1.0, 1.0, 1.0e-3, w, F);
  for (double c : F) EXPECT_EQ(c, 0.0);
}

TEST(Friction, TheBoundIsContinuous)
{
  // at m |w| / dt = mu fn both branches give the same force
  const double m = 1.0, dt = 0.5, w[3] = {0.0, 1.0, 0.0};
  double stick[3], slip[3];
  coulomb_force(1.0, 2.0, m, dt, w, stick);
  coulomb_force(1.0, 2.0 * (1.0 - 1.0e-12), m, dt, w, slip);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(stick[k], slip[k], 1.0e-11);
}

TEST(MirrorTally, ReactionOnTheWallAndNormalForcePerParticle)
{
  double wall_force[3] = {0.0, 0.0, 0.0};
  std::vector<double> normal(4, 0.0);
  MirrorPlane p;
  p.axis = 2;
  p.side = -1;    // zhi wall: material below, pushed towards -z
  p.force = wall_force;
  p.normal_force = normal.data();
  const double push[3] = {0.5, 0.0, -2.0}, pull[3] = {0.0, 1.0, 1.0};
  p.tally(1, push);
  p.tally(1, pull);
  p.tally(3, push);
  EXPECT_DOUBLE_EQ(wall_force[0], -1.0);
  EXPECT_DOUBLE_EQ(wall_force[1], -1.0);
  EXPECT_DOUBLE_EQ(wall_force[2], 3.0);
  EXPECT_DOUBLE_EQ(normal[1], 1.0);    // 2 away from the wall, 1 towards it
  EXPECT_DOUBLE_EQ(normal[3], 2.0);
  EXPECT_EQ(normal[0], 0.0);
  // a frictionless wall records no normal forces
  p.normal_force = nullptr;
  p.tally(0, push);
  EXPECT_DOUBLE_EQ(wall_force[2], 5.0);
}

}    // namespace
