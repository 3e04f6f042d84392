// Versions of the third-party libraries the physics layer is built with (written into results
// headers), and a self-check that each one is linked and answers a known question correctly
// in double precision (catches a float Bullet, or FCL/Eigen built with a different layout).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dodge {

// ("eigen", "3.4.0"), ("bullet", "3.24 double"), ... in a fixed order.
std::vector<std::pair<std::string, std::string>> PhysicsLibraryVersions();

struct LibraryCheck {
  std::string library;
  bool ok = false;
  std::string detail;  // what was asked and what came back
};
std::vector<LibraryCheck> CheckPhysicsLibraries();

}  // namespace dodge
