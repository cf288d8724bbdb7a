// sort_row_entries (core/pressure/sort_row_entries.hpp) returns a row's entries in increasing column order,
// each (column, value) pair kept: for the runs the neighbour search gives (a few increasing runs),
// for one run, for a row in random order (more runs than it merges), and for an empty row.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "pressure/sort_row_entries.hpp"

namespace {

using Row = std::vector<mps::RowEntry>;

// The entries of `columns` with value 0.5 * column + 1, in the given order.
Row row_of(const std::vector<int>& columns) {
  Row row;
  for (const int c : columns) row.emplace_back(c, 0.5 * c + 1.0);
  return row;
}

void expect_sorted_to(Row row, const Row& expected) {
  Row scratch;
  mps::sort_row_entries(row, scratch);
  EXPECT_EQ(row, expected);
}

Row sorted(Row row) {
  std::sort(row.begin(), row.end());
  return row;
}

// A lattice numbered along x with 5 points a column (2D) or 5 x 5 (3D): the 3 (2D) or 9 (3D) rows of
// cells around a point each list their points along x.
Row lattice_row(int cell_rows) {
  std::vector<int> columns;
  for (int band = 0; band < cell_rows; ++band) {
    for (int x = 0; x < 9; ++x) columns.push_back(x * 25 + band);
  }
  return row_of(columns);
}

TEST(SortRowEntries, the_runs_of_a_2d_and_a_3d_lattice_are_merged) {
  for (const int cell_rows : {3, 9}) {
    const Row row = lattice_row(cell_rows);
    expect_sorted_to(row, sorted(row));
  }
}

TEST(SortRowEntries, a_sorted_row_stays_as_it_is) {
  std::vector<int> columns(40);
  std::iota(columns.begin(), columns.end(), 7);
  const Row row = row_of(columns);
  expect_sorted_to(row, row);
}

TEST(SortRowEntries, a_row_in_random_order_is_sorted) {
  std::vector<int> columns(125);
  std::iota(columns.begin(), columns.end(), 0);
  std::mt19937 random(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(columns.begin(), columns.end(), random);
    const Row row = row_of(columns);
    expect_sorted_to(row, sorted(row));
  }
}

TEST(SortRowEntries, an_empty_row_stays_empty) { expect_sorted_to(Row{}, Row{}); }

}  // namespace
