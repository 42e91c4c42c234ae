// Polyhedron against a plane and against the inside of a z-cylinder; see walls.h.
#include "idem/narrowphase/walls.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "idem/narrowphase/contact_manifold.h"

namespace idem::narrowphase {
namespace {

ContactStatus statusOf(double overlap, double tolerance) {
  if (overlap > tolerance) return ContactStatus::Colliding;
  if (overlap >= -tolerance) return ContactStatus::Touching;
  return ContactStatus::Separated;
}

/// Depth-weighted mean of the vertices deeper than -tolerance (weights depth + tolerance).
Vec3 weightedPenetratingMean(const std::vector<Vec3>& x, const std::vector<double>& depth,
                             double tolerance) {
  Vec3 c = Vec3::Zero();
  double sum = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (depth[k] >= -tolerance) {
      const double w = depth[k] + tolerance;
      c += w * x[k];
      sum += w;
    }
  return sum > 0.0 ? Vec3(c / sum) : c;
}

std::vector<Vec3> worldVertices(const Body& b, const Mat3& R) {
  std::vector<Vec3> x;
  x.reserve(b.shape->vertices().size());
  for (int k = 0; k < static_cast<int>(b.shape->vertices().size()); ++k)
    x.push_back(vertexWorld(b, R, k));
  return x;
}

}  // namespace

ContactResult planeContact(const Body& particle, const PlaneWall& wall,
                           const Tolerances& tolerances) {
  ContactResult r;
  const Mat3 R = rotationOf(particle);
  const double scale = particle.shape->boundingRadius();
  const double tolerance = tolerances.touching * scale;
  const Vec3 n = wall.normal.normalized();
  // Phase 1: heights of the vertices above the wall (relative to the particle centre's
  // projection, so that the rounding is relative to the particle size)
  const std::vector<Vec3> x = worldVertices(particle, R);
  const double centreHeight = n.dot(particle.pose.position - wall.point);
  std::vector<double> h(x.size()), depth(x.size());
  int deepest = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    h[k] = centreHeight + n.dot(x[k] - particle.pose.position);
    depth[k] = -h[k];
    if (depth[k] > depth[deepest]) deepest = static_cast<int>(k);
  }
  r.normal = n;
  r.overlap = depth[deepest];
  r.status = statusOf(r.overlap, tolerance);
  r.witnessI = x[deepest];
  r.witnessJ = x[deepest] + depth[deepest] * n;
  r.contactPoint = 0.5 * (r.witnessI + r.witnessJ);
  if (r.status == ContactStatus::Separated) return r;
  // Phase 2: cross-section centroid (or weighted penetrating vertices), to the mid-plane
  double area = 0.0;
  const std::vector<Vec3> section = crossSection(particle, R, wall.point, n, deepest);
  Vec3 c = section.empty() ? Vec3::Zero() : polygonCentroid(section, area);
  if (!(area > 1e-24 * scale * scale)) {
    c = weightedPenetratingMean(x, depth, tolerance);
    area = 0.0;
  }
  r.contactPoint = c - (n.dot(c - wall.point) + 0.5 * r.overlap) * n;
  r.contactArea = area;
  const FeatureInfo f = supportingFeature(particle, R, -n, tolerances.featureAngle, deepest);
  r.featureI = f.kind;
  r.featureJ = Feature::Face;
  r.type = contactTypeOf(f.kind, Feature::Face);
  return r;
}

ContactResult cylinderContact(const Body& particle, const CylinderWall& wall,
                              const Tolerances& tolerances) {
  ContactResult r;
  const Mat3 R = rotationOf(particle);
  const double scale = particle.shape->boundingRadius();
  const double tolerance = tolerances.touching * scale;
  const Eigen::Vector2d axis(wall.centreX, wall.centreY);
  auto radial = [&](const Vec3& p) { return Eigen::Vector2d(p.x() - axis.x(), p.y() - axis.y()); };
  // Phase 1, in one pass over the vertices (nothing stored): the deepest vertex by radial
  // depth, and the depth-weighted sum of those deeper than -tolerance (weights depth + tol)
  const int nv = static_cast<int>(particle.shape->vertices().size());
  int deepest = 0;
  double deepestDepth = 0.0;
  Vec3 deepestX = Vec3::Zero(), weighted = Vec3::Zero();
  double weight = 0.0;
  for (int k = 0; k < nv; ++k) {
    const Vec3 x = vertexWorld(particle, R, k);
    const double depth = radial(x).norm() - wall.radius;
    if (k == 0 || depth > deepestDepth) deepest = k, deepestDepth = depth, deepestX = x;
    if (depth >= -tolerance) {
      const double w = depth + tolerance;
      weighted += w * x;
      weight += w;
    }
  }
  r.overlap = deepestDepth;
  r.status = statusOf(r.overlap, tolerance);
  // Phase 2: weighted point, inward radial normal through it
  const Vec3 c = r.status == ContactStatus::Separated ? deepestX
                 : weight > 0.0                         ? Vec3(weighted / weight)
                                                        : weighted;
  Eigen::Vector2d q = radial(c);
  if (!(q.norm() > 0.0)) q = radial(deepestX);
  if (!(q.norm() > 0.0)) q = Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d e = q.normalized();
  r.normal = Vec3(-e.x(), -e.y(), 0.0);
  const Eigen::Vector2d rd = radial(deepestX).normalized();
  r.witnessI = deepestX;
  r.witnessJ =
      Vec3(axis.x() + wall.radius * rd.x(), axis.y() + wall.radius * rd.y(), deepestX.z());
  const double rc = wall.radius + 0.5 * r.overlap;
  r.contactPoint = Vec3(axis.x() + rc * e.x(), axis.y() + rc * e.y(), c.z());
  if (r.status == ContactStatus::Separated) return r;
  const FeatureInfo f = supportingFeature(particle, R, -r.normal, tolerances.featureAngle, deepest);
  r.featureI = f.kind;
  r.featureJ = Feature::Face;
  r.type = contactTypeOf(f.kind, Feature::Face);
  return r;
}

VertexSpringSum vertexSpringSum(const Body& particle, const PlaneWall& wall) {
  VertexSpringSum sum;
  const Mat3 R = rotationOf(particle);
  const Vec3& p = particle.pose.position;
  const Vec3 n = wall.normal.normalized();
  const double centreHeight = n.dot(p - wall.point);
  double weight = 0.0;
  Vec3 weighted = Vec3::Zero();
  sum.deepestDepth = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : particle.shape->vertices()) {
    const Vec3 arm = R * v;
    sum.deepestDepth = std::max(sum.deepestDepth, -(centreHeight + n.dot((arm + p) - p)));
    const double depth = -(centreHeight + n.dot(arm));  // relative to the centre: size-scale rounding
    if (!(depth > 0.0)) continue;
    const double root = std::sqrt(depth);
    const double w = depth * root;
    sum.rootDepthSum += root;
    weight += w;
    weighted += w * arm;
    ++sum.vertices;
  }
  if (weight > 0.0) {
    sum.effectiveDepth = std::cbrt(weight * weight);
    sum.loadCentre = p + weighted / weight;
  }
  return sum;
}

ContactResult planeSpringContact(const Body& particle, const PlaneWall& wall,
                                 const Tolerances& tolerances) {
  return springSumContact(vertexSpringSum(particle, wall), wall,
                          tolerances.touching * particle.shape->boundingRadius());
}

ContactResult springSumContact(const VertexSpringSum& springs, const PlaneWall& wall,
                               double touching) {
  ContactResult r;
  r.normal = wall.normal.normalized();
  r.overlap = springs.deepestDepth;
  r.status = statusOf(springs.deepestDepth, touching);
  if (r.status != ContactStatus::Colliding) return r;
  if (springs.vertices == 0) {  // cannot happen above the tolerance; kept as a guard
    r.status = ContactStatus::Touching;
    return r;
  }
  r.overlap = springs.effectiveDepth;
  const Vec3& c = springs.loadCentre;
  r.contactPoint = c - (r.normal.dot(c - wall.point) + 0.5 * r.overlap) * r.normal;
  return r;
}

}  // namespace idem::narrowphase
