#include "idem/shape/projected_area.h"

#include <cmath>
#include <stdexcept>

#include "idem/shape/polygon2d.h"
#include "idem/shape/shapes_file.h"

namespace idem::shape {

namespace {

Vec3 unitOrThrow(const Vec3& d, const char* where) {
  const double n = d.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    throw std::invalid_argument(std::string(where) + ": direction must be finite and non-zero");
  return d / n;
}

// Component by component, in the order of the coupled runs' reference results (an Eigen
// expression may sum in another order).
double dot(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
              a.x() * b.y() - a.y() * b.x());
}

}  // namespace

void planeBasis(const Vec3& d, Vec3& u, Vec3& v) {
  // Cross with the coordinate axis least aligned with d: never nearly parallel.
  Vec3 a = Vec3::UnitX();
  if (std::abs(d.y()) < std::abs(d[0]) && std::abs(d.y()) <= std::abs(d.z())) a = Vec3::UnitY();
  if (std::abs(d.z()) < std::abs(d[0]) && std::abs(d.z()) < std::abs(d.y())) a = Vec3::UnitZ();
  u = a.cross(d).normalized();
  v = d.cross(u);
}

double projectedArea(const std::vector<Vec3>& faceAreaVectors, const Vec3& unitBodyDirection) {
  double sum = 0.0;
  for (const Vec3& a : faceAreaVectors) sum += std::abs(dot(a, unitBodyDirection));
  return 0.5 * sum;
}

Vec3 worldToBody(const Eigen::Quaterniond& orientation, const Vec3& worldVector) {
  const Vec3 u = -orientation.vec();  // the conjugate's vector part
  const Vec3 t = 2.0 * cross(u, worldVector);
  const Vec3 wt = orientation.w() * t;
  const Vec3 ut = cross(u, t);
  return Vec3(worldVector.x() + wt.x() + ut.x(), worldVector.y() + wt.y() + ut.y(),
              worldVector.z() + wt.z() + ut.z());
}

double projectedArea(const std::vector<Vec3>& faceAreaVectors,
                     const Eigen::Quaterniond& orientation, const Vec3& unitWorldDirection) {
  return projectedArea(faceAreaVectors, worldToBody(orientation, unitWorldDirection));
}

double meanProjectedArea(const std::vector<Vec3>& faceAreaVectors) {
  double surface = 0.0;
  for (const Vec3& a : faceAreaVectors) surface += std::sqrt(dot(a, a));
  return 0.25 * surface;
}

double projectedArea(const ConvexPolyhedron& polyhedron, const Mat3& orientation,
                     const Vec3& worldDirection) {
  const Vec3 d = orientation.transpose() * unitOrThrow(worldDirection, "projectedArea");
  return projectedArea(faceAreaVectors(polyhedron), d);
}

double projectedArea(const ConvexPolyhedron& polyhedron, const Eigen::Quaterniond& orientation,
                     const Vec3& worldDirection) {
  return projectedArea(faceAreaVectors(polyhedron), orientation.normalized(),
                       unitOrThrow(worldDirection, "projectedArea"));
}

double projectedAreaOfHull(const ConvexPolyhedron& polyhedron, const Mat3& orientation,
                           const Vec3& worldDirection) {
  const Vec3 d = orientation.transpose() * unitOrThrow(worldDirection, "projectedAreaOfHull");
  Vec3 u, v;
  planeBasis(d, u, v);
  std::vector<Vec2> projected;
  projected.reserve(polyhedron.vertices().size());
  for (const Vec3& p : polyhedron.vertices()) projected.emplace_back(p.dot(u), p.dot(v));
  return polygonArea(convexHull2d(std::move(projected)));
}

}  // namespace idem::shape
