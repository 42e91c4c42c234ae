// Sphere against a convex polyhedron by the exact closest point; see sphere_polyhedron.h.
#include "idem/narrowphase/sphere_polyhedron.h"

#include <cmath>
#include <limits>

namespace idem::narrowphase {
namespace {

/// Closest point of segment [a, b] to p; `atEnd` tells whether it is an end point.
Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b, bool& atEnd) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  atEnd = !(t > 0.0 && t < 1.0);
  t = std::min(1.0, std::max(0.0, t));
  return a + t * ab;
}

}  // namespace

ContactResult spherePolyhedronContact(const Vec3& centre, double radius, const Body& polyhedron,
                                      const Tolerances& tolerances) {
  const shape::ConvexPolyhedron& s = *polyhedron.shape;
  const Mat3 R = rotationOf(polyhedron);
  // Work in the body frame, about the polyhedron's centre: rounding relative to its size
  const Vec3 p = R.transpose() * (centre - polyhedron.pose.position);
  const std::vector<Vec3>& v = s.vertices();
  const std::vector<Vec3>& normals = s.faceNormals();

  // Signed distance of p from every face plane; the largest decides inside/outside
  int nearestFace = 0;
  double largest = -std::numeric_limits<double>::infinity();
  std::vector<double> height(s.faces().size());
  for (std::size_t f = 0; f < s.faces().size(); ++f) {
    height[f] = normals[f].dot(p - v[s.faces()[f][0]]);
    if (height[f] > largest) {
      largest = height[f];
      nearestFace = static_cast<int>(f);
    }
  }

  Vec3 q = p, n = Vec3::UnitZ();  // closest surface point and outward normal, body frame
  double distance;  // signed: > 0 outside
  Feature feature = Feature::Face;
  if (largest <= 0.0) {
    // inside or on the surface: the nearest face plane
    n = normals[nearestFace];
    q = p - largest * n;
    distance = largest;
  } else {
    double best2 = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < s.faces().size(); ++f) {
      if (!(height[f] > 0.0)) continue;  // only the faces facing p hold the closest point
      const shape::Face& face = s.faces()[f];
      const Vec3 foot = p - height[f] * normals[f];
      // inside the (convex, counter-clockwise) face: on the inner side of every edge
      bool inside = true;
      for (std::size_t k = 0; k < face.size() && inside; ++k) {
        const Vec3& a = v[face[k]];
        const Vec3& b = v[face[(k + 1) % face.size()]];
        inside = (b - a).cross(foot - a).dot(normals[f]) >= 0.0;
      }
      if (inside) {
        const double d2 = height[f] * height[f];
        if (d2 < best2) {
          best2 = d2;
          q = foot;
          feature = Feature::Face;
        }
        continue;
      }
      for (std::size_t k = 0; k < face.size(); ++k) {
        bool atEnd = false;
        const Vec3 c = closestOnSegment(p, v[face[k]], v[face[(k + 1) % face.size()]], atEnd);
        const double d2 = (p - c).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          q = c;
          feature = atEnd ? Feature::Vertex : Feature::Edge;
        }
      }
    }
    distance = std::sqrt(best2);
    n = (p - q) / distance;
  }

  ContactResult r;
  r.normal = R * n;
  r.overlap = radius - distance;
  const double tolerance = tolerances.touching * std::min(radius, s.boundingRadius());
  r.status = r.overlap > tolerance    ? ContactStatus::Colliding
             : r.overlap >= -tolerance ? ContactStatus::Touching
                                       : ContactStatus::Separated;
  r.witnessJ = R * q + polyhedron.pose.position;
  r.witnessI = centre - radius * r.normal;
  r.contactPoint = r.witnessJ - 0.5 * r.overlap * r.normal;
  r.featureI = Feature::Vertex;
  r.featureJ = feature;
  r.type = contactTypeOf(r.featureI, r.featureJ);
  return r;
}

}  // namespace idem::narrowphase
