#!/usr/bin/env python3
"""Peer of the TSDF benchmark: Open3D fuses the same capture session with the same poses,
voxel, truncation and box (a dense UniformTSDFVolume, as ours is dense; its
ScalableTSDFVolume gave no surface from these frames in 0.20), extracts its surface and
measures it against a ball.

usage: open3d_tsdf.py SESSION_FOLDER VOXEL_MM TRUNCATION_MM CX CY CZ RADIUS_MM
prints one JSON line: {"fuse_ms", "extract_ms", "vertices", "mean_mm", "p95_mm"}
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
import open3d as o3d


def main():
    folder = Path(sys.argv[1])
    voxel, trunc = float(sys.argv[2]), float(sys.argv[3])
    centre = np.array([float(v) for v in sys.argv[4:7]])
    radius = float(sys.argv[7])
    session = json.loads((folder / "session.json").read_text())
    k = session["intrinsics"]
    intrinsic = o3d.camera.PinholeCameraIntrinsic(k["width"], k["height"], k["fx"], k["fy"], k["cx"], k["cy"])
    # Open3D works in metres here as its examples do. The cube round the ball, as ours.
    length = 2.0 * (radius + 2.0 * trunc)
    volume = o3d.pipelines.integration.UniformTSDFVolume(
        length=length / 1000.0, resolution=int(round(length / voxel)), sdf_trunc=trunc / 1000.0,
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.NoColor, origin=(centre - 0.5 * length) / 1000.0)
    frames = []
    for view in session["views"]:
        pose = np.array(view["camera_to_subject"], dtype=float).reshape(4, 4)
        pose[:3, 3] /= 1000.0
        for f in view["frames"]:
            depth = o3d.io.read_image(str(folder / f["depth"]))
            colour = o3d.geometry.Image(np.zeros((k["height"], k["width"], 3), dtype=np.uint8))
            rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(colour, depth, depth_scale=1000.0, depth_trunc=4.0,
                                                                      convert_rgb_to_intensity=False)
            frames.append((rgbd, np.linalg.inv(pose)))
    start = time.perf_counter()
    for rgbd, extrinsic in frames:
        volume.integrate(rgbd, intrinsic, extrinsic)
    fused = time.perf_counter()
    mesh = volume.extract_triangle_mesh()
    extracted = time.perf_counter()
    v = np.asarray(mesh.vertices) * 1000.0
    off = np.abs(np.linalg.norm(v - centre, axis=1) - radius)
    print(json.dumps({"fuse_ms": 1000 * (fused - start), "extract_ms": 1000 * (extracted - fused), "vertices": int(len(v)),
                      "mean_mm": float(off.mean()), "p95_mm": float(np.percentile(off, 95))}))


if __name__ == "__main__":
    main()
