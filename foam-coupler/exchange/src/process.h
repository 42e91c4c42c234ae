// Private: process identity, liveness, the monotonic clock and futex waits.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace idem::exchange::detail {

/// A process, identified by pid and kernel start time, so that a recycled pid of a dead
/// creator is not mistaken for the creator.
struct ProcessIdentity {
  int pid = 0;
  std::uint64_t startTicks = 0;  ///< field 22 of /proc/<pid>/stat; 0 if unknown
};

ProcessIdentity currentProcess();

/// False if the process does not exist, is a zombie, or its pid now belongs to another
/// process (start time differs).
bool isAlive(ProcessIdentity process);

/// CLOCK_MONOTONIC in nanoseconds; the same clock in every process of one boot.
std::int64_t monotonicNs();

/// Sleeps while `word` still equals `expected`, at most `timeout` (process-shared).
void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected,
               std::chrono::nanoseconds timeout);
/// Wakes every process waiting on `word`.
void futexWakeAll(std::atomic<std::uint32_t>& word);

}  // namespace idem::exchange::detail
