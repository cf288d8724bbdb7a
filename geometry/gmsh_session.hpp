// gmsh's API is one process-wide state: this opens it once (quiet, errors
// thrown), gives each user a fresh model and removes it afterwards.
#pragma once
#include <string>

namespace mps::geometry {

class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
  // gmsh's last error message (what an exception of its API meant).
  static std::string last_error();
};

}  // namespace mps::geometry
