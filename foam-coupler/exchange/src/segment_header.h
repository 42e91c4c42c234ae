// Private: the byte layout of the header at offset 0 of an exchange segment.
//
// The StablePrefix never changes between layout versions, so that any build can read who
// created a segment and whether that process still lives (stale detection), and can tell
// the creator that it rejects the segment. Everything after it belongs to kLayoutVersion.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "idem/exchange/fields.h"

namespace idem::exchange::detail {

/// "iDEMxchg" little-endian.
constexpr std::uint64_t kMagic = 0x6768637856454469ULL;
/// Bump on any change after the StablePrefix.
constexpr std::uint32_t kLayoutVersion = 2;
/// Ranks per side that can be watched (one heartbeat slot each).
constexpr int kMaxRanksPerSide = 1024;
constexpr std::size_t kFailureChars = 512;

static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "futex words must be lock-free");
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "counters must be lock-free");
static_assert(std::atomic<double>::is_always_lock_free, "time must be lock-free");
static_assert(sizeof(std::atomic<std::uint32_t>) == 4, "futex word must be 32 bits");

struct StablePrefix {
  std::atomic<std::uint64_t> magic;  ///< stored last (release) when the header is complete
  std::uint32_t layoutVersion;
  std::uint32_t headerBytes;
  std::uint64_t incarnation;  ///< random id of this segment, to unlink only one's own
  std::int32_t creatorPid;
  std::uint32_t creatorSide;
  std::uint64_t creatorStartTicks;          ///< /proc start time: guards against pid reuse
  std::atomic<std::int32_t> rejectedByPid;  ///< an opener that refused the segment
  std::atomic<std::uint32_t> rejectedBySide;
  std::atomic<std::uint32_t> rejectedVersion;  ///< the layout version the opener speaks
  std::uint32_t reserved[3];
};
static_assert(sizeof(StablePrefix) == 64, "the stable prefix is 64 bytes for ever");

/// One rank's liveness record.
struct RankSlot {
  std::atomic<std::int32_t> pid;  ///< 0 = not attached
  std::atomic<std::uint32_t> finished;
  std::atomic<std::uint64_t> startTicks;
  std::atomic<std::int64_t> heartbeatNs;  ///< CLOCK_MONOTONIC (system-wide on one boot)
  std::uint64_t reserved;
};
static_assert(sizeof(RankSlot) == 32, "");

struct alignas(64) SideBlock {
  std::atomic<std::uint32_t> state;          ///< SideState
  std::atomic<std::uint32_t> sequence;       ///< exchanges completed by all ranks (futex word)
  std::atomic<std::uint32_t> ranks;          ///< ranks of this side, 0 until the first attaches
  std::atomic<std::uint32_t> ranksWritten;   ///< cumulative endWrite() calls
  std::atomic<std::uint32_t> ranksFinished;  ///< finish() calls
  std::atomic<std::int32_t> failedRank;      ///< rank + 1 of the first rank that failed
  std::atomic<std::uint32_t> failureReady;   ///< failure text complete
  /// Peer ranks asleep (futex) on `sequence`: the writer makes the wake-up system call only
  /// when someone sleeps (layout 2; a waiter that spins sees the new sequence by itself).
  std::atomic<std::uint32_t> sleepers;
  std::atomic<std::int64_t> pendingParticles;  ///< sum over ranks of the running exchange
  std::atomic<std::int64_t> step;              ///< stamp of the last completed exchange
  std::atomic<double> time;
  std::uint64_t reserved1[2];
  char failure[kFailureChars];
  RankSlot slots[kMaxRanksPerSide];
};

/// Where one array lies (a description for any reader; peers also recompute it).
struct ArrayDescriptor {
  std::uint32_t field;
  std::uint32_t elementBytes;
  std::uint64_t offset;  ///< 0 = absent
  std::uint64_t bytes;
};

struct SegmentHeader {
  StablePrefix prefix;
  std::uint64_t fieldMask;
  std::int64_t createdNs;
  std::atomic<std::int64_t> capacity;
  std::atomic<std::uint64_t> totalBytes;
  std::atomic<std::uint32_t> generation;    ///< growth count (futex word)
  std::atomic<std::uint32_t> growArrivals;  ///< DEM ranks that reached a growth barrier
  std::atomic<std::int64_t> particleCount;  ///< written by the DEM side, last exchange
  ArrayDescriptor arrays[kFieldCount];
  SideBlock sides[2];
};

/// The header is padded to a page so the arrays start page-aligned.
constexpr std::size_t kHeaderBytes = (sizeof(SegmentHeader) + 4095) / 4096 * 4096;

}  // namespace idem::exchange::detail
