// The exchange as MPI messages between the two programs of one MPMD job (transport "mpi"),
// over the inter-communicator of mpi_world.h: any number of machines.
//
// Each rank keeps its own arrays, indexed by atom tag like the segment's, so the models read
// and write them as they do with shared memory. What crosses is one message per pair of ranks
// and direction per exchange (a header, then only the particles of that pair):
//
//   DEM rank r -> CFD rank c   the tags r owns whose centre lies in c's region (the bounds of
//                              c's part of the mesh, told at the handshake), with the DEM->CFD
//                              fields: c gets only what its cells may hold (one-to-one)
//   CFD rank c -> DEM rank r   of those tags, the ones c answered (its models wrote a force),
//                              with the CFD->DEM fields
//
// A particle in two regions (near a processor boundary) goes to both; the rank whose cell holds
// its centre answers it. A tag nobody answers gets zero (outside the mesh, as with shm).
//
// Handshake: DEM rank 0's create() sends the offer (fields, address, protocol version) to every
// CFD rank; a CFD rank's open() answers every DEM rank with its region (accept), or reject()
// with the reason. The DEM ranks wait for every CFD rank's answer before their first send.
//
// Liveness. MPI calls here never block: every wait polls (MPI_Improbe) and ends with a
// PeerFailure naming the peer rank and its pid when it
//   * failed: sent its reason (fail(), or a failure it detected);
//   * stalled: nothing heard from it (no message, no heartbeat) for stallTimeout; a rank's
//     beat() sends a heartbeat to every peer rank at most every stallTimeout/4;
//   * never answered the handshake within attachTimeout.
// A killed peer process ends the whole job: mpirun reports it ("process rank R with PID P ...
// exited on signal 9") and stops the other processes within about a second.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idem/exchange/channel.h"

namespace idem::exchange {

namespace detail {
struct MpiLink;
struct Header;
}

class MpiChannel final : public ExchangeChannel {
 public:
  /// DEM rank 0: offers `fields` at `address` to every CFD rank. Throws ExchangeError outside
  /// an MPMD coupled job (mpi_world.h).
  static std::unique_ptr<MpiChannel> create(const std::string& address, Participant who,
                                            FieldSet fields, AtomTag capacity,
                                            ChannelOptions options = {});
  /// Any other rank. A CFD rank accepts the offer that offeredMpiFields() received (address,
  /// protocol version and `expected` must match it: else it rejects with the reason and throws
  /// LayoutMismatch) and tells every DEM rank its region.
  static std::unique_ptr<MpiChannel> open(const std::string& address, Participant who,
                                          FieldSet expected, ChannelOptions options = {});

  ~MpiChannel() override;
  MpiChannel(const MpiChannel&) = delete;
  MpiChannel& operator=(const MpiChannel&) = delete;

  Side side() const override { return who_.side; }
  FieldSet fields() const override { return fields_; }
  std::int64_t capacity() const override { return capacity_; }
  std::uint32_t completedExchanges() const override { return completed_; }

  void beginWrite(StepStamp stamp, AtomTag maxTag) override;
  void endWrite(std::int64_t writtenParticles) override;
  std::optional<StepStamp> awaitPeer() override;
  void beat() override;
  void finish() override;
  void fail(const std::string& reason) override;

  /// CFD side: the particles all DEM ranks wrote; DEM side: those this rank wrote.
  std::int64_t particleCount() const override { return particleCount_; }
  RawArray rawArray(Field field) override;
  std::uint32_t presenceStamp() const override { return current_; }

  /// Particles this rank sent in the latest exchange, summed over its peer ranks (a particle in
  /// two regions counts twice).
  std::int64_t sentParticles() const { return sentParticles_; }

 private:
  MpiChannel(std::string address, Participant who, FieldSet fields, ChannelOptions options);
  enum class Phase { Idle, Writing };

  void growTo(AtomTag maxTag);
  void awaitAccepts();
  void sendParticles();
  void sendAnswers();
  void reportRouting() const;
  void noteDoubleAnswers(int cfdRank, const std::vector<AtomTag>& tags);
  void pack(detail::Header header, const std::vector<AtomTag>& tags, Direction direction,
            std::vector<unsigned char>& into) const;
  std::string self() const;
  std::string where() const;

  std::string address_;
  Participant who_;
  FieldSet fields_;
  ChannelOptions options_;
  std::shared_ptr<detail::MpiLink> link_;
  std::vector<std::vector<unsigned char>> arrays_;  ///< per field, capacity_ elements
  std::int64_t capacity_ = 0;
  std::uint32_t completed_ = 0;
  std::uint32_t current_ = 0;
  Phase phase_ = Phase::Idle;
  StepStamp demStamp_;
  StepStamp ownStamp_;
  std::int64_t particleCount_ = 0;
  std::int64_t sentParticles_ = 0;
  bool accepted_ = false;
  std::vector<std::optional<Region>> peerRegions_;   ///< DEM side: each CFD rank's region
  std::vector<std::vector<AtomTag>> routed_;         ///< per peer rank: the tags of this exchange
  std::vector<AtomTag> written_;                     ///< DEM side: the tags this rank wrote
  std::vector<std::uint32_t> answeredIn_;            ///< DEM side, per tag: the exchange of its answer
  bool doubleAnswerNoted_ = false;
};

/// CFD side: the fields of the DEM side's offer once it has arrived (nullopt before).
std::optional<FieldSet> offeredMpiFields(const std::string& address);

/// CFD side: refuses the offer with `reason`, telling every DEM rank (which stop with it) and
/// waiting up to 2 s for them to confirm. False outside a coupled job.
bool rejectMpiOffer(const std::string& address, Participant who, const std::string& reason);

}  // namespace idem::exchange
