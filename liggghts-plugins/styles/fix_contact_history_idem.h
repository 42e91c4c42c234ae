#ifdef FIX_CLASS
// Internal fix, created by pair hertz/mindlin and fix wall/hertz/mindlin.
#else

#ifndef LMP_FIX_CONTACT_HISTORY_IDEM_H
#define LMP_FIX_CONTACT_HISTORY_IDEM_H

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
  void beginSweep() { ++sweep_; }
  /// The history values of the contact of local atom i with `partner`; with create, a new
  /// zeroed record is made when there is none. Returns nullptr if absent and !create.
  /// Creating a record may move all records (storage grows): earlier pointers become invalid.
  double* find(int i, tagint partner, bool create);
  /// Index of the record of local atom i with `partner` (values(index) are its doubles), -1 if
  /// absent and !create. Creating may grow the storage (generation() changes).
  long recordIndex(int i, tagint partner, bool create);
  double* values(long index) { return &values_[index * historySize_]; }
  void markVisited(long index) { stamp_[index] = sweep_; }
  /// Erases the records not visited in the last sweep and those whose values are all zero
  /// (a zeroed record is an opened contact kept in place between neighbour-list builds).
  void dropStale();
  /// Changes whenever records may have moved (storage grown, compacted, atoms copied).
  unsigned generation() const { return generation_; }
  /// Makes room for one more record of atom i, so that the next find(i, ., true) moves nothing.
  void reserveOne(int i) {
    if (npartner_[i] == capacity_) growPartnerCapacity(2 * capacity_);
  }
  /// Erases the records of local atoms that find() did not visit since beginSweep().
  void endSweep();

 private:
  void growPartnerCapacity(int newCapacity);
  /// Erases the records for which keep(record index) is false, atom by atom, in place.
  template <class Keep>
  void compact(Keep keep);

  int historySize_ = 0;
  int capacity_ = 0;  // records per atom
  int nmax_ = 0;
  int sweep_ = 0;
  unsigned generation_ = 0;
  int* npartner_ = nullptr;
  tagint* partner_ = nullptr;  // [nmax_ * capacity_]
  int* stamp_ = nullptr;       // sweep that last visited the record
  double* values_ = nullptr;   // [nmax_ * capacity_ * historySize_]
};

}  // namespace LAMMPS_NS

#endif
#endif
