/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: per-atom records of what the vector pair loop reads and sums
------------------------------------------------------------------------- */

// The pair loop reads some twenty values of every neighbour and adds a dozen to it. Read
// from the arrays of LAMMPS and of the pair style, they lie on as many cache lines per
// neighbour; packed once per evaluation into one record per atom (PairPack), they lie
// on two or three consecutive lines, which the gather into a neighbour block reads at
// once. The sums go the same way into one record per atom and thread
// (PairAccumulators), added into the arrays of the pair style after the loop. With
// threads, as in the OPENMP package of LAMMPS (per-thread force arrays), each thread
// adds into its own records, and the records of all threads are reduced atom by atom.
//
// Records are padded to whole cache lines (8 doubles) and start on 64-byte boundaries.
// Both grow with the number of atoms (owned and ghost) and never beyond.

#ifndef SPH_EXLO_PAIR_PACK_H
#define SPH_EXLO_PAIR_PACK_H

#include <cstdint>
#include <cstring>
#include <vector>

namespace SPHExlo_NS {

// storage of records of a given width, aligned to 64 bytes
class RecordArray {
 public:
  void reserve(int count, int record_width)
  {
    const int w = (record_width + 7) & ~7;
    if (count <= capacity && w == width) return;
    width = w;
    capacity = count > capacity ? count + count / 4 + 16 : capacity;
    storage.assign(static_cast<size_t>(capacity) * width + 8, 0.0);
    const auto address = reinterpret_cast<uintptr_t>(storage.data());
    base = storage.data() + ((64 - address % 64) % 64) / sizeof(double);
  }
  double *row(int i) { return base + static_cast<size_t>(i) * width; }
  const double *row(int i) const { return base + static_cast<size_t>(i) * width; }
  void zero(int count)
  {
    std::memset(base, 0, static_cast<size_t>(count) * width * sizeof(double));
  }
  int stride() const { return width; }
  // a hint to load the cache lines of record i (for writing: write = true)
  void prefetch(int i, bool write) const
  {
#if defined(__GNUC__)
    const double *r = row(i);
    for (int line = 0; line < width; line += 8) {
      if (write)
        __builtin_prefetch(r + line, 1);
      else
        __builtin_prefetch(r + line, 0);
    }
#else
    (void) i;
    (void) write;
#endif
  }
  double bytes() const
  {
    return storage.capacity() * sizeof(double);
  }

 private:
  int capacity = 0;
  int width = 0;
  std::vector<double> storage;
  double *base = nullptr;
};

// what the loop reads of an atom: velocity, density, sound speed, p/rho^2 (or p), mass,
// bracket, then the velocity gradient (viscosity models that need it) and the artificial
// stress (if on). The layout is fixed at compile time, so that the vector loop reads a
// field of several records with constant offsets from their indices. Each field starts
// where the one before ends, so a field is added or widened in one place; pack_atoms
// (pair_sph_exlo_loops.cpp) writes and RecordSide (sph_exlo_pair_block.h) reads the
// fields by these names only.
template <bool GRADIENT, bool ART> struct PackedRecord {
  static constexpr int V = 0;         // 3: velocity
  static constexpr int D = V + 3;     // density of the mean (rho)
  static constexpr int C = D + 1;     // sound speed
  static constexpr int PR = C + 1;    // p/rho^2, or p in the average form
  static constexpr int MASS = PR + 1;
  static constexpr int A = MASS + 1;                  // 6: bracket, Voigt
  static constexpr int L = A + 6;                     // 9: velocity gradient, with GRADIENT
  static constexpr int R = L + (GRADIENT ? 9 : 0);    // 6: artificial stress, with ART
  static constexpr int USED = R + (ART ? 6 : 0);
  static constexpr int WIDTH = (USED + 7) & ~7;    // whole cache lines
};
static_assert(PackedRecord<true, true>::USED == 28 && PackedRecord<false, false>::WIDTH == 16,
              "the packed record holds 13 values, 9 more with the gradient, 6 with ART");

// one record array of sums per thread
class PairAccumulators {
 public:
  void reserve(int nthreads, int natoms, int width)
  {
    if (static_cast<int>(threads.size()) < nthreads) threads.resize(nthreads);
    for (int t = 0; t < nthreads; t++) threads[t].reserve(natoms, width);
  }
  RecordArray &of(int t) { return threads[t]; }
  const RecordArray &of(int t) const { return threads[t]; }
  double bytes() const
  {
    double total = 0.0;
    for (const auto &t : threads) total += t.bytes();
    return total;
  }

 private:
  std::vector<RecordArray> threads;
};

}    // namespace SPHExlo_NS

#endif
