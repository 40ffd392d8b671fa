#pragma once
// The sensor's false-negative model (dissertation 6.5.1): the probability of
// missing a person who is in the field of view grows linearly from
// sensor.false_negative_near at 0 m to false_negative_far at robot.range_m,
// clamped outside [0, range_m]. It is the γ of Eq. 33 and the simulator's
// sensor noise: one function so both use one model.
#include <algorithm>

#include "foresight/runtime/core/agent_parameters.hpp"

namespace foresight {

inline double false_negative_probability(const SensorParameters& sensor, double range_m, double distance_m) {
  // A zero range sees nothing, so the value there does not matter (far).
  const double t = range_m > 0.0 ? std::clamp(distance_m / range_m, 0.0, 1.0) : 1.0;
  return sensor.false_negative_near + (sensor.false_negative_far - sensor.false_negative_near) * t;
}

inline double false_negative_probability(const AgentParameters& parameters, double distance_m) {
  return false_negative_probability(parameters.sensor, parameters.robot.range_m, distance_m);
}

}  // namespace foresight
