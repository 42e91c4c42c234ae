// GJK distance / intersection (Gilbert, Johnson, Keerthi 1988; van den Bergen 2004 ch. 4).
// See idem/narrowphase/gjk_epa.h for the deviations.
#include <cmath>

#include "idem/narrowphase/gjk_epa.h"

namespace idem::narrowphase::detail {

namespace {

/// The closest point of the simplex to the origin as barycentric weights over a reduced
/// simplex (only the points with positive weight are kept).
struct Closest {
  Vec3 v = Vec3::Zero();
  bool containsOrigin = false;
};

void keep(Simplex& s, std::array<double, 4>& lambda, std::initializer_list<int> idx,
          std::initializer_list<double> weights) {
  Simplex out;
  std::array<double, 4> l{};
  auto w = weights.begin();
  for (int k : idx) {
    out.p[out.size] = s.p[k];
    l[out.size] = *w++;
    ++out.size;
  }
  s = out;
  lambda = l;
}

void closestOnSegment(Simplex& s, std::array<double, 4>& lambda, int ia, int ib) {
  const Vec3& a = s.p[ia].w;
  const Vec3 ab = s.p[ib].w - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? -a.dot(ab) / len2 : 0.0;
  if (t <= 0.0)
    keep(s, lambda, {ia}, {1.0});
  else if (t >= 1.0)
    keep(s, lambda, {ib}, {1.0});
  else
    keep(s, lambda, {ia, ib}, {1.0 - t, t});
}

double distance2(const Simplex& s, const std::array<double, 4>& lambda) {
  Vec3 v = Vec3::Zero();
  for (int k = 0; k < s.size; ++k) v += lambda[k] * s.p[k].w;
  return v.squaredNorm();
}

/// Ericson 2005, ClosestPtPointTriangle (sec. 5.1.5) with P = origin. A degenerate
/// (collinear) triangle falls back to the best of its edges.
void closestOnTriangle(Simplex& s, std::array<double, 4>& lambda, int ia, int ib, int ic) {
  const Vec3 &a = s.p[ia].w, &b = s.p[ib].w, &c = s.p[ic].w;
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) return keep(s, lambda, {ia}, {1.0});
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) return keep(s, lambda, {ib}, {1.0});
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    return keep(s, lambda, {ia, ib}, {1.0 - t, t});
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) return keep(s, lambda, {ic}, {1.0});
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    return keep(s, lambda, {ia, ic}, {1.0 - t, t});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return keep(s, lambda, {ib, ic}, {1.0 - t, t});
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {  // collinear: best edge
    Simplex best;
    std::array<double, 4> bestL{};
    double bestD = INFINITY;
    const int e[3][2] = {{ia, ib}, {ib, ic}, {ia, ic}};
    for (const auto& edge : e) {
      Simplex t = s;
      std::array<double, 4> l{};
      closestOnSegment(t, l, edge[0], edge[1]);
      const double d = distance2(t, l);
      if (d < bestD) bestD = d, best = t, bestL = l;
    }
    s = best;
    lambda = bestL;
    return;
  }
  const double v = vb / sum, w = vc / sum;
  keep(s, lambda, {ia, ib, ic}, {1.0 - v - w, v, w});
}

/// Tetrahedron: origin inside (all four face planes see it on the side of the opposite
/// vertex) or the closest of the faces that see it outside (Ericson sec. 5.1.6).
bool closestOnTetrahedron(Simplex& s, std::array<double, 4>& lambda) {
  const int faces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  bool inside = true;
  Simplex best;
  std::array<double, 4> bestL{};
  double bestD = INFINITY;
  for (const auto& f : faces) {
    const Vec3 &a = s.p[f[0]].w, &b = s.p[f[1]].w, &c = s.p[f[2]].w, &x = s.p[f[3]].w;
    const Vec3 n = (b - a).cross(c - a);
    const double signOrigin = -n.dot(a), signOpposite = n.dot(x - a);
    if (signOrigin * signOpposite >= 0.0 && signOpposite != 0.0) continue;  // origin on inner side
    inside = false;
    Simplex t = s;
    std::array<double, 4> l{};
    closestOnTriangle(t, l, f[0], f[1], f[2]);
    const double d = distance2(t, l);
    if (d < bestD) bestD = d, best = t, bestL = l;
  }
  if (inside) {
    lambda = {0.25, 0.25, 0.25, 0.25};
    return true;
  }
  s = best;
  lambda = bestL;
  return false;
}

Closest closestPoint(Simplex& s, std::array<double, 4>& lambda) {
  Closest c;
  switch (s.size) {
    case 1:
      lambda = {1.0, 0.0, 0.0, 0.0};
      break;
    case 2:
      closestOnSegment(s, lambda, 0, 1);
      break;
    case 3:
      closestOnTriangle(s, lambda, 0, 1, 2);
      break;
    default:
      c.containsOrigin = closestOnTetrahedron(s, lambda);
      break;
  }
  if (c.containsOrigin) return c;
  for (int k = 0; k < s.size; ++k) c.v += lambda[k] * s.p[k].w;
  return c;
}

bool inSimplex(const Simplex& s, const SupportPoint& w) {
  for (int k = 0; k < s.size; ++k)
    if (s.p[k].ia == w.ia && s.p[k].ib == w.ib) return true;
  return false;
}

void witnessPoints(const Simplex& s, const std::array<double, 4>& lambda, GjkResult& r) {
  r.pointI = Vec3::Zero();
  r.pointJ = Vec3::Zero();
  for (int k = 0; k < s.size; ++k) {
    r.pointI += lambda[k] * s.p[k].a;
    r.pointJ += lambda[k] * s.p[k].b;
  }
}

}  // namespace

GjkResult gjk(const PosedPair& pair, const Vec3& initialDirection, int& hintI, int& hintJ,
              double originTolerance, int maxIterations, const Simplex& warm) {
  // relative termination |v|^2 - v.w <= kRelative |v|^2 (van den Bergen 2004, eq. 4.9)
  constexpr double kRelative = 1e-12;
  GjkResult r;
  Simplex& s = r.simplex;
  std::array<double, 4> lambda = {1.0, 0.0, 0.0, 0.0};
  Vec3 v;
  if (warm.size > 0) {
    // Restart from points of A - B: the closest point of their hull to the origin is where
    // GJK continues (or the origin is already enclosed).
    s = warm;
    const Closest c = closestPoint(s, lambda);
    if (c.containsOrigin) {
      r.outcome = GjkOutcome::Intersecting;
      r.iterations = 1;
      return r;
    }
    v = c.v;
  } else {
    const Vec3 dir = initialDirection.squaredNorm() > 0.0 ? initialDirection : Vec3::UnitX();
    s.p[0] = minkowskiSupport(pair, -dir, hintI, hintJ);
    s.size = 1;
    v = s.p[0].w;
  }
  double vv = v.squaredNorm();
  const double tol2 = originTolerance * originTolerance;
  for (r.iterations = 1; r.iterations <= maxIterations; ++r.iterations) {
    if (vv <= tol2) {
      r.outcome = GjkOutcome::Intersecting;  // origin on the simplex (touching or shallow)
      r.v = v;
      witnessPoints(s, lambda, r);
      return r;
    }
    const SupportPoint w = minkowskiSupport(pair, -v, hintI, hintJ);
    if (inSimplex(s, w) || vv - v.dot(w.w) <= kRelative * vv) {
      r.outcome = GjkOutcome::Separated;
      break;
    }
    s.p[s.size++] = w;
    const Closest c = closestPoint(s, lambda);
    if (c.containsOrigin) {
      r.outcome = GjkOutcome::Intersecting;
      return r;
    }
    const double vvNew = c.v.squaredNorm();
    const bool progress = vvNew < vv;
    v = c.v;
    vv = vvNew;
    if (!progress) {  // rounding floor reached (van den Bergen 2004, sec. 4.3.6)
      r.outcome = GjkOutcome::Separated;
      break;
    }
  }
  if (r.iterations > maxIterations) r.outcome = GjkOutcome::Indeterminate;
  r.v = v;
  witnessPoints(s, lambda, r);
  if (vv <= tol2) r.outcome = GjkOutcome::Intersecting;
  return r;
}

}  // namespace idem::narrowphase::detail
