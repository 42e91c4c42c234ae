#include "fix_wall_hertz_mindlin.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "eigen_adapters.h"
#include "error.h"
#include "fix_contact_history_idem.h"
#include "idem/narrowphase/filter_plate.h"
#include "force.h"
#include "group.h"
#include "idem/contact/sphere_contact.h"
#include "mesh_wall_triangles.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using idem::liggghts::toVec3;
using namespace FixConst;
using idem::contact::BodyState;
using idem::contact::TangentialHistory;
using idem::contact::Vec3;

namespace {
constexpr const char* kPrimitives =
    "xplane X, yplane Y, zplane Z, zcylinder RADIUS CX CY, mesh n_meshes N meshes ID1 .. IDN";
}  // namespace

FixWallHertzMindlin::FixWallHertzMindlin(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  // (styleName() is not virtual yet inside a constructor: name both styles)
  const char* style = strcmp(arg[2], "wall/polyhedron") ? "fix wall/hertz/mindlin" : "fix wall/polyhedron";
  auto fail = [&](const std::string& what) {
    const std::string msg = std::string(style) + ": " + what;
    error->all(FLERR, msg.c_str());
  };
  if (narg < 5) fail(std::string("expected a wall primitive: ") + kPrimitives);
  int iarg = 3;
  const char* prim = arg[iarg++];
  auto number = [&](const char* what) {
    if (iarg >= narg) fail(std::string("primitive ") + prim + " needs " + what);
    return force->numeric(FLERR, arg[iarg++]);
  };
  if (!strcmp(prim, "xplane")) {
    primitive_ = Primitive::XPlane;
    position_ = number("the plane coordinate");
  } else if (!strcmp(prim, "yplane")) {
    primitive_ = Primitive::YPlane;
    position_ = number("the plane coordinate");
  } else if (!strcmp(prim, "zplane")) {
    primitive_ = Primitive::ZPlane;
    position_ = number("the plane coordinate");
  } else if (!strcmp(prim, "zcylinder")) {
    primitive_ = Primitive::ZCylinder;
    position_ = number("RADIUS CX CY");
    axis_[0] = number("RADIUS CX CY");
    axis_[1] = number("RADIUS CX CY");
    if (!(position_ > 0.0)) fail("zcylinder RADIUS must be > 0");
  } else if (!strcmp(prim, "mesh")) {
    primitive_ = Primitive::Mesh;
    mesh_ = std::make_unique<MeshWallTriangles>(lmp, style, narg, arg, iarg);
  } else {
    fail(std::string("unknown wall primitive '") + prim + "'; accepted: " + kPrimitives);
  }
  while (iarg < narg) {
    const int used = options_.parse(lmp, style, narg, arg, iarg);
    if (used) {
      iarg += used;
      continue;
    }
    const char* key = arg[iarg];
    if (primitive_ == Primitive::Mesh &&
        (!strcmp(key, "material") || !strcmp(key, "velocity") || !strcmp(key, "servo") ||
         !strcmp(key, "permeable") || !strcmp(key, "bars") || !strcmp(key, "side")))
      fail(std::string("keyword ") + key +
           " does not apply to a mesh wall (its material is the "
           "type of its fix mesh/surface, its motion that of fix move/mesh)");
    if (!strcmp(key, "material")) {
      if (iarg + 1 >= narg) fail("keyword material needs an atom type");
      materialType_ = force->inumeric(FLERR, arg[iarg + 1]);
      if (materialType_ < 1 || materialType_ > atom->ntypes)
        fail("material " + std::to_string(materialType_) + " is not an atom type (1.." +
             std::to_string(atom->ntypes) + ")");
      iarg += 2;
    } else if (!strcmp(key, "velocity")) {
      if (iarg + 3 >= narg) fail("keyword velocity needs VX VY VZ");
      velocity_ = Vec3(force->numeric(FLERR, arg[iarg + 1]), force->numeric(FLERR, arg[iarg + 2]),
                       force->numeric(FLERR, arg[iarg + 3]));
      iarg += 4;
    } else if (!strcmp(key, "side")) {
      if (iarg + 1 >= narg) fail("keyword side needs in or out");
      if (primitive_ != Primitive::ZCylinder) fail("keyword side applies to zcylinder only");
      if (!strcmp(arg[iarg + 1], "in"))
        inside_ = true;
      else if (!strcmp(arg[iarg + 1], "out"))
        inside_ = false;
      else
        fail(std::string("side '") + arg[iarg + 1] + "' is not accepted; use in or out");
      iarg += 2;
    } else if (!strcmp(key, "servo")) {
      if (primitive_ == Primitive::ZCylinder) fail("servo applies to planes only");
      ++iarg;
      parseServo(narg, arg, iarg);
    } else if (!strcmp(key, "dashpot") && strcmp(style, "fix wall/polyhedron") == 0) {
      // a polyhedral wall's own keyword (its corner springs), kept here with the others
      if (iarg + 1 >= narg) fail("keyword dashpot needs effective or corners");
      if (!strcmp(arg[iarg + 1], "effective"))
        cornerDashpot_ = false;
      else if (!strcmp(arg[iarg + 1], "corners"))
        cornerDashpot_ = true;
      else
        fail(std::string("dashpot '") + arg[iarg + 1] + "' is not accepted; use effective or corners");
      iarg += 2;
    } else if (!strcmp(key, "permeable")) {
      if (iarg + 1 >= narg) fail("keyword permeable needs an OPENING (a length) or 'sealed'");
      setOpening(arg[iarg + 1], (std::string(style) + ": permeable").c_str());
      iarg += 2;
    } else if (!strcmp(key, "bars")) {
      if (iarg + 1 >= narg) fail("keyword bars needs a WIDTH (a length)");
      if (primitive_ == Primitive::ZCylinder) fail("bars applies to planes only");
      bars_ = force->numeric(FLERR, arg[iarg + 1]);
      if (!(bars_ >= 0.0)) fail("bars WIDTH must be >= 0 (0: no plate, the ideal filter)");
      if (bars_ > 0.0 && !strcmp(style, "fix wall/polyhedron"))
        fail("bars WIDTH > 0 (a filter plate with square holes) applies to spheres only, fix "
             "wall/hertz/mindlin; a polyhedral wall's permeable plane is the ideal filter (for "
             "polyhedra, give the plate as a mesh: fix wall/polyhedron mesh, "
             "cases/suffusion/dem/filter_plate_stl.py)");
      barsGiven_ = true;
      iarg += 2;
    } else {
      fail(std::string("unknown keyword '") + key +
           "'; accepted: material, velocity, side, servo, permeable, bars, " +
           (strcmp(style, "fix wall/polyhedron") ? "" : "dashpot effective|corners, ") +
           idem::liggghts::HertzMindlinOptions::keywordList());
    }
  }
  if (mesh_ && options_.twisting != idem::contact::TwistingModel::Off)
    fail("twisting_friction applies to primitive walls only (not yet to mesh walls)");
  if (mesh_ && cornerDashpot_) fail("dashpot corners applies to primitive walls only (not yet to mesh walls)");
  if (barsGiven_ && !permeableGiven_)
    fail("bars describes the plate of a permeable wall: give permeable OPENING or permeable sealed too");
  if (servo_ && velocity_[axis()] != 0.0)
    fail("servo and a velocity along the wall normal exclude each other");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;

}

FixWallHertzMindlin::~FixWallHertzMindlin() = default;

void FixWallHertzMindlin::parseServo(int narg, char** arg, int& iarg) {
  // servo force F gain G vmax V
  auto fail = [&](const std::string& what) {
    const std::string msg = std::string(styleName()) + ": servo: " + what;
    error->all(FLERR, msg.c_str());
  };
  bool haveForce = false, haveGain = false, haveVmax = false;
  while (iarg + 1 < narg) {
    const char* key = arg[iarg];
    if (!strcmp(key, "force")) {
      servoTarget_ = force->numeric(FLERR, arg[iarg + 1]);
      haveForce = true;
    } else if (!strcmp(key, "gain")) {
      servoGain_ = force->numeric(FLERR, arg[iarg + 1]);
      haveGain = true;
    } else if (!strcmp(key, "vmax")) {
      servoVmax_ = force->numeric(FLERR, arg[iarg + 1]);
      haveVmax = true;
    } else {
      break;
    }
    iarg += 2;
  }
  if (!haveForce || !haveGain || !haveVmax)
    fail("expected 'servo force F gain G vmax V' (F: target force on the wall along +axis [N], "
         "G [m/(N s)], V [m/s])");
  if (!(servoGain_ > 0.0) || !(servoVmax_ > 0.0)) fail("gain and vmax must be > 0");
  servo_ = true;
}

int FixWallHertzMindlin::axis() const {
  return primitive_ == Primitive::XPlane ? 0 : primitive_ == Primitive::YPlane ? 1 : 2;
}

double FixWallHertzMindlin::planePosition() const {
  return primitive_ == Primitive::ZCylinder ? position_ : position_ + displacement_[axis()];
}

int FixWallHertzMindlin::modify_param(int narg, char** arg) {
  // fix_modify ID permeable OPENING | fix_modify ID permeable sealed
  if (strcmp(arg[0], "permeable")) return 0;
  if (narg < 2) error->all(FLERR, "fix_modify permeable needs an OPENING or 'sealed'");
  setOpening(arg[1], "fix_modify permeable");
  return 2;
}

void FixWallHertzMindlin::setOpening(const char* value, const char* context) {
  // one place for both the fix keyword and fix_modify: OPENING > 0, or 'sealed'
  auto fail = [&](const char* what) {
    const std::string msg = std::string(context) + ": " + what;
    error->all(FLERR, msg.c_str());
  };
  if (primitive_ == Primitive::ZCylinder || primitive_ == Primitive::Mesh)
    fail("applies to planes only");
  const bool sealed = !strcmp(value, "sealed");
  opening_ = sealed ? -1.0 : force->numeric(FLERR, value);
  permeableGiven_ = true;
  if (!sealed && !(opening_ > 0.0)) fail("OPENING must be > 0");
}

double FixWallHertzMindlin::particleSize(int i) const { return 2.0 * atom->radius[i]; }

bool FixWallHertzMindlin::contactOf(int i, const Vec3& point, const Vec3& normal,
                                    idem::contact::Contact& contact) {
  const BodyState body{toVec3(atom->x[i]), toVec3(atom->v[i]), toVec3(atom->omega[i]), atom->rmass[i]};
  return idem::contact::sphereWallContact(body, atom->radius[i], point, normal, velocity_, contact);
}

void FixWallHertzMindlin::post_create() {
  // One history record per atom (partner id 0: this wall). Created here, not in the
  // constructor: Modify::add_fix must not be re-entered while it constructs this fix.
  const std::string historyId = std::string(id) + "_history";
  if (modify->find_fix(historyId.c_str()) < 0) {
    const std::string size = std::to_string(idem::contact::lawRecordSize(options_.twisting));
    // a primitive: at most one contact per atom; a mesh: a few facets, edges, corners
    char* fixarg[6] = {const_cast<char*>(historyId.c_str()),
                       group->names[igroup],
                       const_cast<char*>("contacthistory/idem"),
                       const_cast<char*>(size.c_str()),
                       const_cast<char*>("capacity"),
                       const_cast<char*>(mesh_ ? "4" : "1")};
    modify->add_fix(6, fixarg);
  }
  history_ = static_cast<FixContactHistoryIdem*>(modify->fix[modify->find_fix(historyId.c_str())]);
  if (mesh_) mesh_->createNeighbourLists(igroup);
}

void FixWallHertzMindlin::pre_delete(bool) {
  const std::string historyId = std::string(id) + "_history";
  if (modify->find_fix(historyId.c_str()) >= 0) modify->delete_fix(historyId.c_str());
}

int FixWallHertzMindlin::setmask() { return PRE_NEIGHBOR | INITIAL_INTEGRATE | POST_FORCE; }

void FixWallHertzMindlin::init() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag) {
    const std::string msg = std::string(styleName()) + " requires atom_style sphere or granular";
    error->all(FLERR, msg.c_str());
  }
  materials_.read(lmp, styleName(), options_);
  initGeometry();
}

void FixWallHertzMindlin::setup(int vflag) {
  if (mesh_) mesh_->check(atom->radius, atom->mask, groupbit, atom->nlocal);
  post_force(vflag);
}

void FixWallHertzMindlin::setup_pre_neighbor() { collectCandidates(); }

void FixWallHertzMindlin::pre_neighbor() { collectCandidates(); }

void FixWallHertzMindlin::collectCandidates() {
  // Between two neighbour-list builds no atom moves more than skin/2 (LIGGGHTS's check), so
  // from here on at most a skin; the list is rebuilt as well when the wall has moved skin/2:
  // a margin of 1.5 skins covers both.
  if (mesh_) return;  // a mesh wall has its own lists (MeshWallTriangles)
  const double margin = 1.5 * neighbor->skin;
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  candidates_.clear();
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double gap;
    if (primitive_ == Primitive::ZCylinder) {
      const double cx = axis_[0] + displacement_[0], cy = axis_[1] + displacement_[1];
      gap = std::abs(std::hypot(x[i][0] - cx, x[i][1] - cy) - position_);
    } else {
      gap = std::abs(x[i][axis()] - planePosition());
    }
    if (gap < radius[i] + margin) candidates_.push_back(i);
  }
  candidatesWallAt_ = displacement_;
  candidatesOf_ = atom->nlocal;
  candidateRecords_.assign(candidates_.size(), kUnknown);
  fullSweepDue_ = true;
}

void FixWallHertzMindlin::initial_integrate(int) {
  if (servo_) {
    // axial velocity from the force of the last step (globalForce_ is reduced every step)
    const double v = servoGain_ * (globalForce_[axis()] - servoTarget_);
    velocity_[axis()] = std::max(-servoVmax_, std::min(servoVmax_, v));
  }
  displacement_ += velocity_ * update->dt;
}

bool FixWallHertzMindlin::wallFrame(const Vec3& x, Vec3& point, Vec3& normal) const {
  switch (primitive_) {
    case Primitive::XPlane:
    case Primitive::YPlane:
    case Primitive::ZPlane: {
      const int d = primitive_ == Primitive::XPlane ? 0 : primitive_ == Primitive::YPlane ? 1 : 2;
      const double wall = position_ + displacement_[d];
      point = x;
      point[d] = wall;
      normal = Vec3::Zero();
      normal[d] = x[d] >= wall ? 1.0 : -1.0;  // planes act from either side
      return true;
    }
    case Primitive::Mesh:  // meshContacts, not wallFrame
      return false;
    case Primitive::ZCylinder: {
      const double cx = axis_[0] + displacement_[0], cy = axis_[1] + displacement_[1];
      Vec3 radial(x[0] - cx, x[1] - cy, 0.0);
      const double rho = radial.norm();
      if (rho == 0.0) return false;  // on the axis: no defined normal (and far from the wall)
      radial /= rho;
      point = Vec3(cx, cy, x[2]) + position_ * radial;
      normal = inside_ ? -radial : radial;
      return true;
    }
  }
  return false;
}

bool FixWallHertzMindlin::touching(int i, idem::contact::Contact& contact) {
  const double* xi = atom->x[i];
  const double radius = atom->radius[i];
  if (primitive_ != Primitive::ZCylinder && std::abs(xi[axis()] - planePosition()) >= radius)
    return false;  // cheap reject
  const Vec3 x = toVec3(xi);
  Vec3 point, normal;
  if (!wallFrame(x, point, normal)) return false;
  // first phase: the bounding sphere (quick reject), then the size filter, then the body
  if ((x - point).dot(normal) >= radius) return false;
  if (opening_ > 0.0 && particleSize(i) <= opening_) {  // small enough for a hole
    if (!(bars_ > 0.0)) return false;                     // the ideal filter: no plate
    if (!plateFrame(x, radius, point, normal)) return false;
  }
  return contactOf(i, point, normal, contact);
}

bool FixWallHertzMindlin::plateFrame(const Vec3& x, double radius, Vec3& point,
                                     Vec3& normal) const {
  // the plate moves with the wall, holes and all
  const int d = axis(), a = (d + 1) % 3, b = (d + 2) % 3;
  const Eigen::Vector2d toSolid = idem::narrowphase::offsetToSolid(
      {opening_, bars_}, x[a] - displacement_[a], x[b] - displacement_[b]);
  if (toSolid.isZero()) return true;  // over a bar: the plane's point and normal
  point[a] += toSolid[0];
  point[b] += toSolid[1];
  const Vec3 toCentre = x - point;  // from the hole's rim
  const double distance = toCentre.norm();
  if (!(distance < radius)) return false;
  normal = toCentre / distance;
  return true;
}

void FixWallHertzMindlin::applyToAtom(int i, const Vec3& force, const Vec3& moment) {
  for (int d = 0; d < 3; ++d) {
    atom->f[i][d] += force[d];
    atom->torque[i][d] += moment[d];
    localForce_[d] -= force[d];  // the wall's reaction
  }
}

void FixWallHertzMindlin::zeroRecord(int i, long& record) {
  if (record == kAbsent) return;
  if (record == kUnknown) record = history_->recordIndex(i, 0, false);
  if (record >= 0) std::fill_n(history_->values(record), history_->historySize(), 0.0);
  record = kAbsent;
}

void FixWallHertzMindlin::post_force(int) {
  const int* type = atom->type;
  const double dt = update->dt;
  localForce_[0] = localForce_[1] = localForce_[2] = 0.0;
  if (mesh_) {
    meshPostForce();
    return;
  }
  if (atom->nlocal != candidatesOf_ ||
      (displacement_ - candidatesWallAt_).squaredNorm() > 0.25 * neighbor->skin * neighbor->skin)
    collectCandidates();
  if (history_->generation() != cachedGeneration_) {  // records moved: the indices are stale
    std::fill(candidateRecords_.begin(), candidateRecords_.end(), kUnknown);
    cachedGeneration_ = history_->generation();
  }
  history_->beginSweep();
  for (size_t k = 0; k < candidates_.size(); ++k) {
    const int i = candidates_[k];
    long& record = candidateRecords_[k];
    idem::contact::Contact contact;
    if (!touching(i, contact)) {
      zeroRecord(i, record);
      continue;
    }
    if (options_.twisting != idem::contact::TwistingModel::Off)  // the wall does not spin
      contact.kinematics.twistRate =
          idem::contact::twistRate(toVec3(atom->omega[i]), Vec3::Zero(), contact.kinematics.normal);
    if (record < 0)
      record = history_->recordIndex(i, 0, true);
    else
      history_->markVisited(record);
    double* values = history_->values(record);
    double twisting = 0.0;
    const auto result = idem::contact::contactStep(
        options_.tangential, options_.twisting, contact.kinematics, contact.patchArea,
        materials_.pair(type[i], materialType_), values, dt, !update->setupflag, twisting);
    const Vec3 force = result.normalForce + result.tangentialForce;
    // whole force (see pair hertz/mindlin) and the twisting couple
    applyToAtom(i, force, contact.leverI.cross(force) + twisting * contact.kinematics.normal);
  }
  // The first sweep over a new list of candidates erases the records of every atom it did not
  // visit; until the next list, only candidates make records, and an opened contact's record
  // is zeroed in place (a zero record is a fresh one) instead of being erased.
  if (fullSweepDue_) history_->endSweep();
  fullSweepDue_ = false;
  if (servo_) {  // the servo needs the total force every step
    MPI_Allreduce(localForce_, globalForce_, 3, MPI_DOUBLE, MPI_SUM, world);
    reducedStep_ = update->ntimestep;
  }
}

double FixWallHertzMindlin::compute_vector(int n) {
  if (reducedStep_ != update->ntimestep) {
    MPI_Allreduce(localForce_, globalForce_, 3, MPI_DOUBLE, MPI_SUM, world);
    reducedStep_ = update->ntimestep;
  }
  return globalForce_[n];
}

// ---------------------------------------------------------------------------------------

// --- mesh walls ----------------------------------------------------------------------------

void FixWallHertzMindlin::meshContacts(int i, std::vector<MeshContact>& out) {
  const BodyState body{toVec3(atom->x[i]), toVec3(atom->v[i]), toVec3(atom->omega[i]),
                       atom->rmass[i]};
  for (int k = mesh_->firstCandidate(i); k < mesh_->lastCandidate(i); ++k) {
    const auto& cand = mesh_->candidate(k);
    const auto frame = idem::narrowphase::sphereTriangleFrame(body.position, atom->radius[i],
                                                              mesh_->triangle(cand));
    if (!frame) continue;
    idem::contact::Contact c;
    if (!idem::contact::sphereWallContact(body, atom->radius[i], frame->point, frame->normal,
                                          mesh_->velocityAt(cand, frame->point), c))
      continue;
    MeshContact& added = out.emplace_back();
    added.contact = c;
    added.materialType = mesh_->materialType(cand);
    added.key = mesh_->key(cand);
    added.candidate = k;
  }
}

bool FixWallHertzMindlin::mayMeet(int i, const idem::narrowphase::WallTriangle& t, double slack,
                                  bool fixed) const {
  return idem::narrowphase::sphereMayMeet(t, toVec3(atom->x[i]), atom->radius[i], slack, fixed);
}

double* FixWallHertzMindlin::meshRecord(int i, const MeshContact& c) {
  long& record = meshRecords_[c.candidate];
  if (record >= 0) {
    history_->markVisited(record);
    return history_->values(record);
  }
  record = history_->recordIndex(i, c.key, true);
  double* values = history_->values(record);
  const int size = history_->historySize();
  const auto live = [size](const double* v) {
    for (int k = 0; k < size; ++k)
      if (v[k] != 0.0) return true;
    return false;
  };
  if (live(values)) return values;
  // A fresh record takes over the live one of the same contact kept under another triangle of
  // its plane (it moved on across a shared edge; stock's mesh history does the same), which is
  // zeroed: a polyhedron's facet names its triangles, a sphere's are its coplanar candidates.
  const auto takeOver = [&](int k) {
    if (k == c.candidate) return false;
    const long other = history_->recordIndex(i, mesh_->key(mesh_->candidate(k)), false);
    if (other < 0 || !live(history_->values(other))) return false;
    std::copy_n(history_->values(other), size, values);
    std::fill_n(history_->values(other), size, 0.0);
    meshRecords_[k] = kAbsent;  // a zero record: found afresh when it is used again
    return true;
  };
  if (c.memberCount > 0) {
    for (int m = 0; m < c.memberCount; ++m)
      if (takeOver(c.members[m])) break;
    return values;
  }
  const auto& own = mesh_->triangle(mesh_->candidate(c.candidate));
  const double sameDirection = std::cos(idem::narrowphase::Tolerances{}.featureAngle);
  for (int k = mesh_->firstCandidate(i); k < mesh_->lastCandidate(i); ++k)
    if (idem::narrowphase::coplanar(own, mesh_->triangle(mesh_->candidate(k)), sameDirection,
                                    1e-3 * atom->radius[i]) &&
        takeOver(k))
      break;
  return values;
}

void FixWallHertzMindlin::zeroUnusedRecords(int i) {
  for (int k = mesh_->firstCandidate(i); k < mesh_->lastCandidate(i); ++k) {
    long& record = meshRecords_[k];
    if (record == kAbsent) continue;
    bool used = false;
    for (const MeshContact& c : meshContacts_) used = used || c.candidate == k;
    if (used) continue;
    if (record == kUnknown) record = history_->recordIndex(i, mesh_->key(mesh_->candidate(k)), false);
    if (record >= 0) std::fill_n(history_->values(record), history_->historySize(), 0.0);
    record = kAbsent;
  }
}

void FixWallHertzMindlin::meshPostForce() {
  const int* type = atom->type;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (neighbor->ago == 0) mesh_->checkRadii(atom->radius, mask, groupbit, nlocal);
  const auto mayMeetMesh = [this](int i, const idem::narrowphase::WallTriangle& t, double slack,
                                  bool fixed) { return mayMeet(i, t, slack, fixed); };
  if (mesh_->update(nlocal, neighbor->ago == 0, mayMeetMesh)) {
    meshRecords_.assign(mesh_->candidateCount(), kUnknown);
    fullSweepDue_ = true;
  }
  if (history_->generation() != cachedGeneration_) {  // records moved: the indices are stale
    std::fill(meshRecords_.begin(), meshRecords_.end(), kUnknown);
    cachedGeneration_ = history_->generation();
  }
  history_->beginSweep();
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit) || mesh_->firstCandidate(i) == mesh_->lastCandidate(i)) continue;
    meshContacts_.clear();
    meshContacts(i, meshContacts_);
    for (const MeshContact& c : meshContacts_) {
      double* record = meshRecord(i, c);
      const auto result = idem::contact::contactLaw(options_.tangential, c.contact.kinematics,
                                                    materials_.pair(type[i], c.materialType),
                                                    record, update->dt, !update->setupflag);
      idem::contact::storeHistory(options_.tangential, result.history, record);
      const Vec3 force = result.normalForce + result.tangentialForce;
      applyToAtom(i, force, c.contact.leverI.cross(force));
      const auto& cand = mesh_->candidate(c.candidate);
      if (mesh_->feedsMesh(cand)) mesh_->addToMesh(i, cand, force, c.contact.leverI);
    }
    if (static_cast<int>(meshContacts_.size()) < mesh_->lastCandidate(i) - mesh_->firstCandidate(i))
      zeroUnusedRecords(i);
  }
  // as the primitive walls: the first sweep over new candidates erases the records of every
  // contact it did not visit; afterwards an opened contact's record is zeroed in place
  if (fullSweepDue_) history_->endSweep();
  fullSweepDue_ = false;
}
