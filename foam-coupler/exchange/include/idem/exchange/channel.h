// The transport-neutral exchange interface seen by the coupling models.
//
// One coupling interval, from both sides (each rank of each side does the same):
//
//   DEM rank                                  CFD rank
//   beginWrite(stamp, maxTag)                 awaitPeer()        -> DEM stamp, or nullopt
//   write own atoms, presence().mark(tag)     read arrays in place, compute, solve
//   endWrite(ownedAtoms)                      beginWrite(stamp); write forces; endWrite(n)
//   awaitPeer()  -> CFD stamp, or nullopt
//   apply forces every DEM step (beat())
//
// A side is "done" with an exchange when all of its ranks called endWrite(). The peer's
// failure, death, stall or rejection of the layout ends any wait with a PeerFailure.
// The shared-memory segment (SharedMemoryChannel) and MPI messages between the two programs of
// one MPMD job (MpiChannel) are the transports; the models never change. The models obtain a
// channel from the Transport of their `transport` keyword (transport.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "idem/exchange/fields.h"
#include "idem/exchange/particle_array.h"

namespace idem::exchange {

/// The two programs of a coupled run.
enum class Side : std::uint8_t { Dem = 0, Cfd = 1 };

inline Side peerOf(Side side) { return side == Side::Dem ? Side::Cfd : Side::Dem; }
/// "DEM" or "CFD".
const char* sideName(Side side);

/// What one side is doing, as published in the segment header.
enum class SideState : std::uint32_t {
  Absent = 0,  ///< not attached yet
  Starting,    ///< attaching (creator: header being filled)
  Ready,       ///< attached, nothing written yet
  Written,     ///< all ranks wrote the current exchange ("dem-written" / "cfd-written")
  Finished,    ///< every rank called finish()
  Failed,      ///< a rank failed; the reason is in the header
};
/// "starting", "ready", "dem-written", "cfd-written", "finished", "failed", "absent".
std::string stateName(Side side, SideState state);

/// When a write happened: the DEM step (or CFD time index) and the simulated time.
struct StepStamp {
  std::int64_t step = 0;
  double time = 0.0;
};

/// An axis-aligned box of space [m].
struct Region {
  Vec3 lo;
  Vec3 hi;
};

/// Where one rank sits in a coupled run.
struct Participant {
  Participant() = default;
  Participant(Side s, int r, int n, std::optional<Region> where = std::nullopt)
      : side(s), rank(r), ranks(n), region(where) {}

  Side side = Side::Dem;
  int rank = 0;   ///< rank of this process within its side (MPI rank of its world)
  int ranks = 1;  ///< number of ranks of its side
  /// Where the particles this rank deals with lie (a CFD rank: the bounds of its part of the
  /// mesh). A transport that routes particles (mpi) sends a rank only those inside it; none:
  /// all of them. The shared-memory transport ignores it (every rank sees every particle).
  std::optional<Region> region;
};

/// Timeouts of the handshake and of every wait.
struct ChannelOptions {
  /// A peer whose heartbeat is older than this is reported as stalled.
  std::chrono::milliseconds stallTimeout{5000};
  /// How long open() waits for the segment to appear, and how long a side waits for the
  /// peer's ranks to attach before reporting that the peer never came: a backstop for a peer
  /// that runs but never attaches. A peer named by IDEM_PEER_PID that exits is reported at
  /// once (launcherPeerPid). Allow for a slow start-up: a singleton Open MPI program took
  /// 5.4 s to start in a minimal Debian 12 root.
  std::chrono::milliseconds attachTimeout{60000};
  /// Longest sleep of a wait between two checks of the peer's liveness.
  std::chrono::milliseconds pollInterval{5};
  /// How long a wait first spins on the shared word (no system call, no liveness check)
  /// before it checks the peer and sleeps. A hand-over that completes within it costs a
  /// cache-line transfer instead of a futex wake-up and a /proc read; 0 sleeps at once
  /// (for an oversubscribed machine, where a spinning waiter takes the peer's core).
  std::chrono::microseconds spin{50};
};

/// The peer process named by the launcher in the environment variable IDEM_PEER_PID (the pid
/// of the other program, or of the mpirun that runs it; idem-run sets it for both sides), or 0
/// if it is unset or not a pid. A side waiting for its peer to start or to attach stops as soon
/// as that process has exited, instead of waiting out attachTimeout: liveness, not the clock,
/// tells a missing peer from a slowly starting one. The same for every transport.
int launcherPeerPid();

/// True if launcherPeerPid() names a process that no longer runs (false if none is named).
bool launcherPeerExited();

/// Any failure of the exchange.
class ExchangeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The peer (or another rank of one's own side) died, stalled, failed, never attached or
/// rejected the segment. The message names the side, the rank, the pid and the step.
class PeerFailure : public ExchangeError {
 public:
  enum class Kind { Died, Stalled, Failed, NeverAttached, Rejected, Finished };
  PeerFailure(const std::string& message, Kind kind, Side side, int pid)
      : ExchangeError(message), kind_(kind), side_(side), pid_(pid) {}
  Kind kind() const { return kind_; }
  Side side() const { return side_; }
  int pid() const { return pid_; }

 private:
  Kind kind_;
  Side side_;
  int pid_;
};

/// The segment's layout version or field set differs from what this side expects.
class LayoutMismatch : public ExchangeError {
 public:
  using ExchangeError::ExchangeError;
};

/// The segment name is held by a live run.
class SegmentInUse : public ExchangeError {
 public:
  using ExchangeError::ExchangeError;
};

/// Untyped description of one array, for the typed helpers below.
struct RawArray {
  void* data = nullptr;
  std::int64_t capacity = 0;
  std::uint32_t elementBytes = 0;
};

/// The exchange as the coupling models see it. Implementations: SharedMemoryChannel, made
/// by the "shm" Transport, and MpiChannel, made by the "mpi" one (transport.h).
class ExchangeChannel {
 public:
  virtual ~ExchangeChannel() = default;

  virtual Side side() const = 0;
  virtual FieldSet fields() const = 0;
  /// Largest atom tag the arrays can hold now.
  virtual std::int64_t capacity() const = 0;
  /// Number of exchanges this rank has completed writing.
  virtual std::uint32_t completedExchanges() const = 0;

  /// Waits until it is this side's turn, then opens the write phase. On the DEM side
  /// `maxTag` is the global largest atom tag (the same on every DEM rank); if it exceeds
  /// capacity() the arrays grow, keeping their data. The CFD side passes 0.
  virtual void beginWrite(StepStamp stamp, AtomTag maxTag) = 0;
  /// Closes this rank's write phase; `writtenParticles` is the number of tags it marked.
  virtual void endWrite(std::int64_t writtenParticles) = 0;
  /// Waits for the peer's answer to the current exchange and returns its stamp, or
  /// nullopt if the peer finished cleanly instead. Throws PeerFailure on any fault.
  virtual std::optional<StepStamp> awaitPeer() = 0;

  /// Proves this rank is alive. Call it at least once per stall timeout while computing
  /// (the LIGGGHTS fix calls it every DEM step; waits inside the channel call it).
  virtual void beat() = 0;
  /// Declares this rank done; the peer's next wait returns nullopt instead of failing.
  virtual void finish() = 0;
  /// Declares this side failed with `reason`; the peer reports it within one poll.
  virtual void fail(const std::string& reason) = 0;

  /// Particles written by all DEM ranks in the latest exchange.
  virtual std::int64_t particleCount() const = 0;
  /// Untyped array of `field`; throws std::logic_error if the field was not requested.
  virtual RawArray rawArray(Field field) = 0;
  /// Exchange number that marks a tag present in the current exchange.
  virtual std::uint32_t presenceStamp() const = 0;
  /// What attaching found that is worth telling (e.g. a stale rendezvous of an earlier run
  /// replaced), or empty.
  virtual std::string attachNote() const { return std::string(); }

  /// Typed zero-copy view of `F`, indexed by atom tag.
  template <Field F>
  ParticleArray<FieldElementT<F>> array() {
    const RawArray raw = rawArray(F);
    return {static_cast<FieldElementT<F>*>(raw.data), raw.capacity};
  }
  /// Presence stamps of the current exchange.
  Presence presence() { return {array<Field::Presence>(), presenceStamp()}; }
};

}  // namespace idem::exchange
