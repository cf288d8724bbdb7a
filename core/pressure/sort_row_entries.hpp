// The entries (column, value) of one matrix row, sorted by column, as a compressed sparse row
// keeps them. The neighbour search lists a particle's pairs by index within each class of radii
// (neighbour_search.hpp), and the rows are numbered in particle order: the entries are a few sorted
// runs (one per class, and the diagonal). These are merged pairwise, O(n log runs), where a sort is
// O(n log n) (on the 3D dam break's rows of about 125 entries, then 9 runs, the assembly was 15 %
// faster: commit ef4c80f's message).
// Any order comes out sorted: beyond kMaxRuns runs it is std::sort. Columns are distinct, so the
// result is the same whichever way it is sorted.
#pragma once
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace mps {

using RowEntry = std::pair<int, double>;

// `scratch`: the caller's buffer, reused from row to row (no allocation once it has grown).
inline void sort_row_entries(std::vector<RowEntry>& entries, std::vector<RowEntry>& scratch) {
  constexpr int kMaxRuns = 32;
  std::array<int, kMaxRuns + 1> start{};  // run r is [start[r], start[r + 1])
  const int n = static_cast<int>(entries.size());
  int runs = 1;
  for (int k = 1; k < n; ++k) {
    if (entries[k].first > entries[k - 1].first) continue;
    if (runs == kMaxRuns) {
      std::sort(entries.begin(), entries.end());
      return;
    }
    start[runs++] = k;
  }
  start[runs] = n;
  scratch.resize(entries.size());
  const auto by_column = [](const RowEntry& a, const RowEntry& b) { return a.first < b.first; };
  while (runs > 1) {  // each pass merges runs 2m and 2m + 1 into run m
    int merged = 0;
    for (int r = 0; r < runs; r += 2) {
      const auto first = entries.begin() + start[r], middle = entries.begin() + start[std::min(r + 1, runs)];
      const auto last = entries.begin() + start[std::min(r + 2, runs)];
      std::merge(first, middle, middle, last, scratch.begin() + start[r], by_column);
      start[merged++] = start[r];
    }
    start[merged] = n;
    runs = merged;
    entries.swap(scratch);
  }
}

}  // namespace mps
