// Narrow phase alone: iDEM's hand-written FAST (GJK + EPA + manifold, gjk_epa.h) against
// libccd (GJK+EPA, MPR) and FCL (convex-convex collide with contact) on the same pairs
// (issue 17, item 3). NOT a test: a timing program (speed is never measured in ctest).
//
//   narrowphase_vs_libs [--quick] [--out DIR]
//
// Pairs: the seed paper's particle, the convex hull of 25 random corners on a spheroid of
// aspect ratio AR (idem::shape::randomSpheroidPolyhedron, as `fix polyhedron/shapes`
// `random corners 25 aspectratio AR`), equivalent diameter L = 1, random orientations, body j
// at the origin and body i along a random direction u at the touching distance t0 (found by
// bisection on the exact separating-axis status) minus 1 % or 5 % of L (colliding), plus 2 %
// (separated), and a lasting contact: a pair started 1 % past touching and moved by a tiny
// rigid motion per step (both bodies rotate by 2e-5 rad per step about their own axes, i
// slides tangentially by 1e-5 L per step and its normal offset oscillates by +-0.4 % L),
// queried every step in order.
//
// Reference (outside the timing): brute-force separating-axis test over every face normal of
// both bodies and every edge-edge cross product: the colliding/separated status is exact and,
// when colliding, the minimum of h_j(n) + h_i(-n) over those axes is the exact
// minimum-translation (penetration) depth with its normal.
//
// Timing: each method runs over all the queries of a case in order, in rounds of at least
// 0.1 s, interleaved over the methods; the figure is the best round's mean ns per call
// (best of 7: the machine is shared).
// libccd's and FCL's inputs are prepared outside the timing (world-frame vertex arrays for
// libccd, FCL Convex shapes + transforms), which favours them: iDEM poses its vertices inside
// the call (only those it visits) and also builds the clipped contact manifold (contact
// point and type) that neither library computes.
#include <ccd/ccd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "idem/narrowphase/exact_overlap.h"
#include "idem/narrowphase/gjk_epa.h"
#include "idem/shape/generators.h"

#ifdef IDEM_WITH_FCL
#include <fcl/fcl.h>
#endif

using idem::narrowphase::Body;
using idem::narrowphase::ContactResult;
using idem::narrowphase::ContactStatus;
using idem::narrowphase::Quat;
using idem::narrowphase::SeparationCache;
using idem::narrowphase::Vec3;
using idem::shape::ConvexPolyhedron;

namespace {

struct Shape {
  ConvexPolyhedron poly;
#ifdef IDEM_WITH_FCL
  std::shared_ptr<fcl::Convex<double>> fcl;
#endif
};

struct Query {
  int si = 0, sj = 0;  // shape indices
  Body bi, bj;
  int pair = 0;      // pair id: a lasting contact's steps share it
  bool first = true; // first step of its pair (warm caches are reset here)
  // reference (brute-force separating axes)
  bool colliding = false;
  double depth = 0.0;
  Vec3 normal = Vec3::Zero();  // from j to i
  // world-frame vertices (libccd input)
  std::vector<Vec3> wi, wj;
};

struct Case {
  std::string name;
  double ar = 1.0;
  std::vector<Query> q;
};

std::vector<Vec3> worldVertices(const Body& b) {
  const auto R = b.pose.orientation.normalized().toRotationMatrix();
  std::vector<Vec3> w;
  for (const auto& v : b.shape->vertices()) w.push_back(R * v + b.pose.position);
  return w;
}

double support(const std::vector<Vec3>& w, const Vec3& d) {
  double m = -1e300;
  for (const auto& v : w) m = std::max(m, v.dot(d));
  return m;
}

/// Exact status; when colliding the minimum-translation depth and normal (j to i).
bool bruteForce(const Body& bi, const Body& bj, double* depth, Vec3* normal,
                bool stopAtSeparation) {
  const auto wi = worldVertices(bi), wj = worldVertices(bj);
  const auto Ri = bi.pose.orientation.normalized().toRotationMatrix();
  const auto Rj = bj.pose.orientation.normalized().toRotationMatrix();
  std::vector<Vec3> axes;
  for (const auto& n : bi.shape->faceNormals()) axes.push_back(Ri * n);
  for (const auto& n : bj.shape->faceNormals()) axes.push_back(Rj * n);
  for (const auto& ei : bi.shape->edges()) {
    const Vec3 a = Ri * (bi.shape->vertices()[ei[1]] - bi.shape->vertices()[ei[0]]);
    for (const auto& ej : bj.shape->edges()) {
      const Vec3 b = Rj * (bj.shape->vertices()[ej[1]] - bj.shape->vertices()[ej[0]]);
      Vec3 c = a.cross(b);
      const double n = c.norm();
      if (n > 1e-12 * a.norm() * b.norm()) axes.push_back(c / n);
    }
  }
  double best = 1e300;
  Vec3 bestN = Vec3::UnitZ();
  for (const auto& a : axes) {
    for (int s = -1; s <= 1; s += 2) {
      const Vec3 n = s * a;
      const double pen = support(wj, n) + support(wi, -n);  // overlap along n (j to i)
      if (pen < best) {
        best = pen;
        bestN = n;
        if (best < 0 && stopAtSeparation) return false;
      }
    }
  }
  if (depth) *depth = best;
  if (normal) *normal = bestN;
  return best > 0;
}

Quat randomQuat(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}
Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

/// Touching distance along u (i at t u, j at the origin), by bisection on the exact status.
double touchingDistance(Body bi, const Body& bj, const Vec3& u) {
  double lo = 0.0, hi = bi.shape->boundingRadius() + bj.shape->boundingRadius();
  for (int k = 0; k < 45; ++k) {
    const double t = 0.5 * (lo + hi);
    bi.pose.position = t * u;
    if (bruteForce(bi, bj, nullptr, nullptr, true)) lo = t; else hi = t;
  }
  return 0.5 * (lo + hi);
}

void finishQuery(Query& q) {
  double d = 0;
  Vec3 n;
  q.colliding = bruteForce(q.bi, q.bj, &d, &n, false);
  q.depth = d;
  q.normal = n;
  q.wi = worldVertices(q.bi);
  q.wj = worldVertices(q.bj);
}

// --- libccd glue --------------------------------------------------------------------------
struct CcdObj {
  const std::vector<Vec3>* w;
  Vec3 center;
};
void ccdSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* o = static_cast<const CcdObj*>(obj);
  const Vec3 d(dir->v[0], dir->v[1], dir->v[2]);
  const auto& w = *o->w;
  int best = 0;
  double m = w[0].dot(d);
  for (int k = 1; k < static_cast<int>(w.size()); ++k) {
    const double x = w[k].dot(d);
    if (x > m) { m = x; best = k; }
  }
  out->v[0] = w[best].x(); out->v[1] = w[best].y(); out->v[2] = w[best].z();
}
void ccdCenter(const void* obj, ccd_vec3_t* c) {
  const auto* o = static_cast<const CcdObj*>(obj);
  c->v[0] = o->center.x(); c->v[1] = o->center.y(); c->v[2] = o->center.z();
}

// --- one method's answer --------------------------------------------------------------------
struct Answer {
  bool colliding = false;
  bool hasDepth = false;  // false for boolean-only queries
  double depth = 0.0;
  Vec3 normal = Vec3::Zero();  // from j to i
};

struct Method {
  std::string name;
  std::string note;
  // Called once per query in order; `first` resets any warm state.
  std::function<Answer(const Case&, const Query&, int index)> run;
  std::function<void()> reset;  // before each round
};

struct Stat {
  double nsPerCall = 0;
  int n = 0, statusAgree = 0, nDepth = 0;
  double meanRelDepth = 0, maxRelDepth = 0, meanAngle = 0, maxAngle = 0, p95Angle = 0;
};

Stat measure(const Case& c, Method& m, bool /*quick*/) {
  Stat s;
  // accuracy (one pass)
  if (m.reset) m.reset();
  std::vector<double> angles;
  for (int k = 0; k < static_cast<int>(c.q.size()); ++k) {
    const Query& q = c.q[k];
    const Answer a = m.run(c, q, k);
    ++s.n;
    if (a.colliding == q.colliding) ++s.statusAgree;
    if (a.hasDepth && a.colliding && q.colliding) {
      ++s.nDepth;
      const double rel = std::abs(a.depth - q.depth) / q.depth;
      const double ang =
          std::acos(std::clamp(a.normal.normalized().dot(q.normal), -1.0, 1.0)) * 180.0 / M_PI;
      s.meanRelDepth += rel;
      s.maxRelDepth = std::max(s.maxRelDepth, rel);
      s.meanAngle += ang;
      s.maxAngle = std::max(s.maxAngle, ang);
      angles.push_back(ang);
    }
  }
  if (s.nDepth) {
    s.meanRelDepth /= s.nDepth;
    s.meanAngle /= s.nDepth;
    std::sort(angles.begin(), angles.end());
    s.p95Angle = angles[std::min<size_t>(angles.size() - 1, (size_t)(0.95 * angles.size()))];
  }
  return s;
}

/// One timing round of a method over a case: mean ns per call over >= minRound seconds.
double timeRound(const Case& c, Method& m, double minRound) {
  using clk = std::chrono::steady_clock;
  volatile double sink = 0;
  long calls = 0;
  const auto t0 = clk::now();
  double el = 0;
  do {
    if (m.reset) m.reset();
    for (int k = 0; k < static_cast<int>(c.q.size()); ++k) {
      const Answer a = m.run(c, c.q[k], k);
      sink = sink + a.depth;
    }
    calls += static_cast<long>(c.q.size());
    el = std::chrono::duration<double>(clk::now() - t0).count();
  } while (el < minRound);
  return el * 1e9 / calls;
}

std::string shell(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string outDir;
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--quick") quick = true;
    else if (s == "--out" && a + 1 < argc) outDir = argv[++a];
    else {
      std::cerr << "usage: narrowphase_vs_libs [--quick] [--out DIR]\n";
      return 2;
    }
  }
  const std::string loadBefore = shell("cut -d' ' -f1-3 /proc/loadavg");
  const int nShapes = 8;
  const int nPairs = quick ? 16 : 64;
  const int nLasting = quick ? 4 : 16;
  const int nSteps = quick ? 200 : 1000;

  // shapes
  std::vector<Shape> shapes[2];
  const double ars[2] = {1.0, 2.0};
  for (int a = 0; a < 2; ++a)
    for (int s = 0; s < nShapes; ++s) {
      Shape sh{idem::shape::randomSpheroidPolyhedron(25, ars[a], 1000 + s)
                   .scaledToEquivalentDiameter(1.0)
#ifdef IDEM_WITH_FCL
               , nullptr
#endif
      };
#ifdef IDEM_WITH_FCL
      auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
      for (const auto& v : sh.poly.vertices()) verts->push_back(v);
      auto faces = std::make_shared<std::vector<int>>();
      for (const auto& f : sh.poly.faces()) {
        faces->push_back(static_cast<int>(f.size()));
        for (int i : f) faces->push_back(i);
      }
      sh.fcl = std::make_shared<fcl::Convex<double>>(verts, static_cast<int>(sh.poly.faces().size()),
                                                    faces);
#endif
      shapes[a].push_back(std::move(sh));
    }

  std::vector<Case> cases;
  std::mt19937_64 rng(32452867);
  for (int a = 0; a < 2; ++a) {
    char arName[16];
    std::snprintf(arName, sizeof arName, "AR%.1f", ars[a]);
    auto& sh = shapes[a];
    std::uniform_int_distribution<int> pick(0, nShapes - 1);
    Case c1{std::string(arName) + " collide 1%", ars[a], {}};
    Case c5{std::string(arName) + " collide 5%", ars[a], {}};
    Case cs{std::string(arName) + " separated 2%", ars[a], {}};
    for (int p = 0; p < nPairs; ++p) {
      Query q;
      q.si = pick(rng);
      q.sj = pick(rng);
      q.bi.shape = &sh[q.si].poly;
      q.bj.shape = &sh[q.sj].poly;
      q.bi.pose.orientation = randomQuat(rng);
      q.bj.pose.orientation = randomQuat(rng);
      const Vec3 u = randomUnit(rng);
      const double t0 = touchingDistance(q.bi, q.bj, u);
      q.pair = p;
      const double offs[3] = {-0.01, -0.05, 0.02};
      Case* dst[3] = {&c1, &c5, &cs};
      for (int k = 0; k < 3; ++k) {
        Query r = q;
        r.bi.pose.position = (t0 + offs[k]) * u;
        finishQuery(r);
        dst[k]->q.push_back(std::move(r));
      }
    }
    Case cl{std::string(arName) + " lasting", ars[a], {}};
    for (int p = 0; p < nLasting; ++p) {
      Query q;
      q.si = pick(rng);
      q.sj = pick(rng);
      q.bi.shape = &sh[q.si].poly;
      q.bj.shape = &sh[q.sj].poly;
      const Quat qi = randomQuat(rng), qj = randomQuat(rng);
      q.bi.pose.orientation = qi;
      q.bj.pose.orientation = qj;
      const Vec3 u = randomUnit(rng);
      const double t0 = touchingDistance(q.bi, q.bj, u);
      const Vec3 ai = randomUnit(rng), aj = randomUnit(rng);
      Vec3 tang = randomUnit(rng);
      tang = (tang - tang.dot(u) * u).normalized();
      for (int k = 0; k < nSteps; ++k) {
        Query r = q;
        r.pair = 1000 + p;
        r.first = (k == 0);
        r.bi.pose.orientation = Quat(Eigen::AngleAxisd(2e-5 * k, ai)) * qi;
        r.bj.pose.orientation = Quat(Eigen::AngleAxisd(2e-5 * k, aj)) * qj;
        const double off = -0.01 - 0.004 * std::sin(2 * M_PI * k / 400.0);
        r.bi.pose.position = (t0 + off) * u + 1e-5 * k * tang;
        finishQuery(r);
        cl.q.push_back(std::move(r));
      }
    }
    cases.push_back(std::move(c1));
    cases.push_back(std::move(c5));
    cases.push_back(std::move(cs));
    cases.push_back(std::move(cl));
  }

  // --- methods ------------------------------------------------------------------------------
  std::vector<Method> methods;
  // iDEM cold: a fresh cache every call.
  methods.push_back({"iDEM fast cold", "fresh SeparationCache per call",
                     [](const Case&, const Query& q, int) {
                       SeparationCache cache;
                       const ContactResult r = idem::narrowphase::fastContact(q.bi, q.bj, cache);
                       Answer a;
                       a.colliding = r.status != ContactStatus::Separated;
                       a.hasDepth = true;
                       a.depth = r.overlap;
                       a.normal = r.normal;
                       return a;
                     },
                     nullptr});
  // iDEM warm: one cache per query slot (static cases: the same pose again, an upper bound of
  // coherence) or per pair (lasting contact: kept along the motion, reset at its first step).
  auto warmCaches = std::make_shared<std::vector<SeparationCache>>();
  methods.push_back({"iDEM fast warm", "cache kept (lasting: along the motion; static: same pose again)",
                     [warmCaches, lastCase = (const Case*)nullptr](const Case& c, const Query& q, int k) mutable {
                       if (lastCase != &c) {  // a new case starts cold
                         warmCaches->assign(c.q.size(), SeparationCache{});
                         lastCase = &c;
                       }
                       const bool lasting = c.q.front().pair >= 1000;
                       SeparationCache& cache = lasting ? (*warmCaches)[q.pair - 1000] : (*warmCaches)[k];
                       if (lasting && q.first) cache = SeparationCache{};
                       const ContactResult r = idem::narrowphase::fastContact(q.bi, q.bj, cache);
                       Answer a;
                       a.colliding = r.status != ContactStatus::Separated;
                       a.hasDepth = true;
                       a.depth = r.overlap;
                       a.normal = r.normal;
                       return a;
                     },
                     nullptr});
  // iDEM's GJK + EPA alone (cold), without the clipped manifold: what the libraries compute.
  methods.push_back({"iDEM GJK+EPA only", "detail::gjk + detail::epa, cold, no contact manifold",
                     [](const Case&, const Query& q, int) {
                       namespace d = idem::narrowphase::detail;
                       const Vec3 origin = 0.5 * (q.bi.pose.position + q.bj.pose.position);
                       const Body bi = idem::narrowphase::shifted(q.bi, origin);
                       const Body bj = idem::narrowphase::shifted(q.bj, origin);
                       const d::PosedPair pair(bi, bj);
                       const double scale = idem::narrowphase::pairScale(bi, bj);
                       int hi = 0, hj = 0;
                       const d::GjkResult g = d::gjk(pair, bi.pose.position - bj.pose.position, hi, hj,
                                                     1e-14 * scale, 64);
                       Answer a;
                       a.hasDepth = true;
                       a.colliding = g.outcome == d::GjkOutcome::Intersecting;
                       if (a.colliding) {
                         const d::EpaResult e = d::epa(pair, g.simplex, hi, hj, scale, 128);
                         a.normal = e.normal;
                         a.depth = e.converged ? e.normal.dot(e.support.b - e.support.a) : e.depth;
                       }
                       return a;
                     },
                     nullptr});
  methods.push_back({"iDEM exact", "overlap volume; depth from volume (lens rule), area-weighted normal",
                     [](const Case&, const Query& q, int) {
                       const ContactResult r = idem::narrowphase::exactContact(q.bi, q.bj);
                       Answer a;
                       a.colliding = r.status != ContactStatus::Separated;
                       a.hasDepth = true;
                       a.depth = r.overlap;
                       a.normal = r.normal;
                       return a;
                     },
                     nullptr});
  // libccd. obj1 = i, obj2 = j: "if obj2 is translated by depth along dir the objects touch",
  // so dir points from i to j and iDEM's normal (j to i) is -dir.
  auto ccdRun = [](int which, double tol) {
    return [which, tol](const Case&, const Query& q, int) {
      ccd_t ccd;
      CCD_INIT(&ccd);
      ccd.support1 = ccdSupport;
      ccd.support2 = ccdSupport;
      ccd.center1 = ccdCenter;
      ccd.center2 = ccdCenter;
      ccd.max_iterations = 500;
      ccd.epa_tolerance = tol;
      ccd.mpr_tolerance = tol;
      CcdObj oi{&q.wi, q.bi.pose.position}, oj{&q.wj, q.bj.pose.position};
      Answer a;
      ccd_real_t depth = 0;
      ccd_vec3_t dir, pos;
      switch (which) {
        case 0: a.colliding = ccdGJKPenetration(&oi, &oj, &ccd, &depth, &dir, &pos) == 0; a.hasDepth = true; break;
        case 1: a.colliding = ccdMPRPenetration(&oi, &oj, &ccd, &depth, &dir, &pos) == 0; a.hasDepth = true; break;
        case 2: a.colliding = ccdGJKIntersect(&oi, &oj, &ccd) != 0; break;
        default: a.colliding = ccdMPRIntersect(&oi, &oj, &ccd) != 0; break;
      }
      if (a.hasDepth && a.colliding) {
        a.depth = depth;
        a.normal = -Vec3(dir.v[0], dir.v[1], dir.v[2]);
      }
      return a;
    };
  };
  methods.push_back({"libccd GJK+EPA", "ccdGJKPenetration, epa_tolerance 1e-4 (default)", ccdRun(0, 1e-4), nullptr});
  methods.push_back({"libccd GJK+EPA tight", "ccdGJKPenetration, epa_tolerance 1e-9", ccdRun(0, 1e-9), nullptr});
  methods.push_back({"libccd MPR", "ccdMPRPenetration, mpr_tolerance 1e-4 (default)", ccdRun(1, 1e-4), nullptr});
  methods.push_back({"libccd MPR tight", "ccdMPRPenetration, mpr_tolerance 1e-9", ccdRun(1, 1e-9), nullptr});
  methods.push_back({"libccd GJK intersect", "ccdGJKIntersect (status only)", ccdRun(2, 1e-4), nullptr});
  methods.push_back({"libccd MPR intersect", "ccdMPRIntersect (status only)", ccdRun(3, 1e-4), nullptr});
#ifdef IDEM_WITH_FCL
  // FCL: contact.normal points from o1 (= i) to o2 (= j), so iDEM's normal is -normal.
  // FCL 0.7's GST_INDEP convex-convex contact reports a NEGATIVE penetration_depth and
  // EPA's normal in o1's body frame, not the world's (fcl/narrowphase/detail/
  // gjk_solver_indep-inl.h, ShapeIntersectIndepImpl: `normal = epa.normal`, `depth =
  // -epa.depth`); `fixIndep` undoes both after the (timed) call, to show what EPA found.
  auto fclRun = [&shapes](fcl::GJKSolverType solver, bool warm, bool fixIndep = false) {
    auto guesses = std::make_shared<std::vector<fcl::Vector3d>>();
    return [&shapes, solver, warm, fixIndep, guesses](const Case& c, const Query& q, int) {
      const int a = c.ar > 1.5 ? 1 : 0;
      fcl::Transform3d ti = fcl::Transform3d::Identity(), tj = fcl::Transform3d::Identity();
      ti.linear() = q.bi.pose.orientation.normalized().toRotationMatrix();
      ti.translation() = q.bi.pose.position;
      tj.linear() = q.bj.pose.orientation.normalized().toRotationMatrix();
      tj.translation() = q.bj.pose.position;
      fcl::CollisionRequestd req(1, true);
      req.gjk_solver_type = solver;
      const int slot = q.pair >= 1000 ? q.pair - 1000 : 0;
      if (warm) {
        if (guesses->size() <= static_cast<size_t>(slot)) guesses->resize(slot + 1, fcl::Vector3d::UnitX());
        if (q.first) (*guesses)[slot] = fcl::Vector3d::UnitX();
        req.enable_cached_gjk_guess = true;
        req.cached_gjk_guess = (*guesses)[slot];
      }
      fcl::CollisionResultd res;
      fcl::collide(shapes[a][q.si].fcl.get(), ti, shapes[a][q.sj].fcl.get(), tj, req, res);
      if (warm) (*guesses)[slot] = res.cached_gjk_guess;
      Answer ans;
      ans.colliding = res.isCollision();
      ans.hasDepth = true;
      if (ans.colliding && res.numContacts() > 0) {
        const auto& ct = res.getContact(0);
        ans.depth = ct.penetration_depth;
        ans.normal = -ct.normal;
        if (fixIndep) {
          ans.depth = -ct.penetration_depth;
          ans.normal = -(ti.linear() * ct.normal);
        }
      }
      return ans;
    };
  };
  methods.push_back({"FCL libccd", "fcl::collide Convex/Convex, GST_LIBCCD (MPR inside), 1 contact", fclRun(fcl::GST_LIBCCD, false), nullptr});
  methods.push_back({"FCL indep", "fcl::collide Convex/Convex, GST_INDEP (FCL's GJK+EPA), 1 contact", fclRun(fcl::GST_INDEP, false), nullptr});
  methods.push_back({"FCL indep, output fixed", "as FCL indep; depth sign and normal frame corrected (see source)", fclRun(fcl::GST_INDEP, false, true), nullptr});
  methods.push_back({"FCL indep warm", "GST_INDEP + enable_cached_gjk_guess (lasting: along the motion)", fclRun(fcl::GST_INDEP, true, true), nullptr});
#endif

  // --- world-frame vertex cost (what a caller of libccd pays per body and step) -----------
  double transformNs = 0;
  {
    const Case& c = cases[0];
    std::vector<Vec3> w(64);
    volatile double sink = 0;
    using clk = std::chrono::steady_clock;
    double best = 1e300;
    for (int r = 0; r < 5; ++r) {
      long n = 0;
      const auto t0 = clk::now();
      double el = 0;
      do {
        for (const auto& q : c.q) {
          const auto R = q.bi.pose.orientation.normalized().toRotationMatrix();
          const auto& v = q.bi.shape->vertices();
          for (size_t k = 0; k < v.size(); ++k) w[k] = R * v[k] + q.bi.pose.position;
          sink = sink + w[3].x();
          ++n;
        }
        el = std::chrono::duration<double>(clk::now() - t0).count();
      } while (el < 0.05);
      best = std::min(best, el * 1e9 / n);
    }
    transformNs = best;
  }

  // --- run ---------------------------------------------------------------------------------
  std::ostringstream md, csv;
  csv << "case,method,queries,ns_per_call,status_agree,status_total,depth_n,mean_rel_depth_err,"
         "max_rel_depth_err,mean_normal_deg,p95_normal_deg,max_normal_deg\n";
  md << "| case | method | queries | ns/call | vs iDEM cold | status agree | depth rel. err mean / max | "
        "normal ° mean / p95 / max |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Case& c : cases) {
    int nColl = 0;
    double meanDepth = 0;
    for (const auto& q : c.q) if (q.colliding) { ++nColl; meanDepth += q.depth; }
    std::cerr << c.name << ": " << c.q.size() << " queries, " << nColl << " colliding (exact), mean depth "
              << (nColl ? meanDepth / nColl : 0.0) << " L\n";
    // accuracy, then timing rounds interleaved over the methods (the load of the shared
    // machine drifts: each method gets its best round out of the same stretch of time)
    std::vector<Stat> stats;
    for (Method& m : methods) stats.push_back(measure(c, m, quick));
    const int rounds = quick ? 2 : 7;
    for (int r = 0; r < rounds; ++r)
      for (size_t k = 0; k < methods.size(); ++k) {
        const double ns = timeRound(c, methods[k], quick ? 0.02 : 0.1);
        stats[k].nsPerCall = r == 0 ? ns : std::min(stats[k].nsPerCall, ns);
      }
    const double cold = stats[0].nsPerCall;
    for (size_t k = 0; k < methods.size(); ++k) {
      const Method& m = methods[k];
      const Stat& s = stats[k];
      char line[512];
      const bool depthCols = s.nDepth > 0;
      std::snprintf(line, sizeof line, "| %s | %s | %d | %.0f | %.2f | %d/%d | %s | %s |\n", c.name.c_str(),
                    m.name.c_str(), s.n, s.nsPerCall, s.nsPerCall / cold, s.statusAgree, s.n,
                    depthCols ? ([&] {
                      char b[64];
                      std::snprintf(b, sizeof b, "%.2g / %.2g", s.meanRelDepth, s.maxRelDepth);
                      return std::string(b);
                    }()).c_str()
                              : "–",
                    depthCols ? ([&] {
                      char b[64];
                      std::snprintf(b, sizeof b, "%.3g / %.3g / %.3g", s.meanAngle, s.p95Angle, s.maxAngle);
                      return std::string(b);
                    }()).c_str()
                              : "–");
      md << line;
      std::cerr << line;
      csv << '"' << c.name << "\",\"" << m.name << "\"," << s.n << ',' << s.nsPerCall << ',' << s.statusAgree
          << ',' << s.n << ',' << s.nDepth << ',' << s.meanRelDepth << ',' << s.maxRelDepth << ','
          << s.meanAngle << ',' << s.p95Angle << ',' << s.maxAngle << '\n';
    }
  }

  std::ostringstream head;
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  head << "# Narrow phase alone: iDEM FAST vs libccd and FCL (issue 17 item 3)\n\n"
       << "Stamp: " << date << ", commit `"
       << shell("git -C " IDEM_SOURCE_DIR " rev-parse --short HEAD") << "`"
       << (shell("git -C " IDEM_SOURCE_DIR " status --porcelain --untracked-files=no").empty() ? "" : " (+ uncommitted changes)")
       << ", `" << shell("uname -srm") << "`, nproc " << shell("nproc") << ", "
       << shell("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'")
       << ", **shared machine**, load before: `" << loadBefore << "`"
       << (quick ? " (--quick)" : "") << ".\n"
       << "libccd " << shell("dpkg-query -W -f='${Version}' libccd-dev 2>/dev/null")
#ifdef IDEM_WITH_FCL
       << ", FCL " << shell("dpkg-query -W -f='${Version}' libfcl-dev 2>/dev/null")
#endif
       << ". Posing 25 vertices in the world frame (the libraries' input, prepared outside their timing): "
       << static_cast<int>(transformNs + 0.5) << " ns per body.\n\n"
       << "Methods: iDEM fast cold = fresh SeparationCache per call; warm = cache kept (lasting: along the motion; "
          "static: the same pose queried again). Reference: exact separating axes (status; minimum-translation depth "
          "and normal). Depth error and normal angle over the queries that both call colliding.\n\n";
  const std::string mdText = head.str() + md.str();
  std::cout << mdText;
  if (!outDir.empty()) {
    std::ofstream(outDir + "/narrowphase_vs_libs.md") << mdText << "\nload after: `"
                                                      << shell("cut -d' ' -f1-3 /proc/loadavg") << "`\n";
    std::ofstream(outDir + "/narrowphase_vs_libs.csv") << csv.str();
  }
  return 0;
}
