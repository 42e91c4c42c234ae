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
         !strcmp(key, "permeable") || !strcmp(key, "side")))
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
    } else if (!strcmp(key, "permeable")) {
      if (iarg + 1 >= narg) fail("keyword permeable needs an OPENING (a length) or 'sealed'");
      setOpening(arg[iarg + 1], (std::string(style) + ": permeable").c_str());
      iarg += 2;
    } else {
      fail(std::string("unknown keyword '") + key +
           "'; accepted: material, velocity, side, servo, permeable, " +
           idem::liggghts::HertzMindlinOptions::keywordList());
    }
  }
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
  if (!sealed && !(opening_ > 0.0)) fail("OPENING must be > 0");
}

double FixWallHertzMindlin::particleSize(int i) const { return 2.0 * atom->radius[i]; }

bool FixWallHertzMindlin::contactOf(int i, const Vec3& point, const Vec3& normal,
                                    idem::contact::Contact& contact) {
  const BodyState body{toVec3(atom->x[i]), toVec3(atom->v[i]), toVec3(atom->omega[i]), atom->rmass[i]};
  const auto c = idem::contact::sphereWallContact(body, atom->radius[i], point, normal, velocity_);
  if (!c) return false;
  contact = *c;
  return true;
}

void FixWallHertzMindlin::post_create() {
  // One history record per atom (partner id 0: this wall). Created here, not in the
  // constructor: Modify::add_fix must not be re-entered while it constructs this fix.
  const std::string historyId = std::string(id) + "_history";
  if (modify->find_fix(historyId.c_str()) < 0) {
    const std::string size = std::to_string(TangentialHistory::kSize);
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

int FixWallHertzMindlin::setmask() { return INITIAL_INTEGRATE | POST_FORCE; }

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

void FixWallHertzMindlin::post_force(int) {
  double** x = atom->x;
  double** f = atom->f;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const int* type = atom->type;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  localForce_[0] = localForce_[1] = localForce_[2] = 0.0;
  if (mesh_) {
    meshPostForce();
    return;
  }

  const bool plane = primitive_ != Primitive::ZCylinder;
  const int planeAxis = plane ? axis() : 0;
  const double planeAt = plane ? planePosition() : 0.0;
  history_->beginSweep();
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (plane && std::abs(x[i][planeAxis] - planeAt) >= radius[i]) continue;  // cheap reject
    const Vec3 xi = toVec3(x[i]);
    Vec3 point, normal;
    if (!wallFrame(xi, point, normal)) continue;
    // first phase: the bounding sphere (quick reject), then the size filter, then the body
    if ((xi - point).dot(normal) >= radius[i]) continue;
    if (opening_ > 0.0 && particleSize(i) <= opening_) continue;
    idem::contact::Contact contact;
    if (!contactOf(i, point, normal, contact)) continue;
    double* record = history_->find(i, 0, true);
    const auto result = idem::contact::contactLaw(options_.tangential, contact.kinematics,
                                                  materials_.pair(type[i], materialType_), record,
                                                  dt, !update->setupflag);
    result.history.toArray(record);
    const Vec3 force = result.normalForce + result.tangentialForce;
    const Vec3 moment = contact.leverI.cross(force);  // whole force: see pair hertz/mindlin
    for (int d = 0; d < 3; ++d) {
      f[i][d] += force[d];
      torque[i][d] += moment[d];
      localForce_[d] -= force[d];
    }
  }
  history_->endSweep();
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
    const auto c = idem::contact::sphereWallContact(
        body, atom->radius[i], frame->point, frame->normal, mesh_->velocityAt(cand, frame->point));
    if (!c) continue;
    out.push_back(MeshContact{*c, mesh_->materialType(cand), mesh_->key(cand)});
  }
}

double* FixWallHertzMindlin::meshRecord(int i, const MeshContact& c) {
  if (double* record = history_->find(i, c.key, false)) return record;
  double* record = history_->find(i, c.key, true);
  for (int m = 0; m < c.memberCount; ++m)  // the facet's record, kept under another triangle
    if (c.members[m] != c.key)
      if (const double* old = history_->find(i, c.members[m], false)) {
        std::copy(old, old + history_->historySize(), record);
        break;
      }
  return record;
}

void FixWallHertzMindlin::meshPostForce() {
  double** f = atom->f;
  double** torque = atom->torque;
  const int* type = atom->type;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (neighbor->ago == 0) mesh_->check(atom->radius, mask, groupbit, nlocal);
  mesh_->update(nlocal, neighbor->ago == 0);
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
      result.history.toArray(record);
      const Vec3 force = result.normalForce + result.tangentialForce;
      const Vec3 moment = c.contact.leverI.cross(force);
      for (int d = 0; d < 3; ++d) {
        f[i][d] += force[d];
        torque[i][d] += moment[d];
        localForce_[d] -= force[d];
      }
    }
  }
  history_->endSweep();
}
