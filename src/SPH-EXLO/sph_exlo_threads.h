/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the per-atom loops of a step on the threads of the rank
------------------------------------------------------------------------- */

// The pair loop runs on the threads of the rank (package omp, comm->nthreads); so do the
// per-atom loops around it, or their serial share caps the speed-up of a step (issue 24:
// 18 % of a step was serial). Every loop here writes atom i only, so the results do not
// depend on the number of threads. A body must not throw (LAMMPS errors do): it raises a
// flag, and the caller finds the atom and stops after the loop, with the message the
// serial loop would have given for the first such atom.
//
// Each loop records how many threads ran it; the tests read the fewest of the last
// evaluation to check that every loop ran threaded (pair extract "sph/exlo:atom_threads").

#ifndef SPH_EXLO_THREADS_H
#define SPH_EXLO_THREADS_H

#if defined(_OPENMP)
#include <omp.h>
#endif

#include <algorithm>

namespace SPHExlo_NS {

class AtomLoops {
 public:
  // the threads of the rank; 1 without OpenMP
  void set_threads(int n)
  {
#if defined(_OPENMP)
    nthreads = n > 1 ? n : 1;
#else
    (void) n;
    nthreads = 1;
#endif
  }
  int threads() const
  {
    return nthreads;
  }

  // body(i) for i = 0 .. n-1, each i on one thread
  template <class Body> void for_each(int n, const Body &body)
  {
    on_team(
        n,
        [&](int, int) {
#pragma omp for schedule(static)
          for (int i = 0; i < n; i++) body(i);
        },
        body);
  }

  // body(i) for i = 0 .. n-1, each thread a contiguous range of about the same work, where
  // work_before[i] (n + 1 entries, nondecreasing) is the work of the atoms before i: for
  // loops whose work gathers in some atoms (the pairs with the images of a wall, all in
  // the layers next to it), which an even split of the atoms would give to one thread
  template <class Body> void for_each_balanced(int n, const int *work_before, const Body &body)
  {
    on_team(
        n,
        [&](int t, int count) {
          const long total = work_before[n];
          auto start = [&](int part) {
            const long target = total * part / count;
            return static_cast<int>(std::lower_bound(work_before, work_before + n, target) -
                                    work_before);
          };
          const int first = t == 0 ? 0 : start(t), last = t == count - 1 ? n : start(t + 1);
          for (int i = first; i < last; i++) body(i);
        },
        body);
  }

  // a loop of the caller's own ran on this many threads
  void note_threads(int ran)
  {
    record(ran);
  }

  // the fewest threads a loop ran on since the last clear(), 0 if none ran
  double fewest_threads() const
  {
    return fewest;
  }
  void clear()
  {
    fewest = 0.0;
  }

 private:
  int nthreads = 1;
  double fewest = 0.0;

  // what both loops share: with threads, share(t, count) on each thread t of a team of
  // count, which gives each its atoms; else body(i) for every i here. Records the threads.
  template <class Share, class Body> void on_team(int n, const Share &share, const Body &body)
  {
#if defined(_OPENMP)
    if (nthreads > 1) {
      int ran = 1;
#pragma omp parallel num_threads(nthreads)
      {
        const int t = omp_get_thread_num(), count = omp_get_num_threads();
#pragma omp single nowait
        ran = count;
        share(t, count);
      }
      record(ran);
      return;
    }
#else
    (void) share;
#endif
    for (int i = 0; i < n; i++) body(i);
    record(1);
  }
  void record(int ran)
  {
    fewest = fewest == 0.0 ? ran : std::min(fewest, static_cast<double>(ran));
  }
};

}    // namespace SPHExlo_NS

#endif
