#include "fix_polyhedron_shapes.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "idem/constants.h"
#include "idem/rigid/rigid_body.h"
#include "idem/shape/generators.h"
#include "idem/shape/mesh_io.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "variable.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

constexpr const char* kStyle = "fix polyhedron/shapes";
constexpr const char* kShapes =
    "random corners N aspectratio AR seed S | box A B C | regular "
    "tetrahedron|cube|octahedron|dodecahedron|icosahedron | file PATH.off|.obj|.stl | sphere";
using idem::kPi;
constexpr int kBorderValues = 6;  // template, diameter, quaternion (the first 6 columns)

// splitmix64 (Steele et al. 2014): a well-mixed 64-bit hash, the same on every platform.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
double unitDouble(std::uint64_t& state) {
  state = splitmix64(state);
  return (state >> 11) * (1.0 / 9007199254740992.0);  // 53 bits in [0, 1)
}

}  // namespace

FixPolyhedronShapes::FixPolyhedronShapes(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  auto fail = [&](const std::string& what) {
    const std::string msg = std::string(kStyle) + ": " + what;
    error->all(FLERR, msg.c_str());
  };
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    fail("requires atom_style sphere or granular (radius, rmass, omega)");
  typeTemplate_.assign(atom->ntypes + 1, kSphere);
  int iarg = 3;
  auto need = [&](int count, const char* what) {
    if (iarg + count > narg) fail(std::string("expected ") + what);
  };
  bool anyType = false;
  while (iarg < narg) {
    const char* key = arg[iarg];
    if (!strcmp(key, "type")) {
      need(3, "type T SHAPE ...");
      const int type = force->inumeric(FLERR, arg[iarg + 1]);
      if (type < 1 || type > atom->ntypes)
        fail("type " + std::to_string(type) + " is not an atom type (1.." +
             std::to_string(atom->ntypes) + ")");
      iarg += 2;
      const char* kind = arg[iarg++];
      std::shared_ptr<const idem::shape::ConvexPolyhedron> shape;
      std::string name = std::string(kind);
      try {
        if (!strcmp(kind, "sphere")) {
          typeTemplate_[type] = kSphere;
          anyType = true;
          continue;
        } else if (!strcmp(kind, "random")) {
          need(6, "random corners N aspectratio AR seed S");
          if (strcmp(arg[iarg], "corners") || strcmp(arg[iarg + 2], "aspectratio") ||
              strcmp(arg[iarg + 4], "seed"))
            fail("expected random corners N aspectratio AR seed S");
          const int corners = force->inumeric(FLERR, arg[iarg + 1]);
          const double ar = force->numeric(FLERR, arg[iarg + 3]);
          const long long s = std::atoll(arg[iarg + 5]);
          if (corners < 4) fail("random corners must be >= 4, got " + std::to_string(corners));
          if (!(ar > 0.0)) fail("aspectratio must be > 0");
          name += " corners " + std::string(arg[iarg + 1]) + " AR " + arg[iarg + 3];
          shape = std::make_shared<const idem::shape::ConvexPolyhedron>(
              idem::shape::randomSpheroidPolyhedron(corners, ar, static_cast<std::uint64_t>(s))
                  .scaledToEquivalentDiameter(1.0));
          iarg += 6;
        } else if (!strcmp(kind, "box")) {
          need(3, "box A B C");
          shape = std::make_shared<const idem::shape::ConvexPolyhedron>(
              idem::shape::box(force->numeric(FLERR, arg[iarg]), force->numeric(FLERR, arg[iarg + 1]),
                               force->numeric(FLERR, arg[iarg + 2]))
                  .scaledToEquivalentDiameter(1.0));
          iarg += 3;
        } else if (!strcmp(kind, "regular")) {
          need(1, "regular NAME");
          name += std::string(" ") + arg[iarg];
          shape = std::make_shared<const idem::shape::ConvexPolyhedron>(
              idem::shape::regularSolid(idem::shape::regularSolidFromName(arg[iarg]), 1.0)
                  .scaledToEquivalentDiameter(1.0));
          iarg += 1;
        } else if (!strcmp(kind, "file")) {
          need(1, "file PATH");
          name += std::string(" ") + arg[iarg];
          shape = std::make_shared<const idem::shape::ConvexPolyhedron>(
              idem::shape::readPolyhedron(arg[iarg]).scaledToEquivalentDiameter(1.0));
          iarg += 1;
        } else {
          fail(std::string("unknown shape '") + kind + "'; accepted: " + kShapes);
        }
      } catch (const std::exception& e) {
        fail("type " + std::to_string(type) + ": " + e.what());
      }
      typeTemplate_[type] = static_cast<int>(templates_.size());
      templates_.push_back(shape);
      templateNames_.push_back(name);
      anyType = true;
    } else if (!strcmp(key, "orientation")) {
      need(2, "orientation random|aligned");
      if (!strcmp(arg[iarg + 1], "random"))
        randomOrientation_ = true;
      else if (!strcmp(arg[iarg + 1], "aligned"))
        randomOrientation_ = false;
      else
        fail(std::string("orientation '") + arg[iarg + 1] + "' is not accepted; use random or aligned");
      iarg += 2;
    } else if (!strcmp(key, "seed")) {
      need(2, "seed S");
      seed_ = static_cast<unsigned long long>(std::atoll(arg[iarg + 1]));
      iarg += 2;
    } else {
      fail(std::string("unknown keyword '") + key + "'; accepted: type T SHAPE, orientation, seed");
    }
  }
  if (!anyType) fail(std::string("needs at least one 'type T SHAPE' (SHAPE = ") + kShapes + ")");

  vector_flag = 1;
  size_vector = 4;
  peratom_flag = 1;
  size_peratom_cols = kColumns;
  peratom_freq = 1;
  global_freq = 1;
  extvector = 1;

  comm_forward = kBorderValues;
  comm_border = kBorderValues;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  atom->add_callback(2);
  restart_global = 1;
  restart_peratom = 1;
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, static_cast<int>(kColumns));

  // Scripts size polyhedra by their bounding radius (what LIGGGHTS's radius means here): offer
  // the ratio bounding/equivalent radius per type as an equal-style variable
  // idem_bounding_ratio_T, so a grading of equivalent diameters converts in the script.
  for (int t = 1; t <= atom->ntypes; ++t) {
    if (typeTemplate_[t] < 0) continue;
    const std::string name = "idem_bounding_ratio_" + std::to_string(t);
    char value[64];
    snprintf(value, sizeof(value), "%.17g", 2.0 * templates_[typeTemplate_[t]]->boundingRadius());
    char* varg[3] = {const_cast<char*>(name.c_str()), const_cast<char*>("equal"), value};
    input->variable->set(3, varg);
  }
  if (comm->me == 0 && screen)
    for (size_t t = 0; t < templates_.size(); ++t)
      fprintf(screen, "%s: template %zu '%s': %zu vertices, %zu faces, bounding/equivalent radius %.4f\n",
              kStyle, t, templateNames_[t].c_str(), templates_[t]->vertices().size(),
              templates_[t]->faces().size(), 2.0 * templates_[t]->boundingRadius());
}

FixPolyhedronShapes::~FixPolyhedronShapes() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  atom->delete_callback(id, 2);
  memory->destroy(state_);
}

int FixPolyhedronShapes::setmask() { return PRE_FORCE; }

void FixPolyhedronShapes::init() {
  if (force->newton_pair) error->all(FLERR, "fix polyhedron/shapes requires 'newton off'");
  // Adopt the atoms that exist already, so that masses and the output of the run's step 0
  // are the polyhedra's (ghosts follow in setup_pre_force).
  for (int i = 0; i < atom->nlocal; ++i)
    if (templateOf(i) == kUnadopted) adopt(i);
  // Modify::setup() calls set_arrays() on every atom of a fix that is `just_created`, which
  // would un-adopt them (and adopt() must run once per atom: it turns the sphere's mass into
  // the polyhedron's). They are initialised here, so that reset is switched off.
  just_created = 0;
}

void FixPolyhedronShapes::setup_pre_force(int) { adoptNewAtoms(); }
void FixPolyhedronShapes::pre_force(int) { adoptNewAtoms(); }

void FixPolyhedronShapes::adoptNewAtoms() {
  for (int i = 0; i < atom->nlocal; ++i)
    if (templateOf(i) == kUnadopted) adopt(i);
  // Ghosts carry shape, size and orientation; refreshed every step (orientations change).
  comm->forward_comm_fix(this);
}

void FixPolyhedronShapes::adopt(int i) {
  const int t = typeTemplate_[atom->type[i]];
  const double r = atom->radius[i];
  double* row = state_[i];
  if (t == kSphere) {
    row[kTemplate] = kSphere;
    row[kDiameter] = 2.0 * r;
    return;
  }
  const auto& unit = *templates_[t];
  const double diameter = r / unit.boundingRadius();  // unit template: L = 1
  const double density = atom->rmass[i] / (4.0 / 3.0 * kPi * r * r * r);
  atom->rmass[i] = density * unit.volume() * diameter * diameter * diameter;
  row[kTemplate] = t;
  row[kDiameter] = diameter;
  idem::rigid::Quat q = idem::rigid::Quat::Identity();
  if (randomOrientation_) {
    // Uniform random rotation (Shoemake 1992) from a hash of the seed and the atom tag.
    std::uint64_t state = splitmix64(seed_ ^ splitmix64(static_cast<std::uint64_t>(atom->tag[i])));
    const double u1 = unitDouble(state), u2 = unitDouble(state), u3 = unitDouble(state);
    q = idem::rigid::Quat(std::sqrt(u1) * std::cos(2 * kPi * u3), std::sqrt(1 - u1) * std::sin(2 * kPi * u2),
                          std::sqrt(1 - u1) * std::cos(2 * kPi * u2), std::sqrt(u1) * std::sin(2 * kPi * u3));
  }
  row[kQuaternion] = q.w();
  row[kQuaternion + 1] = q.x();
  row[kQuaternion + 2] = q.y();
  row[kQuaternion + 3] = q.z();
  double moments[3];
  principalMoments(i, moments);
  const idem::rigid::Vec3 l = idem::rigid::angularMomentum(
      q, idem::rigid::Vec3(moments[0], moments[1], moments[2]),
      idem::rigid::Vec3(atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]));
  for (int d = 0; d < 3; ++d) row[kAngularMomentum + d] = l[d];
}

void FixPolyhedronShapes::principalMoments(int i, double moments[3]) const {
  const int t = templateOf(i);
  const double diameter = state_[i][kDiameter];
  if (t < 0) {  // solid sphere
    const double r = 0.5 * diameter;
    moments[0] = moments[1] = moments[2] = 0.4 * atom->rmass[i] * r * r;
    return;
  }
  const auto& unit = *templates_[t];
  // unit template: moments per unit density scale with L^5, the volume with L^3
  const double scale = atom->rmass[i] / unit.volume() * diameter * diameter;
  for (int d = 0; d < 3; ++d) moments[d] = unit.principalMoments()[d] * scale;
}

void FixPolyhedronShapes::grow_arrays(int nmax) {
  memory->grow(state_, nmax, kColumns, "polyhedron/shapes:state");
  array_atom = state_;
  for (int i = nmax_; i < nmax; ++i) set_arrays(i);
  nmax_ = nmax;
}

void FixPolyhedronShapes::set_arrays(int i) {
  double* row = state_[i];
  std::fill_n(row, static_cast<int>(kColumns), 0.0);
  row[kTemplate] = kUnadopted;
  row[kQuaternion] = 1.0;
}

void FixPolyhedronShapes::copy_arrays(int i, int j, int) {
  std::copy_n(state_[i], static_cast<int>(kColumns), state_[j]);
}

int FixPolyhedronShapes::pack_exchange(int i, double* buf) {
  std::copy_n(state_[i], static_cast<int>(kColumns), buf);
  return kColumns;
}

int FixPolyhedronShapes::unpack_exchange(int nlocal, double* buf) {
  std::copy_n(buf, static_cast<int>(kColumns), state_[nlocal]);
  return kColumns;
}

std::string FixPolyhedronShapes::templateSignature() const {
  // Name, corner count and bounding/equivalent radius of each template: equal signatures mean
  // equal unit shapes in practice (the seeds and box sides are not all in the names).
  std::string all;
  for (size_t t = 0; t < templates_.size(); ++t) {
    char line[256];
    snprintf(line, sizeof(line), "'%s' %zu vertices ratio %.12g; ", templateNames_[t].c_str(),
             templates_[t]->vertices().size(), 2.0 * templates_[t]->boundingRadius());
    all += line;
  }
  return all;
}

void FixPolyhedronShapes::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const std::string names = templateSignature();
  const int size = static_cast<int>(names.size()) + 1;
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(names.c_str(), 1, size, fp);
}

void FixPolyhedronShapes::restart(char* buf) {
  const std::string before(buf), now = templateSignature();
  if (before != now) {
    const std::string msg = std::string(kStyle) + " " + id +
                            ": the shape templates differ from those in the restart file (there: " +
                            before + " here: " + now + "); define the same templates in the same order";
    error->all(FLERR, msg.c_str());
  }
}

int FixPolyhedronShapes::pack_restart(int i, double* buf) {
  buf[0] = kColumns + 1;  // LAMMPS convention: the count, itself included
  std::copy_n(state_[i], static_cast<int>(kColumns), buf + 1);
  return kColumns + 1;
}

void FixPolyhedronShapes::unpack_restart(int nlocal, int nth) {
  const double* extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[m]);
  if (static_cast<int>(extra[m]) != kColumns + 1)
    error->one(FLERR, "fix polyhedron/shapes: per-atom restart data of another layout");
  std::copy_n(extra + m + 1, static_cast<int>(kColumns), state_[nlocal]);
  const int t = templateOf(nlocal);
  const int expected = typeTemplate_[atom->type[nlocal]];
  if (t != kUnadopted && t != expected) {
    const std::string msg = std::string(kStyle) + " " + id + ": atom " +
                            std::to_string(atom->tag[nlocal]) + " of type " +
                            std::to_string(atom->type[nlocal]) +
                            " had template " + std::to_string(t) + " in the restart file, its type now maps to " +
                            std::to_string(expected) + "; keep the type-to-shape map of the run that wrote it";
    error->one(FLERR, msg.c_str());
  }
}

int FixPolyhedronShapes::pack_border(int n, int* list, double* buf) {
  for (int k = 0; k < n; ++k) std::copy_n(state_[list[k]], kBorderValues, buf + k * kBorderValues);
  return n * kBorderValues;
}

int FixPolyhedronShapes::unpack_border(int n, int first, double* buf) {
  for (int k = 0; k < n; ++k) std::copy_n(buf + k * kBorderValues, kBorderValues, state_[first + k]);
  return n * kBorderValues;
}

int FixPolyhedronShapes::pack_comm(int n, int* list, double* buf, int, int*) {
  pack_border(n, list, buf);
  return kBorderValues;  // LIGGGHTS 3.8: values PER ATOM (PLATFORM.md trap 3)
}

void FixPolyhedronShapes::unpack_comm(int n, int first, double* buf) { unpack_border(n, first, buf); }

double FixPolyhedronShapes::memory_usage() {
  return static_cast<double>(nmax_) * kColumns * sizeof(double);
}

double FixPolyhedronShapes::compute_vector(int n) {
  // rotational energy 1/2 w.L and angular momentum about the centres of mass
  double local[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || templateOf(i) == kUnadopted) continue;
    double moments[3];
    principalMoments(i, moments);
    const double* a = state_[i] + kAngularMomentum;
    const double* qq = state_[i] + kQuaternion;
    const idem::rigid::Vec3 l(a[0], a[1], a[2]);
    local[0] += idem::rigid::rotationalEnergy(
        idem::rigid::Quat(qq[0], qq[1], qq[2], qq[3]),
        idem::rigid::Vec3(moments[0], moments[1], moments[2]), l);
    for (int d = 0; d < 3; ++d) local[1 + d] += l[d];
  }
  double global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, world);
  return global[n];
}

const idem::shape::ConvexPolyhedron& FixPolyhedronShapes::scaledShape(int i) {
  const int t = templateOf(i);
  const double diameter = state_[i][kDiameter];
  std::uint64_t bits;
  std::memcpy(&bits, &diameter, sizeof bits);
  const std::uint64_t mixed = (bits ^ (bits >> 29) ^ static_cast<std::uint64_t>(t)) * 0x9E3779B97F4A7C15ull;
  ScaledEntry& entry = scaledMemo_[mixed >> (64 - kMemoBits)];
  if (entry.shape && entry.templateIndex == t && entry.diameter == diameter) return *entry.shape;
  const auto key = std::make_pair(t, diameter);
  auto it = scaled_.find(key);
  if (it == scaled_.end())
    it = scaled_.emplace(key, std::make_unique<const idem::shape::ConvexPolyhedron>(
                                  templates_[t]->scaled(diameter))).first;
  entry = {t, diameter, it->second.get()};
  return *entry.shape;
}

FixPolyhedronShapes* FixPolyhedronShapes::find(Modify* modify, Error* error, const char* caller) {
  for (int i = 0; i < modify->nfix; ++i)
    if (!strcmp(modify->fix[i]->style, "polyhedron/shapes"))
      return static_cast<FixPolyhedronShapes*>(modify->fix[i]);
  if (caller) {
    const std::string msg = std::string(caller) +
                            " needs a fix polyhedron/shapes (which atom types are polyhedra)";
    error->all(FLERR, msg.c_str());
  }
  return nullptr;
}
