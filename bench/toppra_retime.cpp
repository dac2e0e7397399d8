// sketchmimic_toppra_retime: the work of `sketchmimic retime` (URDF and limits
// parsed, a joint path read, a time-optimal timing, a file written, exit) done
// by the tests' independent TOPP-RA (bench/reference/toppra_reference.hpp:
// reachability analysis on a uniform grid, limits at the grid points only).
// scripts/retime-vs-toppra times the two processes side by side. Upstream
// TOPP-RA's C++ library is not packaged in Debian; this is our own
// implementation of its method, sharing no code with src/timing/.
//
//   sketchmimic_toppra_retime ROBOT.urdf PATH.json GRID_POINTS OUT.csv
#include <cstdio>
#include <fstream>
#include <string>

#include "io/path_io.hpp"
#include "io/robot_loader.hpp"
#include "reference/toppra_reference.hpp"

int main(int argc, char** argv) {
  using namespace sketchmimic;
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s ROBOT.urdf PATH.json GRID_POINTS OUT.csv\n", argv[0]);
    return 2;
  }
  auto model = LoadRobot(argv[1]);
  if (!model.ok()) {
    std::fprintf(stderr, "%s\n", model.status().message().c_str());
    return 1;
  }
  auto path = ReadPathJson(argv[2], **model, (*model)->NeutralConfiguration());
  if (!path.ok()) {
    std::fprintf(stderr, "%s\n", path.status().message().c_str());
    return 1;
  }
  const int grid = std::stoi(argv[3]);
  const testing::ToppraResult r = testing::ToppraTimeOptimal(**model, *path, grid, /*torque=*/true);
  if (!r.feasible) {
    std::fprintf(stderr, "no feasible timing\n");
    return 1;
  }
  std::ofstream out(argv[4]);
  out << "s,sd2\n";
  for (size_t i = 0; i < r.x.size(); ++i) out << static_cast<double>(i) / (r.x.size() - 1) << "," << r.x[i] << "\n";
  std::printf("duration %.6f s\n", r.duration);
  return out ? 0 : 1;
}
