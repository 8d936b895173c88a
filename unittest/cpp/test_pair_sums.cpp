// Unit tests of the table of summed fields (sph_exlo_pair_sums.h): the layouts it gives,
// the term sets found at compile time, and what one pair adds to each side, against the
// closed-form terms written out by hand

#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_pair_sums.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace SPHExlo_NS;

namespace {

// a pair's rates with distinct values in every member
PairRates some_rates()
{
  PairRates r{};
  const double g[3] = {0.3, -0.7, 1.1}, dv[3] = {2.0, -5.0, 3.5}, acc[3] = {11.0, -13.0, 17.0};
  for (int k = 0; k < 3; k++) {
    r.g[k] = g[k];
    r.dv[k] = dv[k];
    r.acc[k] = acc[k];
  }
  r.vdotg = 0.25;
  r.ework = -0.125;
  r.pi = 0.5;
  r.compression = 0.75;
  r.wx = 0.0625;
  r.hoop = -1.5;
  return r;
}

// storage for every field of two atoms
struct TwoAtoms {
  std::vector<double> storage[2];
  AtomSums sums[2];
  TwoAtoms()
  {
    for (int a = 0; a < 2; a++) {
      storage[a].assign(sum_layout(false, 0xff).width + 1, 0.0);
      int offset = 0;
      for (int f = 0; f < SUM_FIELDS; f++) {
        sums[a].at[f] = storage[a].data() + offset;
        offset += SUM_TABLE[f].width;
      }
    }
  }
  const double *at(int a, int f) const { return sums[a].at[f]; }
};

}    // namespace

TEST(PairSums, LayoutOfTheVectorLoopRecords)
{
  // force, drho, de, count, mu always; then the velocity gradient, XSPH and the moment
  // matrix when their terms are on
  const SumLayout plain = sum_layout(false, 0);
  EXPECT_EQ(plain.offset[SUM_FORCE], 0);
  EXPECT_EQ(plain.offset[SUM_DRHO], 3);
  EXPECT_EQ(plain.offset[SUM_DE], 4);
  EXPECT_EQ(plain.offset[SUM_COUNT], 5);
  EXPECT_EQ(plain.offset[SUM_MU], 6);
  EXPECT_EQ(plain.offset[SUM_VGRAD], -1);
  EXPECT_EQ(plain.offset[SUM_HOOP], -1);
  EXPECT_EQ(plain.width, 7);
  EXPECT_EQ(plain.reverse, 4);    // the force goes back through LAMMPS

  const SumLayout full = sum_layout(false, TERM_STRENGTH | TERM_XSPH | TERM_CORRECTION);
  EXPECT_EQ(full.offset[SUM_VGRAD], 7);
  EXPECT_EQ(full.offset[SUM_XSPH], 16);
  EXPECT_EQ(full.offset[SUM_KMAT], 19);
  EXPECT_EQ(full.width, 28);
  EXPECT_EQ(full.reverse, 25);
  EXPECT_EQ(max_reverse_width(), 26);

  // rz: no continuity sum (the density rate is -rho tr L), no moment matrix, the hoop sum
  const SumLayout rz = sum_layout(true, TERM_STRENGTH | TERM_CORRECTION);
  EXPECT_EQ(rz.offset[SUM_DRHO], -1);
  EXPECT_EQ(rz.offset[SUM_KMAT], -1);
  EXPECT_GE(rz.offset[SUM_HOOP], 0);
  EXPECT_EQ(rz.width, 3 + 1 + 1 + 1 + 9 + 1);
}

TEST(PairSums, TermSetsOfEveryAcceptedRun)
{
  // the twenty sets of the uncorrected, corrected, conservative and average runs, each
  // with and without artificial stress and XSPH
  std::vector<int> found(TERM_SETS.set, TERM_SETS.set + TERM_SETS.count);
  std::sort(found.begin(), found.end());
  const std::vector<int> expected = {0,  1,  2,  3,  4,  5,  6,  7,  10, 11,
                                     14, 15, 18, 19, 22, 23, 66, 67, 70, 71};
  EXPECT_EQ(found, expected);
  for (int terms : found) {
    // a correction and the average form sum the velocity gradient; the average form
    // takes no correction; the per-pair form is the mirrors' own
    if (terms & (TERM_CORRECTION | TERM_KGRAD | TERM_AVERAGE)) {
      EXPECT_TRUE(terms & TERM_STRENGTH);
    }
    if (terms & TERM_AVERAGE) { EXPECT_FALSE(terms & (TERM_CORRECTION | TERM_KGRAD)); }
    EXPECT_FALSE(terms & TERM_PAIRWISE);
  }
  const TermOptions refused{false, true, false, true, TERMS_MOMENT};
  EXPECT_FALSE(term_options_allowed(refused));
}

TEST(PairSums, OnePairAddsTheClosedFormTermsToBothSides)
{
  constexpr int TERMS = TERM_STRENGTH | TERM_XSPH | TERM_CORRECTION;
  const PairRates r = some_rates();
  const double del[3] = {-0.4, 0.9, 0.2};
  const double mi = 2.0, mj = 3.0, lwi = 0.5, lwj = 0.25;
  TwoAtoms atoms;
  double fi[3];
  PairAccumulator<Cartesian, TERMS> acc(mi, lwi, 0.1);
  acc.add(atoms.sums[1], true, mj, lwj, del, r, fi);
  acc.finish(atoms.sums[0]);

  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(fi[k], mi * mj * r.acc[k]);
    EXPECT_DOUBLE_EQ(atoms.at(0, SUM_FORCE)[k], mi * mj * r.acc[k]);
    EXPECT_DOUBLE_EQ(atoms.at(1, SUM_FORCE)[k], -mi * mj * r.acc[k]);
    EXPECT_DOUBLE_EQ(atoms.at(0, SUM_XSPH)[k], -mj * r.wx * r.dv[k]);
    EXPECT_DOUBLE_EQ(atoms.at(1, SUM_XSPH)[k], mi * r.wx * r.dv[k]);
  }
  EXPECT_DOUBLE_EQ(*atoms.at(0, SUM_DRHO), mj * r.vdotg);
  EXPECT_DOUBLE_EQ(*atoms.at(1, SUM_DRHO), mi * r.vdotg);
  EXPECT_DOUBLE_EQ(*atoms.at(0, SUM_DE), mj * r.ework);
  EXPECT_DOUBLE_EQ(*atoms.at(1, SUM_DE), mi * r.ework);
  EXPECT_EQ(*atoms.at(0, SUM_COUNT), 1.0);
  EXPECT_EQ(*atoms.at(1, SUM_COUNT), 1.0);
  EXPECT_EQ(*atoms.at(0, SUM_MU), r.compression);    // the larger of 0.1 and 0.75
  EXPECT_EQ(*atoms.at(1, SUM_MU), r.compression);
  for (int p = 0; p < 3; p++)
    for (int q = 0; q < 3; q++) {
      // both sides: w (v_other - v_self) x grad_self W, w (x_other - x_self) x grad_self W
      EXPECT_DOUBLE_EQ(atoms.at(0, SUM_VGRAD)[3 * p + q], -lwj * r.dv[p] * r.g[q]);
      EXPECT_DOUBLE_EQ(atoms.at(1, SUM_VGRAD)[3 * p + q], -lwi * r.dv[p] * r.g[q]);
      EXPECT_DOUBLE_EQ(atoms.at(0, SUM_KMAT)[3 * p + q], -mj * del[p] * r.g[q]);
      EXPECT_DOUBLE_EQ(atoms.at(1, SUM_KMAT)[3 * p + q], -mi * del[p] * r.g[q]);
    }
  EXPECT_EQ(*atoms.at(0, SUM_HOOP), 0.0);    // Cartesian: no hoop sum
}

TEST(PairSums, ThePairWithAnImageAddsToOneSide)
{
  constexpr int TERMS = TERM_STRENGTH;
  const PairRates r = some_rates();
  const double del[3] = {0.1, 0.2, 0.3};
  TwoAtoms atoms;
  double fi[3];
  PairAccumulator<Cartesian, TERMS> acc(2.0, 2.0, 0.0);
  acc.add(atoms.sums[1], false, 3.0, 3.0, del, r, fi);    // to_j false: a LAMMPS ghost, newton off
  acc.add_to_i(3.0, 3.0, del, r, fi);
  acc.finish(atoms.sums[0]);
  for (int f = 0; f < SUM_FIELDS; f++)
    for (int k = 0; k < SUM_TABLE[f].width; k++)
      EXPECT_EQ(atoms.at(1, f)[k], 0.0) << SUM_TABLE[f].name;
  EXPECT_EQ(*atoms.at(0, SUM_COUNT), 2.0);
  EXPECT_DOUBLE_EQ(atoms.at(0, SUM_FORCE)[2], 2.0 * 2.0 * 3.0 * r.acc[2]);
  EXPECT_EQ(atoms.at(0, SUM_XSPH)[0], 0.0);    // XSPH off
}

TEST(PairSums, AxisymmetricPairsSumInTheMeridianPlane)
{
  constexpr int TERMS = TERM_STRENGTH;
  const PairRates r = some_rates();
  const double del[3] = {0.1, 0.2, 0.0};
  TwoAtoms atoms;
  double fi[3] = {0.0, 0.0, 0.0};
  // an image across the axis: the velocity gradient weighs it with -m
  add_pair_side<Axisymmetric, TERMS>(atoms.sums[0], true, {3.0, -3.0}, 6.0, del, r, fi);
  add_pair_side<Axisymmetric, TERMS>(atoms.sums[1], false, {2.0, 2.0}, 6.0, del, r, fi);
  EXPECT_DOUBLE_EQ(atoms.at(0, SUM_FORCE)[0], 6.0 * r.acc[0]);
  EXPECT_DOUBLE_EQ(atoms.at(1, SUM_FORCE)[1], -6.0 * r.acc[1]);
  EXPECT_EQ(atoms.at(0, SUM_FORCE)[2], 0.0);    // no third component in rz
  EXPECT_EQ(fi[2], 0.0);
  EXPECT_DOUBLE_EQ(*atoms.at(0, SUM_HOOP), 3.0 * r.hoop);
  EXPECT_DOUBLE_EQ(*atoms.at(1, SUM_HOOP), 2.0 * r.hoop);
  EXPECT_EQ(*atoms.at(0, SUM_DRHO), 0.0);    // the density rate comes from tr L
  EXPECT_DOUBLE_EQ(atoms.at(0, SUM_VGRAD)[1], 3.0 * r.dv[0] * r.g[1]);
  for (int k : {2, 5, 6, 7, 8}) EXPECT_EQ(atoms.at(0, SUM_VGRAD)[k], 0.0) << k;
}

TEST(PairSums, CombineAddsOrKeepsTheLarger)
{
  double to[3] = {1.0, 2.0, 3.0};
  const double from[3] = {0.5, 0.5, 0.5};
  combine_field(SUM_FORCE, to, from);
  EXPECT_EQ(to[0], 1.5);
  EXPECT_EQ(to[2], 3.5);
  double mu = 0.2;
  const double larger = 0.7, smaller = 0.1;
  combine_field(SUM_MU, &mu, &larger);
  combine_field(SUM_MU, &mu, &smaller);
  EXPECT_EQ(mu, 0.7);
}
