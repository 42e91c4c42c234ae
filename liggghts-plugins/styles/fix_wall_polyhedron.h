#ifdef FIX_CLASS
// Registered by style_registry.cpp as "wall/polyhedron".
#else

#ifndef LMP_FIX_WALL_POLYHEDRON_H
#define LMP_FIX_WALL_POLYHEDRON_H

#include <cstdint>
#include <vector>

#include "fix_wall_hertz_mindlin.h"
#include "idem/narrowphase/triangle_wall.h"

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// fix wall/polyhedron: fix wall/hertz/mindlin for convex polyhedra (and spheres among them):
/// the same primitives, material, velocity, servo and size-selective filter; the contact of a
/// polyhedron is its true one (idem::narrowphase planeContact / cylinderContact), its size
/// for the filter the side of the smallest square channel it passes (the seed paper's particle
/// size, Fig. 3a). Reference page: docs/fix_wall_polyhedron.md.
class FixWallPolyhedron : public FixWallHertzMindlin {
 public:
  FixWallPolyhedron(class LAMMPS* lmp, int narg, char** arg);

 protected:
  const char* styleName() const override { return "fix wall/polyhedron"; }
  void initGeometry() override;
  bool contactOf(int i, const idem::contact::Vec3& point, const idem::contact::Vec3& normal,
                 idem::contact::Contact& contact) override;
  double particleSize(int i) const override;
  void meshContacts(int i, std::vector<MeshContact>& out) override;
  bool mayMeet(int i, const idem::narrowphase::WallTriangle& t, double slack,
               bool fixed) const override;

 private:
  FixPolyhedronShapes* shapes_ = nullptr;
  mutable std::vector<double> templateSieve_;  // square-channel size of each unit template
  struct Facet {  // the corner springs of one atom on one plane of a mesh: one contact
    idem::narrowphase::FacetSprings springs;
    std::vector<int> candidates;   // the triangles holding its corners
    int main = -1, mainCount = 0;  // the one holding most (the history key)
    int begun = -1;                // the candidate whose plane it is
  };
  std::vector<Facet> facets_;                  // reused
  std::vector<idem::narrowphase::Vec3> arms_;  // the corners of the atom in hand, R v_k
  /// Per mesh candidate k of atom i: bit j set when candidate firstCandidate(i) + j (< k) lies
  /// in k's plane (onFacetPlane's test, a function of the two triangles and the grain's size),
  /// for triangles that do not move, once per listing; kNotListed: test it each step.
  static constexpr std::uint64_t kNotListed = std::uint64_t(1) << 63;
  std::vector<std::uint64_t> samePlane_;
  unsigned samePlaneListing_ = ~0u;
  void listSamePlanes();
  bool inFacetPlane(int i, const Facet& f, int k, double cosAngle) const;
};

}  // namespace LAMMPS_NS

#endif
#endif
