#ifdef COMPUTE_CLASS
// Registered by style_registry.cpp as "pair/idem/local".
#else

#ifndef LMP_COMPUTE_PAIR_IDEM_LOCAL_H
#define LMP_COMPUTE_PAIR_IDEM_LOCAL_H

#include "compute.h"

namespace LAMMPS_NS {

class PairHertzMindlin;

/// compute pair/idem/local: the contacts of pair hertz/mindlin or polyhedron/hertz/mindlin as a
/// local array for dump local (force networks): contact point, normal and tangential force,
/// the two atom ids and the contact type. Reference page: docs/compute_pair_idem_local.md.
class ComputePairIdemLocal : public Compute {
 public:
  ComputePairIdemLocal(class LAMMPS*, int& iarg, int narg, char** arg);
  ~ComputePairIdemLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  static constexpr int kColumns = 12;

 private:
  PairHertzMindlin* pair_ = nullptr;
  int nmax_ = 0;
  double** array_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
