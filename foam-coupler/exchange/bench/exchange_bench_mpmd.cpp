// idem_exchange_bench_mpmd: cost of one coupling exchange on A DEM + B CFD ranks, over the
// shared-memory segment (shm), over MPI messages (transport mpi) and over an all-reduce of
// global arrays (CFDEMcoupling's twoWayMPI scheme), in one MPMD job:
//
//   mpirun -np A idem_exchange_bench_mpmd [--csv FILE] [N ...] : -np B idem_exchange_bench_mpmd
//
// N particles in the unit cube, particle i at x = (i + 1/2)/N; DEM rank r owns the block
// i in [rN/A, (r+1)N/A), CFD rank c the slab x in [c/B, (c+1)/B] (its region). Fields: the
// paper's set (132 bytes per particle). One exchange, as fix couple/foam and the iDEM model do it:
//   DEM: beginWrite, write its block by tag (marks presence), endWrite, awaitPeer, read forces;
//   CFD: awaitPeer, read every present tag whose centre is in its slab, write a force for it,
//        endWrite.
//   allreduce: every rank packs its part of a global array of 14 doubles per particle (zeros
//        elsewhere), MPI_Allreduce over all A + B ranks, each CFD rank packs the forces of its
//        slab into a global array of 3 doubles per particle, MPI_Allreduce back.
// Timed on DEM rank 0 from the start (after a barrier of all ranks) to its last force read;
// warm-up, then repetitions for about 0.5 s (at least 5); median and minimum.
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "idem/exchange/mpi_world.h"
#include "idem/exchange/transport.h"

namespace ex = idem::exchange;
namespace mw = idem::exchange::mpiworld;
using Clock = std::chrono::steady_clock;

namespace {

struct Setup {
  MPI_Comm all = MPI_COMM_NULL;  // every rank of both programs
  ex::Side side = ex::Side::Dem;
  int rank = 0, ranks = 1, demRanks = 1, cfdRanks = 1;
};

struct Stats {
  double median = 0, minimum = 0;
};
Stats summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t.empty() ? Stats{} : Stats{t[t.size() / 2], t.front()};
}

long blockBegin(long n, int r, int ranks) { return n * r / ranks; }
double xOf(long i, long n) { return (i + 0.5) / static_cast<double>(n); }
bool inSlab(double x, int c, int ranks) { return x >= double(c) / ranks && x <= double(c + 1) / ranks; }

// Runs `exchange` (returns seconds on DEM rank 0) for warm-up plus the repetitions rank 0 decides.
template <class Exchange>
Stats timed(const Setup& s, Exchange exchange) {
  double first = 0;
  for (int w = 0; w < 3; ++w) first = exchange();
  int reps = std::max(5, std::min(2000, static_cast<int>(0.5 / std::max(first, 1e-7))));
  MPI_Bcast(&reps, 1, MPI_INT, 0, s.all);
  std::vector<double> times;
  for (int r = 0; r < reps; ++r) times.push_back(exchange());
  return summarise(times);
}

// One exchange through `ch` of n particles; the same code for every transport.
double exchangeOnce(const Setup& s, ex::ExchangeChannel& ch, long n, long step) {
  MPI_Barrier(s.all);
  const auto t0 = Clock::now();
  if (s.side == ex::Side::Dem) {
    ch.beginWrite({step, 1e-3 * step}, n);
    const ex::Presence pres = ch.presence();
    auto pos = ch.array<ex::Field::Position>();
    auto vel = ch.array<ex::Field::Velocity>();
    auto vol = ch.array<ex::Field::Volume>();
    auto deq = ch.array<ex::Field::EquivalentDiameter>();
    auto quat = ch.array<ex::Field::Orientation>();
    auto shape = ch.array<ex::Field::ShapeId>();
    auto type = ch.array<ex::Field::Type>();
    const long a = blockBegin(n, s.rank, s.ranks), b = blockBegin(n, s.rank + 1, s.ranks);
    for (long i = a; i < b; ++i) {
      const ex::AtomTag t = i + 1;
      pres.mark(t);
      pos[t] = {xOf(i, n), 0.5, 0.5};
      vel[t] = {0.1, 0.2, 0.3};
      vol[t] = 1e-9;
      deq[t] = 1e-3;
      quat[t] = ex::Quat{};
      shape[t] = static_cast<int>(i % 3);
      type[t] = 1;
    }
    ch.endWrite(b - a);
    ch.awaitPeer();
    const auto force = ch.array<ex::Field::FluidForce>();
    double sum = 0;
    for (long i = a; i < b; ++i) sum += force[i + 1].z;
    if (sum < 0) std::printf("impossible\n");
  } else {
    const auto stamp = ch.awaitPeer();
    const ex::Presence pres = ch.presence();
    const auto pos = ch.array<ex::Field::Position>();
    const auto vel = ch.array<ex::Field::Velocity>();
    const auto vol = ch.array<ex::Field::Volume>();
    const auto deq = ch.array<ex::Field::EquivalentDiameter>();
    std::vector<ex::AtomTag> mine;
    const long cap = ch.capacity();
    for (ex::AtomTag t = 1; t <= cap; ++t)
      if (pres.contains(t) && inSlab(pos[t].x, s.rank, s.ranks)) mine.push_back(t);
    ch.beginWrite({stamp->step, stamp->time}, 0);
    auto force = ch.array<ex::Field::FluidForce>();
    for (ex::AtomTag t : mine) force[t] = {0.0, 0.0, 1e-9 * (vel[t].z + vol[t] * deq[t] + pos[t].x)};
    ch.endWrite(static_cast<long>(mine.size()));
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::unique_ptr<ex::ExchangeChannel> openChannel(const Setup& s, const std::string& keyword,
                                                 long capacity) {
  const auto transport = ex::makeTransport(keyword);
  const std::string address = "/idem.bench_mpmd." + std::to_string(getppid());
  ex::ChannelOptions options;
  options.stallTimeout = std::chrono::milliseconds(120000);
  options.attachTimeout = std::chrono::milliseconds(120000);
  // IDEM_BENCH_SPIN_US: the waits' spin (ChannelOptions::spin; the models use the default 50 us)
  if (const char* spin = std::getenv("IDEM_BENCH_SPIN_US")) options.spin = std::chrono::microseconds(std::atol(spin));
  ex::Participant who{s.side, s.rank, s.ranks, {}};
  if (s.side == ex::Side::Cfd) who.region = ex::Region{{double(s.rank) / s.ranks, 0, 0},
                                                       {double(s.rank + 1) / s.ranks, 1, 1}};
  std::unique_ptr<ex::ExchangeChannel> ch;
  if (s.side == ex::Side::Dem && s.rank == 0)
    ch = transport->create(address, who, ex::FieldSet::paper(), capacity, options);
  MPI_Barrier(s.all);
  if (!ch) {
    if (s.side == ex::Side::Cfd)
      while (!transport->offeredFields(address)) usleep(1000);
    ch = transport->open(address, who, ex::FieldSet::paper(), options);
  }
  MPI_Barrier(s.all);
  return ch;
}

Stats benchAllreduce(const Setup& s, long n) {
  constexpr int kIn = 14, kOut = 3;
  std::vector<double> in(static_cast<std::size_t>(kIn) * n), inSum(in.size());
  std::vector<double> out(static_cast<std::size_t>(kOut) * n), outSum(out.size());
  return timed(s, [&] {
    MPI_Barrier(s.all);
    const auto t0 = Clock::now();
    std::fill(in.begin(), in.end(), 0.0);
    if (s.side == ex::Side::Dem) {
      for (long i = blockBegin(n, s.rank, s.ranks); i < blockBegin(n, s.rank + 1, s.ranks); ++i) {
        double* p = &in[static_cast<std::size_t>(kIn) * i];
        p[0] = xOf(i, n); p[1] = p[2] = 0.5; p[3] = 0.1; p[4] = 0.2; p[5] = 0.3;
        p[6] = 1e-9; p[7] = 1e-3; p[8] = 1; p[12] = double(i % 3); p[13] = 1;
      }
    }
    MPI_Allreduce(in.data(), inSum.data(), static_cast<int>(in.size()), MPI_DOUBLE, MPI_SUM, s.all);
    std::fill(out.begin(), out.end(), 0.0);
    if (s.side == ex::Side::Cfd) {
      for (long i = 0; i < n; ++i) {
        const double* p = &inSum[static_cast<std::size_t>(kIn) * i];
        if (inSlab(p[0], s.rank, s.ranks)) out[static_cast<std::size_t>(kOut) * i + 2] = 1e-9 * (p[5] + p[6] * p[7] + p[0]);
      }
    }
    MPI_Allreduce(out.data(), outSum.data(), static_cast<int>(out.size()), MPI_DOUBLE, MPI_SUM, s.all);
    return std::chrono::duration<double>(Clock::now() - t0).count();
  });
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (!mw::coupled()) {
    std::fprintf(stderr, "idem_exchange_bench_mpmd: run as an MPMD job: mpirun -np A %s [N ...] : -np B %s\n",
                 argv[0], argv[0]);
    MPI_Finalize();
    return 2;
  }
  Setup s;
  MPI_Comm_dup(MPI_COMM_WORLD, &s.all);  // not interposed: the whole job
  s.side = mw::appNumber() == 0 ? ex::Side::Dem : ex::Side::Cfd;
  MPI_Comm_rank(mw::appComm(), &s.rank);
  MPI_Comm_size(mw::appComm(), &s.ranks);
  MPI_Comm_size(mw::appComm(), s.side == ex::Side::Dem ? &s.demRanks : &s.cfdRanks);
  MPI_Comm_remote_size(mw::peerComm(), s.side == ex::Side::Dem ? &s.cfdRanks : &s.demRanks);
  std::string csv;
  std::vector<long> sizes;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv = argv[++i];
    else sizes.push_back(std::atol(argv[i]));
  }
  // the DEM program's arguments rule: CFD ranks learn them from DEM rank 0
  long count = static_cast<long>(sizes.size());
  MPI_Bcast(&count, 1, MPI_LONG, 0, s.all);
  sizes.resize(count);
  MPI_Bcast(sizes.data(), static_cast<int>(count), MPI_LONG, 0, s.all);
  const bool root = s.side == ex::Side::Dem && s.rank == 0;
  FILE* out = root && !csv.empty() ? std::fopen(csv.c_str(), "w") : nullptr;
  if (out) std::fprintf(out, "dem_ranks,cfd_ranks,particles,shm_median_s,shm_min_s,mpi_median_s,mpi_min_s,allreduce_median_s,allreduce_min_s\n");
  if (root) std::printf("%4s %4s %10s %12s %12s %14s %9s %14s\n", "DEM", "CFD", "particles",
                        "shm [us]", "mpi [us]", "allreduce [us]", "mpi/shm", "allreduce/mpi");
  const long largest = *std::max_element(sizes.begin(), sizes.end());
  auto shm = openChannel(s, "shm", largest);
  auto mpi = openChannel(s, "mpi", largest);
  long step = 0;
  for (long n : sizes) {
    const Stats a = timed(s, [&] { return exchangeOnce(s, *shm, n, step++); });
    const Stats b = timed(s, [&] { return exchangeOnce(s, *mpi, n, step++); });
    const Stats c = benchAllreduce(s, n);
    if (root) {
      std::printf("%4d %4d %10ld %12.1f %12.1f %14.1f %9.2f %14.2f\n", s.demRanks, s.cfdRanks, n,
                  1e6 * a.median, 1e6 * b.median, 1e6 * c.median, b.median / a.median,
                  c.median / b.median);
      std::fflush(stdout);
      if (out) std::fprintf(out, "%d,%d,%ld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", s.demRanks, s.cfdRanks,
                            n, a.median, a.minimum, b.median, b.minimum, c.median, c.minimum);
    }
  }
  // the end of both exchanges, as the models do it: the DEM side finishes, the CFD side sees it
  for (ex::ExchangeChannel* ch : {shm.get(), mpi.get()}) {
    if (s.side == ex::Side::Dem) {
      ch->finish();
    } else if (!ch->awaitPeer()) {
      ch->finish();
    }
  }
  shm.reset();
  mpi.reset();
  if (out) std::fclose(out);
  MPI_Comm_free(&s.all);
  MPI_Finalize();
  return 0;
}
