#ifdef FIX_CLASS
// Internal fix, created by pair hertz/mindlin and fix wall/hertz/mindlin.
#else

#ifndef LMP_FIX_CONTACT_HISTORY_IDEM_H
#define LMP_FIX_CONTACT_HISTORY_IDEM_H

#include <memory>
#include <utility>
#include <vector>

#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

/// Per-contact history stored with the atoms: for each local atom, the partners it touches
/// (global tags, or a wall's own id) and `historySize` doubles per contact.
///
/// Why not LIGGGHTS's FixContactHistory: it finds its pair style only when that is named
/// exactly `gran` (and segfaults otherwise), and it relies on the neighbour list to carry
/// the history. Here a contact's record lives with *both* atoms of the pair, written by
/// whichever rank owns each atom; it migrates with the atom (pack_exchange) and survives
/// neighbour-list rebuilds without any help from the neighbour list.
///
/// Storage: a pool of blocks of `blockSize` records; an atom that has records owns a chain of
/// blocks (its k-th record is slot k % blockSize of the (k / blockSize)-th block), an atom
/// without records owns nothing, and blocks freed when contacts open are reused. Memory
/// follows the records in use, not LIGGGHTS's atom->nmax (which grows in chunks of 16384
/// atoms). The pool grows by whole chunks of blocks that are never reallocated, so a record
/// does not move when the pool grows: indices and value pointers stay valid. Only erasing
/// records (compaction) and the per-atom callbacks (copy, exchange, new atoms) move or drop
/// records, and those change generation().
///
/// Use from a force loop (newton off), either
///  * beginSweep(); for each touching pair find(i, tag_j, true) ...; endSweep() erases the
///    records that were not visited in the sweep (contacts that opened) — the walls do this;
///  * or, with records reached through indices cached per neighbour-list entry (the pair
///    styles): dropStale() after each neighbour-list build, beginSweep(); for each pair
///    recordIndex()/values()/markVisited(), zeroing the records of contacts that opened.
///    Cached indices are valid while generation() is unchanged.
class FixContactHistoryIdem : public Fix {
 public:
  FixContactHistoryIdem(class LAMMPS*, int, char**);
  ~FixContactHistoryIdem() override;
  int setmask() override { return 0; }

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  double memory_usage() override;
  // write_restart / read_restart: the records come back when the pair or wall style that owns
  // this fix is defined again (it recreates the fix under the same ID).
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  int historySize() const { return historySize_; }
  /// Whether a contact between two local atoms keeps one record (on the lower-tag atom a)
  /// instead of one with each atom: right on one rank only, where no atom changes rank. The
  /// pair styles set it; restart files still get a record for each atom of a pair (the
  /// missing one written from a's), so that they can be read on any number of ranks.
  void setOneRecordPerPair(bool one) { oneRecordPerPair_ = one; }
  bool oneRecordPerPair() const { return oneRecordPerPair_; }
  void beginSweep() { ++sweep_; }
  /// The history values of the contact of local atom i with `partner`; with create, a new
  /// zeroed record is made when there is none. Returns nullptr if absent and !create.
  /// Creating a record never moves the others (earlier pointers stay valid).
  double* find(int i, tagint partner, bool create);
  /// Index of the record of local atom i with `partner` (values(index) are its doubles), -1 if
  /// absent and !create. Creating never moves a record (generation() is unchanged).
  long recordIndex(int i, tagint partner, bool create);
  double* values(long index) { return valuesAt(index); }
  /// Whether record 0 exists (storage is never returned, so it stays valid from then on).
  bool hasStorage() const { return !chunks_.empty(); }
  void markVisited(long index) { stampAt(index) = sweep_; }
  /// Erases the records not visited in the last sweep and those whose values are all zero
  /// (a zeroed record is an opened contact kept in place between neighbour-list builds).
  void dropStale();
  /// Changes whenever records may have moved (compacted, atoms copied, exchanged, created).
  unsigned generation() const { return generation_; }
  /// Makes room for one more record of atom i, so that the next find(i, ., true) allocates
  /// nothing.
  void reserveOne(int i);
  /// Erases the records of local atoms that find() did not visit since beginSweep().
  void endSweep();

 private:
  // A record index is block << slotBits_ | slot; block b is number (b & chunkMask_) of chunk
  // b >> chunkBits_.
  struct Chunk {
    std::unique_ptr<tagint[]> partner;
    std::unique_ptr<int[]> stamp;  // sweep that last visited the record
    std::unique_ptr<double[]> values;
  };
  long recordOf(int block, int slot) const { return (static_cast<long>(block) << slotBits_) | slot; }
  long position(long r) const {  // of record r in its chunk
    return ((r >> slotBits_) & chunkMask_) * blockSize_ + (r & slotMask_);
  }
  const Chunk& chunkOf(long r) const { return chunks_[r >> (slotBits_ + chunkBits_)]; }
  tagint& partnerAt(long r) { return chunkOf(r).partner[position(r)]; }
  int& stampAt(long r) { return chunkOf(r).stamp[position(r)]; }
  double* valuesAt(long r) { return &chunkOf(r).values[position(r) * historySize_]; }
  /// Index of atom i's k-th record (k < capacity of its chain).
  long slot(int i, int k) const;
  /// Records atom i's chain can hold.
  int chainCapacity(int i) const;
  /// Appends one block to atom i's chain (from the free list, else a new one).
  void appendBlock(int i);
  int allocBlock();
  /// Returns atom i's blocks beyond those holding `keep` records to the free list.
  void trimChain(int i, int keep);
  /// Atom slot i gets a chain with room for exactly the blocks of n records, npartner n (the
  /// records' contents are the caller's to write); its old records are gone.
  void resetChain(int i, int n);
  /// Record `to` becomes a copy of record `from` (partner, stamp, values).
  void copyRecord(long from, long to);
  void noteSize(int n);
  /// Erases the records for which keep(record index) is false, atom by atom, in place; frees
  /// the chains of slots at or beyond nlocal (atoms that left or were copied elsewhere).
  template <class Keep>
  void compact(Keep keep);

  /// For restart files under oneRecordPerPair: per local atom, the records that its partners
  /// hold for it and it lacks (built at the first size_restart / maxsize_restart of a write).
  void collectPartnerRecords();
  bool holdsRecord(int i, tagint partner) const;  // without marking it visited
  std::vector<std::vector<std::pair<long, tagint>>> partnerRecords_;  // record, its holder's tag

  int historySize_ = 0;
  bool oneRecordPerPair_ = false;
  int blockSize_ = 0;  // records per block
  int slotBits_ = 0, chunkBits_ = 0;
  long slotMask_ = 0, chunkMask_ = 0;
  int nmax_ = 0;
  int sweep_ = 0;
  int slotsInUse_ = 0;    // no atom slot at or above this owns a chain
  int mostPartners_ = 0;  // largest npartner seen (sizes comm->maxexchange_fix)
  unsigned generation_ = 0;
  int* npartner_ = nullptr;  // [nmax_] records of each atom
  int* first_ = nullptr;     // [nmax_] first block of each atom's chain, -1 if none
  std::vector<int> next_;    // [blocks] next block of the chain (or of the free list), -1 at the end
  std::vector<Chunk> chunks_;
  int freeHead_ = -1;  // free blocks, linked through next_
  int freeBlocks_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
