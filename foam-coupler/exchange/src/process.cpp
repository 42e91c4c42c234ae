#include "process.h"

#include "idem/exchange/channel.h"

#include <linux/futex.h>
#include <signal.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace idem::exchange::detail {
namespace {

struct ProcStat {
  bool exists = false;
  char state = '?';
  std::uint64_t startTicks = 0;
};

// /proc/<pid>/stat: "pid (comm) S ppid ... starttime(22) ...". comm may contain spaces
// and parentheses, so parse from the last ')'.
ProcStat readProcStat(int pid) {
  ProcStat stat;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!in) return stat;
  std::string line;
  std::getline(in, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return stat;
  std::istringstream fields(line.substr(close + 1));
  std::string token;
  for (int field = 3; fields >> token; ++field) {
    if (field == 3) stat.state = token.empty() ? '?' : token[0];
    if (field == 22) {
      stat.startTicks = std::stoull(token);
      break;
    }
  }
  stat.exists = true;
  return stat;
}

}  // namespace

ProcessIdentity currentProcess() {
  const int pid = static_cast<int>(getpid());
  return {pid, readProcStat(pid).startTicks};
}

bool isAlive(ProcessIdentity process) {
  if (process.pid <= 0) return false;
  const ProcStat stat = readProcStat(process.pid);
  if (!stat.exists) {
    // No /proc (or another pid namespace): fall back on kill(pid, 0).
    return kill(process.pid, 0) == 0 || errno == EPERM;
  }
  // A zombie has stopped for good; it only waits for its parent to reap it.
  if (stat.state == 'Z' || stat.state == 'X' || stat.state == 'x') return false;
  return process.startTicks == 0 || stat.startTicks == process.startTicks;
}

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected,
               std::chrono::nanoseconds timeout) {
  const auto ns = timeout.count() > 0 ? timeout.count() : 1;
  timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  // Not FUTEX_PRIVATE_FLAG: the word is shared between processes.
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, expected, &ts, nullptr,
          0);
}

void futexWakeAll(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE, INT_MAX, nullptr, nullptr,
          0);
}

}  // namespace idem::exchange::detail

namespace idem::exchange {

int launcherPeerPid() {
  const char* text = std::getenv("IDEM_PEER_PID");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long pid = std::strtol(text, &end, 10);
  return (*end == '\0' && pid > 0 && pid <= INT_MAX) ? static_cast<int>(pid) : 0;
}

bool launcherPeerExited() {
  const int pid = launcherPeerPid();
  return pid > 0 && !detail::isAlive({pid, 0});
}

}  // namespace idem::exchange
