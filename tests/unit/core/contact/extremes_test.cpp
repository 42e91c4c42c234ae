// Extremes of the Hertz–Mindlin–Deresiewicz law for spheres (issue 2, "Extremes"): elastic
// (e = 1) impacts with E from 1 MPa to 400 GPa, time steps from 1 % to 50 % of the Rayleigh
// time, overlaps down to 1e-12 R, mu = 0 and mu = 10, equal and 1:10 radii.
//
// Every impact is integrated exactly as LIGGGHTS's fix nve/sphere does it (velocity Verlet):
//   initial_integrate: v += dt/2 F/m,  x += dt v,  omega += dt/2 T/I
//   force:             pair style on x(t+dt), v(t+dt/2), omega(t+dt/2)
//   final_integrate:   v += dt/2 F/m,  omega += dt/2 T/I
// with the geometry of sphereSphereContact (the pair style's) and the law of hertzMindlin.
//
// Independent expectations used (none is a measured output):
//  * Hertz (Johnson 1985, sec. 11.4): s_H = (15 m* v_n^2 / (16 E* sqrt(R*)))^{2/5},
//    t_c = 2.868265699 (m*^2 / (R* E*^2 v_n))^{1/5}.
//  * Energy tolerance tau = (omega_n dt)^2 / 4, omega_n = sqrt(k_max / m*), k_max =
//    dF/ds at s_H = 3/2 K_H s_H^{1/2}: velocity Verlet conserves a shadow energy exactly and the
//    true energy of a linear oscillator of frequency omega oscillates about it with relative
//    amplitude (omega dt)^2/4; a contact starts and ends at an arbitrary phase of the step, so
//    the energy after the impact may differ from the one before by up to that amount (Hertz's
//    spring is softest at the ends, so the stiffest linearisation bounds it). Energy "never
//    grows" therefore means: never more than tau, relative to the normal impact energy.
//  * Overlap: at the deepest sampled point the elastic energy 2/5 K_H s^{5/2} cannot exceed the
//    normal impact energy times (1 + tau), hence s_max <= s_H (1 + tau)^{2/5}.
//  * Coulomb: |F_t| <= mu F_n at every step (to rounding, 1e-12 relative).
//
// Findings (measured with this file; see the "Beyond" tests, which document them with EXPECT):
//  * mu = 0: the rebound energy exceeds the incoming one by a small positive amount at EVERY
//    time step (phase-dependent; up to ~1e-6 at 1 % T_R, up to ~7 % at 50 % T_R for E = 1 MPa,
//    v = 1 m/s) but always below tau/2: integrator error, not the law.
//  * mu = 10 (sticking Mindlin spring): dissipative (-2 .. -8 %) while a Hertz contact lasts
//    at least ~10 steps; with fewer than ~10 steps per contact (t_c/dt < 10) the impact GAINS
//    energy, up to +22 % at t_c/dt ~ 4. In Rayleigh-time units at v = 1 m/s this is
//    dt >= 0.20 T_R for E = 1 MPa, 0.25 T_R for 10 MPa, 0.35 T_R for 100 MPa, 0.45 T_R for
//    1 GPa: t_c/T_R grows like (E / (rho v^2))^{1/10} (1.9 at 1 MPa, 6.8 at 400 GPa for
//    equal glass-density spheres at 1 m/s), so the Rayleigh criterion alone is not enough for
//    soft grains. The safe range asserted below is t_c/dt >= 11.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "idem/constants.h"
#include "idem/contact/hertz_mindlin.h"
#include "idem/contact/sphere_contact.h"

using namespace idem::contact;

namespace {

using idem::kPi;
constexpr double kDensity = 2500.0;
constexpr double kPoisson = 0.3;
constexpr double kRadius = 1e-3;  // radius of sphere A [m]; sphere B has kRadius * ratio
constexpr double kSpeed = 1.0;    // impact speed [m/s]

/// Rayleigh time of the smaller sphere: T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleighTime(double radius, double E, double nu, double rho) {
  const double G = E / (2.0 * (1.0 + nu));
  return kPi * radius * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
}

struct Sphere {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero(), f = Vec3::Zero(), t = Vec3::Zero();
  double r = 0, m = 0, inertia = 0;
  BodyState state() const { return BodyState{x, v, w, m}; }
};

struct Impact {
  // inputs
  double E = 1e9, ratio = 1.0, mu = 0.0, angleDeg = 0.0, dtOverTR = 0.1, phase = 0.0;
  // derived expectations
  double dt = 0, rStar = 0, mStar = 0, eStar = 0, vn = 0, sHertz = 0, tContact = 0, tau = 0;
  double rMin = 0;
  // measurements
  double energyBefore = 0, normalEnergy = 0, energyAfter = 0, maxOverlap = 0, maxCoulombRatio = 0;
  long contactSteps = 0;
  bool finite = true, separated = false;
};

double kInfinity() { return std::numeric_limits<double>::infinity(); }

double kinetic(const Sphere& s) {
  return 0.5 * s.m * s.v.squaredNorm() + 0.5 * s.inertia * s.w.squaredNorm();
}

/// Two free spheres, A approaching B with relative speed kSpeed at angleDeg to the line of
/// centres (in the x-y plane), centre of mass at rest; the first touch happens `phase` of a
/// step after the first step begins. Runs until the spheres separate.
Impact collide(Impact c) {
  const Material mat{c.E, kPoisson};
  const PairParameters p =
      makePairParameters(mat, mat, 1.0, c.mu, c.mu, RestitutionMapping::Tsuji, false);
  Sphere a, b;
  a.r = kRadius;
  b.r = kRadius * c.ratio;
  for (Sphere* s : {&a, &b}) {
    s->m = kDensity * 4.0 / 3.0 * kPi * s->r * s->r * s->r;
    s->inertia = 0.4 * s->m * s->r * s->r;  // LIGGGHTS nve/sphere: I = 2/5 m r^2
  }
  c.rMin = std::min(a.r, b.r);
  c.dt = c.dtOverTR * rayleighTime(c.rMin, c.E, kPoisson, kDensity);
  c.rStar = a.r * b.r / (a.r + b.r);
  c.mStar = a.m * b.m / (a.m + b.m);
  c.eStar = p.reducedModulus;
  const double th = c.angleDeg * kPi / 180.0;
  c.vn = kSpeed * std::cos(th);
  c.sHertz = std::pow(15.0 * c.mStar * c.vn * c.vn / (16.0 * c.eStar * std::sqrt(c.rStar)), 0.4);
  c.tContact = 2.868265699 * std::pow(c.mStar * c.mStar / (c.rStar * c.eStar * c.eStar * c.vn), 0.2);
  const double kMax = 1.5 * (4.0 / 3.0) * c.eStar * std::sqrt(c.rStar) * std::sqrt(c.sHertz);
  c.tau = std::pow(std::sqrt(kMax / c.mStar) * c.dt, 2) / 4.0;

  const Vec3 vRel(-c.vn, kSpeed * std::sin(th), 0.0);  // v_A - v_B
  a.v = vRel * b.m / (a.m + b.m);
  b.v = -vRel * a.m / (a.m + b.m);
  // First touch: the gap closes within the first step at fraction (1 - phase) of it.
  const double gap = (1.0 - c.phase) * c.vn * c.dt;
  a.x = Vec3(a.r + b.r + gap, 0.0, 0.0);
  b.x = Vec3::Zero();
  c.energyBefore = kinetic(a) + kinetic(b);
  c.normalEnergy = 0.5 * c.mStar * c.vn * c.vn;

  TangentialHistory history;
  bool touched = false;
  const long maxSteps = static_cast<long>(20.0 * c.tContact / c.dt) + 100;
  for (long step = 0; step < maxSteps; ++step) {
    for (Sphere* s : {&a, &b}) {  // initial_integrate
      s->v += 0.5 * c.dt * s->f / s->m;
      s->x += c.dt * s->v;
      s->w += 0.5 * c.dt * s->t / s->inertia;
      s->f.setZero();
      s->t.setZero();
    }
    Contact contact;
    const bool inContact = sphereSphereContact(a.state(), a.r, b.state(), b.r, contact);
    if (inContact) {
      touched = true;
      ++c.contactSteps;
      const ContactForce out = hertzMindlin(contact.kinematics, p, history, c.dt);
      history = out.history;
      const Vec3 force = out.normalForce + out.tangentialForce;
      a.f += force;
      b.f -= force;
      a.t += contact.leverI.cross(force);  // the whole force at the contact point, as the
      b.t += contact.leverJ.cross(-force);  // adapters do (the normal part's torque is ~0)
      c.maxOverlap = std::max(c.maxOverlap, contact.kinematics.overlap);
      if (out.normalForceMagnitude > 0.0 && c.mu > 0.0)
        c.maxCoulombRatio = std::max(c.maxCoulombRatio, out.tangentialForce.norm() /
                                                            (c.mu * out.normalForceMagnitude));
      if (c.mu == 0.0 && out.tangentialForce.norm() != 0.0) c.maxCoulombRatio = kInfinity();
    } else {
      history = TangentialHistory();  // the pair style forgets a contact that has ended
    }
    for (Sphere* s : {&a, &b}) {  // final_integrate
      s->v += 0.5 * c.dt * s->f / s->m;
      s->w += 0.5 * c.dt * s->t / s->inertia;
    }
    if (!a.x.allFinite() || !a.v.allFinite() || !a.w.allFinite() || !b.v.allFinite() ||
        !b.w.allFinite()) {
      c.finite = false;
      break;
    }
    if (touched && !inContact) {
      c.separated = true;
      break;
    }
  }
  c.energyAfter = kinetic(a) + kinetic(b);
  return c;
}

std::string describe(const Impact& c) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "E=%g ratio=%g mu=%g angle=%g dt=%.2f T_R (t_c/dt=%.1f) phase=%.2f: "
                "dE/E_n=%+.3e tau=%.3e s_max/s_H=%.5f s_max/r_min=%.4f |Ft|/(mu Fn)=%.15g",
                c.E, c.ratio, c.mu, c.angleDeg, c.dtOverTR, c.tContact / c.dt, c.phase,
                (c.energyAfter - c.energyBefore) / c.normalEnergy, c.tau, c.maxOverlap / c.sHertz,
                c.maxOverlap / c.rMin, c.maxCoulombRatio);
  return buf;
}

const double kModuli[] = {1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 4e11};
const double kSteps[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5};
const double kRatios[] = {1.0, 0.1};
constexpr int kPhases = 20;

}  // namespace

// mu = 0, head-on and 30 degrees oblique: energy within Verlet's error, overlap within Hertz's
// s_max (plus the same error), no NaN, for the whole E and dt range.
TEST(HertzMindlinExtremes, FrictionlessImpactsKeepEnergyWithinVerletErrorOverWholeRange) {
  for (double E : kModuli)
    for (double ratio : kRatios)
      for (double angle : {0.0, 30.0})
        for (double f : kSteps)
          for (int k = 0; k < kPhases; ++k) {
            Impact in;
            in.E = E;
            in.ratio = ratio;
            in.angleDeg = angle;
            in.dtOverTR = f;
            in.phase = double(k) / kPhases;
            const Impact c = collide(in);
            ASSERT_TRUE(c.finite) << describe(c);
            ASSERT_TRUE(c.separated) << describe(c);
            const double gain = (c.energyAfter - c.energyBefore) / c.normalEnergy;
            EXPECT_LE(gain, c.tau) << describe(c);
            EXPECT_LE(c.maxOverlap, c.sHertz * std::pow(1.0 + c.tau, 0.4)) << describe(c);
            // v = 1 m/s at E = 1 MPa gives s_H = 0.17 r (equal) / 0.20 r_min (1:10): bounded.
            EXPECT_LT(c.maxOverlap, 0.25 * c.rMin) << describe(c);
            EXPECT_EQ(c.maxCoulombRatio, 0.0) << "mu = 0 must give no tangential force; "
                                              << describe(c);
          }
}

// mu = 10 (no gross sliding): the Coulomb bound holds at every step, nothing is NaN, and the
// impact never gains energy in the safe range t_c/dt >= 11 (a contact resolved in >= 11 steps).
TEST(HertzMindlinExtremes, StickingImpactsNeverGainEnergyWithElevenStepsPerContact) {
  int checked = 0;
  for (double E : kModuli)
    for (double ratio : kRatios)
      for (double angle : {30.0, 60.0})
        for (double f : kSteps)
          for (int k = 0; k < kPhases; ++k) {
            Impact in;
            in.E = E;
            in.ratio = ratio;
            in.mu = 10.0;
            in.angleDeg = angle;
            in.dtOverTR = f;
            in.phase = double(k) / kPhases;
            const Impact c = collide(in);
            ASSERT_TRUE(c.finite) << describe(c);
            ASSERT_TRUE(c.separated) << describe(c);
            EXPECT_LE(c.maxCoulombRatio, 1.0 + 1e-12) << describe(c);
            EXPECT_LT(c.maxOverlap, 0.25 * c.rMin) << describe(c);
            if (c.tContact / c.dt < 11.0) continue;  // outside the safe range: see Beyond test
            ++checked;
            EXPECT_LE(c.energyAfter, c.energyBefore) << describe(c);
          }
  EXPECT_GT(checked, 1000);  // the safe range is not empty: most of the matrix lies in it
}

// mu = 0.5 with a 60 degree impact slides: the force is mu F_n exactly while sliding, never more.
TEST(HertzMindlinExtremes, SlidingImpactsRespectCoulombAndDoNotGainEnergy) {
  for (double E : {1e6, 1e9, 4e11})
    for (double ratio : kRatios)
      for (double f : {0.01, 0.1, 0.2}) {
        Impact in;
        in.E = E;
        in.ratio = ratio;
        in.mu = 0.5;
        in.angleDeg = 60.0;
        in.dtOverTR = f;
        const Impact c = collide(in);
        ASSERT_TRUE(c.finite) << describe(c);
        EXPECT_LE(c.maxCoulombRatio, 1.0 + 1e-12) << describe(c);
        EXPECT_NEAR(c.maxCoulombRatio, 1.0, 1e-12) << "a 60 degree impact at mu 0.5 must slide; "
                                                   << describe(c);
        EXPECT_LE(c.energyAfter, c.energyBefore) << describe(c);
      }
}

// Beyond the safe range: documents (EXPECT) what the law + velocity Verlet really do.
TEST(HertzMindlinExtremes, BeyondSafeRangeStickingImpactsGainEnergy) {
  // (a) mu = 10 with fewer than 8 steps per contact: for every (E, dt) the worst contact
  //     phase gains energy (most phases do).
  int gained = 0, total = 0, configs = 0;
  double worst = 0.0;
  for (double E : {1e6, 1e7})
    for (double f : {0.3, 0.4, 0.5}) {
      double worstHere = -1.0;
      Impact last;
      for (int k = 0; k < kPhases; ++k) {
        Impact in;
        in.E = E;
        in.mu = 10.0;
        in.angleDeg = 30.0;
        in.dtOverTR = f;
        in.phase = double(k) / kPhases;
        const Impact c = collide(in);
        ASSERT_TRUE(c.finite) << describe(c);
        last = c;
        if (c.tContact / c.dt >= 8.0) break;
        ++total;
        const double gain = (c.energyAfter - c.energyBefore) / c.energyBefore;
        worstHere = std::max(worstHere, gain);
        if (gain > 0.0) ++gained;
      }
      if (last.tContact / last.dt >= 8.0) continue;
      ++configs;
      worst = std::max(worst, worstHere);
      EXPECT_GT(worstHere, 0.0) << "documented energy gain no longer seen (good news: update the "
                                   "safe range in this file and docs); "
                                << describe(last);
    }
  EXPECT_GT(configs, 0);
  std::printf("[ beyond   ] mu=10, t_c/dt < 8: %d (E, dt) pairs, %d of %d impacts gain energy, "
              "worst +%.3g %%\n", configs, gained, total, 100.0 * worst);
  // (b) mu = 0: strictly, the energy does grow a little at any dt (integrator error < tau).
  double maxGain = -1.0;
  for (int k = 0; k < kPhases; ++k) {
    Impact in;
    in.E = 1e9;
    in.dtOverTR = 0.01;
    in.phase = double(k) / kPhases;
    const Impact c = collide(in);
    maxGain = std::max(maxGain, (c.energyAfter - c.energyBefore) / c.normalEnergy);
  }
  EXPECT_GT(maxGain, 0.0);
  std::printf("[ beyond   ] mu=0, E=1 GPa, dt=1 %% T_R: worst phase gains %.3g of the energy\n",
              maxGain);
}

// Overlaps as small as 1e-12 R.
// (a) The law in overlap coordinates (no cancellation in R - |x_i - x_j|): an impact whose
//     Hertz s_max is 1e-12 R keeps energy within tau and Coulomb's bound at mu = 10.
// (b) From absolute positions (as the pair style gets them): a sphere pair at 1e-12 R overlap is
//     resolved to ~1/5000 (ulp(2R)/s), the force is finite, positive, Hertzian and bounded.
TEST(HertzMindlinExtremes, OverlapsOfOneTrillionthOfTheRadius) {
  for (double E : {1e6, 4e11})
    for (double mu : {0.0, 10.0}) {
      const Material mat{E, kPoisson};
      const PairParameters p = makePairParameters(mat, mat, 1.0, mu, mu, RestitutionMapping::Tsuji, false);
      const double rStar = 0.5 * kRadius;
      const double m = kDensity * 4.0 / 3.0 * kPi * std::pow(kRadius, 3), mStar = 0.5 * m;
      const double sTarget = 1e-12 * kRadius;
      const double kH = 4.0 / 3.0 * p.reducedModulus * std::sqrt(rStar);
      // v_n such that Hertz's s_max is sTarget; tangential speed equal to it (45 degrees).
      const double vn = std::sqrt(0.8 * kH * std::pow(sTarget, 2.5) / mStar);
      const double tC = 2.868265699 * std::pow(mStar * mStar / (rStar * std::pow(p.reducedModulus, 2) * vn), 0.2);
      const double dt = tC / 50.0;
      const double tau = std::pow(std::sqrt(1.5 * kH * std::sqrt(sTarget) / mStar) * dt, 2) / 4.0;
      double s = 0.0, rate = vn;  // reduced normal problem (relative coordinates, mass m*)
      Vec3 vt(vn, 0.0, 0.0);      // tangential relative velocity (no rotation here)
      Vec3 fn = Vec3::Zero(), ft = Vec3::Zero();
      TangentialHistory h;
      double sMax = 0.0, coulomb = 0.0;
      const double e0n = 0.5 * mStar * vn * vn;
      const double e0 = 0.5 * mStar * (vn * vn + vt.squaredNorm());
      bool finite = true;
      for (int step = 0; step < 100000; ++step) {
        rate += 0.5 * dt * fn.z() / mStar;  // normal +z from j to i: approaching means s grows
        vt += 0.5 * dt * ft / mStar;
        s += dt * rate;
        fn.setZero();
        ft.setZero();
        if (s > 0.0) {
          ContactKinematics k;
          k.overlap = s;
          k.normal = Vec3::UnitZ();
          k.relativeVelocity = vt - rate * Vec3::UnitZ();
          k.equivalentRadius = rStar;
          k.effectiveMass = mStar;
          const ContactForce out = hertzMindlin(k, p, h, dt);
          h = out.history;
          fn = -out.normalForce;  // the normal force pushes i along +z, i.e. reduces s
          ft = out.tangentialForce;
          sMax = std::max(sMax, s);
          if (mu > 0.0 && out.normalForceMagnitude > 0.0)
            coulomb = std::max(coulomb, ft.norm() / (mu * out.normalForceMagnitude));
        }
        rate += 0.5 * dt * fn.z() / mStar;
        vt += 0.5 * dt * ft / mStar;
        finite = finite && std::isfinite(s) && std::isfinite(rate) && vt.allFinite();
        if (step > 0 && s <= 0.0) break;
      }
      ASSERT_TRUE(finite);
      const double e1 = 0.5 * mStar * (rate * rate + vt.squaredNorm());
      EXPECT_LE((e1 - e0) / e0n, tau) << "E=" << E << " mu=" << mu;
      EXPECT_LE(sMax, sTarget * std::pow(1.0 + tau, 0.4)) << "E=" << E << " mu=" << mu;
      EXPECT_GT(sMax, 0.9 * sTarget) << "E=" << E << " mu=" << mu;
      EXPECT_LE(coulomb, 1.0 + 1e-12) << "E=" << E << " mu=" << mu;
      EXPECT_LT(rate, 0.0) << "the bodies must separate";
    }

  // (b) from positions, equal and 1:10 radii, sliding at mu = 10 and at rest tangentially.
  for (double ratio : kRatios)
    for (double E : {1e6, 4e11}) {
      const Material mat{E, kPoisson};
      const PairParameters p = makePairParameters(mat, mat, 1.0, 10.0, 10.0, RestitutionMapping::Tsuji, false);
      const double rA = kRadius, rB = kRadius * ratio;
      const double sTarget = 1e-12 * std::min(rA, rB);
      BodyState a, b;
      a.mass = b.mass = 1e-5;
      a.position = Vec3(rA + rB - sTarget, 0.0, 0.0);
      a.velocity = Vec3(-1e-3, 0.5, 0.0);
      Contact contact;
      ASSERT_TRUE(sphereSphereContact(a, rA, b, rB, contact)) << "overlap 1e-12 r_min must be detected";
      const double s = contact.kinematics.overlap;
      const double resolution = std::nextafter(rA + rB, 10.0) - (rA + rB);  // ulp(2R)
      EXPECT_NEAR(s, sTarget, 2.0 * resolution);
      TangentialHistory h;
      for (int step = 0; step < 200; ++step) {
        const ContactForce out = hertzMindlin(contact.kinematics, p, h, 1e-9);
        h = out.history;
        ASSERT_TRUE(out.normalForce.allFinite() && out.tangentialForce.allFinite());
        const double hertz = 4.0 / 3.0 * p.reducedModulus * std::sqrt(contact.kinematics.equivalentRadius) * std::pow(s, 1.5);
        EXPECT_NEAR(out.normalForceMagnitude, hertz, 1e-12 * hertz);  // e = 1: no dashpot
        EXPECT_LE(out.tangentialForce.norm(), 10.0 * out.normalForceMagnitude * (1.0 + 1e-12));
      }
    }
}
