#include "services/collision/environment.h"

#include <cmath>

namespace scanforge {

CorridorBounds CorridorBounds::Quantized(double quantum) const {
  CorridorBounds q = *this;
  q.min = (min / quantum).array().floor() * quantum;
  q.max = (max / quantum).array().ceil() * quantum;
  q.max_z = std::ceil(max_z / quantum) * quantum;
  q.fallback_floor = std::floor(fallback_floor / quantum) * quantum;
  return q;
}

}  // namespace scanforge
