// Applying a user's edits to point labels, then describing the surfaces again from their points.
#include "arsurf/segment/edits.h"

#include <algorithm>

#include "arsurf/segment/description.h"
#include "arsurf/segment/kinds.h"

namespace arsurf::segment {

std::string describe(const Edit& e) {
  std::string s;
  switch (e.op) {
    case Edit::Op::Merge: s = "merge"; break;
    case Edit::Op::Split: s = "split"; break;
    case Edit::Op::Delete: s = "delete"; break;
    case Edit::Op::SetKind: s = "kind " + std::string(core::toString(e.kind).empty() ? "unset" : core::toString(e.kind)); break;
  }
  for (std::uint32_t id : e.ids) s += " #" + std::to_string(id);
  if (e.op == Edit::Op::Split) s += " (" + std::to_string(e.points.size()) + " points selected)";
  return s;
}

core::Result<core::Segmentation> applyEdit(const core::Cloud& cloud, const SupervoxelGraph& graph,
                                           const core::Segmentation& seg, const Edit& edit,
                                           const core::DescribeParams& params) {
  const auto n = static_cast<std::uint32_t>(seg.surfaces.size());
  if (edit.ids.empty()) return core::makeError(describe(edit) + ": no surface given");
  for (std::uint32_t id : edit.ids)
    if (id == 0 || id > n)
      return core::makeError(describe(edit) + ": #" + std::to_string(id) + " is not a surface (there are " +
                             std::to_string(n) + ")");
  if (seg.labels.size() != cloud.size()) return core::makeError("the segmentation is not of this cloud");

  core::Segmentation out = seg;
  if (edit.op == Edit::Op::SetKind) {  // nothing moves: no need to describe anything again
    // A user's kind is kept over every later description; "unset" hands the surface back to the rules.
    for (std::uint32_t id : edit.ids) {
      core::Surface& s = out.surfaces[id - 1];
      s.kindByUser = edit.kind != core::SurfaceKind::Unset;
      s.kind = edit.kind;
      s.kindConfidence = 1.0f;
    }
    if (edit.kind == core::SurfaceKind::Unset) assignKinds(cloud, out);
    return out;
  }

  // newOf[old id] = the id its points get before renumbering; n + 1 is a split's new part.
  std::vector<std::uint32_t> newOf(n + 2);
  for (std::uint32_t id = 0; id <= n + 1; ++id) newOf[id] = id;
  std::vector<LabelledSurface> given(n + 1);  // by old id, then the split part at n + 1
  std::uint32_t maxKey = 0;
  for (const auto& s : seg.surfaces) {
    given[s.id - 1] = {s.type, s.key ? s.key : s.id, s.kindByUser ? s.kind : core::SurfaceKind::Unset, s.noiseSigma};
    maxKey = std::max(maxKey, s.key ? s.key : s.id);
  }
  bool hasSplit = false;

  switch (edit.op) {
    case Edit::Op::Merge: {
      if (edit.ids.size() < 2) return core::makeError(describe(edit) + ": a merge needs two or more surfaces");
      const std::uint32_t target = edit.ids[0];
      bool allPlanes = true;
      for (std::uint32_t id : edit.ids) {
        newOf[id] = target;
        allPlanes = allPlanes && seg.surfaces[id - 1].type == core::SurfaceType::Plane;
      }
      given[target - 1].type = allPlanes ? core::SurfaceType::Plane : core::SurfaceType::Curved;
      break;
    }
    case Edit::Op::Delete:
      for (std::uint32_t id : edit.ids) newOf[id] = 0;
      break;
    case Edit::Op::Split: {
      const std::uint32_t id = edit.ids[0];
      std::size_t moved = 0;
      for (std::uint32_t p : edit.points)
        if (p < out.labels.size() && out.labels[p] == id) out.labels[p] = n + 1, ++moved;
      if (moved == 0) return core::makeError(describe(edit) + ": the selection holds none of the surface's points");
      if (moved == seg.surfaces[id - 1].pointCount)
        return core::makeError(describe(edit) + ": the selection holds all of the surface's points");
      given[n] = {seg.surfaces[id - 1].type, maxKey + 1, core::SurfaceKind::Unset, seg.surfaces[id - 1].noiseSigma};
      hasSplit = true;
      break;
    }
    case Edit::Op::SetKind: break;
  }

  // Dense renumbering in the old order, the split part last.
  std::vector<std::uint32_t> finalOf(n + 2, 0);
  std::vector<LabelledSurface> kept;
  for (std::uint32_t id = 1; id <= n + 1; ++id) {
    if (id == n + 1 && !hasSplit) break;
    if (newOf[id] != id) continue;  // merged into another, or deleted
    kept.push_back(given[id - 1]);
    finalOf[id] = static_cast<std::uint32_t>(kept.size());
  }
  for (std::uint32_t& l : out.labels) l = l == 0 ? 0 : finalOf[newOf[l]];
  describeLabelledPoints(cloud, graph, kept, params, out);
  return out;
}

core::Result<core::Segmentation> applyEdits(const core::Cloud& cloud, const SupervoxelGraph& graph,
                                            const core::Segmentation& seg, std::span<const Edit> edits,
                                            const core::DescribeParams& params) {
  core::Segmentation current = seg;
  for (std::size_t k = 0; k < edits.size(); ++k) {
    auto next = applyEdit(cloud, graph, current, edits[k], params);
    if (!next) return core::makeError("edit " + std::to_string(k + 1) + ": " + next.error().message);
    current = std::move(next.value());
  }
  return current;
}

}  // namespace arsurf::segment
