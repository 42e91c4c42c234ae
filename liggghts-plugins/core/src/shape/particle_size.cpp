#include "idem/shape/particle_size.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "idem/shape/polygon2d.h"
#include "idem/shape/projected_area.h"

namespace idem::shape {

namespace {

// d and -d describe the same channel: keep one representative.
Vec3 canonical(Vec3 d) {
  d.normalize();
  if (d.z() < 0.0 || (d.z() == 0.0 && (d.y() < 0.0 || (d.y() == 0.0 && d.x() < 0.0)))) d = -d;
  return d;
}

std::vector<Vec2> projectedHull(const ConvexPolyhedron& p, const Vec3& d, Vec3& u, Vec3& v) {
  planeBasis(d, u, v);
  std::vector<Vec2> pts;
  pts.reserve(p.vertices().size());
  for (const Vec3& x : p.vertices()) pts.emplace_back(x.dot(u), x.dot(v));
  return convexHull2d(std::move(pts));
}

}  // namespace

double paperParticleSize(const ConvexPolyhedron& polyhedron) {
  const std::vector<Vec3>& v = polyhedron.vertices();
  const int n = static_cast<int>(v.size());
  // Step 1 (Fig. 3b): the principal axis joins the two vertices farthest apart.
  int ia = 0, ib = 1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((v[j] - v[i]).squaredNorm() > (v[ib] - v[ia]).squaredNorm()) {
        ia = i;
        ib = j;
      }
  const double diameter = (v[ib] - v[ia]).norm();
  const Vec3 axis = (v[ib] - v[ia]) / diameter;
  const double eps = 1e-12 * diameter;
  std::vector<double> s(n);
  for (int k = 0; k < n; ++k) s[k] = axis.dot(v[k]);

  double size = 0.0;
  for (const Edge& e : polyhedron.edges()) {
    // Step 2 (Fig. 3c): the slice pair perpendicular to the axis through the edge's ends.
    const double lo = std::min(s[e[0]], s[e[1]]) - eps;
    const double hi = std::max(s[e[0]], s[e[1]]) + eps;
    for (int end : e) {
      // Step 3 (Fig. 3d): project the vertices between the planes onto the plane through
      // `end`; the farthest projection from `end` is this slice's candidate size.
      double candidate = 0.0;
      for (int k = 0; k < n; ++k) {
        if (s[k] < lo || s[k] > hi) continue;
        const Vec3 projected = v[k] - (s[k] - s[end]) * axis;
        candidate = std::max(candidate, (projected - v[end]).norm());
      }
      size = std::max(size, candidate);  // step 4: the largest candidate
    }
  }
  return size;
}

double squareChannelSide(const ConvexPolyhedron& polyhedron, const Vec3& direction) {
  Vec3 u, v;
  return minimalEnclosingSquare(projectedHull(polyhedron, direction.normalized(), u, v)).side;
}

SieveResult squareSieve(const ConvexPolyhedron& polyhedron, const SieveOptions& options) {
  if (options.latticeDirections < 1 || options.refineStarts < 1 ||
      !(options.angularTolerance > 0.0))
    throw std::invalid_argument(
        "squareSieve: latticeDirections and refineStarts must be >= 1 and angularTolerance > 0");
  // Candidate channel axes: where optima of polyhedra typically sit (face normals, edges,
  // principal axes), plus a uniform lattice so that nothing is missed at coarse scale.
  std::vector<Vec3> candidates{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  if (static_cast<int>(polyhedron.faces().size() + polyhedron.edges().size()) <=
      options.maxFeatureDirections) {
    for (const Vec3& n : polyhedron.faceNormals()) candidates.push_back(canonical(n));
    for (const Edge& e : polyhedron.edges())
      candidates.push_back(canonical(polyhedron.vertices()[e[1]] - polyhedron.vertices()[e[0]]));
  }
  const int m = options.latticeDirections;
  const double goldenAngle = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < m; ++i) {  // Fibonacci lattice on the upper half sphere
    const double z = (i + 0.5) / m, r = std::sqrt(1.0 - z * z);
    candidates.emplace_back(r * std::cos(i * goldenAngle), r * std::sin(i * goldenAngle), z);
  }
  std::vector<std::pair<double, Vec3>> scored;
  scored.reserve(candidates.size());
  for (const Vec3& d : candidates) scored.emplace_back(squareChannelSide(polyhedron, d), d);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  // Refine the best candidates that are not near each other (distinct basins).
  const double spacing = std::sqrt(2.0 * M_PI / m);  // lattice spacing on the half sphere
  std::vector<Vec3> starts;
  for (const auto& [value, d] : scored) {
    if (static_cast<int>(starts.size()) >= options.refineStarts) break;
    bool distinct = true;
    for (const Vec3& s : starts) distinct &= std::abs(s.dot(d)) < std::cos(spacing);
    if (distinct) starts.push_back(d);
  }
  constexpr int kMaxEvaluations = 20000;  // per start; typical runs need a few hundred
  double bestSide = scored.front().first;
  Vec3 bestDir = scored.front().second;
  for (const Vec3& start : starts) {
    Vec3 d = start;
    double side = squareChannelSide(polyhedron, d);
    // Compass search with diagonal moves (the objective has ridges along kinks). A move needs
    // a gain above rounding noise: on a plateau (e.g. a box tilted about its long axis) the
    // values differ only in the last bits and the search would otherwise random-walk.
    // The step grows after a success and shrinks after a failure (so a long way along a ridge
    // is not walked at the finest step); the evaluation cap bounds the worst case.
    const double noise = 1e-12 * side;
    int evaluations = 0;
    for (double h = spacing; h > options.angularTolerance && evaluations < kMaxEvaluations;) {
      Vec3 t1, t2;
      planeBasis(d, t1, t2);
      double bestStep = side;
      Vec3 bestNext = d;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          if (a == 0 && b == 0) continue;
          const Vec3 trial = (d + h * (a * t1 + b * t2)).normalized();
          const double value = squareChannelSide(polyhedron, trial);
          ++evaluations;
          if (value < bestStep - noise) {
            bestStep = value;
            bestNext = trial;
          }
        }
      if (bestStep < side) {
        side = bestStep;
        d = bestNext;
        h = std::min(2.0 * h, spacing);
      } else {
        h *= 0.5;
      }
    }
    if (side < bestSide) {
      bestSide = side;
      bestDir = d;
    }
  }

  SieveResult result;
  result.direction = canonical(bestDir);
  Vec3 u, v;
  const EnclosingSquare square =
      minimalEnclosingSquare(projectedHull(polyhedron, result.direction, u, v));
  result.size = square.side;
  result.squareAxisU = std::cos(square.angle) * u + std::sin(square.angle) * v;
  result.squareAxisV = result.direction.cross(result.squareAxisU);
  return result;
}

double squareSieveSize(const ConvexPolyhedron& polyhedron, const SieveOptions& options) {
  return squareSieve(polyhedron, options).size;
}

}  // namespace idem::shape
