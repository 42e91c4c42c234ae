// Contact features, contact type and the clipped contact point; see contact_manifold.h.
#include "idem/narrowphase/contact_manifold.h"

#include <algorithm>
#include <cmath>

#include "idem/narrowphase/contact_patch.h"

namespace idem::narrowphase {

namespace {

/// cos and sin of the feature angle, evaluated once per angle (the narrow phase asks twice per
/// pair with the same tolerance; the transcendental calls cost more than the feature test).
struct AngleBounds {
  double angle = -1.0, cosine = 1.0, sine = 0.0;
};
const AngleBounds& angleBounds(double angle) {
  thread_local AngleBounds b;
  if (b.angle != angle) b = {angle, std::cos(angle), std::sin(angle)};
  return b;
}

}  // namespace

FeatureInfo supportingFeature(const Body& b, const Mat3& rotation, const Vec3& d,
                              double featureAngle, int hint, bool hintIsSupport) {
  const shape::ConvexPolyhedron& s = *b.shape;
  const AngleBounds& bounds = angleBounds(featureAngle);
  const Vec3 dl = rotation.transpose() * d;
  FeatureInfo f;
  f.vertex = hintIsSupport ? hint : s.supportIndex(dl, hint);
  // Faces at the support vertex only: the face whose normal is globally nearest to d need
  // not touch the support vertex on a polyhedron with sharp, narrow normal cones.
  // selects, not branches: which face wins is data, unpredictable from pair to pair
  for (int k : s.vertexFaces(f.vertex)) {
    const double c = s.faceNormals()[k].dot(dl);
    const bool better = c > f.faceCosine;
    f.face = better ? k : f.face;
    f.faceCosine = better ? c : f.faceCosine;
  }
  if (f.faceCosine >= bounds.cosine) {
    f.kind = Feature::Face;
    return f;
  }
  const double sin2 = bounds.sine * bounds.sine;
  const Vec3& x = s.vertices()[f.vertex];
  for (int w : s.neighbours(f.vertex)) {
    const Vec3 e = s.vertices()[w] - x;
    const double along = e.dot(dl);
    if (along * along <= sin2 * e.squaredNorm()) {
      f.kind = Feature::Edge;
      return f;
    }
  }
  f.kind = Feature::Vertex;
  return f;
}

void clipPolygonByPlane(const std::vector<Vec3>& polygon, const Vec3& p, const Vec3& m,
                        std::vector<Vec3>& out) {
  out.clear();
  const std::size_t n = polygon.size();
  if (n == 0) return;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = polygon[k];
    const Vec3& b = polygon[k + 1 < n ? k + 1 : 0];
    const double sa = (a - p).dot(m), sb = (b - p).dot(m);
    if (sa >= 0.0) out.push_back(a);
    if ((sa >= 0.0) != (sb >= 0.0)) {
      // interpolate from the inside point so that both traversal directions agree
      const bool aIn = sa >= 0.0;
      const Vec3& in = aIn ? a : b;
      const Vec3& ou = aIn ? b : a;
      const double si = aIn ? sa : sb, so = aIn ? sb : sa;
      out.push_back(in + (si / (si - so)) * (ou - in));
    }
  }
}

std::vector<Vec3> clipPolygonByPlane(const std::vector<Vec3>& polygon, const Vec3& p,
                                     const Vec3& m) {
  std::vector<Vec3> out;
  out.reserve(polygon.size() + 2);
  clipPolygonByPlane(polygon, p, m, out);
  return out;
}

Vec3 polygonCentroid(const std::vector<Vec3>& polygon, double& area) {
  area = 0.0;
  if (polygon.empty()) return Vec3::Zero();
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : polygon) mean += p;
  mean /= static_cast<double>(polygon.size());
  if (polygon.size() < 3) return mean;
  const Vec3& o = polygon[0];
  Vec3 vectorArea = Vec3::Zero();
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    vectorArea += 0.5 * (polygon[k] - o).cross(polygon[k + 1] - o);
  area = vectorArea.norm();
  if (!(area > 0.0)) return mean;
  const Vec3 unit = vectorArea / area;
  Vec3 c = Vec3::Zero();
  double sum = 0.0;
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    const double a = 0.5 * (polygon[k] - o).cross(polygon[k + 1] - o).dot(unit);
    c += a * (o + polygon[k] + polygon[k + 1]) / 3.0;
    sum += a;
  }
  return sum > 0.0 ? Vec3(c / sum) : mean;
}

namespace {

void faceWorld(const Body& b, const Mat3& R, int face, std::vector<Vec3>& out) {
  out.clear();
  for (int v : b.shape->faces()[face]) out.push_back(vertexWorld(b, R, v));
}

/// Clip `incident` (in place) to the prism over `reference` along `normal` (Sutherland–Hodgman).
void clipToReferencePrism(std::vector<Vec3>& incident, const std::vector<Vec3>& reference,
                          const Vec3& normal) {
  thread_local std::vector<Vec3> clipped;
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : reference) centre += p;
  centre /= static_cast<double>(reference.size());
  const std::size_t n = reference.size();
  for (std::size_t k = 0; k < n && !incident.empty(); ++k) {
    const Vec3& a = reference[k];
    const Vec3& b = reference[k + 1 < n ? k + 1 : 0];
    Vec3 m = normal.cross(b - a);
    if (m.dot(centre - a) < 0.0) m = -m;  // inward side plane
    clipPolygonByPlane(incident, a, m, clipped);
    incident.swap(clipped);
  }
}

/// A monotonic stand-in for atan2(y, x) on (-pi, pi] (range (-2, 2]): sorting by it gives the
/// same order without the transcendental call.
double pseudoAngle(double y, double x) {
  const double l1 = std::abs(x) + std::abs(y);
  if (!(l1 > 0.0)) return 0.0;
  const double r = x / l1;
  return y >= 0.0 ? 1.0 - r : r - 1.0;
}

/// crossSection into `loop` (see the header), with scratch storage kept between calls.
/// The section crosses the edges from the vertices below the plane (h < 0) to those above.
/// The vertices below induce a connected subgraph of the edge graph (a linear function on a
/// convex polytope decreases along some edge from every vertex but its minimum), so a flood
/// fill from the lowest vertex visits only them and their neighbours: a few vertices for a
/// shallow contact, instead of every vertex and edge. `hint`: a vertex near the lowest.
void crossSectionInto(const Body& b, const Mat3& R, const Vec3& p, const Vec3& n,
                      std::vector<Vec3>& loop, int hint = 0) {
  const shape::ConvexPolyhedron& s = *b.shape;
  const int nv = static_cast<int>(s.vertices().size());
  enum : char { kUnseen, kBelow, kAbove };
  thread_local std::vector<Vec3> x, pts;
  thread_local std::vector<double> h;
  thread_local std::vector<char> side;
  thread_local std::vector<int> stack;
  thread_local std::vector<std::pair<double, int>> order;
  x.resize(nv);
  h.resize(nv);
  side.assign(nv, kUnseen);
  pts.clear();
  loop.clear();
  auto classify = [&](int k) {
    x[k] = vertexWorld(b, R, k);
    h[k] = n.dot(x[k] - p);
    side[k] = h[k] < 0.0 ? kBelow : kAbove;
  };
  const int lowest = supportIndexWorld(b, R, -n, hint);
  classify(lowest);
  if (side[lowest] != kBelow) return;
  stack.assign(1, lowest);
  while (!stack.empty()) {
    const int in = stack.back();
    stack.pop_back();
    for (int out : s.neighbours(in)) {
      if (side[out] == kUnseen) {
        classify(out);
        if (side[out] == kBelow) stack.push_back(out);
      }
      if (side[out] == kAbove)  // each cut edge once: from its end below
        pts.push_back(x[in] + (h[in] / (h[in] - h[out])) * (x[out] - x[in]));
    }
  }
  if (pts.size() < 3) return;
  // the section of a convex body is convex: order the points by angle about their mean
  Vec3 mean = Vec3::Zero();
  for (const Vec3& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  order.resize(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    order[k] = {pseudoAngle(v.dot(pts[k] - mean), u.dot(pts[k] - mean)), static_cast<int>(k)};
  std::sort(order.begin(), order.end());
  for (const auto& o : order) loop.push_back(pts[o.second]);
}

}  // namespace

std::vector<Vec3> crossSection(const Body& b, const Mat3& R, const Vec3& p, const Vec3& n,
                               int hint) {
  std::vector<Vec3> loop;
  crossSectionInto(b, R, p, n, loop, hint);
  return loop;
}

ManifoldPoint clippedContactPoint(const Body& i, const Mat3& Ri, const Body& j, const Mat3& Rj,
                                  const Vec3& normal, const Vec3& witnessI, const Vec3& witnessJ,
                                  const Tolerances& tolerances, int hintI, int hintJ,
                                  bool hintsAreSupports, FacePoint facePoint) {
  ManifoldPoint out;
  const FeatureInfo fi =
      supportingFeature(i, Ri, -normal, tolerances.featureAngle, hintI, hintsAreSupports);
  const FeatureInfo fj =
      supportingFeature(j, Rj, normal, tolerances.featureAngle, hintJ, hintsAreSupports);
  out.featureI = fi.kind;
  out.featureJ = fj.kind;
  const Vec3 middle = 0.5 * (witnessI + witnessJ);
  out.point = middle;
  // A vertex against a face: the force acts on the witness line through the
  // vertex, the gradient of the depth s_n = h_j(n) + h_i(-n) with respect to both poses (the
  // support points move the depth, envelope theorem), so that the Hertz force derives from
  // U = 2/5 K s_n^{5/2} (eqs. 5-6) and an elastic collision keeps its energy. The centroid
  // of the section would act up to a fifth of the grain off that line (measured: -12 % / +2.7 %
  // of the energy in one elastic collision, validation/stability finding 1). Nothing below is
  // needed then: the overlap polygon is not built (area 0). Edge-edge: the point between
  // the closest points of the two edges (the witness points).
  if (fi.kind != Feature::Face && fj.kind != Feature::Face) return out;
  if (fi.kind == Feature::Vertex || fj.kind == Feature::Vertex) return out;

  // Phase 1: reference face = the face feature best aligned with the normal (ties: body j)
  const bool refIsJ =
      fj.kind == Feature::Face && (fi.kind != Feature::Face || fj.faceCosine >= fi.faceCosine);
  const Body& ref = refIsJ ? j : i;
  const Body& inc = refIsJ ? i : j;
  const Mat3& Rref = refIsJ ? Rj : Ri;
  const Mat3& Rinc = refIsJ ? Ri : Rj;
  const int refFace = refIsJ ? fj.face : fi.face;
  const Vec3 refNormal = Rref * ref.shape->faceNormals()[refFace];
  thread_local std::vector<Vec3> reference, overlap;
  faceWorld(ref, Rref, refFace, reference);

  // Phase 2: section of the incident body by the reference plane, clipped to the reference face
  crossSectionInto(inc, Rinc, reference[0], refNormal, overlap, refIsJ ? fi.vertex : fj.vertex);
  clipToReferencePrism(overlap, reference, normal);

  // Phase 3: centroid (sliver or touching: mean of the incident vertices in the prism)
  const double scale = pairScale(i, j);
  double area = 0.0;
  Vec3 c = middle;
  if (!overlap.empty()) c = polygonCentroid(overlap, area);
  if (!(area > 1e-24 * scale * scale)) {
    area = 0.0;
    const double tol = tolerances.touching * scale + std::max(0.0, normal.dot(witnessJ - witnessI));
    Vec3 sum = Vec3::Zero();
    int near = 0;
    for (int k = 0; k < static_cast<int>(inc.shape->vertices().size()); ++k) {
      const Vec3 x = vertexWorld(inc, Rinc, k);
      if (refNormal.dot(x - reference[0]) <= tol) sum += x, ++near;
    }
    if (near > 0) c = sum / static_cast<double>(near);
  }
  out.area = area;
  if (facePoint == FacePoint::DepthWeighted && area > 0.0)
    capCentroid(inc, Rinc, reference, refNormal, normal, c);  // continuous (contact_patch.h)
  // Phase 4 (edge-face, face-face): to the mid-plane of the overlap, like the sphere contact point
  const double midHeight = normal.dot(middle);
  out.point = c + (midHeight - normal.dot(c)) * normal;
  return out;
}

}  // namespace idem::narrowphase
