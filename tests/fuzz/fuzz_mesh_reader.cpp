// libFuzzer target of the mesh readers (issue 8): the first byte picks the format (STL, OBJ,
// PLY, OFF), the rest is the file, read as geometry/ reads a shape of a 3D case (the CGAL
// readers behind the header and soup checks of mesh_file_check.hpp). InputError is the
// expected answer; anything else is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "model/errors.hpp"
#include "shape_file_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off"};
  // The readers take a path: one scratch file per process (libFuzzer runs inputs one by one).
  const std::string path = "/tmp/mps_fuzz_mesh_" + std::to_string(getpid()) + kExtensions[data[0] % 4];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    mps::geometry::read_shape_file(path, 0.1, 3);
  } catch (const mps::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
