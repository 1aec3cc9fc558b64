#include "common/raster/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace scanforge {

void QuantileHistogram::Add(double value) {
  if (count_ == 0) {
    origin_ = value;
    counts_.assign(1, 0);
  }
  double bin = std::floor((value - origin_) / width_);
  while (std::max(bin, static_cast<double>(last())) - std::min(bin, static_cast<double>(first_)) >=
         kMaxBins) {
    Coarsen();
    bin = std::floor((value - origin_) / width_);
  }
  const int64_t index = static_cast<int64_t>(bin);
  if (index < first_) {
    counts_.insert(counts_.begin(), first_ - index, 0);
    first_ = index;
  } else if (index - first_ >= static_cast<int64_t>(counts_.size())) {
    counts_.resize(index - first_ + 1, 0);
  }
  ++counts_[index - first_];
  ++count_;
}

double QuantileHistogram::Quantile(double q) const {
  const auto rank = static_cast<int64_t>(std::floor(q * static_cast<double>(count_ - 1)));
  size_t i = 0;
  int64_t seen = counts_[0];
  while (seen <= rank) seen += counts_[++i];
  return origin_ + static_cast<double>(first_ + static_cast<int64_t>(i)) * width_;
}

// Bin b of the doubled width covers bins 2b and 2b + 1 (>> floors negative indices too).
void QuantileHistogram::Coarsen() {
  const int64_t first = first_ >> 1;
  std::deque<int64_t> merged(static_cast<size_t>((last() >> 1) - first + 1), 0);
  for (size_t i = 0; i < counts_.size(); ++i) {
    merged[static_cast<size_t>(((first_ + static_cast<int64_t>(i)) >> 1) - first)] += counts_[i];
  }
  counts_.swap(merged);
  first_ = first;
  width_ *= 2;
}

}  // namespace scanforge
