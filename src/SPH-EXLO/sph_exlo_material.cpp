/* ----------------------------------------------------------------------
   SPH-EXLO: materials and the material file reader
------------------------------------------------------------------------- */

#include "sph_exlo_material.h"

#include "sph_exlo_params.h"
#include "sph_exlo_timestep.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace SPHExlo_NS {

double Material::reference_longitudinal_speed() const
{
  return longitudinal_speed(eos->reference_sound_speed(), strength->shear_modulus(), rho0);
}

double particle_volume(double dx, int dim, double ring_radius)
{
  return ring_radius > 0.0 ? 2.0 * M_PI * ring_radius * dx * dx : std::pow(dx, dim);
}

double reference_spacing(double mass, double rho0, int dim, double ring_radius)
{
  return ring_radius > 0.0 ? std::sqrt(mass / (2.0 * M_PI * ring_radius * rho0))
                           : std::pow(mass / rho0, 1.0 / dim);
}

namespace {
  // the UTF-8 encoding of U+FEFF, which some editors write at the start of a text file
  constexpr char BYTE_ORDER_MARK[] = "\xEF\xBB\xBF";
  constexpr std::size_t BYTE_ORDER_MARK_SIZE = sizeof(BYTE_ORDER_MARK) - 1;

  // the keywords of a block line that may be given once
  constexpr int NUM_BLOCK_KEYWORDS = 5;
  const char *const BLOCK_KEYWORDS[NUM_BLOCK_KEYWORDS] = {"units", "density", "eos", "strength",
                                                          "failure"};

  // the white space of operator>> in the classic locale
  bool is_blank(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  }

  // the words of a line before its '#' comment, into 'words' (reused from line to line)
  void split_words(const std::string &line, std::vector<std::string> &words)
  {
    words.clear();
    const std::size_t n = std::min(line.find('#'), line.size());
    std::size_t i = 0;
    while (i < n) {
      while (i < n && is_blank(line[i])) i++;
      const std::size_t start = i;
      while (i < n && !is_blank(line[i])) i++;
      if (i > start) words.emplace_back(line, start, i - start);
    }
  }

  // a material block under construction, with the raw model lines kept until 'end'
  struct PendingMaterial {
    Material mat;
    int first_line = 0;
    bool has_density = false;
    struct ModelLine {
      std::vector<std::string> words;    // style and parameters of the model line
      int line = 0;
    } eos, strength, failure;
    int seen[NUM_BLOCK_KEYWORDS] = {};    // line of each block keyword, 0 = not yet given
  };

  std::string where(const std::string &source, int line)
  {
    return source + ":" + std::to_string(line) + ": ";
  }

  // build one model from its line's words (style, key, value, ...); errors are
  // reported at that line, after the "FILE:LINE: material NAME: " of prefix()
  template <class Model, class Prefix, class Make>
  std::unique_ptr<Model> build(const std::vector<std::string> &words, const char *family,
                               Prefix prefix, Make make)
  {
    const std::string style = words.empty() ? "none" : words[0];
    try {
      std::vector<std::string> args;
      if (!words.empty()) args.assign(words.begin() + 1, words.end());
      ParamList params(std::string(family) + " " + printable(style), args);
      return make(style, params);
    } catch (MaterialError &e) {
      throw MaterialError(prefix() + e.what());
    }
  }

  // Every parameter is finite, but products of them need not be: c0 = 1e200 passes every
  // bound and has an infinite c0^2, Tait's gamma = 1e30 gives an infinite pressure at
  // 1.1 rho0. Evaluate the models where a run starts (rho0 / 2 to 2 rho0, specific energy
  // 0 and c0^2) and refuse the material if anything is not finite, at the model's line.
  template <class Prefix>
  void check_reference_state(const Material &m, Prefix eos_prefix, Prefix strength_prefix)
  {
    const EquationOfState &eos = *m.eos;
    const auto me = [&]() {
      return eos_prefix() + "eos " + eos.style() + ": ";
    };
    const double c0 = eos.reference_sound_speed();
    if (!(c0 > 0.0 && std::isfinite(c0 * c0)))
      throw MaterialError(me() + "reference sound speed " + format_number(c0) +
                          " is out of range (its square is not a finite positive number)");
    if (!std::isfinite(2.0 * m.rho0))
      throw MaterialError(me() + "density " + format_number(m.rho0) + " is out of range");
    for (double eta : {0.5, 0.9, 1.0, 1.1, 2.0})
      for (double e : {0.0, c0 * c0}) {
        const double rho = eta * m.rho0;
        const double p = eos.pressure(rho, e);
        const double c2 = eos.sound_speed_sq(rho, e);
        if (!std::isfinite(p) || !(c2 > 0.0 && std::isfinite(c2)))
          throw MaterialError(me() + "a parameter is out of range: at density " +
                              format_number(rho) + " (" + format_number(eta) +
                              " rho0) and specific energy " + format_number(e) +
                              " the pressure is " + format_number(p) +
                              " and the squared sound speed " + format_number(c2));
      }
    const StrengthModel &strength = *m.strength;
    const auto sme = [&]() {
      return strength_prefix() + "strength " + strength.style() + ": ";
    };
    const double cl = m.reference_longitudinal_speed();
    if (!std::isfinite(cl))
      throw MaterialError(sme() + "shear modulus " + format_number(strength.shear_modulus()) +
                          " is out of range for density " + format_number(m.rho0) +
                          " (the longitudinal sound speed is not finite)");
    const double yield = strength.flow_stress(PlasticState());
    if (!(yield >= 0.0))
      throw MaterialError(sme() + "the initial flow stress " + format_number(yield) +
                          " is not a non-negative number");
  }

  // Plausibility from the physics, once the material is known to be finite where a run
  // starts. Impossible values (an EOS that softens under compression) are errors;
  // values outside the range of real materials are warnings that give the range and
  // its source.
  struct UnitScale {
    const char *units;
    double speed;      // one unit of speed in m/s
    double density;    // one unit of density in kg/m^3
  };
  // the coherent unit styles of LAMMPS (doc/src/Commands units); lj has no scale
  constexpr UnitScale UNIT_SCALES[] = {
      {"si", 1.0, 1.0}, {"cgs", 0.01, 1000.0}, {"micro", 1.0, 1000.0}, {"nano", 1.0, 1.0e6}};

  // largest compression a run is checked over: up to 3 rho0, or where the pressure
  // reaches 100 rho0 c0^2 (10 TPa for iron, beyond a 30 km/s impact), or the model's
  // own limit (the Hugoniot singularity of Mie-Grueneisen at s/(s-1) rho0)
  template <class Prefix>
  void check_eos_monotonic(const Material &m, Prefix eos_prefix, std::vector<std::string> &warnings)
  {
    const EquationOfState &eos = *m.eos;
    const double c0 = eos.reference_sound_speed();
    const double p_max = 100.0 * m.rho0 * c0 * c0;
    const double d = 1.0e-4 * m.rho0;
    for (int k = 0; k <= 220; k++) {
      const double eta = 0.8 + 0.01 * k;
      const double rho = eta * m.rho0;
      const double lo = eos.pressure(rho - d, 0.0), hi = eos.pressure(rho + d, 0.0);
      if (!std::isfinite(lo) || !std::isfinite(hi) || hi > p_max) break;
      if (hi >= lo) continue;    // (flat: an ideal gas at zero energy)
      const std::string text = "eos " + std::string(eos.style()) + ": the pressure does not " +
          "increase with density at " + format_number(eta) +
          " rho0 (dp/drho = " + format_number((hi - lo) / (2.0 * d)) + " at specific energy 0)";
      // a bulk modulus <= 0 under compression is mechanically unstable: no material has it;
      // in tension it is the spinodal, which a material may reach before it fails
      if (eta > 1.0)
        throw MaterialError(eos_prefix() + text +
                            ", within the compression a run can reach "
                            "(to 3 rho0 or 100 rho0 c0^2); no material softens under "
                            "compression: check the parameters");
      warnings.push_back(eos_prefix() + text + ", in the tension a run can reach (0.8 rho0)");
      return;
    }
  }

  template <class Prefix>
  void check_plausible(const Material &m, Prefix eos_prefix, Prefix strength_prefix,
                       std::vector<std::string> &warnings)
  {
    check_eos_monotonic(m, eos_prefix, warnings);
    const StrengthModel &strength = *m.strength;
    const double G = strength.shear_modulus();
    const double c0 = m.eos->reference_sound_speed();
    const double K = m.rho0 * c0 * c0;
    const auto sme = [&]() {
      return strength_prefix() + "strength " + strength.style() + ": ";
    };
    if (strength.has_deviator() && G > 0.0) {
      // K and G > 0 give -1 < nu < 1/2; negative values belong to auxetic foams only
      const double nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
      if (nu < 0.0)
        warnings.push_back(sme() +
                           "the Poisson ratio (3K - 2G) / (2 (3K + G)) = " + format_number(nu) +
                           " of the bulk modulus K = rho0 c0^2 = " + format_number(K) +
                           " and the shear modulus " + format_number(G) +
                           " is negative; isotropic solids have 0 to 0.5 (metals 0.26 to "
                           "0.35; negative only in auxetic foams and lattices: Greaves et al., "
                           "Nature Materials 10, 823, 2011): check the units of the density, "
                           "c0 and the shear modulus");
      // yield over shear modulus: a few 1e-4 for annealed pure metals (lead, aluminium,
      // copper), 1e-2 for hard steels, about 0.1 the theoretical shear strength
      const double yield = strength.flow_stress(PlasticState());
      if (std::isfinite(yield) && yield < 1.0e-5 * G)
        warnings.push_back(sme() + "the yield stress " + format_number(yield) + " is " +
                           format_number(yield / G) + " of the shear modulus " + format_number(G) +
                           "; real solids have 1e-4 (annealed pure metals) "
                           "to 1e-1 (the theoretical shear strength) (Frost and Ashby, "
                           "Deformation-Mechanism Maps, 1982, ch. 2): check its units");
    }
    for (const auto &scale : UNIT_SCALES) {
      if (m.units != scale.units) continue;
      const double rho = m.rho0 * scale.density;
      if (rho > 23000.0 || rho < 1.0)
        warnings.push_back(eos_prefix() + "density " + format_number(m.rho0) + " (" +
                           format_number(rho) +
                           " kg/m^3) is outside 1 kg/m^3 (gases at "
                           "ambient conditions) to 22 590 kg/m^3 (osmium, the densest element; "
                           "CRC Handbook of Chemistry and Physics): check its units");
      if (strength.has_deviator() && G > 0.0) {
        const double cl = m.reference_longitudinal_speed() * scale.speed;
        if (cl > 18500.0 || cl < 900.0)
          warnings.push_back(sme() + "the longitudinal sound speed sqrt((K + 4G/3) / rho0) = " +
                             format_number(cl) +
                             " m/s is outside the 0.9 to 18.5 km/s of "
                             "solids (soft polymers to diamond; Kaye and Laby, Tables of "
                             "Physical and Chemical Constants, 2.4.1): check the units of the "
                             "density, c0 and the shear modulus");
      }
    }
  }

  void finish_material(PendingMaterial &p, const std::string &source, int end_line,
                       std::unordered_map<std::string, int> &defined, std::vector<Material> &out)
  {
    // "FILE:LINE: material NAME: ", built only for a message
    const auto at = [&](int line) {
      return [&source, &p, line]() {
        return where(source, line) + "material " + printable(p.mat.name) + ": ";
      };
    };
    if (p.mat.units.empty()) throw MaterialError(at(p.first_line)() + "missing 'units' line");
    if (!p.has_density) throw MaterialError(at(p.first_line)() + "missing 'density' line");
    if (p.eos.words.empty()) throw MaterialError(at(p.first_line)() + "missing 'eos' line");
    const double rho0 = p.mat.rho0;
    p.mat.eos = build<EquationOfState>(p.eos.words, "eos", at(p.eos.line),
                                       [rho0](const std::string &style, ParamList &params) {
                                         return make_eos(style, rho0, params);
                                       });
    p.mat.strength =
        build<StrengthModel>(p.strength.words, "strength", at(p.strength.line), make_strength);
    p.mat.failure =
        build<FailureModel>(p.failure.words, "failure", at(p.failure.line), make_failure);
    check_reference_state(p.mat, at(p.eos.line), at(p.strength.line));
    check_plausible(p.mat, at(p.eos.line), at(p.strength.line), p.mat.warnings);

    // a yield stress of the order of the shear modulus is no metal, ceramic or polymer
    // (Y/G is 1e-3 to 1e-2 for metals; the theoretical shear strength is about G/10): a
    // wrong exponent or a value in other units. Legal, so a warning only.
    const StrengthModel &strength = *p.mat.strength;
    const double yield = strength.flow_stress(PlasticState());
    if (strength.has_deviator() && std::isfinite(yield) && yield > strength.shear_modulus())
      p.mat.warnings.push_back(
          at(p.strength.line)() + "strength " + strength.style() + ": yield stress " +
          format_number(yield) + " is above the shear modulus " +
          format_number(strength.shear_modulus()) + " (check the exponents and the units)");

    const auto first = defined.emplace(p.mat.name, end_line);
    if (!first.second)
      throw MaterialError(where(source, end_line) + "material " + printable(p.mat.name) +
                          " defined twice (first definition ends at line " +
                          std::to_string(first.first->second) + ")");
    out.push_back(std::move(p.mat));
  }
}    // namespace

std::vector<Material> parse_material_text(const std::string &text, const std::string &source)
{
  std::vector<Material> materials;
  std::unordered_map<std::string, int> defined;    // material name -> line of its 'end'
  const bool bom = text.compare(0, BYTE_ORDER_MARK_SIZE, BYTE_ORDER_MARK) == 0;
  std::istringstream in(bom ? text.substr(BYTE_ORDER_MARK_SIZE) : text);
  std::string line;
  int lineno = 0;
  bool inside = false;
  PendingMaterial pending;

  std::vector<std::string> words;
  while (std::getline(in, line)) {
    lineno++;
    split_words(line, words);
    if (words.empty()) continue;
    const std::string &key = words[0];

    if (!inside) {
      if (key != "material")
        throw MaterialError(where(source, lineno) + "expected 'material NAME', got '" +
                            printable(key) + "'");
      if (words.size() != 2)
        throw MaterialError(where(source, lineno) + "expected 'material NAME'");
      pending = PendingMaterial();
      pending.mat.name = words[1];
      pending.first_line = lineno;
      inside = true;
      continue;
    }

    // "FILE:LINE: material NAME: ", built only for a message
    const auto inmat = [&]() {
      return where(source, lineno) + "material " + printable(pending.mat.name) + ": ";
    };
    for (int k = 0; k < NUM_BLOCK_KEYWORDS; k++)
      if (key == BLOCK_KEYWORDS[k]) {
        if (pending.seen[k] > 0)
          throw MaterialError(inmat() + "'" + key + "' given twice (first on line " +
                              std::to_string(pending.seen[k]) + ")");
        pending.seen[k] = lineno;
      }
    if (key == "end") {
      if (words.size() != 1) throw MaterialError(inmat() + "unexpected text after 'end'");
      finish_material(pending, source, lineno, defined, materials);
      inside = false;
    } else if (key == "units") {
      if (words.size() != 2) throw MaterialError(inmat() + "expected 'units STYLE'");
      pending.mat.units = words[1];
    } else if (key == "density") {
      if (words.size() != 2) throw MaterialError(inmat() + "expected 'density VALUE'");
      pending.mat.rho0 = parse_number(words[1], inmat() + "density");
      require_positive(pending.mat.rho0, inmat() + "density");
      pending.has_density = true;
    } else if (key == "eos" || key == "strength" || key == "failure") {
      if (words.size() < 2)
        throw MaterialError(inmat() + "expected '" + key + " STYLE key value ...'");
      auto &model = key == "eos" ? pending.eos
          : key == "strength"    ? pending.strength
                                 : pending.failure;
      model.words.assign(words.begin() + 1, words.end());
      model.line = lineno;
    } else if (key == "material") {
      throw MaterialError(inmat() + "missing 'end' before the next 'material'");
    } else {
      throw MaterialError(inmat() + "unknown keyword '" + printable(key) + "'");
    }
  }
  if (inside)
    throw MaterialError(where(source, pending.first_line) + "material " +
                        printable(pending.mat.name) + ": missing 'end'");
  if (materials.empty()) throw MaterialError(source + ": no material defined");
  return materials;
}

std::string read_material_text(const std::string &path)
{
  // an ifstream opens a directory without complaint and then reads nothing, which
  // would be reported as a file without materials
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw MaterialError("material file " + path + " is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MaterialError("cannot open material file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw MaterialError("cannot read material file " + path);
  return buffer.str();
}

std::vector<Material> read_material_file(const std::string &path)
{
  return parse_material_text(read_material_text(path), path);
}

}    // namespace SPHExlo_NS
