// idem_exchange_bench: cost of one coupling exchange through the shared-memory segment,
// beside a plain memcpy of the same bytes and beside an MPI all-reduce exchange of the same
// data (the way CFDEMcoupling's default "allReduce" communication does it), in one run.
//
//   mpirun -np 2 idem_exchange_bench [--csv FILE] [N ...]     (default N = 1e3 1e4 1e5 1e6)
//
// Rank 0 plays the DEM side, rank 1 the CFD side; each is its own process. One exchange, as
// fix couple/foam and idemFoam's iDEM model do it, with the paper's field set (position,
// velocity, volume, equivalent diameter, orientation, shape id, type -> ; <- fluid force):
//   shm:       DEM beginWrite, writes N particles by tag (marks presence), endWrite, awaits
//              the answer; CFD reads every present tag in place, writes N forces, endWrite;
//              DEM reads the N forces. Timed on rank 0 from beginWrite to the last force read.
//   memcpy:    rank 0 copies bytesPerParticle x N bytes between two warm buffers.
//   handoff:   the floor of any exchange between two processes on two cores: the same bytes
//              memcpy'd by rank 0 into an MPI shared-memory window, by rank 1 out of it, and
//              the force bytes back the same way; hand-overs by spinning on a flag in the
//              window (no liveness checks, no presence, no tags). The cache lines cross
//              between the cores here exactly as in the exchange, which a one-core memcpy
//              never pays.
//   allreduce: DEM zeroes and packs a global array (14 doubles per particle), MPI_Allreduce
//              (sum) to both ranks, CFD reads it, zeroes and packs 3 force doubles per
//              particle, MPI_Allreduce back, DEM reads. Timed on rank 0 the same way.
// Each measurement: a few warm-up exchanges, then enough repetitions for about 0.5 s (at
// least 5); the median per exchange is reported (and the minimum in the CSV).
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "idem/exchange/shared_memory_channel.h"

namespace ex = idem::exchange;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Stats {
  double median = 0, minimum = 0;
};
Stats summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front()};
}

// The DEM side's own particle data (what LIGGGHTS holds per atom).
struct DemData {
  std::vector<ex::Vec3> x, v, f;
  std::vector<double> vol, deq;
  std::vector<ex::Quat> q;
  std::vector<int> shape, type;
  explicit DemData(long n) : x(n), v(n), f(n), vol(n), deq(n), q(n), shape(n), type(n) {
    for (long i = 0; i < n; ++i) {
      x[i] = {1e-3 * i, 2e-3 * i, 3e-3 * i};
      v[i] = {0.1, 0.2, 0.3};
      vol[i] = 1e-9;
      deq[i] = 1e-3;
      shape[i] = static_cast<int>(i % 3);
      type[i] = 1;
    }
  }
};

int repetitions(double perExchangeGuess) {
  return std::max(5, std::min(5000, static_cast<int>(0.5 / std::max(perExchangeGuess, 1e-7))));
}

// ---------------------------------------------------------------------- shared memory
Stats benchShm(long n, int rank, double& checksum) {
  const std::string name = "/idem.bench." + std::to_string(n) + "." + std::to_string(getppid());
  const ex::FieldSet fields = ex::FieldSet::paper();
  ex::ChannelOptions options;
  options.stallTimeout = std::chrono::milliseconds(60000);
  options.attachTimeout = std::chrono::milliseconds(60000);
  std::unique_ptr<ex::SharedMemoryChannel> ch;
  if (rank == 0) ch = ex::SharedMemoryChannel::create(name, {ex::Side::Dem, 0, 1}, fields, n, options);
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 1) ch = ex::SharedMemoryChannel::open(name, {ex::Side::Cfd, 0, 1}, fields, options);

  // rank 0 decides the number of repetitions from a first timing, tells rank 1
  int reps = 0;
  std::vector<double> times;
  if (rank == 0) {
    DemData d(n);
    auto exchange = [&](long step) {
      const auto t0 = Clock::now();
      ch->beginWrite({step, 1e-3 * step}, n);
      const ex::Presence pres = ch->presence();
      const auto pos = ch->array<ex::Field::Position>();
      const auto vel = ch->array<ex::Field::Velocity>();
      const auto vol = ch->array<ex::Field::Volume>();
      const auto deq = ch->array<ex::Field::EquivalentDiameter>();
      const auto quat = ch->array<ex::Field::Orientation>();
      const auto shape = ch->array<ex::Field::ShapeId>();
      const auto type = ch->array<ex::Field::Type>();
      for (long i = 0; i < n; ++i) {
        const ex::AtomTag t = i + 1;
        pres.mark(t);
        pos[t] = d.x[i];
        vel[t] = d.v[i];
        vol[t] = d.vol[i];
        deq[t] = d.deq[i];
        quat[t] = d.q[i];
        shape[t] = d.shape[i];
        type[t] = d.type[i];
      }
      ch->endWrite(n);
      ch->awaitPeer();
      const auto force = ch->array<ex::Field::FluidForce>();
      for (long i = 0; i < n; ++i) {
        const ex::Vec3& F = force[i + 1];
        d.f[i].x += F.x;
        d.f[i].y += F.y;
        d.f[i].z += F.z;
      }
      return seconds(t0, Clock::now());
    };
    long step = 0;
    double first = 0;
    for (int w = 0; w < 3; ++w) first = exchange(step++);
    reps = repetitions(first);
    MPI_Send(&reps, 1, MPI_INT, 1, 0, MPI_COMM_WORLD);
    for (int r = 0; r < reps; ++r) times.push_back(exchange(step++));
    ch->finish();
    checksum += d.f[n / 2].z;
  } else {
    double sum = 0;
    for (;;) {
      const auto stamp = ch->awaitPeer();
      if (!stamp) break;
      const ex::Presence pres = ch->presence();
      const auto pos = ch->array<ex::Field::Position>();
      const auto vel = ch->array<ex::Field::Velocity>();
      const auto vol = ch->array<ex::Field::Volume>();
      const auto deq = ch->array<ex::Field::EquivalentDiameter>();
      const auto quat = ch->array<ex::Field::Orientation>();
      const auto shape = ch->array<ex::Field::ShapeId>();
      const auto type = ch->array<ex::Field::Type>();
      const long cap = ch->capacity();
      ch->beginWrite({stamp->step, stamp->time}, 0);
      const auto force = ch->array<ex::Field::FluidForce>();
      long m = 0;
      for (long t = 1; t <= cap; ++t) {
        if (!pres.contains(t)) continue;
        // read every field in place (what the models do), answer with a force
        const double s = pos[t].x + vel[t].z + vol[t] * deq[t] + quat[t].w + shape[t] + type[t];
        force[t] = ex::Vec3{0.0, 0.0, 1e-9 * s};
        sum += s;
        ++m;
      }
      ch->endWrite(m);
    }
    ch->finish();
    checksum += sum * 1e-30;
  }
  if (rank == 1) MPI_Recv(&reps, 1, MPI_INT, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  ch.reset();
  MPI_Barrier(MPI_COMM_WORLD);
  return rank == 0 ? summarise(times) : Stats{};
}

// ---------------------------------------------------------------------- memcpy
Stats benchMemcpy(std::size_t bytes, double& checksum) {
  std::vector<unsigned char> a(bytes, 1), b(bytes, 2);
  std::vector<double> times;
  auto once = [&] {
    const auto t0 = Clock::now();
    std::memcpy(b.data(), a.data(), bytes);
    return seconds(t0, Clock::now());
  };
  double first = 0;
  for (int w = 0; w < 3; ++w) first = once();
  const int reps = repetitions(first);
  for (int r = 0; r < reps; ++r) {
    a[r % bytes] = static_cast<unsigned char>(r);
    times.push_back(once());
  }
  checksum += b[bytes / 2];
  return summarise(times);
}

// ---------------------------------------------------------------------- hand-off floor
Stats benchHandoff(long n, int rank, std::size_t bytesIn, std::size_t bytesOut, double& checksum) {
  constexpr std::size_t kFlags = 128;  // two flags, each on its own cache line
  MPI_Win win;
  unsigned char* base = nullptr;
  const MPI_Aint size = rank == 0 ? static_cast<MPI_Aint>(kFlags + bytesIn + bytesOut) : 0;
  MPI_Win_allocate_shared(size, 64, MPI_INFO_NULL, MPI_COMM_WORLD, &base, &win);
  MPI_Aint got = 0;
  int unit = 0;
  MPI_Win_shared_query(win, 0, &got, &unit, &base);
  auto* sent = new (base) std::atomic<std::uint32_t>(0);
  auto* answered = new (base + 64) std::atomic<std::uint32_t>(0);
  unsigned char* particles = base + kFlags;
  unsigned char* forces = particles + bytesIn;
  std::vector<unsigned char> local(std::max(bytesIn, bytesOut), 1);
  MPI_Barrier(MPI_COMM_WORLD);
  int reps = 0;
  std::vector<double> times;
  if (rank == 0) {
    auto exchange = [&](std::uint32_t k) {
      const auto t0 = Clock::now();
      std::memcpy(particles, local.data(), bytesIn);
      sent->store(k, std::memory_order_release);
      while (answered->load(std::memory_order_acquire) != k) {
      }
      std::memcpy(local.data(), forces, bytesOut);
      return seconds(t0, Clock::now());
    };
    std::uint32_t k = 1;
    double first = 0;
    for (int w = 0; w < 3; ++w) first = exchange(k++);
    reps = repetitions(first);
    MPI_Send(&reps, 1, MPI_INT, 1, 1, MPI_COMM_WORLD);
    for (int r = 0; r < reps; ++r) times.push_back(exchange(k++));
    sent->store(0xffffffffu, std::memory_order_release);  // the end
    checksum += local[n / 2 % bytesOut];
  } else {
    for (std::uint32_t k = 1;; ++k) {
      std::uint32_t now;
      while ((now = sent->load(std::memory_order_acquire)) < k) {
      }
      if (now == 0xffffffffu) break;
      std::memcpy(local.data(), particles, bytesIn);
      std::memcpy(forces, local.data(), bytesOut);
      answered->store(k, std::memory_order_release);
    }
    MPI_Recv(&reps, 1, MPI_INT, 0, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_free(&win);
  return rank == 0 ? summarise(times) : Stats{};
}

// ---------------------------------------------------------------------- MPI all-reduce
Stats benchAllreduce(long n, int rank, double& checksum) {
  constexpr int kIn = 14, kOut = 3;  // doubles per particle each way
  std::vector<double> in(static_cast<std::size_t>(kIn) * n), inSum(in.size());
  std::vector<double> out(static_cast<std::size_t>(kOut) * n), outSum(out.size());
  DemData d(rank == 0 ? n : 1);
  std::vector<double> times;
  double sum = 0;
  auto exchange = [&] {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = Clock::now();
    std::fill(in.begin(), in.end(), 0.0);
    if (rank == 0) {
      for (long i = 0; i < n; ++i) {
        double* p = &in[static_cast<std::size_t>(kIn) * i];
        p[0] = d.x[i].x; p[1] = d.x[i].y; p[2] = d.x[i].z;
        p[3] = d.v[i].x; p[4] = d.v[i].y; p[5] = d.v[i].z;
        p[6] = d.vol[i]; p[7] = d.deq[i];
        p[8] = d.q[i].w; p[9] = d.q[i].x; p[10] = d.q[i].y; p[11] = d.q[i].z;
        p[12] = d.shape[i]; p[13] = d.type[i];
      }
    }
    MPI_Allreduce(in.data(), inSum.data(), static_cast<int>(in.size()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
    std::fill(out.begin(), out.end(), 0.0);
    if (rank == 1) {
      for (long i = 0; i < n; ++i) {
        const double* p = &inSum[static_cast<std::size_t>(kIn) * i];
        const double s = p[0] + p[5] + p[6] * p[7] + p[8] + p[12] + p[13];
        out[static_cast<std::size_t>(kOut) * i + 2] = 1e-9 * s;
        sum += s;
      }
    }
    MPI_Allreduce(out.data(), outSum.data(), static_cast<int>(out.size()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
    if (rank == 0) {
      for (long i = 0; i < n; ++i) {
        const double* F = &outSum[static_cast<std::size_t>(kOut) * i];
        d.f[i].x += F[0];
        d.f[i].y += F[1];
        d.f[i].z += F[2];
      }
    }
    return seconds(t0, Clock::now());
  };
  double first = 0;
  for (int w = 0; w < 3; ++w) first = exchange();
  int reps = repetitions(first);
  MPI_Bcast(&reps, 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (int r = 0; r < reps; ++r) times.push_back(exchange());
  checksum += rank == 0 ? d.f[n / 2].z : sum * 1e-30;
  return summarise(times);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size != 2) {
    if (rank == 0) std::fprintf(stderr, "idem_exchange_bench: run with mpirun -np 2 (got %d ranks)\n", size);
    MPI_Finalize();
    return 2;
  }
  std::string csv;
  std::vector<long> sizes;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
      csv = argv[++i];
    } else {
      sizes.push_back(std::atol(argv[i]));
    }
  }
  if (sizes.empty()) sizes = {1000, 10000, 100000, 1000000};
  const std::size_t bpp = ex::FieldSet::paper().bytesPerParticle();
  FILE* out = nullptr;
  if (rank == 0 && !csv.empty()) {
    out = std::fopen(csv.c_str(), "w");
    if (!out) {
      std::perror(csv.c_str());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    std::fprintf(out, "particles,bytes,shm_median_s,shm_min_s,memcpy_median_s,memcpy_min_s,"
                      "allreduce_median_s,allreduce_min_s,shm_over_memcpy,allreduce_over_shm,"
                      "handoff_median_s,handoff_min_s,shm_over_handoff\n");
  }
  if (rank == 0)
    std::printf("%10s %12s %12s %12s %12s %14s %10s %11s %10s\n", "particles", "bytes",
                "shm [us]", "memcpy [us]", "handoff [us]", "allreduce [us]", "shm/memcpy",
                "shm/handoff", "allred/shm");
  // Bytes each way of the paper's set: the force comes back, everything else goes to CFD.
  const std::size_t bppBack = ex::traits(ex::Field::FluidForce).elementBytes;
  double checksum = 0;
  for (long n : sizes) {
    const Stats shm = benchShm(n, rank, checksum);
    Stats mem;
    if (rank == 0) mem = benchMemcpy(bpp * n, checksum);
    MPI_Barrier(MPI_COMM_WORLD);
    const Stats hand = benchHandoff(n, rank, (bpp - bppBack) * n, bppBack * n, checksum);
    const Stats red = benchAllreduce(n, rank, checksum);
    if (rank == 0) {
      std::printf("%10ld %12zu %12.2f %12.2f %12.2f %14.2f %10.2f %11.2f %10.2f\n", n, bpp * n,
                  1e6 * shm.median, 1e6 * mem.median, 1e6 * hand.median, 1e6 * red.median,
                  shm.median / mem.median, shm.median / hand.median, red.median / shm.median);
      std::fflush(stdout);
      if (out)
        std::fprintf(out, "%ld,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4f,%.4f,%.9g,%.9g,%.4f\n", n,
                     bpp * n, shm.median, shm.minimum, mem.median, mem.minimum, red.median,
                     red.minimum, shm.median / mem.median, red.median / shm.median, hand.median,
                     hand.minimum, shm.median / hand.median);
    }
  }
  if (out) std::fclose(out);
  if (rank == 0) std::printf("(checksum %g)\n", checksum);
  MPI_Finalize();
  return 0;
}
