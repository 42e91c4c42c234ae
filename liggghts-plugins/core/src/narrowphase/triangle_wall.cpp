// A convex polyhedron against one triangle of a wall mesh; see triangle_wall.h.
#include "idem/narrowphase/triangle_wall.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "idem/narrowphase/contact_manifold.h"

namespace idem::narrowphase {
namespace {

/// The triangle's normal oriented towards the particle centre c.
Vec3 normalTowards(const WallTriangle& t, const Vec3& c) {
  return t.normal.dot(c - t.node[0]) >= 0.0 ? t.normal : Vec3(-t.normal);
}

/// Extent of the world-frame vertices of the particle along a: min and max of a . x.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
};
Extent particleExtent(const std::vector<Vec3>& x, const Vec3& a) {
  Extent e;
  for (const Vec3& p : x) {
    const double h = a.dot(p);
    e.lo = std::min(e.lo, h);
    e.hi = std::max(e.hi, h);
  }
  return e;
}

/// A candidate separating axis: unit, oriented from the triangle towards the particle.
struct Axis {
  Vec3 a = Vec3::UnitZ();
  double overlap = std::numeric_limits<double>::infinity();
};

/// Overlap of particle and triangle along unit axis a (oriented from the triangle towards the
/// particle): how far the triangle's highest point lies above the particle's lowest.
/// Negative when the axis separates them (either way round).
double overlapAlong(const std::vector<Vec3>& x, const WallTriangle& t, const Vec3& a) {
  Extent tri;
  for (const Vec3& p : t.node) {
    tri.lo = std::min(tri.lo, a.dot(p));
    tri.hi = std::max(tri.hi, a.dot(p));
  }
  const Extent particle = particleExtent(x, a);
  return std::min(tri.hi - particle.lo,
                  particle.hi - tri.lo < 0.0 ? particle.hi - tri.lo : tri.hi - particle.lo);
}

/// The axis of least overlap among the triangle normal (n, towards the particle), the
/// particle's face normals and the edge-edge cross products (separating-axis theorem); the
/// first axis of overlap <= `separated` found, if any (then the least is no larger: the
/// pair is apart, which is all the caller asks).
Axis leastOverlapAxis(const Body& particle, const Mat3& R, const std::vector<Vec3>& x,
                      const WallTriangle& t, const Vec3& n, double separated) {
  const Vec3& c = particle.pose.position;
  const Vec3 centroid = (t.node[0] + t.node[1] + t.node[2]) / 3.0;
  Axis best;
  auto consider = [&](Vec3 a) {
    const double norm = a.norm();
    if (!(norm > 1e-12)) return;  // parallel edges: not an axis
    a /= norm;
    if (a.dot(c - centroid) < 0.0) a = -a;
    const double s = overlapAlong(x, t, a);
    if (s < best.overlap) best = Axis{a, s};
  };
  best = Axis{n, overlapAlong(x, t, n)};
  for (const Vec3& m : particle.shape->faceNormals()) {
    if (best.overlap <= separated) return best;
    consider(R * m);
  }
  for (const auto& e : particle.shape->edges()) {
    if (best.overlap <= separated) return best;
    const Vec3 d = R * (particle.shape->vertices()[e[1]] - particle.shape->vertices()[e[0]]);
    for (int k = 0; k < 3; ++k) consider(d.cross(t.node[(k + 1) % 3] - t.node[k]));
  }
  return best;
}

/// The part of segment p-q inside the particle (clipped by its face planes); false if none.
bool segmentInside(const Body& particle, const Mat3& R, Vec3& p, Vec3& q) {
  double lo = 0.0, hi = 1.0;
  const auto& faces = particle.shape->faces();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Vec3 m = R * particle.shape->faceNormals()[f];
    const Vec3 onFace = vertexWorld(particle, R, faces[f][0]);
    const double hp = m.dot(p - onFace), hq = m.dot(q - onFace);  // > 0 outside
    if (hp > 0.0 && hq > 0.0) return false;
    if (hp > 0.0) lo = std::max(lo, hp / (hp - hq));
    if (hq > 0.0) hi = std::min(hi, hp / (hp - hq));
  }
  if (lo > hi) return false;
  const Vec3 a = p + lo * (q - p), b = p + hi * (q - p);
  p = a;
  q = b;
  return true;
}

/// Whether x (in the triangle's plane) lies on the triangle, up to rounding of its size.
bool footOnTriangle(const WallTriangle& t, const Vec3& x) {
  for (int k = 0; k < 3; ++k)
    if (t.edgeInward[k].dot(x - t.node[k]) < t.edgeTolerance[k]) return false;
  return true;
}

/// Whether edge k of t is a rim of the mesh: an active edge whose side plane is perpendicular to
/// the triangle (a boundary edge; a convex crease has a bisector side plane).
bool isRim(const WallTriangle& t, int k) {
  return t.edgeActive[k] && std::abs(t.sideNormal[k].dot(t.normal)) < 1e-9;
}

/// Adds to `part` a spring of depth d^{3/2} at arm (relative to the particle centre).
void addSpring(SpringPart& part, double depth, const Vec3& arm) {
  const double w = depth * std::sqrt(depth);
  part.weight += w;
  part.weightedPoint += w * arm;
  part.deepestDepth = std::max(part.deepestDepth, depth);
  ++part.vertices;
}

/// The rim crossings of t (triangle_wall.h): where an edge of the particle crosses the side
/// plane of one of t's rims below t's plane and inside its other side planes, a spring of the
/// edge's depth there (linear between its corners' depths, depth(k) > 0 below the plane).
template <class Depth>
int addRimCrossings(SpringPart& part, const Body& particle, const std::vector<Vec3>& arms,
                    const WallTriangle& t, Depth depth) {
  const Vec3& c = particle.pose.position;
  int added = 0;
  for (int k = 0; k < 3; ++k) {
    if (!isRim(t, k)) continue;
    const Vec3& m = t.sideNormal[k];
    const double centreSide = m.dot(c - t.sidePoint[k]);
    for (const shape::Edge& e : particle.shape->edges()) {
      const double da = depth(e[0]), db = depth(e[1]);
      if (!(da > 0.0 || db > 0.0)) continue;
      const double ha = centreSide + m.dot(arms[e[0]]), hb = centreSide + m.dot(arms[e[1]]);
      if ((ha >= 0.0) == (hb >= 0.0)) continue;  // both inside the rim or both beyond it
      const double s = ha / (ha - hb);
      const double d = da + s * (db - da);
      if (!(d > 0.0)) continue;
      const Vec3 arm = arms[e[0]] + s * (arms[e[1]] - arms[e[0]]);
      bool inside = true;
      for (int j = 0; j < 3 && inside; ++j) {
        if (j == k) continue;
        const double h = t.sideNormal[j].dot(c + arm - t.sidePoint[j]);
        inside = h > 0.0 || (h == 0.0 && t.ownsEdge[j]);
      }
      if (!inside) continue;
      addSpring(part, d, arm);
      ++added;
    }
  }
  return added;
}

/// The point of edge k (node k to node k+1) closest to x.
Vec3 closestOnEdge(const WallTriangle& t, int k, const Vec3& x) {
  const Vec3 p = t.node[k], e = t.node[(k + 1) % 3] - p;
  return p + std::clamp(e.dot(x - p) / e.squaredNorm(), 0.0, 1.0) * e;
}

}  // namespace

std::optional<Vec3> triangleNormal(const std::array<Vec3, 3>& node, double relativeArea) {
  const Vec3 n = (node[1] - node[0]).cross(node[2] - node[0]);
  double longest = 0.0;
  for (int k = 0; k < 3; ++k)
    longest = std::max(longest, (node[(k + 1) % 3] - node[k]).squaredNorm());
  if (!(n.norm() > relativeArea * longest) || !std::isfinite(n.norm())) return std::nullopt;
  return Vec3(n.normalized());
}

void setSidePlanes(WallTriangle& t, const std::array<std::optional<Vec3>, 3>& neighbourNormal) {
  const Vec3 centroid = (t.node[0] + t.node[1] + t.node[2]) / 3.0;
  for (int k = 0; k < 3; ++k) {
    // the edge from its lexicographically smaller end: the same numbers in both triangles
    Vec3 p = t.node[k], q = t.node[(k + 1) % 3];
    if (std::lexicographical_compare(q.data(), q.data() + 3, p.data(), p.data() + 3))
      std::swap(p, q);
    const Vec3 e = (q - p).normalized();
    Vec3 inward = t.normal.cross(e);  // in the plane, perpendicular to the edge
    if (inward.dot(centroid - p) < 0.0) inward = -inward;
    Vec3 m = inward;
    if (neighbourNormal[k]) {
      // bisector: the mean of this triangle's inward and the neighbour's outward perpendicular
      // (summed in a fixed order, so that the neighbour computes exactly -m)
      Vec3 other = neighbourNormal[k]->cross(e);
      if (other.dot(inward) < 0.0) other = -other;
      const bool first =
          std::lexicographical_compare(t.normal.data(), t.normal.data() + 3,
                                       neighbourNormal[k]->data(), neighbourNormal[k]->data() + 3);
      const Vec3 sum = first ? Vec3(inward + other) : Vec3(other + inward);
      m = sum.norm() > 0.5 ? Vec3(sum / sum.norm()) : inward;  // folded flat: the perpendicular
    }
    t.sideNormal[k] = m;
    t.sidePoint[k] = p;
    const Vec3 edge = t.node[(k + 1) % 3] - t.node[k];
    t.edgeInward[k] = t.normal.cross(edge);
    if (t.edgeInward[k].dot(t.node[(k + 2) % 3] - t.node[k]) < 0.0) t.edgeInward[k] *= -1.0;
    t.edgeTolerance[k] = -1e-9 * edge.squaredNorm();
  }
}

bool inRegion(const WallTriangle& t, const Vec3& x) {
  for (int k = 0; k < 3; ++k) {
    const double h = t.sideNormal[k].dot(x - t.sidePoint[k]);
    if (h < 0.0 || (h == 0.0 && !t.ownsEdge[k])) return false;
  }
  return true;
}

void cornerArms(const Body& particle, const Mat3& R, std::vector<Vec3>& arms) {
  arms.clear();
  for (const Vec3& v : particle.shape->vertices()) arms.push_back(R * v);
}

SpringPart triangleSprings(const Body& particle, const Mat3& R, const WallTriangle& t) {
  std::vector<Vec3> arms;
  cornerArms(particle, R, arms);
  return triangleSprings(particle, arms, t);
}

SpringPart triangleSprings(const Body& particle, const std::vector<Vec3>& arms,
                           const WallTriangle& t) {
  SpringPart part;
  const Vec3& c = particle.pose.position;
  part.normal = normalTowards(t, c);
  part.planePoint = t.node[0];
  const double centreHeight = part.normal.dot(c - t.node[0]);
  const auto depthOf = [&](int k) { return -(centreHeight + part.normal.dot(arms[k])); };
  for (std::size_t k = 0; k < arms.size(); ++k) {
    const double depth = depthOf(static_cast<int>(k));
    if (depth > 0.0 && inRegion(t, c + arms[k])) addSpring(part, depth, arms[k]);
  }
  addRimCrossings(part, particle, arms, t, depthOf);
  return part;
}

void beginFacet(FacetSprings& f, const Body& particle, const std::vector<Vec3>& arms,
                const WallTriangle& t) {
  const Vec3& c = particle.pose.position;
  f.sum = SpringPart{};
  f.sum.normal = normalTowards(t, c);
  f.sum.planePoint = t.node[0];
  const double centreHeight = f.sum.normal.dot(c - t.node[0]);
  f.depth.resize(arms.size());
  f.open.clear();
  for (std::size_t k = 0; k < arms.size(); ++k) {
    f.depth[k] = -(centreHeight + f.sum.normal.dot(arms[k]));  // relative to the centre
    if (f.depth[k] > 0.0) f.open.push_back(static_cast<int>(k));
  }
  f.penetrating = static_cast<int>(f.open.size());
}

bool onFacetPlane(const FacetSprings& f, const WallTriangle& t, double cosAngle, double distance) {
  if (!(std::abs(f.sum.normal.dot(t.normal)) > cosAngle)) return false;
  for (const Vec3& p : t.node)
    if (!(std::abs(f.sum.normal.dot(p - f.sum.planePoint)) < distance)) return false;
  return true;
}

int addTriangle(FacetSprings& f, const Body& particle, const std::vector<Vec3>& arms,
                const WallTriangle& t) {
  int added = 0;
  for (std::size_t m = 0; m < f.open.size();) {
    const int k = f.open[m];
    if (!inRegion(t, particle.pose.position + arms[k])) {
      ++m;
      continue;
    }
    addSpring(f.sum, f.depth[k], arms[k]);
    ++added;
    f.open[m] = f.open.back();  // taken: no other triangle of the plane holds it
    f.open.pop_back();
  }
  if (f.penetrating == 0) return added;  // no corner below the plane: no edge crosses below it
  return added + addRimCrossings(f.sum, particle, arms, t, [&f](int k) { return f.depth[k]; });
}

bool coplanar(const WallTriangle& a, const WallTriangle& b, double cosAngle, double distance) {
  if (!(std::abs(a.normal.dot(b.normal)) > cosAngle)) return false;
  for (const Vec3& p : b.node)
    if (!(std::abs(a.normal.dot(p - a.node[0])) < distance)) return false;
  return true;
}

SpringPart mergeSprings(const std::vector<SpringPart>& parts) {
  SpringPart sum;
  if (parts.empty()) return sum;
  sum.normal = parts.front().normal;
  sum.planePoint = parts.front().planePoint;
  for (const SpringPart& p : parts) {
    sum.weight += p.weight;
    sum.weightedPoint += p.weightedPoint;
    sum.vertices += p.vertices;
    sum.deepestDepth = std::max(sum.deepestDepth, p.deepestDepth);
  }
  return sum;
}

ContactResult springContact(const Body& particle, const SpringPart& springs,
                            const Tolerances& tolerances) {
  VertexSpringSum sum;
  sum.vertices = springs.vertices;
  sum.deepestDepth = springs.deepestDepth;
  if (springs.weight > 0.0) {
    sum.effectiveDepth = std::cbrt(springs.weight * springs.weight);
    sum.loadCentre = particle.pose.position + springs.weightedPoint / springs.weight;
  }
  return springSumContact(sum, PlaneWall{springs.planePoint, springs.normal},
                          tolerances.touching * particle.shape->boundingRadius());
}

bool reachesActiveFeature(const Body& particle, const WallTriangle& t) {
  const Vec3& c = particle.pose.position;
  const double r = particle.shape->boundingRadius();
  for (int k = 0; k < 3; ++k) {
    if (t.cornerActive[k] && (c - t.node[k]).squaredNorm() < r * r) return true;
    if (!t.edgeActive[k]) continue;
    const Vec3 p = t.node[k], e = t.node[(k + 1) % 3] - p;
    const double s = std::clamp(e.dot(c - p) / e.squaredNorm(), 0.0, 1.0);
    if ((c - (p + s * e)).squaredNorm() < r * r) return true;
  }
  return false;
}

bool featureContactPossible(const Body& particle, const std::vector<Vec3>& arms,
                            const WallTriangle& t) {
  const Vec3& c = particle.pose.position;
  const Vec3 n = normalTowards(t, c);
  const double centreHeight = n.dot(c - t.node[0]);
  // the penetrating part's outline: its corners below the plane and its edges' crossings of it
  thread_local std::vector<double> height;  // of each corner above the plane
  thread_local std::vector<Vec3> outline;
  height.resize(arms.size());
  outline.clear();
  double depth = 0.0;
  for (std::size_t k = 0; k < arms.size(); ++k) {
    height[k] = centreHeight + n.dot(arms[k]);
    if (height[k] < 0.0) outline.push_back(c + arms[k]), depth = std::max(depth, -height[k]);
  }
  if (outline.empty()) return false;  // nothing below the plane: no contact at all
  for (const shape::Edge& e : particle.shape->edges()) {
    const double ha = height[e[0]], hb = height[e[1]];
    if ((ha > 0.0) == (hb > 0.0)) continue;
    outline.push_back(c + arms[e[0]] + ha / (ha - hb) * (arms[e[1]] - arms[e[0]]));
  }
  // the particle meets the plane within that outline: outside one edge's line, it misses t
  for (int k = 0; k < 3; ++k) {
    const Vec3& inward = t.edgeInward[k];
    if (std::all_of(outline.begin(), outline.end(),
                    [&](const Vec3& x) { return inward.dot(x - t.node[k]) < 0.0; }))
      return false;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : outline) mean += x;
  mean /= static_cast<double>(outline.size());
  for (int k = 0; k < 3; ++k) {
    if (t.edgeActive[k]) {
      const Vec3 inward = t.edgeInward[k].normalized();
      for (const Vec3& x : outline)
        if (!(inward.dot(x - t.node[k]) > depth)) return true;
    }
    if (t.cornerActive[k]) {
      // the outline's hull lies beyond the line through its nearest point across the direction
      // from the corner to its mean: a lower bound of the hull's distance from the corner
      Vec3 w = mean - t.node[k];
      w -= n.dot(w) * n;
      if (!(w.norm() > 0.0)) return true;
      w.normalize();
      for (const Vec3& x : outline)
        if (!(w.dot(x - t.node[k]) > depth)) return true;
    }
  }
  return false;
}

std::optional<ContactResult> triangleFeatureContact(const Body& particle, const Mat3& R,
                                                    const WallTriangle& t,
                                                    const Tolerances& tolerances) {
  const double scale = particle.shape->boundingRadius();
  const double tolerance = tolerances.touching * scale;
  std::vector<Vec3> x;
  x.reserve(particle.shape->vertices().size());
  for (int k = 0; k < static_cast<int>(particle.shape->vertices().size()); ++k)
    x.push_back(vertexWorld(particle, R, k));
  const Vec3 n = normalTowards(t, particle.pose.position);
  const Axis axis = leastOverlapAxis(particle, R, x, t, n, tolerance);
  ContactResult r;
  r.normal = axis.a;
  r.overlap = axis.overlap;
  if (axis.overlap <= tolerance) return r;  // Separated (or touching: no force)
  if (axis.a.dot(n) > std::cos(tolerances.featureAngle)) return std::nullopt;  // the face
  // the triangle's feature along the axis: its corners within the tolerance of the top
  double top = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : t.node) top = std::max(top, axis.a.dot(p));
  std::array<int, 3> at{};
  int count = 0;
  for (int k = 0; k < 3; ++k)
    if (axis.a.dot(t.node[k]) >= top - tolerance) at[count++] = k;
  Vec3 point;
  if (count == 1) {
    if (!t.cornerActive[at[0]]) return std::nullopt;
    point = t.node[at[0]];
    r.featureJ = Feature::Vertex;
  } else if (count == 2) {
    const int k = (at[1] == at[0] + 1) ? at[0] : at[1];  // edge k runs from node k to k+1
    if (!t.edgeActive[k]) return std::nullopt;
    Vec3 p = t.node[k], q = t.node[(k + 1) % 3];
    if (!segmentInside(particle, R, p, q)) {  // touching the particle's surface only
      p = t.node[k];
      q = t.node[(k + 1) % 3];
    }
    point = 0.5 * (p + q);
    r.featureJ = Feature::Edge;
  } else {
    return std::nullopt;  // the whole face along the axis: the face part
  }
  r.status = ContactStatus::Colliding;
  r.witnessJ = point;
  r.witnessI = point - axis.overlap * axis.a;
  r.contactPoint = point - 0.5 * axis.overlap * axis.a;
  r.featureI = supportingFeature(particle, R, -axis.a, tolerances.featureAngle).kind;
  r.type = contactTypeOf(r.featureI, r.featureJ);
  return r;
}

double distanceToTriangle(const WallTriangle& t, const Vec3& x) {
  const double height = t.normal.dot(x - t.node[0]);
  if (footOnTriangle(t, x - height * t.normal)) return std::abs(height);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) best = std::min(best, (x - closestOnEdge(t, k, x)).squaredNorm());
  return std::sqrt(best);
}

bool sphereMayMeet(const WallTriangle& t, const Vec3& c, double r, double slack,
                   bool fixedRegions) {
  const double reach = r + slack;
  if (!(distanceToTriangle(t, c) < reach)) return false;
  if (!fixedRegions) return true;
  // the face acts only while the centre is in the region: unit side normals, so a centre that
  // moves by at most slack changes each side height by at most slack
  double inside = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) inside = std::min(inside, t.sideNormal[k].dot(c - t.sidePoint[k]));
  if (inside > -slack) return true;
  for (int k = 0; k < 3; ++k) {
    if (t.cornerActive[k] && (c - t.node[k]).norm() < reach) return true;
    if (t.edgeActive[k] && (c - closestOnEdge(t, k, c)).norm() < reach) return true;
  }
  return false;
}

bool regionIsPrism(const WallTriangle& t) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(t.sideNormal[k].dot(t.normal)) <= 1e-12)) return false;
  return true;
}

bool polyhedronMayMeet(const WallTriangle& t, const Vec3& c, double r, double slack,
                       bool fixedRegions) {
  if (!fixedRegions || !regionIsPrism(t)) return true;
  // a side plane tilted by rounding (<= 1e-12) widens the prism by as much times the depth
  return distanceToTriangle(t, c) < (r + slack) * (1.0 + 1e-9);
}

std::optional<PlaneWall> sphereTriangleFrame(const Vec3& c, double r, const WallTriangle& t) {
  const double signedHeight = t.normal.dot(c - t.node[0]);
  if (!(std::abs(signedHeight) < r)) return std::nullopt;
  // the centre decides between triangles (the regions partition space exactly); the foot must
  // also lie on the triangle, up to rounding (not beyond a ridge: then an edge acts)
  if (inRegion(t, c)) {
    const Vec3 foot = c - signedHeight * t.normal;
    if (footOnTriangle(t, foot))
      return PlaneWall{foot, signedHeight >= 0.0 ? t.normal : Vec3(-t.normal)};
  }
  const bool anyActive = t.edgeActive[0] || t.edgeActive[1] || t.edgeActive[2] ||
                         t.cornerActive[0] || t.cornerActive[1] || t.cornerActive[2];
  if (!anyActive) return std::nullopt;  // inside a flat or concave region: a neighbour's face
  // closest point on the boundary of the triangle: an edge or a corner, if active
  double best = r * r;
  std::optional<PlaneWall> frame;
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = t.node[k], e = t.node[(k + 1) % 3] - p;
    const double s = std::clamp(e.dot(c - p) / e.squaredNorm(), 0.0, 1.0);
    const bool active = s == 0.0   ? t.cornerActive[k]
                        : s == 1.0 ? t.cornerActive[(k + 1) % 3]
                                   : t.edgeActive[k];
    const Vec3 q = p + s * e;
    const double d2 = (c - q).squaredNorm();
    if (active && d2 < best && d2 > 0.0) {
      best = d2;
      frame = PlaneWall{q, (c - q) / std::sqrt(d2)};
    }
  }
  return frame;
}

}  // namespace idem::narrowphase
