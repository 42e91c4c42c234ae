// The transport of a coupled run, chosen by a keyword (fix couple/foam `transport`, iDEMCoeffs
// `transport`). The coupling models name the rendezvous, create, open, inspect and refuse a
// peer's offer only through this interface and then talk to the ExchangeChannel it returns, so
// a transport is one more Transport and keyword, not a change to the models: "shm" (shared
// memory, one machine) and "mpi" (messages within one MPMD job, any number of machines).
//
// The handshake, as the models use it:
//   DEM rank 0   create(address, who, fields, capacity)   offers `fields`
//   DEM rank r   open(address, who, fields)               after rank 0 created it
//   CFD rank r   offeredFields(address) until it answers (bounded by the caller), check that the
//                offer holds what its models need; if not reject(address, who, reason) and
//                stop (the DEM side stops at once with the reason); else open(address, who,
//                *offered)
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "idem/exchange/channel.h"

namespace idem::exchange {

class Transport {
 public:
  virtual ~Transport() = default;

  /// The keyword that selects it, e.g. "shm".
  virtual const char* keyword() const = 0;
  /// What an address of this transport is, for messages ("a POSIX shared-memory name ...").
  virtual std::string addressForm() const = 0;
  /// The address a case gets when none is given (the same on both sides for one case path).
  virtual std::string defaultAddress(std::string_view casePath) const = 0;
  /// Empty if `address` is valid for this transport, else why not.
  virtual std::string addressProblem(const std::string& address) const = 0;

  /// The creating side's first rank: the rendezvous at `address`, offering `fields` for tags up
  /// to `capacity`. Throws ExchangeError (SegmentInUse if a live run holds the address).
  virtual std::unique_ptr<ExchangeChannel> create(const std::string& address, Participant who,
                                                  FieldSet fields, AtomTag capacity,
                                                  const ChannelOptions& options) const = 0;
  /// Any other rank of either side: attaches to `address`, expecting `fields`, waiting up to
  /// options.attachTimeout. Throws ExchangeError (LayoutMismatch if the offer differs).
  virtual std::unique_ptr<ExchangeChannel> open(const std::string& address, Participant who,
                                                FieldSet fields,
                                                const ChannelOptions& options) const = 0;
  /// The fields a live creator offers at `address`; nullopt while there is none (yet).
  virtual std::optional<FieldSet> offeredFields(const std::string& address) const = 0;
  /// Tells the creator at `address` that `who` refuses its offer, with `reason`: the creator's
  /// next wait ends with a PeerFailure naming it. False if there is nobody to tell.
  virtual bool reject(const std::string& address, Participant who,
                      const std::string& reason) const = 0;
};

/// The accepted transport keywords, separated by blanks ("shm mpi").
std::string transportKeywords();

/// The transport keyword a side uses: `given` (the input's `transport`, empty if absent), else
/// the launcher's choice in the environment variable IDEM_TRANSPORT (idem-run --transport),
/// else "shm". Throws ExchangeError if both are given and differ.
std::string chosenTransport(const std::string& given);

/// The transport selected by `keyword`. Throws ExchangeError "unknown transport 'X'; accepted:
/// shm mpi" for any other value.
std::unique_ptr<Transport> makeTransport(const std::string& keyword);

}  // namespace idem::exchange
