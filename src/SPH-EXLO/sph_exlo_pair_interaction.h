/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the equations of one SPH pair interaction
------------------------------------------------------------------------- */

// One routine over plain values gives what neighbour b induces in particle a, per unit
// mass of b: the kernel gradient, the stress bracket with the viscosity, the force, the
// work and viscous heating of the energy equation, the continuity term, and the
// weights of the velocity gradient, XSPH and the hoop factor. Every pair loop calls it:
// real pairs, wall mirrors, and in axisymmetry the images across the axis. It is a
// template on the geometry, on the terms switched on (so a term that is off costs
// nothing) and on the viscosity model and kernel, so that it inlines into the loop.
//
// Cartesian (Monaghan 2005, Rep. Prog. Phys. 68, 1703; Libersky et al. 1993,
// J. Comput. Phys. 109, 67), with A = sigma/rho^2 formed once per atom:
//   acc   = (A_a + A_b - Pi I) . grad_a W_ab           (symmetric form)
//         = ((S_a + S_b - (p_a + p_b + Pi rho_a rho_b) I) / (rho_a rho_b)) . grad_a W_ab
//                                                      (average form)
//   ework = 1/2 (p_a/rho_a^2 + p_b/rho_b^2 + Pi) (v_a - v_b) . grad_a W_ab
// Axisymmetric (pair_sph_exlo_rz.cpp): A = sigma/(rho eta) in the meridian plane, the
// bracket of a enters with the sign of the image's mass (-1 across the axis), and the
// pressure work comes from the trace of L, so ework is the viscous heating alone.

#ifndef SPH_EXLO_PAIR_INTERACTION_H
#define SPH_EXLO_PAIR_INTERACTION_H

#include "sph_exlo_kernel.h"
#include "sph_exlo_tensor.h"

#include <cmath>

namespace SPHExlo_NS {

// terms of the pair equations, switched at compile time
enum PairTerm {
  TERM_ART_STRESS = 1,    // Monaghan/Gray artificial stress
  TERM_STRENGTH = 2,      // velocity gradient sums (deviatoric strength or correction)
  TERM_XSPH = 4,          // XSPH velocity smoothing
  TERM_CORRECTION = 8,    // moment matrix of the Randles-Libersky correction
  TERM_AVERAGE = 16,      // momentum form (sigma_a + sigma_b)/(rho_a rho_b)
  TERM_PAIRWISE = 32,     // symmetric form with sigma/rho^2 formed per pair, from the
                          // deviator and pressure of each side (wall mirrors, whose
                          // reflected deviator is itself formed per pair)
  TERM_KGRAD = 64         // corrected kernel gradient K_a grad W in the momentum equation
                          // (correction conservative); the pressure work then comes from
                          // the corrected velocity gradient, as in rz
};

// the switches of a term set, for the loops specialised on it
template <int TERMS> struct TermSet {
  static constexpr bool ART = (TERMS & TERM_ART_STRESS) != 0;
  static constexpr bool STRENGTH = (TERMS & TERM_STRENGTH) != 0;
  static constexpr bool XSPH = (TERMS & TERM_XSPH) != 0;
  static constexpr bool CORRECTION = (TERMS & TERM_CORRECTION) != 0;
  static constexpr bool AVERAGE = (TERMS & TERM_AVERAGE) != 0;
  static constexpr bool PAIRWISE = (TERMS & TERM_PAIRWISE) != 0;
  static constexpr bool KGRAD = (TERMS & TERM_KGRAD) != 0;
};

// what a run asks of the pair equations, from the pair_style keywords and the materials
enum TermCorrection { TERMS_UNCORRECTED, TERMS_MOMENT, TERMS_CONSERVATIVE };
struct TermOptions {
  bool art_stress;    // artificial stress on
  bool gradient;      // a deviator or the viscosity model needs the velocity gradient
  bool xsph;          // XSPH on
  bool average;       // momentum average
  int correction;     // TermCorrection: none, a summed moment matrix (full, stress), conservative
};

// the runs pair_style sph/exlo accepts: a correction needs the symmetric momentum form
constexpr bool term_options_allowed(const TermOptions &o)
{
  return !(o.average && o.correction != TERMS_UNCORRECTED);
}

// the term set of a run: every correction and the average form sum the velocity
// gradient; the conservative correction uses the corrected kernel gradient
constexpr int term_set(const TermOptions &o)
{
  int terms = 0;
  if (o.art_stress) terms |= TERM_ART_STRESS;
  if (o.gradient || o.correction != TERMS_UNCORRECTED || o.average) terms |= TERM_STRENGTH;
  if (o.correction == TERMS_MOMENT) terms |= TERM_CORRECTION;
  if (o.correction == TERMS_CONSERVATIVE) terms |= TERM_KGRAD;
  if (o.xsph) terms |= TERM_XSPH;
  if (o.average) terms |= TERM_AVERAGE;
  return terms;
}

// the term sets of all accepted runs, found at compile time: each gets its specialised
// pair loops, so no run can ask for a loop that was not compiled
struct TermSetList {
  int set[48] = {};
  int count = 0;
};
constexpr TermSetList all_term_sets()
{
  TermSetList list;
  for (int bits = 0; bits < 48; bits++) {
    const TermOptions o{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0,
                        bits / 16};
    if (!term_options_allowed(o)) continue;
    const int terms = term_set(o);
    bool known = false;
    for (int k = 0; k < list.count; k++) known = known || list.set[k] == terms;
    if (!known) list.set[list.count++] = terms;
  }
  return list;
}
inline constexpr TermSetList TERM_SETS = all_term_sets();

struct Cartesian {
  static constexpr int DIM = 3;    // plane strain runs in 3 components with z = 0
  static constexpr bool AXISYMMETRIC = false;
};
struct Axisymmetric {
  static constexpr int DIM = 2;    // x = r, y = z
  static constexpr bool AXISYMMETRIC = true;
};

// one side of an interaction, as plain values
struct PairSide {
  const double *x, *v;          // position and velocity
  double d;                     // density of the mean in the viscosity and XSPH: rho (eta in rz)
  double c;                     // sound speed
  const double *A;              // bracket, Voigt: sigma/rho^2, S (average and pairwise forms),
                                // sigma/(rho eta) (rz)
  double pr;                    // p/rho^2, p (average and pairwise forms), unused in rz
  const double *R;              // artificial stress, with TERM_ART_STRESS only
  const double *L;              // velocity gradient of the last step, row-major 3x3, for the
                                // viscosity models that reconstruct the velocity (else unused)
  const double *K = nullptr;    // gradient correction K = M^-T, row-major 3x3 (TERM_KGRAD)
};

// what b induces in a, per unit mass of b
struct PairRates {
  double g[3];           // grad_a W_ab
  double dv[3];          // v_a - v_b
  double vdotg;          // continuity term (v_a - v_b) . grad_a W_ab
  double acc[3];         // acceleration per unit mass of b
  double ework;          // energy rate per unit mass of b
  double pi;             // viscous term Pi_ab of the bracket
  double compression;    // -mu of the viscosity for approaching pairs, else 0
  double wx;             // XSPH weight 2 W_ab / (d_a + d_b), with TERM_XSPH only
  double hoop;           // (sign/eta_a - 1/eta_b) d W/dr_a of the kernel hoop factor (rz)
};

// the arrays of a (LAMMPS) neighbour list that the pair loops read
struct NeighbourArrays {
  int inum;
  const int *ilist, *numneigh;
  int *const *firstneigh;
};
template <class List> inline NeighbourArrays neighbour_arrays(const List *list)
{
  return {list->inum, list->ilist, list->numneigh, list->firstneigh};
}

// sign: sign of the mass of an image across the axis (rz), 1 otherwise; art_scale:
// 1/W(dp) of the type pair and art_power the exponent n of the artificial stress
// Sides and del are PairSide and const double * in the scalar loops, column views of a
// neighbour block in the vector loop (sph_exlo_pair_block.h)
template <class Geometry, int TERMS, class Viscosity, KernelType K, class SideA, class SideB,
          class Vector>
inline void pair_interaction(const Kernel &kern, const Viscosity &viscosity, const SideA &a,
                             const SideB &b, const Vector &del, double rsq, double sign,
                             double art_scale, int art_power, PairRates &r)
{
  using T = TermSet<TERMS>;
  constexpr bool RZ = Geometry::AXISYMMETRIC;

  const double dist = std::sqrt(rsq);
  const double gw = kern.dw_over_r_as<K>(dist);
  r.g[0] = gw * del[0];
  r.g[1] = gw * del[1];
  r.dv[0] = a.v[0] - b.v[0];
  r.dv[1] = a.v[1] - b.v[1];
  double vdotr;
  if constexpr (RZ) {
    r.vdotg = r.dv[0] * r.g[0] + r.dv[1] * r.g[1];
    vdotr = r.dv[0] * del[0] + r.dv[1] * del[1];
  } else {
    r.g[2] = gw * del[2];
    r.dv[2] = a.v[2] - b.v[2];
    r.vdotg = r.dv[0] * r.g[0] + r.dv[1] * r.g[1] + r.dv[2] * r.g[2];
    vdotr = r.dv[0] * del[0] + r.dv[1] * del[1] + r.dv[2] * del[2];
  }
  const double pi = viscosity.template pi<Geometry::DIM>(a, b, del, vdotr, rsq, r.compression);
  r.pi = pi;
  const double gx = r.g[0], gy = r.g[1];

  if constexpr (RZ) {
    const double bxx = sign * a.A[XX] + b.A[XX] - pi, byy = sign * a.A[YY] + b.A[YY] - pi;
    const double bxy = sign * a.A[XY] + b.A[XY];
    r.acc[0] = bxx * gx + bxy * gy;
    r.acc[1] = bxy * gx + byy * gy;
    r.ework = 0.5 * pi * r.vdotg;
    r.hoop = gx * (sign / a.d - 1.0 / b.d);
  } else {
    const double gz = r.g[2];
    double axx, ayy, azz, axy, axz, ayz;
    if constexpr (T::AVERAGE) {
      const double inv = 1.0 / (a.d * b.d);
      const double iso = (a.pr + b.pr) * inv + pi;
      axx = (a.A[XX] + b.A[XX]) * inv - iso;
      ayy = (a.A[YY] + b.A[YY]) * inv - iso;
      azz = (a.A[ZZ] + b.A[ZZ]) * inv - iso;
      axy = (a.A[XY] + b.A[XY]) * inv;
      axz = (a.A[XZ] + b.A[XZ]) * inv;
      ayz = (a.A[YZ] + b.A[YZ]) * inv;
      r.ework = 0.5 * iso * r.vdotg;
    } else if constexpr (T::KGRAD) {
      // Bonet & Lok 1999 (CMAME 180, 97): each side's bracket acts on its own corrected
      // gradient, (A_a K_a + A_b K_b) grad_a W - Pi grad_a W. The pair force stays
      // antisymmetric (linear momentum is conserved), and its work is sigma : L~ with the
      // corrected gradient L~ = L K^T of the energy equation (pair_sph_exlo.cpp)
      double Aa[6], Ab[6];
      if constexpr (T::PAIRWISE) {
        const double inva = 1.0 / (a.d * a.d), invb = 1.0 / (b.d * b.d);
        for (int k = 0; k < 6; k++) {
          Aa[k] = a.A[k] * inva;
          Ab[k] = b.A[k] * invb;
        }
        for (int k = 0; k < 3; k++) {
          Aa[k] -= a.pr * inva;
          Ab[k] -= b.pr * invb;
        }
      } else {
        for (int k = 0; k < 6; k++) {
          Aa[k] = a.A[k];
          Ab[k] = b.A[k];
        }
      }
      const double *Ka = a.K, *Kb = b.K;
      const double ga[3] = {Ka[0] * gx + Ka[1] * gy + Ka[2] * gz,
                            Ka[3] * gx + Ka[4] * gy + Ka[5] * gz,
                            Ka[6] * gx + Ka[7] * gy + Ka[8] * gz};
      const double gb[3] = {Kb[0] * gx + Kb[1] * gy + Kb[2] * gz,
                            Kb[3] * gx + Kb[4] * gy + Kb[5] * gz,
                            Kb[6] * gx + Kb[7] * gy + Kb[8] * gz};
      r.acc[0] = Aa[XX] * ga[0] + Aa[XY] * ga[1] + Aa[XZ] * ga[2] + Ab[XX] * gb[0] +
          Ab[XY] * gb[1] + Ab[XZ] * gb[2] - pi * gx;
      r.acc[1] = Aa[XY] * ga[0] + Aa[YY] * ga[1] + Aa[YZ] * ga[2] + Ab[XY] * gb[0] +
          Ab[YY] * gb[1] + Ab[YZ] * gb[2] - pi * gy;
      r.acc[2] = Aa[XZ] * ga[0] + Aa[YZ] * ga[1] + Aa[ZZ] * ga[2] + Ab[XZ] * gb[0] +
          Ab[YZ] * gb[1] + Ab[ZZ] * gb[2] - pi * gz;
      r.ework = 0.5 * pi * r.vdotg;
    } else if constexpr (T::PAIRWISE) {
      const double inva = 1.0 / (a.d * a.d), invb = 1.0 / (b.d * b.d);
      const double iso = a.pr * inva + b.pr * invb + pi;
      axx = a.A[XX] * inva + b.A[XX] * invb - iso;
      ayy = a.A[YY] * inva + b.A[YY] * invb - iso;
      azz = a.A[ZZ] * inva + b.A[ZZ] * invb - iso;
      axy = a.A[XY] * inva + b.A[XY] * invb;
      axz = a.A[XZ] * inva + b.A[XZ] * invb;
      ayz = a.A[YZ] * inva + b.A[YZ] * invb;
      r.ework = 0.5 * iso * r.vdotg;
    } else {
      axx = a.A[XX] + b.A[XX] - pi;
      ayy = a.A[YY] + b.A[YY] - pi;
      azz = a.A[ZZ] + b.A[ZZ] - pi;
      axy = a.A[XY] + b.A[XY];
      axz = a.A[XZ] + b.A[XZ];
      ayz = a.A[YZ] + b.A[YZ];
      r.ework = 0.5 * (a.pr + b.pr + pi) * r.vdotg;
    }
    if constexpr (!T::KGRAD) {
      r.acc[0] = axx * gx + axy * gy + axz * gz;
      r.acc[1] = axy * gx + ayy * gy + ayz * gz;
      r.acc[2] = axz * gx + ayz * gy + azz * gz;
    }

    if constexpr (T::ART) {
      // (R_a + R_b) (W/W(dp))^n; its work enters the energy equation like that of the
      // pressure, so total energy stays conserved
      const double f = kern.w_as<K>(dist) * art_scale;
      double fn = f;
      for (int k = 1; k < art_power; k++) fn *= f;
      const auto &Ra = a.R;
      const auto &Rb = b.R;
      const double txx = (Ra[XX] + Rb[XX]) * fn, tyy = (Ra[YY] + Rb[YY]) * fn;
      const double tzz = (Ra[ZZ] + Rb[ZZ]) * fn, txy = (Ra[XY] + Rb[XY]) * fn;
      const double txz = (Ra[XZ] + Rb[XZ]) * fn, tyz = (Ra[YZ] + Rb[YZ]) * fn;
      const double tx = txx * gx + txy * gy + txz * gz;
      const double ty = txy * gx + tyy * gy + tyz * gz;
      const double tz = txz * gx + tyz * gy + tzz * gz;
      r.acc[0] += tx;
      r.acc[1] += ty;
      r.acc[2] += tz;
      r.ework -= 0.5 * (r.dv[0] * tx + r.dv[1] * ty + r.dv[2] * tz);
    }
  }
  // Monaghan's XSPH: sum_j m_j / dbar_ij (v_j - v_i) W_ij
  if constexpr (T::XSPH) r.wx = kern.w_as<K>(dist) * 2.0 / (a.d + b.d);
}

}    // namespace SPHExlo_NS

#endif
