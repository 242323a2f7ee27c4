#include "world_server/grid.h"

#include <algorithm>
#include <cmath>

namespace swarm::world::detail {

namespace {

// True if the segment comes within `margin` of the cell [x0,x1]x[y0,y1] --
// or a little farther: we clip against the cell grown by margin on each side
// (a superset of the rounded grown cell). Extra entries cost a little time;
// a missing one would break a query, so we err on the side of more.
bool seg_near_cell(const geom::Seg& s, double x0, double y0, double x1, double y1, double margin) {
  const double gx0 = x0 - margin, gy0 = y0 - margin, gx1 = x1 + margin, gy1 = y1 + margin;
  // Liang-Barsky clip of the segment against the grown rectangle.
  double t0 = 0.0, t1 = 1.0;
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.a.x - gx0, gx1 - s.a.x, s.a.y - gy0, gy1 - s.a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double r = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, r);
      } else {
        t1 = std::min(t1, r);
      }
      if (t0 > t1) return false;
    }
  }
  return true;
}

}  // namespace

void Grid::build(const ArenaDef& arena, double cell, const std::vector<geom::Seg>& segs,
                 double wall_margin, int robot_count, int plant_count) {
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  cols_ = std::max(1, static_cast<int>(std::ceil(arena.width / cell)));
  rows_ = std::max(1, static_cast<int>(std::ceil(arena.height / cell)));
  const int n = cols_ * rows_;
  seg_start_.assign(n + 1, 0);
  box_start_.assign(n + 1, 0);
  seg_ids_.clear();
  box_ids_.clear();
  for (int cy = 0; cy < rows_; ++cy) {
    for (int cx = 0; cx < cols_; ++cx) {
      const int c = cy * cols_ + cx;
      const double x0 = cx * cell, y0 = cy * cell, x1 = x0 + cell, y1 = y0 + cell;
      for (size_t k = 0; k < segs.size(); ++k) {
        if (seg_near_cell(segs[k], x0, y0, x1, y1, wall_margin)) {
          seg_ids_.push_back(static_cast<int32_t>(k));
        }
      }
      seg_start_[c + 1] = static_cast<int32_t>(seg_ids_.size());
      for (size_t k = 0; k < arena.boxes.size(); ++k) {
        const Box& b = arena.boxes[k];
        if (b.x0 <= x1 + wall_margin && b.x1 >= x0 - wall_margin && b.y0 <= y1 + wall_margin &&
            b.y1 >= y0 - wall_margin) {
          box_ids_.push_back(static_cast<int32_t>(k));
        }
      }
      box_start_[c + 1] = static_cast<int32_t>(box_ids_.size());
    }
  }
  words_per_row_ = (cols_ + 63) / 64;
  clear_robots(robot_count);
  clear_plants(plant_count);
}

void Grid::list_remove(int i, int32_t cell, std::vector<int32_t>& head, std::vector<int32_t>& next,
                       std::vector<int32_t>& prev) {
  if (prev[i] >= 0) {
    next[prev[i]] = next[i];
  } else {
    head[cell] = next[i];
  }
  if (next[i] >= 0) prev[next[i]] = prev[i];
  next[i] = prev[i] = -1;
}

void Grid::list_push(int i, int32_t cell, std::vector<int32_t>& head, std::vector<int32_t>& next,
                     std::vector<int32_t>& prev) {
  prev[i] = -1;
  next[i] = head[cell];
  if (head[cell] >= 0) prev[head[cell]] = i;
  head[cell] = i;
}

void Grid::clear_robots(int robot_count) {
  robot_head_.assign(cols_ * rows_, -1);
  robot_count_.assign(cols_ * rows_, 0);
  robot_mask_.assign(static_cast<size_t>(rows_) * words_per_row_, 0);
  robot_next_.assign(robot_count, -1);
  robot_prev_.assign(robot_count, -1);
  robot_cell_.assign(robot_count, -1);
}

void Grid::robot_place(int i, int cell) {
  const int32_t old = robot_cell_[i];
  if (old == cell) return;
  if (old >= 0) {
    list_remove(i, old, robot_head_, robot_next_, robot_prev_);
    if (--robot_count_[old] == 0) set_mask_bit(robot_mask_, old, cols_, words_per_row_, false);
  }
  list_push(i, cell, robot_head_, robot_next_, robot_prev_);
  if (robot_count_[cell]++ == 0) set_mask_bit(robot_mask_, cell, cols_, words_per_row_, true);
  robot_cell_[i] = cell;
}

void Grid::clear_plants(int plant_count) {
  plant_head_.assign(cols_ * rows_, -1);
  plant_count_.assign(cols_ * rows_, 0);
  plant_next_.assign(plant_count, -1);
  plant_prev_.assign(plant_count, -1);
  plant_cell_.assign(plant_count, -1);
  plant_mask_.assign(static_cast<size_t>(rows_) * words_per_row_, 0);
}

void Grid::set_mask_bit(std::vector<uint64_t>& mask, int cell, int cols, int words_per_row, bool on) {
  const int row = cell / cols, col = cell % cols;
  uint64_t& w = mask[row * words_per_row + col / 64];
  const uint64_t bit = uint64_t{1} << (col % 64);
  w = on ? (w | bit) : (w & ~bit);
}

void Grid::plant_place(int i, int cell) {
  const int32_t old = plant_cell_[i];
  if (old == cell) return;
  if (old >= 0) {
    list_remove(i, old, plant_head_, plant_next_, plant_prev_);
    if (--plant_count_[old] == 0) set_mask_bit(plant_mask_, old, cols_, words_per_row_, false);
  }
  list_push(i, cell, plant_head_, plant_next_, plant_prev_);
  if (plant_count_[cell]++ == 0) set_mask_bit(plant_mask_, cell, cols_, words_per_row_, true);
  plant_cell_[i] = cell;
}

}  // namespace swarm::world::detail
