// The MPI world of a coupled run launched as one MPMD job,
//
//   mpirun -np A liggghts-idem ... : -np B idemFoam [-parallel]
//
// split into the two programs. Library idem_mpi_world (a shared library, so that both the
// executable and the coupling code see one state) interposes MPI_Init and MPI_Init_thread: right
// after the real initialisation, when the job has two application contexts (MPI_APPNUM 0 and 1),
// it splits MPI_COMM_WORLD by application into appComm() and joins the two by an
// inter-communicator, peerComm(). Every program of the job must link it (both of iDEM's do).
//
// A program that cannot be given a communicator (OpenFOAM v1912's Pstream uses MPI_COMM_WORLD)
// still sees only its own ranks: the library also interposes the MPI calls that libPstream makes
// (nm -D libPstream.so) and passes appComm() where they name MPI_COMM_WORLD. LIGGGHTS is given
// appComm() by liggghts-idem's main. Outside such a job nothing changes (appComm() is
// MPI_COMM_WORLD, peerComm() MPI_COMM_NULL).
//
// The end of the job. Open MPI's MPI_Finalize waits for every process of the job, so a program
// that stops because of its peer must not finalize: the interposed MPI_Finalize aborts the job
// (MPI_Abort) unless the coupling ended cleanly (couplingFinished()) or never started.
#pragma once

#include <mpi.h>

#include <functional>

// (C++14: idemFoam's main includes it)
namespace idem {
namespace exchange {
namespace mpiworld {

/// True in an MPMD job of two applications (after MPI_Init).
bool coupled();
/// This program's ranks (MPI_COMM_WORLD outside a coupled job).
MPI_Comm appComm();
/// The inter-communicator to the other program (MPI_COMM_NULL outside a coupled job).
MPI_Comm peerComm();
/// MPI_APPNUM of this program (0 = the first command of the mpirun line).
int appNumber();

/// Initialises MPI (and splits the world) if the process was started by mpirun and nobody did
/// yet, for a program whose framework initialises MPI only when it runs in parallel
/// (idemFoam without -parallel: `parallel` false; with it nothing is done). A process that
/// initialised MPI here finalizes it at exit (aborts the job if it exits with a non-zero status).
void initialiseIfLaunched(bool parallel);

/// What the coupling of this process has come to; MPI_Finalize aborts the job unless Finished.
enum class Coupling { None, Open, Finished, Failed };
void setCoupling(Coupling state);
Coupling coupling();

/// Called by MPI_Finalize before it finalizes (once): the transport's drain of what the peer
/// still sends until it finishes too.
void setBeforeFinalize(std::function<void()> hook);

}  // namespace mpiworld
}  // namespace exchange
}  // namespace idem

/// initialiseIfLaunched(parallel != 0), for a caller where the namespace idem is ambiguous
/// (idemFoam's main, with `using namespace Foam` and Foam::idem).
extern "C" void idem_mpi_world_initialise_if_launched(int parallel);
