#pragma once
// A uniform grid over the arena so that every query touches only the cells
// near the asker: the cost per robot does not grow with the arena or the
// plant count.
//
// - Walls are static: each cell keeps (CSR arrays) the segments and boxes
//   within `wall_margin` of it, so one cell's list answers every collision,
//   ray and placement query made from a point inside it.
// - Robots and plants sit in intrusive doubly linked lists per cell, moved
//   in O(1) when they change cell (no per-tick rebuild).
// - Per row, a bitmask of the cells that hold a plant: the smell sensor's
//   wide search skips empty cells a word (64 cells) at a time.
//
// List order depends on history, so nothing observable may depend on it:
// queries take minima, and the eat phase sorts what it eats.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "world_server/geometry.h"

namespace swarm::world::detail {

struct CellRange {
  int cx0, cx1, cy0, cy1;  // inclusive
};

class Grid {
 public:
  void build(const ArenaDef& arena, double cell, const std::vector<geom::Seg>& segs,
             double wall_margin, int robot_count, int plant_count);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double cell_size() const { return cell_; }

  int col_of(double x) const { return clamp_index(x * inv_cell_, cols_); }
  int row_of(double y) const { return clamp_index(y * inv_cell_, rows_); }
  int cell_of(Vec2 p) const { return row_of(p.y) * cols_ + col_of(p.x); }
  // Cells overlapping the square of half side r around p.
  CellRange range(Vec2 p, double r) const {
    return {col_of(p.x - r), col_of(p.x + r), row_of(p.y - r), row_of(p.y + r)};
  }

  std::span<const int32_t> segs_near(int cell) const {
    return {seg_ids_.data() + seg_start_[cell], seg_ids_.data() + seg_start_[cell + 1]};
  }
  std::span<const int32_t> boxes_near(int cell) const {
    return {box_ids_.data() + box_start_[cell], box_ids_.data() + box_start_[cell + 1]};
  }

  // Robots. -1 ends a list.
  int32_t robot_head(int cell) const { return robot_head_[cell]; }
  int32_t robot_next(int i) const { return robot_next_[i]; }
  void robot_place(int i, int cell);  // insert, or move if already placed
  void clear_robots(int robot_count);

  // Calls f(cell) for each cell of cr that holds a robot (resp. a plant),
  // found a word of the per-row bitmask at a time.
  template <typename F>
  void for_robot_cells(const CellRange& cr, F&& f) const {
    for_flagged(robot_mask_, cr, f);
  }
  template <typename F>
  void for_plant_cells(const CellRange& cr, F&& f) const {
    for_flagged(plant_mask_, cr, f);
  }

  // Plants. -1 ends a list.
  int32_t plant_head(int cell) const { return plant_head_[cell]; }
  int32_t plant_next(int i) const { return plant_next_[i]; }
  void plant_place(int i, int cell);
  void clear_plants(int plant_count);
  // Bit c%64 of word c/64 is set iff cell (c, row) holds a plant.
  const uint64_t* plant_row_mask(int row) const { return plant_mask_.data() + row * words_per_row_; }
  int words_per_row() const { return words_per_row_; }

 private:
  // Index of the cell holding coordinate v*inv_cell, clamped to [0, n-1];
  // NaN gives 0. Branch-free (maxsd/minsd, then truncate): every query
  // computes four of these, and the branches were 5% of the swarm's
  // instructions. Same values as truncating first and clamping after.
  static int clamp_index(double v, int n) {
    const double c = std::min(std::max(0.0, v), static_cast<double>(n - 1));
    return static_cast<int>(c);
  }
  static void list_remove(int i, int32_t cell, std::vector<int32_t>& head,
                          std::vector<int32_t>& next, std::vector<int32_t>& prev);
  static void list_push(int i, int32_t cell, std::vector<int32_t>& head,
                        std::vector<int32_t>& next, std::vector<int32_t>& prev);
  static void set_mask_bit(std::vector<uint64_t>& mask, int cell, int cols, int words_per_row, bool on);
  template <typename F>
  void for_flagged(const std::vector<uint64_t>& mask, const CellRange& cr, F& f) const {
    const int wlo = cr.cx0 >> 6, whi = cr.cx1 >> 6;
    const uint64_t lo = ~uint64_t{0} << (cr.cx0 & 63);
    const uint64_t hi = (cr.cx1 & 63) == 63 ? ~uint64_t{0} : (uint64_t{1} << ((cr.cx1 & 63) + 1)) - 1;
    if (words_per_row_ == 1) {
      // Arenas up to 64 cells wide (the default is 32): one word a row, one
      // column mask for the whole query, no word loop. Same cells, same order.
      const uint64_t cols = lo & hi;
      for (int cy = cr.cy0; cy <= cr.cy1; ++cy) {
        uint64_t m = mask[cy] & cols;
        const int base = cy * cols_;
        while (m) {
          f(base + std::countr_zero(m));
          m &= m - 1;
        }
      }
      return;
    }
    for (int cy = cr.cy0; cy <= cr.cy1; ++cy) {
      const uint64_t* row = mask.data() + cy * words_per_row_;
      for (int w = wlo; w <= whi; ++w) {
        uint64_t m = row[w];
        if (w == wlo) m &= lo;
        if (w == whi) m &= hi;
        while (m) {
          f(cy * cols_ + w * 64 + std::countr_zero(m));
          m &= m - 1;
        }
      }
    }
  }

  int cols_ = 0, rows_ = 0;
  double cell_ = 1.0, inv_cell_ = 1.0;
  std::vector<int32_t> seg_start_, seg_ids_, box_start_, box_ids_;
  std::vector<int32_t> robot_head_, robot_next_, robot_prev_, robot_cell_, robot_count_;
  std::vector<uint64_t> robot_mask_;
  std::vector<int32_t> plant_head_, plant_next_, plant_prev_, plant_cell_, plant_count_;
  int words_per_row_ = 1;
  std::vector<uint64_t> plant_mask_;
};

}  // namespace swarm::world::detail
