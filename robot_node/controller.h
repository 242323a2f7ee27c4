#pragma once
// The neural controller (paper §3.2, docs/design.md, "The robot and the world"): 11 sensors + bias ->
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

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/body_types.h"
#include "robot_node/robot_def.h"

namespace swarm::robot {

class ControllerBatch;

class Controller {
 public:
  explicit Controller(double max_speed = 2.0);

  // REQUIRES: genes.size() >= kWeightCount.
  void set_weights(const std::vector<double>& genes);
  Motor act(const Sensors& sensors) const;

 private:
  friend class ControllerBatch;
  // Padded to 4 rows (and w_out_ to 4 columns) with zeros so that each layer
  // is one SSE packet and Eigen's vectorised tanh applies; the padding rows
  // compute tanh(0) = 0 and meet zero weights, so they change nothing.
  static constexpr int kLanes = 4;
  Eigen::Matrix<float, kLanes, kInputs> w_in_ = Eigen::Matrix<float, kLanes, kInputs>::Zero();
  Eigen::Matrix<float, kLanes, kLanes> w_out_ = Eigen::Matrix<float, kLanes, kLanes>::Zero();
  float max_speed_;
  // Unique in the process to these weights (taken afresh by every
  // set_weights): a batch knows by it whether its copy is current.
  uint64_t stamp_;
};

// Many controllers' forward passes at once, each bit for bit its act().
// One act is a chain of dependent float operations (the order is fixed by
// bit-identity) that keeps the CPU waiting; here the SIMD lanes are four
// robots instead of one robot's neurons, so four chains run side by side,
// every lane doing exactly act()'s operations in act()'s order. Keeps a
// copy of the weights in that layout, refreshed when a controller's stamp
// changes (once an evaluation); the one-process swarm evaluates every
// robot's controller through one batch each tick.
class ControllerBatch {
 public:
  // motors[k] = controllers[k]->act(*sensors[k]) for every k.
  // REQUIRES: the three spans have the same size.
  void act(std::span<const Controller* const> controllers, std::span<const Sensors* const> sensors,
           std::span<Motor> motors);

 private:
  static constexpr int kLanes = 4;
  using Lanes = Eigen::Array<float, kLanes, 1>;
  struct Group {
    Group();  // zero weights: a lane no robot fills computes tanh(0)
    Lanes w_in[kHidden][kInputs];
    Lanes w_out[kOutputs][kHidden];
    uint64_t stamp[kLanes] = {0, 0, 0, 0};  // 0: no controller's (stamps start at 1)
  };
  std::vector<Group> groups_;
};

}  // namespace swarm::robot
