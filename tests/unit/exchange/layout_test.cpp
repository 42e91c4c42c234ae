// The byte layout of an exchange segment: a scene pays only for the arrays it asks for.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <iostream>
#include <string>

#include "idem/exchange/shared_memory_channel.h"

namespace idem::exchange {
namespace {

std::string uniqueName(const char* what) {
  static int counter = 0;
  return "/idem-test." + std::string(what) + "." + std::to_string(getpid()) + "." +
         std::to_string(counter++);
}

TEST(ExchangeLayout, OmittedArraysAreExactlyTheSavedBytes) {
  const std::int64_t capacity = 1024;  // a multiple of the quantum: no rounding involved
  const FieldSet lean{Field::Position, Field::Velocity, Field::FluidForce};
  // Bytes per particle counted by hand from the field list, not from the library:
  // volume 8, equivalentDiameter 8, orientation 4*8, shapeId 4, type 4,
  // fluidTorque 3*8, exchangeCoefficient 8, fluidVelocity 3*8.
  const std::size_t omittedPerParticle = 8 + 8 + 32 + 4 + 4 + 24 + 8 + 24;
  EXPECT_EQ(segmentBytes(FieldSet::all(), capacity) - segmentBytes(lean, capacity),
            omittedPerParticle * capacity);
  // presence 4 + position 24 + velocity 24 + fluidForce 24.
  EXPECT_EQ(segmentBytes(lean, capacity), headerBytes() + (4 + 24 + 24 + 24) * capacity);
}

TEST(ExchangeLayout, CreatedSegmentHasTheReportedSize) {
  const std::string name = uniqueName("size");
  const FieldSet lean{Field::Position, Field::Velocity, Field::FluidForce};
  auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, lean, 1000);
  EXPECT_EQ(channel->capacity(), 1008);  // 1000 rounded up to a multiple of 16
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  ASSERT_GE(fd, 0);
  struct stat st {};
  ASSERT_EQ(fstat(fd, &st), 0);
  close(fd);
  EXPECT_EQ(static_cast<std::size_t>(st.st_size), segmentBytes(lean, 1000));
  EXPECT_EQ(channel->mappedBytes(), segmentBytes(lean, 1000));
  channel->finish();
}

TEST(ExchangeLayout, PaperFieldSetAtOneHundredThousandParticles) {
  const std::size_t bytes = segmentBytes(FieldSet::paper(), 100000);
  // presence 4, position 24, velocity 24, volume 8, equivalentDiameter 8, orientation 32,
  // shapeId 4, type 4, fluidForce 24 = 132 bytes per particle.
  EXPECT_EQ(FieldSet::paper().bytesPerParticle(), 132u);
  EXPECT_EQ(bytes, headerBytes() + 132u * 100000u);
  std::cout << "[ figure ] paper field set " << FieldSet::paper().toString()
            << " at 100000 particles: " << bytes << " bytes (header " << headerBytes() << ")\n";
}

TEST(ExchangeLayout, ArraysAreCacheLineAlignedAndDisjoint) {
  const FieldSet all = FieldSet::all();
  const std::int64_t capacity = roundCapacity(777);
  std::size_t expected = headerBytes();
  for (int i = 0; i < kFieldCount; ++i) {
    const Field field = static_cast<Field>(i);
    const std::size_t offset = arrayOffset(all, capacity, field);
    EXPECT_EQ(offset % 64, 0u) << traits(field).name;
    EXPECT_EQ(offset, expected) << traits(field).name;
    expected += arrayBytes(field, capacity);
  }
  EXPECT_EQ(expected, segmentBytes(all, capacity));
}

TEST(ExchangeLayout, FieldSetAlwaysCarriesPresenceAndPrintsItsFields) {
  const FieldSet set{Field::Position, Field::FluidForce};
  EXPECT_TRUE(set.contains(Field::Presence));
  EXPECT_EQ(set.without(Field::Presence), set);
  EXPECT_EQ(set.toString(), "{position, fluidForce}");
  EXPECT_NE(set, set.with(Field::Velocity));
}

TEST(ExchangeLayout, SegmentNamesAreValidAndDistinguishPaths) {
  const std::string a = segmentNameFor("/home/user/cases/settling column");
  const std::string b = segmentNameFor("/tmp/cases/settling column/");
  EXPECT_EQ(a.rfind("/idem.settling_column.", 0), 0u) << a;
  EXPECT_EQ(b.rfind("/idem.settling_column.", 0), 0u) << b;
  EXPECT_NE(a, b);
  EXPECT_EQ(a.find('/', 1), std::string::npos);
  EXPECT_THROW(SharedMemoryChannel::create("no-slash", {}, {}, 10), ExchangeError);
}

TEST(ExchangeLayout, ParticleArrayIsIndexedByOneBasedTag) {
  double storage[4] = {10, 20, 30, 40};
  ParticleArray<double> view(storage, 4);
  EXPECT_EQ(view[1], 10);
  EXPECT_EQ(view[4], 40);
  EXPECT_THROW(view.at(0), std::out_of_range);
  EXPECT_THROW(view.at(5), std::out_of_range);
}

TEST(ExchangeLayout, AbsentFieldIsALogicError) {
  const std::string name = uniqueName("absent");
  auto channel = SharedMemoryChannel::create(name, {Side::Dem, 0, 1}, {Field::Position}, 16);
  EXPECT_NO_THROW(channel->array<Field::Position>());
  EXPECT_THROW(channel->array<Field::FluidTorque>(), std::logic_error);
  channel->finish();
}

}  // namespace
}  // namespace idem::exchange
