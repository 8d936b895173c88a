/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: small tensor helpers
------------------------------------------------------------------------- */

// Symmetric tensors are stored in LAMMPS Voigt order xx, yy, zz, xy, xz, yz.
// Full 3x3 tensors (velocity gradient L_ab = dv_a/dx_b) are row-major [3][3].

#ifndef SPH_EXLO_TENSOR_H
#define SPH_EXLO_TENSOR_H

#include <cmath>

namespace SPHExlo_NS {

enum { XX = 0, YY = 1, ZZ = 2, XY = 3, XZ = 4, YZ = 5 };

// second invariant of a deviator: J2 = 1/2 S:S
inline double j2_invariant(const double *s)
{
  return 0.5 * (s[XX] * s[XX] + s[YY] * s[YY] + s[ZZ] * s[ZZ]) + s[XY] * s[XY] + s[XZ] * s[XZ] +
      s[YZ] * s[YZ];
}

// von Mises equivalent stress sqrt(3 J2)
inline double von_mises(const double *s)
{
  return std::sqrt(3.0 * j2_invariant(s));
}

// third invariant: determinant of the symmetric tensor
inline double determinant(const double *s)
{
  return s[XX] * (s[YY] * s[ZZ] - s[YZ] * s[YZ]) - s[XY] * (s[XY] * s[ZZ] - s[YZ] * s[XZ]) +
      s[XZ] * (s[XY] * s[YZ] - s[YY] * s[XZ]);
}

// double contraction of a symmetric tensor with a symmetric tensor
inline double contract(const double *a, const double *b)
{
  return a[XX] * b[XX] + a[YY] * b[YY] + a[ZZ] * b[ZZ] +
      2.0 * (a[XY] * b[XY] + a[XZ] * b[XZ] + a[YZ] * b[YZ]);
}

// M_pq -= (w a_p) b_q for p, q < N, M row-major 3x3: the kernel sums of the velocity
// gradient and of the moment matrix
template <int N> inline void subtract_outer(double *M, double w, const double *a, const double *b)
{
  for (int p = 0; p < N; p++) {
    const double wa = w * a[p];
    for (int q = 0; q < N; q++) M[3 * p + q] -= wa * b[q];
  }
}

// strain rate (symmetric part) of a velocity gradient
inline void strain_rate(const double L[3][3], double *d)
{
  d[XX] = L[0][0];
  d[YY] = L[1][1];
  d[ZZ] = L[2][2];
  d[XY] = 0.5 * (L[0][1] + L[1][0]);
  d[XZ] = 0.5 * (L[0][2] + L[2][0]);
  d[YZ] = 0.5 * (L[1][2] + L[2][1]);
}

// Hooke's law with the Jaumann rate for the deviatoric stress:
//   dS/dt = 2G (d - tr(d)/3 I) + W S - S W,   W = (L - L^T)/2
// (W S - S W equals S W^T + W S for skew W). Writes the rate into dsdt.
inline void jaumann_deviator_rate(const double *s, const double L[3][3], double shear_modulus,
                                  double *dsdt)
{
  double d[6];
  strain_rate(L, d);
  const double third_trace = (d[XX] + d[YY] + d[ZZ]) / 3.0;

  // spin components, W_ab = (L_ab - L_ba)/2
  const double wxy = 0.5 * (L[0][1] - L[1][0]);
  const double wxz = 0.5 * (L[0][2] - L[2][0]);
  const double wyz = 0.5 * (L[1][2] - L[2][1]);

  // full symmetric S as 3x3
  const double S[3][3] = {{s[XX], s[XY], s[XZ]}, {s[XY], s[YY], s[YZ]}, {s[XZ], s[YZ], s[ZZ]}};
  const double W[3][3] = {{0.0, wxy, wxz}, {-wxy, 0.0, wyz}, {-wxz, -wyz, 0.0}};

  // R = W S - S W is symmetric when S is symmetric and W skew
  double R[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      double sum = 0.0;
      for (int c = 0; c < 3; c++) sum += W[a][c] * S[c][b] - S[a][c] * W[c][b];
      R[a][b] = sum;
    }

  const double twoG = 2.0 * shear_modulus;
  dsdt[XX] = twoG * (d[XX] - third_trace) + R[0][0];
  dsdt[YY] = twoG * (d[YY] - third_trace) + R[1][1];
  dsdt[ZZ] = twoG * (d[ZZ] - third_trace) + R[2][2];
  dsdt[XY] = twoG * d[XY] + R[0][1];
  dsdt[XZ] = twoG * d[XZ] + R[0][2];
  dsdt[YZ] = twoG * d[YZ] + R[1][2];
}

// the plane rotation of a pair of entries by (c, sn): (u, w) <- (c u - sn w, sn u + c w)
inline void rotate_pair(double c, double sn, double &u, double &w)
{
  const double u0 = u, w0 = w;
  u = c * u0 - sn * w0;
  w = sn * u0 + c * w0;
}

// eigenvalues and orthonormal eigenvectors (columns of evec) of a symmetric tensor
// by cyclic Jacobi rotations; exact to round-off for the 3x3 case in a few sweeps
inline void symmetric_eigen(const double *s, double *eval, double evec[3][3])
{
  double a[3][3] = {{s[XX], s[XY], s[XZ]}, {s[XY], s[YY], s[YZ]}, {s[XZ], s[YZ], s[ZZ]}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) evec[i][j] = (i == j) ? 1.0 : 0.0;
  for (int sweep = 0; sweep < 50; sweep++) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1.0e-30 * diag || off == 0.0) break;
    for (int p = 0; p < 2; p++)
      for (int q = p + 1; q < 3; q++) {
        if (a[p][q] == 0.0) continue;
        // rotation angle that annihilates a[p][q] (Golub & Van Loan, Alg. 8.4.1)
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double sn = t * c;
        // A <- J^T A J: columns p, q, then rows p, q; the eigenvectors V <- V J
        for (int k = 0; k < 3; k++) rotate_pair(c, sn, a[k][p], a[k][q]);
        for (int k = 0; k < 3; k++) rotate_pair(c, sn, a[p][k], a[q][k]);
        for (int k = 0; k < 3; k++) rotate_pair(c, sn, evec[k][p], evec[k][q]);
      }
  }
  for (int k = 0; k < 3; k++) eval[k] = a[k][k];
}

// Monaghan's artificial stress against the tensile instability (Monaghan 2000,
// J. Comput. Phys. 159, 290; Gray, Monaghan & Swift 2001, CMAME 190, 6641): in the
// principal frame of the Cauchy stress sigma, every tensile principal value
// sigma_a > 0 gives R_a = -epsilon sigma_a / rho^2; R is rotated back. Writes the
// symmetric tensor R in Voigt order.
inline void artificial_stress(const double *sigma, double rho, double epsilon, double *R)
{
  double eval[3], evec[3][3];
  symmetric_eigen(sigma, eval, evec);
  double Rp[3];
  for (int k = 0; k < 3; k++) Rp[k] = (eval[k] > 0.0) ? -epsilon * eval[k] / (rho * rho) : 0.0;
  const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int c = 0; c < 6; c++) {
    const int i = idx[c][0], j = idx[c][1];
    R[c] = Rp[0] * evec[i][0] * evec[j][0] + Rp[1] * evec[i][1] * evec[j][1] +
        Rp[2] * evec[i][2] * evec[j][2];
  }
}

}    // namespace SPHExlo_NS

#endif
