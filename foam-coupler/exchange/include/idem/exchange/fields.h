// The per-particle fields that can cross between the DEM and the CFD side, and the byte
// layout they occupy in an exchange segment.
//
// "A scene pays only for what it asks": a segment allocates exactly the arrays of the
// FieldSet chosen at creation (plus the presence stamps, which every exchange needs to
// tell live tags from deleted ones). segmentBytes() says what that costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>

namespace idem::exchange {

/// A 3-vector as it lies in the segment (x, y, z), SI units.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// A unit quaternion (w, x, y, z) rotating body-frame vectors into the global frame, the
/// same convention as LIGGGHTS's `quaternion` per-atom property.
struct Quat {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");

/// Which way a field travels.
enum class Direction : std::uint8_t { DemToCfd, CfdToDem };

/// Every array a segment can hold. The order is the order of the arrays in the segment.
enum class Field : std::uint8_t {
  Presence = 0,         ///< exchange stamp of the last write of this tag (always allocated)
  Position,             ///< particle centre [m]
  Velocity,             ///< translational velocity [m/s]
  Volume,               ///< particle volume V_p [m^3]
  EquivalentDiameter,   ///< diameter of the sphere of equal volume [m]
  Orientation,          ///< body-to-global quaternion (the CFD side derives A' from it)
  ShapeId,              ///< index of the particle's shape template (projected area lookup)
  Type,                 ///< LIGGGHTS atom type
  FluidForce,           ///< total fluid-to-particle force [N]
  FluidTorque,          ///< fluid-to-particle torque [N m]
  ExchangeCoefficient,  ///< implicit drag coefficient K_pf [kg/s]: F = K (u_f - v_p)
  FluidVelocity,        ///< fluid velocity interpolated at the particle [m/s]
};
constexpr int kFieldCount = 12;

/// Static facts about one field.
struct FieldTraits {
  const char* name;  ///< lowerCamelCase, as in the input keywords and the docs
  std::uint32_t elementBytes;
  Direction direction;
};

/// The traits of `field` (name, bytes per particle, direction).
const FieldTraits& traits(Field field);

/// C++ element type of each field, for typed zero-copy views.
template <Field F>
struct FieldElement;
template <>
struct FieldElement<Field::Presence> {
  using type = std::uint32_t;
};
template <>
struct FieldElement<Field::Position> {
  using type = Vec3;
};
template <>
struct FieldElement<Field::Velocity> {
  using type = Vec3;
};
template <>
struct FieldElement<Field::Volume> {
  using type = double;
};
template <>
struct FieldElement<Field::EquivalentDiameter> {
  using type = double;
};
template <>
struct FieldElement<Field::Orientation> {
  using type = Quat;
};
template <>
struct FieldElement<Field::ShapeId> {
  using type = std::int32_t;
};
template <>
struct FieldElement<Field::Type> {
  using type = std::int32_t;
};
template <>
struct FieldElement<Field::FluidForce> {
  using type = Vec3;
};
template <>
struct FieldElement<Field::FluidTorque> {
  using type = Vec3;
};
template <>
struct FieldElement<Field::ExchangeCoefficient> {
  using type = double;
};
template <>
struct FieldElement<Field::FluidVelocity> {
  using type = Vec3;
};
template <Field F>
using FieldElementT = typename FieldElement<F>::type;

/// A set of fields, chosen once by the coupling models of a run. Presence is always in it.
class FieldSet {
 public:
  FieldSet() : mask_(bit(Field::Presence)) {}
  FieldSet(std::initializer_list<Field> fields) : FieldSet() {
    for (Field f : fields) mask_ |= bit(f);
  }
  static FieldSet fromMask(std::uint64_t mask) {
    FieldSet set;
    set.mask_ = (mask & allMask()) | bit(Field::Presence);
    return set;
  }

  /// What the paper's models need: explicit Huilin-Gidaspow drag on the projected area,
  /// pressure-gradient force, void fraction from the real volume.
  static FieldSet paper() {
    return {Field::Position,    Field::Velocity, Field::Volume, Field::EquivalentDiameter,
            Field::Orientation, Field::ShapeId,  Field::Type,   Field::FluidForce};
  }
  /// Every field (implicit coupling with torque).
  static FieldSet all() { return fromMask(allMask()); }

  bool contains(Field f) const { return (mask_ & bit(f)) != 0; }
  FieldSet with(Field f) const { return fromMask(mask_ | bit(f)); }
  FieldSet without(Field f) const {
    return f == Field::Presence ? *this : fromMask(mask_ & ~bit(f));
  }
  std::uint64_t mask() const { return mask_; }
  /// Bytes per particle of all arrays in the set.
  std::size_t bytesPerParticle() const;
  /// "{position, velocity, fluidForce}" (presence is implied and not listed).
  std::string toString() const;

  friend bool operator==(FieldSet a, FieldSet b) { return a.mask_ == b.mask_; }
  friend bool operator!=(FieldSet a, FieldSet b) { return a.mask_ != b.mask_; }

 private:
  static constexpr std::uint64_t bit(Field f) {
    return std::uint64_t{1} << static_cast<unsigned>(f);
  }
  static constexpr std::uint64_t allMask() { return (std::uint64_t{1} << kFieldCount) - 1; }
  std::uint64_t mask_;
};

/// Capacities are rounded up to a multiple of this, so that every array of every element
/// size (4, 8, 24, 32 bytes) starts on a 64-byte cache line without padding bytes.
constexpr std::int64_t kCapacityQuantum = 16;

/// `maxTag` rounded up to the capacity quantum (at least one quantum).
std::int64_t roundCapacity(std::int64_t maxTag);

/// Bytes of one array of `field` for `capacity` particles (capacity already rounded).
std::size_t arrayBytes(Field field, std::int64_t capacity);

/// Bytes of the fixed segment header (handshake, counters, heartbeats, array table).
std::size_t headerBytes();

/// Total bytes of a segment holding `fields` for `capacity` tags (capacity is rounded).
std::size_t segmentBytes(FieldSet fields, std::int64_t capacity);

/// Offset of the array of `field` from the start of the segment (field must be in the set).
std::size_t arrayOffset(FieldSet fields, std::int64_t capacity, Field field);

}  // namespace idem::exchange
