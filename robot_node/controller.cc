#include "robot_node/controller.h"

#include <algorithm>

namespace swarm::robot {

void Controller::set_weights(const std::vector<double>& genes) {
  for (int h = 0; h < kHidden; ++h) {
    for (int i = 0; i < kInputs; ++i) w_in_(h, i) = static_cast<float>(genes[h * kInputs + i]);
  }
  constexpr int kOutFirst = kHidden * kInputs;
  for (int o = 0; o < kOutputs; ++o) {
    for (int h = 0; h < kHidden; ++h) {
      w_out_(o, h) = static_cast<float>(genes[kOutFirst + o * kHidden + h]);
    }
  }
}

Motor Controller::act(const Sensors& sensors) const {
  Eigen::Matrix<float, kInputs, 1> in;
  for (int i = 0; i < kSensorCount; ++i) in(i) = sensors[i];
  in(kSensorCount) = 1.0f;  // bias
  const Eigen::Matrix<float, kLanes, 1> hidden = (w_in_ * in).array().tanh().matrix();
  const Eigen::Matrix<float, kLanes, 1> out = (w_out_ * hidden).array().tanh().matrix();
  const float left = max_speed_ * (out(0) + out(1));
  const float right = max_speed_ * (out(0) - out(1));
  return Motor{std::clamp(left, -max_speed_, max_speed_), std::clamp(right, -max_speed_, max_speed_)};
}

}  // namespace swarm::robot
