// Edits: a user's corrections of a detection — merge surfaces, split one, delete one (noise), say what one is.
// Each is a value, so a list of them is a document that undo/redo can step through and that re-applies exactly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arsurf/core/cloud.h"
#include "arsurf/core/params.h"
#include "arsurf/core/result.h"
#include "arsurf/core/segmentation.h"
#include "arsurf/segment/supervoxel_graph.h"

namespace arsurf::segment {

struct Edit {
  enum class Op {
    Merge,    // ids (two or more) become one surface: the first's id order, key and kind
    Split,    // the points of ids[0] listed in `points` leave it as a new surface (appended, with a new key)
    Delete,   // ids (one or more) become unlabelled (noise)
    SetKind,  // ids (one or more) are `kind`
  };
  Op op = Op::Merge;
  std::vector<std::uint32_t> ids;     // surface ids in the segmentation the edit applies to
  std::vector<std::uint32_t> points;  // Split: cloud indices (any order; points of other surfaces are ignored)
  core::SurfaceKind kind = core::SurfaceKind::Unset;
  bool operator==(const Edit&) const = default;
};

std::string describe(const Edit& e);  // "merge #2 #5", for the undo list

// The segmentation after `edit`. Ids are renumbered densely in their old order (keys keep the colours); a merge
// is a plane when all its parts were; split parts keep the surface's type. Errors name the bad id or selection:
// an id that is not a surface, a merge of fewer than two, a split that takes none or all of the surface's points.
core::Result<core::Segmentation> applyEdit(const core::Cloud& cloud, const SupervoxelGraph& graph,
                                           const core::Segmentation& seg, const Edit& edit,
                                           const core::DescribeParams& params);

// The edits in order; the first that fails stops it, with its position in the message.
core::Result<core::Segmentation> applyEdits(const core::Cloud& cloud, const SupervoxelGraph& graph,
                                            const core::Segmentation& seg, std::span<const Edit> edits,
                                            const core::DescribeParams& params);

}  // namespace arsurf::segment
