// Intersection polyhedron of two convex polyhedra by successive half-space clipping, and
// its mass properties; see idem/narrowphase/exact_overlap.h.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "idem/narrowphase/contact_manifold.h"
#include "idem/narrowphase/exact_overlap.h"

namespace idem::narrowphase {
namespace {

struct Plane {
  Vec3 m;    ///< outward unit normal of body j's face
  double c;  ///< the half-space kept is m . x <= c
};

/// Phase 1: body i's faces in the world frame.
std::vector<OverlapFace> worldFaces(const Body& b, const Mat3& R, int owner) {
  std::vector<OverlapFace> out(b.shape->faces().size());
  for (std::size_t f = 0; f < out.size(); ++f) {
    out[f].owner = owner;
    out[f].index = static_cast<int>(f);
    for (int v : b.shape->faces()[f]) out[f].loop.push_back(vertexWorld(b, R, v));
  }
  return out;
}

/// Counter-clockwise 2-D convex hull (Andrew's monotone chain) of the points, returned as
/// indices; duplicates within `eps` and collinear points are dropped.
std::vector<int> hullIndices(const std::vector<Eigen::Vector2d>& p, double eps) {
  std::vector<int> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  auto cross = [&](int o, int a, int b) {
    return (p[a] - p[o]).x() * (p[b] - p[o]).y() - (p[a] - p[o]).y() * (p[b] - p[o]).x();
  };
  std::vector<int> h(2 * idx.size() + 1);
  int k = 0;
  const double areaEps = eps * eps;
  for (int pass = 0; pass < 2; ++pass) {
    const int start = k;
    for (std::size_t t = 0; t < idx.size(); ++t) {
      const int q = pass == 0 ? idx[t] : idx[idx.size() - 1 - t];
      while (k >= start + 2 && cross(h[k - 2], h[k - 1], q) <= areaEps) --k;
      h[k++] = q;
    }
    --k;  // last point of each chain is the first of the other
  }
  h.resize(std::max(k, 0));
  // drop coincident neighbours
  std::vector<int> out;
  for (int q : h)
    if (out.empty() || (p[q] - p[out.back()]).norm() > eps) out.push_back(q);
  while (out.size() > 1 && (p[out.front()] - p[out.back()]).norm() <= eps) out.pop_back();
  return out;
}

/// Phase 2: clip every face by one plane; the points on the plane close the cap face.
bool clipByPlane(std::vector<OverlapFace>& faces, const Plane& pl, int capIndex, double eps) {
  bool outside = false;
  for (const OverlapFace& f : faces)
    for (const Vec3& x : f.loop) outside = outside || pl.m.dot(x) - pl.c > eps;
  if (!outside) return false;
  std::vector<Vec3> pool;
  std::vector<OverlapFace> kept;
  kept.reserve(faces.size() + 1);
  for (OverlapFace& f : faces) {
    const std::size_t n = f.loop.size();
    std::vector<double> s(n);
    bool anyOut = false, anyIn = false;
    for (std::size_t k = 0; k < n; ++k) {
      s[k] = pl.m.dot(f.loop[k]) - pl.c;
      anyOut = anyOut || s[k] > eps;
      anyIn = anyIn || s[k] <= eps;
      if (std::abs(s[k]) <= eps) pool.push_back(f.loop[k]);
    }
    if (!anyOut) {
      kept.push_back(std::move(f));
      continue;
    }
    if (!anyIn) continue;
    OverlapFace g;
    g.owner = f.owner;
    g.index = f.index;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t l = (k + 1) % n;
      const bool inK = s[k] <= eps, inL = s[l] <= eps;
      if (inK) g.loop.push_back(f.loop[k]);
      if (inK != inL) {  // from the inside point, so both faces of an edge agree
        const Vec3& a = inK ? f.loop[k] : f.loop[l];
        const Vec3& b = inK ? f.loop[l] : f.loop[k];
        const double sa = inK ? s[k] : s[l], sb = inK ? s[l] : s[k];
        const double t = std::clamp(sa / (sa - sb), 0.0, 1.0);
        const Vec3 x = sa <= -eps ? Vec3(a + t * (b - a)) : a;
        if (sa <= -eps) g.loop.push_back(x);
        pool.push_back(x);
      }
    }
    if (g.loop.size() >= 3) kept.push_back(std::move(g));
  }
  // the cap: convex hull of the on-plane points in a basis (u, v) with u x v = m
  const Vec3 u = pl.m.unitOrthogonal(), v = pl.m.cross(u);
  std::vector<Eigen::Vector2d> p2(pool.size());
  for (std::size_t k = 0; k < pool.size(); ++k)
    p2[k] = Eigen::Vector2d(u.dot(pool[k]), v.dot(pool[k]));
  const std::vector<int> hull = hullIndices(p2, eps);
  if (hull.size() >= 3) {
    OverlapFace cap;
    cap.owner = 1;
    cap.index = capIndex;
    for (int q : hull) cap.loop.push_back(pool[q]);
    kept.push_back(std::move(cap));
  }
  faces = std::move(kept);
  if (faces.size() < 4) faces.clear();  // fewer than 4 faces cannot close a solid
  return true;
}

/// Phase 3: volume, centroid, vector areas (divergence theorem over fan tetrahedra).
void massProperties(OverlapPolyhedron& P) {
  Vec3 o = Vec3::Zero();
  int count = 0;
  for (const OverlapFace& f : P.faces)
    for (const Vec3& x : f.loop) o += x, ++count;
  if (count == 0) return;
  o /= count;
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const OverlapFace& f : P.faces) {
    const Vec3 a = f.loop[0] - o;
    Vec3 area = Vec3::Zero();
    for (std::size_t k = 1; k + 1 < f.loop.size(); ++k) {
      const Vec3 b = f.loop[k] - o, c = f.loop[k + 1] - o;
      const double v6 = a.dot(b.cross(c));
      volume += v6;
      moment += v6 * (a + b + c);  // tetra (0, a, b, c): centroid (a + b + c) / 4
      area += 0.5 * (b - a).cross(c - a);
    }
    (f.owner == 0 ? P.vectorAreaI : P.vectorAreaJ) += area;
  }
  P.volume = volume / 6.0;
  P.centroid = volume > 0.0 ? Vec3(o + moment / (4.0 * volume)) : o;
}

}  // namespace

OverlapPolyhedron intersectPolyhedra(const Body& i, const Body& j, double scale) {
  OverlapPolyhedron P;
  const Mat3 Ri = rotationOf(i), Rj = rotationOf(j);
  const double eps = 1e-15 * scale;
  P.faces = worldFaces(i, Ri, 0);
  int hint = 0;
  const shape::ConvexPolyhedron& sj = *j.shape;
  // Planes facing body i first: the first cut then leaves only the slice near the contact,
  // and every later plane clips a handful of faces instead of all of body i.
  const int nf = static_cast<int>(sj.faces().size());
  std::vector<std::pair<double, int>> order(nf);
  const Vec3 towardsI = i.pose.position - j.pose.position;
  for (int f = 0; f < nf; ++f) order[f] = {-(Rj * sj.faceNormals()[f]).dot(towardsI), f};
  std::sort(order.begin(), order.end());
  for (int k = 0; k < nf && !P.faces.empty(); ++k) {
    const int f = order[k].second;
    Plane pl;
    pl.m = Rj * sj.faceNormals()[f];
    pl.c = pl.m.dot(vertexWorld(j, Rj, sj.faces()[f][0]));
    // skip planes that cannot cut body i (one support query); reject if i lies outside
    hint = supportIndexWorld(i, Ri, pl.m, hint);
    if (pl.m.dot(vertexWorld(i, Ri, hint)) - pl.c <= eps) continue;
    const int low = supportIndexWorld(i, Ri, -pl.m, hint);
    if (pl.m.dot(vertexWorld(i, Ri, low)) - pl.c > eps) {
      P.faces.clear();
      break;
    }
    if (clipByPlane(P.faces, pl, f, eps)) ++P.planesUsed;
  }
  massProperties(P);
  return P;
}

}  // namespace idem::narrowphase
