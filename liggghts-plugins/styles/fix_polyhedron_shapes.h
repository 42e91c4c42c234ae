#ifdef FIX_CLASS
// Registered by style_registry.cpp as "polyhedron/shapes".
#else

#ifndef LMP_FIX_POLYHEDRON_SHAPES_H
#define LMP_FIX_POLYHEDRON_SHAPES_H

#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fix.h"
#include "idem/shape/convex_polyhedron.h"

namespace LAMMPS_NS {

/// fix polyhedron/shapes: which atom types are convex polyhedra, and the per-atom state that
/// atom_style sphere cannot hold (LIGGGHTS 3.8 cannot register atom styles).
///
/// Shapes are shared templates of unit equivalent diameter; a particle stores only its template
/// index, its equivalent diameter L (the seed paper's size basis, eq. 10), its orientation
/// (unit quaternion, body -> world) and its angular momentum: 9 numbers, 72 bytes more than a
/// sphere. atom->radius is the bounding-sphere radius (the paper's first detection phase uses
/// it with the neighbour skin as the "predetermined distance").
///
/// Atoms of a polyhedral type are adopted when they first appear, however they were created
/// (create_atoms, read_data, any fix insert/*): the size follows from the radius LIGGGHTS gave
/// them (taken as the bounding radius), the mass from the density it implied (kept, with the
/// polyhedron's volume), the orientation is random (reproducible: a hash of seed and atom tag,
/// so independent of the number of ranks) or aligned. Reference: docs/fix_polyhedron_shapes.md.
class FixPolyhedronShapes : public Fix {
 public:
  FixPolyhedronShapes(class LAMMPS*, int, char**);
  ~FixPolyhedronShapes() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  int pack_border(int, int*, double*) override;
  int unpack_border(int, int, double*) override;
  int pack_comm(int, int*, double*, int, int*) override;
  void unpack_comm(int, int, double*) override;
  double memory_usage() override;
  // write_restart / read_restart: the per-atom state (shape, size, orientation, angular
  // momentum) is restored when a fix of this style is defined again with the same ID; the
  // global record (the template names) makes a changed shape list an error.
  void write_restart(FILE*) override;
  void restart(char*) override;
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return kColumns + 1; }
  int maxsize_restart() override { return kColumns + 1; }
  /// Global vector: rotational kinetic energy and total angular momentum (world) of the group.
  double compute_vector(int) override;

  // --- for the other polyhedron styles -------------------------------------------------
  /// The fix polyhedron/shapes of the run; with `caller` set, stops with an error naming the
  /// caller when there is none, otherwise returns nullptr then.
  static FixPolyhedronShapes* find(class Modify* modify, class Error* error, const char* caller);
  static constexpr int kSphere = -1;       ///< template index of an atom that is a sphere
  static constexpr int kUnadopted = -2;    ///< not yet seen by adoptNewAtoms()
  int templateOf(int i) const { return static_cast<int>(state_[i][kTemplate]); }
  bool isPolyhedron(int i) const { return state_[i][kTemplate] >= 0.0; }
  /// Unit template (equivalent diameter 1, body frame).
  const idem::shape::ConvexPolyhedron& unitShape(int t) const { return *templates_[t]; }
  int templateCount() const { return static_cast<int>(templates_.size()); }
  const std::string& templateName(int t) const { return templateNames_[t]; }
  double equivalentDiameter(int i) const { return state_[i][kDiameter]; }
  /// The shape of atom i at its size (body frame). Sizes are cached per (template, diameter):
  /// a grading of N discrete sizes holds N copies per template, whatever the particle count.
  const idem::shape::ConvexPolyhedron& scaledShape(int i);
  double* quaternion(int i) { return &state_[i][kQuaternion]; }  ///< (w, x, y, z), body -> world
  double* angularMomentum(int i) { return &state_[i][kAngularMomentum]; }  ///< world frame
  /// Principal moments of atom i (from its mass and size).
  void principalMoments(int i, double moments[3]) const;
  /// Adopts atoms created since the last call (see the class comment) and refreshes ghosts.
  void adoptNewAtoms();

 private:
  void adopt(int i);
  std::string templateSignature() const;

  std::vector<std::shared_ptr<const idem::shape::ConvexPolyhedron>> templates_;
  std::vector<std::string> templateNames_;
  std::vector<int> typeTemplate_;
  std::map<std::pair<int, double>, std::unique_ptr<const idem::shape::ConvexPolyhedron>> scaled_;  // per atom type: template index or kSphere
  /// Direct-mapped memo in front of scaled_ (asked twice per pair and step): the shapes never
  /// move or go while the fix lives, so an entry stays valid.
  struct ScaledEntry {
    int templateIndex = -1;
    double diameter = 0.0;
    const idem::shape::ConvexPolyhedron* shape = nullptr;
  };
  static constexpr int kMemoBits = 6;
  std::array<ScaledEntry, 1 << kMemoBits> scaledMemo_{};
  bool randomOrientation_ = true;
  unsigned long long seed_ = 0;

  // Per-atom state, one row per atom, also the fix's per-atom output (f_ID[1] ... f_ID[9]):
  // template index (-1 sphere, -2 not yet adopted), equivalent diameter, quaternion (4),
  // angular momentum (3).
  enum Column { kTemplate = 0, kDiameter = 1, kQuaternion = 2, kAngularMomentum = 6, kColumns = 9 };
  int nmax_ = 0;
  double** state_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
