#include "fix_nve_polyhedron.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "fix_property_global.h"
#include "idem/rigid/rigid_body.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using idem::rigid::Quat;
using idem::rigid::Vec3;

FixNVEPolyhedron::FixNVEPolyhedron(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "fix nve/polyhedron takes no arguments: fix ID group nve/polyhedron");
  time_integrate = 1;
}

int FixNVEPolyhedron::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE | PRE_NEIGHBOR; }

void FixNVEPolyhedron::init() {
  shapes_ = FixPolyhedronShapes::find(modify, error, "fix nve/polyhedron");
  if (!atom->torque_flag) error->all(FLERR, "fix nve/polyhedron requires atom_style sphere or granular");
  dt_ = update->dt;
  // Materials for the time-step check (optional: without them there is no check)
  const int n = atom->ntypes;
  auto perType = [&](const char* name) {
    return static_cast<FixPropertyGlobal*>(modify->find_fix_property(
        name, "property/global", "peratomtype", n, 0, "fix nve/polyhedron", false));
  };
  FixPropertyGlobal* youngs = perType("youngsModulus");
  FixPropertyGlobal* poisson = perType("poissonsRatio");
  shearModulus_.clear();
  poissonsRatio_.clear();
  if (youngs && poisson) {
    shearModulus_.assign(n + 1, 0.0);
    poissonsRatio_.assign(n + 1, 0.0);
    for (int t = 1; t <= n; ++t) {
      poissonsRatio_[t] = poisson->compute_vector(t - 1);
      shearModulus_[t] = youngs->compute_vector(t - 1) / (2.0 * (1.0 + poissonsRatio_[t]));
    }
  }
}

void FixNVEPolyhedron::setup(int) {
  warned_ = false;  // once per run
  checkTimeStep();
}

void FixNVEPolyhedron::pre_neighbor() { checkTimeStep(); }

// Rayleigh time of the smallest grain, T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) (the
// surface-wave time across a grain, as LIGGGHTS's fix check/timestep/gran), with r the
// equivalent-sphere radius of a polyhedron (eq. 10's L/2) and rho = m / (pi/6 L^3). Above about
// 20 % of it an explicit step is not stable for a small polyhedron wedged under load
// (tests/integration/fines_time_step; sphere fines in the same scene survive 37 %, plausibly
// because polyhedral contact forces act off the centre and also drive the rotation). A warning, not
// an error: lightly loaded scenes survive larger steps, and LIGGGHTS stops nothing for this either.
void FixNVEPolyhedron::checkTimeStep() {
  if (warned_ || shearModulus_.empty() || !shapes_) return;
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  struct {
    double value;
    int rank;
  } local{INFINITY, comm->me}, global{};
  double localInfo[3] = {0.0, 0.0, 0.0};  // diameter, tag, type of the smallest T_R
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const int t = shapes_->templateOf(i);
    if (t == FixPolyhedronShapes::kUnadopted) continue;  // adopted in pre_force: next time
    const double L =
        shapes_->isPolyhedron(i) ? shapes_->equivalentDiameter(i) : 2.0 * atom->radius[i];
    if (!(L > 0.0) || !(atom->rmass[i] > 0.0)) continue;
    const double density = atom->rmass[i] / (M_PI / 6.0 * L * L * L);
    const int type = atom->type[i];
    const double nu = poissonsRatio_[type];
    const double tr =
        M_PI * 0.5 * L * std::sqrt(density / shearModulus_[type]) / (0.1631 * nu + 0.8766);
    if (tr < local.value) {
      local.value = tr;
      localInfo[0] = L;
      localInfo[1] = static_cast<double>(atom->tag[i]);
      localInfo[2] = type;
    }
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (!std::isfinite(global.value)) return;
  MPI_Bcast(localInfo, 3, MPI_DOUBLE, global.rank, world);
  const double fraction = update->dt / global.value;
  if (fraction <= kRayleighFraction) return;
  warned_ = true;
  if (comm->me == 0) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "fix nve/polyhedron: time step %g s is %.0f %% of the Rayleigh time %.3g s of the "
             "smallest grain (atom %.0f, type %.0f, equivalent diameter %.3g m); above %.0f %% "
             "contacts of small loaded polyhedra can go unstable (grains gain energy and are "
             "shot away): use timestep <= %.3g",
             update->dt, 100.0 * fraction, global.value, localInfo[1], localInfo[2], localInfo[0],
             100.0 * kRayleighFraction, kRayleighFraction * global.value);
    error->warning(FLERR, msg);
  }
}

void FixNVEPolyhedron::reset_dt() { dt_ = update->dt; }

namespace {
Quat toQuat(const double* q) { return Quat(q[0], q[1], q[2], q[3]); }
}  // namespace

// Half-step kick of the momenta: v += dt/2 F/m, L += dt/2 T (eqs. 3-4).
void FixNVEPolyhedron::kick(int i, double halfStep) {
  const double dtfm = halfStep / atom->rmass[i];
  double* l = shapes_->angularMomentum(i);
  for (int d = 0; d < 3; ++d) {
    atom->v[i][d] += dtfm * atom->f[i][d];
    l[d] += halfStep * atom->torque[i][d];
  }
}

void FixNVEPolyhedron::initial_integrate(int) {
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (shapes_->templateOf(i) == FixPolyhedronShapes::kUnadopted) continue;  // adopted in pre_force
    kick(i, 0.5 * dt_);
    for (int d = 0; d < 3; ++d) atom->x[i][d] += dt_ * atom->v[i][d];
    double moments[3];
    shapes_->principalMoments(i, moments);
    const Vec3 inertia(moments[0], moments[1], moments[2]);
    double* q = shapes_->quaternion(i);
    const double* l = shapes_->angularMomentum(i);
    const Vec3 angmom(l[0], l[1], l[2]);
    const Quat rotated = idem::rigid::freeRotation(toQuat(q), inertia, angmom, dt_);
    q[0] = rotated.w();
    q[1] = rotated.x();
    q[2] = rotated.y();
    q[3] = rotated.z();
    const Vec3 w = idem::rigid::angularVelocity(rotated, inertia, angmom);
    for (int d = 0; d < 3; ++d) atom->omega[i][d] = w[d];
  }
}

void FixNVEPolyhedron::final_integrate() {
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (shapes_->templateOf(i) == FixPolyhedronShapes::kUnadopted) continue;
    kick(i, 0.5 * dt_);
    double moments[3];
    shapes_->principalMoments(i, moments);
    const double* l = shapes_->angularMomentum(i);
    const Vec3 w = idem::rigid::angularVelocity(toQuat(shapes_->quaternion(i)),
                                                Vec3(moments[0], moments[1], moments[2]),
                                                Vec3(l[0], l[1], l[2]));
    for (int d = 0; d < 3; ++d) atom->omega[i][d] = w[d];
  }
}
