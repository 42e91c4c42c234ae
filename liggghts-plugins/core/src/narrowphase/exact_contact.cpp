// EXACT method: contact from the intersection polyhedron; see idem/narrowphase/exact_overlap.h.
#include <cmath>
#include <limits>

#include "idem/narrowphase/contact_manifold.h"
#include "idem/narrowphase/exact_overlap.h"
#include "idem/narrowphase/gjk_epa.h"

namespace idem::narrowphase {

double lensVolume(double depth, double ri, double rj) {
  if (!(depth > 0.0)) return 0.0;
  if (std::isinf(ri) && std::isinf(rj)) return std::numeric_limits<double>::infinity();
  if (std::isinf(ri) || std::isinf(rj)) {  // spherical cap of height depth
    const double r = std::isinf(ri) ? rj : ri;
    const double h = std::min(depth, 2.0 * r);
    return M_PI * h * h * (r - h / 3.0);
  }
  const double rmin = std::min(ri, rj);
  if (depth >= 2.0 * rmin) return 4.0 / 3.0 * M_PI * rmin * rmin * rmin;
  const double d = ri + rj - depth;  // centre distance
  // lens of two spheres (e.g. Weisstein, MathWorld "Sphere-Sphere Intersection")
  return M_PI * depth * depth *
         (d * d + 2.0 * d * rj - 3.0 * rj * rj + 2.0 * d * ri + 6.0 * ri * rj - 3.0 * ri * ri) /
         (12.0 * d);
}

namespace {
/// dV/d(depth) = pi a^2, a the radius of the intersection circle of the two spheres.
double lensVolumeRate(double depth, double ri, double rj) {
  if (std::isinf(ri) || std::isinf(rj)) {
    const double r = std::isinf(ri) ? rj : ri;
    return M_PI * std::max(0.0, 2.0 * r * depth - depth * depth);
  }
  const double d = ri + rj - depth;
  const double x = (d * d + ri * ri - rj * rj) / (2.0 * d);
  return M_PI * std::max(0.0, ri * ri - x * x);
}
}  // namespace

double lensDepthFromVolume(double volume, double ri, double rj) {
  if (!(volume > 0.0)) return 0.0;
  const double rmin = std::min(ri, rj);
  const double hiDepth = 2.0 * rmin;
  if (volume >= lensVolume(hiDepth, ri, rj)) return hiDepth;
  const double rStar = std::isinf(ri) ? rj : std::isinf(rj) ? ri : ri * rj / (ri + rj);
  double lo = 0.0, hi = hiDepth;
  double x = std::min(std::sqrt(volume / (M_PI * rStar)), 0.5 * hiDepth);  // V ~ pi R* delta^2
  for (int it = 0; it < 100; ++it) {  // safeguarded Newton (bisection when Newton leaves [lo, hi])
    const double f = lensVolume(x, ri, rj) - volume;
    if (f > 0.0)
      hi = x;
    else
      lo = x;
    const double rate = lensVolumeRate(x, ri, rj);
    double next = rate > 0.0 ? x - f / rate : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * x) return next;
    x = next;
  }
  return x;
}

namespace {

/// The posed bodies with the pair's midpoint as origin (keeps the rounding relative to the
/// particle size, not to the domain size).
struct LocalPair {
  Body i, j;
  Vec3 origin;
};
LocalPair localPair(const Body& i, const Body& j) {
  const Vec3 o = 0.5 * (i.pose.position + j.pose.position);
  return {shifted(i, o), shifted(j, o), o};
}

void extremeVertices(const OverlapPolyhedron& P, const Vec3& n, Vec3& low, Vec3& high) {
  double lo = INFINITY, hi = -INFINITY;
  for (const OverlapFace& f : P.faces)
    for (const Vec3& x : f.loop) {
      const double h = n.dot(x);
      if (h < lo) lo = h, low = x;
      if (h > hi) hi = h, high = x;
    }
}

/// Degenerate overlap (touching, one body inside the other): normal and point from FAST.
void fallbackToFast(const Body& i, const Body& j, const Tolerances& tol, ContactResult& r) {
  SeparationCache cache;
  FastOptions fo;
  fo.tolerances = tol;
  const ContactResult f = fastContact(i, j, cache, fo);
  r.normal = f.normal;
  r.contactPoint = f.contactPoint;
  r.witnessI = f.witnessI;
  r.witnessJ = f.witnessJ;
  r.featureI = f.featureI;
  r.featureJ = f.featureJ;
  r.type = f.type;
}

}  // namespace

ContactResult exactContact(const Body& bi, const Body& bj, const ExactOptions& options) {
  ContactResult r;
  const LocalPair lp = localPair(bi, bj);
  const Body &i = lp.i, &j = lp.j;
  const double scale = pairScale(i, j);
  const double tolerance = options.tolerances.touching * scale;
  const Vec3 centres = i.pose.position - j.pose.position;
  r.normal = centres.squaredNorm() > 0.0 ? Vec3(centres.normalized()) : Vec3::UnitZ();
  // Phase 0: bounding spheres
  if (centres.norm() > i.shape->boundingRadius() + j.shape->boundingRadius() + tolerance) {
    r.contactPoint = lp.origin;
    return r;
  }
  // Phase 0b: GJK rejects separated pairs at a tenth of the cost of clipping (and gives the gap)
  {
    const detail::PosedPair pair(i, j);
    int hi = 0, hj = 0;
    const detail::GjkResult g = detail::gjk(pair, centres, hi, hj, tolerance, 64);
    if (g.outcome == detail::GjkOutcome::Separated && g.v.norm() > tolerance) {
      r.normal = g.v.normalized();
      r.overlap = -g.v.norm();
      r.witnessI = g.pointI + lp.origin, r.witnessJ = g.pointJ + lp.origin;
      r.contactPoint = 0.5 * (r.witnessI + r.witnessJ);
      return r;
    }
  }
  // Phase 1: the intersection polyhedron
  const OverlapPolyhedron P = intersectPolyhedra(i, j, scale);
  r.iterations = P.planesUsed;
  if (P.empty()) {
    r.contactPoint = lp.origin;
    return r;
  }
  // Phase 2: normal from the vector areas, thickness along it
  const Vec3 S = P.vectorAreaJ - P.vectorAreaI;
  const double sNorm = S.norm();
  const bool normalDefined = sNorm > 1e-20 * scale * scale && P.volume > 0.0;
  if (normalDefined)
    r.normal = S / sNorm;
  else
    fallbackToFast(i, j, options.tolerances, r);
  extremeVertices(P, r.normal, r.witnessI, r.witnessJ);
  const double thickness = r.normal.dot(r.witnessJ - r.witnessI);
  r.overlapVolume = std::max(P.volume, 0.0);
  r.contactArea = 0.5 * sNorm;
  if (!(thickness > tolerance) || !(P.volume > 0.0)) {
    r.status = ContactStatus::Touching;
    if (normalDefined) fallbackToFast(i, j, options.tolerances, r);
    r.overlap = std::max(0.0, thickness);
  } else {
    // Phase 3: depth from the volume, point at the centroid, features along the normal
    r.status = ContactStatus::Colliding;
    const double ri = options.radiusI > 0.0 ? options.radiusI : 0.5 * i.shape->equivalentDiameter();
    const double rj = options.radiusJ > 0.0 ? options.radiusJ : 0.5 * j.shape->equivalentDiameter();
    r.overlap = options.depthRule == VolumeToDepth::EquivalentSphereLens
                    ? lensDepthFromVolume(r.overlapVolume, ri, rj)
                    : thickness;
    r.contactPoint = P.centroid;
    // the area-weighted normal leans by O(thickness / size) towards the side walls of the
    // overlap (they are part of S), so the feature angle is widened by that much
    const double angle = options.tolerances.featureAngle + 2.0 * thickness / scale;
    const FeatureInfo fi = supportingFeature(i, rotationOf(i), -r.normal, angle);
    const FeatureInfo fj = supportingFeature(j, rotationOf(j), r.normal, angle);
    r.featureI = fi.kind;
    r.featureJ = fj.kind;
    r.type = contactTypeOf(fi.kind, fj.kind);
  }
  r.contactPoint += lp.origin;
  r.witnessI += lp.origin;
  r.witnessJ += lp.origin;
  return r;
}

}  // namespace idem::narrowphase
