// The contact law alone, on the sphere contacts of a real run: reads a dump written every step
// (id radius mass x y z vx vy vz omegax omegay omegaz, sorted by id), finds the touching pairs of
// each frame, then replays every frame's contacts in order through the selected laws, each pair
// carrying its own history record, and times only the law calls (the minimum over repeats of
// each frame's time, summed). Both tangential laws in one invocation, side by side.
//   replay DUMP [E nu e mu dt]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "idem/contact/hertz_mindlin.h"
#include "idem/contact/sphere_contact.h"

using namespace idem::contact;

namespace {
struct Atom {
  int id;
  double radius, mass;
  Vec3 x, v, w;
};
struct Item {
  ContactKinematics kinematics;
  int record;
};

std::vector<Atom> readFrame(std::ifstream& in, int n) {
  std::string line;
  for (int k = 0; k < 5; ++k) std::getline(in, line);  // box bounds, column header
  std::vector<Atom> atoms(n);
  for (Atom& a : atoms) {
    std::getline(in, line);
    std::istringstream s(line);
    s >> a.id >> a.radius >> a.mass >> a.x[0] >> a.x[1] >> a.x[2] >> a.v[0] >> a.v[1] >> a.v[2] >> a.w[0] >>
        a.w[1] >> a.w[2];
  }
  return atoms;
}

std::vector<Item> touchingPairs(const std::vector<Atom>& a, std::map<std::pair<int, int>, int>& records) {
  std::vector<Item> items;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = i + 1; j < a.size(); ++j) {
      const BodyState bi{a[i].x, a[i].v, a[i].w, a[i].mass}, bj{a[j].x, a[j].v, a[j].w, a[j].mass};
      Contact c;
      if (!sphereSphereContact(bi, a[i].radius, bj, a[j].radius, c)) continue;
      auto it = records.emplace(std::make_pair(a[i].id, a[j].id), static_cast<int>(records.size())).first;
      items.push_back({c.kinematics, it->second});
    }
  return items;
}

struct Timing {
  double nsPerContact;
  int states[4];
};

Timing replay(const std::vector<std::vector<Item>>& frames, size_t nRecords, const PairParameters& p,
              TangentialLaw law, double dt) {
  std::vector<double> history(nRecords * TangentialHistory::kSize);
  std::vector<double> best(frames.size(), 1e300);
  size_t contacts = 0;
  for (const auto& f : frames) contacts += f.size();
  double checksum = 0.0;
  for (int repeat = 0; repeat < 25; ++repeat) {
    std::fill(history.begin(), history.end(), 0.0);
    for (size_t k = 0; k < frames.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      for (const Item& item : frames[k]) {
        double* record = &history[item.record * TangentialHistory::kSize];
        const ContactForce r = contactLaw(law, item.kinematics, p, record, dt, true);
        r.history.toArray(record);
        checksum += r.tangentialForce[0];
      }
      const auto t1 = std::chrono::steady_clock::now();
      best[k] = std::min(best[k], std::chrono::duration<double>(t1 - t0).count());
    }
  }
  Timing t{0.0, {0, 0, 0, 0}};
  for (double b : best) t.nsPerContact += b;
  t.nsPerContact *= 1e9 / contacts;
  for (size_t r = 0; r < nRecords; ++r) ++t.states[static_cast<int>(history[r * TangentialHistory::kSize + 8])];
  if (checksum == 12345.678) std::puts("");  // keeps the law calls
  return t;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: replay DUMP [E nu e mu dt]\n");
    return 2;
  }
  const double E = argc > 2 ? std::atof(argv[2]) : 1e8, nu = argc > 3 ? std::atof(argv[3]) : 0.3;
  const double e = argc > 4 ? std::atof(argv[4]) : 0.3, mu = argc > 5 ? std::atof(argv[5]) : 0.2;
  const double dt = argc > 6 ? std::atof(argv[6]) : 2e-6;
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", argv[1]);
    return 1;
  }
  std::vector<std::vector<Item>> frames;
  std::map<std::pair<int, int>, int> records;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      std::getline(in, line);
      frames.push_back(touchingPairs(readFrame(in, std::stoi(line)), records));
    }
  size_t contacts = 0;
  for (const auto& f : frames) contacts += f.size();
  const Material m{E, nu};
  const PairParameters p = makePairParameters(m, m, e, mu, mu, RestitutionMapping::Tsuji, false);
  std::printf("%zu frames, %zu contacts (%zu pairs); law calls only, min of 25 repeats per frame\n",
              frames.size(), contacts, records.size());
  const Timing md = replay(frames, records.size(), p, TangentialLaw::MindlinDeresiewicz, dt);
  const Timing hi = replay(frames, records.size(), p, TangentialLaw::History, dt);
  std::printf("mindlin_deresiewicz %.1f ns per contact (final states: virgin %d, unloading %d, reloading %d, sliding %d)\n",
              md.nsPerContact, md.states[0], md.states[1], md.states[2], md.states[3]);
  std::printf("history             %.1f ns per contact\n", hi.nsPerContact);
  std::printf("ratio               %.2f\n", md.nsPerContact / hi.nsPerContact);
}
