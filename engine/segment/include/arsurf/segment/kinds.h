// Kinds: what each surface is for a user — floor, wall, ceiling, table, seat or other (docs/method.md §5.2).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "arsurf/core/cloud.h"
#include "arsurf/core/segmentation.h"

namespace arsurf::segment {

// The support a camera frame without a gravity sees: the plane, seen from above, whose area a · cos² of its angle
// to the sensor's up (−y) is largest among those within 60° of it (a floor or a table top under a camera pitched
// down by up to 60°); none when no plane qualifies or the frame has no sensor. Its normal is the frame's up when
// neither the parameter nor the cloud gives one (Segmentation::upSource "support").
std::optional<Eigen::Vector3f> supportUp(const core::Cloud& cloud, const core::Segmentation& seg);

// Sets every surface's kind and confidence from seg.up, the sensor's position and the surfaces' orientation, area,
// extent and height (docs/method.md §5.2), but for those a user chose (Surface::kindByUser), which are kept.
//   floor    facing up, the lowest such plane of 1 m² or more (with a sensor, one at least 1 m below it), and
//            every plane facing up within 5 cm of its height;
//   table    facing up, 0.55-1.1 m above the floor, 0.15 m² or more; without a floor, the largest plane facing up
//            that a sensor sees from 0.3-1.1 m above;
//   seat     facing up, 0.3-0.55 m above the floor, 0.1 m² or more;
//   ceiling  facing down, 1 m² or more, and 1.8 m above the floor or above the sensor;
//   wall     vertical, 1 m² or more, or 0.5 m² and 1.5 m long;
//   other    everything else (curved surfaces, sloped planes, the tops of things on a table).
// A confidence in [0.5, 1] says how far the deciding quantities are from the rules' thresholds (0.5 at one).
void assignKinds(const core::Cloud& cloud, core::Segmentation& seg);

}  // namespace arsurf::segment
