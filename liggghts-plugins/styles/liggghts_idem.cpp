// liggghts-idem: Debian's LIGGGHTS 3.8 with iDEM's styles registered.
//
// The command line is LIGGGHTS's own (-in, -var, -log, -echo, -screen, -partition, ...): main()
// is LIGGGHTS's main. Registration hooks LAMMPS::post_create(), which LIGGGHTS calls through the
// PLT right after it (re)creates Force and Modify -- in the LAMMPS constructor and in `clear`.
// This executable defines that symbol, so the dynamic linker binds the library's calls to it
// (ELF symbol interposition); it runs the library's own post_create() and then registers.
#include <dlfcn.h>
#include <mpi.h>
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"
#include "style_registry.h"
#include "universe.h"
#ifdef IDEM_MPI_WORLD
#include "idem/exchange/mpi_world.h"
#endif

using namespace LAMMPS_NS;

namespace {
bool bannerPrinted = false;

void printBanner(LAMMPS* lmp) {
  if (bannerPrinted || lmp->universe->me != 0) return;
  bannerPrinted = true;
  std::string line = std::string("iDEM ") + idem::liggghts::version() + " styles:";
  for (const auto& name : idem::liggghts::registeredStyleNames()) line += " " + name + ",";
  line.back() = '\n';
  if (lmp->universe->uscreen) fputs(line.c_str(), lmp->universe->uscreen);
  if (lmp->universe->ulogfile) fputs(line.c_str(), lmp->universe->ulogfile);
}
}  // namespace

// Interposes LIGGGHTS's LAMMPS::post_create() (see the file comment).
void LAMMPS::post_create() {
  using PostCreate = void (*)(LAMMPS*);
  static PostCreate original = reinterpret_cast<PostCreate>(
      dlsym(RTLD_NEXT, "_ZN9LAMMPS_NS6LAMMPS11post_createEv"));
  if (!original) {
    fprintf(stderr, "liggghts-idem: cannot find LAMMPS::post_create in libliggghts: %s\n",
            dlerror());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  original(this);
  idem::liggghts::registerStyles(this);
}

int main(int argc, char** argv) {
  // Same signal set-up as LIGGGHTS's main.cpp.
  struct sigaction intAction;
  struct sigaction usr1Action;
  memset(&intAction, 0, sizeof(intAction));
  memset(&usr1Action, 0, sizeof(usr1Action));
  intAction.sa_handler = SignalHandler::int_handler;
  sigaction(SIGINT, &intAction, nullptr);
  sigaction(SIGTERM, &intAction, nullptr);
  usr1Action.sa_handler = SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1Action, nullptr);

  // Line-buffered screen: an error followed by MPI_Abort must not lose the message when the
  // screen is a file or a pipe (stock LIGGGHTS loses it).
  setvbuf(stdout, nullptr, _IOLBF, 0);

  MPI_Init(&argc, &argv);
#ifdef IDEM_MPI_WORLD
  // in an MPMD coupled job (transport mpi) LIGGGHTS gets the DEM program's ranks only
  LAMMPS* lammps = new LAMMPS(argc, argv, idem::exchange::mpiworld::appComm());
#else
  LAMMPS* lammps = new LAMMPS(argc, argv, MPI_COMM_WORLD);
#endif
  printBanner(lammps);
  lammps->input->file();
  delete lammps;
  MPI_Finalize();
  return 0;
}
