// idem-segment: the exchange segment from the command line (docs/idem-run.md).
//   idem-segment name CASE_DIR   the segment name idemFoam derives for CASE_DIR
//   idem-segment status NAME     one line: exists, creator, alive, sides' states
//   idem-segment remove NAME     unlink it (exit 0 also if it did not exist)
#include <cstdio>
#include <cstring>
#include <string>

#include "idem/exchange/shared_memory_channel.h"

namespace ex = idem::exchange;

int main(int argc, char** argv) {
  const char* usage =
      "usage: idem-segment name CASE_DIR | status NAME | remove NAME\n"
      "  name    print the segment name idemFoam derives for the OpenFOAM case CASE_DIR\n"
      "  status  describe segment NAME (exit 1 if it does not exist)\n"
      "  remove  unlink segment NAME (exit 0 whether or not it existed)\n";
  if (argc != 3) {
    std::fputs(usage, stderr);
    return 2;
  }
  const std::string cmd = argv[1], arg = argv[2];
  try {
    if (cmd == "name") {
      // idemFoam uses the absolute case path: canonicalise like it does (realpath)
      char buf[4096];
      const char* path = realpath(arg.c_str(), buf);
      if (path == nullptr) {
        std::fprintf(stderr, "idem-segment: no such case directory: %s\n", arg.c_str());
        return 1;
      }
      std::printf("%s\n", ex::segmentNameFor(path).c_str());
      return 0;
    }
    if (cmd == "status") {
      const ex::SegmentStatus s = ex::inspectSegment(arg);
      std::printf("%s\n", s.description.c_str());
      return s.exists ? 0 : 1;
    }
    if (cmd == "remove") {
      const bool existed = ex::removeSegment(arg);
      std::printf("%s %s\n", arg.c_str(), existed ? "removed" : "did not exist");
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "idem-segment: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "idem-segment: unknown command '%s'\n%s", cmd.c_str(), usage);
  return 2;
}
