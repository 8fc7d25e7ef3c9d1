#!/usr/bin/env python3
"""Peer of the ICP benchmark: Open3D's point-to-plane ICP on the same two clouds (PLY with
normals, mm) from the same start, with the same largest pair distance and iterations.

usage: open3d_icp.py SOURCE.ply TARGET.ply ERROR.json MAX_PAIR_MM ITERATIONS
ERROR.json holds the 4x4 motion (rows) the source was moved by; the motion found should undo it.
prints one JSON line: {"ms", "angle_deg", "worst_mm", "rms_mm", "iterations"}
"""
import json
import sys
import time

import numpy as np
import open3d as o3d


def main():
    source = o3d.io.read_point_cloud(sys.argv[1])
    target = o3d.io.read_point_cloud(sys.argv[2])
    error = np.array(json.loads(open(sys.argv[3]).read()), dtype=float).reshape(4, 4)
    reach, iterations = float(sys.argv[4]), int(sys.argv[5])
    start = time.perf_counter()
    result = o3d.pipelines.registration.registration_icp(
        source, target, reach, np.eye(4), o3d.pipelines.registration.TransformationEstimationPointToPlane(),
        o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=iterations))
    ms = 1000 * (time.perf_counter() - start)
    left = result.transformation @ error
    angle = np.degrees(np.arccos(np.clip((np.trace(left[:3, :3]) - 1) / 2, -1, 1)))
    # The source's own points, before the error: how far the motion found leaves them.
    original = (np.asarray(source.points) - error[:3, 3]) @ np.linalg.inv(error[:3, :3]).T
    moved = original @ left[:3, :3].T + left[:3, 3]
    worst = float(np.max(np.linalg.norm(moved - original, axis=1)))
    print(json.dumps({"ms": ms, "angle_deg": float(angle), "worst_mm": worst, "rms_mm": float(result.inlier_rmse), "iterations": iterations}))


if __name__ == "__main__":
    main()
