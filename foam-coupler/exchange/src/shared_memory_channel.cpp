#include "idem/exchange/shared_memory_channel.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <random>
#include <thread>

#include "process.h"
#include "segment_header.h"

namespace idem::exchange {

using detail::ArrayDescriptor;
using detail::kHeaderBytes;
using detail::kLayoutVersion;
using detail::kMagic;
using detail::kMaxRanksPerSide;
using detail::monotonicNs;
using detail::ProcessIdentity;
using detail::RankSlot;
using detail::SegmentHeader;
using detail::SideBlock;
using detail::StablePrefix;

const char* sideName(Side side) { return side == Side::Dem ? "DEM" : "CFD"; }

std::string stateName(Side side, SideState state) {
  switch (state) {
    case SideState::Absent:
      return "absent";
    case SideState::Starting:
      return "starting";
    case SideState::Ready:
      return "ready";
    case SideState::Written:
      return side == Side::Dem ? "dem-written" : "cfd-written";
    case SideState::Finished:
      return "finished";
    case SideState::Failed:
      return "failed";
  }
  return "unknown";
}

namespace {

constexpr std::int64_t kNsPerMs = 1000000;
// How long a segment without a complete header is given to be a creation in progress
// before it counts as the debris of a creator that died half-way.
constexpr std::int64_t kHeaderGraceNs = 500 * kNsPerMs;

// One iteration of a spin wait: tells the core (and a hyper-threaded sibling) that this
// is a busy loop.
inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

std::string errnoText(const std::string& what, const std::string& name) {
  return what + " " + name + ": " + std::strerror(errno);
}

void validateName(const std::string& name) {
  const bool ok = name.size() >= 2 && name.size() <= NAME_MAX && name[0] == '/' &&
                  name.find('/', 1) == std::string::npos;
  if (!ok) {
    throw ExchangeError("invalid shared-memory segment name '" + name +
                        "': it must be '/' followed by 1.." + std::to_string(NAME_MAX - 1) +
                        " characters without '/' (use segmentNameFor(case))");
  }
}

void validateParticipant(const Participant& who) {
  if (who.ranks < 1 || who.ranks > kMaxRanksPerSide || who.rank < 0 || who.rank >= who.ranks) {
    throw ExchangeError(std::string("invalid ") + sideName(who.side) + " rank " +
                        std::to_string(who.rank) + " of " + std::to_string(who.ranks) + " (1 to " +
                        std::to_string(kMaxRanksPerSide) + " ranks per side)");
  }
}

std::string seconds(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", static_cast<double>(ns) * 1e-9);
  return text;
}

std::uint64_t randomIncarnation() {
  std::random_device device;
  std::uint64_t value = (std::uint64_t{device()} << 32) ^ device();
  value ^= static_cast<std::uint64_t>(monotonicNs()) * 0x9E3779B97F4A7C15ULL;
  value ^= static_cast<std::uint64_t>(getpid());
  return value == 0 ? 1 : value;
}

SideState loadState(const SideBlock& block) {
  return static_cast<SideState>(block.state.load(std::memory_order_acquire));
}

std::string failureText(const SideBlock& block) {
  if (block.failureReady.load(std::memory_order_acquire) == 0) return "no reason given";
  return std::string(block.failure, strnlen(block.failure, detail::kFailureChars));
}

/// A read-only look at the header of segment `name`, for inspection and stale checks.
class HeaderPeek {
 public:
  explicit HeaderPeek(const std::string& name) {
    fd_ = shm_open(name.c_str(), O_RDONLY, 0);
    if (fd_ < 0) return;
    struct stat st {};
    if (fstat(fd_, &st) != 0) return;
    bytes_ = static_cast<std::size_t>(st.st_size);
    mapped_ = std::min(bytes_, kHeaderBytes);
    if (mapped_ < sizeof(StablePrefix)) return;
    void* address = mmap(nullptr, mapped_, PROT_READ, MAP_SHARED, fd_, 0);
    if (address == MAP_FAILED) {
      mapped_ = 0;
      return;
    }
    address_ = address;
  }
  ~HeaderPeek() {
    if (address_ != nullptr) munmap(address_, mapped_);
    if (fd_ >= 0) close(fd_);
  }
  HeaderPeek(const HeaderPeek&) = delete;
  HeaderPeek& operator=(const HeaderPeek&) = delete;

  bool exists() const { return fd_ >= 0; }
  std::size_t bytes() const { return bytes_; }
  const StablePrefix* prefix() const {
    const auto* p = static_cast<const StablePrefix*>(address_);
    return p != nullptr && p->magic.load(std::memory_order_acquire) == kMagic ? p : nullptr;
  }
  /// The full header, only if it is of this build's layout version and fully mapped.
  const SegmentHeader* header() const {
    const StablePrefix* p = prefix();
    if (p == nullptr || p->layoutVersion != kLayoutVersion || mapped_ < kHeaderBytes) {
      return nullptr;
    }
    return static_cast<const SegmentHeader*>(address_);
  }

 private:
  int fd_ = -1;
  std::size_t bytes_ = 0;
  std::size_t mapped_ = 0;
  void* address_ = nullptr;
};

SegmentStatus describe(const std::string& name, const HeaderPeek& peek) {
  SegmentStatus status;
  status.exists = peek.exists();
  if (!status.exists) {
    status.description = "segment " + name + " does not exist";
    return status;
  }
  status.bytes = peek.bytes();
  const StablePrefix* prefix = peek.prefix();
  if (prefix == nullptr) {
    status.stale = true;  // the caller decides after a grace period (creation in progress)
    status.description = "segment " + name + " (" + std::to_string(status.bytes) +
                         " bytes) has no complete iDEM header";
    return status;
  }
  status.valid = true;
  status.layoutVersion = prefix->layoutVersion;
  status.creatorPid = prefix->creatorPid;
  status.creatorSide = static_cast<Side>(prefix->creatorSide);
  status.incarnation = prefix->incarnation;
  status.creatorAlive = detail::isAlive({prefix->creatorPid, prefix->creatorStartTicks});
  status.description =
      "segment " + name + " (layout version " + std::to_string(status.layoutVersion) +
      ", created by the " + sideName(status.creatorSide) + " side, pid " +
      std::to_string(status.creatorPid) + ", " + (status.creatorAlive ? "alive" : "dead");
  status.stale = !status.creatorAlive;
  if (const SegmentHeader* header = peek.header()) {
    for (Side side : {Side::Dem, Side::Cfd}) {
      const SideState state = loadState(header->sides[static_cast<int>(side)]);
      status.description += std::string("; ") + sideName(side) + " " + stateName(side, state);
      if (state == SideState::Finished || state == SideState::Failed) status.stale = true;
    }
  }
  status.description += ")";
  return status;
}

/// Inspects `name`, giving a header that is still being written a short grace period.
SegmentStatus inspectPatiently(const std::string& name) {
  const std::int64_t giveUp = monotonicNs() + kHeaderGraceNs;
  for (;;) {
    SegmentStatus status = inspectSegment(name);
    if (!status.exists || status.valid || monotonicNs() > giveUp) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

/// Unlinks `name` only if it is still the segment with `incarnation` (not a newer run's).
bool unlinkIncarnation(const std::string& name, std::uint64_t incarnation) {
  bool same = false;
  {
    HeaderPeek peek(name);
    if (!peek.exists()) return false;
    const auto* raw = peek.prefix();
    same = raw == nullptr ? incarnation == 0 : raw->incarnation == incarnation;
  }
  return same && shm_unlink(name.c_str()) == 0;
}

}  // namespace

SegmentStatus inspectSegment(const std::string& name) {
  validateName(name);
  HeaderPeek peek(name);
  return describe(name, peek);
}

std::optional<FieldSet> offeredFields(const std::string& name) {
  validateName(name);
  HeaderPeek peek(name);
  const SegmentHeader* header = peek.header();
  if (header == nullptr) return std::nullopt;
  if (describe(name, peek).stale) return std::nullopt;
  return FieldSet::fromMask(header->fieldMask);
}

bool rejectSegment(const std::string& name, Participant who, const std::string& reason) {
  validateName(name);
  validateParticipant(who);
  const int fd = shm_open(name.c_str(), O_RDWR, 0);
  if (fd < 0) return false;
  struct stat st {};
  if (fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) < kHeaderBytes) {
    close(fd);
    return false;
  }
  void* address = mmap(nullptr, kHeaderBytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (address == MAP_FAILED) return false;
  auto* header = static_cast<SegmentHeader*>(address);
  StablePrefix& prefix = header->prefix;
  bool told = false;
  if (prefix.magic.load(std::memory_order_acquire) == kMagic &&
      prefix.layoutVersion == kLayoutVersion && prefix.headerBytes == kHeaderBytes) {
    SideBlock& mine = header->sides[static_cast<int>(who.side)];
    std::int32_t none = 0;
    if (mine.failedRank.compare_exchange_strong(none, who.rank + 1)) {
      std::snprintf(mine.failure, sizeof mine.failure, "%s", reason.c_str());
      mine.failureReady.store(1, std::memory_order_release);
    }
    prefix.rejectedVersion.store(kLayoutVersion);
    prefix.rejectedBySide.store(static_cast<std::uint32_t>(who.side));
    prefix.rejectedByPid.store(getpid(), std::memory_order_release);
    // wake a creator sleeping on the peer's sequence word
    detail::futexWakeAll(mine.sequence);
    told = true;
  }
  munmap(address, kHeaderBytes);
  return told;
}

bool removeSegment(const std::string& name) {
  validateName(name);
  return shm_unlink(name.c_str()) == 0;
}

std::string segmentNameFor(std::string_view casePath) {
  std::string_view path = casePath;
  while (path.size() > 1 && path.back() == '/') path.remove_suffix(1);
  const auto slash = path.rfind('/');
  std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  std::string clean;
  for (char c : base.substr(0, 40)) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_';
    clean += plain ? c : '_';
  }
  if (clean.empty()) clean = "case";
  std::uint32_t hash = 2166136261u;  // FNV-1a, 32 bit
  for (char c : casePath) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 16777619u;
  }
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", hash);
  return "/idem." + clean + "." + hex;
}

// ---------------------------------------------------------------------------------------

SharedMemoryChannel::SharedMemoryChannel(std::string name, Participant who, FieldSet fields,
                                         ChannelOptions options, int fd)
    : name_(std::move(name)), who_(who), fields_(fields), options_(options), fd_(fd) {}

std::unique_ptr<SharedMemoryChannel> SharedMemoryChannel::create(const std::string& name,
                                                                 Participant who, FieldSet fields,
                                                                 AtomTag capacity,
                                                                 ChannelOptions options) {
  validateName(name);
  validateParticipant(who);
  if (who.rank != 0) {
    throw ExchangeError("only rank 0 of a side creates the segment; rank " +
                        std::to_string(who.rank) + " must open() it");
  }
  const std::int64_t rounded = roundCapacity(capacity);
  const std::size_t bytes = segmentBytes(fields, rounded);

  std::string replaced;
  int fd = -1;
  for (int attempt = 0; attempt < 4 && fd < 0; ++attempt) {
    fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
    if (fd >= 0) break;
    if (errno != EEXIST) throw ExchangeError(errnoText("cannot create segment", name));
    const SegmentStatus status = inspectPatiently(name);
    if (!status.exists) continue;  // removed meanwhile: try again
    if (!status.stale) {
      throw SegmentInUse(std::string(sideName(who.side)) + " side: " + status.description +
                         " belongs to a coupled run that is still running; stop that run "
                         "or give this case another name");
    }
    replaced = status.description;
    unlinkIncarnation(name, status.incarnation);
  }
  if (fd < 0) {
    throw ExchangeError("cannot create segment " + name +
                        ": it keeps reappearing while stale copies are removed");
  }

  // Until the magic is stored nobody else can use the segment; on any failure remove it.
  try {
    return initialise(std::unique_ptr<SharedMemoryChannel>(
                          new SharedMemoryChannel(name, who, fields, options, fd)),
                      rounded, bytes, replaced);
  } catch (...) {
    shm_unlink(name.c_str());
    throw;
  }
}

std::unique_ptr<SharedMemoryChannel> SharedMemoryChannel::initialise(
    std::unique_ptr<SharedMemoryChannel> channel, std::int64_t rounded, std::size_t bytes,
    const std::string& replaced) {
  const std::string& name = channel->name_;
  const int fd = channel->fd_;
  const Participant who = channel->who_;
  const FieldSet fields = channel->fields_;
  channel->incarnation_ = randomIncarnation();
  // Reserve the pages now: on a full /dev/shm this fails here with ENOSPC, instead of a
  // SIGBUS at the first write into a sparse page.
  if (const int error = posix_fallocate(fd, 0, static_cast<off_t>(bytes)); error != 0) {
    throw ExchangeError("cannot reserve " + std::to_string(bytes) + " bytes for segment " + name +
                        ": " + std::strerror(error) + " (is /dev/shm full?)");
  }
  channel->mapWhole(bytes);
  SegmentHeader* header = new (channel->header_) SegmentHeader();
  StablePrefix& prefix = header->prefix;
  const ProcessIdentity me = detail::currentProcess();
  prefix.layoutVersion = kLayoutVersion;
  prefix.headerBytes = static_cast<std::uint32_t>(kHeaderBytes);
  prefix.incarnation = channel->incarnation_;
  prefix.creatorPid = me.pid;
  prefix.creatorSide = static_cast<std::uint32_t>(who.side);
  prefix.creatorStartTicks = me.startTicks;
  header->fieldMask = fields.mask();
  header->createdNs = monotonicNs();
  header->capacity.store(rounded);
  header->totalBytes.store(bytes);
  for (int i = 0; i < kFieldCount; ++i) {
    const Field field = static_cast<Field>(i);
    ArrayDescriptor& array = header->arrays[i];
    array.field = static_cast<std::uint32_t>(i);
    array.elementBytes = traits(field).elementBytes;
    if (fields.contains(field)) {
      array.offset = arrayOffset(fields, rounded, field);
      array.bytes = arrayBytes(field, rounded);
    }
  }
  header->sides[static_cast<int>(who.side)].state.store(
      static_cast<std::uint32_t>(SideState::Starting));
  channel->mappedCapacity_ = rounded;
  channel->attach();
  // Last: from here on openers may use the segment.
  prefix.magic.store(kMagic, std::memory_order_release);
  channel->replaced_ = replaced;
  return channel;
}

std::unique_ptr<SharedMemoryChannel> SharedMemoryChannel::open(const std::string& name,
                                                               Participant who, FieldSet expected,
                                                               ChannelOptions options) {
  validateName(name);
  validateParticipant(who);
  const std::string me = std::string(sideName(who.side)) + " side rank " +
                         std::to_string(who.rank) + " (pid " + std::to_string(getpid()) + ")";
  const std::int64_t deadline = monotonicNs() + options.attachTimeout.count() * kNsPerMs;
  std::string waitedFor = "it does not exist";
  for (;; std::this_thread::sleep_for(options.pollInterval)) {
    if (monotonicNs() > deadline) {
      throw ExchangeError(me + ": no usable segment " + name + " within " +
                          seconds(options.attachTimeout.count() * kNsPerMs) + " (" + waitedFor +
                          "); is the " + sideName(peerOf(who.side)) +
                          " side running with the same case?");
    }
    const int fd = shm_open(name.c_str(), O_RDWR, 0);
    if (fd < 0) {
      if (errno != ENOENT) throw ExchangeError(errnoText("cannot open segment", name));
      if (launcherPeerExited()) {
        throw ExchangeError(me + ": the " + sideName(peerOf(who.side)) + " side (pid " +
                            std::to_string(launcherPeerPid()) +
                            ", IDEM_PEER_PID) exited before creating segment " + name);
      }
      waitedFor = "it does not exist";
      continue;
    }
    std::unique_ptr<SharedMemoryChannel> channel(
        new SharedMemoryChannel(name, who, expected, options, fd));
    struct stat st {};
    if (fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) < kHeaderBytes) {
      if (st.st_size >= static_cast<off_t>(sizeof(StablePrefix))) {
        // Possibly another layout version with a smaller header: look at the prefix.
        HeaderPeek peek(name);
        if (const StablePrefix* prefix = peek.prefix();
            prefix != nullptr && prefix->layoutVersion != kLayoutVersion) {
          throw LayoutMismatch(me + ": segment " + name + " has layout version " +
                               std::to_string(prefix->layoutVersion) + " (created by the " +
                               sideName(static_cast<Side>(prefix->creatorSide)) + " side, pid " +
                               std::to_string(prefix->creatorPid) +
                               "); this build speaks version " + std::to_string(kLayoutVersion));
        }
      }
      waitedFor = "its header is incomplete";
      continue;  // the unattached channel only unmaps and closes
    }
    channel->mapWhole(kHeaderBytes);
    SegmentHeader& header = *channel->header_;
    StablePrefix& prefix = header.prefix;
    if (prefix.magic.load(std::memory_order_acquire) != kMagic) {
      waitedFor = "its header is incomplete";
      continue;
    }
    const std::string creator = std::string("the ") +
                                sideName(static_cast<Side>(prefix.creatorSide)) + " side (pid " +
                                std::to_string(prefix.creatorPid) + ")";
    auto reject = [&](const std::string& why) {
      prefix.rejectedVersion.store(kLayoutVersion);
      prefix.rejectedBySide.store(static_cast<std::uint32_t>(who.side));
      prefix.rejectedByPid.store(getpid(), std::memory_order_release);
      return LayoutMismatch(me + ": " + why);
    };
    if (prefix.layoutVersion != kLayoutVersion || prefix.headerBytes != kHeaderBytes) {
      throw reject("segment " + name + " was created by " + creator + " with layout version " +
                   std::to_string(prefix.layoutVersion) + "; this build speaks version " +
                   std::to_string(kLayoutVersion));
    }
    const SegmentStatus status = describe(name, HeaderPeek(name));
    if (status.incarnation == prefix.incarnation && status.stale) {
      waitedFor = "only a stale one: " + status.description;
      continue;
    }
    const FieldSet offered = FieldSet::fromMask(header.fieldMask);
    if (offered != expected) {
      const std::string why = "segment " + name + " created by " + creator +
                              " carries the fields " + offered.toString() + ", but the " +
                              sideName(who.side) + " side expects " + expected.toString();
      SideBlock& mine = header.sides[static_cast<int>(who.side)];
      std::int32_t none = 0;
      if (mine.failedRank.compare_exchange_strong(none, who.rank + 1)) {
        std::snprintf(mine.failure, sizeof mine.failure, "%s", why.c_str());
        mine.failureReady.store(1, std::memory_order_release);
      }
      throw reject(why);
    }
    channel->incarnation_ = prefix.incarnation;
    const std::uint32_t generation = header.generation.load(std::memory_order_acquire);
    const std::size_t bytes = header.totalBytes.load(std::memory_order_acquire);
    const std::int64_t capacity = header.capacity.load(std::memory_order_acquire);
    channel->mapWhole(bytes);
    channel->mappedGeneration_ = generation;
    channel->mappedCapacity_ = capacity;
    for (int i = 0; i < kFieldCount; ++i) {
      const Field field = static_cast<Field>(i);
      const ArrayDescriptor& array = channel->header_->arrays[i];
      const std::size_t offset =
          expected.contains(field) ? arrayOffset(expected, capacity, field) : 0;
      if (array.offset != offset || array.elementBytes != traits(field).elementBytes) {
        throw LayoutMismatch(me + ": segment " + name + " describes array " + traits(field).name +
                             " at offset " + std::to_string(array.offset) +
                             ", this build expects " + std::to_string(offset));
      }
    }
    channel->attach();
    return channel;
  }
}

SharedMemoryChannel::~SharedMemoryChannel() {
  // A channel that never attached (open() still probing, or rejecting the segment) must
  // neither mark the segment failed nor remove it: it is somebody else's.
  if (header_ != nullptr && attached_) {
    if (!finished_ && !failed_) {
      markFailed(self() +
                 (std::uncaught_exceptions() > 0 ? " ended by an exception"
                                                 : " closed the channel before "
                                                   "finish()") +
                 " at " + where());
    }
    unlinkIfOurs();
  }
  if (header_ != nullptr) munmap(header_, mappedBytes_);
  if (fd_ >= 0) close(fd_);
}

void SharedMemoryChannel::mapWhole(std::size_t bytes) {
  void* address = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (address == MAP_FAILED) throw ExchangeError(errnoText("cannot map segment", name_));
  if (header_ != nullptr) munmap(header_, mappedBytes_);
  header_ = static_cast<SegmentHeader*>(address);
  mappedBytes_ = bytes;
}

void SharedMemoryChannel::refreshMapping() {
  const std::uint32_t generation = header_->generation.load(std::memory_order_acquire);
  if (generation == mappedGeneration_) return;
  const std::size_t bytes = header_->totalBytes.load(std::memory_order_acquire);
  const std::int64_t capacity = header_->capacity.load(std::memory_order_acquire);
  mapWhole(bytes);
  mappedGeneration_ = generation;
  mappedCapacity_ = capacity;
}

void SharedMemoryChannel::attach() {
  SideBlock& mine = header_->sides[static_cast<int>(who_.side)];
  std::uint32_t declared = 0;
  if (!mine.ranks.compare_exchange_strong(declared, static_cast<std::uint32_t>(who_.ranks)) &&
      declared != static_cast<std::uint32_t>(who_.ranks)) {
    throw LayoutMismatch(self() + ": another rank declared " + std::to_string(declared) +
                         " ranks for this side of segment " + name_ + ", this one " +
                         std::to_string(who_.ranks));
  }
  RankSlot& slot = mine.slots[who_.rank];
  const ProcessIdentity me = detail::currentProcess();
  std::int32_t holder = 0;
  if (!slot.pid.compare_exchange_strong(holder, me.pid)) {
    const bool alive = detail::isAlive({holder, slot.startTicks.load()});
    throw SegmentInUse(self() + ": segment " + name_ + " already has this rank attached (pid " +
                       std::to_string(holder) + ", " + (alive ? "alive" : "dead") +
                       "); every rank of a side attaches once per run");
  }
  slot.startTicks.store(me.startTicks);
  slot.heartbeatNs.store(monotonicNs(), std::memory_order_release);
  std::uint32_t absent = static_cast<std::uint32_t>(SideState::Absent);
  mine.state.compare_exchange_strong(absent, static_cast<std::uint32_t>(SideState::Ready));
  std::uint32_t starting = static_cast<std::uint32_t>(SideState::Starting);
  mine.state.compare_exchange_strong(starting, static_cast<std::uint32_t>(SideState::Ready));
  attachStartNs_ = monotonicNs();
  attached_ = true;
}

std::string SharedMemoryChannel::self() const {
  return std::string(sideName(who_.side)) + " side rank " + std::to_string(who_.rank) + " (pid " +
         std::to_string(getpid()) + ")";
}

std::string SharedMemoryChannel::where() const {
  char text[96];
  std::snprintf(text, sizeof text, "exchange %u (DEM step %lld, t = %g s)", currentExchange_,
                static_cast<long long>(demStamp_.step), demStamp_.time);
  return text;
}

bool SharedMemoryChannel::checkSide(Side side, const char* waitingFor) const {
  const SideBlock& block = header_->sides[static_cast<int>(side)];
  const StablePrefix& prefix = header_->prefix;
  const std::string name = sideName(side);
  auto failure = [&](PeerFailure::Kind kind, int pid, const std::string& what) {
    return PeerFailure(self() + ": " + what + " while " + waitingFor + " of " + where(), kind, side,
                       pid);
  };
  const int rejecter = prefix.rejectedByPid.load(std::memory_order_acquire);
  if (rejecter != 0 && static_cast<Side>(prefix.rejectedBySide.load()) == side) {
    const std::string why =
        block.failureReady.load(std::memory_order_acquire) != 0
            ? failureText(block)
            : "it speaks layout version " + std::to_string(prefix.rejectedVersion.load());
    throw failure(PeerFailure::Kind::Rejected, rejecter,
                  "the " + name + " side (pid " + std::to_string(rejecter) + ") rejected segment " +
                      name_ + ": " + why);
  }
  const SideState state = loadState(block);
  if (state == SideState::Failed) {
    const int rank = block.failedRank.load(std::memory_order_acquire) - 1;
    const int pid = rank >= 0 ? block.slots[rank].pid.load() : 0;
    throw failure(PeerFailure::Kind::Failed, pid,
                  "the " + name + " side rank " + std::to_string(rank) + " (pid " +
                      std::to_string(pid) + ") failed: " + failureText(block));
  }
  if (state == SideState::Finished) return true;
  const std::int64_t now = monotonicNs();
  const bool attachOverdue = now - attachStartNs_ > options_.attachTimeout.count() * kNsPerMs;
  const std::uint32_t ranks = block.ranks.load(std::memory_order_acquire);
  if (ranks == 0) {
    if (side != who_.side && launcherPeerExited()) {
      throw failure(PeerFailure::Kind::Died, launcherPeerPid(),
                    "the " + name + " side (pid " + std::to_string(launcherPeerPid()) +
                        ", IDEM_PEER_PID) exited before attaching to segment " + name_);
    }
    if (attachOverdue) {
      throw failure(PeerFailure::Kind::NeverAttached, 0,
                    "the " + name + " side never attached to segment " + name_ + " within " +
                        seconds(options_.attachTimeout.count() * kNsPerMs));
    }
    return false;
  }
  for (std::uint32_t rank = 0; rank < ranks; ++rank) {
    if (side == who_.side && static_cast<int>(rank) == who_.rank) continue;
    const RankSlot& slot = block.slots[rank];
    const int pid = slot.pid.load(std::memory_order_acquire);
    const std::string peer =
        "the " + name + " side rank " + std::to_string(rank) + " (pid " + std::to_string(pid) + ")";
    if (pid == 0) {
      if (attachOverdue) {
        throw failure(PeerFailure::Kind::NeverAttached, 0,
                      "the " + name + " side rank " + std::to_string(rank) +
                          " never attached within " +
                          seconds(options_.attachTimeout.count() * kNsPerMs));
      }
      continue;
    }
    if (slot.finished.load(std::memory_order_acquire) != 0) continue;
    if (!detail::isAlive({pid, slot.startTicks.load()})) {
      throw failure(PeerFailure::Kind::Died, pid, peer + " died");
    }
    const std::int64_t beat = slot.heartbeatNs.load(std::memory_order_acquire);
    if (beat != 0 && now - beat > options_.stallTimeout.count() * kNsPerMs) {
      throw failure(PeerFailure::Kind::Stalled, pid,
                    peer + " stalled: no heartbeat for " + seconds(now - beat) +
                        " (stall timeout " + seconds(options_.stallTimeout.count() * kNsPerMs) +
                        ")");
    }
  }
  return false;
}

template <class Ready>
bool SharedMemoryChannel::waitFor(std::atomic<std::uint32_t>& word, Ready ready, Side watched,
                                  const char* waitingFor, std::int64_t deadlineNs,
                                  std::atomic<std::uint32_t>* sleepers) {
  if (options_.spin.count() > 0 && !ready()) {
    // Most hand-overs of a running exchange complete within microseconds: poll the word
    // before paying for the liveness check (a /proc read) and a futex sleep and wake-up.
    const std::int64_t spinEnd = monotonicNs() + options_.spin.count() * 1000;
    do {
      for (int i = 0; i < 64; ++i) {
        if (ready()) return true;
        cpuRelax();
      }
    } while (monotonicNs() < spinEnd);
  }
  for (;;) {
    // Read the word before testing, so that a change after the test makes futexWait
    // return at once instead of sleeping a full poll interval.
    const std::uint32_t seen = word.load(std::memory_order_acquire);
    if (ready()) return true;
    beat();
    try {
      // A side that finished may have published what we wait for just before (its last
      // answer, then finish()): `finished` is final and seen after that store, so ask
      // again. Without this two DEM ranks could disagree on whether the last exchange was
      // answered, and part them in their next collective call.
      if (checkSide(watched, waitingFor)) return ready();
      if (deadlineNs > 0 && monotonicNs() > deadlineNs) {
        throw PeerFailure(self() + ": gave up after " +
                              seconds(options_.stallTimeout.count() * kNsPerMs) + " " + waitingFor +
                              " of " + where(),
                          PeerFailure::Kind::Stalled, watched, 0);
      }
    } catch (const PeerFailure& error) {
      markFailed(error.what());
      throw;
    }
    // seq_cst on both sides (here and in endWrite): either the writer sees this sleeper
    // and wakes it, or its new sequence came first and futexWait returns at once.
    if (sleepers != nullptr) sleepers->fetch_add(1, std::memory_order_seq_cst);
    detail::futexWait(word, seen, options_.pollInterval);
    if (sleepers != nullptr) sleepers->fetch_sub(1, std::memory_order_relaxed);
  }
}

void SharedMemoryChannel::beginWrite(StepStamp stamp, AtomTag maxTag) {
  if (phase_ == Phase::Writing) throw std::logic_error(self() + ": beginWrite() twice");
  if (finished_ || failed_) throw std::logic_error(self() + ": beginWrite() after the end");
  SideBlock& peer = header_->sides[static_cast<int>(peerOf(who_.side))];
  if (who_.side == Side::Dem) {
    // The CFD side must have answered every earlier exchange before the arrays change.
    const std::uint32_t need = completed_;
    const bool answered = waitFor(
        peer.sequence, [&] { return peer.sequence.load(std::memory_order_acquire) >= need; },
        Side::Cfd, "waiting for the fluid forces", 0, &peer.sleepers);
    if (!answered) {
      throw PeerFailure(self() + ": the CFD side finished without answering " + where(),
                        PeerFailure::Kind::Finished, Side::Cfd, 0);
    }
    refreshMapping();
    demStamp_ = stamp;
    currentExchange_ = completed_ + 1;
    if (maxTag > mappedCapacity_) growTo(maxTag);
  } else {
    if (peer.sequence.load(std::memory_order_acquire) < completed_ + 1) {
      throw std::logic_error(self() + ": beginWrite() before awaitPeer() returned data");
    }
    if (maxTag > mappedCapacity_) {
      throw std::logic_error(self() + ": only the DEM side grows the capacity");
    }
  }
  ownStamp_ = stamp;
  phase_ = Phase::Writing;
}

void SharedMemoryChannel::growTo(AtomTag maxTag) {
  const std::int64_t oldCapacity = mappedCapacity_;
  const std::int64_t newCapacity = roundCapacity(std::max(maxTag, oldCapacity + oldCapacity / 2));
  const std::uint32_t generation = mappedGeneration_;
  header_->growArrivals.fetch_add(1, std::memory_order_acq_rel);
  // Own-side barrier, bounded by the stall timeout: a DEM rank that never arrives (or
  // passes another maxTag) is a programming error, not a reason to hang.
  const std::int64_t deadline = monotonicNs() + options_.stallTimeout.count() * kNsPerMs;
  if (who_.rank != 0) {
    waitFor(
        header_->generation,
        [&] { return header_->generation.load(std::memory_order_acquire) > generation; }, Side::Dem,
        "waiting for DEM rank 0 to grow the segment (same maxTag on every rank?)", deadline);
    refreshMapping();
    return;
  }
  const std::uint32_t everyone = (generation + 1) * static_cast<std::uint32_t>(who_.ranks);
  waitFor(
      header_->growArrivals,
      [&] { return header_->growArrivals.load(std::memory_order_acquire) >= everyone; }, Side::Dem,
      "waiting for every DEM rank to reach the capacity growth", deadline);

  const std::size_t newBytes = segmentBytes(fields_, newCapacity);
  if (const int error = posix_fallocate(fd_, 0, static_cast<off_t>(newBytes)); error != 0) {
    const std::string why = self() + ": cannot grow segment " + name_ + " to " +
                            std::to_string(newBytes) + " bytes: " + std::strerror(error) +
                            " (is /dev/shm full?)";
    markFailed(why);
    throw ExchangeError(why);
  }
  mapWhole(newBytes);
  auto* base = reinterpret_cast<unsigned char*>(header_);
  // Last array first: every array moves up, and never over an array not yet moved.
  for (int i = kFieldCount - 1; i >= 0; --i) {
    const Field field = static_cast<Field>(i);
    if (!fields_.contains(field)) continue;
    const std::size_t from = arrayOffset(fields_, oldCapacity, field);
    const std::size_t to = arrayOffset(fields_, newCapacity, field);
    const std::size_t keep = arrayBytes(field, oldCapacity);
    std::memmove(base + to, base + from, keep);
    std::memset(base + to + keep, 0, arrayBytes(field, newCapacity) - keep);
    header_->arrays[i].offset = to;
    header_->arrays[i].bytes = arrayBytes(field, newCapacity);
  }
  header_->capacity.store(newCapacity, std::memory_order_release);
  header_->totalBytes.store(newBytes, std::memory_order_release);
  header_->generation.store(generation + 1, std::memory_order_release);
  detail::futexWakeAll(header_->generation);
  mappedGeneration_ = generation + 1;
  mappedCapacity_ = newCapacity;
}

void SharedMemoryChannel::endWrite(std::int64_t writtenParticles) {
  if (phase_ != Phase::Writing)
    throw std::logic_error(self() + ": endWrite() without beginWrite()");
  SideBlock& mine = header_->sides[static_cast<int>(who_.side)];
  mine.pendingParticles.fetch_add(writtenParticles, std::memory_order_acq_rel);
  const std::uint32_t everyone = (completed_ + 1) * static_cast<std::uint32_t>(who_.ranks);
  const std::uint32_t written = mine.ranksWritten.fetch_add(1, std::memory_order_acq_rel) + 1;
  ++completed_;
  phase_ = Phase::Idle;
  if (written == everyone) {
    // The last rank of this side publishes the exchange; every other rank's writes
    // happen-before its fetch_add above, hence before the release store below.
    mine.step.store(ownStamp_.step, std::memory_order_relaxed);
    mine.time.store(ownStamp_.time, std::memory_order_relaxed);
    const std::int64_t total = mine.pendingParticles.exchange(0, std::memory_order_acq_rel);
    if (who_.side == Side::Dem) header_->particleCount.store(total, std::memory_order_relaxed);
    mine.state.store(static_cast<std::uint32_t>(SideState::Written), std::memory_order_relaxed);
    mine.sequence.store(completed_, std::memory_order_seq_cst);
    if (mine.sleepers.load(std::memory_order_seq_cst) != 0) detail::futexWakeAll(mine.sequence);
  }
  beat();
}

std::optional<StepStamp> SharedMemoryChannel::awaitPeer() {
  if (phase_ == Phase::Writing) throw std::logic_error(self() + ": awaitPeer() while writing");
  const Side peerSide = peerOf(who_.side);
  SideBlock& peer = header_->sides[static_cast<int>(peerSide)];
  const std::uint32_t need = who_.side == Side::Dem ? completed_ : completed_ + 1;
  const bool arrived = waitFor(
      peer.sequence, [&] { return peer.sequence.load(std::memory_order_acquire) >= need; },
      peerSide,
      who_.side == Side::Dem ? "waiting for the fluid forces" : "waiting for the particles", 0,
      &peer.sleepers);
  if (!arrived) return std::nullopt;
  refreshMapping();  // may move header_: `peer` is stale from here on
  const SideBlock& answered = header_->sides[static_cast<int>(peerSide)];
  const StepStamp stamp{answered.step.load(std::memory_order_relaxed),
                        answered.time.load(std::memory_order_relaxed)};
  if (who_.side == Side::Cfd) {
    demStamp_ = stamp;
    currentExchange_ = need;
  }
  return stamp;
}

void SharedMemoryChannel::beat() {
  header_->sides[static_cast<int>(who_.side)].slots[who_.rank].heartbeatNs.store(
      monotonicNs(), std::memory_order_release);
}

void SharedMemoryChannel::finish() {
  if (finished_ || failed_) return;
  SideBlock& mine = header_->sides[static_cast<int>(who_.side)];
  mine.slots[who_.rank].finished.store(1, std::memory_order_release);
  const std::uint32_t done = mine.ranksFinished.fetch_add(1, std::memory_order_acq_rel) + 1;
  if (done == static_cast<std::uint32_t>(who_.ranks)) {
    mine.state.store(static_cast<std::uint32_t>(SideState::Finished), std::memory_order_release);
  }
  detail::futexWakeAll(mine.sequence);
  finished_ = true;
}

void SharedMemoryChannel::fail(const std::string& reason) { markFailed(reason); }

void SharedMemoryChannel::markFailed(const std::string& reason) noexcept {
  if (failed_ || header_ == nullptr || !attached_) return;
  failed_ = true;
  SideBlock& mine = header_->sides[static_cast<int>(who_.side)];
  std::int32_t none = 0;
  if (mine.failedRank.compare_exchange_strong(none, who_.rank + 1)) {
    std::snprintf(mine.failure, sizeof mine.failure, "%s", reason.c_str());
    mine.failureReady.store(1, std::memory_order_release);
  }
  mine.state.store(static_cast<std::uint32_t>(SideState::Failed), std::memory_order_release);
  // Wake whoever sleeps on a word this side would have changed.
  detail::futexWakeAll(mine.sequence);
  detail::futexWakeAll(header_->generation);
  detail::futexWakeAll(header_->growArrivals);
}

void SharedMemoryChannel::unlinkIfOurs() noexcept {
  try {
    unlinkIncarnation(name_, incarnation_);
  } catch (...) {
    // Cleanup must not throw from a destructor; the launcher's removeSegment() remains.
  }
}

std::int64_t SharedMemoryChannel::particleCount() const {
  return header_->particleCount.load(std::memory_order_relaxed);
}

RawArray SharedMemoryChannel::rawArray(Field field) {
  if (!fields_.contains(field)) {
    throw std::logic_error(self() + ": field " + traits(field).name +
                           " was not requested for segment " + name_ + " (fields " +
                           fields_.toString() + ")");
  }
  auto* base = reinterpret_cast<unsigned char*>(header_);
  return {base + arrayOffset(fields_, mappedCapacity_, field), mappedCapacity_,
          traits(field).elementBytes};
}

}  // namespace idem::exchange
