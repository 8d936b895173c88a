/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: equations of state
------------------------------------------------------------------------- */

// Equations of state p(rho, e) with e the specific internal energy. Each model parses
// and validates its own parameters; the pair style evaluates pressure and sound speed
// once per particle and step, never per pair.

#ifndef SPH_EXLO_EOS_H
#define SPH_EXLO_EOS_H

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace SPHExlo_NS {

class ParamList;

class EquationOfState {
 public:
  explicit EquationOfState(double rho0) : rho0_(rho0) {}
  virtual ~EquationOfState() = default;

  virtual const char *style() const = 0;
  virtual double pressure(double rho, double e) const = 0;
  // squared adiabatic bulk sound speed (dp/drho)_s = (dp/drho)_e + p/rho^2 (dp/de)_rho,
  // floored at a small positive value so that a sound speed always exists
  double sound_speed_sq(double rho, double e) const
  {
    return std::max(bulk_sound_speed_sq(rho, e), MIN_SOUND_SPEED_FRACTION_SQ * c0_ * c0_);
  }
  // whether p depends on e (an energy equation is then required)
  virtual bool uses_energy() const = 0;
  // bulk sound speed at the reference state, used for time-step estimates and
  // artificial viscosity before the first force evaluation
  double reference_sound_speed() const { return c0_; }

  double reference_density() const { return rho0_; }

 protected:
  double rho0_;
  double c0_ = 0.0;    // the reference sound speed, set by the constructor of each model

 private:
  // a sound speed is never allowed to vanish: in deep tension (dp/drho)_s of a
  // Mie-Grueneisen solid or of Tait water drops towards zero, a cold or expanded ideal
  // gas has c -> 0, and the time step and viscosity need c > 0. c^2 is bounded from
  // below by this fraction of the square of the reference sound speed (c >= 0.01 c0).
  static constexpr double MIN_SOUND_SPEED_FRACTION_SQ = 1.0e-4;
  // (dp/drho)_s of the model, before the floor
  virtual double bulk_sound_speed_sq(double rho, double e) const = 0;
};

// Linear (stiff) EOS p = rho0 c0^2 (rho/rho0 - 1); no energy dependence.
class LinearEOS : public EquationOfState {
 public:
  LinearEOS(double rho0, ParamList &params);
  const char *style() const override { return "linear"; }
  double pressure(double rho, double e) const override;
  bool uses_energy() const override { return false; }

 private:
  double bulk_sound_speed_sq(double rho, double e) const override;
};

// Mie-Grueneisen EOS with the linear Us = c0 + s up shock Hugoniot as reference curve and
// rho Gamma = rho0 Gamma0. With mu = rho/rho0 - 1 (e.g. LS-DYNA theory manual,
// EOS type 4, with a = 0; Meyers, Dynamic Behavior of Materials, 1994, ch. 4):
//   compression (mu >= 0): p = rho0 c0^2 mu (1 + (1 - Gamma0/2) mu) / (1 - (s-1) mu)^2
//                              + Gamma0 rho0 e
//   expansion   (mu <  0): p = rho0 c0^2 mu + Gamma0 rho0 e
// The two branches join with the same value and slope at mu = 0. The Hugoniot
// pressure diverges at mu = 1/(s-1); beyond mu_max = compression_limit/(s-1) the cold
// term is continued linearly with the slope it has there, so pressure stays finite and
// monotone (the limit is a material keyword, default 0.8).
class MieGruneisenEOS : public EquationOfState {
 public:
  MieGruneisenEOS(double rho0, ParamList &params);
  const char *style() const override { return "mie-gruneisen"; }
  double pressure(double rho, double e) const override;
  bool uses_energy() const override { return gamma0_ != 0.0; }

  // compression mu = rho/rho0 - 1 above which the cold curve is continued linearly
  double mu_max() const { return mu_max_; }

 private:
  double s_, gamma0_;
  double mu_max_;
  double bulk_sound_speed_sq(double rho, double e) const override;
  // cold (e = 0) part of p and its derivative with respect to mu
  void cold(double mu, double &p, double &dpdmu) const;
  void cold_compression(double mu, double &p, double &dpdmu) const;
};

// Tait EOS in the form of Cole (Underwater Explosions, 1948) as used for weakly
// compressible SPH water (Monaghan 1994, J. Comput. Phys. 110, 399; Batchelor,
// An Introduction to Fluid Dynamics, 1967):
//   p = B ((rho/rho0)^gamma - 1),   B = rho0 c0^2 / gamma
// so that c0 is the sound speed at rho0; no energy dependence. gamma = 1 is the
// linear EOS. The pressure is bounded below by -B (cavitation is not modelled).
class TaitEOS : public EquationOfState {
 public:
  TaitEOS(double rho0, ParamList &params);
  const char *style() const override { return "tait"; }
  double pressure(double rho, double e) const override;
  bool uses_energy() const override { return false; }

  double exponent() const { return gamma_; }
  double bulk_constant() const { return B_; }

 private:
  double gamma_, B_;
  double bulk_sound_speed_sq(double rho, double e) const override;
};

// Ideal (calorically perfect) gas p = (gamma - 1) rho e (e.g. Toro, Riemann Solvers and
// Numerical Methods for Fluid Dynamics, 3rd ed. 2009, ch. 1), with
// c^2 = gamma p / rho = gamma (gamma - 1) e. A gas at e = 0 has neither pressure nor
// sound speed, so the reference state needs a velocity scale besides rho0: the key c0,
// the sound speed at the reference state (rho0, e0 = c0^2 / (gamma (gamma - 1))). It
// sets the sound-speed floor and the reference sound speed; it does not set the initial
// energy of the particles.
class IdealGasEOS : public EquationOfState {
 public:
  IdealGasEOS(double rho0, ParamList &params);
  const char *style() const override { return "ideal-gas"; }
  double pressure(double rho, double e) const override;
  bool uses_energy() const override { return true; }

  double exponent() const { return gamma_; }
  // specific internal energy of the reference state, c0^2 / (gamma (gamma - 1))
  double reference_energy() const { return c0_ * c0_ / (gamma_ * (gamma_ - 1.0)); }

 private:
  double gamma_;
  double bulk_sound_speed_sq(double rho, double e) const override;
};

// Tillotson EOS (Tillotson, General Atomic report GA-3216, 1962) in the form of Melosh
// (Impact Cratering: A Geologic Process, 1989, ch. 3 and appendix II). With
// eta = rho/rho0, mu = eta - 1, nu = 1/eta - 1 and omega = 1 + e/(E0 eta^2):
//   condensed (rho >= rho0, or e <= Eiv; also the cold expanded state):
//     p_c = (a + b/omega) rho e + A mu + B mu^2
//   hot expanded (rho < rho0 and e >= Ecv):
//     p_e = a rho e + (b rho e/omega + A mu exp(-beta nu)) exp(-alpha nu^2)
//   hybrid (rho < rho0 and Eiv < e < Ecv), linear in e between the two:
//     p = ((e - Eiv) p_e + (Ecv - e) p_c) / (Ecv - Eiv)
// p_e = p_c at rho = rho0, so p is continuous everywhere. The sound speed is the exact
// (dp/drho)_e + p/rho^2 (dp/de)_rho of each branch, in the hybrid region including the
// derivative (p_e - p_c)/(Ecv - Eiv) of the interpolation weight. Guards: omega uses
// max(e, 0) (for e < 0 the energy term is continued linearly, (a + b) rho e); the exp
// factors are set to zero where they underflow; for rho <= 0 pressure() returns its
// rho -> 0+ limit. No pressure cut-off and no failure here.
class TillotsonEOS : public EquationOfState {
 public:
  TillotsonEOS(double rho0, ParamList &params);
  const char *style() const override { return "tillotson"; }
  double pressure(double rho, double e) const override;
  bool uses_energy() const override { return true; }

  enum class Region { COMPRESSED, COLD_EXPANDED, HYBRID, HOT_EXPANDED };
  Region region(double rho, double e) const;

 private:
  double A_, B_, a_, b_, alpha_, beta_, E0_, Eiv_, Ecv_;
  double bulk_sound_speed_sq(double rho, double e) const override;
  // value and partial derivatives of one branch at (rho, e), rho > 0
  struct Branch {
    double p, dpdrho, dpde;
  };
  Branch condensed(double rho, double e) const;
  Branch expanded(double rho, double e) const;
  Branch evaluate(double rho, double e) const;
};

// factory over the table of EOS styles; throws MaterialError for an unknown style
std::unique_ptr<EquationOfState> make_eos(const std::string &style, double rho0, ParamList &params);
std::vector<std::string> eos_styles();

}    // namespace SPHExlo_NS

#endif
