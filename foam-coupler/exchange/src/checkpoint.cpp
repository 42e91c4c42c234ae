#include "idem/exchange/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace idem::exchange {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what) { throw ExchangeError("checkpoint: " + what); }

// fsync works on a descriptor opened read-only, for files and directories alike (Linux)
void syncPath(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot open " + p.string() + ": " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail("fsync of " + p.string() + " failed: " + std::strerror(err));
}

long positiveInteger(const char* name, const char* text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || v <= 0)
    throw ExchangeError(std::string(name) + "='" + text + "': a positive integer is expected");
  return v;
}

}  // namespace

std::string CheckpointPlan::partDir(long exchange, Side side, bool temporary) const {
  char name[32];
  std::snprintf(name, sizeof name, "ckpt.%010ld", exchange);
  return (fs::path(dir) / name / (side == Side::Dem ? "dem" : "cfd")).string() +
         (temporary ? ".tmp" : "");
}

CheckpointPlan checkpointPlanFromEnvironment() {
  const char* every = std::getenv("IDEM_CHECKPOINT_EVERY");
  const char* dir = std::getenv("IDEM_CHECKPOINT_DIR");
  CheckpointPlan plan;
  if (!every && !dir) return plan;
  if (!every || !dir || !*dir)
    throw ExchangeError(
        "IDEM_CHECKPOINT_EVERY (coupling intervals) and IDEM_CHECKPOINT_DIR (a directory) go "
        "together; idem-run --checkpoint-every sets both");
  plan.every = positiveInteger("IDEM_CHECKPOINT_EVERY", every);
  plan.dir = dir;
  return plan;
}

long resumeExchangeFromEnvironment() {
  const char* k = std::getenv("IDEM_RESUME_EXCHANGE");
  return k ? positiveInteger("IDEM_RESUME_EXCHANGE", k) : -1;
}

std::string beginCheckpointPart(const CheckpointPlan& plan, long exchange, Side side) {
  const fs::path tmp = plan.partDir(exchange, side, true);
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec) || ec)
    fail("cannot create " + tmp.string() + ": " + ec.message());
  return tmp.string();
}

void commitCheckpointPart(const CheckpointPlan& plan, long exchange, Side side,
                          const std::vector<std::pair<std::string, std::string>>& facts) {
  const fs::path tmp = plan.partDir(exchange, side, true);
  const fs::path final = plan.partDir(exchange, side, false);
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  std::vector<fs::path> dirs{tmp};
  for (const auto& e : fs::recursive_directory_iterator(tmp)) {
    if (e.is_directory()) {
      dirs.push_back(e.path());
    } else {
      syncPath(e.path());
      files.emplace_back(fs::relative(e.path(), tmp).string(), e.file_size());
    }
  }
  std::sort(files.begin(), files.end());
  {
    std::ofstream m(tmp / "MANIFEST");
    m << "idem-checkpoint 1\n";
    for (const auto& [key, value] : facts) m << key << ' ' << value << '\n';
    for (const auto& [path, size] : files) m << "file " << size << ' ' << path << '\n';
    if (!m.flush()) fail("cannot write " + (tmp / "MANIFEST").string());
  }
  syncPath(tmp / "MANIFEST");
  for (const auto& d : dirs) syncPath(d);
  std::error_code ec;
  fs::remove_all(final, ec);
  fs::rename(tmp, final, ec);
  if (ec) fail("cannot rename " + tmp.string() + " to " + final.string() + ": " + ec.message());
  syncPath(final.parent_path());
  syncPath(final.parent_path().parent_path());
}

}  // namespace idem::exchange
