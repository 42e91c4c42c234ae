#include "fix_couple_foam.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <sys/resource.h>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "idem/constants.h"
#include "idem/exchange/transport.h"
#include "idem/shape/shapes_file.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "write_restart.h"

using namespace LAMMPS_NS;
namespace ex = idem::exchange;

namespace {

constexpr const char* kStyle = "fix couple/foam";
constexpr int kPerAtomColumns = 7;  // fluid force (3), fluid velocity (3), K (1)
// per atom in restart files: the output columns and the atom's total force (3) and torque (3)
// of the step written (what the integrator's first half step after a resume uses)
constexpr int kRestartColumns = kPerAtomColumns + 6;
constexpr int kAnswerColumns = 2 + kPerAtomColumns;  // exchange, tag, force (3), u_f (3), K
// first step, latest exchange, coupled, every, and the DEM clock (Update's atime, atimestep),
// which LIGGGHTS 3.8's restart files do not keep
constexpr int kGlobalRestartValues = 6;
using idem::kPi;

bool isKeyword(const char* word) {
  static const char* const keys[] = {"segment", "every",  "fields", "implicit",
                                     "timeout", "attach", "shapes", "transport"};
  for (const char* k : keys)
    if (std::strcmp(word, k) == 0) return true;
  return false;
}

std::string validFieldNames() {
  std::string names;
  for (int i = 1; i < ex::kFieldCount; ++i) {
    names += (i > 1 ? " " : "");
    names += ex::traits(static_cast<ex::Field>(i)).name;
  }
  return names;
}

}  // namespace

FixCoupleFoam::FixCoupleFoam(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  auto fail = [&](const std::string& msg) {
    const std::string text = std::string(kStyle) + ": " + msg;
    error->all(FLERR, text.c_str());
  };
  auto number = [&](const char* key, const char* value, bool integer) {
    char* end = nullptr;
    const double v = std::strtod(value, &end);
    if (end == value || *end != '\0' || !(v > 0) || (integer && v != std::floor(v)))
      fail(std::string("'") + key + " " + value + "' must be a positive " +
           (integer ? "integer" : "number"));
    return v;
  };

  for (int iarg = 3; iarg < narg;) {
    const char* key = arg[iarg];
    if (!isKeyword(key))
      fail(std::string("unknown keyword '") + key +
           "'; valid: segment NAME, transport T, every N, fields F ..., implicit yes|no, "
           "timeout S, attach S, shapes FILE");
    if (std::strcmp(key, "fields") == 0) {
      ++iarg;
      fieldsGiven_ = true;
      fields_ = ex::FieldSet{};
      int count = 0;
      for (; iarg < narg && !isKeyword(arg[iarg]); ++iarg, ++count) {
        bool found = false;
        for (int i = 1; i < ex::kFieldCount; ++i) {
          const auto f = static_cast<ex::Field>(i);
          if (std::strcmp(arg[iarg], ex::traits(f).name) == 0) {
            fields_ = fields_.with(f);
            found = true;
          }
        }
        if (!found)
          fail(std::string("'fields ") + arg[iarg] + "' is not a field; valid: " +
               validFieldNames());
      }
      if (count == 0) fail("'fields' needs at least one field; valid: " + validFieldNames());
      continue;
    }
    if (iarg + 1 >= narg) fail(std::string("keyword '") + key + "' needs a value");
    const char* value = arg[iarg + 1];
    if (std::strcmp(key, "segment") == 0) {
      segment_ = value;
    } else if (std::strcmp(key, "transport") == 0) {
      transportName_ = value;
    } else if (std::strcmp(key, "every") == 0) {
      every_ = static_cast<int>(number(key, value, true));
    } else if (std::strcmp(key, "implicit") == 0) {
      if (std::strcmp(value, "yes") == 0)
        implicit_ = true;
      else if (std::strcmp(value, "no") == 0)
        implicit_ = false;
      else
        fail(std::string("'implicit ") + value + "': valid values are yes and no");
    } else if (std::strcmp(key, "timeout") == 0) {
      stallTimeout_ = number(key, value, false);
    } else if (std::strcmp(key, "attach") == 0) {
      attachTimeout_ = number(key, value, false);
    } else if (std::strcmp(key, "shapes") == 0) {
      shapesFile_ = value;
    }
    iarg += 2;
  }
  try {
    transport_ = ex::makeTransport(ex::chosenTransport(transportName_));
  } catch (const ex::ExchangeError& e) {
    fail(transportName_.empty() ? std::string("transport (IDEM_TRANSPORT): ") + e.what()
                                : "'transport " + transportName_ + "': " + e.what());
  }
  if (segment_.empty())
    fail("keyword 'segment NAME' is required (the CFD side's segment, e.g. "
         "'segment ${segment}' with idem-run, or 'idem-segment name CFD_CASE')");
  const std::string problem = transport_->addressProblem(segment_);
  if (!problem.empty())
    fail("'segment': " + problem + " for transport " + transport_->keyword() +
         " (idem-run passes the right one as ${segment})");
  if (atom->tag_enable == 0) fail("atoms need IDs (atom_modify id yes)");
  try {
    checkpoint_ = ex::checkpointPlanFromEnvironment();
    resumeExchange_ = ex::resumeExchangeFromEnvironment();
  } catch (const ex::ExchangeError& e) {
    fail(e.what());
  }
  // A checkpointed run rebuilds its neighbour lists at each checkpoint step (as LIGGGHTS does
  // at a `restart` step): the resumed run's setup builds them from the same positions, so both
  // sum each atom's contact forces in the same order from there on.
  if (checkpoint_.active()) force_reneighbor = 1;
  next_reneighbor = -1;
  restart_global = 1;
  restart_peratom = 1;
  atom->add_callback(1);
  atom->add_callback(0);  // answer_ moves with the atoms
  grow_arrays(atom->nmax);
  nevery = 1;

  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = kPerAtomColumns;
  peratom_freq = 1;
}

FixCoupleFoam::~FixCoupleFoam() {
  if (channel_) {
    try {
      channel_->finish();
    } catch (...) {
    }
    channel_.reset();
  }
  atom->delete_callback(id, 1);
  atom->delete_callback(id, 0);
  memory->destroy(perAtom_);
  memory->destroy(answer_);
}

int FixCoupleFoam::setmask() {
  return FixConst::POST_FORCE |
         (checkpoint_.active() ? FixConst::END_OF_STEP | FixConst::PRE_EXCHANGE : 0);
}

void FixCoupleFoam::init() {
  shapes_ = nullptr;
  for (int i = 0; i < modify->nfix; ++i)
    if (std::strcmp(modify->fix[i]->style, "polyhedron/shapes") == 0)
      shapes_ = static_cast<FixPolyhedronShapes*>(modify->fix[i]);

  if (!fieldsGiven_) {
    fields_ = ex::FieldSet{ex::Field::Position, ex::Field::Velocity, ex::Field::Volume,
                           ex::Field::EquivalentDiameter, ex::Field::FluidForce};
    // orientation and template only for the projected area A' (eq. 17), whose input is the
    // shapes file: a scene that does not ask for it does not transfer them
    if (shapes_ && !shapesFile_.empty())
      fields_ = fields_.with(ex::Field::Orientation).with(ex::Field::ShapeId);
    if (implicit_)
      fields_ = fields_.with(ex::Field::ExchangeCoefficient).with(ex::Field::FluidVelocity);
  }
  if (!fields_.contains(ex::Field::FluidForce))
    error->all(FLERR, "fix couple/foam: 'fields' must contain fluidForce");
  if (implicit_ && !(fields_.contains(ex::Field::ExchangeCoefficient) &&
                     fields_.contains(ex::Field::FluidVelocity)))
    error->all(FLERR,
               "fix couple/foam: 'implicit yes' needs the fields exchangeCoefficient and "
               "fluidVelocity");
  if (!shapesFile_.empty() && !shapes_)
    error->all(FLERR, "fix couple/foam: 'shapes FILE' needs a fix polyhedron/shapes");
  if (shapes_ && !shapesFile_.empty()) writeShapes();
}

void FixCoupleFoam::writeShapes() {
  if (comm->me != 0) return;
  std::ofstream out(shapesFile_);
  if (!out) {
    const std::string msg = "fix couple/foam: cannot write 'shapes " + shapesFile_ + "'";
    error->one(FLERR, msg.c_str());
  }
  // The unit templates (equivalent diameter 1, body frame): what the CFD side needs for
  // A'(d) = 1/2 sum |a_f . d| (eq. 17).
  std::vector<idem::shape::ShapeTemplateFaces> templates;
  for (int t = 0; t < shapes_->templateCount(); ++t)
    templates.push_back(
        {shapes_->templateName(t), idem::shape::faceAreaVectors(shapes_->unitShape(t))});
  idem::shape::writeShapesFile(out, templates);
}

namespace {
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

void FixCoupleFoam::setup(int vflag) {
  checkResume();
  if (lastExchange_ < 0) {
    firstStep_ = update->ntimestep;
  }
  waitSeconds_ = 0.0;
  cpuAtSetup_ = processCpuSeconds();
  if (restored_) {
    // the DEM time continues as in the run that wrote the file, to the bit (exchange stamps,
    // thermo `time`); set here, after `run` has re-based the clock
    update->atime = restoredClock_[0];
    update->atimestep = static_cast<bigint>(restoredClock_[1]);
    applyRestoredForces();  // the next step is the exchange the checkpoint was written before
    restored_ = false;
    scheduleCheckpointRebuild();
    return;
  }
  scheduleCheckpointRebuild();
  post_force(vflag);
}

// One line per run for the cost reports (cases/suffusion/analysis/cost.py): the DEM's own work
// is its loop time less the wait for the fluid; the CPU time does not count the time other jobs
// took the core (wall-clock loop times on a shared machine do).
void FixCoupleFoam::post_run() {
  double mine[2] = {waitSeconds_, processCpuSeconds() - cpuAtSetup_}, all[2] = {0.0, 0.0};
  MPI_Reduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, 0, world);
  if (comm->me == 0) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: run cost: waited %.6g s for the CFD side, CPU time %.6g s (sums over %d "
                  "rank(s))\n",
                  kStyle, all[0], all[1], comm->nprocs);
    if (screen) std::fputs(line, screen);
    if (logfile) std::fputs(line, logfile);
  }
}

void FixCoupleFoam::stop(const std::string& why) {
  if (channel_) {
    try {
      channel_->fail(why);
    } catch (...) {
    }
    channel_.reset();  // removes the segment
  }
  const std::string text = std::string(kStyle) + ": " + why;
  error->all(FLERR, text.c_str());
  std::abort();
}

void FixCoupleFoam::exchange() {
  const bigint step = update->ntimestep;
  const ex::StepStamp stamp{static_cast<std::int64_t>(step), update->get_cur_time()};
  const std::string at = " at DEM step " + std::to_string(step);
  const int nlocal = atom->nlocal;
  const int* tag = atom->tag;
  const int* mask = atom->mask;

  int localMax = 0;
  for (int i = 0; i < nlocal; ++i) localMax = std::max(localMax, tag[i]);
  int maxTag = 0;
  MPI_Allreduce(&localMax, &maxTag, 1, MPI_INT, MPI_MAX, world);

  try {
    if (!channel_) {
      ex::ChannelOptions options;
      options.stallTimeout = std::chrono::milliseconds(static_cast<long>(1000 * stallTimeout_));
      options.attachTimeout =
          std::chrono::milliseconds(static_cast<long>(1000 * attachTimeout_));
      const ex::Participant who{ex::Side::Dem, comm->me, comm->nprocs};
      if (comm->me == 0) {
        channel_ = transport_->create(segment_, who, fields_, std::max(maxTag, 1), options);
        const std::string note = channel_->attachNote();
        if (screen)
          std::fprintf(screen, "%s: created segment %s carrying %s%s\n", kStyle, segment_.c_str(),
                       fields_.toString().c_str(), note.empty() ? "" : (" (" + note + ")").c_str());
      }
      MPI_Barrier(world);
      if (comm->me != 0) channel_ = transport_->open(segment_, who, fields_, options);
    }

    channel_->beginWrite(stamp, maxTag);
    const ex::Presence presence = channel_->presence();
    const auto pos = channel_->array<ex::Field::Position>();
    const double* const* x = atom->x;
    const double* const* v = atom->v;
    const double* radius = atom->radius;
    ex::ParticleArray<ex::Vec3> vel;
    ex::ParticleArray<double> vol, deq;
    ex::ParticleArray<ex::Quat> quat;
    ex::ParticleArray<std::int32_t> shapeId, type;
    if (fields_.contains(ex::Field::Velocity)) vel = channel_->array<ex::Field::Velocity>();
    if (fields_.contains(ex::Field::Volume)) vol = channel_->array<ex::Field::Volume>();
    if (fields_.contains(ex::Field::EquivalentDiameter))
      deq = channel_->array<ex::Field::EquivalentDiameter>();
    if (fields_.contains(ex::Field::Orientation)) quat = channel_->array<ex::Field::Orientation>();
    if (fields_.contains(ex::Field::ShapeId)) shapeId = channel_->array<ex::Field::ShapeId>();
    if (fields_.contains(ex::Field::Type)) type = channel_->array<ex::Field::Type>();
    if (shapes_) shapes_->adoptNewAtoms();

    std::int64_t written = 0;
    for (int i = 0; i < nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      const ex::AtomTag t = tag[i];
      presence.mark(t);
      ++written;
      if (!pos.empty()) pos[t] = ex::Vec3{x[i][0], x[i][1], x[i][2]};
      if (!vel.empty()) vel[t] = ex::Vec3{v[i][0], v[i][1], v[i][2]};
      const bool poly = shapes_ && shapes_->isPolyhedron(i);
      // the equivalent diameter L of a polyhedron is that of the sphere of equal volume
      const double L = poly ? shapes_->equivalentDiameter(i) : 2.0 * radius[i];
      if (!vol.empty()) vol[t] = kPi / 6.0 * L * L * L;
      if (!deq.empty()) deq[t] = L;
      if (!quat.empty()) {
        if (poly) {
          const double* q = shapes_->quaternion(i);
          quat[t] = ex::Quat{q[0], q[1], q[2], q[3]};
        } else {
          quat[t] = ex::Quat{};
        }
      }
      if (!shapeId.empty()) shapeId[t] = poly ? shapes_->templateOf(i) : -1;
      if (!type.empty()) type[t] = atom->type[i];
    }
    channel_->endWrite(written);

    const auto waitStart = std::chrono::steady_clock::now();
    const std::optional<ex::StepStamp> cfd = channel_->awaitPeer();
    // Every rank must take the same branch (the next exchange starts with a collective):
    // the channel makes them see the same answer; agreeing here keeps that true by design.
    int answered = cfd ? 1 : 0, everywhere = 0;
    MPI_Allreduce(&answered, &everywhere, 1, MPI_INT, MPI_MIN, world);
    waitSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - waitStart).count();
    if (everywhere) storeAnswers();
    if (!everywhere) {
      coupled_ = false;
      if (comm->me == 0)
        error->warning(FLERR, ("fix couple/foam: the CFD side finished" + at +
                               "; the DEM run continues without fluid forces")
                                  .c_str());
    }
  } catch (const ex::PeerFailure& e) {
    stop(std::string(e.what()) + at);
  } catch (const std::exception& e) {
    stop(std::string(e.what()) + at);
  }
  lastExchange_ = step;
}

// This rank's atoms' answers of the exchange just completed, into the rows that move with them.
void FixCoupleFoam::storeAnswers() {
  const ex::Presence presence = channel_->presence();
  const auto force = channel_->array<ex::Field::FluidForce>();
  ex::ParticleArray<ex::Vec3> uf;
  ex::ParticleArray<double> K;
  if (implicit_) {
    K = channel_->array<ex::Field::ExchangeCoefficient>();
    uf = channel_->array<ex::Field::FluidVelocity>();
  }
  answerExchange_ = presence.exchange();
  for (int i = 0; i < atom->nlocal; ++i) {
    double* a = answer_[i];
    const ex::AtomTag t = atom->tag[i];
    if (!(atom->mask[i] & groupbit) || !presence.contains(t)) {
      a[0] = -1.0;
      continue;
    }
    const ex::Vec3 u = implicit_ ? uf[t] : ex::Vec3{};
    const double row[kAnswerColumns] = {answerExchange_, static_cast<double>(t), force[t].x,
                                        force[t].y, force[t].z, u.x, u.y, u.z,
                                        implicit_ ? K[t] : 0.0};
    std::copy_n(row, kAnswerColumns, a);
  }
}

void FixCoupleFoam::grow_arrays(int nmax) {
  const int before = answerRows_;
  memory->grow(answer_, nmax, kAnswerColumns, "couple/foam:answer");
  answerRows_ = nmax;
  for (int i = before; i < nmax; ++i) answer_[i][0] = -1.0;  // no answer
}

void FixCoupleFoam::copy_arrays(int i, int j, int) {
  std::copy_n(answer_[i], kAnswerColumns, answer_[j]);
}

int FixCoupleFoam::pack_exchange(int i, double* buf) {
  std::copy_n(answer_[i], kAnswerColumns, buf);
  return kAnswerColumns;
}

int FixCoupleFoam::unpack_exchange(int nlocal, double* buf) {
  std::copy_n(buf, kAnswerColumns, answer_[nlocal]);
  return kAnswerColumns;
}

void FixCoupleFoam::applyForces() {
  const int nlocal = atom->nlocal;
  if (nlocal > nmax_) {
    nmax_ = atom->nmax;
    memory->grow(perAtom_, nmax_, kPerAtomColumns, "couple/foam:perAtom");
    array_atom = perAtom_;
  }
  localForce_[0] = localForce_[1] = localForce_[2] = 0.0;
  const int* tag = atom->tag;
  const int* mask = atom->mask;
  double** f = atom->f;
  const double* const* v = atom->v;

  const bool live = coupled_ && channel_;
  for (int i = 0; i < nlocal; ++i) {
    double* out = perAtom_[i];
    for (int k = 0; k < kPerAtomColumns; ++k) out[k] = 0.0;
    const double* a = answer_[i];
    if (!live || !(mask[i] & groupbit) || a[0] != answerExchange_ || a[1] != tag[i]) continue;
    double F[3] = {a[2], a[3], a[4]};
    if (implicit_) {
      // implicit drag re-evaluated with this step's particle velocity: F_D = K (u_f - v_p)
      const double u[3] = {a[5], a[6], a[7]};
      for (int k = 0; k < 3; ++k) F[k] += a[8] * (u[k] - v[i][k]);
      out[3] = u[0];
      out[4] = u[1];
      out[5] = u[2];
      out[6] = a[8];
    }
    for (int k = 0; k < 3; ++k) {
      f[i][k] += F[k];
      out[k] = F[k];
      localForce_[k] += F[k];
    }
  }
}

void FixCoupleFoam::post_force(int) {
  const bigint step = update->ntimestep;
  if (channel_) channel_->beat();
  if (coupled_ && step != lastExchange_ && (step - firstStep_) % every_ == 0) exchange();
  applyForces();
}

double FixCoupleFoam::compute_vector(int n) {
  if (reducedStep_ != update->ntimestep) {
    MPI_Allreduce(localForce_, globalForce_, 3, MPI_DOUBLE, MPI_SUM, world);
    reducedStep_ = update->ntimestep;
  }
  return globalForce_[n];
}

double FixCoupleFoam::memory_usage() {
  return (static_cast<double>(nmax_) * kPerAtomColumns +
          static_cast<double>(answerRows_) * kAnswerColumns) * sizeof(double);
}

// ---- checkpoints and restart files (docs/idem-run.md, "Checkpoints") --------------------------

void FixCoupleFoam::end_of_step() {
  if (!coupled_ || lastExchange_ < 0) return;
  const bigint step = update->ntimestep;
  if (step == next_reneighbor) scheduleCheckpointRebuild();  // this step rebuilt the lists
  if (writesCheckpoint(step)) writeCheckpoint(static_cast<long>((step + 1 - firstStep_) / every_));
}

// Is `step` the DEM step that writes a checkpoint (the step before exchange k, k due)?
bool FixCoupleFoam::writesCheckpoint(bigint step) const {
  const bigint next = step + 1 - firstStep_;
  return next % every_ == 0 && checkpoint_.dueBefore(static_cast<long>(next / every_));
}

// Neighbour lists at checkpoints: the step that writes checkpoint k rebuilds them (and sorts the
// atoms: pre_exchange), because a resumed run's setup does both there; the next step rebuilds
// them too, because a fix defined again after read_restart may rebuild them there in the resumed
// run (LIGGGHTS's fix insert once its insertion is over: it keeps the constructor's first
// insertion step, the next one). Neighbor::decide checks next_reneighbor.
void FixCoupleFoam::scheduleCheckpointRebuild() {
  if (!checkpoint_.active()) return;
  const bigint now = update->ntimestep;
  if (writesCheckpoint(now)) {
    next_reneighbor = now + 1;
    return;
  }
  const bigint done = (now + 1 - firstStep_) / every_;  // exchanges before the next step
  const bigint k = (done / checkpoint_.every + 1) * checkpoint_.every;
  next_reneighbor = firstStep_ + k * every_ - 1;
}

// The rebuild of a checkpoint's step sorts the atoms if LIGGGHTS sorts them: a resumed run's
// setup sorts them at that step (a second sort of sorted atoms changes nothing), and both count
// the next sort from there.
void FixCoupleFoam::pre_exchange() {
  if (atom->sortfreq > 0 && writesCheckpoint(update->ntimestep)) atom->nextsort = update->ntimestep;
}

// Checkpoint k: the DEM state after the step before exchange k, as a LIGGGHTS restart file
// (with this fix's exchange sequence and the fluid force of that step), written like `restart`
// output at the end of a step, then committed atomically by rank 0.
void FixCoupleFoam::writeCheckpoint(long k) {
  const std::string file = checkpoint_.partDir(k, ex::Side::Dem, true) + "/dem.restart";
  if (comm->me == 0) {
    try {
      ex::beginCheckpointPart(checkpoint_, k, ex::Side::Dem);
    } catch (const ex::ExchangeError& e) {
      error->one(FLERR, (std::string(kStyle) + ": " + e.what()).c_str());
    }
  }
  MPI_Barrier(world);
  WriteRestart writer(lmp);
  writer.write(const_cast<char*>(file.c_str()));
  MPI_Barrier(world);
  if (comm->me != 0) return;
  char time[32], dt[32];
  std::snprintf(time, sizeof time, "%.17g", update->get_cur_time() + update->dt);
  std::snprintf(dt, sizeof dt, "%.17g", update->dt);
  try {
    ex::commitCheckpointPart(checkpoint_, k, ex::Side::Dem,
                             {{"side", "dem"},
                              {"exchange", std::to_string(k)},
                              {"time", time},
                              {"step", std::to_string(update->ntimestep)},
                              {"every", std::to_string(every_)},
                              {"timestep", dt},
                              {"ranks", std::to_string(comm->nprocs)}});
  } catch (const ex::ExchangeError& e) {
    error->one(FLERR, (std::string(kStyle) + ": " + e.what()).c_str());
  }
  if (screen)
    std::fprintf(
        screen, "%s: checkpoint %ld (coupling time %s s, DEM step " BIGINT_FORMAT ") in %s\n",
        kStyle, k, time, update->ntimestep, checkpoint_.partDir(k, ex::Side::Dem, false).c_str());
}

// A resumed run must have read the checkpoint's restart file, and stand just before its exchange.
void FixCoupleFoam::checkResume() const {
  if (resumeExchange_ < 0 || (lastExchange_ >= 0 && !restored_)) return;
  if (!restored_)
    error->all(FLERR,
               "fix couple/foam: idem-run --resume, but this fix got no coupling state from a "
               "restart file: the DEM input must read the checkpoint's restart file (read_restart "
               "${restart} when ${resume} is 1) and define this fix with the same ID "
               "(docs/idem-run.md)");
  const bigint next = update->ntimestep + 1 - firstStep_;
  if (next % every_ != 0 || next / every_ != resumeExchange_) {
    const std::string msg = std::string(kStyle) +
                            ": the restart file read stands before DEM step " +
                            std::to_string(update->ntimestep + 1) + ", not before exchange " +
                            std::to_string(resumeExchange_) + " of the checkpoint idem-run resumes";
    error->all(FLERR, msg.c_str());
  }
}

void FixCoupleFoam::applyRestoredForces() {
  // every rank gets every restored atom (atoms may have moved rank since read_restart), once
  const int mine = static_cast<int>(restoredTags_.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < comm->nprocs; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  const int total = offsets.back() + counts.back();
  std::vector<int> tags(total);
  MPI_Allgatherv(restoredTags_.data(), mine, MPI_INT, tags.data(), counts.data(), offsets.data(),
                 MPI_INT, world);
  for (int r = 0; r < comm->nprocs; ++r) {
    counts[r] *= kRestartColumns;
    offsets[r] *= kRestartColumns;
  }
  std::vector<double> columns(static_cast<size_t>(total) * kRestartColumns);
  MPI_Allgatherv(restoredColumns_.data(), mine * kRestartColumns, MPI_DOUBLE, columns.data(),
                 counts.data(), offsets.data(), MPI_DOUBLE, world);
  std::unordered_map<int, int> row;
  for (int n = 0; n < total; ++n) row[tags[n]] = n;
  restoredTags_.clear();
  restoredColumns_.clear();

  // The step written had computed its forces with the half-step velocity; this setup computed
  // them with the full-step one (damping, tangential and implicit-drag forces differ): the
  // stored totals replace them, unless a fix after this one still adds forces in its setup.
  const bool totals = !forceFixAfterThis();
  applyForces();  // no channel yet: sizes the output array and zeroes it
  double** f = atom->f;
  double** torque = atom->torque;
  for (int i = 0; i < atom->nlocal; ++i) {
    const auto it = row.find(atom->tag[i]);
    if (!(atom->mask[i] & groupbit) || it == row.end()) continue;
    const double* c = &columns[static_cast<size_t>(it->second) * kRestartColumns];
    std::copy_n(c, kPerAtomColumns, perAtom_[i]);
    for (int k = 0; k < 3; ++k) {
      f[i][k] = totals ? c[kPerAtomColumns + k] : f[i][k] + c[k];
      if (totals && torque) torque[i][k] = c[kPerAtomColumns + 3 + k];
      localForce_[k] += c[k];
    }
  }
}

bool FixCoupleFoam::forceFixAfterThis() const {
  bool after = false;
  for (int i = 0; i < modify->nfix; ++i) {
    if (modify->fix[i] == this) {
      after = true;
    } else if (after && (modify->fix[i]->setmask() & FixConst::POST_FORCE)) {
      if (comm->me == 0)
        error->warning(FLERR, (std::string(kStyle) + ": fix " + modify->fix[i]->id +
                               " after this fix adds forces: the resumed run applies the fluid "
                               "force of the step written, but not its other forces as they were "
                               "(round-off and velocity-dependent differences; define fix " +
                               modify->fix[i]->id + " before fix " + id + ")")
                                  .c_str());
      return true;
    }
  }
  return false;
}

void FixCoupleFoam::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const double state[kGlobalRestartValues] = {static_cast<double>(firstStep_),
                                              static_cast<double>(lastExchange_),
                                              coupled_ ? 1.0 : 0.0,
                                              static_cast<double>(every_),
                                              update->atime,
                                              static_cast<double>(update->atimestep)};
  const int size = sizeof state;
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(state, sizeof state, 1, fp);
}

// Taken only when idem-run resumes (IDEM_RESUME_EXCHANGE): a restart file read otherwise starts a
// new exchange sequence at the next setup, as without checkpoints.
void FixCoupleFoam::restart(char* buf) {
  if (resumeExchange_ < 0) return;
  double state[kGlobalRestartValues];
  std::memcpy(state, buf, sizeof state);
  if (static_cast<int>(state[3]) != every_) {
    const std::string msg = std::string(kStyle) + ": 'every " + std::to_string(every_) +
                            "' but the checkpoint was written with every " +
                            std::to_string(static_cast<int>(state[3])) + "; resume with the same";
    error->all(FLERR, msg.c_str());
  }
  firstStep_ = static_cast<bigint>(state[0]);
  lastExchange_ = static_cast<bigint>(state[1]);
  coupled_ = state[2] != 0.0;
  restoredClock_[0] = state[4];
  restoredClock_[1] = state[5];
  restored_ = true;
}

int FixCoupleFoam::pack_restart(int i, double* buf) {
  buf[0] = kRestartColumns + 1;  // LAMMPS convention: the count, itself included
  for (int k = 0; k < kPerAtomColumns; ++k) buf[k + 1] = i < nmax_ ? perAtom_[i][k] : 0.0;
  for (int k = 0; k < 3; ++k) {
    buf[kPerAtomColumns + 1 + k] = atom->f[i][k];
    buf[kPerAtomColumns + 4 + k] = atom->torque ? atom->torque[i][k] : 0.0;
  }
  return kRestartColumns + 1;
}

void FixCoupleFoam::unpack_restart(int nlocal, int nth) {
  if (resumeExchange_ < 0) return;
  const double* extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[m]);
  if (static_cast<int>(extra[m]) != kRestartColumns + 1)
    error->one(FLERR, "fix couple/foam: per-atom restart data of another layout");
  restoredTags_.push_back(atom->tag[nlocal]);
  restoredColumns_.insert(restoredColumns_.end(), extra + m + 1, extra + m + 1 + kRestartColumns);
}

int FixCoupleFoam::size_restart(int) { return kRestartColumns + 1; }

int FixCoupleFoam::maxsize_restart() { return kRestartColumns + 1; }
