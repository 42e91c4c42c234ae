// Lifetime of a segment: creation, stale leftovers, live owners, versions, cleanup.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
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
  options.stallTimeout = std::chrono::milliseconds(1000);
  options.attachTimeout = std::chrono::milliseconds(300);
  options.pollInterval = std::chrono::milliseconds(5);
  return options;
}

/// A child process running `body`, with a pipe on which it reports readiness (one byte)
/// and from which it reads the permission to go on.
struct Child {
  pid_t pid = -1;
  int toParent = -1;
  int toChild = -1;

  static Child run(const std::function<int(int ready, int proceed)>& body) {
    int up[2];
    int down[2];
    if (pipe(up) != 0 || pipe(down) != 0) std::abort();
    Child child;
    child.pid = fork();
    if (child.pid == 0) {
      alarm(15);
      close(up[0]);
      close(down[1]);
      int code = 100;
      try {
        code = body(up[1], down[0]);
      } catch (const std::exception& error) {
        std::fprintf(stderr, "child %d: %s\n", getpid(), error.what());
      }
      _exit(code);
    }
    close(up[1]);
    close(down[0]);
    child.toParent = up[0];
    child.toChild = down[1];
    return child;
  }
  bool awaitReady() const {
    char byte = 0;
    return read(toParent, &byte, 1) == 1;
  }
  void proceed() const {
    const char byte = 1;
    if (write(toChild, &byte, 1) != 1) std::perror("proceed");
  }
  int reap() const {
    int status = 0;
    waitpid(pid, &status, 0);
    close(toParent);
    close(toChild);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
};

void signalReady(int fd) {
  const char byte = 1;
  if (write(fd, &byte, 1) != 1) std::perror("ready");
}
void awaitProceed(int fd) {
  char byte = 0;
  if (read(fd, &byte, 1) != 1) std::perror("proceed");
}

bool segmentExists(const std::string& name) {
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  if (fd >= 0) close(fd);
  return fd >= 0;
}

const FieldSet kFields{Field::Position, Field::FluidForce};

class SegmentLifetime : public ::testing::Test {
 protected:
  void SetUp() override { alarm(20); }
  void TearDown() override { alarm(0); }
};

TEST_F(SegmentLifetime, SegmentOfACrashedRunIsReplaced) {
  const std::string name = uniqueName("crashed");
  const Child crashed = Child::run([&](int ready, int) {
    auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
    signalReady(ready);
    raise(SIGKILL);  // dies without any cleanup
    return 0;
  });
  ASSERT_TRUE(crashed.awaitReady());
  EXPECT_EQ(crashed.reap(), -SIGKILL);
  ASSERT_TRUE(segmentExists(name)) << "a SIGKILLed creator leaves its segment behind";
  const SegmentStatus before = inspectSegment(name);
  EXPECT_TRUE(before.stale);
  EXPECT_FALSE(before.creatorAlive);

  auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
  EXPECT_NE(channel->replacedStaleSegment().find("pid " + std::to_string(crashed.pid) + ", dead"),
            std::string::npos)
      << channel->replacedStaleSegment();
  const SegmentStatus after = inspectSegment(name);
  EXPECT_EQ(after.creatorPid, getpid());
  EXPECT_NE(after.incarnation, before.incarnation);
  EXPECT_FALSE(after.stale);
  channel->finish();
}

TEST_F(SegmentLifetime, FinishedSegmentOfALiveProcessIsReplacedAndNotRemovedByIt) {
  const std::string name = uniqueName("finished");
  const Child old = Child::run([&](int ready, int proceed) {
    auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
    channel->finish();
    signalReady(ready);
    awaitProceed(proceed);
    channel.reset();  // must not unlink the newer segment that now has this name
    return 0;
  });
  ASSERT_TRUE(old.awaitReady());
  EXPECT_TRUE(inspectSegment(name).stale);
  auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
  EXPECT_FALSE(channel->replacedStaleSegment().empty());
  old.proceed();
  EXPECT_EQ(old.reap(), 0);
  EXPECT_TRUE(segmentExists(name)) << "the old run removed the new run's segment";
  EXPECT_EQ(inspectSegment(name).creatorPid, getpid());
  channel->finish();
}

TEST_F(SegmentLifetime, SegmentOfALiveRunIsRefused) {
  const std::string name = uniqueName("live");
  const Child owner = Child::run([&](int ready, int proceed) {
    auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
    signalReady(ready);
    awaitProceed(proceed);
    channel->finish();
    return 0;
  });
  ASSERT_TRUE(owner.awaitReady());
  try {
    SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
    ADD_FAILURE() << "a live segment was taken over";
  } catch (const SegmentInUse& refused) {
    EXPECT_NE(std::string(refused.what()).find("pid " + std::to_string(owner.pid) + ", alive"),
              std::string::npos)
        << refused.what();
  }
  // Attaching as the rank that the live owner already is: refused as well.
  EXPECT_THROW(SharedMemoryChannel::open(name, {Side::Dem, 0, 1}, kFields, quickOptions()),
               SegmentInUse);
  owner.proceed();
  EXPECT_EQ(owner.reap(), 0);
  EXPECT_FALSE(segmentExists(name));
}

TEST_F(SegmentLifetime, OtherLayoutVersionIsRejectedAndReportedToTheCreator) {
  const std::string name = uniqueName("version");
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32, quickOptions());
  {
    // Pretend a future build created it: the version lives at byte 8 of the stable prefix.
    const int fd = shm_open(name.c_str(), O_RDWR, 0);
    ASSERT_GE(fd, 0);
    void* prefix = mmap(nullptr, 64, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    ASSERT_NE(prefix, MAP_FAILED);
    const std::uint32_t future = 99;
    std::memcpy(static_cast<char*>(prefix) + 8, &future, sizeof future);
    munmap(prefix, 64);
    close(fd);
  }
  try {
    SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, quickOptions());
    ADD_FAILURE() << "a segment of another layout version was accepted";
  } catch (const LayoutMismatch& mismatch) {
    const std::string text = mismatch.what();
    EXPECT_NE(text.find("layout version 99"), std::string::npos) << text;
    EXPECT_NE(text.find("DEM side (pid " + std::to_string(getpid()) + ")"), std::string::npos)
        << text;
  }
  dem->beginWrite({7, 0.0}, 1);
  dem->endWrite(0);
  const auto started = Clock::now();
  try {
    dem->awaitPeer();
    ADD_FAILURE() << "the creator did not learn of the rejection";
  } catch (const PeerFailure& failure) {
    EXPECT_EQ(failure.kind(), PeerFailure::Kind::Rejected) << failure.what();
    EXPECT_NE(std::string(failure.what()).find("speaks layout version"), std::string::npos)
        << failure.what();
  }
  EXPECT_LT(Clock::now() - started, std::chrono::milliseconds(200));
}

TEST_F(SegmentLifetime, PeerThatNeverAttachesIsReportedAfterTheAttachTimeout) {
  const std::string name = uniqueName("alone");
  auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32, quickOptions());
  dem->beginWrite({1, 0.0}, 1);
  dem->endWrite(0);
  const auto started = Clock::now();
  try {
    dem->awaitPeer();
    ADD_FAILURE() << "waited for a peer that never came";
  } catch (const PeerFailure& failure) {
    EXPECT_EQ(failure.kind(), PeerFailure::Kind::NeverAttached);
    EXPECT_NE(std::string(failure.what()).find("CFD side never attached"), std::string::npos)
        << failure.what();
  }
  EXPECT_LT(Clock::now() - started, std::chrono::milliseconds(800));
}

TEST_F(SegmentLifetime, OpeningWithoutCreatorTimesOut) {
  const std::string name = uniqueName("nobody");
  const auto started = Clock::now();
  try {
    SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, quickOptions());
    ADD_FAILURE() << "opened a segment nobody created";
  } catch (const ExchangeError& error) {
    EXPECT_NE(std::string(error.what()).find("is the DEM side running"), std::string::npos)
        << error.what();
  }
  EXPECT_LT(Clock::now() - started, std::chrono::milliseconds(800));
}

TEST_F(SegmentLifetime, OpenerWaitsForTheCreator) {
  const std::string name = uniqueName("late");
  ChannelOptions options = quickOptions();
  options.attachTimeout = std::chrono::milliseconds(3000);
  const Child late = Child::run([&](int, int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    auto dem = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32, options);
    dem->beginWrite({1, 0.0}, 1);
    dem->endWrite(0);
    return dem->awaitPeer() ? 0 : 1;
  });
  auto cfd = SharedMemoryChannel::open(name, {Side::Cfd, 0, 1}, kFields, options);
  ASSERT_TRUE(cfd->awaitPeer());
  cfd->beginWrite({1, 0.0}, 0);
  cfd->endWrite(0);
  EXPECT_EQ(late.reap(), 0);
  cfd.reset();
  EXPECT_FALSE(segmentExists(name));
}

TEST_F(SegmentLifetime, SegmentIsRemovedWhenTheOwnerUnwindsFromAnException) {
  const std::string name = uniqueName("unwind");
  try {
    auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, kFields, 32);
    ASSERT_TRUE(segmentExists(name));
    throw std::runtime_error("a LIGGGHTS error");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(segmentExists(name));
  errno = 0;
  EXPECT_LT(shm_open(name.c_str(), O_RDONLY, 0), 0);
  EXPECT_EQ(errno, ENOENT);
}

TEST_F(SegmentLifetime, LauncherCleanupRemovesALeftover) {
  const std::string name = uniqueName("launcher");
  const Child crashed = Child::run([&](int ready, int) {
    auto channel = SharedMemoryChannel::create(name, {Side::Cfd, 0, 1}, kFields, 32);
    signalReady(ready);
    raise(SIGKILL);
    return 0;
  });
  ASSERT_TRUE(crashed.awaitReady());
  crashed.reap();
  ASSERT_TRUE(segmentExists(name));
  EXPECT_TRUE(removeSegment(name));
  EXPECT_FALSE(segmentExists(name));
  EXPECT_FALSE(removeSegment(name));
}

}  // namespace
}  // namespace idem::exchange
