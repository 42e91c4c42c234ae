// FAST method: warm-started GJK, EPA, support-function depth, clipped contact point.
// See idem/narrowphase/gjk_epa.h (algorithms, deviations) and contact_manifold.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "idem/narrowphase/contact_manifold.h"
#include "idem/narrowphase/gjk_epa.h"

namespace idem::narrowphase {

// Packing: the indices are integers below 2^13, so hints, sizes and pairs combine into
// integers below 2^53, which a double holds exactly.
namespace {
constexpr std::uint64_t kIndexBase = SeparationCache::kMaxIndex + 1;  // 2^13
constexpr std::uint64_t kPairBase = kIndexBase * kIndexBase;          // 2^26
bool packable(int index) { return static_cast<unsigned>(index) <= SeparationCache::kMaxIndex; }
// through the signed type: one instruction each way on x86-64 (the words are below 2^53)
double toDouble(std::uint64_t word) { return static_cast<double>(static_cast<std::int64_t>(word)); }
}  // namespace

void SeparationCache::toArray(double* out) const {
  const bool keep = valid && std::isfinite(direction.squaredNorm());
  out[0] = keep ? direction.x() : 0.0;
  out[1] = keep ? direction.y() : 0.0;
  out[2] = keep ? direction.z() : 0.0;
  // Over all four slots with the unused ones masked: the simplex's size is data (separated
  // pairs keep smaller ones), and a loop to it would mispredict its exit.
  int size = simplexSize;
  bool packed = true;
  std::uint64_t pairs[4];
  for (int k = 0; k < 4; ++k) {
    const bool used = k < size;
    packed &= (!used) | (packable(simplex[k][0]) & packable(simplex[k][1]));
    pairs[k] = used ? simplex[k][0] + kIndexBase * simplex[k][1] : 0;
  }
  if (!packed) {
    size = 0;
    pairs[0] = pairs[1] = pairs[2] = pairs[3] = 0;
  }
  const std::uint64_t hints = (packable(hintI) ? hintI : 0) + kIndexBase * (packable(hintJ) ? hintJ : 0);
  out[3] = toDouble(hints + kPairBase * static_cast<std::uint64_t>(size));
  out[4] = toDouble(pairs[0] + kPairBase * pairs[1]);
  out[5] = toDouble(pairs[2] + kPairBase * pairs[3]);
}

SeparationCache SeparationCache::fromArray(const double* in) {
  SeparationCache c;
  c.direction = Vec3(in[0], in[1], in[2]);
  c.valid = c.direction.squaredNorm() > 0.0;
  auto word = [](double x) {
    return x >= 0.0 && x < 9.0e15 ? static_cast<std::uint64_t>(static_cast<std::int64_t>(x)) : 0;
  };
  const std::uint64_t w3 = word(in[3]), w4 = word(in[4]), w5 = word(in[5]);
  c.hintI = static_cast<int>(w3 % kIndexBase);
  c.hintJ = static_cast<int>((w3 / kIndexBase) % kIndexBase);
  c.simplexSize = static_cast<int>(std::min<std::uint64_t>(w3 / kPairBase, 4));
  // Each slot straight from its word: through an array of the four pairs, the compiler packed
  // them with two scalar stores and one vector load, which waits for both (no forwarding).
  auto vertexPair = [](std::uint64_t pair) {
    return std::array<int, 2>{static_cast<int>(pair % kIndexBase), static_cast<int>(pair / kIndexBase)};
  };
  c.simplex[0] = vertexPair(w4 % kPairBase);
  c.simplex[1] = vertexPair(w4 / kPairBase);
  c.simplex[2] = vertexPair(w5 % kPairBase);
  c.simplex[3] = vertexPair(w5 / kPairBase);
  return c;
}

namespace detail {

Simplex cachedSimplex(const PosedPair& pair, const SeparationCache& cache) {
  Simplex s;
  const int ni = static_cast<int>(pair.i.shape->vertices().size());
  const int nj = static_cast<int>(pair.j.shape->vertices().size());
  for (int k = 0; k < cache.simplexSize; ++k) {
    const int ia = cache.simplex[k][0], ib = cache.simplex[k][1];
    if (ia >= ni || ib >= nj) return Simplex{};
    s.p[k] = minkowskiPoint(pair, ia, ib);
  }
  s.size = cache.simplexSize;
  return s;
}

}  // namespace detail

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
void finishContact(const PosedPair& pair, const FastOptions& options, int hintI, int hintJ,
                   bool hintsAreSupports, ContactResult& r) {
  if (r.status == ContactStatus::Separated) {
    r.contactPoint = 0.5 * (r.witnessI + r.witnessJ);
    r.type = ContactType::None;
    return;
  }
  const ManifoldPoint m =
      clippedContactPoint(pair.i, pair.Ri, pair.j, pair.Rj, r.normal, r.witnessI, r.witnessJ,
                          options.tolerances, hintI, hintJ, hintsAreSupports, options.facePoint);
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

  // A pair that touched last step (its cache holds the tetrahedron that enclosed the origin)
  // nearly always still does: the separating-plane test would only cost two support queries,
  // and GJK from that tetrahedron finds a separation as well.
  const bool touchedLastStep = cache.simplexSize == 4;
  if (options.separatedEarlyOut && cache.valid && !touchedLastStep &&
      separatedByCache(pair, cache, tolerance, r))
    return r;

  int hintI = cache.hintI, hintJ = cache.hintJ;
  Vec3 start = cache.valid ? cache.direction : Vec3(i.pose.position - j.pose.position);
  if (!(start.squaredNorm() > 0.0)) start = Vec3::UnitX();

  // Phase 1: GJK distance, from last step's simplex when there is one; a tetrahedron that
  // still encloses the origin goes to EPA at once (phase 2 below).
  detail::Simplex warm;
  if (cache.valid) warm = detail::cachedSimplex(pair, cache);
  detail::GjkResult g;
  detail::EpaResult e;
  bool epaDone = false;
  if (warm.size == 4 && detail::epaFromEnclosing(pair, warm, hintI, hintJ, scale,
                                                 options.maxEpaIterations, e)) {
    g.outcome = detail::GjkOutcome::Intersecting;
    g.iterations = 1;
    epaDone = true;
  } else {
    g = detail::gjk(pair, start, hintI, hintJ, tolerance, options.maxGjkIterations, warm);
  }
  r.iterations = g.iterations;
  bool tracked = false;
  bool hintsAreSupports = false;  // hintI, hintJ: the supports along -r.normal, r.normal
  std::array<std::array<int, 2>, 4> enclosing{};
  if (g.outcome != detail::GjkOutcome::Intersecting) {
    const double dist = g.v.norm();
    r.normal = g.v / dist;
    r.overlap = -dist;
    r.witnessI = g.pointI, r.witnessJ = g.pointJ;
    r.status = g.outcome == detail::GjkOutcome::Indeterminate ? ContactStatus::Indeterminate
                                                              : statusOfOverlap(-dist, tolerance);
  } else {
    // Phase 2: EPA penetration normal; Phase 3: depth from the support functions.
    if (!epaDone) e = detail::epa(pair, g.simplex, hintI, hintJ, scale, options.maxEpaIterations);
    r.iterations += e.iterations;
    if (e.iterations == 0) {  // blow-up failed: best effort along the centre line
      r.status = ContactStatus::Indeterminate;
      r.normal = start.normalized();
      r.overlap = supportDepth(pair, r.normal, hintI, hintJ);
      hintsAreSupports = true;
      r.witnessI = vertexWorld(i, pair.Ri, hintI), r.witnessJ = vertexWorld(j, pair.Rj, hintJ);
    } else {
      r.normal = e.normal;
      // the supports along the normal (the depth's, the contact features' and the next step's
      // early-out hints): a converged EPA's last query was along it already
      r.overlap = e.converged ? r.normal.dot(e.support.b - e.support.a)
                              : supportDepth(pair, r.normal, hintI, hintJ);
      hintsAreSupports = true;
      r.witnessI = e.pointI, r.witnessJ = e.pointJ;
      r.status = e.converged ? statusOfOverlap(r.overlap, tolerance) : ContactStatus::Indeterminate;
      // Touching with GJK stopped next to the origin: its closest-point direction is the
      // closest-feature normal, while EPA's face through the origin is then arbitrary.
      const double vNorm = g.v.norm();
      if (r.status == ContactStatus::Touching && vNorm > 0.0) {
        r.normal = g.v / vNorm;
        hintsAreSupports = false;
        r.overlap = -vNorm;
        r.witnessI = g.pointI, r.witnessJ = g.pointJ;
      } else if (e.converged) {
        tracked = true;
        enclosing = e.enclosing;
      }
    }
  }
  finishContact(pair, options, hintI, hintJ, hintsAreSupports, r);
  cache.direction = r.normal;
  cache.hintI = hintI, cache.hintJ = hintJ;
  cache.valid = std::isfinite(r.normal.squaredNorm());
  if (tracked) {  // EPA's face and the vertex behind it (facet tracking, gjk_epa.h)
    cache.simplexSize = 4;
    cache.simplex = enclosing;
  } else {
    cache.simplexSize = g.simplex.size;
    for (int k = 0; k < g.simplex.size; ++k) cache.simplex[k] = {g.simplex.p[k].ia, g.simplex.p[k].ib};
  }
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
