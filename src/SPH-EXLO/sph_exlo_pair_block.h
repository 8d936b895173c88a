/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the pair interaction over a block of neighbours, for the vector units
------------------------------------------------------------------------- */

// The neighbours of one atom within the kernel support are listed in a block: their
// indices, and the separation and its square as structure-of-arrays columns. One loop
// over the block then evaluates pair_interaction() for every neighbour at once, reading
// the other values of each neighbour from its packed record (sph_exlo_pair_pack.h): the
// compiler turns it into vector code, the loads from the records into gathers, and the
// branches of the kernel, the viscosity switch and the limiter into masked selects. What
// every pair gives (acceleration, continuity and energy terms, compression, kernel
// gradient, velocity difference, XSPH weight) is written into output columns, from which
// the caller accumulates atom i and scatters to the neighbours in the order of the
// neighbour list, exactly as the scalar loop does: the per-pair arithmetic is the same
// routine, so both loops give the same sums.
//
// The block is scratch memory of fixed size, one per thread.

#ifndef SPH_EXLO_PAIR_BLOCK_H
#define SPH_EXLO_PAIR_BLOCK_H

#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_pair_pack.h"

namespace SPHExlo_NS {

// the columns of a block: inputs, then outputs
enum BlockColumn {
  IN_DX,
  IN_DY,
  IN_DZ,    // x_i - x_j
  IN_RSQ,
  IN_ART,     // 1/W(dp) of the type pair, with the artificial stress
  OUT_ACC,    // 3 components of the acceleration per unit mass of j
  OUT_VDOTG = OUT_ACC + 3,
  OUT_EWORK,
  OUT_COMPRESSION,
  OUT_G,                  // 3 components of grad_i W_ij
  OUT_DV = OUT_G + 3,     // 3 components of v_i - v_j
  OUT_WX = OUT_DV + 3,    // XSPH weight
  BLOCK_COLUMNS
};

// a block holds up to SIZE neighbours; an atom with more in its list takes several. The
// size is fixed at compile time, so that the address of a column entry is a constant
// offset: one instruction per load or store, with no registers spent on column pointers.
// 64 neighbours of 18 columns (BLOCK_COLUMNS) are 9 kB, within the first-level data cache.
class NeighbourBlock {
 public:
  static constexpr int SIZE = 64;
  int n = 0;         // neighbours in the block
  int atom[SIZE];    // their atom indices, in neighbour-list order

  double *column(int c) { return data + c * SIZE; }
  const double *column(int c) const { return data + c * SIZE; }
  static constexpr double bytes() { return sizeof(NeighbourBlock); }

 private:
  alignas(64) double data[BLOCK_COLUMNS * SIZE];
};

// consecutive columns of a block seen from one neighbour: view[m] is column m of the
// group at that neighbour, an address affine in the neighbour index, as vector loads need
struct ColumnView {
  const double *p;
  inline double operator[](int m) const { return p[m * NeighbourBlock::SIZE]; }
};

// fields of a packed record: view[m] is field m of the group; written as an index into
// the records (not a pointer to the record) so that the compiler sees a gather
struct RecordView {
  const double *records;
  int first;
  inline double operator[](int m) const { return records[first + m]; }
};

// one neighbour of a block as the side b of pair_interaction()
struct RecordSide {
  RecordView v;
  double d, c;
  RecordView A;
  double pr;
  RecordView R, L;
};

// pair_interaction() of atom a with neighbour k of a block, into the output columns. The
// neighbour's values are read from its packed record (sph_exlo_pair_pack.h): a vector
// load of a field from the records of several neighbours is a gather. A function of
// its own so that its locals are not privatised per lane by the simd loop that calls
// it: inlined there, they stay in registers.
template <int TERMS, class Viscosity, KernelType K>
inline void lane_interaction(const Kernel &kern, const Viscosity &visc, const PairSide &a,
                             const double *records, double *in, const int *atoms, int art_power,
                             int k)
{
  using T = TermSet<TERMS>;
  using P = PackedRecord<Viscosity::NEEDS_GRADIENT, T::ART>;
  constexpr int N = NeighbourBlock::SIZE;
  double *lane = in + k;    // column c of this neighbour is lane[c * N]
  const int rec = atoms[k] * P::WIDTH;
  const ColumnView del{lane + IN_DX * N};
  const RecordSide b{{records, rec + P::V}, records[rec + P::D],  records[rec + P::C],
                     {records, rec + P::A}, records[rec + P::PR], {records, rec + P::R},
                     {records, rec + P::L}};
  PairRates r;
  pair_interaction<Cartesian, TERMS, Viscosity, K>(kern, visc, a, b, del, lane[IN_RSQ * N], 1.0,
                                                   T::ART ? lane[IN_ART * N] : 0.0, art_power, r);
  for (int m = 0; m < 3; m++) lane[(OUT_ACC + m) * N] = r.acc[m];
  lane[OUT_VDOTG * N] = r.vdotg;
  lane[OUT_EWORK * N] = r.ework;
  lane[OUT_COMPRESSION * N] = r.compression;
  for (int m = 0; m < 3; m++) lane[(OUT_G + m) * N] = r.g[m];
  for (int m = 0; m < 3; m++) lane[(OUT_DV + m) * N] = r.dv[m];
  if constexpr (T::XSPH) lane[OUT_WX * N] = r.wx;
}

// pair_interaction() of atom a with every neighbour of the block
template <int TERMS, class Viscosity, KernelType K>
inline void block_interactions(const Kernel &kern, const Viscosity &visc, const PairSide &a,
                               const double *records, NeighbourBlock &block, int art_power)
{
  using T = TermSet<TERMS>;
  const int n = block.n;
  double *in = block.column(0);
  const int *atoms = block.atom;
  // atom a, the kernel and the model as locals: loads from them cannot fault, so the
  // compiler may evaluate every branch of the pair equations and select
  double va[3], Aa[6], La[9] = {}, Ra[6] = {};
  for (int m = 0; m < 3; m++) va[m] = a.v[m];
  for (int m = 0; m < 6; m++) Aa[m] = a.A[m];
  if constexpr (Viscosity::NEEDS_GRADIENT)
    for (int m = 0; m < 9; m++) La[m] = a.L[m];
  if constexpr (T::ART)
    for (int m = 0; m < 6; m++) Ra[m] = a.R[m];
  const PairSide ai{a.x, va, a.d, a.c, Aa, a.pr, Ra, La};
  const Kernel kl = kern;
  const Viscosity vl = visc;
#pragma omp simd
  for (int k = 0; k < n; k++)
    lane_interaction<TERMS, Viscosity, K>(kl, vl, ai, records, in, atoms, art_power, k);
}

}    // namespace SPHExlo_NS

#endif
