// Unit tests of the vector form of the pair interaction (sph_exlo_pair_block.h): a block
// of neighbours read from packed records gives what pair_interaction() gives pair by pair,
// for every viscosity model, kernel and term set the loops are specialised on

#include "sph_exlo_kernel.h"
#include "sph_exlo_pair_block.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_pair_pack.h"
#include "sph_exlo_viscosity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace SPHExlo_NS;

namespace {

constexpr double H = 1.2e-3;

// random atoms around the origin: positions within the support of atom 0, velocities,
// brackets, gradients and artificial stresses of the magnitudes of the Taylor bar
struct Atoms {
  int n;
  std::vector<double> x, v, d, c, A, pr, mass, L, R;
  explicit Atoms(int count, unsigned seed) : n(count)
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < n; i++) {
      for (int k = 0; k < 3; k++) x.push_back(i == 0 ? 0.0 : 1.4 * H * u(gen));
      for (int k = 0; k < 3; k++) v.push_back(200.0 * u(gen));
      d.push_back(7850.0 * (1.0 + 0.1 * u(gen)));
      c.push_back(4000.0 * (1.0 + 0.1 * u(gen)));
      for (int k = 0; k < 6; k++) A.push_back(1e9 / (7850.0 * 7850.0) * u(gen));
      pr.push_back(5e8 / (7850.0 * 7850.0) * u(gen));
      mass.push_back(7.85e-6 * (1.0 + 0.1 * u(gen)));
      for (int k = 0; k < 9; k++) L.push_back(1e5 * u(gen));
      for (int k = 0; k < 6; k++) R.push_back(1e3 * u(gen));
    }
  }
  PairSide side(int i) const
  {
    return {&x[3 * i], &v[3 * i], d[i], c[i], &A[6 * i], pr[i], &R[6 * i], &L[9 * i]};
  }
};

template <int TERMS, class Viscosity, KernelType K> void check_block(const Viscosity &visc)
{
  using T = TermSet<TERMS>;
  using P = PackedRecord<Viscosity::NEEDS_GRADIENT, T::ART>;
  const Kernel kern(K, 3, H);
  const Atoms atoms(71, 12345u);    // 70 neighbours: more than one block
  RecordArray pack;
  pack.reserve(atoms.n, P::WIDTH);
  ASSERT_EQ(pack.stride(), P::WIDTH);
  for (int i = 0; i < atoms.n; i++) {
    double *rec = pack.row(i);
    for (int k = 0; k < 3; k++) rec[P::V + k] = atoms.v[3 * i + k];
    rec[P::D] = atoms.d[i];
    rec[P::C] = atoms.c[i];
    rec[P::PR] = atoms.pr[i];
    rec[P::MASS] = atoms.mass[i];
    for (int k = 0; k < 6; k++) rec[P::A + k] = atoms.A[6 * i + k];
    if (Viscosity::NEEDS_GRADIENT)
      for (int k = 0; k < 9; k++) rec[P::L + k] = atoms.L[9 * i + k];
    if (T::ART)
      for (int k = 0; k < 6; k++) rec[P::R + k] = atoms.R[6 * i + k];
  }
  const PairSide a = atoms.side(0);
  NeighbourBlock block;
  int checked = 0;
  for (int first = 1; first < atoms.n; first += NeighbourBlock::SIZE) {
    block.n = 0;
    for (int j = first; j < atoms.n && block.n < NeighbourBlock::SIZE; j++) {
      const int k = block.n++;
      block.atom[k] = j;
      double rsq = 0.0;
      for (int m = 0; m < 3; m++) {
        const double del = atoms.x[m] - atoms.x[3 * j + m];
        block.column(IN_DX + m)[k] = del;
        rsq += del * del;
      }
      block.column(IN_RSQ)[k] = rsq;
      block.column(IN_ART)[k] = 0.7;
    }
    block_interactions<TERMS, Viscosity, K>(kern, visc, a, pack.row(0), block, 4);
    for (int k = 0; k < block.n; k++) {
      const int j = block.atom[k];
      const double del[3] = {block.column(IN_DX)[k], block.column(IN_DY)[k],
                             block.column(IN_DZ)[k]};
      PairRates r;
      pair_interaction<Cartesian, TERMS, Viscosity, K>(kern, visc, a, atoms.side(j), del,
                                                       block.column(IN_RSQ)[k], 1.0, 0.7, 4, r);
      auto near = [](double vector, double scalar) {
        EXPECT_NEAR(vector, scalar, 1e-12 * std::fabs(scalar) + 1e-300) << "neighbour";
      };
      for (int m = 0; m < 3; m++) near(block.column(OUT_ACC + m)[k], r.acc[m]);
      for (int m = 0; m < 3; m++) near(block.column(OUT_G + m)[k], r.g[m]);
      for (int m = 0; m < 3; m++) near(block.column(OUT_DV + m)[k], r.dv[m]);
      near(block.column(OUT_VDOTG)[k], r.vdotg);
      near(block.column(OUT_EWORK)[k], r.ework);
      near(block.column(OUT_COMPRESSION)[k], r.compression);
      if (T::XSPH) near(block.column(OUT_WX)[k], r.wx);
      checked++;
    }
  }
  EXPECT_EQ(checked, atoms.n - 1);
}

}    // namespace

TEST(PairBlock, MonaghanCubic)
{
  check_block<TERM_STRENGTH, MonaghanViscosity, KernelType::CUBIC_SPLINE>(
      MonaghanViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, LimitedCubic)
{
  check_block<TERM_STRENGTH, LimitedViscosity, KernelType::CUBIC_SPLINE>(
      LimitedViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, BalsaraWendland2)
{
  check_block<TERM_STRENGTH, BalsaraViscosity, KernelType::WENDLAND_C2>(
      BalsaraViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, LimitedWendland4)
{
  check_block<TERM_STRENGTH, LimitedViscosity, KernelType::WENDLAND_C4>(
      LimitedViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, ArtificialStressAndXsph)
{
  check_block<TERM_STRENGTH | TERM_ART_STRESS | TERM_XSPH, MonaghanViscosity,
              KernelType::CUBIC_SPLINE>(MonaghanViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, AverageForm)
{
  check_block<TERM_STRENGTH | TERM_AVERAGE, LimitedViscosity, KernelType::CUBIC_SPLINE>(
      LimitedViscosity(1, 1, 0.01, H));
}
TEST(PairBlock, HydrodynamicNoGradient)
{
  check_block<0, MonaghanViscosity, KernelType::WENDLAND_C2>(MonaghanViscosity(0.5, 2, 0.01, H));
}

// the records are padded to whole cache lines and start on 64-byte boundaries
TEST(PairBlock, RecordsAreAlignedAndBounded)
{
  RecordArray records;
  records.reserve(100, 22);
  EXPECT_EQ(records.stride(), 24);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(records.row(0)) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(records.row(1)) % 64, 0u);
  const double bytes = records.bytes();
  records.reserve(80, 22);    // fewer atoms: no new storage
  EXPECT_EQ(records.bytes(), bytes);
  records.reserve(101, 22);    // more: grows by a quarter at most plus a constant
  EXPECT_LE(records.bytes(), (1.25 * 101 + 16 + 1) * 24 * sizeof(double) + 64);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(NeighbourBlock().column(OUT_ACC)) % 64, 0u);
}
