// The transport keyword: what is accepted, how the launcher's choice combines with the input's,
// and what transport mpi says outside an MPMD job (no MPI needed for any of it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "idem/exchange/transport.h"

namespace ex = idem::exchange;

namespace {

std::string errorOf(const std::string& keyword) {
  try {
    ex::makeTransport(keyword);
  } catch (const ex::ExchangeError& e) {
    return e.what();
  }
  return "";
}

// IDEM_TRANSPORT set for the scope of one test
struct LauncherChoice {
  explicit LauncherChoice(const char* value) {
    if (value) setenv("IDEM_TRANSPORT", value, 1); else unsetenv("IDEM_TRANSPORT");
  }
  ~LauncherChoice() { unsetenv("IDEM_TRANSPORT"); }
};

}  // namespace

TEST(Transport, BothKeywordsAreAcceptedAndListed) {
  EXPECT_EQ(ex::transportKeywords(), "shm mpi");
  EXPECT_STREQ(ex::makeTransport("shm")->keyword(), "shm");
  EXPECT_STREQ(ex::makeTransport("mpi")->keyword(), "mpi");
  EXPECT_EQ(errorOf("rdma"), "unknown transport 'rdma'; accepted: shm mpi");
}

TEST(Transport, TheInputsKeywordElseTheLaunchersElseShm) {
  {
    LauncherChoice none(nullptr);
    EXPECT_EQ(ex::chosenTransport(""), "shm");
    EXPECT_EQ(ex::chosenTransport("mpi"), "mpi");
  }
  {
    LauncherChoice mpi("mpi");
    EXPECT_EQ(ex::chosenTransport(""), "mpi");
    EXPECT_EQ(ex::chosenTransport("mpi"), "mpi");
    try {
      ex::chosenTransport("shm");
      FAIL() << "a keyword against the launcher's choice must be refused";
    } catch (const ex::ExchangeError& e) {
      EXPECT_NE(std::string(e.what()).find("the input says 'shm', the launcher asks for 'mpi'"),
                std::string::npos) << e.what();
    }
  }
}

TEST(Transport, MpiAddressesAreNamesWithoutBlanks) {
  const auto mpi = ex::makeTransport("mpi");
  EXPECT_EQ(mpi->addressProblem("/idem.cfd.1a2b3c4d"), "");
  EXPECT_NE(mpi->addressProblem("two words"), "");
  EXPECT_NE(mpi->addressProblem(""), "");
  // both sides derive the same default as shm does, so idem-run's ${segment} serves both
  EXPECT_EQ(mpi->defaultAddress("/a/case/cfd"), ex::makeTransport("shm")->defaultAddress("/a/case/cfd"));
}

TEST(Transport, MpiOutsideAnMpmdJobSaysHowToStartIt) {
  const auto mpi = ex::makeTransport("mpi");
  try {
    mpi->create("/idem.unit.0", {ex::Side::Dem, 0, 1}, ex::FieldSet::paper(), 16, {});
    FAIL() << "transport mpi outside an MPMD job must be refused";
  } catch (const ex::ExchangeError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("one MPMD job"), std::string::npos) << text;
    EXPECT_NE(text.find("idem-run --transport mpi"), std::string::npos) << text;
  }
}
