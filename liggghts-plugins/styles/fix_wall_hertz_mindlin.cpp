#include "fix_wall_hertz_mindlin.h"

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"
#include "fix_contact_history_idem.h"
#include "force.h"
#include "group.h"
#include "idem/contact/sphere_contact.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using idem::contact::BodyState;
using idem::contact::TangentialHistory;
using idem::contact::Vec3;

namespace {
constexpr const char* kStyle = "fix wall/hertz/mindlin";
constexpr const char* kPrimitives = "xplane X, yplane Y, zplane Z, zcylinder RADIUS CX CY";
Vec3 vec(const double* a) { return Vec3(a[0], a[1], a[2]); }
}  // namespace

FixWallHertzMindlin::FixWallHertzMindlin(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  auto fail = [&](const std::string& what) {
    const std::string msg = std::string(kStyle) + ": " + what;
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
  } else {
    fail(std::string("unknown wall primitive '") + prim + "'; accepted: " + kPrimitives);
  }
  while (iarg < narg) {
    const int used = options_.parse(lmp, kStyle, narg, arg, iarg);
    if (used) {
      iarg += used;
      continue;
    }
    const char* key = arg[iarg];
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
    } else {
      fail(std::string("unknown keyword '") + key + "'; accepted: material, velocity, side, " +
           idem::liggghts::HertzMindlinOptions::keywordList());
    }
  }
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;

}

void FixWallHertzMindlin::post_create() {
  // One history record per atom (partner id 0: this wall). Created here, not in the
  // constructor: Modify::add_fix must not be re-entered while it constructs this fix.
  const std::string historyId = std::string(id) + "_history";
  if (modify->find_fix(historyId.c_str()) < 0) {
    const std::string size = std::to_string(TangentialHistory::kSize);
    char* fixarg[4] = {const_cast<char*>(historyId.c_str()), group->names[igroup],
                       const_cast<char*>("contacthistory/idem"), const_cast<char*>(size.c_str())};
    modify->add_fix(4, fixarg);
  }
  history_ = static_cast<FixContactHistoryIdem*>(modify->fix[modify->find_fix(historyId.c_str())]);
}

void FixWallHertzMindlin::pre_delete(bool) {
  const std::string historyId = std::string(id) + "_history";
  if (modify->find_fix(historyId.c_str()) >= 0) modify->delete_fix(historyId.c_str());
}

int FixWallHertzMindlin::setmask() { return INITIAL_INTEGRATE | POST_FORCE; }

void FixWallHertzMindlin::init() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "fix wall/hertz/mindlin requires atom_style sphere or granular");
  materials_.read(lmp, kStyle, options_);
}

void FixWallHertzMindlin::setup(int vflag) { post_force(vflag); }

void FixWallHertzMindlin::initial_integrate(int) { displacement_ += velocity_ * update->dt; }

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
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* type = atom->type;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  localForce_[0] = localForce_[1] = localForce_[2] = 0.0;

  history_->beginSweep();
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const Vec3 xi = vec(x[i]);
    Vec3 point, normal;
    if (!wallFrame(xi, point, normal)) continue;
    const BodyState body{xi, vec(v[i]), vec(omega[i]), rmass[i]};
    const auto contact = idem::contact::sphereWallContact(body, radius[i], point, normal, velocity_);
    if (!contact) continue;
    double* record = history_->find(i, 0, true);
    const auto result = idem::contact::hertzMindlin(
        contact->kinematics, materials_.pair(type[i], materialType_),
        TangentialHistory::fromArray(record), dt);
    result.history.toArray(record);
    const Vec3 force = result.normalForce + result.tangentialForce;
    const Vec3 moment = contact->leverI.cross(result.tangentialForce);
    for (int d = 0; d < 3; ++d) {
      f[i][d] += force[d];
      torque[i][d] += moment[d];
      localForce_[d] -= force[d];
    }
  }
  history_->endSweep();
}

double FixWallHertzMindlin::compute_vector(int n) {
  if (reducedStep_ != update->ntimestep) {
    MPI_Allreduce(localForce_, globalForce_, 3, MPI_DOUBLE, MPI_SUM, world);
    reducedStep_ = update->ntimestep;
  }
  return globalForce_[n];
}
