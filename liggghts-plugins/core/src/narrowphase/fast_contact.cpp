// FAST method: warm-started GJK, EPA, support-function depth, clipped contact point.
// See idem/narrowphase/gjk_epa.h (algorithms, deviations) and contact_manifold.h.
#include <cmath>

#include "idem/narrowphase/contact_manifold.h"
#include "idem/narrowphase/gjk_epa.h"

namespace idem::narrowphase {

void SeparationCache::toArray(double* out) const {
  out[0] = direction.x(), out[1] = direction.y(), out[2] = direction.z();
  out[3] = hintI, out[4] = hintJ, out[5] = valid ? 1.0 : 0.0;
}

SeparationCache SeparationCache::fromArray(const double* in) {
  SeparationCache c;
  c.direction = Vec3(in[0], in[1], in[2]);
  c.hintI = static_cast<int>(in[3]);
  c.hintJ = static_cast<int>(in[4]);
  c.valid = in[5] != 0.0 && c.direction.squaredNorm() > 0.0;
  return c;
}

namespace {

using detail::PosedPair;

ContactStatus statusOfOverlap(double overlap, double tolerance) {
  if (overlap > tolerance) return ContactStatus::Colliding;
  if (overlap >= -tolerance) return ContactStatus::Touching;
  return ContactStatus::Separated;
}

/// Phase 0: does the cached separating direction still separate? (two support calls)
bool separatedByCache(const PosedPair& pair, SeparationCache& cache, double tolerance,
                      ContactResult& r) {
  const Vec3 d = cache.direction.normalized();
  const int ia = supportIndexWorld(pair.i, pair.Ri, -d, cache.hintI);
  const int ib = supportIndexWorld(pair.j, pair.Rj, d, cache.hintJ);
  const Vec3 a = vertexWorld(pair.i, pair.Ri, ia), b = vertexWorld(pair.j, pair.Rj, ib);
  const double gap = d.dot(a - b);
  if (!(gap > tolerance)) return false;
  cache.hintI = ia, cache.hintJ = ib;
  r.status = ContactStatus::Separated;
  r.normal = d;
  r.overlap = -gap;  // lower bound of the distance, as documented
  r.witnessI = a, r.witnessJ = b;
  r.contactPoint = 0.5 * (a + b);
  return true;
}

/// Depth along a fixed normal from the support functions: s_n = h_j(n) + h_i(-n).
double supportDepth(const PosedPair& pair, const Vec3& n, int& hintI, int& hintJ) {
  hintI = supportIndexWorld(pair.i, pair.Ri, -n, hintI);
  hintJ = supportIndexWorld(pair.j, pair.Rj, n, hintJ);
  return n.dot(vertexWorld(pair.j, pair.Rj, hintJ) - vertexWorld(pair.i, pair.Ri, hintI));
}

/// Last phase: contact point, features and type for touching / colliding pairs.
void finishContact(const PosedPair& pair, const Tolerances& tol, ContactResult& r) {
  if (r.status == ContactStatus::Separated) {
    r.contactPoint = 0.5 * (r.witnessI + r.witnessJ);
    r.type = ContactType::None;
    return;
  }
  const ManifoldPoint m =
      clippedContactPoint(pair.i, pair.Ri, pair.j, pair.Rj, r.normal, r.witnessI, r.witnessJ, tol);
  r.contactPoint = m.point;
  r.contactArea = m.area;
  r.featureI = m.featureI;
  r.featureJ = m.featureJ;
  r.type = contactTypeOf(m.featureI, m.featureJ);
}

}  // namespace

namespace {

ContactResult fastContactLocal(const Body& i, const Body& j, SeparationCache& cache,
                               const FastOptions& options) {
  ContactResult r;
  const PosedPair pair(i, j);
  const double scale = pairScale(i, j);
  const double tolerance = options.tolerances.touching * scale;

  if (options.separatedEarlyOut && cache.valid && separatedByCache(pair, cache, tolerance, r))
    return r;

  int hintI = cache.hintI, hintJ = cache.hintJ;
  Vec3 start = cache.valid ? cache.direction : Vec3(i.pose.position - j.pose.position);
  if (!(start.squaredNorm() > 0.0)) start = Vec3::UnitX();

  // Phase 1: GJK distance.
  const detail::GjkResult g =
      detail::gjk(pair, start, hintI, hintJ, tolerance, options.maxGjkIterations);
  r.iterations = g.iterations;
  if (g.outcome != detail::GjkOutcome::Intersecting) {
    const double dist = g.v.norm();
    r.normal = g.v / dist;
    r.overlap = -dist;
    r.witnessI = g.pointI, r.witnessJ = g.pointJ;
    r.status = g.outcome == detail::GjkOutcome::Indeterminate ? ContactStatus::Indeterminate
                                                              : statusOfOverlap(-dist, tolerance);
  } else {
    // Phase 2: EPA penetration normal; Phase 3: depth from the support functions.
    const detail::EpaResult e =
        detail::epa(pair, g.simplex, hintI, hintJ, scale, options.maxEpaIterations);
    r.iterations += e.iterations;
    if (e.iterations == 0) {  // blow-up failed: best effort along the centre line
      r.status = ContactStatus::Indeterminate;
      r.normal = start.normalized();
      r.overlap = supportDepth(pair, r.normal, hintI, hintJ);
      r.witnessI = vertexWorld(i, pair.Ri, hintI), r.witnessJ = vertexWorld(j, pair.Rj, hintJ);
    } else {
      r.normal = e.normal;
      int si = hintI, sj = hintJ;
      r.overlap = supportDepth(pair, r.normal, si, sj);
      r.witnessI = e.pointI, r.witnessJ = e.pointJ;
      r.status = e.converged ? statusOfOverlap(r.overlap, tolerance) : ContactStatus::Indeterminate;
      // Touching with GJK stopped next to the origin: its closest-point direction is the
      // closest-feature normal, while EPA's face through the origin is then arbitrary.
      const double vNorm = g.v.norm();
      if (r.status == ContactStatus::Touching && vNorm > 0.0) {
        r.normal = g.v / vNorm;
        r.overlap = -vNorm;
        r.witnessI = g.pointI, r.witnessJ = g.pointJ;
      }
    }
  }
  finishContact(pair, options.tolerances, r);
  cache.direction = r.normal;
  cache.hintI = hintI, cache.hintJ = hintJ;
  cache.valid = std::isfinite(r.normal.squaredNorm());
  return r;
}

}  // namespace

ContactResult fastContact(const Body& i, const Body& j, SeparationCache& cache,
                          const FastOptions& options) {
  const Vec3 origin = 0.5 * (i.pose.position + j.pose.position);
  ContactResult r = fastContactLocal(shifted(i, origin), shifted(j, origin), cache, options);
  r.contactPoint += origin;
  r.witnessI += origin;
  r.witnessJ += origin;
  return r;
}

}  // namespace idem::narrowphase
