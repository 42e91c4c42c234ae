#include "idem/exchange/fields.h"

#include <stdexcept>

#include "segment_header.h"

namespace idem::exchange {
namespace {

// Indexed by Field; the element sizes are those of FieldElement<F>.
constexpr FieldTraits kTraits[kFieldCount] = {
    {"presence", sizeof(std::uint32_t), Direction::DemToCfd},
    {"position", sizeof(Vec3), Direction::DemToCfd},
    {"velocity", sizeof(Vec3), Direction::DemToCfd},
    {"volume", sizeof(double), Direction::DemToCfd},
    {"equivalentDiameter", sizeof(double), Direction::DemToCfd},
    {"orientation", sizeof(Quat), Direction::DemToCfd},
    {"shapeId", sizeof(std::int32_t), Direction::DemToCfd},
    {"type", sizeof(std::int32_t), Direction::DemToCfd},
    {"fluidForce", sizeof(Vec3), Direction::CfdToDem},
    {"fluidTorque", sizeof(Vec3), Direction::CfdToDem},
    {"exchangeCoefficient", sizeof(double), Direction::CfdToDem},
    {"fluidVelocity", sizeof(Vec3), Direction::CfdToDem},
};

}  // namespace

const FieldTraits& traits(Field field) { return kTraits[static_cast<int>(field)]; }

std::size_t FieldSet::bytesPerParticle() const {
  std::size_t bytes = 0;
  for (int i = 0; i < kFieldCount; ++i) {
    if (contains(static_cast<Field>(i))) bytes += kTraits[i].elementBytes;
  }
  return bytes;
}

std::string FieldSet::toString() const {
  std::string text = "{";
  for (int i = 1; i < kFieldCount; ++i) {
    if (!contains(static_cast<Field>(i))) continue;
    if (text.size() > 1) text += ", ";
    text += kTraits[i].name;
  }
  return text + "}";
}

std::int64_t roundCapacity(std::int64_t maxTag) {
  if (maxTag < 1) maxTag = 1;
  return (maxTag + kCapacityQuantum - 1) / kCapacityQuantum * kCapacityQuantum;
}

std::size_t arrayBytes(Field field, std::int64_t capacity) {
  return static_cast<std::size_t>(capacity) * traits(field).elementBytes;
}

std::size_t headerBytes() { return detail::kHeaderBytes; }

std::size_t arrayOffset(FieldSet fields, std::int64_t capacity, Field field) {
  if (!fields.contains(field)) {
    throw std::logic_error(std::string("field ") + traits(field).name + " is not in " +
                           fields.toString());
  }
  std::size_t offset = detail::kHeaderBytes;
  for (int i = 0; i < static_cast<int>(field); ++i) {
    if (fields.contains(static_cast<Field>(i))) {
      offset += arrayBytes(static_cast<Field>(i), capacity);
    }
  }
  return offset;
}

std::size_t segmentBytes(FieldSet fields, std::int64_t capacity) {
  const std::int64_t rounded = roundCapacity(capacity);
  return detail::kHeaderBytes + fields.bytesPerParticle() * static_cast<std::size_t>(rounded);
}

}  // namespace idem::exchange
