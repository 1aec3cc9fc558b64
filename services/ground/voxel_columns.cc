#include "services/ground/voxel_columns.h"

namespace scanforge {
namespace {

constexpr int kMaxHeadSide = 2048;

}  // namespace

VoxelColumns::VoxelColumns(const CandidateLayout& layout)
    : span_((layout.voxels_per_side() + kMaxHeadSide - 1) / kMaxHeadSide),
      side_((layout.voxels_per_side() + span_ - 1) / span_),
      heads_(static_cast<size_t>(side_) * side_, kEnd) {}

}  // namespace scanforge
