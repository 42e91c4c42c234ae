#ifdef FIX_CLASS
// Registered by style_registry.cpp as "wall/hertz/mindlin".
#else

#ifndef LMP_FIX_WALL_HERTZ_MINDLIN_H
#define LMP_FIX_WALL_HERTZ_MINDLIN_H

#include <array>
#include <memory>
#include <vector>

#include "fix.h"
#include "hertz_mindlin_materials.h"
#include "idem/contact/hertz_mindlin.h"
#include "idem/contact/sphere_contact.h"
#include "mesh_wall_triangles.h"

namespace LAMMPS_NS {

class FixContactHistoryIdem;

/// fix wall/hertz/mindlin: the Hertz–Mindlin–Deresiewicz law of pair hertz/mindlin between
/// spheres and one rigid wall primitive (xplane, yplane, zplane, zcylinder inside/outside)
/// with its own material type, and a prescribed velocity or a servo to a target force; a plane
/// can be a size-selective filter (permeable to particles not larger than an opening). Or the
/// triangles of LIGGGHTS `fix mesh/surface` meshes (`mesh n_meshes N meshes ID ...`, as stock
/// fix wall/gran), moved by fix move/mesh.
/// The geometry layer is virtual (contactOf, particleSize): fix wall/polyhedron derives.
/// Reference page: docs/fix_wall_hertz_mindlin.md.
class FixWallHertzMindlin : public Fix {
 public:
  FixWallHertzMindlin(class LAMMPS*, int, char**);
  ~FixWallHertzMindlin() override;
  void post_create() override;
  void pre_delete(bool) override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  int modify_param(int, char**) override;

 protected:
  enum class Primitive { XPlane, YPlane, ZPlane, ZCylinder, Mesh };
  /// One contact of an atom with a mesh wall: the kinematics, the material type of the mesh,
  /// the history key (a triangle's) and the candidates under whose keys the contact's record
  /// may have been kept last step (the other triangles of a merged flat facet; none: the
  /// atom's candidates in the triangle's plane).
  struct MeshContact {
    idem::contact::Contact contact;
    int materialType = 1;
    int key = 0;
    int candidate = -1;  ///< its (main) candidate of mesh()
    static constexpr int kMembers = 8;  // facets of more triangles keep the first ones
    std::array<int, kMembers> members{};
    int memberCount = 0;
  };
  virtual const char* styleName() const { return "fix wall/hertz/mindlin"; }
  virtual void initGeometry() {}
  /// Contact of local atom i with the wall, whose surface point closest to the centre and
  /// normal towards the particle are given; false if they do not touch.
  virtual bool contactOf(int i, const idem::contact::Vec3& point, const idem::contact::Vec3& normal,
                         idem::contact::Contact& contact);
  /// Size compared with the opening of a permeable wall: the diameter of a sphere.
  virtual double particleSize(int i) const;
  /// The contacts of local atom i with the mesh triangles it may touch (mesh() candidates).
  virtual void meshContacts(int i, std::vector<MeshContact>& out);
  /// Whether local atom i can meet mesh triangle t before the next neighbour-list build
  /// (MeshWallTriangles::MayMeet): the sphere test.
  virtual bool mayMeet(int i, const idem::narrowphase::WallTriangle& t, double slack,
                       bool fixed) const;
  const MeshWallTriangles& mesh() const { return *mesh_; }
  /// Closest wall point and normal towards the particle, for centre x.
  bool wallFrame(const idem::contact::Vec3& x, idem::contact::Vec3& point,
                 idem::contact::Vec3& normal) const;
  Primitive primitive() const { return primitive_; }
  /// Axis coordinate of the plane (moved), or the cylinder radius; cylinder axis (moved).
  double planePosition() const;
  const idem::contact::Vec3& wallVelocity() const { return velocity_; }
  bool inside() const { return inside_; }
  /// Whether the law needs the contact's patch area (twisting_friction patch).
  bool wantsPatchArea() const { return options_.twisting != idem::contact::TwistingModel::Off; }
  /// fix wall/polyhedron's `dashpot corners`: each corner spring has its own dashpot.
  bool cornerDashpot() const { return cornerDashpot_; }

 private:
  void parseServo(int narg, char** arg, int& iarg);
  void setOpening(const char* value, const char* context);
  /// A particle small enough for a hole of a plate with bars (keyword bars): the point of the
  /// plate's solid part closest to centre x and the normal from it, given the plane's point and
  /// normal (idem/narrowphase/filter_plate.h); false if that point is a radius or more away.
  bool plateFrame(const idem::contact::Vec3& x, double radius, idem::contact::Vec3& point,
                  idem::contact::Vec3& normal) const;
  int axis() const;  // 0, 1, 2 for x/y/zplane
  void collectCandidates();

  // The local atoms of the group that can reach the wall before the next neighbour-list build
  // (as stock wall/gran's primitive walls keep one): the per-step sweep visits only these.
  std::vector<int> candidates_;
  idem::contact::Vec3 candidatesWallAt_ = idem::contact::Vec3::Zero();  // displacement_ then
  int candidatesOf_ = -1;  // atom->nlocal then
  bool fullSweepDue_ = true;  // the history's first sweep over a new list covers every atom
  // Each candidate's record index (as the pair styles keep per neighbour entry): kUnknown after
  // a new list or a history relayout (generation change), kAbsent when it has no live record.
  static constexpr long kUnknown = -2, kAbsent = -3;
  std::vector<long> candidateRecords_;
  unsigned cachedGeneration_ = 0;
  /// Whether candidate i touches the wall, and the contact if it does.
  bool touching(int i, idem::contact::Contact& contact);
  /// An opened contact: the record of candidate i, if any, is zeroed in place.
  void zeroRecord(int i, long& record);
  /// A contact's force and moment on local atom i, and the reaction into the wall's total.
  void applyToAtom(int i, const idem::contact::Vec3& force, const idem::contact::Vec3& moment);
  void meshPostForce();
  /// The history record of a mesh contact: under its key; a fresh (zero) one takes over the
  /// live record of another of its members (MeshContact), which is zeroed.
  double* meshRecord(int i, const MeshContact& c);
  /// Zeroes the records of atom i's candidates that gave no contact this step.
  void zeroUnusedRecords(int i);
  std::vector<long> meshRecords_;  // per mesh candidate, as candidateRecords_

  Primitive primitive_ = Primitive::ZPlane;
  double position_ = 0.0;            // plane coordinate, or cylinder radius
  double axis_[2] = {0.0, 0.0};      // cylinder axis (x, y)
  bool inside_ = true;               // cylinder side the particles are on
  bool cornerDashpot_ = false;       // wall/polyhedron: dashpot corners
  int materialType_ = 1;
  idem::contact::Vec3 velocity_ = idem::contact::Vec3::Zero();
  // servo: axial velocity = gain (F_axis - target), |.| <= vmax (planes only)
  bool servo_ = false;
  double servoTarget_ = 0.0, servoGain_ = 0.0, servoVmax_ = 0.0;
  // size-selective filter: particles with particleSize() <= opening pass through
  double opening_ = -1.0;  // < 0: sealed
  bool permeableGiven_ = false, barsGiven_ = false;
  // bars: the filter is a plate with square holes of side opening_ between bars this wide
  // (0: no plate, the ideal size-selective filter)
  double bars_ = 0.0;
  idem::contact::Vec3 displacement_ = idem::contact::Vec3::Zero();
  idem::liggghts::HertzMindlinOptions options_;
  idem::liggghts::HertzMindlinMaterials materials_;
  FixContactHistoryIdem* history_ = nullptr;
  std::unique_ptr<MeshWallTriangles> mesh_;  // Primitive::Mesh only
  std::vector<MeshContact> meshContacts_;    // per atom, reused
  double localForce_[3] = {0.0, 0.0, 0.0};
  double globalForce_[3] = {0.0, 0.0, 0.0};
  bigint reducedStep_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
