#include "idem/shape/projected_area.h"

#include <cmath>
#include <stdexcept>

#include "idem/shape/polygon2d.h"

namespace idem::shape {

namespace {

Vec3 unitOrThrow(const Vec3& d, const char* where) {
  const double n = d.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    throw std::invalid_argument(std::string(where) + ": direction must be finite and non-zero");
  return d / n;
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

double projectedArea(const ConvexPolyhedron& polyhedron, const Mat3& orientation,
                     const Vec3& worldDirection) {
  const Vec3 d = orientation.transpose() * unitOrThrow(worldDirection, "projectedArea");
  double sum = 0.0;
  const auto& normals = polyhedron.faceNormals();
  const auto& areas = polyhedron.faceAreas();
  for (std::size_t f = 0; f < normals.size(); ++f) sum += std::abs(normals[f].dot(d)) * areas[f];
  return 0.5 * sum;
}

double projectedArea(const ConvexPolyhedron& polyhedron, const Eigen::Quaterniond& orientation,
                     const Vec3& worldDirection) {
  return projectedArea(polyhedron, orientation.normalized().toRotationMatrix(), worldDirection);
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
