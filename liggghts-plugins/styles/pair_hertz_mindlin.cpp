#include "pair_hertz_mindlin.h"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "eigen_adapters.h"
#include "error.h"
#include "fix.h"
#include "fix_contact_history_idem.h"
#include "force.h"
#include "idem/contact/sphere_contact.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using idem::liggghts::toVec3;
using idem::contact::BodyState;
using idem::contact::TangentialHistory;
using idem::contact::Vec3;

namespace {
constexpr const char* kHistoryFixId = "idem_pair_history";

}  // namespace

PairHertzMindlin::PairHertzMindlin(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 0;
  no_virial_fdotr_compute = 1;
}

PairHertzMindlin::~PairHertzMindlin() {
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairHertzMindlin::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) setflag[i][j] = 0;
}

void PairHertzMindlin::settings(int narg, char** arg) {
  options_ = {};
  for (int iarg = 0; iarg < narg;) {
    int used = options_.parse(lmp, styleName(), narg, arg, iarg);
    if (!used) used = parseKeyword(narg, arg, iarg);
    if (!used) {
      const std::string msg = std::string(styleName()) + ": unknown keyword '" + arg[iarg] +
                              "'; accepted: " + keywordList();
      error->all(FLERR, msg.c_str());
    }
    iarg += used;
  }
}

void PairHertzMindlin::coeff(int narg, char** arg) {
  if (narg != 2) {
    const std::string msg = std::string(styleName()) +
                            ": expected 'pair_coeff I J' (materials come from fix "
                            "property/global, not from pair_coeff)";
    error->all(FLERR, msg.c_str());
  }
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);
  int count = 0;
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      setflag[i][j] = 1;
      ++count;
    }
  if (count == 0) {
    const std::string msg = std::string(styleName()) + ": pair_coeff matched no atom types";
    error->all(FLERR, msg.c_str());
  }
}

void PairHertzMindlin::init_style() {
  auto require = [&](bool ok, const char* what) {
    if (!ok) {
      const std::string msg = std::string(styleName()) + " requires " + what;
      error->all(FLERR, msg.c_str());
    }
  };
  require(atom->radius_flag && atom->rmass_flag && atom->omega_flag && atom->torque_flag,
          "atom_style sphere or granular (radius, rmass, omega, torque)");
  require(comm->ghost_velocity != 0,
          "ghost atoms to store velocity: use 'communicate single vel yes'");
  require(!force->newton_pair, "'newton off' (contact history is kept by the owner of each atom)");

  // Half neighbour list with the size-based (radius + skin) criterion of granular styles.
  const int irequest = neighbor->request(this);
  neighbor->requests[irequest]->half = 0;
  neighbor->requests[irequest]->gran = 1;

  // Every run starts afresh: Neighbor::init() (each run) resets neighbor->ncalls to 0, so the
  // first build of this run can have the count the last build of the previous run had (one
  // build per run: the setup's) while the list differs (cutoffs from fixes that were removed,
  // other atoms): without this the cached record indices of the old list would be used with
  // the new one (entries beyond entryRecords_, wrong records).
  cachedBuild_ = -1;

  // The history fix persists across runs; create it once.
  const int ifix = modify->find_fix(kHistoryFixId);
  if (ifix >= 0) {
    history_ = static_cast<FixContactHistoryIdem*>(modify->fix[ifix]);
  } else {
    std::string size = std::to_string(lawRecordSize() + geometryHistorySize());
    char* fixarg[4] = {const_cast<char*>(kHistoryFixId), const_cast<char*>("all"),
                       const_cast<char*>("contacthistory/idem"), const_cast<char*>(size.c_str())};
    modify->add_fix(4, fixarg);
    history_ = static_cast<FixContactHistoryIdem*>(modify->fix[modify->find_fix(kHistoryFixId)]);
  }

  // One rank: no atom ever changes rank, so a contact between two local atoms needs one
  // record (a's). On several ranks both atoms keep one, so that the record goes along
  // with whichever atom migrates (LIGGGHTS moves atoms between ranks in many commands).
  history_->setOneRecordPerPair(comm->nprocs == 1);
  if (history_->historySize() != lawRecordSize() + geometryHistorySize()) {
    const std::string msg = std::string(styleName()) + ": the contact history fix " + kHistoryFixId +
                            " holds " + std::to_string(history_->historySize()) +
                            " values per contact, this style needs " +
                            std::to_string(lawRecordSize() + geometryHistorySize()) +
                            " (twisting_friction patch adds one): an earlier pair style's history "
                            "is still defined; use 'clear' before changing pair styles";
    error->all(FLERR, msg.c_str());
  }
  materials_.read(lmp, styleName(), options_);
  initGeometry();

  // Largest radius per type, of present atoms and of those that insertion fixes will create.
  const int n = atom->ntypes;
  std::vector<double> local(n + 1, 0.0);
  for (int i = 0; i < modify->nfix; ++i) {
    if (!modify->fix[i]->use_rad_for_cut_neigh_and_ghost()) continue;
    for (int t = 1; t <= n; ++t) local[t] = std::max(local[t], modify->fix[i]->max_rad(t));
  }
  for (int i = 0; i < atom->nlocal; ++i)
    local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
  maxRadius_.assign(n + 1, 0.0);
  MPI_Allreduce(local.data(), maxRadius_.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
}

double PairHertzMindlin::init_one(int i, int j) {
  if (!allocated) allocate();
  if (setflag[i][j] == 0 && setflag[j][i] == 0) {
    const std::string msg = std::string(styleName()) + ": no pair_coeff for atom types " +
                            std::to_string(i) + " " + std::to_string(j);
    error->all(FLERR, msg.c_str());
  }
  return maxRadius_[i] + maxRadius_[j];
}

namespace {
// How far ahead in the neighbour list the records are fetched (a few pairs' worth of work
// covers a memory latency).
constexpr long kPrefetchAhead = 8;
inline void prefetchRecord(const double* record, int size) {
  // every cache line the record touches: a polyhedral pair's (15 doubles) spans three lines
  // at seven of its eight offsets
  for (int k = 0; k < size; k += 8) __builtin_prefetch(record + k);
  __builtin_prefetch(record + size - 1);
}
}  // namespace

void PairHertzMindlin::compute(int eflag, int vflag) {
  if (eflag || vflag)
    ev_setup(eflag, vflag);
  else
    evflag = vflag_fdotr = 0;

  double** x = atom->x;
  double** f = atom->f;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const int* type = atom->type;
  const tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;

  const bool keepsGeometry = geometryHistorySize() > 0;
  const bool onePerPair = history_->oneRecordPerPair();
  const int historySize = history_->historySize();
  const int lawSize = lawRecordSize();
  if (recordContacts_) contacts_.clear();
  const int inum = list->inum;
  const int* ilist = list->ilist;

  // After a neighbour-list build (atoms may have moved between ranks, been sorted, inserted or
  // deleted): erase the records of contacts that opened, forget the cached indices.
  if (neighbor->ncalls != cachedBuild_) {
    cachedBuild_ = neighbor->ncalls;
    history_->dropStale();
    long entries = 0;
    for (int ii = 0; ii < inum; ++ii) entries += list->numneigh[ilist[ii]];
    entryRecords_.resize(entries);
  }
  // Records moved (compacted, atoms copied, exchanged or created): the cached indices are stale.
  auto forgetStaleIndices = [&]() {
    if (history_->generation() == cachedGeneration_) return;
    std::fill(entryRecords_.begin(), entryRecords_.end(), EntryRecords{kUnknown, kUnknown});
    cachedGeneration_ = history_->generation();
  };
  forgetStaleIndices();
  history_->beginSweep();

  const bool anyRecord = history_->hasStorage();
  // What a contact step touches of a record (a `history` law without twisting: its first
  // three doubles), so that no second cache line is fetched for nothing.
  const int footprint = keepsGeometry || options_.twisting != idem::contact::TwistingModel::Off
                            ? historySize
                            : idem::contact::lawFootprint(options_.tangential);
  long entry = 0;
  const long entryCount = static_cast<long>(entryRecords_.size());
  for (int ii = 0; ii < inum; ++ii) {
    const int i0 = ilist[ii];
    const int* jlist = list->firstneigh[i0];
    const int jnum = list->numneigh[i0];
    if (jnum > 0) beginPairsOf(i0);
    for (int jj = 0; jj < jnum; ++jj, ++entry) {
      const int j0 = jlist[jj] & NEIGHMASK;
      // The records live with the atoms, not in neighbour order: ask for those of a pair a
      // few entries ahead so that their cache misses overlap this pair's work (unhidden, the
      // load of the history is a fifth of the sphere benchmark's time).
      // Whether a pair touches is data, not a pattern: the record index is selected (an absent
      // one fetches record 0, harmlessly), not branched on, which would mispredict often.
      if (entry + kPrefetchAhead < entryCount && anyRecord) {
        const EntryRecords& ahead = entryRecords_[entry + kPrefetchAhead];
        prefetchRecord(history_->values(std::max(ahead.a, 0L)), footprint);
        if (ahead.b >= 0) prefetchRecord(history_->values(ahead.b), footprint);
      }
      EntryRecords& records = entryRecords_[entry];
      // Canonical order (lower tag first): every rank that sees this pair computes the same
      // bits, so 1 and N ranks give the same physics and both atoms' records stay identical.
      // Selected without a branch, for the same reason.
      const int swapMask = -static_cast<int>(tag[j0] < tag[i0]);
      const int a = i0 ^ ((i0 ^ j0) & swapMask);
      const int b = i0 ^ j0 ^ a;
      const bool localA = a < nlocal, localB = b < nlocal;
      // The record lives with a, and with b only where a is not this rank's to update (a
      // ghost); see FixContactHistoryIdem::setOneRecordPerPair.
      const bool recordOnB = localB && !(onePerPair && localA);
      // An opened contact: its records are zeroed in place (erased at the next list build).
      auto closeRecords = [&]() {
        if (records.a == kAbsent) return;
        if (records.a == kUnknown) {  // a record from before the list build may be live
          records.a = localA ? history_->recordIndex(a, tag[b], false) : -1;
          records.b = recordOnB ? history_->recordIndex(b, tag[a], false) : -1;
        }
        if (records.a >= 0) std::fill_n(history_->values(records.a), historySize, 0.0);
        if (records.b >= 0) std::fill_n(history_->values(records.b), historySize, 0.0);
        records = {kAbsent, kAbsent};
      };

      // Quick reject before any other work: bounding spheres apart.
      const double dx = x[i0][0] - x[j0][0], dy = x[i0][1] - x[j0][1], dz = x[i0][2] - x[j0][2];
      const double radsum = radius[i0] + radius[j0];
      if (dx * dx + dy * dy + dz * dz >= radsum * radsum) {
        closeRecords();
        continue;
      }

      // Styles that keep geometry state (e.g. a warm start) hold a record while the bounding
      // spheres overlap; the others only while the bodies touch.
      double* recordA = nullptr;
      double* recordB = nullptr;
      auto openRecords = [&]() {
        if (records.a < -1) {  // unknown or absent: find or create both
          // Room first, so that creating the two records grows nothing between them (a new
          // record never moves the others; a record erased or an atom copied does, and
          // changes the generation).
          if (localA) history_->reserveOne(a);
          if (recordOnB) history_->reserveOne(b);
          forgetStaleIndices();
          records.a = localA ? history_->recordIndex(a, tag[b], true) : -1;
          records.b = recordOnB ? history_->recordIndex(b, tag[a], true) : -1;
        } else {
          if (records.a >= 0) history_->markVisited(records.a);
          if (records.b >= 0) history_->markVisited(records.b);
        }
        recordA = records.a >= 0 ? history_->values(records.a) : nullptr;
        recordB = records.b >= 0 ? history_->values(records.b) : nullptr;
      };
      if (keepsGeometry) openRecords();
      double* geometry = keepsGeometry ? (recordA ? recordA : recordB) + lawSize : nullptr;
      idem::contact::Contact contact;
      const bool touching = contactOf(a, b, geometry, contact);
      if (keepsGeometry) {
        double* other = recordA ? recordB : nullptr;  // the second local record, if any
        if (!touching) std::fill_n(recordA ? recordA : recordB, lawSize, 0.0);
        if (other) std::copy_n(recordA, historySize, other);
      }
      if (!touching) {
        if (!keepsGeometry) closeRecords();
        continue;
      }
      if (!keepsGeometry) openRecords();
      if (options_.twisting != idem::contact::TwistingModel::Off)
        contact.kinematics.twistRate = idem::contact::twistRate(toVec3(atom->omega[a]), toVec3(atom->omega[b]),
                                                                contact.kinematics.normal);

      // (a run's setup advances no contact history, under either tangential law, as LIGGGHTS)
      double twisting = 0.0;
      const auto result = idem::contact::contactStep(
          options_.tangential, options_.twisting, contact.kinematics, contact.patchArea,
          materials_.pair(type[a], type[b]), recordA ? recordA : recordB, dt, !update->setupflag,
          twisting);
      if (recordA && recordB) std::copy_n(recordA, lawSize, recordB);

      const Vec3 force = result.normalForce + result.tangentialForce;
      // Torque of the whole force about each centre: for spheres the normal force passes
      // through the centres (its moment vanishes to rounding), for polyhedra it does not; and
      // the twisting couple about the normal (twisting_friction patch).
      const Vec3 couple = twisting * contact.kinematics.normal;
      const Vec3 torqueA = contact.leverI.cross(force) + couple;
      const Vec3 torqueB = contact.leverJ.cross(-force) - couple;
      for (int d = 0; d < 3; ++d) {
        if (localA) {
          f[a][d] += force[d];
          torque[a][d] += torqueA[d];
        }
        if (localB) {
          f[b][d] -= force[d];
          torque[b][d] += torqueB[d];
        }
      }
      if (recordContacts_ && localA) {  // each contact once over all ranks: by its lower-tag atom
        ContactOutput out;
        for (int d = 0; d < 3; ++d) {
          out.point[d] = x[a][d] + contact.leverI[d];
          out.normalForce[d] = result.normalForce[d];
          out.tangentialForce[d] = result.tangentialForce[d];
        }
        out.id[0] = tag[a];
        out.id[1] = tag[b];
        out.type = lastContactType_;
        contacts_.push_back(out);
      }
      if (evflag) {
        const double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
        ev_tally_xyz(a, b, nlocal, 0, 0.0, 0.0, force[0], force[1], force[2], del[0], del[1],
                     del[2]);
      }
    }
  }
}

bool PairHertzMindlin::contactOf(int a, int b, double* /*geometryHistory*/,
                                 idem::contact::Contact& contact) {
  double** x = atom->x;
  double** v = atom->v;
  double** omega = atom->omega;
  const BodyState bodyA{toVec3(x[a]), toVec3(v[a]), toVec3(omega[a]), atom->rmass[a]};
  const BodyState bodyB{toVec3(x[b]), toVec3(v[b]), toVec3(omega[b]), atom->rmass[b]};
  return idem::contact::sphereSphereContact(bodyA, atom->radius[a], bodyB, atom->radius[b], contact);
}
