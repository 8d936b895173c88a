/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: artificial viscosity models of the pair interaction
------------------------------------------------------------------------- */

// A viscosity model is a small class with
//   pi<DIM>(a, b, del, vdotr, rsq, compression)  the viscous pressure term Pi_ab of a pair,
//                                               in the units of the stress bracket
//   signal(c, mu)                                its signal speed for the time step
//   NEEDS_GRADIENT                               whether it reads the velocity gradient
//                                               PairSide::L of both sides
//   STABLE_CFL                                   the largest Courant factor of fix sph/exlo
//                                               measured stable with its signal speed
// an alternative of ViscosityModel, a row in viscosity_models and a case of
// make_viscosity below. The pair loops are instantiated for every alternative (through
// std::visit), so the model is inlined into them. a.c + b.c is the sum of the sound speeds,
// a.d + b.d the sum of the two densities that divide the bracket (rho in Cartesian
// geometry, the planar density eta = 2 pi r rho in axisymmetry), del = x_a - x_b and
// vdotr = (v_a - v_b).(x_a - x_b). Every model gives Pi_ab = Pi_ba >= 0 and acts only on
// approaching pairs (vdotr < 0): the viscous force is then central and antisymmetric, and
// its work goes into heat with the same Pi, so momentum and energy are conserved to
// round-off and the heating is never negative.

#ifndef SPH_EXLO_VISCOSITY_H
#define SPH_EXLO_VISCOSITY_H

#include "sph_exlo_pair_interaction.h"    // PairSide

#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

namespace SPHExlo_NS {

enum class ViscosityType { MONAGHAN, LIMITED, BALSARA };

// Monaghan's viscosity (Monaghan & Gingold 1983, J. Comput. Phys. 52, 374; Monaghan 1992,
// Annu. Rev. Astron. Astrophys. 30, 543), acting only on approaching pairs:
//   Pi = (-alpha cbar mu + beta mu^2) / rhobar,   mu = h v.r / (r^2 + eta^2 h^2)
struct MonaghanViscosity {
  static constexpr bool NEEDS_GRADIENT = false;
  // its signal speed keeps every cfl up to 1 stable (bench/results/max_cfl.md)
  static constexpr double STABLE_CFL = 1.0;
  double alpha = 1.0, beta = 1.0;
  double h = 0.0;
  double eta_h2 = 0.0;    // (eta h)^2

  MonaghanViscosity() = default;
  MonaghanViscosity(double a, double b, double eta2, double hh) :
      alpha(a), beta(b), h(hh), eta_h2(eta2 * hh * hh)
  {
  }

  // Pi of a compression vdotr < 0 (the caller has checked the sign); compression = -mu
  inline double pi_of(double vdotr, double rsq, double csum, double dsum, double &compression) const
  {
    const double mu = h * vdotr / (rsq + eta_h2);
    compression = -mu;
    return (-alpha * csum * mu + 2.0 * beta * mu * mu) / dsum;
  }

  // compression is -mu >= 0 for an approaching pair and 0 otherwise
  template <int DIM, class SideA, class SideB, class Vector>
  inline double pi(const SideA &a, const SideB &b, const Vector & /*del*/, double vdotr, double rsq,
                   double &compression) const
  {
    // evaluated for every pair and selected, so that a vector loop needs no jump
    double mu;
    const double value = pi_of(vdotr, rsq, a.c + b.c, a.d + b.d, mu);
    const bool approaching = vdotr < 0.0;
    compression = approaching ? mu : 0.0;
    return approaching ? value : 0.0;
  }

  // 1.2 (alpha c + beta mu_max) where the particle is compressed (Monaghan 1992)
  inline double signal(double c, double mu_max) const
  {
    return mu_max > 0.0 ? 1.2 * (alpha * c + beta * mu_max) : 0.0;
  }

  // the model of the pairs of a particle with the mirror images of a rigid wall
  const MonaghanViscosity &wall() const { return *this; }
};

// Monaghan's viscosity of the velocities reconstructed linearly to the midpoint of the
// pair, with a slope limiter (Christensen 1990, LLNL UCRL-JC-105269; the limited
// Monaghan-Gingold viscosity of the Spheral code; Frontiere, Raskin & Owen 2017,
// J. Comput. Phys. 332, 160):
//   v_a' = v_a - phi/2 L_a del,   v_b' = v_b + phi/2 L_b del,   del = x_a - x_b
//   (v_a' - v_b').del = v.r - phi/2 (del.L_a.del + del.L_b.del)
// with L the velocity gradient of the last step and the van Leer limiter
//   phi = 4 q / (1 + q)^2 for q = (del.L_a.del) / (del.L_b.del) > 0, else 0.
// For a linear velocity field (uniform compression, shear, rotation) both projections
// equal v.r, phi = 1 and the reconstructed jump vanishes: no viscosity. At a shock or an
// impact face the two slopes differ or change sign, phi -> 0 and the full Monaghan term
// acts. phi is symmetric in a and b (q -> 1/q), so Pi_ab = Pi_ba. The viscosity acts only
// on pairs that approach both with their own and their reconstructed velocities, so its
// heating is never negative.
struct LimitedViscosity {
  static constexpr bool NEEDS_GRADIENT = true;
  // the Taylor bar, the plate impact and the hypervelocity impact run stable at cfl 0.5
  // and not at 0.7 (bench/results/max_cfl.md): about h / (2 c_L), the limit of the
  // integrator for the elastic waves, which Monaghan's signal speed reaches at cfl 1
  static constexpr double STABLE_CFL = 0.5;
  MonaghanViscosity base;
  bool tension = false;    // the linear term also on separating pairs

  LimitedViscosity() = default;
  LimitedViscosity(double a, double b, double eta2, double hh, bool both = false) :
      base(a, b, eta2, hh), tension(both)
  {
  }

  // del.L.del over the first DIM components, L row-major 3x3 (L_kl = dv_k/dx_l)
  template <int DIM, class Matrix, class Vector>
  static inline double projection(const Matrix &L, const Vector &del)
  {
    double sum = 0.0;
    for (int k = 0; k < DIM; k++)
      for (int l = 0; l < DIM; l++) sum += del[k] * L[3 * k + l] * del[l];
    return sum;
  }

  static inline double van_leer(double ga, double gb)
  {
    // 4 q/(1+q)^2 with q = ga/gb, written without the division: 4 ga gb / (ga + gb)^2
    const double prod = ga * gb;
    const double sum = ga + gb;
    const double phi = 4.0 * prod / (sum * sum);    // selected only where sum != 0
    return prod <= 0.0 ? 0.0 : phi;
  }

  template <int DIM, class SideA, class SideB, class Vector>
  inline double pi(const SideA &a, const SideB &b, const Vector &del, double vdotr, double rsq,
                   double &compression) const
  {
    const double ga = projection<DIM>(a.L, del), gb = projection<DIM>(b.L, del);
    const double reconstructed = vdotr - 0.5 * van_leer(ga, gb) * (ga + gb);
    double mu;
    const double value = base.pi_of(reconstructed, rsq, a.c + b.c, a.d + b.d, mu);
    const bool acts = vdotr < 0.0 && reconstructed < 0.0;
    compression = acts ? mu : 0.0;
    // a pair that separates faster than the linear field of both sides says: the linear
    // term alone, which pulls the pair together and heats with Pi (v.r) < 0
    const bool opens = tension && vdotr > 0.0 && reconstructed > 0.0;
    const double opening = base.alpha * (a.c + b.c) * mu / (a.d + b.d);
    return acts ? value : (opens ? opening : 0.0);
  }

  // the linear term acts as a viscosity nu of order alpha c h / 10 (its continuum limit for
  // the cubic spline in 3-D): on the shortest resolved wave, k = pi/dx, it damps at a ratio
  // zeta = nu k / (2 c) ~ 0.2 alpha of the oscillation frequency, which lowers the stable
  // step of the predictor-corrector by a factor sqrt(1 + zeta^2) - zeta, not by the
  // 1 + 1.2 alpha of Monaghan's signal. The sound speed is in the elastic signal speed
  // already, so this model adds only the compression speed of its quadratic term.
  inline double signal(double /*c*/, double mu_max) const
  {
    return mu_max > 0.0 ? 1.2 * base.beta * mu_max : 0.0;
  }

  // against the mirror images of a rigid wall the full Monaghan term: the impact face is a
  // velocity discontinuity by construction, and the gradient of a particle at the wall,
  // truncated by the free surface and the corner of the face, does not describe the flow
  // through it (with the reconstruction there, particles at the rim of the impact face
  // of the 3-D Taylor bar were pushed through the wall)
  const MonaghanViscosity &wall() const { return base; }
};

// Monaghan's viscosity scaled by Balsara's shear limiter (Balsara 1995, J. Comput. Phys.
// 121, 357) of the velocity gradient of the last step, as the mean of the two sides:
//   Pi = (f_a + f_b)/2 Pi_Monaghan,   f = |div v| / (|div v| + |curl v| + 1e-4 c/h)
// Shear and rotation (curl v, no divergence) get no viscosity, compression keeps the full
// term. It targets the spurious shear viscosity of the Monaghan term in plastic flow,
// which is nearly isochoric; unlike the limited model it still acts on a uniform
// compression.
struct BalsaraViscosity {
  static constexpr bool NEEDS_GRADIENT = true;
  static constexpr double STABLE_CFL = 0.5;    // as the limited model
  MonaghanViscosity base;

  BalsaraViscosity() = default;
  BalsaraViscosity(double a, double b, double eta2, double hh) : base(a, b, eta2, hh) {}

  template <int DIM, class Matrix> static inline double factor(const Matrix &L, double c, double h)
  {
    double div = 0.0;
    for (int k = 0; k < DIM; k++) div += L[4 * k];
    // curl components L_kl - L_lk (only the in-plane one in 2-D and rz)
    const double cz = L[3] - L[1];
    double curl2 = cz * cz;
    if (DIM == 3) {
      const double cx = L[7] - L[5], cy = L[2] - L[6];
      curl2 += cx * cx + cy * cy;
    }
    const double adiv = std::fabs(div);
    const double denom = adiv + std::sqrt(curl2) + 1.0e-4 * c / h;
    return denom > 0.0 ? adiv / denom : 0.0;
  }

  template <int DIM, class SideA, class SideB, class Vector>
  inline double pi(const SideA &a, const SideB &b, const Vector & /*del*/, double vdotr, double rsq,
                   double &compression) const
  {
    const double f = 0.5 * (factor<DIM>(a.L, a.c, base.h) + factor<DIM>(b.L, b.c, base.h));
    double mu;
    const double pi = f * base.pi_of(vdotr, rsq, a.c + b.c, a.d + b.d, mu);
    const bool approaching = vdotr < 0.0;
    compression = approaching ? mu * f : 0.0;    // the compression the scaled term acts with
    return approaching ? pi : 0.0;
  }

  // as the limited model: the compression speed of the quadratic term
  inline double signal(double /*c*/, double mu_max) const
  {
    return mu_max > 0.0 ? 1.2 * base.beta * mu_max : 0.0;
  }

  // as the limited model: the full term against wall mirrors
  const MonaghanViscosity &wall() const { return base; }
};

// every viscosity model the pair loops are instantiated for
using ViscosityModel = std::variant<MonaghanViscosity, LimitedViscosity, BalsaraViscosity>;

// the model of a keyword with the coefficients of the pair style
inline ViscosityModel make_viscosity(ViscosityType type, double alpha, double beta, double eta2,
                                     double h, bool tension = false)
{
  switch (type) {
    case ViscosityType::LIMITED:
      return LimitedViscosity(alpha, beta, eta2, h, tension);
    case ViscosityType::BALSARA:
      return BalsaraViscosity(alpha, beta, eta2, h);
    case ViscosityType::MONAGHAN:
      break;
  }
  return MonaghanViscosity(alpha, beta, eta2, h);
}

// the constants of a model, from its type
struct ViscosityTraits {
  bool needs_gradient;    // reads the velocity gradient of the last step (of ghost atoms too)
  double stable_cfl;      // the largest stable Courant factor
};

inline ViscosityTraits viscosity_traits(const ViscosityModel &model)
{
  return std::visit(
      [](const auto &m) {
        using M = std::decay_t<decltype(m)>;
        return ViscosityTraits{M::NEEDS_GRADIENT, M::STABLE_CFL};
      },
      model);
}

struct ViscosityModelName {
  const char *name;
  ViscosityType type;
};
// the keyword table of pair_style ... viscosity NAME
inline constexpr ViscosityModelName viscosity_models[] = {{"monaghan", ViscosityType::MONAGHAN},
                                                          {"limited", ViscosityType::LIMITED},
                                                          {"balsara", ViscosityType::BALSARA}};

inline bool viscosity_from_name(const std::string &name, ViscosityType &type)
{
  for (const auto &entry : viscosity_models)
    if (name == entry.name) {
      type = entry.type;
      return true;
    }
  return false;
}

}    // namespace SPHExlo_NS

#endif
