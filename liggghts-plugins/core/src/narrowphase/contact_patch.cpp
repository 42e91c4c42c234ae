// The contact patch area; see idem/narrowphase/contact_patch.h.
#include "idem/narrowphase/contact_patch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "idem/narrowphase/contact_manifold.h"

namespace idem::narrowphase {

double sectionArea(const Body& b, const Vec3& p, const Vec3& n) {
  const Mat3 R = rotationOf(b);
  const std::vector<Vec3> section = crossSection(b, R, p, n, supportIndexWorld(b, R, -n));
  if (section.size() < 3) return 0.0;
  double area = 0.0;
  polygonCentroid(section, area);
  return area;
}

double overlapPatchArea(const Body& i, const Body& j, const Vec3& point, const Vec3& normal) {
  // i lies on the +normal side: its penetrating part is below the mid-plane; j's above it
  return std::min(sectionArea(i, point, normal), sectionArea(j, point, -normal));
}

namespace {

/// Adds the integrals of d and of x d over the projection on the plane of the convex polygon
/// `face` (points below the plane: depth d = -refNormal . (x - p) >= 0, linear on the face).
/// Per fan triangle with projected area A: int d = A (d1 + d2 + d3) / 3,
/// int x d = A / 12 (sum d_k x_k + (sum d_k)(sum x_k)).
void addDepthMoments(const std::vector<Vec3>& face, const Vec3& p, const Vec3& refNormal,
                     double& weight, Vec3& moment) {
  auto projected = [&](const Vec3& x, double& d) {
    d = std::max(0.0, -refNormal.dot(x - p));
    return Vec3(x + d * refNormal);
  };
  double d0, d1, d2;
  const Vec3 x0 = projected(face[0], d0);
  for (std::size_t k = 1; k + 1 < face.size(); ++k) {
    const Vec3 x1 = projected(face[k], d1), x2 = projected(face[k + 1], d2);
    const double area = 0.5 * std::abs((x1 - x0).cross(x2 - x0).dot(refNormal));
    const double sum = d0 + d1 + d2;
    weight += area * sum / 3.0;
    moment += area / 12.0 * (d0 * x0 + d1 * x1 + d2 * x2 + sum * (x0 + x1 + x2));
  }
}

}  // namespace

bool capCentroid(const Body& incident, const Mat3& R, const std::vector<Vec3>& reference,
                 const Vec3& refNormal, const Vec3& normal, Vec3& centroid) {
  const shape::ConvexPolyhedron& s = *incident.shape;
  const Vec3& p = reference[0];
  thread_local std::vector<Vec3> x, face, clipped;
  thread_local std::vector<double> h;
  x.resize(s.vertices().size());
  h.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = vertexWorld(incident, R, static_cast<int>(k));
    h[k] = refNormal.dot(x[k] - p);
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& q : reference) centre += q;
  centre /= static_cast<double>(reference.size());
  double weight = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const std::vector<int>& f : s.faces()) {
    if (std::none_of(f.begin(), f.end(), [&](int v) { return h[v] < 0.0; })) continue;
    face.clear();
    for (int v : f) face.push_back(x[v]);
    clipPolygonByPlane(face, p, -refNormal, clipped);  // the part beyond the plane
    face.swap(clipped);
    for (std::size_t k = 0; k < reference.size() && face.size() >= 3; ++k) {
      const Vec3& a = reference[k];
      Vec3 m = normal.cross(reference[(k + 1) % reference.size()] - a);
      if (m.dot(centre - a) < 0.0) m = -m;  // inward side plane of the prism
      clipPolygonByPlane(face, a, m, clipped);
      face.swap(clipped);
    }
    if (face.size() >= 3) addDepthMoments(face, p, refNormal, weight, moment);
  }
  if (!(weight > 0.0) || !std::isfinite(weight)) return false;
  centroid = moment / weight;
  return true;
}

}  // namespace idem::narrowphase
