#include "idem/exchange/transport.h"

#include <cstdlib>

#include "idem/exchange/mpi_channel.h"
#include "idem/exchange/shared_memory_channel.h"

namespace idem::exchange {

namespace {

// create/open of a transport whose channel type has static create() and open().
template <class Channel>
class TransportOf : public Transport {
 public:
  std::unique_ptr<ExchangeChannel> create(const std::string& address, Participant who,
                                          FieldSet fields, AtomTag capacity,
                                          const ChannelOptions& options) const override {
    return Channel::create(address, who, fields, capacity, options);
  }

  std::unique_ptr<ExchangeChannel> open(const std::string& address, Participant who,
                                        FieldSet fields,
                                        const ChannelOptions& options) const override {
    return Channel::open(address, who, fields, options);
  }
};

// One machine: a named POSIX shared-memory segment (shared_memory_channel.h).
class SharedMemoryTransport final : public TransportOf<SharedMemoryChannel> {
 public:
  const char* keyword() const override { return "shm"; }

  std::string addressForm() const override {
    return "a POSIX shared-memory name: one leading '/', no other '/', at most 250 characters";
  }

  std::string defaultAddress(std::string_view casePath) const override {
    return segmentNameFor(casePath);
  }

  std::string addressProblem(const std::string& address) const override {
    const bool ok = address.size() >= 2 && address[0] == '/' &&
                    address.find('/', 1) == std::string::npos && address.size() <= 250;
    return ok ? std::string() : "'" + address + "' is not " + addressForm();
  }

  std::optional<FieldSet> offeredFields(const std::string& address) const override {
    return exchange::offeredFields(address);
  }

  bool reject(const std::string& address, Participant who,
              const std::string& reason) const override {
    return rejectSegment(address, who, reason);
  }
};

// Any number of machines: MPI messages between the two programs of one MPMD job
// (mpi_channel.h). The address only names the run: both sides must give the same one.
class MpiTransport final : public TransportOf<MpiChannel> {
 public:
  const char* keyword() const override { return "mpi"; }

  std::string addressForm() const override {
    return "a name of the run that both sides give alike: 1 to 255 characters, no blank";
  }

  std::string defaultAddress(std::string_view casePath) const override {
    return segmentNameFor(casePath);
  }

  std::string addressProblem(const std::string& address) const override {
    const bool ok = !address.empty() && address.size() <= 255 &&
                    address.find_first_of(" \t\n") == std::string::npos;
    return ok ? std::string() : "'" + address + "' is not " + addressForm();
  }

  std::optional<FieldSet> offeredFields(const std::string& address) const override {
    return offeredMpiFields(address);
  }

  bool reject(const std::string& address, Participant who,
              const std::string& reason) const override {
    return rejectMpiOffer(address, who, reason);
  }
};

}  // namespace

std::string transportKeywords() { return "shm mpi"; }

std::string chosenTransport(const std::string& given) {
  const char* launcher = std::getenv("IDEM_TRANSPORT");
  const std::string asked = launcher != nullptr ? launcher : "";
  if (!given.empty() && !asked.empty() && given != asked) {
    throw ExchangeError("the input says '" + given + "', the launcher asks for '" + asked +
                        "' (IDEM_TRANSPORT, idem-run --transport): give one of them only");
  }
  if (!given.empty()) return given;
  return asked.empty() ? "shm" : asked;
}

std::unique_ptr<Transport> makeTransport(const std::string& keyword) {
  if (keyword == "shm") return std::make_unique<SharedMemoryTransport>();
  if (keyword == "mpi") return std::make_unique<MpiTransport>();
  throw ExchangeError("unknown transport '" + keyword + "'; accepted: " + transportKeywords());
}

}  // namespace idem::exchange
