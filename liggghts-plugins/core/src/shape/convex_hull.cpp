#include "idem/shape/convex_hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <utility>

namespace idem::shape {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

std::vector<std::array<int, 3>> hullTriangles(const std::vector<Vec3>& points) {
  std::vector<Point> in;
  in.reserve(points.size());
  for (const Vec3& p : points) in.emplace_back(p.x(), p.y(), p.z());
  std::vector<Point> outVertices;
  std::vector<std::array<std::size_t, 3>> outFaces;
  CGAL::convex_hull_3(in.begin(), in.end(), outVertices, outFaces);

  // CGAL returns copies of input points; map them back to input indices (coordinates are
  // copied exactly, and the caller has rejected duplicates).
  std::map<std::array<double, 3>, int> indexOf;
  for (std::size_t i = 0; i < points.size(); ++i)
    indexOf.emplace(std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()},
                    static_cast<int>(i));
  std::vector<int> hullToInput(outVertices.size());
  for (std::size_t i = 0; i < outVertices.size(); ++i) {
    const auto it = indexOf.find({outVertices[i].x(), outVertices[i].y(), outVertices[i].z()});
    if (it == indexOf.end()) throw std::logic_error("convexHull: CGAL returned a new point");
    hullToInput[i] = it->second;
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(outFaces.size());
  for (const auto& f : outFaces) {
    std::array<int, 3> t{hullToInput[f[0]], hullToInput[f[1]], hullToInput[f[2]]};
    // the lowest index first, the orientation kept
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  // CGAL's order of the faces depends on the state of the heap (the same points gave another
  // order after other hulls had been built in the process): sort, so that a shape depends on
  // its points only, bit for bit, on every MPI rank.
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

}  // namespace

PolygonMesh convexHull(const std::vector<Vec3>& points, double planeTolerance) {
  std::vector<std::array<int, 3>> tri = hullTriangles(points);
  const int nt = static_cast<int>(tri.size());

  // Orient every triangle outward, seen from the mean of the hull's corners (strictly inside
  // a 3-D hull): CGAL's special case for 4 points returns the tetrahedron inward.
  Vec3 inside = Vec3::Zero();
  for (const auto& t : tri) inside += points[t[0]] + points[t[1]] + points[t[2]];
  inside /= 3.0 * nt;
  for (auto& t : tri) {
    const Vec3& a = points[t[0]];
    if ((points[t[1]] - a).cross(points[t[2]] - a).dot(a - inside) < 0.0) std::swap(t[1], t[2]);
  }

  // Half-edge (a -> b) -> triangle that owns it.
  std::map<std::pair<int, int>, int> owner;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) owner[{tri[t][k], tri[t][(k + 1) % 3]}] = t;

  // Flood-fill groups of near-coplanar triangles; the plane is the seed triangle's, so the
  // accepted deviation cannot drift along a gently curved surface.
  std::vector<int> group(nt, -1);
  int groups = 0;
  for (int seed = 0; seed < nt; ++seed) {
    if (group[seed] >= 0) continue;
    const Vec3& a = points[tri[seed][0]];
    const Vec3 n = (points[tri[seed][1]] - a).cross(points[tri[seed][2]] - a).normalized();
    group[seed] = groups;
    std::vector<int> stack{seed};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto it = owner.find({tri[t][(k + 1) % 3], tri[t][k]});
        if (it == owner.end()) throw std::logic_error("convexHull: hull is not closed");
        const int u = it->second;
        if (group[u] >= 0) continue;
        bool coplanar = true;
        for (int v : tri[u]) coplanar &= std::abs(n.dot(points[v] - a)) <= planeTolerance;
        const Vec3 nu =
            (points[tri[u][1]] - points[tri[u][0]]).cross(points[tri[u][2]] - points[tri[u][0]]);
        if (coplanar && nu.dot(n) > 0.0) {
          group[u] = groups;
          stack.push_back(u);
        }
      }
    }
    ++groups;
  }

  // Each group's boundary (half-edges whose twin lies in another group) is its polygon.
  std::vector<Face> loops(groups);
  {
    std::vector<std::map<int, int>> next(groups);  // a -> b along the boundary
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = tri[t][k], b = tri[t][(k + 1) % 3];
        if (group[owner.at({b, a})] == group[t]) continue;
        if (!next[group[t]].emplace(a, b).second)
          throw std::logic_error("convexHull: merged face is pinched at a vertex");
      }
    for (int g = 0; g < groups; ++g) {
      const int start = next[g].begin()->first;
      int v = start;
      do {
        loops[g].push_back(v);
        v = next[g].at(v);
      } while (v != start && loops[g].size() <= next[g].size());
      if (loops[g].size() != next[g].size())
        throw std::logic_error("convexHull: merged face has more than one boundary loop");
    }
  }

  // A vertex of a convex polyhedron lies on at least three faces; one on two faces only is
  // a point inside a straight edge (or inside a face, on none) and is not a corner.
  std::vector<int> faceCount(points.size(), 0);
  for (const Face& f : loops)
    for (int v : f) ++faceCount[v];
  std::vector<int> newIndex(points.size(), -1);
  PolygonMesh mesh;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (faceCount[i] >= 3) {
      newIndex[i] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(points[i]);
      mesh.inputIndex.push_back(static_cast<int>(i));
    }
  for (const Face& loop : loops) {
    Face f;
    for (int v : loop)
      if (newIndex[v] >= 0) f.push_back(newIndex[v]);
    if (f.size() < 3) throw std::logic_error("convexHull: face lost its corners");
    mesh.faces.push_back(std::move(f));
  }
  return mesh;
}

}  // namespace idem::shape
