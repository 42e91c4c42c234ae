// The exchange over a named POSIX shared-memory segment (one machine).
//
// Lifetime. One side creates the segment (O_CREAT|O_EXCL), every other rank opens it and
// checks the layout version and the field set. A segment left by an earlier run (its
// creator is dead, or a side finished or failed) is replaced, never reused; a segment of a
// live run is refused with SegmentInUse. Every channel unlinks the name when it is
// destroyed (normal end, exception, or a detected peer failure), but only if the name
// still refers to its own segment. If both processes die, removeSegment() is the
// launcher's cleanup, and the next create() replaces the leftover anyway.
//
// Synchronisation. Lock-free counters in the segment plus Linux futex waits with a short
// timeout, not pthread mutexes and condition variables, because
//   * the exchange is a hand-over between two phases, never a critical section: each
//     side publishes "exchange k written" with one release store, nothing is ever held
//     while computing, so a process that dies can leave nothing locked (no EOWNERDEAD
//     recovery to get right);
//   * a waiter must check the peer's liveness and heartbeat periodically anyway, which a
//     bounded futex wait gives directly; pthread_cond_timedwait would add a mutex that a
//     dead peer may hold and a shared condition variable that glibc cannot repair when a
//     waiter dies;
//   * the counters are plain 32/64-bit atomics (address-free, lock-free on x86-64).
// A wait therefore ends within about one poll interval after the peer's death, and within
// the stall timeout after its last heartbeat.
//
// Capacity growth. The DEM side grows the segment in place: DEM rank 0 waits until every
// DEM rank entered beginWrite() (nobody touches the arrays then, and the CFD side has
// answered), enlarges the segment with posix_fallocate() (size and pages reserved, so a full
// /dev/shm is an error, not a SIGBUS), moves the arrays to their new offsets, zeroes the
// new tails and bumps the header's generation counter. Every other rank remaps when it
// sees a new generation at its next beginWrite()/awaitPeer(). The name never changes.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "idem/exchange/channel.h"

namespace idem::exchange {

namespace detail {
struct SegmentHeader;
}

class SharedMemoryChannel final : public ExchangeChannel {
 public:
  /// Creates segment `name` ("/idem.case.1a2b3c4d", see segmentNameFor) for `fields` and
  /// tags up to `capacity`, replacing a stale segment of that name.
  /// Throws SegmentInUse if a live run holds the name.
  static std::unique_ptr<SharedMemoryChannel> create(const std::string& name, Participant who,
                                                     FieldSet fields, AtomTag capacity,
                                                     ChannelOptions options = {});
  /// Opens segment `name`, waiting up to options.attachTimeout for it to appear. Throws
  /// LayoutMismatch if its version or field set is not `expected`, SegmentInUse if this
  /// rank of this side is already attached by a live process.
  static std::unique_ptr<SharedMemoryChannel> open(const std::string& name, Participant who,
                                                   FieldSet expected, ChannelOptions options = {});

  ~SharedMemoryChannel() override;
  SharedMemoryChannel(const SharedMemoryChannel&) = delete;
  SharedMemoryChannel& operator=(const SharedMemoryChannel&) = delete;

  Side side() const override { return who_.side; }
  FieldSet fields() const override { return fields_; }
  std::int64_t capacity() const override { return mappedCapacity_; }
  std::uint32_t completedExchanges() const override { return completed_; }

  void beginWrite(StepStamp stamp, AtomTag maxTag) override;
  void endWrite(std::int64_t writtenParticles) override;
  std::optional<StepStamp> awaitPeer() override;
  void beat() override;
  void finish() override;
  void fail(const std::string& reason) override;

  std::int64_t particleCount() const override;
  RawArray rawArray(Field field) override;
  std::uint32_t presenceStamp() const override { return currentExchange_; }

  const std::string& name() const { return name_; }
  /// Bytes of the segment as this rank maps it now.
  std::size_t mappedBytes() const { return mappedBytes_; }
  /// Non-empty if create() replaced a stale segment: what was replaced and why.
  const std::string& replacedStaleSegment() const { return replaced_; }
  std::string attachNote() const override {
    return replaced_.empty() ? std::string() : "replaced " + replaced_;
  }

 private:
  SharedMemoryChannel(std::string name, Participant who, FieldSet fields, ChannelOptions options,
                      int fd);
  enum class Phase { Idle, Writing };

  static std::unique_ptr<SharedMemoryChannel> initialise(
      std::unique_ptr<SharedMemoryChannel> channel, std::int64_t capacity, std::size_t bytes,
      const std::string& replaced);

  void mapWhole(std::size_t bytes);
  void refreshMapping();
  void attach();
  void growTo(AtomTag maxTag);
  /// Waits until `ready()` holds, sleeping on `word`; checks `watched` between sleeps.
  /// Returns false if `watched` finished first. A positive `deadlineNs` bounds the wait.
  /// `sleepers`, if given, counts this rank while it sleeps (the writer of `word` wakes
  /// only when it is non-zero).
  template <class Ready>
  bool waitFor(std::atomic<std::uint32_t>& word, Ready ready, Side watched, const char* waitingFor,
               std::int64_t deadlineNs = 0, std::atomic<std::uint32_t>* sleepers = nullptr);
  /// Throws PeerFailure if a rank of `side` (other than this rank) is dead, stalled,
  /// failed or missing; returns true if `side` finished cleanly.
  bool checkSide(Side side, const char* waitingFor) const;
  std::string where() const;
  std::string self() const;
  void markFailed(const std::string& reason) noexcept;
  void unlinkIfOurs() noexcept;

  std::string name_;
  Participant who_;
  FieldSet fields_;
  ChannelOptions options_;
  int fd_ = -1;
  detail::SegmentHeader* header_ = nullptr;
  std::size_t mappedBytes_ = 0;
  std::uint32_t mappedGeneration_ = 0;
  std::int64_t mappedCapacity_ = 0;
  std::uint64_t incarnation_ = 0;
  std::uint32_t completed_ = 0;        ///< exchanges this rank finished writing
  std::uint32_t currentExchange_ = 0;  ///< exchange whose data the arrays hold now
  Phase phase_ = Phase::Idle;
  StepStamp demStamp_;  ///< DEM stamp of the current exchange (named in messages)
  StepStamp ownStamp_;
  bool attached_ = false;  ///< this rank holds a slot: it marks failure and unlinks
  bool finished_ = false;
  bool failed_ = false;
  std::int64_t attachStartNs_ = 0;
  std::string replaced_;
};

/// What is known about a segment name without attaching to it (for the launcher).
struct SegmentStatus {
  bool exists = false;
  bool valid = false;  ///< magic present and layout version readable
  std::uint32_t layoutVersion = 0;
  int creatorPid = 0;
  Side creatorSide = Side::Dem;
  bool creatorAlive = false;
  bool stale = false;  ///< may be replaced: creator dead, or a side finished/failed
  std::size_t bytes = 0;
  std::uint64_t incarnation = 0;
  std::string description;  ///< one line for a log
};

/// Inspects segment `name`.
SegmentStatus inspectSegment(const std::string& name);

/// The field set offered by segment `name` if it exists, has this build's layout version and
/// belongs to a live run (not stale); nullopt otherwise. Lets a side that only needs some
/// fields (the CFD side: what its models read) open a segment whose creator chose the set:
/// wait for offeredFields(), check it contains what is needed, then open(name, who, *offered).
std::optional<FieldSet> offeredFields(const std::string& name);

/// Tells the creator of segment `name` that side `who.side` refuses it, with `reason` (e.g. a
/// field its models need is not carried): the creator's next wait ends at once with a
/// PeerFailure "the <side> side (pid) rejected segment <name>: <reason>", instead of waiting
/// out the attach timeout for a peer that will never attach. For a side that checks
/// offeredFields() before open() and gives up. Returns false if there is no live segment of
/// this build's layout version under `name` (nothing to tell).
bool rejectSegment(const std::string& name, Participant who, const std::string& reason);

/// Unlinks segment `name` unconditionally; true if it existed. The launcher calls it after
/// both processes ended, whatever happened to them.
bool removeSegment(const std::string& name);

/// A valid POSIX shared-memory name for a case: "/idem." + the last path component
/// (sanitised, at most 40 characters) + "." + 8 hex digits of a hash of the whole path,
/// so two cases with the same directory name in different places do not collide.
std::string segmentNameFor(std::string_view casePath);

}  // namespace idem::exchange
