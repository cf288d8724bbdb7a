#include "outline_prism.hpp"

#include <map>
#include <utility>

namespace mps::geometry {

TriangleSoup outline_prism(const TriangleSoup& outline, double half_height) {
  const std::size_t n = outline.points.size();
  TriangleSoup prism;
  for (const auto& p : outline.points) prism.points.emplace_back(p.x(), p.y(), -half_height);
  for (const auto& p : outline.points) prism.points.emplace_back(p.x(), p.y(), half_height);
  // Edges used by one triangle only are the outline's boundary: each becomes a side quad.
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (const auto& f : outline.faces) {
    prism.faces.push_back({f[2], f[1], f[0]});
    prism.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = f[k], b = f[(k + 1) % f.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& f : outline.faces) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = f[k], b = f[(k + 1) % f.size()];
      if (uses[{std::min(a, b), std::max(a, b)}] == 1) prism.faces.push_back({a, b, b + n, a + n});
    }
  }
  return prism;
}

}  // namespace mps::geometry
