// Unit tests for the reflection of particle state across a rigid wall (sph_exlo_mirror.h)

#include "sph_exlo_mirror.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SPHExlo_NS;

namespace {

MirrorPlane make_plane(int axis, int side, double position, double velocity = 0.0,
                       bool noslip = false)
{
  MirrorPlane p;
  p.axis = axis;
  p.side = side;
  p.position = position;
  p.velocity = velocity;
  p.noslip = noslip;
  return p;
}

// full 3x3 from Voigt order xx, yy, zz, xy, xz, yz
void to_matrix(const double *s, double m[3][3])
{
  m[0][0] = s[0];
  m[1][1] = s[1];
  m[2][2] = s[2];
  m[0][1] = m[1][0] = s[3];
  m[0][2] = m[2][0] = s[4];
  m[1][2] = m[2][1] = s[5];
}

// R S R with R the identity with -1 at (axis, axis), by explicit matrix products
void reflect_explicit(const double *s, int axis, double out[3][3])
{
  double R[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  R[axis][axis] = -1.0;
  double S[3][3], RS[3][3];
  to_matrix(s, S);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      RS[a][b] = 0.0;
      for (int c = 0; c < 3; c++) RS[a][b] += R[a][c] * S[c][b];
    }
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      out[a][b] = 0.0;
      for (int c = 0; c < 3; c++) out[a][b] += RS[a][c] * R[c][b];
    }
}

double trace(const double *s)
{
  return s[0] + s[1] + s[2];
}

// J2 = 1/2 S:S of the deviatoric part, off-diagonal components counted twice
double j2(const double *s)
{
  const double m = trace(s) / 3.0;
  const double d0 = s[0] - m, d1 = s[1] - m, d2 = s[2] - m;
  return 0.5 * (d0 * d0 + d1 * d1 + d2 * d2) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
}

double det(const double *s)
{
  double m[3][3];
  to_matrix(s, m);
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}    // namespace

TEST(Mirror, DistanceSignLoWall)
{
  // lo wall: material above the plane
  for (int axis = 0; axis < 3; axis++) {
    const MirrorPlane p = make_plane(axis, 1, 0.5);
    double above[3] = {0.0, 0.0, 0.0}, below[3] = {0.0, 0.0, 0.0}, on[3] = {7.0, -3.0, 2.0};
    above[axis] = 0.8;
    below[axis] = 0.1;
    on[axis] = 0.5;
    EXPECT_NEAR(p.distance(above), 0.3, 1e-15) << "axis " << axis;
    EXPECT_NEAR(p.distance(below), -0.4, 1e-15) << "axis " << axis;
    EXPECT_EQ(p.distance(on), 0.0) << "axis " << axis;
  }
}

TEST(Mirror, DistanceSignHiWall)
{
  // hi wall: material below the plane
  for (int axis = 0; axis < 3; axis++) {
    const MirrorPlane p = make_plane(axis, -1, 0.5);
    double above[3] = {0.0, 0.0, 0.0}, below[3] = {0.0, 0.0, 0.0};
    above[axis] = 0.8;
    below[axis] = 0.1;
    EXPECT_NEAR(p.distance(above), -0.3, 1e-15) << "axis " << axis;
    EXPECT_NEAR(p.distance(below), 0.4, 1e-15) << "axis " << axis;
  }
}

TEST(Mirror, DistanceIgnoresTangentialCoordinates)
{
  const MirrorPlane p = make_plane(1, 1, -2.0);
  const double a[3] = {100.0, -1.5, -50.0}, b[3] = {-3.0, -1.5, 8.0};
  EXPECT_DOUBLE_EQ(p.distance(a), 0.5);
  EXPECT_DOUBLE_EQ(p.distance(b), 0.5);
}

TEST(Mirror, PositionReflectsOnlyNormalCoordinate)
{
  const double x[3] = {0.3, -0.7, 1.9};
  for (int side : {1, -1})
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, side, 0.25);
      double xm[3];
      p.mirror_position(x, xm);
      for (int k = 0; k < 3; k++) {
        if (k == axis)
          EXPECT_DOUBLE_EQ(xm[k], 2.0 * 0.25 - x[k]) << "axis " << axis;
        else
          EXPECT_EQ(xm[k], x[k]) << "axis " << axis << " component " << k;
      }
      // the image is as far behind the plane as the point is in front of it
      EXPECT_NEAR(p.distance(xm), -p.distance(x), 1e-15);
    }
}

TEST(Mirror, PositionIsInvolution)
{
  const double x[3] = {0.123, -4.56, 7.89};
  for (int side : {1, -1})
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, side, -1.75);
      double xm[3], xmm[3];
      p.mirror_position(x, xm);
      p.mirror_position(xm, xmm);
      for (int k = 0; k < 3; k++) EXPECT_NEAR(xmm[k], x[k], 1e-14) << "axis " << axis;
    }
}

TEST(Mirror, PointOnPlaneIsItsOwnImage)
{
  const MirrorPlane p = make_plane(0, -1, 3.0);
  const double x[3] = {3.0, 1.0, 2.0};
  double xm[3];
  p.mirror_position(x, xm);
  for (int k = 0; k < 3; k++) EXPECT_EQ(xm[k], x[k]);
}

TEST(Mirror, VelocityFreeSlip)
{
  // free slip: only the normal component is reversed, relative to the wall velocity
  const double v[3] = {12.0, -34.0, 56.0};
  for (double V : {0.0, 7.5, -20.0})
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, 1, 0.0, V, false);
      double vm[3];
      p.mirror_velocity(v, vm);
      for (int k = 0; k < 3; k++) {
        if (k == axis)
          EXPECT_DOUBLE_EQ(vm[k], 2.0 * V - v[k]) << "axis " << axis << " V " << V;
        else
          EXPECT_EQ(vm[k], v[k]) << "axis " << axis << " component " << k;
      }
      // normal velocity relative to the wall is reversed
      EXPECT_DOUBLE_EQ(vm[axis] - V, -(v[axis] - V));
    }
}

TEST(Mirror, VelocityNoSlip)
{
  // no slip: tangential components reversed, normal reflected about the wall velocity
  const double v[3] = {12.0, -34.0, 56.0};
  for (double V : {0.0, 7.5, -20.0})
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, -1, 1.0, V, true);
      double vm[3];
      p.mirror_velocity(v, vm);
      for (int k = 0; k < 3; k++) {
        if (k == axis)
          EXPECT_DOUBLE_EQ(vm[k], 2.0 * V - v[k]) << "axis " << axis << " V " << V;
        else
          EXPECT_EQ(vm[k], -v[k]) << "axis " << axis << " component " << k;
      }
      // the mean of particle and image velocity is the wall velocity (V along the normal)
      for (int k = 0; k < 3; k++) EXPECT_NEAR(0.5 * (v[k] + vm[k]), k == axis ? V : 0.0, 1e-12);
    }
}

TEST(Mirror, VelocityIsInvolution)
{
  const double v[3] = {-1.5, 2.5, 3.25};
  for (bool noslip : {false, true})
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, 1, 0.0, 4.0, noslip);
      double vm[3], vmm[3];
      p.mirror_velocity(v, vm);
      p.mirror_velocity(vm, vmm);
      for (int k = 0; k < 3; k++) EXPECT_NEAR(vmm[k], v[k], 1e-14);
    }
}

TEST(Mirror, StressIsRSRForEachAxis)
{
  // a general symmetric tensor, Voigt xx yy zz xy xz yz, all components distinct
  const double s[6] = {1.5, -2.25, 0.75, 3.5, -4.125, 5.0625};
  for (int axis = 0; axis < 3; axis++) {
    const MirrorPlane p = make_plane(axis, 1, 0.0);
    double sm[6];
    p.mirror_stress(s, sm);
    double expected[3][3], got[3][3];
    reflect_explicit(s, axis, expected);
    to_matrix(sm, got);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        EXPECT_DOUBLE_EQ(got[a][b], expected[a][b])
            << "axis " << axis << " (" << a << "," << b << ")";
    // the normal components are unchanged, exactly one shear pair per axis flips sign
    for (int k = 0; k < 3; k++) EXPECT_EQ(sm[k], s[k]);
    int flipped = 0;
    for (int k = 3; k < 6; k++) {
      if (sm[k] == -s[k])
        flipped++;
      else
        EXPECT_EQ(sm[k], s[k]);
    }
    EXPECT_EQ(flipped, 2) << "axis " << axis;
  }
}

TEST(Mirror, StressShearComponentsPerAxis)
{
  const double s[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  double sm[6];
  make_plane(0, 1, 0.0).mirror_stress(s, sm);    // x wall: xy, xz flip
  EXPECT_EQ(sm[3], -4.0);
  EXPECT_EQ(sm[4], -5.0);
  EXPECT_EQ(sm[5], 6.0);
  make_plane(1, 1, 0.0).mirror_stress(s, sm);    // y wall: xy, yz flip
  EXPECT_EQ(sm[3], -4.0);
  EXPECT_EQ(sm[4], 5.0);
  EXPECT_EQ(sm[5], -6.0);
  make_plane(2, 1, 0.0).mirror_stress(s, sm);    // z wall: xz, yz flip
  EXPECT_EQ(sm[3], 4.0);
  EXPECT_EQ(sm[4], -5.0);
  EXPECT_EQ(sm[5], -6.0);
}

TEST(Mirror, StressInvariantsPreserved)
{
  // a traceless deviator and a general tensor with nonzero trace
  const double tensors[2][6] = {{2.0, -0.5, -1.5, 0.8, -1.2, 0.4},
                                {1.5, -2.25, 0.75, 3.5, -4.125, 5.0625}};
  for (const auto &s : tensors)
    for (int axis = 0; axis < 3; axis++) {
      const MirrorPlane p = make_plane(axis, -1, 2.0);
      double sm[6];
      p.mirror_stress(s, sm);
      EXPECT_NEAR(trace(sm), trace(s), 1e-14) << "axis " << axis;
      EXPECT_NEAR(j2(sm), j2(s), 1e-12) << "axis " << axis;
      EXPECT_NEAR(det(sm), det(s), 1e-12 * std::fabs(det(s)) + 1e-14) << "axis " << axis;
      // and the determinant is not trivially zero, so the check has teeth
      EXPECT_GT(std::fabs(det(s)), 1e-3);
    }
}

TEST(Mirror, StressIsInvolution)
{
  const double s[6] = {1.5, -2.25, 0.75, 3.5, -4.125, 5.0625};
  for (int axis = 0; axis < 3; axis++) {
    const MirrorPlane p = make_plane(axis, 1, 0.0);
    double sm[6], smm[6];
    p.mirror_stress(s, sm);
    p.mirror_stress(sm, smm);
    for (int k = 0; k < 6; k++) EXPECT_EQ(smm[k], s[k]);
  }
}

// the mirror of a linear velocity field v = v0 + L x is linear in the mirror position,
// with the gradient mirror_gradient(L): checked by finite differences for each axis, for
// free slip and no slip
TEST(Mirror, GradientOfTheMirroredField)
{
  const double L[9] = {1.0, 2.0, -3.0, 0.5, -1.5, 4.0, -2.5, 0.25, 0.75};
  const double v0[3] = {3.0, -1.0, 2.0};
  auto field = [&](const double *x, double *v) {
    for (int k = 0; k < 3; k++)
      v[k] = v0[k] + L[3 * k] * x[0] + L[3 * k + 1] * x[1] + L[3 * k + 2] * x[2];
  };
  for (int axis = 0; axis < 3; axis++)
    for (bool noslip : {false, true}) {
      SPHExlo_NS::MirrorPlane w;
      w.axis = axis;
      w.position = 0.3;
      w.velocity = 1.7;
      w.noslip = noslip;
      double Lm[9];
      w.mirror_gradient(L, Lm);
      const double x0[3] = {0.8, 0.9, 1.1};
      for (int l = 0; l < 3; l++) {
        // two material points, their mirrors and the mirrored velocities
        double x1[3] = {x0[0], x0[1], x0[2]}, xm0[3], xm1[3], v[3], vm0[3], vm1[3];
        w.mirror_position(x0, xm0);
        // move the mirror point by 1 along l: the material point moves by R e_l
        x1[l] += (l == axis) ? -1.0 : 1.0;
        w.mirror_position(x1, xm1);
        ASSERT_NEAR(xm1[l] - xm0[l], 1.0, 1e-14);
        field(x0, v);
        w.mirror_velocity(v, vm0);
        field(x1, v);
        w.mirror_velocity(v, vm1);
        for (int k = 0; k < 3; k++) EXPECT_NEAR(vm1[k] - vm0[k], Lm[3 * k + l], 1e-13);
      }
    }
}

// the gradient correction of a mirror is R K R: it maps the mirror's kernel gradients
// (the reflections of the original's) to the reflections of the corrected ones
TEST(Mirror, CorrectionIsReflected)
{
  const double K[9] = {1.8, 0.1, -0.2, 0.05, 1.1, 0.3, -0.1, 0.2, 1.4};
  for (int axis = 0; axis < 3; axis++) {
    MirrorPlane wall;
    wall.axis = axis;
    double Km[9];
    wall.mirror_correction(K, Km);
    const double g[3] = {0.3, -0.7, 0.5};
    double Rg[3] = {g[0], g[1], g[2]};
    Rg[axis] = -Rg[axis];
    for (int a = 0; a < 3; a++) {
      // R (K g) against Km (R g)
      double Kg = 0.0, KmRg = 0.0;
      for (int b = 0; b < 3; b++) {
        Kg += K[3 * a + b] * g[b];
        KmRg += Km[3 * a + b] * Rg[b];
      }
      EXPECT_NEAR(KmRg, (a == axis ? -1.0 : 1.0) * Kg, 1e-15) << "axis " << axis;
    }
  }
}
