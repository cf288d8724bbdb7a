#include "mesh_file_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <vector>

#include "model/errors.hpp"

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

// What CGAL's PLY reader (CGAL/IO/PLY.h) does with a header and must not be given: it takes
// line 2 as the format whatever its first word, reads "vertex"/"vertices" and "face"/"faces"
// elements, and asserts (a crash in a release build) when a vertex lacks a float or double
// x, y or z, or a halfedge an unsigned source or target; it trusts a list's count.
bool is_vertex(const std::string& element) { return element == "vertex" || element == "vertices"; }
bool is_face(const std::string& element) { return element == "face" || element == "faces"; }

// One element of a PLY header: its count and the type of each property it declares.
struct PlyElement {
  std::string name;
  double count = 0;
  int line = 0;
  std::map<std::string, std::string> property_types;
};

bool is_real_type(const std::string& type) {
  return type == "float" || type == "double" || type == "float32" || type == "float64";
}

void check_element_properties(const std::string& path, const PlyElement& e) {
  const std::string place = "line " + std::to_string(e.line);
  const auto require = [&](const char* name, bool (*type_ok)(const std::string&), const char* allowed) {
    const auto found = e.property_types.find(name);
    if (found == e.property_types.end()) {
      refuse(path, place, "element '" + e.name + "' has no property '" + name + "'");
    }
    if (!type_ok(found->second)) {
      refuse(path, place, "element '" + e.name + "' property '" + name + "' is of type '" + found->second + "' (" +
                              allowed + " are read)");
    }
  };
  if (is_vertex(e.name)) {
    for (const char* axis : {"x", "y", "z"}) require(axis, is_real_type, "float or double");
  }
  if (e.name == "halfedge") {
    const auto is_unsigned = [](const std::string& type) { return type == "uint" || type == "uint32"; };
    for (const char* end : {"source", "target"}) require(end, is_unsigned, "uint");
  }
}

// The bytes the body needs at least: a binary vertex has 3 floats, a face a count and 3 indices.
double least_body_bytes(const std::vector<PlyElement>& elements, bool binary) {
  double least = 0.0;
  for (const auto& e : elements) {
    if (is_vertex(e.name)) least += e.count * (binary ? 12.0 : 6.0);
    if (is_face(e.name)) least += e.count * (binary ? 13.0 : 8.0);
  }
  return least;
}

bool read_ply_format(const std::string& path, std::istringstream& words) {
  std::string keyword, format, version;
  words >> keyword >> format >> version;
  if (keyword != "format" || !words ||
      (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")) {
    refuse(path, "line 2", "must be 'format ascii|binary_little_endian|binary_big_endian VERSION'");
  }
  return format != "ascii";
}

void read_ply_element(const std::string& path, std::istringstream& words, int number, std::vector<PlyElement>& elements) {
  PlyElement e;
  e.line = number;
  words >> e.name >> e.count;
  const std::string place = "line " + std::to_string(number);
  if (!words || !(e.count >= 0.0)) refuse(path, place, "element '" + e.name + "' has no valid count");
  if (e.count > kMaxMeshElements) refuse(path, place, "element '" + e.name + "' announces more than 5e7 entries");
  elements.push_back(e);
}

void read_ply_property(const std::string& path, std::istringstream& words, int number, std::vector<PlyElement>& elements) {
  if (elements.empty()) refuse(path, "line " + std::to_string(number), "a property before any element");
  std::string type, name, count_type;
  words >> type;
  if (type == "list") words >> count_type >> type;  // a list's name follows its two types
  words >> name;
  // CGAL resizes a list to the count it reads before its entries: a signed or 32-bit count
  // would let one face ask for gigabytes (found by fuzzing), so a face has at most 65535 corners.
  if (!count_type.empty() && count_type != "uchar" && count_type != "uint8" && count_type != "ushort" &&
      count_type != "uint16") {
    refuse(path, "line " + std::to_string(number),
           "list '" + name + "' counts its entries in '" + count_type + "' (uchar or ushort are read)");
  }
  if (!count_type.empty()) type = "list";
  elements.back().property_types.emplace(name, type);  // CGAL reads the first of a repeated name
}

void check_ply(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) refuse(path, "line 1", "not a PLY file (it must start with 'ply')");
  bool binary = false;
  std::vector<PlyElement> elements;
  for (int number = 2; std::getline(in, line); ++number) {
    if (number > 10000) refuse(path, "header", "no end_header in its first 10000 lines");
    std::istringstream words(line);
    if (number == 2) {
      binary = read_ply_format(path, words);
      continue;
    }
    std::string word;
    words >> word;
    if (word == "element") read_ply_element(path, words, number, elements);
    if (word == "property") read_ply_property(path, words, number, elements);
    if (word != "end_header") continue;
    for (const auto& e : elements) check_element_properties(path, e);
    const std::uintmax_t body = size - static_cast<std::uintmax_t>(in.tellg());
    const double least = least_body_bytes(elements, binary);
    if (least > static_cast<double>(body)) {
      refuse(path, "header", "its element counts need at least " + std::to_string(static_cast<long long>(least)) +
                                 " bytes, the body has " + std::to_string(body) + " (truncated or a huge count)");
    }
    return;
  }
  refuse(path, "header", "truncated (no end_header)");
}

// What CGAL's OFF reader (CGAL/IO/OFF.h) trusts: it resizes to the header's vertex and face
// counts, and each face (one line) to the corner count that starts its line, before reading
// them (found by fuzzing: 9.6 and 16 GB). A vertex line has at least 6 bytes, a face line 2.
class OffCheck {
 public:
  OffCheck(const std::string& path, std::ifstream& in, std::uintmax_t size) : path_(path), in_(in), size_(size) {}

  void run() {
    read_header();
    for (double v = 0; v < counts_[0]; ++v) next_line();
    for (double f = 0; f < counts_[1] && next_line(); ++f) check_face_line();
  }

 private:
  // The next line that is neither blank nor a comment, its comment cut; false at the end. What
  // follows the header's last count on its line comes first: CGAL reads it as the body's first line.
  bool next_line() {
    while (!rest_of_header_line_.empty() || std::getline(in_, line_)) {
      if (rest_of_header_line_.empty()) {
        ++number_;
      } else {
        line_ = std::move(rest_of_header_line_);
        rest_of_header_line_.clear();
      }
      raw_line_ = line_;
      line_ = line_.substr(0, line_.find('#'));
      if (line_.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  }

  void read_header() {
    std::vector<std::string> tokens;
    while (tokens.size() < 4 && next_line()) {
      if (tokens.empty()) check_keyword_ends();
      std::istringstream words(line_);
      for (std::string w; tokens.size() < 4 && words >> w;) tokens.push_back(w);
      const auto end_of_counts = words.tellg();
      if (tokens.size() == 4 && end_of_counts >= 0) rest_of_header_line_ = line_.substr(end_of_counts);
    }
    const std::string& keyword = tokens.empty() ? std::string() : tokens[0];
    // Plain OFF only: CGAL reads the normals, texture coordinates and colour indices of the
    // NOFF, STOFF and COFF variants by position without checking the line has them (fuzzing).
    if (keyword != "OFF") refuse(path_, "line 1", "not a plain ASCII OFF file (it must start with OFF; COFF, NOFF, STOFF are not read)");
    if (tokens.size() < 4) refuse(path_, "header", "truncated (an OFF header gives vertex, face and edge counts)");
    const double least_bytes[] = {6.0, 2.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      std::istringstream number(tokens[k + 1]);
      if (!(number >> counts_[k]) || !number.eof() || counts_[k] < 0 || counts_[k] != std::floor(counts_[k])) {
        refuse(path_, "header", "count '" + tokens[k + 1] + "' is not a whole number >= 0");
      }
      if (counts_[k] > kMaxMeshElements) {  // CGAL doubles the edge count in an int
        refuse(path_, "header", "count '" + tokens[k + 1] + "' is more than 5e7");
      }
      if (counts_[k] * least_bytes[k] > static_cast<double>(size_)) {
        refuse(path_, "header", "announces " + tokens[k + 1] + (k == 0 ? " vertices" : " faces") + ", more than its " +
                                    std::to_string(size_) + " bytes can hold (truncated or a huge count)");
      }
    }
  }

  // CGAL reads the keyword's letters and drops the character after them unread: "OFF#3 1 0" gives
  // it 3 vertices and 1 face where a comment starts for this check (found by fuzzing).
  void check_keyword_ends() const {
    const std::size_t start = raw_line_.find_first_not_of(" \t\r");
    const std::size_t after = raw_line_.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789", start);
    if (after != std::string::npos && raw_line_.find_first_of(" \t\r", after) != after) {
      refuse(path_, "line " + std::to_string(number_), "the keyword must be followed by a space or the end of the line");
    }
  }

  void check_face_line() {
    std::istringstream words(line_);
    std::vector<double> entries;
    for (double d; words >> d;) entries.push_back(d);
    if (entries.empty()) refuse(path_, "line " + std::to_string(number_), "a face line without a corner count");
    const double corners = entries[0];
    if (!(corners >= 0.0) || corners + 1 > static_cast<double>(entries.size())) {
      std::ostringstream announced;
      announced << std::setprecision(15) << corners;
      refuse(path_, "line " + std::to_string(number_),
             "a face announces " + announced.str() + " corners but its line gives " +
                 std::to_string(entries.size() - 1) + " indices");
    }
    // CGAL casts each index to size_t before comparing it with the vertex count.
    for (std::size_t j = 1; j <= static_cast<std::size_t>(corners); ++j) {
      if (!(entries[j] >= 0.0 && entries[j] < counts_[0])) {
        std::ostringstream index;
        index << std::setprecision(15) << entries[j];
        refuse(path_, "line " + std::to_string(number_),
               "a face names vertex " + index.str() + " of " + std::to_string(static_cast<long long>(counts_[0])));
      }
    }
  }

  const std::string& path_;
  std::ifstream& in_;
  std::uintmax_t size_;
  std::string line_;
  std::string raw_line_;  // line_ before its comment was cut
  std::string rest_of_header_line_;
  int number_ = 0;
  double counts_[3] = {0, 0, 0};
};

}  // namespace

void check_mesh_file_header(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) refuse(path, "file", "cannot read its size (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  const std::string ext = lower_extension(path);
  if (ext == ".stl") check_stl(path, in, size);
  if (ext == ".ply") check_ply(path, in, size);
  if (ext == ".off") OffCheck(path, in, size).run();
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
