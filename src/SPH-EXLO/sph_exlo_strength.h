/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: strength (deviatoric stress) models
------------------------------------------------------------------------- */

// A strength model gives the shear modulus that drives the Jaumann-rate Hooke law and
// maps a trial deviatoric stress back onto its yield surface. It is independent of the
// EOS: any strength model combines with any EOS.

#ifndef SPH_EXLO_STRENGTH_H
#define SPH_EXLO_STRENGTH_H

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace SPHExlo_NS {

class ParamList;

// what a flow stress may depend on, per particle
struct PlasticState {
  double epsp = 0.0;           // equivalent plastic strain
  double strain_rate = 0.0;    // equivalent strain rate sqrt(2/3 d':d') of the last step
  double energy = 0.0;         // specific internal energy (for the temperature)
};

class StrengthModel {
 public:
  virtual ~StrengthModel() = default;
  virtual const char *style() const = 0;
  // false for hydrodynamic materials: the deviator is never evolved
  virtual bool has_deviator() const { return true; }
  virtual double shear_modulus() const = 0;
  // bring the trial deviator s (Voigt order) back to the admissible set in place and
  // return the equivalent plastic strain increment; elastic models return 0
  virtual double return_map(double *s, const PlasticState &state) const = 0;
  double return_map(double *s) const { return return_map(s, PlasticState()); }
  // current flow stress (HUGE_VAL for elastic, 0 for hydrodynamic materials)
  virtual double flow_stress(const PlasticState &state) const = 0;
  // whether the flow stress depends on the internal energy (temperature)
  virtual bool uses_energy() const { return false; }
};

// von Mises radial return onto the flow stress Y; returns the plastic strain increment
double radial_return(double *s, double yield, double shear_modulus);

// hydrodynamic: no deviatoric stress at all (fluids, or solids far above their strength)
class NoStrength : public StrengthModel {
 public:
  explicit NoStrength(ParamList &params);
  const char *style() const override { return "none"; }
  bool has_deviator() const override { return false; }
  double shear_modulus() const override { return 0.0; }
  using StrengthModel::return_map;
  double return_map(double *, const PlasticState &) const override { return 0.0; }
  double flow_stress(const PlasticState &) const override { return 0.0; }
};

// linear elastic deviator, no yield
class ElasticStrength : public StrengthModel {
 public:
  explicit ElasticStrength(ParamList &params);
  const char *style() const override { return "elastic"; }
  double shear_modulus() const override { return shear_; }
  using StrengthModel::return_map;
  double return_map(double *, const PlasticState &) const override { return 0.0; }
  double flow_stress(const PlasticState &) const override { return HUGE_VAL; }

 private:
  double shear_;
};

// von Mises plasticity with radial return (Wilkins 1964, Methods Comput. Phys. 3, 211):
// the deviator is elastic with shear modulus G up to the flow stress Y of the model;
// when 3 J2 > Y^2 it is scaled by Y/sqrt(3 J2), and the equivalent plastic strain grows
// by (sqrt(3 J2) - Y)/(3 G)
class VonMisesPlasticity : public StrengthModel {
 public:
  double shear_modulus() const override { return shear_; }
  using StrengthModel::return_map;
  double return_map(double *s, const PlasticState &state) const override
  {
    return radial_return(s, flow_stress(state), shear_);
  }

 protected:
  double shear_;
};

// elastic-perfectly-plastic: the flow stress is the constant Y0
class ElasticPerfectlyPlastic : public VonMisesPlasticity {
 public:
  explicit ElasticPerfectlyPlastic(ParamList &params);
  const char *style() const override { return "elastic-perfectly-plastic"; }
  double flow_stress(const PlasticState &) const override { return yield_; }
  double yield_stress() const { return yield_; }

 private:
  double yield_;
};

// Johnson-Cook flow stress (Johnson & Cook 1983, Proc. 7th Int. Symp. Ballistics, 541)
//   Y = (A + B epsp^n) (1 + C ln max(edot/edot0, 1)) (1 - T*^m),
//   T* = (T - T_room)/(T_melt - T_room) clipped to [0, 1], T = T_room + f e/c_v,
// with the von Mises radial return at the flow stress of the particle's current
// plastic strain, strain rate and temperature. The
// temperature takes the fraction f (keyword heat_fraction, default 1) of the specific
// internal energy as heat. The elastic part of e is small next to the plastic work in
// the impacts this model is meant for, so f < 1 stands in for a Taylor-Quinney
// coefficient, the fraction of plastic work that becomes heat, which would otherwise
// need a separate plastic-work variable per particle.
class JohnsonCook : public VonMisesPlasticity {
 public:
  explicit JohnsonCook(ParamList &params);
  const char *style() const override { return "johnson-cook"; }
  double flow_stress(const PlasticState &state) const override;
  bool uses_energy() const override { return true; }

 private:
  double A_, B_, n_, C_, m_, edot0_, troom_, tmelt_, cv_, heat_fraction_;
};

// factory over the table of strength styles; throws MaterialError for an unknown style
std::unique_ptr<StrengthModel> make_strength(const std::string &style, ParamList &params);
std::vector<std::string> strength_styles();

}    // namespace SPHExlo_NS

#endif
