#ifndef SCANFORGE_SERVICES_GROUND_CONE_VOLUME_H_
#define SCANFORGE_SERVICES_GROUND_CONE_VOLUME_H_

#include <algorithm>
#include <vector>

#include "services/ground/virtual_points.h"

namespace scanforge {

// Phase 3's volume V = ∩ V_i (thesis 3.6, 3.7): a point is kept when, for every inlier virtual
// point g_i, |z - g_iz| <= η_i / 2 + rise(d_i(x, y)). The thesis's rise is I_max d; ours also
// lets the floor climb a ramp: rise(d) = min(s d, I_max d + R), ramps of slope up to s
// (max_floor_slope) lifting it by at most R (max_ramp_rise) on top of the overall I_max. The
// ramp term starts ρ_i behind the apex, ρ_i being the virtual point's ring radius: g_iz is the
// floor's height on a ring around the station, so a station on a ramp stands up to s ρ_i above
// it. With s = I_max or R = 0 it is the thesis's cone. Testing every cone for every point would
// cost O(stations) per point, so a region first keeps only the cones that can bound it.
class ConeVolume {
 public:
  struct Slopes {
    double max_slope = 0.02;    // I_max
    double floor_slope = 0.02;  // s >= I_max
    double ramp_rise = 0;       // R, m
    // Nondecreasing in d, which the region pruning relies on.
    double Rise(double d, double ring_radius) const {
      return std::min(floor_slope * (d + ring_radius), max_slope * d + ramp_rise);
    }
  };
  ConeVolume(const std::vector<VirtualPoint>& inliers, Slopes slopes);

  // The cones that decide V over one axis-aligned rectangle.
  class Region {
   public:
    // Whether (x, y, z), inside the rectangle, lies in V.
    bool Contains(double x, double y, double z) const;
    bool empty() const { return cones_.empty(); }
    size_t cone_count() const { return cones_.size(); }

   private:
    friend class ConeVolume;
    struct Cone {
      double x, y, z, half_eta, ring_radius;
      double Reach(const Slopes& slopes, double d) const {
        return half_eta + slopes.Rise(d, ring_radius);
      }
    };
    std::vector<Cone> cones_;
    Slopes slopes_;
  };

  // Every cone that gives the lowest upper or the highest lower bound somewhere in
  // [min_x, max_x] x [min_y, max_y]; the rest are looser everywhere in it.
  Region RegionFor(double min_x, double min_y, double max_x, double max_y) const;

 private:
  std::vector<Region::Cone> cones_;
  Slopes slopes_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_CONE_VOLUME_H_
