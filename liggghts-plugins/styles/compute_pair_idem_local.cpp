#include "compute_pair_idem_local.h"

#include <cmath>

#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_hertz_mindlin.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputePairIdemLocal::ComputePairIdemLocal(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  if (iarg != narg)
    error->all(FLERR, "compute pair/idem/local takes no arguments: compute ID group pair/idem/local");
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = kColumns;
}

ComputePairIdemLocal::~ComputePairIdemLocal() {
  memory->destroy(array_);
  if (force && force->pair == pair_ && pair_) pair_->recordContacts(false);
}

void ComputePairIdemLocal::init() {
  pair_ = dynamic_cast<PairHertzMindlin*>(force->pair);
  if (!pair_)
    error->all(FLERR, "compute pair/idem/local needs pair_style hertz/mindlin or "
                      "polyhedron/hertz/mindlin");
  pair_->recordContacts(true);
}

void ComputePairIdemLocal::compute_local() {
  invoked_local = update->ntimestep;
  const auto& contacts = pair_->contacts();
  const int n = static_cast<int>(contacts.size());
  if (n > nmax_) {
    nmax_ = n;
    memory->destroy(array_);
    memory->create(array_, nmax_, kColumns, "pair/idem/local:array");
  }
  // columns: 1-3 contact point, 4-6 normal force, 7-9 tangential force (on the first atom),
  // 10-11 atom ids, 12 contact type
  for (int k = 0; k < n; ++k) {
    const auto& c = contacts[k];
    double* row = array_[k];
    for (int d = 0; d < 3; ++d) {
      row[d] = c.point[d];
      row[3 + d] = c.normalForce[d];
      row[6 + d] = c.tangentialForce[d];
    }
    row[9] = static_cast<double>(c.id[0]);
    row[10] = static_cast<double>(c.id[1]);
    row[11] = c.type;
  }
  size_local_rows = n;
  array_local = array_;
}

double ComputePairIdemLocal::memory_usage() { return static_cast<double>(nmax_) * kColumns * sizeof(double); }
