// The triangles of LIGGGHTS `fix mesh/surface` meshes as core WallTriangles, and the candidate
// triangles of each local atom from the meshes' own neighbour lists (fix neighlist/mesh, as
// stock fix wall/gran uses them): the mesh access of fix wall/hertz/mindlin and
// fix wall/polyhedron in their `mesh n_meshes N meshes ID ...` form.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "idem/narrowphase/triangle_wall.h"
#include "pointers.h"

namespace LAMMPS_NS {

class FixMeshSurface;

class MeshWallTriangles : protected Pointers {
 public:
  /// Reads `n_meshes N meshes ID1 .. IDN` at arg[iarg] (advanced past it); errors name `style`.
  MeshWallTriangles(LAMMPS* lmp, const char* style, int narg, char** arg, int& iarg);
  /// Creates each mesh's wall neighbour list for the fix's group (stock createWallNeighList).
  void createNeighbourLists(int igroup);
  /// Checks the meshes (degenerate, non-manifold triangles) and the neighbour setup against the
  /// grains' radii: error->all naming what is wrong.
  void check(const double* radius, const int* mask, int groupbit, int nlocal);
  /// The grains' part of check, for every neighbour-list build (grains inserted later).
  void checkRadii(const double* radius, const int* mask, int groupbit, int nlocal);

  /// One candidate (atom, triangle) of this step.
  struct Candidate {
    int mesh = 0, tri = 0;  ///< mesh index, local triangle index (owned or ghost)
  };
  /// Whether local atom i can meet triangle t before the next neighbour-list build, when the
  /// two move apart by at most `slack` in the meantime; `fixed`: the mesh does not move.
  using MayMeet = std::function<bool(int i, const idem::narrowphase::WallTriangle& t,
                                     double slack, bool fixed)>;
  /// Brings the triangles up to date (all of them when the candidates are listed anew; between
  /// listings those of the candidates, and their neighbours' normals, when the mesh moves;
  /// nothing otherwise) and, after a neighbour-list build (`rebuilt`), lists per local atom its
  /// candidate triangles (firstCandidate(i) .. lastCandidate(i)): those of the meshes'
  /// neighbour lists that mayMeet keeps. Returns whether the candidates were listed anew.
  bool update(int nlocal, bool rebuilt, const MayMeet& mayMeet);
  /// Counts the listings: the candidates (and the triangles of meshes that do not move) stay
  /// the same while it does.
  unsigned listing() const { return listing_; }
  /// Whether the candidate's mesh moves (fix move/mesh): its triangles change every step.
  bool moves(const Candidate& c) const { return moves_[c.mesh]; }
  int firstCandidate(int i) const { return first_[i]; }
  int lastCandidate(int i) const { return first_[i + 1]; }
  int candidateCount() const { return static_cast<int>(candidates_.size()); }
  const Candidate& candidate(int k) const { return candidates_[k]; }
  const idem::narrowphase::WallTriangle& triangle(const Candidate& c) const {
    return triangles_[c.mesh][c.tri];
  }
  /// A key of the triangle, unique over the fix's meshes and the same on every rank.
  int key(const Candidate& c) const;
  /// The mesh's velocity at point x (barycentric on the triangle's node velocities; zero for a
  /// mesh that does not move).
  idem::narrowphase::Vec3 velocityAt(const Candidate& c, const idem::narrowphase::Vec3& x) const;
  /// The material (atom type) of the candidate's mesh: `type` of its fix mesh/surface.
  int materialType(const Candidate& c) const;
  int meshCount() const { return static_cast<int>(meshes_.size()); }
  /// Whether the candidate's fix mesh/surface has a mesh module (stress, servo) that takes the
  /// grains' forces, as stock's mesh walls feed it.
  bool feedsMesh(const Candidate& c) const { return feedsMesh_[c.mesh]; }
  /// Gives the mesh's modules the force `force` on local atom i at arm `lever` from its centre
  /// (stock's add_particle_contribution: the mesh's force and torque, per-triangle stress, wear).
  void addToMesh(int i, const Candidate& c, const idem::narrowphase::Vec3& force,
                 const idem::narrowphase::Vec3& lever) const;

 private:
  /// The triangles' nodes, normals and side planes; with `topology`, first their neighbours
  /// across each edge (local index, -1 if none here).
  void buildTriangles(int m, bool topology);
  void readTriangle(int m, int i);   // nodes, active edges and corners, normal
  void sidePlanes(int m, int i);     // from its neighbours' normals (read before)
  /// Those of the candidates (sided_) and their neighbours (read_), per moving mesh: the
  /// triangles it brings up to date between listings (empty for a mesh that does not move).
  void markInUse();
  void refreshInUse(int m);
  std::vector<std::vector<int>> read_, sided_;
  std::vector<char> moves_;  // per mesh
  unsigned listing_ = 0;
  struct Across {
    std::array<int, 3> local{{-1, -1, -1}};
    std::array<bool, 3> owns{{true, true, true}};
  };
  std::vector<std::vector<Across>> across_;
  std::vector<double***> velocity_;  // per mesh: node velocities of fix move/mesh, or null
  std::string style_;
  std::vector<FixMeshSurface*> meshes_;
  std::vector<bool> feedsMesh_;  // per mesh (check)
  std::vector<int> keyOffset_;  // per mesh: keys of its triangles start here
  std::vector<std::vector<idem::narrowphase::WallTriangle>> triangles_;
  std::vector<Candidate> candidates_;
  std::vector<int> first_;
  std::vector<std::pair<int, Candidate>> kept_;  // (atom, candidate) of a listing, reused
  std::vector<int> fill_;
};

}  // namespace LAMMPS_NS
