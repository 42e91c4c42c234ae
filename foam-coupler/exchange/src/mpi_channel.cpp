#include "idem/exchange/mpi_channel.h"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <thread>

#include "idem/exchange/mpi_world.h"
#include "process.h"

namespace idem::exchange {

namespace detail {

namespace {

constexpr int kTagHandshake = 21;  // offer (DEM rank 0 -> CFD), accept or reject (CFD -> DEM)
constexpr int kTagStream = 22;     // per exchange: particles, answers, finished, failed
constexpr int kTagBeat = 23;       // heartbeat
constexpr int kTagAck = 24;        // "got your failure / rejection"
constexpr int kTagPull = 25;       // "I am receiving your large message: keep it moving"
constexpr std::uint32_t kMagic = 0x694d5049;  // "iMPI"
constexpr std::uint32_t kProtocolVersion = 1;
constexpr std::int64_t kNsPerMs = 1000000;
constexpr std::int64_t kAckWaitNs = 2000 * kNsPerMs;
constexpr std::size_t kReasonChars = 1024;

struct Offer {
  std::uint32_t magic = kMagic;
  std::uint32_t version = kProtocolVersion;
  std::uint64_t fieldMask = 0;
  std::int64_t capacity = 0;
  std::int32_t ranks = 0;
  std::int32_t pid = 0;
  char address[256] = {};
};

enum : std::uint32_t { kAccept = 1, kReject = 2 };
struct Reply {
  std::uint32_t kind = kAccept;
  std::int32_t pid = 0;
  std::int32_t hasRegion = 0;
  std::int32_t unused = 0;
  Region region;
  char reason[kReasonChars] = {};
};

}  // namespace

enum : std::uint32_t { kData = 1, kFinished = 2, kFailed = 3 };
// (outside the unnamed namespace: MpiChannel::pack names it)
struct Header {
  std::uint32_t kind = kData;
  std::uint32_t exchange = 0;
  std::int64_t step = 0;
  double time = 0.0;
  std::int64_t count = 0;    // tags in this message
  std::int64_t written = 0;  // particles the sender wrote in this exchange (all its peers)
  std::int64_t maxTag = 0;
  std::int32_t pid = 0;
  std::uint32_t reasonBytes = 0;
};

namespace {

using Bytes = std::vector<unsigned char>;

std::string seconds(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", static_cast<double>(ns) * 1e-9);
  return text;
}

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls fast first, then sleeps longer and longer, up to the poll interval but at most 200 us:
// nothing wakes a sleeping rank when a message arrives, so the sleep is the latency a hand-over
// may gain (and a rendezvous of a large message needs both sides to poll several times).
constexpr std::int64_t kLongestSleepNs = 200000;
class Pause {
 public:
  explicit Pause(const ChannelOptions& o)
      : spinEnd_(monotonicNs() + o.spin.count() * 1000),
        longest_(std::min<std::int64_t>(o.pollInterval.count() * kNsPerMs, kLongestSleepNs)) {}
  void operator()() {
    if (monotonicNs() < spinEnd_) {
      for (int i = 0; i < 64; ++i) cpuRelax();
      return;
    }
    std::this_thread::sleep_for(std::chrono::nanoseconds(sleep_));
    sleep_ = std::min(2 * sleep_, std::max<std::int64_t>(longest_, 1000));
  }

 private:
  std::int64_t spinEnd_;
  std::int64_t longest_;
  std::int64_t sleep_ = 5000;
};

// Above this a message goes in pieces that move only while the sender calls MPI too (Open MPI's
// eager limits are 4-64 KiB): the receiver tells the sender (kTagPull) to poll without sleeping.
constexpr int kPullBytes = 16384;

// A message of `tag` from `source` into `into` (resized; its pages are reused from one exchange
// to the next: first touches of a fresh 100 MB buffer cost about a second here), if one has
// arrived. The receive itself is polled too, and given up after `limitNs` (a sender stopped in
// the middle of a large message).
bool receiveInto(MPI_Comm comm, int source, int tag, Bytes& into, int* from = nullptr,
                 std::int64_t limitNs = 60000 * kNsPerMs) {
  int flag = 0;
  MPI_Message message;
  MPI_Status status;
  MPI_Improbe(source, tag, comm, &flag, &message, &status);
  if (!flag) return false;
  int bytes = 0;
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  if (bytes > kPullBytes) {
    static const int pull = 1;
    MPI_Request notice;
    MPI_Isend(&pull, 1, MPI_INT, status.MPI_SOURCE, kTagPull, comm, &notice);
    MPI_Request_free(&notice);
  }
  into.resize(static_cast<std::size_t>(bytes));
  MPI_Request request;
  MPI_Imrecv(into.data(), bytes, MPI_BYTE, &message, &request);
  const std::int64_t end = monotonicNs() + limitNs;
  for (int done = 0; !done;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (!done && monotonicNs() > end) {
      throw ExchangeError("a message of " + std::to_string(bytes) + " bytes from rank " +
                          std::to_string(status.MPI_SOURCE) + " of the peer side was cut short: " +
                          "no progress for " + seconds(limitNs));
    }
  }
  if (from != nullptr) *from = status.MPI_SOURCE;
  return true;
}

std::optional<Bytes> tryReceive(MPI_Comm comm, int source, int tag, int* from = nullptr) {
  Bytes data;
  if (!receiveInto(comm, source, tag, data, from)) return std::nullopt;
  return data;
}

template <class T>
T readStruct(const Bytes& data, std::size_t at = 0) {
  T value{};
  if (data.size() >= at + sizeof(T)) std::memcpy(&value, data.data() + at, sizeof(T));
  return value;
}

template <class T>
void append(Bytes& data, const T* values, std::size_t n) {
  if (n == 0) return;
  const auto* p = reinterpret_cast<const unsigned char*>(values);
  data.insert(data.end(), p, p + n * sizeof(T));
}

// force.x of a tag sent to a CFD rank before its models answer: a NaN no arithmetic makes
// (payload 0x1dE0), so that the answer carries exactly the tags the models wrote.
constexpr std::uint64_t kUnansweredBits = 0x7ff80000000001deULL;
double unanswered() {
  double value;
  std::memcpy(&value, &kUnansweredBits, sizeof value);
  return value;
}
bool isUnanswered(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits == kUnansweredBits;
}

struct CachedOffer {
  std::optional<Offer> offer;
};
CachedOffer& cachedOffer() {
  static CachedOffer cache;
  return cache;
}

}  // namespace

struct PeerRank {
  int pid = 0;
  std::int64_t heardNs = 0;
  bool finished = false;
  bool failed = false;
};

// The messages between this rank and the peer side's ranks; outlives the channel until
// MPI_Finalize (which first takes in what the peer still sends until it finishes too).
struct MpiLink {
  MPI_Comm comm = MPI_COMM_NULL;
  Side side = Side::Dem;
  int rank = 0;
  int pid = 0;
  std::vector<PeerRank> peers;
  std::int64_t beatEveryNs = 0;
  std::int64_t stallNs = 0;
  std::int64_t lastBeatNs = 0;
  std::vector<Bytes> sendBuffers;  ///< control messages in flight
  std::vector<Bytes> outBuffers;   ///< per peer rank: this exchange's stream message to it
  std::vector<Bytes> inBuffers;    ///< per peer rank: its latest stream message
  std::vector<MPI_Request> sendRequests;
  std::vector<int> sendDestinations;
  std::vector<std::int64_t> pullsExpected;  ///< per peer rank: large messages sent to it
  std::vector<std::int64_t> pullsReceived;  ///< per peer rank: its pull notices
  std::vector<std::int64_t> batchPulls;     ///< per peer rank: large messages still in flight

  int peerRanks() const { return static_cast<int>(peers.size()); }
  std::string peerName(int r) const {
    return std::string("the ") + sideName(peerOf(side)) + " side rank " + std::to_string(r) +
           " (pid " + std::to_string(peers[r].pid) + ")";
  }
  void heard(int r) { peers[r].heardNs = monotonicNs(); }

  /// Sends outBuffers[dest] (kept: it must not change until sendsDone()).
  void sendStream(int dest) {
    const Bytes& bytes = outBuffers[dest];
    if (bytes.size() > static_cast<std::size_t>(kPullBytes)) {
      pullsExpected.resize(peers.size(), 0);
      batchPulls.resize(peers.size(), 0);
      ++pullsExpected[dest];
      ++batchPulls[dest];
    }
    sendDestinations.push_back(dest);
    sendRequests.emplace_back();
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, kTagStream, comm,
              &sendRequests.back());
  }

  void send(int dest, int tag, Bytes bytes) {
    sendBuffers.push_back(std::move(bytes));
    sendDestinations.push_back(dest);
    sendRequests.emplace_back();
    MPI_Isend(sendBuffers.back().data(), static_cast<int>(sendBuffers.back().size()), MPI_BYTE,
              dest, tag, comm, &sendRequests.back());
  }
  /// Frees what the peer has received; true when nothing is in flight.
  bool sendsDone() {
    if (sendRequests.empty()) return true;
    int done = 0;
    MPI_Testall(static_cast<int>(sendRequests.size()), sendRequests.data(), &done,
                MPI_STATUSES_IGNORE);
    if (!done) return false;
    sendRequests.clear();
    sendBuffers.clear();
    sendDestinations.clear();
    batchPulls.assign(batchPulls.size(), 0);
    return true;
  }

  /// Waits until the peer has taken everything sent (a large message moves only while both
  /// sides call MPI: the receiver is waiting for it, so this is short). Throws PeerFailure if a
  /// receiving rank is silent for the stall timeout.
  void completeSends(const ChannelOptions& options,
                     const std::function<std::string(const char*)>& context) {
    Pause pause(options);
    pullsExpected.resize(peers.size(), 0);
    pullsReceived.resize(peers.size(), 0);
    batchPulls.resize(peers.size(), 0);
    // notices of messages sent before this batch are stale (MPI keeps one sender's order)
    std::vector<std::int64_t> stale(peers.size());
    for (std::size_t r = 0; r < peers.size(); ++r) stale[r] = pullsExpected[r] - batchPulls[r];
    bool pulled = false;  // a receiver is taking a large message: poll without sleeping
    while (!sendsDone()) {
      int from = 0;
      while (tryReceive(comm, MPI_ANY_SOURCE, kTagPull, &from)) {
        heard(from);
        pulled = pulled || ++pullsReceived[from] > stale[from];
      }
      if (!pulled) {
        sendBeats();
        drainBeats();
      }
      const std::int64_t now = monotonicNs();
      for (std::size_t k = 0; k < sendRequests.size(); ++k) {
        const int r = sendDestinations[k];
        int done = 0;
        if (sendRequests[k] != MPI_REQUEST_NULL) MPI_Test(&sendRequests[k], &done, MPI_STATUS_IGNORE);
        if (sendRequests[k] == MPI_REQUEST_NULL || now - peers[r].heardNs <= stallNs) continue;
        throw PeerFailure(context("stalled") + ": " + peerName(r) + " took nothing for " +
                              seconds(now - peers[r].heardNs) + " (stall timeout " +
                              seconds(stallNs) + ")",
                          PeerFailure::Kind::Stalled, peerOf(side), peers[r].pid);
      }
      if (pulled) cpuRelax(); else pause();
    }
  }

  void drainBeats() {
    int from = 0;
    while (auto beat = tryReceive(comm, MPI_ANY_SOURCE, kTagBeat, &from)) heard(from);
  }
  void sendBeats() {
    const std::int64_t now = monotonicNs();
    if (now - lastBeatNs < beatEveryNs) return;
    lastBeatNs = now;
    sendsDone();
    for (int r = 0; r < peerRanks(); ++r) {
      if (peers[r].finished || peers[r].failed) continue;
      MPI_Request request;
      MPI_Isend(&pid, 1, MPI_INT, r, kTagBeat, comm, &request);
      MPI_Request_free(&request);
    }
    drainBeats();
  }
  void acknowledge(int r) {
    MPI_Request request;
    MPI_Isend(&pid, 1, MPI_INT, r, kTagAck, comm, &request);
    MPI_Request_free(&request);
  }
  /// Waits up to kAckWaitNs for every rank in `waiting` to acknowledge.
  void awaitAcks(std::vector<bool> waiting) {
    const std::int64_t end = monotonicNs() + kAckWaitNs;
    int from = 0;
    while (std::find(waiting.begin(), waiting.end(), true) != waiting.end() &&
           monotonicNs() < end) {
      if (tryReceive(comm, MPI_ANY_SOURCE, kTagAck, &from)) {
        waiting[from] = false;
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
  }

  /// The failure in a stream message from rank r, thrown after acknowledging it.
  [[noreturn]] void peerFailed(int r, const Bytes& message, const Header& header,
                               const std::string& context) {
    peers[r].failed = true;
    acknowledge(r);
    const std::size_t at = sizeof(Header);
    std::string reason = "no reason given";
    if (header.reasonBytes > 0 && message.size() >= at + header.reasonBytes) {
      reason.assign(reinterpret_cast<const char*>(message.data() + at), header.reasonBytes);
    }
    throw PeerFailure(context + ": " + peerName(r) + " failed: " + reason,
                      PeerFailure::Kind::Failed, peerOf(side), peers[r].pid);
  }

  /// One stream message from every peer rank, into inBuffers. `context` names this rank, what
  /// it waits for and where. Throws PeerFailure on a failed or stalled peer rank.
  void receiveFromAll(const ChannelOptions& options,
                      const std::function<std::string(const char*)>& context) {
    inBuffers.resize(peers.size());
    std::vector<bool> got(peers.size(), false);
    int left = peerRanks();
    Pause pause(options);
    while (left > 0) {
      bool progress = false;
      for (int r = 0; r < peerRanks(); ++r) {
        if (got[r] || !receiveInto(comm, r, kTagStream, inBuffers[r], nullptr, stallNs)) continue;
        heard(r);
        const auto header = readStruct<Header>(inBuffers[r]);
        if (header.pid != 0) peers[r].pid = header.pid;
        if (header.kind == kFailed) peerFailed(r, inBuffers[r], header, context("failed"));
        got[r] = true;
        --left;
        progress = true;
      }
      sendsDone();  // our own large sends progress only while we call MPI
      if (left == 0 || progress) continue;
      sendBeats();
      drainBeats();
      const std::int64_t now = monotonicNs();
      for (int r = 0; r < peerRanks(); ++r) {
        if (got[r] || now - peers[r].heardNs <= stallNs) continue;
        throw PeerFailure(context("stalled") + ": " + peerName(r) + " stalled: nothing heard for " +
                              seconds(now - peers[r].heardNs) + " (stall timeout " +
                              seconds(stallNs) + ")",
                          PeerFailure::Kind::Stalled, peerOf(side), peers[r].pid);
      }
      pause();
    }
  }

  /// At MPI_Finalize: takes in what the peer still sends until every peer rank finished (or
  /// failed, or stalled), so that its last sends complete and the job's fence is reached.
  void drainUntilPeerFinished(const ChannelOptions& options) {
    Pause pause(options);
    auto open = [&] {
      return std::any_of(peers.begin(), peers.end(),
                         [](const PeerRank& p) { return !p.finished && !p.failed; });
    };
    while (open() || !sendsDone()) {
      int from = 0;
      if (auto message = tryReceive(comm, MPI_ANY_SOURCE, kTagStream, &from)) {
        heard(from);
        const auto header = readStruct<Header>(*message);
        if (header.kind == kFinished) peers[from].finished = true;
        if (header.kind == kFailed) peers[from].failed = true;
        continue;
      }
      sendBeats();
      drainBeats();
      const std::int64_t now = monotonicNs();
      for (int r = 0; r < peerRanks(); ++r) {
        if (peers[r].finished || peers[r].failed || now - peers[r].heardNs <= stallNs) continue;
        std::fprintf(stderr, "[idem] %s stalled while this side finished (nothing heard for %s)\n",
                     peerName(r).c_str(), seconds(now - peers[r].heardNs).c_str());
        mpiworld::setCoupling(mpiworld::Coupling::Failed);
        return;
      }
      pause();
    }
  }
};

}  // namespace detail

using detail::Bytes;
using detail::Header;
using detail::MpiLink;
using detail::Offer;
using detail::Reply;

namespace {

MPI_Comm peerCommOrThrow(Side side) {
  if (!mpiworld::coupled()) {
    throw ExchangeError(
        std::string(sideName(side)) +
        " side: transport mpi needs both programs in one MPMD job: mpirun -np A liggghts-idem "
        "... : -np B idemFoam ... (idem-run --transport mpi starts it so); this process was not "
        "started that way");
  }
  return mpiworld::peerComm();
}

void checkRanks(const Participant& who) {
  int size = 0;
  MPI_Comm_size(mpiworld::appComm(), &size);
  if (who.ranks != size || who.rank < 0 || who.rank >= who.ranks) {
    throw ExchangeError(std::string(sideName(who.side)) + " rank " + std::to_string(who.rank) +
                        " of " + std::to_string(who.ranks) + ": this program has " +
                        std::to_string(size) + " MPI ranks in the coupled job");
  }
}

// Calls fn(array index, bytes per particle) for every field of `fields` but the presence stamp
// that travels in `direction`, in the order of the arrays (the order of a message).
template <class Fn>
void forEachField(FieldSet fields, Direction direction, Fn fn) {
  for (int i = 1; i < kFieldCount; ++i) {
    const Field field = static_cast<Field>(i);
    if (fields.contains(field) && traits(field).direction == direction)
      fn(i, static_cast<std::size_t>(traits(field).elementBytes));
  }
}

bool inside(const Region& box, const Vec3& x) {
  return x.x >= box.lo.x && x.x <= box.hi.x && x.y >= box.lo.y && x.y <= box.hi.y &&
         x.z >= box.lo.z && x.z <= box.hi.z;
}

// A little larger than the mesh bounds: a centre the cell search accepts is never left out.
Region widened(Region box) {
  const double grow = 1e-6 * std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y,
                                       box.hi.z - box.lo.z, 1e-300});
  box.lo = {box.lo.x - grow, box.lo.y - grow, box.lo.z - grow};
  box.hi = {box.hi.x + grow, box.hi.y + grow, box.hi.z + grow};
  return box;
}

}  // namespace

std::optional<FieldSet> offeredMpiFields(const std::string&) {
  auto& cache = detail::cachedOffer();
  if (!cache.offer) {
    const MPI_Comm comm = peerCommOrThrow(Side::Cfd);
    if (auto message = detail::tryReceive(comm, 0, detail::kTagHandshake)) {
      cache.offer = detail::readStruct<Offer>(*message);
    }
  }
  if (!cache.offer) return std::nullopt;
  return FieldSet::fromMask(cache.offer->fieldMask);
}

bool rejectMpiOffer(const std::string&, Participant who, const std::string& reason) {
  if (!mpiworld::coupled()) return false;
  const MPI_Comm comm = mpiworld::peerComm();
  int demRanks = 0;
  MPI_Comm_remote_size(comm, &demRanks);
  MpiLink link;
  link.comm = comm;
  link.pid = getpid();
  link.peers.resize(demRanks);
  Reply reply;
  reply.kind = detail::kReject;
  reply.pid = link.pid;
  std::snprintf(reply.reason, sizeof reply.reason, "%s", reason.c_str());
  for (int r = 0; r < demRanks; ++r) {
    Bytes bytes;
    detail::append(bytes, &reply, 1);
    link.send(r, detail::kTagHandshake, std::move(bytes));
  }
  link.awaitAcks(std::vector<bool>(demRanks, true));
  mpiworld::setCoupling(mpiworld::Coupling::Failed);
  (void)who;
  return true;
}

// ---------------------------------------------------------------------------------------

MpiChannel::MpiChannel(std::string address, Participant who, FieldSet fields,
                       ChannelOptions options)
    : address_(std::move(address)), who_(who), fields_(fields), options_(options) {
  const MPI_Comm comm = peerCommOrThrow(who.side);
  checkRanks(who);
  link_ = std::make_shared<MpiLink>();
  link_->comm = comm;
  link_->side = who.side;
  link_->rank = who.rank;
  link_->pid = getpid();
  int peerRanks = 0;
  MPI_Comm_remote_size(comm, &peerRanks);
  link_->peers.resize(peerRanks);
  for (auto& peer : link_->peers) peer.heardNs = detail::monotonicNs();
  link_->stallNs = options.stallTimeout.count() * detail::kNsPerMs;
  link_->beatEveryNs = std::max<std::int64_t>(link_->stallNs / 4, detail::kNsPerMs);
  arrays_.resize(kFieldCount);
  routed_.resize(peerRanks);
  peerRegions_.resize(peerRanks);
  link_->outBuffers.resize(peerRanks);
  link_->inBuffers.resize(peerRanks);
  mpiworld::setCoupling(mpiworld::Coupling::Open);
  std::shared_ptr<MpiLink> link = link_;
  mpiworld::setBeforeFinalize([link, options] {
    if (mpiworld::coupling() == mpiworld::Coupling::Finished) link->drainUntilPeerFinished(options);
  });
}

std::unique_ptr<MpiChannel> MpiChannel::create(const std::string& address, Participant who,
                                               FieldSet fields, AtomTag capacity,
                                               ChannelOptions options) {
  if (who.side != Side::Dem || who.rank != 0) {
    throw ExchangeError("transport mpi: only DEM rank 0 offers the exchange; the others open()");
  }
  std::unique_ptr<MpiChannel> channel(new MpiChannel(address, who, fields, options));
  channel->growTo(capacity);
  Offer offer;
  offer.fieldMask = fields.mask();
  offer.capacity = channel->capacity_;
  offer.ranks = who.ranks;
  offer.pid = channel->link_->pid;
  std::snprintf(offer.address, sizeof offer.address, "%s", address.c_str());
  for (int c = 0; c < channel->link_->peerRanks(); ++c) {
    Bytes bytes;
    detail::append(bytes, &offer, 1);
    channel->link_->send(c, detail::kTagHandshake, std::move(bytes));
  }
  return channel;
}

std::unique_ptr<MpiChannel> MpiChannel::open(const std::string& address, Participant who,
                                             FieldSet expected, ChannelOptions options) {
  std::unique_ptr<MpiChannel> channel(new MpiChannel(address, who, expected, options));
  if (who.side == Side::Dem) return channel;
  // CFD rank: the offer must be there (offeredMpiFields) and agree
  const std::int64_t end = detail::monotonicNs() + options.attachTimeout.count() * detail::kNsPerMs;
  while (!offeredMpiFields(address)) {
    if (detail::monotonicNs() > end) {
      throw PeerFailure(channel->self() + ": the DEM side made no offer within " +
                            detail::seconds(options.attachTimeout.count() * detail::kNsPerMs) +
                            " (attach timeout)",
                        PeerFailure::Kind::NeverAttached, Side::Dem, 0);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const Offer offer = *detail::cachedOffer().offer;
  channel->link_->peers[0].pid = offer.pid;
  std::string problem;
  if (offer.magic != detail::kMagic || offer.version != detail::kProtocolVersion) {
    problem = "the DEM side speaks protocol version " + std::to_string(offer.version) +
              ", this build " + std::to_string(detail::kProtocolVersion);
  } else if (address != offer.address) {
    problem = std::string("the DEM side offers the exchange '") + offer.address +
              "', this side expects '" + address + "' (segment / iDEMCoeffs segment differ)";
  } else if (FieldSet::fromMask(offer.fieldMask) != expected) {
    problem = "the DEM side offers fields " + FieldSet::fromMask(offer.fieldMask).toString() +
              ", this side expects " + expected.toString();
  }
  if (!problem.empty()) {
    rejectMpiOffer(address, who, problem);
    throw LayoutMismatch(channel->self() + ": " + problem);
  }
  channel->growTo(offer.capacity);
  Reply reply;
  reply.pid = channel->link_->pid;
  if (who.region) {
    reply.hasRegion = 1;
    reply.region = *who.region;
  }
  for (int r = 0; r < channel->link_->peerRanks(); ++r) {
    Bytes bytes;
    detail::append(bytes, &reply, 1);
    channel->link_->send(r, detail::kTagHandshake, std::move(bytes));
  }
  return channel;
}

MpiChannel::~MpiChannel() {
  // Not finished and not failed: the peer must learn it (a model that stops by an exception).
  if (mpiworld::coupling() == mpiworld::Coupling::Open) {
    try {
      fail(self() + " ended without finishing the exchange");
    } catch (...) {
    }
  }
}

std::string MpiChannel::self() const {
  return std::string(sideName(who_.side)) + " rank " + std::to_string(who_.rank) + " (pid " +
         std::to_string(link_ ? link_->pid : getpid()) + ")";
}

std::string MpiChannel::where() const {
  char text[96];
  std::snprintf(text, sizeof text, "exchange %u (DEM step %lld, t = %g s)", current_,
                static_cast<long long>(demStamp_.step), demStamp_.time);
  return text;
}

void MpiChannel::growTo(AtomTag maxTag) {
  const std::int64_t capacity = roundCapacity(std::max<std::int64_t>(maxTag, capacity_));
  if (capacity <= capacity_) return;
  for (int i = 0; i < kFieldCount; ++i) {
    const Field field = static_cast<Field>(i);
    if (fields_.contains(field)) arrays_[i].resize(arrayBytes(field, capacity), 0);
  }
  capacity_ = capacity;
}

RawArray MpiChannel::rawArray(Field field) {
  if (!fields_.contains(field)) {
    throw std::logic_error(self() + ": field " + traits(field).name +
                           " was not requested (fields " + fields_.toString() + ")");
  }
  return {arrays_[static_cast<int>(field)].data(), capacity_, traits(field).elementBytes};
}

void MpiChannel::beat() {
  link_->sendBeats();
}

void MpiChannel::beginWrite(StepStamp stamp, AtomTag maxTag) {
  if (phase_ == Phase::Writing) throw std::logic_error(self() + ": beginWrite() twice");
  if (who_.side == Side::Dem) {
    demStamp_ = stamp;
    current_ = completed_ + 1;
    growTo(maxTag);
  } else {
    if (current_ != completed_ + 1) {
      throw std::logic_error(self() + ": beginWrite() before awaitPeer() returned data");
    }
    // what the models leave unwritten is not answered (see isUnanswered)
    auto force = array<Field::FluidForce>();
    for (const auto& tags : routed_)
      for (AtomTag t : tags) force[t].x = detail::unanswered();
  }
  ownStamp_ = stamp;
  phase_ = Phase::Writing;
}

void MpiChannel::endWrite(std::int64_t writtenParticles) {
  if (phase_ != Phase::Writing) throw std::logic_error(self() + ": endWrite() without beginWrite()");
  phase_ = Phase::Idle;
  if (who_.side == Side::Dem) {
    particleCount_ = writtenParticles;
    if (!accepted_) awaitAccepts();
    sendParticles();
  } else {
    sendAnswers();
  }
  link_->completeSends(options_, [this](const char*) {
    return self() + " while sending " + (who_.side == Side::Dem ? "the particles" : "the fluid forces") +
           " of " + where();
  });
  ++completed_;
  beat();
}

void MpiChannel::awaitAccepts() {
  const int peers = link_->peerRanks();
  std::vector<bool> have(peers, false);
  int left = peers;
  const std::int64_t start = detail::monotonicNs();
  const std::int64_t limit = options_.attachTimeout.count() * detail::kNsPerMs;
  detail::Pause pause(options_);
  while (left > 0) {
    int from = 0;
    if (auto message = detail::tryReceive(link_->comm, MPI_ANY_SOURCE, detail::kTagHandshake, &from)) {
      const auto reply = detail::readStruct<Reply>(*message);
      link_->peers[from].pid = reply.pid;
      link_->heard(from);
      if (reply.kind == detail::kReject) {
        link_->peers[from].failed = true;  // it stops: no answer to wait for from it
        link_->acknowledge(from);
        throw PeerFailure(self() + ": the CFD side rank " + std::to_string(from) + " (pid " +
                              std::to_string(reply.pid) + ") rejected the exchange " + address_ +
                              ": " + std::string(reply.reason, strnlen(reply.reason, sizeof reply.reason)),
                          PeerFailure::Kind::Rejected, Side::Cfd, reply.pid);
      }
      if (!have[from]) --left;
      have[from] = true;
      if (reply.hasRegion) peerRegions_[from] = widened(reply.region);
      continue;
    }
    link_->sendBeats();
    if (detail::monotonicNs() - start > limit) {
      const int missing = static_cast<int>(std::find(have.begin(), have.end(), false) - have.begin());
      throw PeerFailure(self() + ": the CFD side rank " + std::to_string(missing) +
                            " never answered the offer of " + address_ + " within " +
                            detail::seconds(limit) + " (attach timeout)",
                        PeerFailure::Kind::NeverAttached, Side::Cfd, 0);
    }
    pause();
  }
  accepted_ = true;
}

void MpiChannel::sendParticles() {
  const auto presence = this->presence();
  const auto pos = fields_.contains(Field::Position) ? array<Field::Position>()
                                                     : ParticleArray<Vec3>();
  for (auto& tags : routed_) tags.clear();
  written_.clear();
  for (AtomTag t = 1; t <= capacity_; ++t) {
    if (!presence.contains(t)) continue;
    written_.push_back(t);
    for (int c = 0; c < link_->peerRanks(); ++c) {
      if (!peerRegions_[c] || pos.empty() || inside(*peerRegions_[c], pos[t])) routed_[c].push_back(t);
    }
  }
  sentParticles_ = 0;
  for (int c = 0; c < link_->peerRanks(); ++c) {
    Header header;
    header.exchange = current_;
    header.step = ownStamp_.step;
    header.time = ownStamp_.time;
    header.written = particleCount_;
    header.maxTag = capacity_;
    sentParticles_ += static_cast<std::int64_t>(routed_[c].size());
    pack(header, routed_[c], Direction::DemToCfd, link_->outBuffers[c]);
    link_->sendStream(c);
  }
  if (current_ == 1) reportRouting();
}

// One line per DEM rank at the first exchange: where its particles went (the one-to-one
// pattern made visible in the log).
void MpiChannel::reportRouting() const {
  std::string line = "transport mpi: DEM rank " + std::to_string(who_.rank) + " sent its " +
                     std::to_string(particleCount_) + " particles of exchange 1 to CFD ranks";
  for (int c = 0; c < link_->peerRanks(); ++c)
    line += " " + std::to_string(c) + ":" + std::to_string(routed_[c].size());
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

void MpiChannel::sendAnswers() {
  const auto force = array<Field::FluidForce>();
  sentParticles_ = 0;
  for (int r = 0; r < link_->peerRanks(); ++r) {
    std::vector<AtomTag> answered;
    for (AtomTag t : routed_[r])
      if (!detail::isUnanswered(force[t].x)) answered.push_back(t);
    Header header;
    header.exchange = current_;
    header.step = ownStamp_.step;
    header.time = ownStamp_.time;
    sentParticles_ += static_cast<std::int64_t>(answered.size());
    pack(header, answered, Direction::CfdToDem, link_->outBuffers[r]);
    link_->sendStream(r);
  }
}

// One message: `header` (count and pid filled in here), the tags, then for each field of the
// set that travels in `direction` its values of those tags.
void MpiChannel::pack(Header header, const std::vector<AtomTag>& tags, Direction direction,
                      Bytes& bytes) const {
  header.count = static_cast<std::int64_t>(tags.size());
  header.pid = link_->pid;
  std::size_t bytesPerTag = sizeof(AtomTag);
  forEachField(fields_, direction, [&](int, std::size_t size) { bytesPerTag += size; });
  bytes.resize(sizeof(Header) + tags.size() * bytesPerTag);
  unsigned char* out = bytes.data();
  std::memcpy(out, &header, sizeof header);
  out += sizeof header;
  if (!tags.empty()) std::memcpy(out, tags.data(), tags.size() * sizeof(AtomTag));
  out += tags.size() * sizeof(AtomTag);
  forEachField(fields_, direction, [&](int i, std::size_t size) {
    const unsigned char* base = arrays_[i].data();
    for (AtomTag t : tags) {
      std::memcpy(out, base + (t - 1) * size, size);
      out += size;
    }
  });
}

// Unpacks `count` tags and the fields of `direction` from `message` into the arrays.
namespace {
std::vector<AtomTag> unpack(const Bytes& message, const Header& header, FieldSet fields,
                            Direction direction, std::vector<std::vector<unsigned char>>& arrays,
                            std::uint32_t* stamps, std::uint32_t stamp) {
  std::size_t at = sizeof(Header);
  std::vector<AtomTag> tags(static_cast<std::size_t>(header.count));
  std::memcpy(tags.data(), message.data() + at, tags.size() * sizeof(AtomTag));
  at += tags.size() * sizeof(AtomTag);
  if (stamps != nullptr)
    for (AtomTag t : tags) stamps[t - 1] = stamp;
  forEachField(fields, direction, [&](int i, std::size_t size) {
    unsigned char* base = arrays[i].data();
    for (AtomTag t : tags) {
      std::memcpy(base + (t - 1) * size, message.data() + at, size);
      at += size;
    }
  });
  return tags;
}
}  // namespace

std::optional<StepStamp> MpiChannel::awaitPeer() {
  if (phase_ == Phase::Writing) throw std::logic_error(self() + ": awaitPeer() while writing");
  const bool dem = who_.side == Side::Dem;
  auto context = [this, dem](const char*) {
    return self() + " while " + (dem ? "waiting for the fluid forces" : "waiting for the particles") +
           " of " + where();
  };
  if (dem) {
    // a tag nobody answers (outside the mesh, or outside every CFD rank's region) gets zero,
    // as with shared memory
    forEachField(fields_, Direction::CfdToDem, [&](int i, std::size_t size) {
      for (AtomTag t : written_) std::memset(arrays_[i].data() + (t - 1) * size, 0, size);
    });
  }
  link_->receiveFromAll(options_, context);
  const std::vector<Bytes>& messages = link_->inBuffers;
  bool finished = false;
  std::optional<StepStamp> stamp;
  std::int64_t written = 0;
  for (int r = 0; r < static_cast<int>(messages.size()); ++r) {
    const auto header = detail::readStruct<Header>(messages[r]);
    if (header.kind == detail::kFinished) {
      link_->peers[r].finished = true;
      finished = true;
      continue;
    }
    if (!dem && header.exchange != completed_ + 1) {
      throw ExchangeError(context("") + ": DEM rank " + std::to_string(r) + " sent exchange " +
                          std::to_string(header.exchange) + ", expected " +
                          std::to_string(completed_ + 1));
    }
    if (!stamp) stamp = StepStamp{header.step, header.time};
    if (dem) {
      const auto tags = unpack(messages[r], header, fields_, Direction::CfdToDem, arrays_, nullptr, 0);
      noteDoubleAnswers(r, tags);
    } else {
      growTo(header.maxTag);
      written += header.written;
      routed_[r] = unpack(messages[r], header, fields_, Direction::DemToCfd, arrays_,
                          reinterpret_cast<std::uint32_t*>(arrays_[0].data()), header.exchange);
    }
  }
  if (finished) return std::nullopt;
  if (!dem) {
    current_ = completed_ + 1;
    demStamp_ = *stamp;
    particleCount_ = written;
  }
  return stamp;
}

// A tag answered by two CFD ranks: both found its centre in one of their cells (a centre on a
// processor boundary). The later rank's answer stands; with shm the same case is a race between
// the two ranks' writes. Said once per run, with the first such tag.
void MpiChannel::noteDoubleAnswers(int cfdRank, const std::vector<AtomTag>& tags) {
  if (answeredIn_.size() < static_cast<std::size_t>(capacity_)) answeredIn_.resize(capacity_, 0);
  for (AtomTag t : tags) {
    std::uint32_t& stamp = answeredIn_[t - 1];
    if (stamp == current_ && !doubleAnswerNoted_) {
      doubleAnswerNoted_ = true;
      std::printf("transport mpi: DEM rank %d: particle %lld was answered by two CFD ranks at %s "
                  "(its centre lies in cells of both); CFD rank %d's answer is used (said once)\n",
                  who_.rank, static_cast<long long>(t), where().c_str(), cfdRank);
      std::fflush(stdout);
    }
    stamp = current_;
  }
}

void MpiChannel::finish() {
  if (mpiworld::coupling() != mpiworld::Coupling::Open) return;
  Header header;
  header.kind = detail::kFinished;
  header.exchange = completed_;
  header.pid = link_->pid;
  for (int r = 0; r < link_->peerRanks(); ++r) {
    if (link_->peers[r].failed) continue;
    Bytes bytes;
    detail::append(bytes, &header, 1);
    link_->send(r, detail::kTagStream, std::move(bytes));
  }
  mpiworld::setCoupling(mpiworld::Coupling::Finished);
}

void MpiChannel::fail(const std::string& reason) {
  if (mpiworld::coupling() == mpiworld::Coupling::Failed) return;
  mpiworld::setCoupling(mpiworld::Coupling::Failed);
  Header header;
  header.kind = detail::kFailed;
  header.exchange = current_;
  header.pid = link_->pid;
  const std::string text = reason.substr(0, detail::kReasonChars);
  header.reasonBytes = static_cast<std::uint32_t>(text.size());
  std::vector<bool> waiting(link_->peerRanks(), false);
  for (int r = 0; r < link_->peerRanks(); ++r) {
    if (link_->peers[r].failed) continue;
    Bytes bytes;
    detail::append(bytes, &header, 1);
    detail::append(bytes, text.data(), text.size());
    link_->send(r, detail::kTagStream, std::move(bytes));
    waiting[r] = true;
  }
  // the peer prints its message before mpirun ends the job
  link_->awaitAcks(waiting);
}

}  // namespace idem::exchange
