#include "hfvc/sim/ati/sensor_model.hpp"

#include <stdexcept>

namespace hfvc::sim::ati {

WrenchSource constant_wrench(const Wrench& wrench) {
  return [wrench](double) { return wrench; };
}

SensorModel::SensorModel(WrenchSource source, const NoiseSettings& noise)
    : source_(std::move(source)), noise_(noise), rng_(noise.seed) {
  if (!source_) throw std::invalid_argument("SensorModel: the wrench source is empty");
  if (!(noise.force_sigma >= 0.0) || !(noise.torque_sigma >= 0.0)) {
    throw std::invalid_argument("SensorModel: noise sigmas must be >= 0");
  }
}

Wrench SensorModel::measure(double sim_time, bool frozen) {
  if (frozen) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  Wrench w = source_(sim_time);
  const std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < 6; ++i)
    w[i] += (i < 3 ? noise_.force_sigma : noise_.torque_sigma) * normal_(rng_);
  last_ = w;
  return w;
}

bool SensorModel::chance(double p) {
  if (p <= 0.0) return false;
  const std::lock_guard<std::mutex> lock(mutex_);
  return uniform_(rng_) < p;
}

}  // namespace hfvc::sim::ati
