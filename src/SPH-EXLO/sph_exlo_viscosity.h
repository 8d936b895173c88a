/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: artificial viscosity models of the pair interaction
------------------------------------------------------------------------- */

// A viscosity model is a small class with
//   pi(vdotr, rsq, csum, dsum, compression)   the viscous pressure term Pi_ab of a pair,
//                                             in the units of the stress bracket
//   signal(c, mu)                             its signal speed for the time step
// an alternative of ViscosityModel, a row in viscosity_models and a case of
// make_viscosity below. The pair loops are instantiated for every alternative (through
// std::visit), so the model is inlined into them. csum is c_a + c_b, dsum the sum of the two
// densities that divide the bracket (rho in Cartesian geometry, the planar density
// eta = 2 pi r rho in axisymmetry), vdotr = (v_a - v_b).(x_a - x_b).

#ifndef SPH_EXLO_VISCOSITY_H
#define SPH_EXLO_VISCOSITY_H

#include <string>
#include <variant>

namespace SPHExlo_NS {

enum class ViscosityType { MONAGHAN };

// Monaghan's viscosity (Monaghan & Gingold 1983, J. Comput. Phys. 52, 374; Monaghan 1992,
// Annu. Rev. Astron. Astrophys. 30, 543), acting only on approaching pairs:
//   Pi = (-alpha cbar mu + beta mu^2) / rhobar,   mu = h v.r / (r^2 + eta^2 h^2)
struct MonaghanViscosity {
  double alpha = 1.0, beta = 1.0;
  double h = 0.0;
  double eta_h2 = 0.0;    // (eta h)^2

  MonaghanViscosity() = default;
  MonaghanViscosity(double a, double b, double eta2, double hh) :
      alpha(a), beta(b), h(hh), eta_h2(eta2 * hh * hh)
  {
  }

  // compression is -mu >= 0 for an approaching pair and 0 otherwise
  inline double pi(double vdotr, double rsq, double csum, double dsum, double &compression) const
  {
    compression = 0.0;
    if (vdotr >= 0.0) return 0.0;
    const double mu = h * vdotr / (rsq + eta_h2);
    compression = -mu;
    return (-alpha * csum * mu + 2.0 * beta * mu * mu) / dsum;
  }

  // 1.2 (alpha c + beta mu_max) where the particle is compressed (Monaghan 1992)
  inline double signal(double c, double mu_max) const
  {
    return mu_max > 0.0 ? 1.2 * (alpha * c + beta * mu_max) : 0.0;
  }
};

// every viscosity model the pair loops are instantiated for
using ViscosityModel = std::variant<MonaghanViscosity>;

// the model of a keyword with the coefficients of the pair style
inline ViscosityModel make_viscosity(ViscosityType type, double alpha, double beta, double eta2,
                                     double h)
{
  switch (type) {
    case ViscosityType::MONAGHAN:
      break;
  }
  return MonaghanViscosity(alpha, beta, eta2, h);
}

struct ViscosityModelName {
  const char *name;
  ViscosityType type;
};
// the keyword table of pair_style ... viscosity NAME
inline constexpr ViscosityModelName viscosity_models[] = {{"monaghan", ViscosityType::MONAGHAN}};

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
