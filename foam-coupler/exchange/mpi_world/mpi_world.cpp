// The split MPI world of an MPMD coupled run (idem/exchange/mpi_world.h): the state, the
// interposed MPI_Init/MPI_Init_thread/MPI_Finalize, and the calls of libPstream that name
// MPI_COMM_WORLD passed on with this program's communicator.
#include "idem/exchange/mpi_world.h"

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace idem::exchange::mpiworld {

namespace {

struct State {
  bool coupled = false;
  MPI_Comm app = MPI_COMM_WORLD;
  MPI_Comm peer = MPI_COMM_NULL;
  int appNumber = 0;
  Coupling coupling = Coupling::None;
  std::function<void()> beforeFinalize;
};

State& state() {
  static State s;
  return s;
}

// Any tag of the world communicator works: the inter-communicator is made once, before anything
// else talks over MPI_COMM_WORLD.
constexpr int kIntercommTag = 4711;

void splitWorld() {
  State& s = state();
  int* number = nullptr;
  int flag = 0;
  PMPI_Comm_get_attr(MPI_COMM_WORLD, MPI_APPNUM, &number, &flag);
  const int mine = flag != 0 ? *number : 0;
  int worldRank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &worldRank);
  // the lowest world rank of each application: the leaders of the inter-communicator
  int leaders[2] = {INT_MAX, INT_MAX}, lowest[2] = {0, 0};
  int apps = 0;
  if (mine < 2) leaders[mine] = worldRank;
  PMPI_Allreduce(&mine, &apps, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  PMPI_Allreduce(leaders, lowest, 2, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (apps + 1 != 2) return;  // one program (or more than two): nothing to split
  PMPI_Comm_split(MPI_COMM_WORLD, mine, worldRank, &s.app);
  PMPI_Intercomm_create(s.app, 0, MPI_COMM_WORLD, lowest[1 - mine], kIntercommTag, &s.peer);
  s.appNumber = mine;
  s.coupled = true;
}

MPI_Comm own(MPI_Comm comm) { return comm == MPI_COMM_WORLD ? state().app : comm; }

void flushAll() {
  std::fflush(stdout);
  std::fflush(stderr);
}

void exitHandler(int status, void*) {
  int finalized = 0;
  PMPI_Finalized(&finalized);
  if (finalized) return;
  if (status != 0) {
    flushAll();
    PMPI_Abort(MPI_COMM_WORLD, status);
  }
  MPI_Finalize();
}

}  // namespace

bool coupled() { return state().coupled; }
MPI_Comm appComm() { return state().app; }
MPI_Comm peerComm() { return state().peer; }
int appNumber() { return state().appNumber; }

void initialiseIfLaunched(bool parallel) {
  int initialised = 0;
  PMPI_Initialized(&initialised);
  if (parallel || initialised || std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  on_exit(exitHandler, nullptr);
}

void setCoupling(Coupling value) { state().coupling = value; }
Coupling coupling() { return state().coupling; }
void setBeforeFinalize(std::function<void()> hook) { state().beforeFinalize = std::move(hook); }

}  // namespace idem::exchange::mpiworld

namespace mw = idem::exchange::mpiworld;

extern "C" void idem_mpi_world_initialise_if_launched(int parallel) {
  mw::initialiseIfLaunched(parallel != 0);
}

// --- interposed MPI calls (ELF interposition: the executable's libraries come before libmpi) ---
extern "C" {

int MPI_Init(int* argc, char*** argv) {
  const int rc = PMPI_Init(argc, argv);
  if (rc == MPI_SUCCESS) mw::splitWorld();
  return rc;
}

int MPI_Init_thread(int* argc, char*** argv, int required, int* provided) {
  const int rc = PMPI_Init_thread(argc, argv, required, provided);
  if (rc == MPI_SUCCESS) mw::splitWorld();
  return rc;
}

int MPI_Finalize(void) {
  mw::State& s = mw::state();
  if (s.coupled) {
    if (auto hook = std::exchange(s.beforeFinalize, nullptr)) hook();
    if (s.coupling != mw::Coupling::Finished) {
      // the peer is waiting for us or gone: finalizing would wait for it (the job's fence)
      std::fprintf(stderr, "[idem] the coupling did not end cleanly: aborting the MPI job\n");
      mw::flushAll();
      PMPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  return PMPI_Finalize();
}

// What libPstream (OpenFOAM v1912) calls with MPI_COMM_WORLD.
int MPI_Comm_size(MPI_Comm comm, int* size) { return PMPI_Comm_size(mw::own(comm), size); }
int MPI_Comm_rank(MPI_Comm comm, int* rank) { return PMPI_Comm_rank(mw::own(comm), rank); }
int MPI_Comm_group(MPI_Comm comm, MPI_Group* group) {
  return PMPI_Comm_group(mw::own(comm), group);
}
int MPI_Comm_create(MPI_Comm comm, MPI_Group group, MPI_Comm* created) {
  return PMPI_Comm_create(mw::own(comm), group, created);
}
int MPI_Allreduce(const void* send, void* recv, int count, MPI_Datatype type, MPI_Op op,
                  MPI_Comm comm) {
  return PMPI_Allreduce(send, recv, count, type, op, mw::own(comm));
}
int MPI_Alltoall(const void* send, int sendCount, MPI_Datatype sendType, void* recv, int recvCount,
                 MPI_Datatype recvType, MPI_Comm comm) {
  return PMPI_Alltoall(send, sendCount, sendType, recv, recvCount, recvType, mw::own(comm));
}
int MPI_Alltoallv(const void* send, const int sendCounts[], const int sendOffsets[],
                  MPI_Datatype sendType, void* recv, const int recvCounts[],
                  const int recvOffsets[], MPI_Datatype recvType, MPI_Comm comm) {
  return PMPI_Alltoallv(send, sendCounts, sendOffsets, sendType, recv, recvCounts, recvOffsets,
                        recvType, mw::own(comm));
}
int MPI_Gatherv(const void* send, int sendCount, MPI_Datatype sendType, void* recv,
                const int recvCounts[], const int offsets[], MPI_Datatype recvType, int root,
                MPI_Comm comm) {
  return PMPI_Gatherv(send, sendCount, sendType, recv, recvCounts, offsets, recvType, root,
                      mw::own(comm));
}
int MPI_Scatterv(const void* send, const int sendCounts[], const int offsets[],
                 MPI_Datatype sendType, void* recv, int recvCount, MPI_Datatype recvType, int root,
                 MPI_Comm comm) {
  return PMPI_Scatterv(send, sendCounts, offsets, sendType, recv, recvCount, recvType, root,
                       mw::own(comm));
}
int MPI_Send(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm) {
  return PMPI_Send(buf, count, type, dest, tag, mw::own(comm));
}
int MPI_Bsend(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm) {
  return PMPI_Bsend(buf, count, type, dest, tag, mw::own(comm));
}
int MPI_Isend(const void* buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm,
              MPI_Request* request) {
  return PMPI_Isend(buf, count, type, dest, tag, mw::own(comm), request);
}
int MPI_Recv(void* buf, int count, MPI_Datatype type, int source, int tag, MPI_Comm comm,
             MPI_Status* status) {
  return PMPI_Recv(buf, count, type, source, tag, mw::own(comm), status);
}
int MPI_Irecv(void* buf, int count, MPI_Datatype type, int source, int tag, MPI_Comm comm,
              MPI_Request* request) {
  return PMPI_Irecv(buf, count, type, source, tag, mw::own(comm), request);
}
int MPI_Probe(int source, int tag, MPI_Comm comm, MPI_Status* status) {
  return PMPI_Probe(source, tag, mw::own(comm), status);
}

}  // extern "C"
