/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: materials and the material file reader
------------------------------------------------------------------------- */

// A material is a reference density plus one EOS and one strength model. Material
// files (*.sphexlo) hold any number of blocks:
//
//   material ArmcoIron
//     units     si
//     density   7850.0
//     eos       mie-gruneisen  c0 3630.0  s 1.8  gamma 1.81
//     strength  elastic-perfectly-plastic  shear 80.0e9  yield 0.6e9
//     failure   pmin  pmin -1.5e9                  (optional; default none)
//   end
//
// '#' starts a comment; a UTF-8 byte-order mark at the start of the text is skipped.
// Every line of a block may appear at most once. Every problem is reported as a
// MaterialError naming the file, the line and the offending keyword. What is legal but
// suspicious (a yield stress above the shear modulus) is kept as a warning in
// Material::warnings, for the LAMMPS style to print: the core prints nothing.

#ifndef SPH_EXLO_MATERIAL_H
#define SPH_EXLO_MATERIAL_H

#include "sph_exlo_eos.h"
#include "sph_exlo_failure.h"
#include "sph_exlo_params.h"    // MaterialError, thrown by the readers below
#include "sph_exlo_strength.h"

#include <memory>
#include <string>
#include <vector>

namespace SPHExlo_NS {

struct Material {
  std::string name;
  std::string units;    // LAMMPS unit style the numbers are written in
  double rho0 = 0.0;
  std::unique_ptr<EquationOfState> eos;
  std::unique_ptr<StrengthModel> strength;
  std::unique_ptr<FailureModel> failure;
  // suspicious but legal parameters, each a complete message that names the file, the
  // line and the material, e.g. "iron.sphexlo:5: material Fe: strength ...: yield stress
  // 1e+11 is above the shear modulus 8e+10 ..."; empty for a sound material
  std::vector<std::string> warnings;

  // longitudinal (P-wave) speed at the reference state sqrt((K + 4G/3)/rho0)
  double reference_longitudinal_speed() const;
};

// The volume a particle stands for at the spacing dx: dx^dim, or for a ring of an
// axisymmetric body at radius ring_radius > 0, 2 pi r dx^2 (0: not a ring).
// reference_spacing is its inverse at the reference density, the spacing of a particle
// of mass m and volume m / rho0. Every style takes the spacing from here.
double particle_volume(double dx, int dim, double ring_radius = 0.0);
double reference_spacing(double mass, double rho0, int dim, double ring_radius = 0.0);

// parse the text of a material file; 'source' names it in error messages
std::vector<Material> parse_material_text(const std::string &text, const std::string &source);

// the text of a material file (MaterialError if it is a directory or cannot be read)
std::string read_material_text(const std::string &path);

// read and parse a file; a path that cannot be opened, is a directory or cannot be read
// is a MaterialError naming the path
std::vector<Material> read_material_file(const std::string &path);

}    // namespace SPHExlo_NS

#endif
