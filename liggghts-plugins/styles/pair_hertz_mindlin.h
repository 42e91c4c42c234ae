#ifdef PAIR_CLASS
// Registered by style_registry.cpp as "hertz/mindlin".
#else

#ifndef LMP_PAIR_HERTZ_MINDLIN_H
#define LMP_PAIR_HERTZ_MINDLIN_H

#include <vector>

#include "hertz_mindlin_materials.h"
#include "idem/contact/sphere_contact.h"
#include "pair.h"

namespace LAMMPS_NS {

class FixContactHistoryIdem;

/// pair_style hertz/mindlin: Hertz normal + Mindlin–Deresiewicz tangential contact between
/// spheres (seed paper eqs. 5-14). A thin adapter: it fills core ContactKinematics for each
/// touching pair, calls idem::contact::hertzMindlin, and applies the result.
/// Reference page: docs/pair_hertz_mindlin.md.
class PairHertzMindlin : public Pair {
 public:
  explicit PairHertzMindlin(class LAMMPS*);
  ~PairHertzMindlin() override;

  void compute(int eflag, int vflag) override;
  void settings(int, char**) override;
  void coeff(int, char**) override;
  void init_style() override;
  double init_one(int, int) override;

  /// One contact of the last force evaluation, for compute pair/idem/local (force networks).
  struct ContactOutput {
    double point[3];        ///< contact point (world)
    double normalForce[3];  ///< on the lower-tag atom
    double tangentialForce[3];
    tagint id[2];           ///< atom tags, lower first
    int type;               ///< 0 sphere-sphere; 1..6 the paper's contact types (Fig. 5c)
  };
  /// Keep the contacts of every force evaluation (only while a compute asks for them).
  void recordContacts(bool on) { recordContacts_ = on; }
  const std::vector<ContactOutput>& contacts() const { return contacts_; }

 protected:
  // Geometry layer, the only part that differs between spheres and polyhedra: the force loop,
  // the law and the history are shared (one place for each concept).
  virtual const char* styleName() const { return "pair hertz/mindlin"; }
  /// Parses a settings keyword of a derived style; returns the arguments consumed (0: unknown).
  virtual int parseKeyword(int /*narg*/, char** /*arg*/, int /*iarg*/) { return 0; }
  virtual const char* keywordList() const { return idem::liggghts::HertzMindlinOptions::keywordList(); }
  /// Doubles of geometry state kept per contact after the tangential history (e.g. a
  /// separating-direction cache). With 0, records exist only while the pair touches.
  virtual int geometryHistorySize() const { return 0; }
  /// Doubles of the law's part of a contact record (first in the record).
  int lawRecordSize() const { return idem::contact::lawRecordSize(options_.twisting); }
  /// Whether the law needs the contact's patch area (twisting_friction patch).
  bool wantsPatchArea() const { return options_.twisting != idem::contact::TwistingModel::Off; }
  virtual void initGeometry() {}
  /// Called in compute() before the pairs of local atom i: a geometry layer may prepare what
  /// all of i's pairs share.
  virtual void beginPairsOf(int /*i*/) {}
  /// Contact of atoms a and b (a has the lower tag) whose bounding spheres overlap; false if
  /// the bodies do not touch. `geometryHistory` (geometryHistorySize() doubles, or nullptr).
  virtual bool contactOf(int a, int b, double* geometryHistory, idem::contact::Contact& contact);
  /// Contact type of the last successful contactOf() (0 for spheres).
  int lastContactType_ = 0;

 private:
  void allocate();

  idem::liggghts::HertzMindlinOptions options_;
  idem::liggghts::HertzMindlinMaterials materials_;
  FixContactHistoryIdem* history_ = nullptr;
  std::vector<double> maxRadius_;
  bool recordContacts_ = false;
  std::vector<ContactOutput> contacts_;

  // Record indices of each neighbour-list entry's contact, so that a step does not search the
  // atoms' partner lists: kUnknown after a neighbour-list build or a history relayout,
  // kAbsent when the pair has no live record, else the records on atoms a and b (-1 for a
  // ghost). Valid for the build counted by cachedBuild_ and the history generation
  // cachedGeneration_.
  struct EntryRecords {
    long a, b;
  };
  static constexpr long kUnknown = -2, kAbsent = -3;
  std::vector<EntryRecords> entryRecords_;
  bigint cachedBuild_ = -1;
  unsigned cachedGeneration_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
