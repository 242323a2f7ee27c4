#pragma once
// The neural controller (paper §3.2, DESIGN.md §3): 11 sensors + bias ->
// 3 tanh hidden -> 2 tanh outputs, no output bias; 12*3 + 3*2 = 42 weights.
//
// Weight layout in the genome's x_1..x_42 (0-based gene index):
//   genes[h*12 + i], h = 0..2, i = 0..11: input i -> hidden h
//                    (i = 0..10 the sensors in body_types.h order, i = 11 the bias input 1)
//   genes[36 + o*3 + h], o = 0..1, h = 0..2: hidden h -> output o
// Wheels: left = max_speed*(o1+o2), right = max_speed*(o1-o2), each clamped to
// [-max_speed, max_speed]. The forward pass is float (Eigen fixed-size, with
// Eigen's rational tanh approximation, ~1e-7 from std::tanh: deterministic,
// plain arithmetic).

#include <vector>

#include <Eigen/Core>

#include "common/body_types.h"
#include "robot_node/robot_def.h"

namespace swarm::robot {

class Controller {
 public:
  explicit Controller(double max_speed = 2.0) : max_speed_(static_cast<float>(max_speed)) {}

  // REQUIRES: genes.size() >= kWeightCount.
  void set_weights(const std::vector<double>& genes);
  Motor act(const Sensors& sensors) const;

 private:
  // Padded to 4 rows (and w_out_ to 4 columns) with zeros so that each layer
  // is one SSE packet and Eigen's vectorised tanh applies; the padding rows
  // compute tanh(0) = 0 and meet zero weights, so they change nothing.
  static constexpr int kLanes = 4;
  Eigen::Matrix<float, kLanes, kInputs> w_in_ = Eigen::Matrix<float, kLanes, kInputs>::Zero();
  Eigen::Matrix<float, kLanes, kLanes> w_out_ = Eigen::Matrix<float, kLanes, kLanes>::Zero();
  float max_speed_;
};

}  // namespace swarm::robot
