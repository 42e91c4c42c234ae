// Two (or three) real processes exchanging data through one segment, and the faults of a
// peer: death (SIGKILL), stall (SIGSTOP), explicit failure. Every wait is bounded by the
// channel's timeouts, and every test by alarm().
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <thread>

#include "idem/exchange/shared_memory_channel.h"

namespace idem::exchange {
namespace {

using Clock = std::chrono::steady_clock;

std::string uniqueName(const char* what) {
  static int counter = 0;
  return "/idem-test." + std::string(what) + "." + std::to_string(getpid()) + "." +
         std::to_string(counter++);
}

ChannelOptions quickOptions() {
  ChannelOptions options;
  options.stallTimeout = std::chrono::milliseconds(2000);
  options.attachTimeout = std::chrono::milliseconds(3000);
  options.pollInterval = std::chrono::milliseconds(5);
  return options;
}

/// Runs `body` in a child process; its return value is the exit code (exceptions: 100).
pid_t spawn(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  alarm(15);  // a child can never outlive a broken test
  int code = 100;
  try {
    code = body();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "child %d: %s\n", getpid(), error.what());
  }
  if (code != 0) std::fprintf(stderr, "child %d exits with %d\n", getpid(), code);
  std::fflush(stderr);
  _exit(code);
}

/// Exit code of `pid`, or -signal; waits at most `seconds`, then kills it.
int reap(pid_t pid, int seconds = 10) {
  const auto giveUp = Clock::now() + std::chrono::seconds(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > giveUp) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1000;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

bool segmentExists(const std::string& name) {
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  if (fd >= 0) close(fd);
  return fd >= 0;
}

class TwoProcesses : public ::testing::Test {
 protected:
  void SetUp() override { alarm(20); }  // a hung test dies instead of hanging the suite
  void TearDown() override { alarm(0); }
};

// The data every test agrees on, computed independently on both sides.
bool presentIn(AtomTag tag, std::uint32_t exchange) { return (tag + exchange) % 3 != 0; }
Vec3 positionOf(AtomTag tag, std::uint32_t exchange) {
  return {double(tag), double(exchange), 0.5 * double(tag) * exchange};
}
Vec3 velocityOf(AtomTag tag, std::uint32_t exchange) {
  return {-double(tag), 0.0, double(exchange)};
}
Vec3 forceFor(const Vec3& position) { return {2.0 * position.x, position.y + 1.0, -position.z}; }
bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

const FieldSet kFields{Field::Position, Field::Velocity, Field::Type, Field::FluidForce};

/// One CFD rank answering `exchanges` exchanges of tags 1..maxTag(k); returns 0 if every
/// value it read was the expected one.
int cfdAnswers(const std::string& name, int exchanges, std::function<AtomTag(int)> maxTag) {
  auto cfd = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, quickOptions());
  for (int k = 1; k <= exchanges; ++k) {
    const auto stamp = cfd->awaitPeer();
    if (!stamp || stamp->step != 100 * k) return 10;
    if (cfd->capacity() < maxTag(k)) return 11;
    const Presence presence = cfd->presence();
    auto position = cfd->array<Field::Position>();
    auto velocity = cfd->array<Field::Velocity>();
    auto type = cfd->array<Field::Type>();
    auto force = cfd->array<Field::FluidForce>();
    std::int64_t present = 0;
    for (AtomTag tag = 1; tag <= cfd->capacity(); ++tag) {
      const bool expected = tag <= maxTag(k) && presentIn(tag, k);
      if (presence.contains(tag) != expected) return 12;
      if (!expected) continue;
      ++present;
      if (!same(position[tag], positionOf(tag, k))) return 13;
      if (!same(velocity[tag], velocityOf(tag, k))) return 14;
      if (type[tag] != tag % 4 + 1) return 15;
    }
    if (present != cfd->particleCount()) return 16;
    cfd->beginWrite({k, 0.01 * k}, 0);
    for (AtomTag tag = 1; tag <= cfd->capacity(); ++tag) {
      if (presence.contains(tag)) force[tag] = forceFor(position[tag]);
    }
    cfd->endWrite(present);
  }
  if (cfd->awaitPeer()) return 17;  // the DEM side finished: no more data
  cfd->finish();
  return 0;
}

/// One DEM rank writing its share (tag % ranks == rank) of exchange k.
std::int64_t demWrites(ExchangeChannel& dem, int k, AtomTag maxTag, int rank, int ranks) {
  dem.beginWrite({100 * k, 1e-4 * k}, maxTag);
  const Presence presence = dem.presence();
  auto position = dem.array<Field::Position>();
  auto velocity = dem.array<Field::Velocity>();
  auto type = dem.array<Field::Type>();
  std::int64_t written = 0;
  for (AtomTag tag = 1; tag <= maxTag; ++tag) {
    if (tag % ranks != rank || !presentIn(tag, k)) continue;
    presence.mark(tag);
    position[tag] = positionOf(tag, k);
    velocity[tag] = velocityOf(tag, k);
    type[tag] = static_cast<std::int32_t>(tag % 4 + 1);
    ++written;
  }
  dem.endWrite(written);
  return written;
}

/// Checks the forces the DEM rank receives for its own atoms of exchange k.
int demChecksForces(ExchangeChannel& dem, int k, AtomTag maxTag, int rank, int ranks) {
  const auto stamp = dem.awaitPeer();
  if (!stamp || stamp->step != k) return 20;
  auto force = dem.array<Field::FluidForce>();
  for (AtomTag tag = 1; tag <= maxTag; ++tag) {
    if (tag % ranks != rank || !presentIn(tag, k)) continue;
    if (!same(force[tag], forceFor(positionOf(tag, k)))) return 21;
  }
  return 0;
}

TEST_F(TwoProcesses, ExchangeSeveralStepsWithInsertionsAndDeletions) {
  const std::string name = uniqueName("exchange");
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 64, quickOptions());
  const pid_t cfd = spawn([&] { return cfdAnswers(name, 3, [](int) { return AtomTag{50}; }); });
  for (int k = 1; k <= 3; ++k) {
    demWrites(*dem, k, 50, 0, 1);
    ASSERT_EQ(demChecksForces(*dem, k, 50, 0, 1), 0) << "exchange " << k;
  }
  dem->finish();
  EXPECT_EQ(reap(cfd), 0);
  dem.reset();
  EXPECT_FALSE(segmentExists(name)) << "the segment must be removed at the end";
}

TEST_F(TwoProcesses, TwoDemRanksWriteWithoutGatherAndCapacityGrowsKeepingData) {
  const std::string name = uniqueName("grow");
  auto maxTag = [](int k) { return k == 1 ? AtomTag{40} : AtomTag{300}; };
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 2}, kFields, 40, quickOptions());
  const std::size_t bytesBefore = dem->mappedBytes();
  const pid_t cfd = spawn([&] { return cfdAnswers(name, 2, maxTag); });
  // DEM rank 1 is another process; both check that growth kept the forces of exchange 1.
  auto demRank = [&](ExchangeChannel& channel, int rank) {
    demWrites(channel, 1, maxTag(1), rank, 2);
    if (const int bad = demChecksForces(channel, 1, maxTag(1), rank, 2)) return bad;
    demWrites(channel, 2, maxTag(2), rank, 2);  // grows from 48 to >= 300 inside
    if (channel.capacity() < 300) return 30;
    if (const int bad = demChecksForces(channel, 2, maxTag(2), rank, 2)) return bad;
    return 0;
  };
  const pid_t rank1 = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Dem, 1, 2}, kFields, quickOptions());
    const int result = demRank(*channel, 1);
    channel->finish();
    return result;
  });
  // Between the exchanges, before the growth: the old forces are read after it too.
  demWrites(*dem, 1, maxTag(1), 0, 2);
  ASSERT_EQ(demChecksForces(*dem, 1, maxTag(1), 0, 2), 0);
  auto forceBefore = dem->array<Field::FluidForce>();
  const Vec3 keptForce = forceBefore[4];  // tag 4: rank 0, present in exchange 1
  const Vec3 keptPosition = dem->array<Field::Position>()[4];
  dem->beginWrite({200, 2e-4}, maxTag(2));
  EXPECT_GE(dem->capacity(), 300);
  EXPECT_GT(dem->mappedBytes(), bytesBefore);
  EXPECT_TRUE(same(dem->array<Field::FluidForce>()[4], keptForce));
  EXPECT_TRUE(same(dem->array<Field::Position>()[4], keptPosition));
  EXPECT_TRUE(same(keptForce, forceFor(positionOf(4, 1))));
  const Presence presence = dem->presence();
  std::int64_t written = 0;
  for (AtomTag tag = 2; tag <= maxTag(2); tag += 2) {
    if (!presentIn(tag, 2)) continue;
    presence.mark(tag);
    dem->array<Field::Position>()[tag] = positionOf(tag, 2);
    dem->array<Field::Velocity>()[tag] = velocityOf(tag, 2);
    dem->array<Field::Type>()[tag] = static_cast<std::int32_t>(tag % 4 + 1);
    ++written;
  }
  dem->endWrite(written);
  EXPECT_EQ(demChecksForces(*dem, 2, maxTag(2), 0, 2), 0);
  dem->finish();
  EXPECT_EQ(reap(rank1), 0);
  EXPECT_EQ(reap(cfd), 0);
}

/// Measures how long after `victim` is killed the survivor's wait throws.
struct Detection {
  double latencyMs = -1.0;
  std::string message;
  PeerFailure::Kind kind = PeerFailure::Kind::Finished;
};

Detection killDuringWait(ExchangeChannel& survivor, pid_t victim) {
  Detection detection;
  Clock::time_point killedAt;
  std::thread killer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    killedAt = Clock::now();
    kill(victim, SIGKILL);
  });
  try {
    survivor.awaitPeer();
  } catch (const PeerFailure& failure) {
    detection.latencyMs =
        std::chrono::duration<double, std::milli>(Clock::now() - killedAt).count();
    detection.message = failure.what();
    detection.kind = failure.kind();
  }
  killer.join();
  return detection;
}

TEST_F(TwoProcesses, KilledCfdIsReportedWithinTheTimeoutAndTheSegmentIsRemoved) {
  const std::string name = uniqueName("killcfd");
  const ChannelOptions options = quickOptions();
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 64, options);
  const pid_t cfd = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, options);
    for (;;) {  // "solving the fluid": alive and beating, never answering
      channel->beat();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return 0;
  });
  demWrites(*dem, 1, 50, 0, 1);  // DEM step 100
  const Detection detection = killDuringWait(*dem, cfd);
  std::cout << "[ figure ] killed CFD peer detected after " << detection.latencyMs << " ms (poll "
            << options.pollInterval.count() << " ms, stall timeout " << options.stallTimeout.count()
            << " ms)\n";
  EXPECT_EQ(detection.kind, PeerFailure::Kind::Died) << detection.message;
  EXPECT_GE(detection.latencyMs, 0.0) << "no PeerFailure";
  EXPECT_LT(detection.latencyMs, options.stallTimeout.count() + 250.0);
  EXPECT_NE(detection.message.find("CFD side rank 0 (pid " + std::to_string(cfd) + ") died"),
            std::string::npos)
      << detection.message;
  EXPECT_NE(detection.message.find("DEM step 100"), std::string::npos) << detection.message;
  EXPECT_EQ(reap(cfd), -SIGKILL);
  dem.reset();
  EXPECT_FALSE(segmentExists(name)) << "the survivor must remove the segment";
}

TEST_F(TwoProcesses, KilledDemIsReportedToTheCfdSide) {
  const std::string name = uniqueName("killdem");
  const ChannelOptions options = quickOptions();
  // This time the CFD side creates: either side may.
  auto cfd = SharedMemoryChannel::create(name, {Side::Cfd, 0, 1}, kFields, 64, options);
  const pid_t dem = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Dem, 0, 1}, kFields, options);
    demWrites(*channel, 1, 50, 0, 1);
    channel->awaitPeer();
    for (;;) {  // "running the DEM steps" of the next interval
      channel->beat();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return 0;
  });
  ASSERT_TRUE(cfd->awaitPeer());
  cfd->beginWrite({1, 0.01}, 0);
  cfd->endWrite(0);
  const Detection detection = killDuringWait(*cfd, dem);
  std::cout << "[ figure ] killed DEM peer detected after " << detection.latencyMs << " ms\n";
  EXPECT_EQ(detection.kind, PeerFailure::Kind::Died) << detection.message;
  EXPECT_GE(detection.latencyMs, 0.0);
  EXPECT_LT(detection.latencyMs, options.stallTimeout.count() + 250.0);
  EXPECT_NE(detection.message.find("DEM side rank 0 (pid " + std::to_string(dem) + ")"),
            std::string::npos)
      << detection.message;
  EXPECT_NE(detection.message.find("DEM step 100"), std::string::npos) << detection.message;
  EXPECT_EQ(reap(dem), -SIGKILL);
  cfd.reset();
  EXPECT_FALSE(segmentExists(name));
}

TEST_F(TwoProcesses, StalledPeerIsReportedAfterTheStallTimeout) {
  const std::string name = uniqueName("stall");
  ChannelOptions options = quickOptions();
  options.stallTimeout = std::chrono::milliseconds(500);
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 64, options);
  const pid_t cfd = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, options);
    raise(SIGSTOP);  // frozen: alive, but no heartbeat any more
    return 0;
  });
  int status = 0;
  ASSERT_EQ(waitpid(cfd, &status, WUNTRACED), cfd);  // returns once the child stopped
  ASSERT_TRUE(WIFSTOPPED(status));
  const auto stoppedAt = Clock::now();
  demWrites(*dem, 1, 50, 0, 1);
  std::string message;
  PeerFailure::Kind kind = PeerFailure::Kind::Finished;
  try {
    dem->awaitPeer();
  } catch (const PeerFailure& failure) {
    message = failure.what();
    kind = failure.kind();
  }
  const double afterMs =
      std::chrono::duration<double, std::milli>(Clock::now() - stoppedAt).count();
  std::cout << "[ figure ] stalled peer reported " << afterMs << " ms after it stopped (timeout "
            << options.stallTimeout.count() << " ms)\n";
  EXPECT_EQ(kind, PeerFailure::Kind::Stalled) << message;
  EXPECT_LT(afterMs, options.stallTimeout.count() + 300.0);
  EXPECT_GT(afterMs, options.stallTimeout.count() - 200.0) << "reported too early";
  EXPECT_NE(message.find("(pid " + std::to_string(cfd) + ") stalled"), std::string::npos)
      << message;
  kill(cfd, SIGKILL);
  EXPECT_EQ(reap(cfd), -SIGKILL);
  dem.reset();
  EXPECT_FALSE(segmentExists(name));
}

TEST_F(TwoProcesses, PeerFailureReasonReachesTheOtherSide) {
  const std::string name = uniqueName("fail");
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 64, quickOptions());
  const pid_t cfd = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, quickOptions());
    channel->awaitPeer();
    channel->fail("drag model: voidage 0 in cell 17");
    return 0;
  });
  demWrites(*dem, 1, 50, 0, 1);
  try {
    dem->awaitPeer();
    ADD_FAILURE() << "no PeerFailure";
  } catch (const PeerFailure& failure) {
    EXPECT_EQ(failure.kind(), PeerFailure::Kind::Failed);
    EXPECT_EQ(failure.pid(), cfd);
    EXPECT_NE(std::string(failure.what()).find("voidage 0 in cell 17"), std::string::npos)
        << failure.what();
  }
  EXPECT_EQ(reap(cfd), 0);
}

TEST_F(TwoProcesses, MismatchedFieldSetIsRejectedByBothSides) {
  const std::string name = uniqueName("mismatch");
  const FieldSet offered{Field::Position, Field::FluidForce};
  const FieldSet expected{Field::Position, Field::Velocity, Field::FluidForce};
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, offered, 64, quickOptions());
  const pid_t parent = getpid();
  const pid_t cfd = spawn([&] {
    try {
      SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, expected, quickOptions());
    } catch (const LayoutMismatch& mismatch) {
      const std::string text = mismatch.what();
      const bool named =
          text.find("DEM side (pid " + std::to_string(parent) + ")") != std::string::npos;
      const bool listed = text.find("{position, velocity, fluidForce}") != std::string::npos;
      if (!named || !listed) std::fprintf(stderr, "%s\n", text.c_str());
      return named && listed ? 0 : 1;
    }
    return 2;
  });
  EXPECT_EQ(reap(cfd), 0);
  dem->beginWrite({100, 1e-4}, 10);
  dem->endWrite(0);
  try {
    dem->awaitPeer();
    ADD_FAILURE() << "no PeerFailure";
  } catch (const PeerFailure& failure) {
    EXPECT_EQ(failure.kind(), PeerFailure::Kind::Rejected);
    EXPECT_NE(std::string(failure.what()).find("CFD side (pid " + std::to_string(cfd) + ")"),
              std::string::npos)
        << failure.what();
  }
  dem.reset();
  EXPECT_FALSE(segmentExists(name));
}

// A writer makes the futex wake-up call only when its peer counts itself asleep (layout 2).
// Both sides here sleep at once (spin 0) and poll only every 2 s, and each side makes the
// other wait 20 ms: every wait ends in a futex sleep that only the writer's wake-up can cut
// short. 2 x 8 waits of 20 ms take about 0.35 s; one lost wake-up costs about 2 s more.
TEST_F(TwoProcesses, SleepingPeerIsWokenByTheWriterNotByItsPollTimeout) {
  const std::string name = uniqueName("wake");
  ChannelOptions options = quickOptions();
  options.spin = std::chrono::microseconds(0);
  options.pollInterval = std::chrono::milliseconds(2000);
  options.stallTimeout = std::chrono::milliseconds(8000);
  constexpr int kExchanges = 8;
  const auto pause = std::chrono::milliseconds(20);
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 8, options);
  const pid_t cfd = spawn([&] {
    auto channel = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, options);
    for (int k = 1; k <= kExchanges; ++k) {
      const auto stamp = channel->awaitPeer();
      if (!stamp || stamp->step != 100 * k) return 1;
      std::this_thread::sleep_for(pause);  // the DEM side falls asleep meanwhile
      channel->beginWrite({k, 0.0}, 0);
      channel->array<Field::FluidForce>()[1] = Vec3{double(k), 0.0, 0.0};
      channel->endWrite(1);
    }
    if (channel->awaitPeer()) return 2;
    channel->finish();
    return 0;
  });
  const auto start = Clock::now();
  for (int k = 1; k <= kExchanges; ++k) {
    std::this_thread::sleep_for(pause);  // the CFD side falls asleep meanwhile
    dem->beginWrite({100 * k, 0.0}, 1);
    dem->presence().mark(1);
    dem->endWrite(1);
    ASSERT_TRUE(dem->awaitPeer());
    ASSERT_EQ(dem->array<Field::FluidForce>()[1].x, double(k));
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  dem->finish();
  EXPECT_EQ(reap(cfd), 0);
  EXPECT_LT(elapsed, 2 * kExchanges * 0.020 + 1.5)
      << "a sleeping side waited out its 2 s poll: a wake-up was lost";
}

}  // namespace
}  // namespace idem::exchange
