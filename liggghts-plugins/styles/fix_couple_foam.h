#ifdef FIX_CLASS
// Registered by style_registry.cpp as "couple/foam".
#else

#ifndef LMP_FIX_COUPLE_FOAM_H
#define LMP_FIX_COUPLE_FOAM_H

#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "idem/exchange/checkpoint.h"
#include "idem/exchange/fields.h"

namespace idem::exchange {
class ExchangeChannel;
class Transport;
}

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// fix couple/foam: the DEM side of the CFD-iDEM coupling (seed paper sect. 2.4) with idemFoam's
/// iDEM coupling model, through the exchange (foam-coupler/exchange) of the transport chosen by
/// `transport` (only through the ExchangeChannel and Transport interfaces).
///
/// Every `every` DEM steps (one CFD step) each rank writes its own atoms of the group into the
/// segment, indexed by atom tag (no gather), and waits (bounded) for the fluid forces. On every
/// DEM step it adds them to the atoms: explicit coupling F = fluidForce; implicit coupling
/// F = K (u_f - v_p) + fluidForce, re-evaluated each step with the current velocity. The forces
/// are read in place from the segment by tag, so nothing migrates with the atoms.
/// Reference page: docs/fix_couple_foam.md.
class FixCoupleFoam : public Fix {
 public:
  FixCoupleFoam(class LAMMPS*, int, char**);
  ~FixCoupleFoam() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_run() override;
  void post_force(int) override;
  void end_of_step() override;
  void pre_exchange() override;
  double compute_vector(int) override;
  double memory_usage() override;
  // the coupling state a restart file (and so a checkpoint) carries: global, where the run
  // stands in the exchange sequence; per atom, the fluid force columns of the step written
  void write_restart(FILE*) override;
  void restart(char*) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  void exchange();
  void storeAnswers();
  void applyForces();
  void applyRestoredForces();
  bool forceFixAfterThis() const;
  void checkResume() const;
  void writeCheckpoint(long exchange);
  bool writesCheckpoint(bigint step) const;
  void scheduleCheckpointRebuild();
  void writeShapes();
  [[noreturn]] void stop(const std::string& why);

  std::string segment_;
  std::string transportName_;  ///< the keyword; empty: idem-run's choice or shm
  std::unique_ptr<idem::exchange::Transport> transport_;
  int every_ = 1;
  bool implicit_ = false;
  bool fieldsGiven_ = false;
  idem::exchange::FieldSet fields_;
  double stallTimeout_ = 10.0;
  double attachTimeout_ = 60.0;
  std::string shapesFile_;
  FixPolyhedronShapes* shapes_ = nullptr;

  std::unique_ptr<idem::exchange::ExchangeChannel> channel_;
  bool coupled_ = true;       // false once the CFD side finished
  bigint firstStep_ = -1;     // DEM step of the first exchange
  bigint lastExchange_ = -1;  // DEM step of the latest exchange

  int nmax_ = 0;
  double** perAtom_ = nullptr;  // fluid force (3), u_f (3), K (1) of the latest step
  // The CFD side's answer of the latest exchange, per atom, carried when the atom moves to
  // another rank (a transport that sends each rank only its own atoms' answers, mpi, has no
  // answer there for an atom that arrives): exchange number, tag, fluidForce (3), u_f (3), K.
  double** answer_ = nullptr;
  int answerRows_ = 0;
  double answerExchange_ = 0;  // the exchange whose answers the rows hold
  double localForce_[3] = {0.0, 0.0, 0.0};
  double globalForce_[3] = {0.0, 0.0, 0.0};
  bigint reducedStep_ = -1;
  // per run, for the cost of a coupled run: the wall time this rank waited for the CFD side,
  // and the process CPU time at the run's setup (post_run reports both)
  double waitSeconds_ = 0.0;
  double cpuAtSetup_ = 0.0;

  // checkpoints (docs/idem-run.md): the plan idem-run passes, the exchange a resume starts at
  idem::exchange::CheckpointPlan checkpoint_;
  long resumeExchange_ = -1;
  // read from a restart file: the exchange sequence was restored, and the fluid force columns
  // of the step written, by tag, applied again in the next setup (no exchange happens there)
  bool restored_ = false;
  double restoredClock_[2] = {0.0, 0.0};  // Update's atime and atimestep
  std::vector<int> restoredTags_;
  std::vector<double> restoredColumns_;
};

}  // namespace LAMMPS_NS

#endif
#endif
