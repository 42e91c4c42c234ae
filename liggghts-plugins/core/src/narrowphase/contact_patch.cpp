// The contact patch area; see idem/narrowphase/contact_patch.h.
#include "idem/narrowphase/contact_patch.h"

#include <algorithm>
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

}  // namespace idem::narrowphase
