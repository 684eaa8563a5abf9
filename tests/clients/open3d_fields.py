#!/usr/bin/env python3
"""Reads a cloud with Open3D's tensor reader (Debian's python3-open3d) and prints, as JSON, each named per-point
attribute it found: {"name": [values...]} (missing names absent), plus "points" and what it skipped.

usage: open3d_fields.py FILE NAME...   exit 77 when Open3D is not installed (the test then skips, saying so).
"""
import json
import sys

try:
    import open3d as o3d
except ImportError:
    print("python3-open3d is not installed (scripts/install-deps installs it)", file=sys.stderr)
    sys.exit(77)

# Its warnings (a property it skips) go to standard output, where the JSON goes: errors only.
o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
cloud = o3d.t.io.read_point_cloud(sys.argv[1])
out = {"points": int(cloud.point.positions.shape[0]), "open3d": o3d.__version__}
for name in sys.argv[2:]:
    if name in cloud.point:
        out[name] = [float(v) for v in cloud.point[name].numpy().reshape(-1)]
print(json.dumps(out))
