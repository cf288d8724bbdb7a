#include "mesh_file_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "errors.hpp"

namespace mps::geometry {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& place, const std::string& problem) {
  throw InputError(path + ": " + place + ": " + problem);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// A binary STL is an 80-byte header, a 32-bit triangle count and 50 bytes a triangle. A file
// that starts with "solid" and does not have a binary's size is ASCII, which CGAL parses itself.
void check_stl(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  char head[84] = {};
  in.read(head, sizeof(head));
  const bool ascii = in.gcount() >= 5 && std::strncmp(head, "solid", 5) == 0;
  if (in.gcount() < 84) {
    if (!ascii) refuse(path, "header", "truncated (a binary STL has at least 84 bytes, this file " + std::to_string(size) + ")");
    return;
  }
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);
  const std::uintmax_t expected = 84 + 50ull * count;
  if (expected == size || ascii) return;
  if (count > kMaxMeshElements) {
    refuse(path, "byte 80", "announces " + std::to_string(count) + " triangles (more than 5e7)");
  }
  refuse(path, "byte 80", "announces " + std::to_string(count) + " triangles, which need " + std::to_string(expected) +
                              " bytes; the file has " + std::to_string(size) + " (truncated or not an STL)");
}

// A vertex or face element of a PLY header and the count it announces.
struct PlyElement {
  std::string name;
  double count = 0;
};

void check_ply(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) refuse(path, "line 1", "not a PLY file (it must start with 'ply')");
  bool binary = false;
  std::string element;  // the element the properties belong to; CGAL takes it unchecked
  std::vector<PlyElement> elements;
  for (int number = 2; std::getline(in, line); ++number) {
    if (number > 10000) refuse(path, "header", "no end_header in its first 10000 lines");
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") {
      const std::uintmax_t body = size - static_cast<std::uintmax_t>(in.tellg());
      double least = 0.0;  // a binary vertex has at least 3 floats, a face a count and 3 indices
      for (const auto& e : elements) least += e.count * (e.name == "vertex" ? (binary ? 12.0 : 6.0) : (binary ? 13.0 : 8.0));
      if (least > static_cast<double>(body)) {
        refuse(path, "header", "its element counts need at least " + std::to_string(static_cast<long long>(least)) +
                                   " bytes, the body has " + std::to_string(body) + " (truncated or a huge count)");
      }
      return;
    }
    if (word == "format") {
      words >> word;
      binary = word != "ascii";
    } else if (word == "element") {
      PlyElement e;
      words >> e.name >> e.count;
      const std::string place = "line " + std::to_string(number);
      if (!words || !(e.count >= 0.0)) refuse(path, place, "element '" + e.name + "' has no valid count");
      if (e.count > kMaxMeshElements) refuse(path, place, "element '" + e.name + "' announces more than 5e7 entries");
      if (e.name == "vertex" || e.name == "face") elements.push_back(e);
      element = e.name;
    } else if (word == "property") {
      const std::string place = "line " + std::to_string(number);
      if (element.empty()) refuse(path, place, "a property before any element");
      // CGAL reads a vertex coordinate as float or double, whatever the header says.
      std::string type, name, count_type;
      words >> type;
      if (type == "list") words >> count_type >> type;  // a list's name follows its two types
      words >> name;
      if (!count_type.empty()) type = "list";
      const bool coordinate = element == "vertex" && (name == "x" || name == "y" || name == "z");
      if (coordinate && type != "float" && type != "double" && type != "float32" && type != "float64") {
        refuse(path, place, "vertex coordinate '" + name + "' is of type '" + type + "' (float or double are read)");
      }
    }
  }
  refuse(path, "header", "truncated (no end_header)");
}

}  // namespace

void check_mesh_file_header(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) refuse(path, "file", "cannot read its size (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  const std::string ext = lower_extension(path);
  if (ext == ".stl") check_stl(path, in, size);
  if (ext == ".ply") check_ply(path, in, size);
}

void check_triangle_soup(const TriangleSoup& soup, const std::string& path) {
  if (static_cast<double>(soup.points.size()) > kMaxMeshElements ||
      static_cast<double>(soup.faces.size()) > kMaxMeshElements) {
    refuse(path, "mesh", "more than 5e7 points or faces");
  }
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    if (!soup.points[i].allFinite()) refuse(path, "point " + std::to_string(i), "a coordinate is NaN or infinite");
  }
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    if (face.size() < 3) refuse(path, "face " + std::to_string(f), "has fewer than 3 corners");
    for (const std::size_t k : face) {
      if (k >= soup.points.size()) {
        refuse(path, "face " + std::to_string(f),
               "names point " + std::to_string(k) + " of " + std::to_string(soup.points.size()));
      }
    }
  }
}

}  // namespace mps::geometry
