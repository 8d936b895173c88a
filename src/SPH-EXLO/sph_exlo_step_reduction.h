/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the one global reduction of a time step
------------------------------------------------------------------------- */

// What every rank must know at the end of a step is gathered here and reduced in a single
// MPI_Allreduce: the largest signal speed (the next time step), the guards' counts (particles
// put back by a contact wall) and, on the steps the energy watchdog checks, the terms of the
// balance. On a cluster every collective is a latency that every rank pays, so the styles of
// the package do not each reduce their own values (issue 24: at most one global reduction
// per step). A value is either summed or the largest over the ranks; both kinds travel in
// one buffer [number of sums, sums..., maxima...] with an operation that knows the split
// from the buffer itself.
//
// A style whose end of step must contribute (fix wall/sph/exlo) is a StepMember: fix
// sph/exlo runs its end of step inside its own, before the reduction, so that the values
// of this step travel with the time step.

#ifndef SPH_EXLO_STEP_REDUCTION_H
#define SPH_EXLO_STEP_REDUCTION_H

#include <mpi.h>

#include <vector>

namespace SPHExlo_NS {

class StepReduction {
 public:
  // a value summed over the ranks, and one of which the largest is kept; the slot reads
  // the result after reduce()
  int add_sum(double local)
  {
    sums.push_back(local);
    return static_cast<int>(sums.size()) - 1;
  }
  int add_max(double local)
  {
    maxima.push_back(local);
    return static_cast<int>(maxima.size()) - 1;
  }
  double sum(int slot) const { return sums[slot]; }
  double max(int slot) const { return maxima[slot]; }

  // the one collective; every rank must add the same slots in the same order
  void reduce(MPI_Comm world)
  {
    std::vector<double> buffer;
    buffer.reserve(1 + sums.size() + maxima.size());
    buffer.push_back(static_cast<double>(sums.size()));
    buffer.insert(buffer.end(), sums.begin(), sums.end());
    buffer.insert(buffer.end(), maxima.begin(), maxima.end());
    MPI_Allreduce(MPI_IN_PLACE, buffer.data(), static_cast<int>(buffer.size()), MPI_DOUBLE,
                  operation(), world);
    for (std::size_t k = 0; k < sums.size(); k++) sums[k] = buffer[1 + k];
    for (std::size_t k = 0; k < maxima.size(); k++) maxima[k] = buffer[1 + sums.size() + k];
  }

 private:
  std::vector<double> sums, maxima;

  // combine two buffers: element 0 is the number of sums (the same on every rank), then
  // the sums, then the maxima. A NaN never wins a maximum (as in a loop of 'if (a > max)').
  static void combine(void *in, void *inout, int *len, MPI_Datatype * /*type*/)
  {
    const auto *a = static_cast<const double *>(in);
    auto *b = static_cast<double *>(inout);
    const int nsum = static_cast<int>(b[0]);
    for (int k = 1; k <= nsum && k < *len; k++) b[k] += a[k];
    for (int k = nsum + 1; k < *len; k++)
      if (a[k] > b[k]) b[k] = a[k];
  }

  static MPI_Op operation()
  {
    // created once per process at the first reduction (after MPI_Init) and freed by
    // MPI_Finalize
    static MPI_Op op;
    static bool created = false;
    if (!created) MPI_Op_create(&StepReduction::combine, 1, &op);
    created = true;
    return op;
  }
};

// a style whose end of step fix sph/exlo runs inside its own, so that its global values
// travel in the step's one reduction
class StepMember {
 public:
  // this rank's work of the end of the step (no collective), then its values to reduce
  virtual void end_step_local() = 0;
  virtual void add_step_values(StepReduction &reduction) = 0;
  // the reduced values: act on them the same way on every rank
  virtual void take_step_values(const StepReduction &reduction) = 0;
  // this rank's share of the work done by the material on the style's walls since the start
  virtual double local_work() const = 0;

 protected:
  ~StepMember() = default;    // never deleted through this interface
};

}    // namespace SPHExlo_NS

#endif
