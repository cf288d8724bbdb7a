#include "gmsh_session.hpp"

#include <gmsh.h>

namespace mps::geometry {

GmshSession::GmshSession() {
  static const bool opened = [] {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.AbortOnError", 2);  // throw, do not exit the process
    return true;
  }();
  (void)opened;
  gmsh::clear();
}

GmshSession::~GmshSession() {
  try {
    gmsh::clear();
  } catch (...) {
    // a destructor must not throw; the next session clears again
  }
}

std::string GmshSession::last_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? "gmsh could not read it" : error;
}

}  // namespace mps::geometry
