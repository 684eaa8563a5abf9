// Scene: the immutable snapshots the renderer draws — the cloud, its supervoxels and surfaces, and AR overlays.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/mesh.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::render {

// A line through points in metres (a path an agent walks), drawn with depth against the cloud.
struct Polyline {
  std::vector<Eigen::Vector3f> points;
  core::Rgb color{255, 196, 36};
  float widthPx = 4.0f;
  bool operator==(const Polyline&) const = default;
};

// A round marker at a point (a spawn, a goal, a picked point), constant size on screen.
struct Marker {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  core::Rgb color{255, 255, 255};
  float sizePx = 14.0f;
  bool operator==(const Marker&) const = default;
};

// A model drawn at a pose: model frame → cloud frame (metres), e.g. from an AR placement.
struct ModelInstance {
  std::shared_ptr<const core::Model> model;
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
};

struct Overlays {
  std::vector<ModelInstance> models;
  std::vector<Polyline> paths;
  std::vector<Marker> markers;
};

// What to draw. Each member is an immutable snapshot shared with whoever made it; the renderer re-uploads a part
// only when its pointer changes (a new snapshot), so handing it the same scene again costs nothing. Any member may
// be null: a cloud alone draws in its colours; without a segmentation the label views show everything grey.
struct Scene {
  std::shared_ptr<const core::Cloud> cloud;
  std::shared_ptr<const segment::SupervoxelGraph> supervoxels;
  std::shared_ptr<const core::Segmentation> segmentation;  // labels and curvature per point of `cloud`
  std::shared_ptr<const Overlays> overlays;
};

}  // namespace arsurf::render
