// Coupled checkpoints (docs/idem-run.md, "Checkpoints"): when both sides write their part and how
// a part is made atomic. Used by fix couple/foam (the DEM part) and idemFoam (the CFD part); read
// back by idem-run --resume. No LIGGGHTS, OpenFOAM or MPI header here.
//
// The checkpoint instant is an exchange boundary, counted in coupling intervals: checkpoint k
// (k a multiple of `every`) holds the DEM state after its step k*N - 1 of the coupled run (N =
// DEM steps per exchange) and the CFD state after its time step k (time index k): both sides'
// next act is exchange k, at the coupling time t_k = k * CFD deltaT. Layout:
//
//   DIR/ckpt.<k, 10 digits>/dem/   MANIFEST, dem.restart          (fix couple/foam, DEM rank 0)
//   DIR/ckpt.<k, 10 digits>/cfd/   MANIFEST, [processorN/]<time>/  (idemFoam, every rank)
//
// Each part is written into `<part>.tmp`, every file fsynced, then MANIFEST (facts as `key
// value` lines and one `file SIZE PATH` line per file) written and fsynced, and `<part>.tmp`
// renamed to `<part>` (the parent fsynced). A part without MANIFEST, or whose files differ from
// their listed sizes, was cut short: idem-run skips its checkpoint.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "idem/exchange/channel.h"

namespace idem::exchange {

struct CheckpointPlan {
  long every = 0;   ///< coupling intervals between checkpoints; 0: no checkpoints
  std::string dir;  ///< where the checkpoints go

  bool active() const { return every > 0; }
  /// Is checkpoint `exchange` due (written just before that exchange)?
  bool dueBefore(long exchange) const { return active() && exchange > 0 && exchange % every == 0; }
  /// DIR/ckpt.<exchange>/dem or .../cfd, with ".tmp" while it is written.
  std::string partDir(long exchange, Side side, bool temporary) const;
};

/// The plan idem-run passes in the environment: IDEM_CHECKPOINT_EVERY (a positive integer: coupling
/// intervals) and IDEM_CHECKPOINT_DIR (a directory). Neither set: inactive. Throws ExchangeError
/// naming the variable and what it accepts.
CheckpointPlan checkpointPlanFromEnvironment();

/// The exchange idem-run --resume restarts at (IDEM_RESUME_EXCHANGE), or -1 if not resuming.
long resumeExchangeFromEnvironment();

/// Removes a leftover `<part>.tmp` of an interrupted write and creates it empty (with its
/// parents). Returns its path. Throws ExchangeError.
std::string beginCheckpointPart(const CheckpointPlan& plan, long exchange, Side side);

/// Makes the part written into `<part>.tmp` durable and visible: fsyncs every file below it,
/// writes MANIFEST (`facts`, then one `file SIZE PATH` line per file), renames `<part>.tmp` to
/// `<part>` (replacing an older one) and fsyncs the parent. Throws ExchangeError.
void commitCheckpointPart(const CheckpointPlan& plan, long exchange, Side side,
                          const std::vector<std::pair<std::string, std::string>>& facts);

}  // namespace idem::exchange
