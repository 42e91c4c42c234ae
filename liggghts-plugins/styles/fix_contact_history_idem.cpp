#include "fix_contact_history_idem.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"

using namespace LAMMPS_NS;

namespace {
constexpr int kInitialCapacity = 8;
}

FixContactHistoryIdem::FixContactHistoryIdem(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 4 && narg != 6)
    error->all(FLERR, "Illegal fix contacthistory/idem command: expected 'fix ID group "
                      "contacthistory/idem N [capacity C]' with N = history values per contact "
                      "and C = initial contacts per atom (grows when needed)");
  historySize_ = force->inumeric(FLERR, arg[3]);
  if (historySize_ < 1) error->all(FLERR, "fix contacthistory/idem: N must be >= 1");
  capacity_ = kInitialCapacity;
  if (narg == 6) {
    if (strcmp(arg[4], "capacity"))
      error->all(FLERR, "fix contacthistory/idem: unknown keyword; accepted: capacity C");
    capacity_ = force->inumeric(FLERR, arg[5]);
    if (capacity_ < 1) error->all(FLERR, "fix contacthistory/idem: capacity must be >= 1");
  }
  create_attribute = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nmax; ++i) npartner_[i] = 0;
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, 1 + capacity_ * (2 + historySize_));
}

FixContactHistoryIdem::~FixContactHistoryIdem() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(npartner_);
  memory->destroy(partner_);
  memory->destroy(stamp_);
  memory->destroy(values_);
}

void FixContactHistoryIdem::grow_arrays(int nmax) {
  memory->grow(npartner_, nmax, "contacthistory/idem:npartner");
  memory->grow(partner_, static_cast<bigint>(nmax) * capacity_, "contacthistory/idem:partner");
  memory->grow(stamp_, static_cast<bigint>(nmax) * capacity_, "contacthistory/idem:stamp");
  memory->grow(values_, static_cast<bigint>(nmax) * capacity_ * historySize_,
               "contacthistory/idem:values");
  for (int i = nmax_; i < nmax; ++i) npartner_[i] = 0;
  nmax_ = nmax;
  ++generation_;
}

void FixContactHistoryIdem::growPartnerCapacity(int newCapacity) {
  // Re-lay out the per-atom blocks with the larger stride (rare: the pack got denser).
  const int oldCapacity = capacity_;
  std::vector<tagint> p(partner_, partner_ + static_cast<size_t>(nmax_) * oldCapacity);
  std::vector<int> s(stamp_, stamp_ + static_cast<size_t>(nmax_) * oldCapacity);
  std::vector<double> v(values_, values_ + static_cast<size_t>(nmax_) * oldCapacity * historySize_);
  capacity_ = newCapacity;
  memory->destroy(partner_);
  memory->destroy(stamp_);
  memory->destroy(values_);
  partner_ = nullptr;
  stamp_ = nullptr;
  values_ = nullptr;
  const int nmax = nmax_;
  memory->grow(partner_, static_cast<bigint>(nmax) * capacity_, "contacthistory/idem:partner");
  memory->grow(stamp_, static_cast<bigint>(nmax) * capacity_, "contacthistory/idem:stamp");
  memory->grow(values_, static_cast<bigint>(nmax) * capacity_ * historySize_,
               "contacthistory/idem:values");
  for (int i = 0; i < nmax; ++i)
    for (int k = 0; k < npartner_[i]; ++k) {
      partner_[i * capacity_ + k] = p[i * oldCapacity + k];
      stamp_[i * capacity_ + k] = s[i * oldCapacity + k];
      std::copy_n(&v[(static_cast<size_t>(i) * oldCapacity + k) * historySize_], historySize_,
                  &values_[(static_cast<size_t>(i) * capacity_ + k) * historySize_]);
    }
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, 1 + capacity_ * (2 + historySize_));
  ++generation_;
}

long FixContactHistoryIdem::recordIndex(int i, tagint partner, bool create) {
  const long first = static_cast<long>(i) * capacity_;
  const tagint* p = &partner_[first];
  for (int k = 0; k < npartner_[i]; ++k)
    if (p[k] == partner) {
      stamp_[first + k] = sweep_;
      return first + k;
    }
  if (!create) return -1;
  if (npartner_[i] == capacity_) growPartnerCapacity(2 * capacity_);
  const long index = static_cast<long>(i) * capacity_ + npartner_[i]++;
  partner_[index] = partner;
  stamp_[index] = sweep_;
  std::fill_n(&values_[index * historySize_], historySize_, 0.0);
  return index;
}

double* FixContactHistoryIdem::find(int i, tagint partner, bool create) {
  const long index = recordIndex(i, partner, create);
  return index < 0 ? nullptr : values(index);
}

template <class Keep>
void FixContactHistoryIdem::compact(Keep keep) {
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    int kept = 0;
    for (int k = 0; k < npartner_[i]; ++k) {
      const size_t from = static_cast<size_t>(i) * capacity_ + k;
      if (!keep(from)) continue;
      const size_t to = static_cast<size_t>(i) * capacity_ + kept;
      if (to != from) {
        partner_[to] = partner_[from];
        stamp_[to] = stamp_[from];
        std::copy_n(&values_[from * historySize_], historySize_, &values_[to * historySize_]);
      }
      ++kept;
    }
    if (kept != npartner_[i]) ++generation_;
    npartner_[i] = kept;
  }
}

void FixContactHistoryIdem::endSweep() {
  compact([this](size_t r) { return stamp_[r] == sweep_; });
}

void FixContactHistoryIdem::dropStale() {
  compact([this](size_t r) {
    const double* v = &values_[r * historySize_];
    return stamp_[r] == sweep_ && std::any_of(v, v + historySize_, [](double x) { return x != 0.0; });
  });
  ++generation_;
}

void FixContactHistoryIdem::copy_arrays(int i, int j, int /*delflag*/) {
  ++generation_;
  npartner_[j] = npartner_[i];
  std::copy_n(&partner_[static_cast<size_t>(i) * capacity_], npartner_[i],
              &partner_[static_cast<size_t>(j) * capacity_]);
  std::copy_n(&stamp_[static_cast<size_t>(i) * capacity_], npartner_[i],
              &stamp_[static_cast<size_t>(j) * capacity_]);
  std::copy_n(&values_[static_cast<size_t>(i) * capacity_ * historySize_],
              npartner_[i] * historySize_, &values_[static_cast<size_t>(j) * capacity_ * historySize_]);
}

void FixContactHistoryIdem::set_arrays(int i) {
  npartner_[i] = 0;
  ++generation_;
}

int FixContactHistoryIdem::pack_exchange(int i, double* buf) {
  int m = 0;
  buf[m++] = ubuf(npartner_[i]).d;
  for (int k = 0; k < npartner_[i]; ++k) {
    buf[m++] = ubuf(partner_[static_cast<size_t>(i) * capacity_ + k]).d;
    const double* v = &values_[(static_cast<size_t>(i) * capacity_ + k) * historySize_];
    for (int d = 0; d < historySize_; ++d) buf[m++] = v[d];
  }
  return m;
}

int FixContactHistoryIdem::unpack_exchange(int nlocal, double* buf) {
  int m = 0;
  const int n = static_cast<int>(ubuf(buf[m++]).i);
  ++generation_;
  while (n > capacity_) growPartnerCapacity(2 * capacity_);
  npartner_[nlocal] = n;
  for (int k = 0; k < n; ++k) {
    partner_[static_cast<size_t>(nlocal) * capacity_ + k] = static_cast<tagint>(ubuf(buf[m++]).i);
    stamp_[static_cast<size_t>(nlocal) * capacity_ + k] = sweep_;
    double* v = &values_[(static_cast<size_t>(nlocal) * capacity_ + k) * historySize_];
    for (int d = 0; d < historySize_; ++d) v[d] = buf[m++];
  }
  return m;
}

// Restart record of one atom: [count, historySize, npartner, (partner, values...) x npartner].
int FixContactHistoryIdem::size_restart(int i) { return 3 + npartner_[i] * (1 + historySize_); }

int FixContactHistoryIdem::maxsize_restart() {
  int most = 0;
  for (int i = 0; i < atom->nlocal; ++i) most = std::max(most, npartner_[i]);
  return 3 + most * (1 + historySize_);
}

int FixContactHistoryIdem::pack_restart(int i, double* buf) {
  buf[0] = size_restart(i);
  buf[1] = historySize_;
  return 2 + pack_exchange(i, buf + 2);
}

void FixContactHistoryIdem::unpack_restart(int nlocal, int nth) {
  double* extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[m]);
  if (static_cast<int>(extra[m + 1]) != historySize_) {
    const std::string msg = std::string("fix contacthistory/idem ") + id + ": the restart file holds " +
                            std::to_string(static_cast<int>(extra[m + 1])) +
                            " history values per contact, this style needs " +
                            std::to_string(historySize_) + " (the contact style changed)";
    error->one(FLERR, msg.c_str());
  }
  unpack_exchange(nlocal, extra + m + 2);
}

double FixContactHistoryIdem::memory_usage() {
  return static_cast<double>(nmax_) *
         (sizeof(int) + capacity_ * (sizeof(tagint) + sizeof(int) + historySize_ * sizeof(double)));
}
