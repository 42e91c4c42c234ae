// EPA, the expanding polytope algorithm (van den Bergen, GDC 2001; "Collision Detection in
// Interactive 3D Environments" 2004, sec. 4.3.8). The polytope is a triangle mesh of
// Minkowski-difference vertices with explicit face adjacency; each step removes the faces
// seen from the new support point (flood fill from the closest face, as in van den Bergen's
// silhouette recursion) and fans the horizon to it.
//
// Deviations: the initial simplex is blown up to a tetrahedron as libccd does
// (ccd.c: simplexToPolytope2/3/4) when GJK stopped with the origin on a vertex, edge or face;
// faces are oriented against an interior point (not against the origin), so a polytope
// whose boundary passes within rounding of the origin still has well-defined signed
// distances; a repeated support pair ends the expansion (exact for polytopes).
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "idem/narrowphase/gjk_epa.h"

namespace idem::narrowphase::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct EpaFace {
  int v[3] = {0, 0, 0};
  int adj[3] = {-1, -1, -1};  ///< face across edge (v[k], v[k+1])
  Vec3 n = Vec3::UnitZ();     ///< outward unit normal
  double dist = kInf;         ///< n . v0: signed distance of the plane from the origin
  bool alive = true;
};

/// The face (a, b, c) of `verts`, its plane oriented by the winding; `fallbackNormal()` gives
/// the normal of a degenerate face (asked only then).
template <class Fallback>
void setFace(EpaFace& f, const SupportPoint* verts, int a, int b, int c,
             const Fallback& fallbackNormal) {
  f.v[0] = a, f.v[1] = b, f.v[2] = c;
  const Vec3 n = (verts[b].w - verts[a].w).cross(verts[c].w - verts[a].w);
  const double len = n.norm();
  if (len > 0.0 && std::isfinite(len)) {
    f.n = n / len;
    f.dist = f.n.dot(verts[a].w);
  } else {
    f.n = fallbackNormal();  // degenerate sliver: never selected, still part of the mesh
    f.dist = kInf;
  }
}

bool containsPair(const SupportPoint* verts, int count, const SupportPoint& w) {
  for (int k = 0; k < count; ++k)
    if (verts[k].ia == w.ia && verts[k].ib == w.ib) return true;
  return false;
}

struct Polytope {
  std::vector<SupportPoint> verts;
  std::vector<EpaFace> faces;

  template <class Fallback>
  int addFace(int a, int b, int c, const Fallback& fallbackNormal) {
    faces.emplace_back();
    setFace(faces.back(), verts.data(), a, b, c, fallbackNormal);
    return static_cast<int>(faces.size()) - 1;
  }
  bool visible(const EpaFace& f, const Vec3& w) const { return f.n.dot(w - verts[f.v[0]].w) > 0.0; }
};

/// Phase 1: grow the GJK simplex to a tetrahedron of A - B (libccd's blow-up).
bool blowUpToTetrahedron(const PosedPair& pair, Simplex& s, int& hintI, int& hintJ, double scale) {
  const double eps = 1e-10 * scale;
  if (s.size == 1) {
    const Vec3 axes[6] = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                          -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
    for (const Vec3& d : axes) {
      const SupportPoint w = minkowskiSupport(pair, d, hintI, hintJ);
      if ((w.w - s.p[0].w).norm() > eps) {
        s.p[s.size++] = w;
        break;
      }
    }
    if (s.size < 2) return false;
  }
  if (s.size == 2) {
    const Vec3 d = (s.p[1].w - s.p[0].w).normalized();
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(d[a]) < std::abs(d[k])) k = a;
    const Vec3 e1 = d.cross(Vec3::Unit(k)).normalized(), e2 = d.cross(e1);
    SupportPoint best;
    double bestDist = 0.0;
    // cos and sin of k pi / 3, k = 0..5
    constexpr double kHalfSqrt3 = 0.86602540378443864676;
    constexpr double kCos[6] = {1.0, 0.5, -0.5, -1.0, -0.5, 0.5};
    constexpr double kSin[6] = {0.0, kHalfSqrt3, kHalfSqrt3, 0.0, -kHalfSqrt3, -kHalfSqrt3};
    for (int step = 0; step < 6; ++step) {
      const SupportPoint w = minkowskiSupport(pair, kCos[step] * e1 + kSin[step] * e2, hintI, hintJ);
      const double dist = (w.w - s.p[0].w).cross(d).norm();
      if (dist > bestDist) bestDist = dist, best = w;
    }
    if (bestDist <= eps) return false;
    s.p[s.size++] = best;
  }
  if (s.size == 3) {
    const Vec3 n = (s.p[1].w - s.p[0].w).cross(s.p[2].w - s.p[0].w).normalized();
    const SupportPoint up = minkowskiSupport(pair, n, hintI, hintJ);
    const SupportPoint down = minkowskiSupport(pair, -n, hintI, hintJ);
    const double hu = n.dot(up.w - s.p[0].w), hd = -n.dot(down.w - s.p[0].w);
    if (std::max(hu, hd) <= eps) return false;
    s.p[s.size++] = hu >= hd ? up : down;
  }
  return true;
}

/// Phase 2: the four faces of the tetrahedron `s.p`, outward, with their adjacency.
void tetrahedronFaces(const Simplex& s, std::array<EpaFace, 4>& faces) {
  const Vec3 interior = 0.25 * (s.p[0].w + s.p[1].w + s.p[2].w + s.p[3].w);
  // Orientation: if vertex 3 lies on the positive side of (0,1,2), flip to (0,2,1).
  const Vec3 n012 = (s.p[1].w - s.p[0].w).cross(s.p[2].w - s.p[0].w);
  const bool flip = n012.dot(s.p[3].w - s.p[0].w) > 0.0;
  const int a = 0, b = flip ? 2 : 1, c = flip ? 1 : 2, d = 3;
  // Faces (a,b,c), (a,d,b), (b,d,c), (c,d,a): outward for a tetrahedron with d "above" -n(abc).
  const int tri[4][3] = {{a, b, c}, {a, d, b}, {b, d, c}, {c, d, a}};
  // Adjacency of these four faces: edge k of face f, (v[k], v[k+1]), is shared reversed with
  // face kAdjacent[f][k] (e.g. (a,b) of face 0 is (b,a) of face 1); the same for either flip.
  constexpr int kAdjacent[4][3] = {{1, 2, 3}, {3, 2, 0}, {1, 3, 0}, {2, 1, 0}};
  for (int f = 0; f < 4; ++f) {
    const int* t = tri[f];
    setFace(faces[f], s.p.data(), t[0], t[1], t[2], [&] {
      return Vec3((0.5 * (s.p[t[0]].w + s.p[t[1]].w) - interior).normalized());
    });
    for (int k = 0; k < 3; ++k) faces[f].adj[k] = kAdjacent[f][k];
  }
}

/// The tetrahedron with its faces (tetrahedronFaces) as a closed, outward-oriented mesh.
void initialPolytope(const Simplex& s, const std::array<EpaFace, 4>& faces, Polytope& poly) {
  poly.verts.assign(s.p.begin(), s.p.begin() + 4);
  poly.faces.assign(faces.begin(), faces.end());
}

int closestFace(const Polytope& poly) {
  int best = -1;
  for (int f = 0; f < static_cast<int>(poly.faces.size()); ++f)
    if (poly.faces[f].alive && (best < 0 || poly.faces[f].dist < poly.faces[best].dist)) best = f;
  return best;
}

struct HorizonEdge {
  int face;  ///< surviving face on the far side of the edge
  int edge;  ///< index of the edge in that face
};

/// Phase 3: remove the faces seen from w (flood fill from `start`) and return the horizon.
void carveVisible(Polytope& poly, int start, const Vec3& w, std::vector<HorizonEdge>& horizon) {
  thread_local std::vector<int> stack;
  horizon.clear();
  stack.assign(1, start);
  poly.faces[start].alive = false;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const int g = poly.faces[f].adj[k];
      if (g < 0 || !poly.faces[g].alive) continue;
      if (poly.visible(poly.faces[g], w)) {
        poly.faces[g].alive = false;
        stack.push_back(g);
      } else {
        int m = 0;
        while (m < 3 && poly.faces[g].adj[m] != f) ++m;
        horizon.push_back({g, m});
      }
    }
  }
}

/// Phase 4: fan the horizon to the new vertex and stitch the adjacency.
void fanHorizon(Polytope& poly, const std::vector<HorizonEdge>& horizon, int wIndex) {
  thread_local std::vector<int> created;
  created.clear();
  for (const HorizonEdge& h : horizon) {
    EpaFace& g = poly.faces[h.face];
    const int p = g.v[h.edge], q = g.v[(h.edge + 1) % 3];
    const Vec3 fallback = g.n;
    const int nf = poly.addFace(q, p, wIndex, [&] { return fallback; });  // invalidates g
    poly.faces[nf].adj[0] = h.face;
    poly.faces[h.face].adj[h.edge] = nf;
    created.push_back(nf);
  }
  // new face (A, B, w): edge 1 = (B, w) meets edge 2 = (w, A') of the face with A' == B.
  for (int f : created)
    for (int g : created)
      if (poly.faces[g].v[0] == poly.faces[f].v[1]) {
        poly.faces[f].adj[1] = g;
        poly.faces[g].adj[2] = f;
      }
}

EpaResult finish(const SupportPoint* verts, int count, const EpaFace& face, int iterations,
                 bool converged) {
  EpaResult r;
  const SupportPoint &A = verts[face.v[0]], &B = verts[face.v[1]], &C = verts[face.v[2]];
  const Vec3 p = face.dist * face.n;  // foot of the origin on the face plane
  // Barycentric coordinates of p (Ericson 2005, sec. 3.4).
  const Vec3 v0 = B.w - A.w, v1 = C.w - A.w, v2 = p - A.w;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0),
               d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  double l1 = den > 0.0 ? (d11 * d20 - d01 * d21) / den : 1.0 / 3.0;
  double l2 = den > 0.0 ? (d00 * d21 - d01 * d20) / den : 1.0 / 3.0;
  double l0 = 1.0 - l1 - l2;
  r.pointI = l0 * A.a + l1 * B.a + l2 * C.a;
  r.pointJ = l0 * A.b + l1 * B.b + l2 * C.b;
  r.normal = -face.n;  // A - B boundary point p = pointI - pointJ; i leaves along -p
  r.depth = face.dist;
  r.iterations = iterations;
  // facet tracking (gjk_epa.h): this face and the vertex farthest behind it
  int back = face.v[0];
  double backHeight = face.n.dot(verts[back].w);
  for (int k = 0; k < count; ++k) {
    const double height = face.n.dot(verts[k].w);
    if (height < backHeight) back = k, backHeight = height;
  }
  const int tetra[4] = {face.v[0], face.v[1], face.v[2], back};
  for (int k = 0; k < 4; ++k) r.enclosing[k] = {verts[tetra[k]].ia, verts[tetra[k]].ib};
  r.converged = converged;
  return r;
}

EpaResult finish(const Polytope& poly, int f, int iterations, bool converged) {
  return finish(poly.verts.data(), static_cast<int>(poly.verts.size()), poly.faces[f], iterations,
                converged);
}

/// How close to the face a support point counts as on it (exact for polytopes up to rounding).
double convergenceTolerance(double scale) { return 1e-13 * scale; }

/// The end test of an expansion step: the support `w` along the closest face's normal adds
/// nothing to the polytope (a vertex pair it has, or no height above the face).
bool supportAddsNothing(const SupportPoint* verts, int count, const EpaFace& face,
                        const SupportPoint& w, double eps) {
  return containsPair(verts, count, w) || face.n.dot(w.w) - face.dist <= eps;
}

/// Phases 3-4 repeated from a closed polytope enclosing the origin until the closest face's
/// support adds nothing (converged) or the iteration budget ends.
EpaResult expand(const PosedPair& pair, Polytope& poly, int& hintI, int& hintJ, double scale,
                 int maxIterations) {
  thread_local std::vector<HorizonEdge> horizon;
  const double eps = convergenceTolerance(scale);
  for (int it = 1; it <= maxIterations; ++it) {
    const int f = closestFace(poly);
    if (f < 0 || !std::isfinite(poly.faces[f].dist)) return EpaResult{};
    const SupportPoint w = minkowskiSupport(pair, poly.faces[f].n, hintI, hintJ);
    if (supportAddsNothing(poly.verts.data(), static_cast<int>(poly.verts.size()), poly.faces[f],
                           w, eps)) {
      EpaResult r = finish(poly, f, it, true);
      r.support = w;
      return r;
    }
    poly.verts.push_back(w);
    carveVisible(poly, f, w.w, horizon);
    fanHorizon(poly, horizon, static_cast<int>(poly.verts.size()) - 1);
  }
  const int f = closestFace(poly);
  if (f < 0) return EpaResult{};
  return finish(poly, f, maxIterations, false);
}

/// Storage kept between calls (cleared, not freed): EPA runs for every colliding pair.
Polytope& emptyPolytope() {
  thread_local Polytope poly;
  poly.verts.clear();
  poly.faces.clear();
  return poly;
}

}  // namespace

EpaResult epa(const PosedPair& pair, const Simplex& simplex, int& hintI, int& hintJ, double scale,
              int maxIterations) {
  Simplex s = simplex;
  if (!blowUpToTetrahedron(pair, s, hintI, hintJ, scale)) return EpaResult{};
  std::array<EpaFace, 4> faces;
  tetrahedronFaces(s, faces);
  Polytope& poly = emptyPolytope();
  initialPolytope(s, faces, poly);
  return expand(pair, poly, hintI, hintJ, scale, maxIterations);
}

bool epaFromEnclosing(const PosedPair& pair, const Simplex& tetrahedron, int& hintI, int& hintJ,
                      double scale, int maxIterations, EpaResult& result) {
  if (tetrahedron.size != 4) return false;
  std::array<EpaFace, 4> faces;
  tetrahedronFaces(tetrahedron, faces);
  for (const EpaFace& face : faces)
    if (!(face.dist > 0.0 && std::isfinite(face.dist))) return false;
  // A lasting contact nearly always ends at the first step (the tracked face is still the
  // penetrated face of A - B): that step on the tetrahedron alone, as expand() takes it, and
  // the mesh only when the expansion goes on.
  int f = 0;
  for (int k = 1; k < 4; ++k)
    if (faces[k].dist < faces[f].dist) f = k;
  if (maxIterations >= 1) {
    const int startI = hintI, startJ = hintJ;
    const SupportPoint w = minkowskiSupport(pair, faces[f].n, hintI, hintJ);
    if (supportAddsNothing(tetrahedron.p.data(), 4, faces[f], w, convergenceTolerance(scale))) {
      result = finish(tetrahedron.p.data(), 4, faces[f], 1, true);
      result.support = w;
      return true;
    }
    hintI = startI, hintJ = startJ;
  }
  Polytope& poly = emptyPolytope();
  initialPolytope(tetrahedron, faces, poly);
  result = expand(pair, poly, hintI, hintJ, scale, maxIterations);
  return true;
}

}  // namespace idem::narrowphase::detail
