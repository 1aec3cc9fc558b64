#ifndef SCANFORGE_COMMON_RASTER_HISTOGRAM_H_
#define SCANFORGE_COMMON_RASTER_HISTOGRAM_H_

#include <cstdint>
#include <deque>

#include "absl/status/statusor.h"
#include "common/raster/grid_bands.h"
#include "common/raster/grid_source.h"

namespace scanforge {

// Counts of values in bins of one width, for quantiles of a raster without holding its values:
// at most kMaxBins bins of 8 bytes (8 MB) however the values spread. The bins are aligned to the
// first value added, so that their indices stay small whatever the values' magnitude; where the
// values would span more than kMaxBins bins, the width doubles, each bin merging with its
// neighbour.
class QuantileHistogram {
 public:
  static constexpr int64_t kMaxBins = int64_t{1} << 20;

  // bin_width > 0: the resolution of the quantiles while the values span at most kMaxBins of it.
  explicit QuantileHistogram(double bin_width) : width_(bin_width) {}

  void Add(double value);

  int64_t count() const { return count_; }

  // The value of rank floor(q × (count − 1)) to within one bin: the lower edge of its bin.
  // count() > 0.
  double Quantile(double q) const;

 private:
  int64_t last() const { return first_ + static_cast<int64_t>(counts_.size()) - 1; }
  void Coarsen();

  double origin_ = 0;
  double width_;
  int64_t first_ = 0;  // the index of counts_[0]; bin b covers [origin_ + b w, origin_ + (b + 1) w)
  std::deque<int64_t> counts_;
  int64_t count_ = 0;
};

// The histogram of transform(value) over the cells of `source` with data, in bins of `bin_width`.
template <typename Transform>
absl::StatusOr<QuantileHistogram> HistogramOf(const GridSource& source, double bin_width,
                                              Transform transform) {
  QuantileHistogram histogram(bin_width);
  if (absl::Status s = ForEachValidCell(source, [&](float v) { histogram.Add(transform(v)); });
      !s.ok()) {
    return s;
  }
  return histogram;
}

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_HISTOGRAM_H_
