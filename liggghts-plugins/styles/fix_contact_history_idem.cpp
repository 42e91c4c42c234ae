#include "fix_contact_history_idem.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"

using namespace LAMMPS_NS;

namespace {
constexpr int kDefaultBlockSize = 4;
constexpr long kChunkRecords = 512;  // records per chunk of the pool (about)
}

FixContactHistoryIdem::FixContactHistoryIdem(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 4 && narg != 6)
    error->all(FLERR, "Illegal fix contacthistory/idem command: expected 'fix ID group "
                      "contacthistory/idem N [capacity C]' with N = history values per contact "
                      "and C = contacts per block of an atom's records (more blocks when needed)");
  historySize_ = force->inumeric(FLERR, arg[3]);
  if (historySize_ < 1) error->all(FLERR, "fix contacthistory/idem: N must be >= 1");
  blockSize_ = kDefaultBlockSize;
  if (narg == 6) {
    if (strcmp(arg[4], "capacity"))
      error->all(FLERR, "fix contacthistory/idem: unknown keyword; accepted: capacity C");
    blockSize_ = force->inumeric(FLERR, arg[5]);
    if (blockSize_ < 1) error->all(FLERR, "fix contacthistory/idem: capacity must be >= 1");
  }
  while ((1 << slotBits_) < blockSize_) ++slotBits_;
  slotMask_ = (1L << slotBits_) - 1;
  // chunks of about kChunkRecords records, a power of two of blocks
  while (chunkBits_ < 20 && (static_cast<long>(blockSize_) << (chunkBits_ + 1)) <= kChunkRecords) ++chunkBits_;
  chunkMask_ = (1L << chunkBits_) - 1;
  create_attribute = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  noteSize(std::max(blockSize_, 8));  // exchange buffer room for 8 contacts to begin with
}

FixContactHistoryIdem::~FixContactHistoryIdem() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(npartner_);
  memory->destroy(first_);
}

// ---- the pool ----------------------------------------------------------------------------

int FixContactHistoryIdem::allocBlock() {
  if (freeHead_ >= 0) {
    const int b = freeHead_;
    freeHead_ = next_[b];
    next_[b] = -1;
    --freeBlocks_;
    return b;
  }
  // A new block; a new chunk when the last is full (chunks never move: no record moves).
  const int b = static_cast<int>(next_.size());
  next_.push_back(-1);
  if (static_cast<size_t>(b >> chunkBits_) == chunks_.size()) {
    const size_t records = static_cast<size_t>(blockSize_) << chunkBits_;
    Chunk chunk;
    chunk.partner.reset(new tagint[records]);
    chunk.stamp.reset(new int[records]);
    chunk.values.reset(new double[records * historySize_]);
    chunks_.push_back(std::move(chunk));
  }
  return b;
}

void FixContactHistoryIdem::appendBlock(int i) {
  const int b = allocBlock();
  if (first_[i] < 0) {
    first_[i] = b;
    slotsInUse_ = std::max(slotsInUse_, i + 1);
    return;
  }
  int tail = first_[i];
  while (next_[tail] >= 0) tail = next_[tail];
  next_[tail] = b;
}

void FixContactHistoryIdem::trimChain(int i, int keep) {
  int blocks = (keep + blockSize_ - 1) / blockSize_;
  int* link = &first_[i];
  while (*link >= 0 && blocks > 0) {
    link = &next_[*link];
    --blocks;
  }
  int b = *link;
  *link = -1;
  while (b >= 0) {  // free the rest of the chain
    const int following = next_[b];
    next_[b] = freeHead_;
    freeHead_ = b;
    ++freeBlocks_;
    b = following;
  }
}

int FixContactHistoryIdem::chainCapacity(int i) const {
  int capacity = 0;
  for (int b = first_[i]; b >= 0; b = next_[b]) capacity += blockSize_;
  return capacity;
}

long FixContactHistoryIdem::slot(int i, int k) const {
  int b = first_[i];
  for (int skip = k / blockSize_; skip > 0; --skip) b = next_[b];
  return recordOf(b, k % blockSize_);
}

void FixContactHistoryIdem::resetChain(int i, int n) {
  trimChain(i, 0);
  npartner_[i] = 0;
  if (n == 0) return;
  while (chainCapacity(i) < n) appendBlock(i);
  npartner_[i] = n;
}

void FixContactHistoryIdem::copyRecord(long from, long to) {
  partnerAt(to) = partnerAt(from);
  stampAt(to) = stampAt(from);
  std::copy_n(valuesAt(from), historySize_, valuesAt(to));
}

void FixContactHistoryIdem::noteSize(int n) {
  if (n <= mostPartners_) return;
  mostPartners_ = n;
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, 1 + n * (1 + historySize_));
}

// ---- records -----------------------------------------------------------------------------

void FixContactHistoryIdem::reserveOne(int i) {
  if (npartner_[i] == chainCapacity(i)) appendBlock(i);
}

long FixContactHistoryIdem::recordIndex(int i, tagint partner, bool create) {
  const int n = npartner_[i];
  int k = 0;
  for (int b = first_[i]; k < n; b = next_[b]) {
    const Chunk& chunk = chunks_[b >> chunkBits_];
    const long at = (b & chunkMask_) * blockSize_;
    const int m = std::min(blockSize_, n - k);
    for (int s = 0; s < m; ++s)
      if (chunk.partner[at + s] == partner) {
        chunk.stamp[at + s] = sweep_;
        return recordOf(b, s);
      }
    k += m;
  }
  if (!create) return -1;
  // A new record goes after the last one; a new block never moves the others.
  if (n == chainCapacity(i)) appendBlock(i);
  const long index = slot(i, n);
  npartner_[i] = n + 1;
  noteSize(n + 1);
  partnerAt(index) = partner;
  stampAt(index) = sweep_;
  std::fill_n(valuesAt(index), historySize_, 0.0);
  return index;
}

bool FixContactHistoryIdem::holdsRecord(int i, tagint partner) const {
  for (int k = 0; k < npartner_[i]; ++k)
    if (chunkOf(slot(i, k)).partner[position(slot(i, k))] == partner) return true;
  return false;
}

double* FixContactHistoryIdem::find(int i, tagint partner, bool create) {
  const long index = recordIndex(i, partner, create);
  return index < 0 ? nullptr : values(index);
}

template <class Keep>
void FixContactHistoryIdem::compact(Keep keep) {
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    const int n = npartner_[i];
    if (n == 0) {
      if (first_[i] >= 0) trimChain(i, 0);  // an empty block reserved for a record not made
      continue;
    }
    int kept = 0;
    int rb = first_[i], rk = 0;  // read position: block, slot in the block
    int wb = rb, wk = 0;         // write position
    for (int k = 0; k < n; ++k) {
      const long from = recordOf(rb, rk);
      if (keep(from)) {
        const long to = recordOf(wb, wk);
        if (to != from) copyRecord(from, to);
        ++kept;
        if (++wk == blockSize_ && kept < n) {
          wb = next_[wb];
          wk = 0;
        }
      }
      if (++rk == blockSize_ && k + 1 < n) {
        rb = next_[rb];
        rk = 0;
      }
    }
    // rb is the block of the last record: blocks after it were reserved and not used
    if (kept != n) {
      ++generation_;
      npartner_[i] = kept;
      trimChain(i, kept);  // the blocks the erased records leave empty
    } else if (next_[rb] >= 0) {
      trimChain(i, kept);
    }
  }
  // Slots at or beyond nlocal hold no atom of this rank (ghosts, atoms that left or were
  // copied elsewhere): their chains are garbage.
  for (int j = nlocal; j < slotsInUse_; ++j) {
    npartner_[j] = 0;
    if (first_[j] >= 0) trimChain(j, 0);
  }
  slotsInUse_ = std::min(slotsInUse_, nlocal);
}

void FixContactHistoryIdem::endSweep() {
  compact([this](long r) { return stampAt(r) == sweep_; });
}

void FixContactHistoryIdem::dropStale() {
  compact([this](long r) {
    const double* v = valuesAt(r);
    return stampAt(r) == sweep_ && std::any_of(v, v + historySize_, [](double x) { return x != 0.0; });
  });
  ++generation_;
}

// ---- per-atom callbacks ------------------------------------------------------------------

void FixContactHistoryIdem::grow_arrays(int nmax) {
  memory->grow(npartner_, nmax, "contacthistory/idem:npartner");
  memory->grow(first_, nmax, "contacthistory/idem:first");
  for (int i = nmax_; i < nmax; ++i) {
    npartner_[i] = 0;
    first_[i] = -1;
  }
  nmax_ = nmax;
  ++generation_;
}

void FixContactHistoryIdem::copy_arrays(int i, int j, int /*delflag*/) {
  ++generation_;
  if (i == j) return;
  // j gets its own copy and i keeps its records (LIGGGHTS's replicate copies atoms); a slot
  // that only served as a source is reclaimed by the next compaction once it is beyond nlocal.
  const int n = npartner_[i];
  resetChain(j, n);
  for (int k = 0; k < n; ++k) copyRecord(slot(i, k), slot(j, k));
}

void FixContactHistoryIdem::set_arrays(int i) {
  trimChain(i, 0);
  npartner_[i] = 0;
  ++generation_;
}

int FixContactHistoryIdem::pack_exchange(int i, double* buf) {
  int m = 0;
  const int n = npartner_[i];
  buf[m++] = ubuf(n).d;
  for (int k = 0; k < n; ++k) {
    const long r = slot(i, k);
    buf[m++] = ubuf(partnerAt(r)).d;
    const double* v = valuesAt(r);
    for (int d = 0; d < historySize_; ++d) buf[m++] = v[d];
  }
  return m;
}

int FixContactHistoryIdem::unpack_exchange(int nlocal, double* buf) {
  int m = 0;
  const int n = static_cast<int>(ubuf(buf[m++]).i);
  ++generation_;
  resetChain(nlocal, n);  // whatever an earlier atom left in this slot goes
  noteSize(n);
  for (int k = 0; k < n; ++k) {
    const long r = slot(nlocal, k);
    partnerAt(r) = static_cast<tagint>(ubuf(buf[m++]).i);
    stampAt(r) = sweep_;
    double* v = valuesAt(r);
    for (int d = 0; d < historySize_; ++d) v[d] = buf[m++];
  }
  return m;
}

// Restart record of one atom: [count, historySize, npartner, (partner, values...) x npartner],
// npartner counting, under oneRecordPerPair, the records its partners hold for it.
void FixContactHistoryIdem::collectPartnerRecords() {
  const int nlocal = atom->nlocal;
  partnerRecords_.assign(oneRecordPerPair_ ? nlocal : 0, {});
  if (!oneRecordPerPair_) return;
  std::unordered_map<tagint, int> local;  // not atom->map: it may be off or stale here
  local.reserve(2 * static_cast<size_t>(nlocal));
  for (int i = 0; i < nlocal; ++i) local.emplace(atom->tag[i], i);
  for (int a = 0; a < nlocal; ++a)
    for (int k = 0; k < npartner_[a]; ++k) {
      const long r = slot(a, k);
      const auto b = local.find(partnerAt(r));
      if (b == local.end() || holdsRecord(b->second, atom->tag[a])) continue;
      partnerRecords_[b->second].emplace_back(r, atom->tag[a]);
    }
}

int FixContactHistoryIdem::size_restart(int i) {
  if (i == 0) collectPartnerRecords();
  const int extra = i < static_cast<int>(partnerRecords_.size())
                        ? static_cast<int>(partnerRecords_[i].size()) : 0;
  return 3 + (npartner_[i] + extra) * (1 + historySize_);
}

// Over all ranks: LAMMPS's Modify::write_restart stores rank 0's value, and read_restart sizes
// every atom's extra-data row from it (LAMMPS's own fix neigh/history reduces the same way). A
// rank-local maximum let a rank whose atoms had more partners than rank 0's overrun the rows
// on reading (found: medium polyhedra, stage 2 written on 2 ranks).
int FixContactHistoryIdem::maxsize_restart() {
  collectPartnerRecords();
  int most = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    most = std::max(most, npartner_[i] + (oneRecordPerPair_ ? static_cast<int>(partnerRecords_[i].size()) : 0));
  int mostEverywhere = 0;
  MPI_Allreduce(&most, &mostEverywhere, 1, MPI_INT, MPI_MAX, world);
  return 3 + mostEverywhere * (1 + historySize_);
}

int FixContactHistoryIdem::pack_restart(int i, double* buf) {
  if (i == 0 || i >= static_cast<int>(partnerRecords_.size())) collectPartnerRecords();
  buf[0] = size_restart(i);
  buf[1] = historySize_;
  int m = 2 + pack_exchange(i, buf + 2);
  if (!oneRecordPerPair_) return m;
  const auto& theirs = partnerRecords_[i];
  buf[2] = ubuf(npartner_[i] + static_cast<int>(theirs.size())).d;
  for (const auto& [r, ownerTag] : theirs) {  // the partner's record, seen from this atom
    buf[m++] = ubuf(ownerTag).d;
    const double* v = valuesAt(r);
    for (int d = 0; d < historySize_; ++d) buf[m++] = v[d];
  }
  return m;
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
  const double perRecord = sizeof(tagint) + sizeof(int) + historySize_ * sizeof(double);
  return static_cast<double>(nmax_) * 2 * sizeof(int) +
         static_cast<double>(next_.capacity()) * sizeof(int) +
         static_cast<double>(chunks_.size()) * (static_cast<double>(blockSize_) * (1L << chunkBits_)) * perRecord;
}
