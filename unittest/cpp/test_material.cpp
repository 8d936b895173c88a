// Unit tests for the material file reader (sph_exlo_material.h)

#include "sph_exlo_material.h"
#include "sph_exlo_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

using namespace SPHExlo_NS;

#ifndef SPHEXLO_SOURCE_DIR
#define SPHEXLO_SOURCE_DIR "/work/main"
#endif

namespace {

const char *const SOURCE = "test.sphexlo";

// join lines with '\n' so that line numbers in the tests are the list positions (from 1)
std::string lines(std::initializer_list<std::string> list)
{
  std::string text;
  for (const auto &l : list) text += l + "\n";
  return text;
}

// a complete, valid ArmcoIron block (5 lines)
const std::vector<std::string> ARMCO = {
    "material ArmcoIron",
    "  units     si",
    "  density   7850.0",
    "  eos       mie-gruneisen  c0 3630.0  s 1.8  gamma 1.81",
    "  strength  elastic-perfectly-plastic  shear 80.0e9  yield 0.6e9",
    "end",
};

// assert that parsing 'text' throws a MaterialError containing "test.sphexlo:LINE:" and
// every fragment
testing::AssertionResult parse_fails(const std::string &text, int line,
                                     const std::vector<std::string> &fragments)
{
  std::string msg;
  try {
    parse_material_text(text, SOURCE);
    return testing::AssertionFailure() << "no MaterialError for:\n" << text;
  } catch (const MaterialError &e) {
    msg = e.what();
  } catch (const std::exception &e) {
    return testing::AssertionFailure() << "wrong exception type: " << e.what();
  }
  std::vector<std::string> wanted = fragments;
  if (line > 0)
    wanted.insert(wanted.begin(), std::string(SOURCE) + ":" + std::to_string(line) + ":");
  for (const auto &frag : wanted)
    if (msg.find(frag) == std::string::npos)
      return testing::AssertionFailure() << "'" << frag << "' not in message: " << msg;
  return testing::AssertionSuccess() << msg;
}

}    // namespace

TEST(MaterialFile, ValidTwoMaterials)
{
  const std::string text = lines({
      "# two materials",                                                     // 1
      "",                                                                    // 2
      "material ArmcoIron   # the paper's iron",                             // 3
      "  units     si",                                                      // 4
      "  density   7850.0",                                                  // 5
      "  eos       mie-gruneisen  c0 3630.0  s 1.8  gamma 1.81",             // 6
      "  strength  elastic-perfectly-plastic  shear 80.0e9  yield 0.6e9",    // 7
      "end",                                                                 // 8
      "material Water",                                                      // 9
      "\tunits real",                                                        // 10
      "  density 1000   # kg/m^3",                                           // 11
      "  eos linear c0 1480",                                                // 12
      "end",                                                                 // 13
  });
  const auto mats = parse_material_text(text, SOURCE);
  ASSERT_EQ(mats.size(), 2u);

  const Material &fe = mats[0];
  EXPECT_EQ(fe.name, "ArmcoIron");
  EXPECT_EQ(fe.units, "si");
  EXPECT_DOUBLE_EQ(fe.rho0, 7850.0);
  ASSERT_NE(fe.eos, nullptr);
  ASSERT_NE(fe.strength, nullptr);
  EXPECT_STREQ(fe.eos->style(), "mie-gruneisen");
  EXPECT_DOUBLE_EQ(fe.eos->reference_density(), 7850.0);
  EXPECT_DOUBLE_EQ(fe.eos->reference_sound_speed(), 3630.0);
  EXPECT_STREQ(fe.strength->style(), "elastic-perfectly-plastic");
  EXPECT_DOUBLE_EQ(fe.strength->shear_modulus(), 80.0e9);
  // c_L = sqrt(c0^2 + 4 G / (3 rho0)) = sqrt(13176900 + 13588110.4) = 5173.491 m/s
  const double cl = std::sqrt(3630.0 * 3630.0 + 4.0 * 80.0e9 / (3.0 * 7850.0));
  EXPECT_NEAR(fe.reference_longitudinal_speed(), cl, 1.0e-12 * cl);
  EXPECT_NEAR(fe.reference_longitudinal_speed(), 5173.49, 0.01);

  const Material &w = mats[1];
  EXPECT_EQ(w.name, "Water");
  EXPECT_EQ(w.units, "real");
  EXPECT_DOUBLE_EQ(w.rho0, 1000.0);
  EXPECT_STREQ(w.eos->style(), "linear");
  // no strength line: hydrodynamic
  ASSERT_NE(w.strength, nullptr);
  EXPECT_STREQ(w.strength->style(), "none");
  EXPECT_FALSE(w.strength->has_deviator());
  EXPECT_DOUBLE_EQ(w.reference_longitudinal_speed(), 1480.0);
}

TEST(MaterialFile, ShippedIronFile)
{
  const auto mats = read_material_file(SPHEXLO_SOURCE_DIR "/potentials/iron.sphexlo");
  const Material *armco = nullptr;
  for (const auto &m : mats)
    if (m.name == "ArmcoIron") armco = &m;
  ASSERT_NE(armco, nullptr);
  EXPECT_EQ(armco->units, "si");
  EXPECT_DOUBLE_EQ(armco->rho0, 7850.0);
  EXPECT_STREQ(armco->eos->style(), "mie-gruneisen");
  EXPECT_DOUBLE_EQ(armco->eos->reference_sound_speed(), 3630.0);
  ASSERT_STREQ(armco->strength->style(), "elastic-perfectly-plastic");
  const auto *epp = dynamic_cast<const ElasticPerfectlyPlastic *>(armco->strength.get());
  ASSERT_NE(epp, nullptr);
  EXPECT_DOUBLE_EQ(epp->yield_stress(), 0.6e9);
  EXPECT_DOUBLE_EQ(epp->shear_modulus(), 80.0e9);
  EXPECT_NEAR(armco->reference_longitudinal_speed(), 5173.49, 0.01);
  // the elastic and hydrodynamic variants (looked up by name: the file may grow)
  for (const auto &m : mats) {
    if (m.name == "ArmcoIronElastic") { EXPECT_STREQ(m.strength->style(), "elastic"); }
    if (m.name == "ArmcoIronHydro") { EXPECT_STREQ(m.strength->style(), "none"); }
  }
}

TEST(MaterialFile, NonexistentFile)
{
  const std::string path = "/nonexistent/dir/missing.sphexlo";
  try {
    read_material_file(path);
    FAIL() << "no MaterialError";
  } catch (const MaterialError &e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MaterialFile, DirectoryIsNotAFile)
{
  // an ifstream opens a directory and reads nothing: this was "no material defined"
  const std::string path = SPHEXLO_SOURCE_DIR "/potentials";
  try {
    read_material_file(path);
    FAIL() << "no MaterialError";
  } catch (const MaterialError &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("no material"), std::string::npos) << msg;
  }
}

TEST(MaterialFile, ByteOrderMarkIsSkipped)
{
  const std::string bom = "\xEF\xBB\xBF";
  std::string text;
  for (const auto &s : ARMCO) text += s + "\n";
  const auto mats = parse_material_text(bom + text, SOURCE);
  ASSERT_EQ(mats.size(), 1u);
  EXPECT_EQ(mats[0].name, "ArmcoIron");
  // a comment first, and Windows line ends, as a Windows editor would save it
  std::string crlf = bom + "# iron\r\n";
  for (const auto &s : ARMCO) crlf += s + "\r\n";
  EXPECT_EQ(parse_material_text(crlf, SOURCE).size(), 1u);
  // line numbers are not shifted by the mark
  EXPECT_TRUE(parse_fails(bom + lines({"material A", "  units si", "  densty 1", "end"}), 3,
                          {"unknown keyword 'densty'"}));
  // the same through a file
  const std::string path = testing::TempDir() + "sphexlo_bom.sphexlo";
  {
    std::ofstream out(path, std::ios::binary);
    out << bom << text;
  }
  EXPECT_EQ(read_material_file(path).size(), 1u);
  std::remove(path.c_str());
}

TEST(MaterialFileErrors, InvisibleCharactersAreShown)
{
  // a byte-order mark anywhere but at the start (e.g. two files concatenated) is not
  // skipped, but the message shows it instead of an invisible character
  EXPECT_TRUE(parse_fails(lines({"# a", "\xEF\xBB\xBFmaterial A", "end"}), 2,
                          {"got '\\xef\\xbb\\xbfmaterial'"}));
  // a non-breaking space glues two words together
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si",
                                 "  density\xC2\xA0"
                                 "7850",
                                 "end"}),
                          3, {"unknown keyword 'density\\xc2\\xa07850'"}));
  // control characters, a NUL among them, do not cut or garble the message
  const std::string nul(1, '\0');
  EXPECT_TRUE(parse_fails("material A\n  units si\n  dens" + nul + "ty 1\nend\n", 3,
                          {"unknown keyword 'dens\\x00ty'"}));
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 7\x01", "end"}), 3,
                          {"density", "'7\\x01'"}));
  // a very long word is cut
  const std::string longword(5000, 'x');
  std::string msg;
  try {
    parse_material_text(lines({"material A", "  " + longword, "end"}), SOURCE);
  } catch (const MaterialError &e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("(5000 characters)"), std::string::npos) << msg;
  EXPECT_LT(msg.size(), 200u) << msg;
}

TEST(MaterialFileErrors, RepeatedLineInBlock)
{
  // every line of a block may be given once: the second one is an error that names
  // both lines, never silently the last one
  const std::vector<std::string> repeats = {
      "  units metal",
      "  density 1000.0",
      "  eos linear c0 1480",
      "  strength elastic shear 1e9",
      "  failure pmin pmin -1e9",
  };
  const std::vector<std::string> keys = {"units", "density", "eos", "strength", "failure"};
  for (std::size_t k = 0; k < repeats.size(); k++) {
    std::vector<std::string> l = ARMCO;    // units on line 2, density 3, eos 4, strength 5
    l.insert(l.end() - 1, "  failure pmin pmin -2e9");    // line 6
    l.insert(l.end() - 1, repeats[k]);                    // line 7
    std::string text;
    for (const auto &s : l) text += s + "\n";
    const int first = static_cast<int>(k) + 2;
    EXPECT_TRUE(parse_fails(text, 7,
                            {"material ArmcoIron", "'" + keys[k] + "' given twice",
                             "(first on line " + std::to_string(first) + ")"}));
  }
}

TEST(MaterialFile, YieldAboveShearModulusWarns)
{
  // the yield stress given in Pa and the shear modulus in GPa-like exponents: legal,
  // but no real material; a warning that names the file, the line and both values
  const auto mats = parse_material_text(
      lines({"material Soft", "  units si", "  density 7850", "  eos linear c0 3630",
             "  strength elastic-perfectly-plastic shear 80e6 yield 0.6e9", "end"}),
      SOURCE);
  ASSERT_EQ(mats.size(), 1u);
  ASSERT_EQ(mats[0].warnings.size(), 1u);
  const std::string &w = mats[0].warnings[0];
  for (const std::string frag : {"test.sphexlo:5:", "material Soft", "elastic-perfectly-plastic",
                                 "yield stress 6e+08", "above the shear modulus 8e+07"})
    EXPECT_NE(w.find(frag), std::string::npos) << "'" << frag << "' not in " << w;
  // Johnson-Cook: its initial flow stress A
  const auto jc = parse_material_text(
      lines({"material JC", "  units si", "  density 7850", "  eos linear c0 3630",
             "  strength johnson-cook shear 1e8 A 175e6 B 380e6 n 0.32 C 0.06 m 0.55 "
             "tmelt 1811 cv 449",
             "end"}),
      SOURCE);
  ASSERT_EQ(jc[0].warnings.size(), 1u);
  EXPECT_NE(jc[0].warnings[0].find("yield stress 1.75e+08"), std::string::npos)
      << jc[0].warnings[0];
  // at or below the shear modulus, elastic and hydrodynamic: no warning
  std::string ok;
  for (const auto &s : ARMCO) ok += s + "\n";
  EXPECT_TRUE(parse_material_text(ok, SOURCE)[0].warnings.empty());
  const auto equal = parse_material_text(
      lines({"material Eq", "  units si", "  density 7850", "  eos linear c0 3630",
             "  strength elastic-perfectly-plastic shear 80e9 yield 80e9", "end"}),
      SOURCE);
  EXPECT_TRUE(equal[0].warnings.empty());
}

TEST(MaterialFile, PlausibilityFromThePhysics)
{
  // a pressure that falls under compression (Mie-Grueneisen with s 0 and Gamma 5 turns
  // over at 1.26 rho0) is impossible: an error at the eos line
  EXPECT_TRUE(
      parse_fails(lines({"material Soft", "  units si", "  density 7850",
                         "  eos mie-gruneisen c0 3630 s 0 gamma 5",
                         "  strength elastic-perfectly-plastic shear 80e9 yield 0.6e9", "end"}),
                  4, {"the pressure does not increase with density at 1.26 rho0"}));
  // iron in g/cm^3 in an si file: Poisson ratio -0.99 and c_L 117 km/s, warnings
  const auto gcc = parse_material_text(
      lines({"material Gcc", "  units si", "  density 7.85",
             "  eos mie-gruneisen c0 3630 s 1.8 gamma 1.81",
             "  strength elastic-perfectly-plastic shear 80e9 yield 0.6e9", "end"}),
      SOURCE);
  ASSERT_EQ(gcc[0].warnings.size(), 2u);
  EXPECT_NE(gcc[0].warnings[0].find("Poisson ratio"), std::string::npos) << gcc[0].warnings[0];
  EXPECT_NE(gcc[0].warnings[1].find("116625 m/s"), std::string::npos) << gcc[0].warnings[1];
  // the same in cgs is iron: no warning
  const auto cgs = parse_material_text(
      lines({"material Cgs", "  units cgs", "  density 7.85",
             "  eos mie-gruneisen c0 3.63e5 s 1.8 gamma 1.81",
             "  strength elastic-perfectly-plastic shear 80e10 yield 0.6e10", "end"}),
      SOURCE);
  EXPECT_TRUE(cgs[0].warnings.empty()) << cgs[0].warnings.front();
  // a yield stress of 0.6 (Pa)
  const auto soft = parse_material_text(
      lines({"material Pa", "  units si", "  density 7850",
             "  eos mie-gruneisen c0 3630 s 1.8 gamma 1.81",
             "  strength elastic-perfectly-plastic shear 80e9 yield 0.6", "end"}),
      SOURCE);
  ASSERT_EQ(soft[0].warnings.size(), 1u);
  EXPECT_NE(soft[0].warnings[0].find("yield stress 0.6 is 7.5e-12 of the shear modulus"),
            std::string::npos)
      << soft[0].warnings[0];
}

TEST(MaterialFile, ShippedFilesHaveNoWarnings)
{
  for (const char *file : {"aluminium", "copper", "gas", "iron", "rubber", "water"}) {
    const std::string path = std::string(SPHEXLO_SOURCE_DIR "/potentials/") + file + ".sphexlo";
    for (const auto &m : read_material_file(path))
      EXPECT_TRUE(m.warnings.empty()) << path << ": " << m.warnings.front();
  }
}

TEST(MaterialFile, ManyMaterialsParse)
{
  // 50,000 materials, each name checked against the others; the duplicate-name check
  // was quadratic (48,310 materials took 12 s): its time is measured by
  // bench/material_parse_speed.py, which times this parse through pair_coeff
  const int n = 50000;
  std::string text;
  text.reserve(static_cast<std::size_t>(n) * 110);
  for (int i = 0; i < n; i++)
    text += "material M" + std::to_string(i) +
        "\n  units si\n  density 7850\n  eos linear c0 3630\n"
        "  strength elastic shear 80e9\nend\n";
  const auto mats = parse_material_text(text, SOURCE);
  ASSERT_EQ(mats.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(mats.back().name, "M49999");
  // a duplicate at the very end is still found, with the line of the first definition
  text += lines({"material M7", "  units si", "  density 1", "  eos linear c0 1", "end"});
  EXPECT_TRUE(parse_fails(text, 6 * n + 5, {"material M7 defined twice", "at line 48)"}));
}

TEST(MaterialFileErrors, ParametersWhoseProductsOverflow)
{
  // found by the fuzz test: each number is finite, but the model is not. Refused at the
  // model's line instead of giving infinite or NaN pressures in the first step
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1000", "  eos linear c0 1e200", "end"}), 4,
      {"material A: eos linear: reference sound speed 1e+200", "is out of range"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1000", "  eos tait c0 1480 gamma 1e30", "end"}),
      4, {"eos tait: a parameter is out of range", "(1.1 rho0)", "inf"}));
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1000",
                                 "  eos ideal-gas gamma 1.4 c0 1e154", "end"}),
                          4, {"eos ideal-gas: a parameter is out of range"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1e308", "  eos linear c0 1", "end"}), 4,
      {"eos linear: density 1e+308 is out of range"}));
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1e-300",
                                 "  eos linear c0 1", "  strength elastic shear 1e10", "end"}),
                          5,
                          {"strength elastic: shear modulus 1e+10 is out of range for density "
                           "1e-300"}));
}

TEST(MaterialFileErrors, MissingEnd)
{
  // at end of file: reported at the unterminated block's 'material' line
  EXPECT_TRUE(
      parse_fails(lines({"", "material A", "  units si", "  density 1", "  eos linear c0 1"}), 2,
                  {"material A", "missing 'end'"}));
  // before the next block: reported at the second 'material' line
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1", "  eos linear c0 1",
                                 "material B", "  units si", "end"}),
                          5, {"material A", "missing 'end'"}));
}

TEST(MaterialFileErrors, UnknownKeywordInBlock)
{
  EXPECT_TRUE(
      parse_fails(lines({"material A", "  units si", "  densty 1", "  eos linear c0 1", "end"}), 3,
                  {"unknown keyword 'densty'"}));
}

TEST(MaterialFileErrors, MissingUnits)
{
  EXPECT_TRUE(parse_fails(lines({"# c", "material A", "  density 1", "  eos linear c0 1", "end"}),
                          2, {"material A", "missing 'units'"}));
}

TEST(MaterialFileErrors, MissingDensity)
{
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  eos linear c0 1", "end"}), 1,
                          {"material A", "missing 'density'"}));
}

TEST(MaterialFileErrors, MissingEos)
{
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1", "  strength elastic shear 1", "end"}), 1,
      {"material A", "missing 'eos'"}));
}

TEST(MaterialFileErrors, BadDensity)
{
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density -7850", "  eos linear c0 1", "end"}), 3,
      {"density", "positive"}));
  EXPECT_TRUE(
      parse_fails(lines({"material A", "  units si", "  density 0", "  eos linear c0 1", "end"}), 3,
                  {"density", "positive"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density heavy", "  eos linear c0 1", "end"}), 3,
      {"density", "'heavy'"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 7850kg", "  eos linear c0 1", "end"}), 3,
      {"density", "'7850kg'"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 7850 8000", "  eos linear c0 1", "end"}), 3,
      {"density"}));
}

TEST(MaterialFileErrors, DuplicateMaterial)
{
  std::vector<std::string> l = ARMCO;
  l.insert(l.end(), ARMCO.begin(), ARMCO.end());    // lines 7-12 repeat the block
  std::string text;
  for (const auto &s : l) text += s + "\n";
  // reported at the 'end' of the second definition
  EXPECT_TRUE(parse_fails(text, 12, {"ArmcoIron", "defined twice", "ends at line 6)"}));
}

TEST(MaterialFileErrors, UnknownEosStyle)
{
  EXPECT_TRUE(
      parse_fails(lines({"material A", "  units si", "  density 1", "  eos jwl a 1", "end"}), 4,
                  {"material A", "unknown eos style 'jwl'"}));
}

TEST(MaterialFileErrors, UnknownStrengthStyle)
{
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1", "  eos linear c0 1",
                                 "  strength zerilli-armstrong A 1", "end"}),
                          5, {"material A", "unknown strength style 'zerilli-armstrong'"}));
}

TEST(MaterialFileErrors, EosKeyWithoutValue)
{
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1",
                                 "  eos mie-gruneisen c0 3630 s 1.8 gamma", "end"}),
                          4, {"keyword 'gamma' has no value"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1",
             "  eos mie-gruneisen c0 3630 s 1.8 gamma 1.81", "  strength elastic shear", "end"}),
      5, {"keyword 'shear' has no value"}));
}

TEST(MaterialFileErrors, EosParameterErrors)
{
  // duplicate key
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1",
                                 "  eos mie-gruneisen c0 3630 s 1.8 c0 4000 gamma 1.81", "end"}),
                          4, {"keyword 'c0' given twice"}));
  // unknown key
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1", "  eos linear c0 3630 gamma 2", "end"}), 4,
      {"unknown keyword 'gamma'"}));
  // missing key
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1",
                                 "  eos mie-gruneisen c0 3630 gamma 2", "end"}),
                          4, {"missing required keyword 's'"}));
  // non-numeric and negative values
  EXPECT_TRUE(
      parse_fails(lines({"material A", "  units si", "  density 1", "  eos linear c0 fast", "end"}),
                  4, {"c0", "'fast'"}));
  EXPECT_TRUE(
      parse_fails(lines({"material A", "  units si", "  density 1", "  eos linear c0 -3", "end"}),
                  4, {"c0", "positive"}));
  // strength keys are checked the same way, at the strength line
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1", "  eos linear c0 1", "",
                                 "  strength elastic-perfectly-plastic shear 1e9", "end"}),
                          6, {"missing required keyword 'yield'"}));
}

TEST(MaterialFileErrors, TextBeforeMaterial)
{
  EXPECT_TRUE(parse_fails(lines({"# header", "units si", "material A", "end"}), 2,
                          {"expected 'material NAME'", "'units'"}));
  EXPECT_TRUE(
      parse_fails(lines({"material", "  units si", "end"}), 1, {"expected 'material NAME'"}));
  EXPECT_TRUE(
      parse_fails(lines({"material A B", "  units si", "end"}), 1, {"expected 'material NAME'"}));
  // stray text after a complete block
  std::vector<std::string> l = ARMCO;
  l.push_back("density 7850");
  std::string text;
  for (const auto &s : l) text += s + "\n";
  EXPECT_TRUE(parse_fails(text, 7, {"'density'"}));
}

TEST(MaterialFileErrors, EndWithTrailingText)
{
  std::vector<std::string> l = ARMCO;
  l.back() = "end ArmcoIron";
  std::string text;
  for (const auto &s : l) text += s + "\n";
  EXPECT_TRUE(parse_fails(text, 6, {"unexpected text after 'end'"}));
  // a comment after 'end' is fine
  l.back() = "end   # ArmcoIron";
  text.clear();
  for (const auto &s : l) text += s + "\n";
  EXPECT_EQ(parse_material_text(text, SOURCE).size(), 1u);
}

TEST(MaterialFileErrors, EmptyFile)
{
  EXPECT_TRUE(parse_fails("", 0, {"test.sphexlo", "no material"}));
  EXPECT_TRUE(parse_fails(lines({"# only comments", "", "   ", "# nothing else"}), 0,
                          {"test.sphexlo", "no material"}));
}

TEST(MaterialFileErrors, MalformedLines)
{
  EXPECT_TRUE(parse_fails(lines({"material A", "  units", "end"}), 2, {"'units STYLE'"}));
  EXPECT_TRUE(parse_fails(lines({"material A", "  units si", "  density 1", "  eos", "end"}), 4,
                          {"'eos STYLE"}));
  EXPECT_TRUE(parse_fails(
      lines({"material A", "  units si", "  density 1", "  eos linear c0 1", "  strength", "end"}),
      5, {"'strength STYLE"}));
}

TEST(ParamList, NumbersAndKeys)
{
  EXPECT_DOUBLE_EQ(parse_number("7850.0", "density"), 7850.0);
  EXPECT_DOUBLE_EQ(parse_number("-1.5e-3", "x"), -1.5e-3);
  EXPECT_THROW(parse_number("", "x"), MaterialError);
  EXPECT_THROW(parse_number("1.0.0", "x"), MaterialError);
  EXPECT_THROW(parse_number("inf", "x"), MaterialError);
  EXPECT_THROW(parse_number("1e400", "x"), MaterialError);
  // decimal notation only: no hexadecimal floats, no words strtod would accept
  EXPECT_DOUBLE_EQ(parse_number("+5", "x"), 5.0);
  EXPECT_DOUBLE_EQ(parse_number(".5", "x"), 0.5);
  EXPECT_DOUBLE_EQ(parse_number("5.", "x"), 5.0);
  EXPECT_DOUBLE_EQ(parse_number("1E3", "x"), 1000.0);
  EXPECT_DOUBLE_EQ(parse_number("-0", "x"), 0.0);
  for (const char *bad : {"0x10", "0x1p3", "nan", "-inf", "infinity", "1e", "1e+", ".", "-", "+-1",
                          "1 ", "e5", "1,5", "1e-400"})
    EXPECT_THROW(parse_number(bad, "x"), MaterialError) << bad;
  // underflow and overflow are out of range, not "not a number"
  try {
    parse_number("1e-400", "density");
    FAIL();
  } catch (const MaterialError &e) {
    EXPECT_NE(std::string(e.what()).find("density: number out of range, got '1e-400'"),
              std::string::npos)
        << e.what();
  }
  // values in messages keep their magnitude (std::to_string wrote 0.000000)
  try {
    require_positive(-1.0e-300, "density");
    FAIL();
  } catch (const MaterialError &e) {
    EXPECT_NE(std::string(e.what()).find("got -1e-300"), std::string::npos) << e.what();
  }

  ParamList p("eos test", {"a", "1", "b", "2"});
  EXPECT_EQ(p.owner(), "eos test");
  EXPECT_DOUBLE_EQ(p.require("a"), 1.0);
  EXPECT_DOUBLE_EQ(p.optional("c", 42.0), 42.0);
  EXPECT_THROW(p.finish(), MaterialError);    // 'b' not used yet
  EXPECT_DOUBLE_EQ(p.optional("b", 0.0), 2.0);
  EXPECT_NO_THROW(p.finish());
  EXPECT_THROW(p.require("c"), MaterialError);
}

// the volume of a particle at its spacing and the spacing of a particle of given mass
// at the reference density, Cartesian and as a ring about the axis
TEST(Material, ParticleVolumeAndReferenceSpacing)
{
  const double rho0 = 7850.0, dx = 1.0e-3;
  EXPECT_DOUBLE_EQ(particle_volume(dx, 3), 1.0e-9);
  EXPECT_DOUBLE_EQ(particle_volume(dx, 2), 1.0e-6);
  // a ring of radius r and cross-section dx^2 holds 2 pi r dx^2
  EXPECT_DOUBLE_EQ(particle_volume(dx, 2, 4.0e-3), 2.0 * M_PI * 4.0e-3 * 1.0e-6);
  for (int dim : {2, 3}) {
    const double m = rho0 * particle_volume(dx, dim);
    EXPECT_NEAR(reference_spacing(m, rho0, dim), dx, 1e-15);
  }
  const double ring_mass = rho0 * particle_volume(dx, 2, 4.0e-3);
  EXPECT_NEAR(reference_spacing(ring_mass, rho0, 2, 4.0e-3), dx, 1e-15);
}
