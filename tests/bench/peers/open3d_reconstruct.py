#!/usr/bin/env python3
"""Peer of the reconstruction benchmark: Open3D on the same capture session (the true poses
in session.json). It refines the poses as its multiway registration does (point-to-plane ICP
between neighbouring views, then a pose graph), timed; and fuses every frame at the true
poses with the same voxel and truncation over the same box, and extracts the surface, timed,
twice: into a dense UniformTSDFVolume (its ScalableTSDFVolume gives no surface from these
frames in 0.20), and into the sparse VoxelBlockGrid of its tensor API, the one its own
reconstruction system uses. The surfaces are written in mm for the caller to measure against
the truth, so that every surface is measured by the same code.

usage: open3d_reconstruct.py SESSION_FOLDER VOXEL_MM TRUNCATION_MM MAX_DEPTH_MM
                             MINX MINY MINZ MAXX MAXY MAXZ UNIFORM.ply BLOCKS.ply [--icp]
prints one JSON line: {"uniform": {...}, "blocks": {...}, each {"fuse_ms", "extract_ms" (the
                       surface cut to the box, without its fragments), "voxels", "vertices",
                       "faces", "fragments", "fragment_faces", "peak_mib" (the process's, so
                       far), and for the blocks "crop_ms"}, and with --icp "icp_ms", "pose_graph_ms", "pairs", "icp_rms_mm",
                       "pose_angle_deg", "pose_shift_mm" (the refined poses' largest departure
                       from the true ones)}
"""
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np
import open3d as o3d
import open3d.core as o3c


def main():
    folder = Path(sys.argv[1])
    voxel, trunc, max_depth = float(sys.argv[2]) / 1000.0, float(sys.argv[3]) / 1000.0, float(sys.argv[4]) / 1000.0
    low = np.array([float(v) for v in sys.argv[5:8]]) / 1000.0
    high = np.array([float(v) for v in sys.argv[8:11]]) / 1000.0
    uniform_path, blocks_path = sys.argv[11], sys.argv[12]
    with_icp = "--icp" in sys.argv[13:]
    # Its warnings go to stdout, where the caller reads the one JSON line.
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    session = json.loads((folder / "session.json").read_text())
    k = session["intrinsics"]
    intrinsic = o3d.camera.PinholeCameraIntrinsic(k["width"], k["height"], k["fx"], k["fy"], k["cx"], k["cy"])

    # Open3D works in metres here, as its examples do. Each frame with its pose (camera to
    # subject) and its sensor, the frames in the session's order: view by view, the column's
    # sensors from the lowest up.
    frames = []
    for view in session["views"]:
        pose = np.array(view["camera_to_subject"], dtype=float).reshape(4, 4)
        pose[:3, 3] /= 1000.0
        for f in view["frames"]:
            frames.append({"depth": o3d.io.read_image(str(folder / f["depth"])), "pose": pose, "sensor": view.get("sensor", "")})
    result = {}
    if with_icp:
        result.update(refine_poses(frames, intrinsic, voxel, trunc, max_depth, low, high))
    # The sparse grid first: the process's peak after it is its own, after the dense one the
    # dense one's (the larger).
    result["blocks"] = fuse_blocks(frames, k, voxel, trunc, max_depth, low, high, blocks_path)
    result["uniform"] = fuse_uniform(frames, intrinsic, k, voxel, trunc, max_depth, low, high, uniform_path)
    print(json.dumps(result))


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def finish(mesh):
    """The surface without the fragments the noise leaves beside it (floor noise far from the
    body in the box's lowest voxels), as ours are: the components of fewer than 1 % of the
    largest's triangles, by Open3D's own clustering. Returns the surface, its counts and the
    fragments'."""
    clusters, sizes, _ = mesh.cluster_connected_triangles()
    clusters, sizes = np.asarray(clusters), np.asarray(sizes)
    small = sizes[clusters] < 0.01 * sizes.max()
    mesh.remove_triangles_by_mask(small)
    mesh.remove_unreferenced_vertices()
    return mesh, {"vertices": len(mesh.vertices), "faces": len(mesh.triangles), "fragments": int(np.count_nonzero(sizes < 0.01 * sizes.max())),
                  "fragment_faces": int(np.count_nonzero(small))}


def write(mesh, path):
    mesh.scale(1000.0, center=(0.0, 0.0, 0.0))
    o3d.io.write_triangle_mesh(path, mesh, write_ascii=False, write_vertex_normals=False, write_vertex_colors=False)


def fuse_uniform(frames, intrinsic, k, voxel, trunc, max_depth, low, high, path):
    """The volume is a cube (UniformTSDFVolume has one length and one resolution): the box's
    longest side, centred on the box across and standing on its floor. It fuses whatever lies
    in it, and Open3D does not cut the floor out of the views: the box's floor, a voxel above
    the true one, keeps it out as our clean-up does."""
    length = float(np.max(high - low))
    origin = np.array([0.5 * (low[0] + high[0] - length), low[1], 0.5 * (low[2] + high[2] - length)])
    resolution = int(np.ceil(length / voxel))
    volume = o3d.pipelines.integration.UniformTSDFVolume(
        length=resolution * voxel, resolution=resolution, sdf_trunc=trunc,
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.NoColor, origin=origin)
    colour = o3d.geometry.Image(np.zeros((k["height"], k["width"], 3), dtype=np.uint8))
    images = [o3d.geometry.RGBDImage.create_from_color_and_depth(colour, f["depth"], depth_scale=1000.0, depth_trunc=max_depth,
                                                                 convert_rgb_to_intensity=False) for f in frames]
    start = time.perf_counter()
    for rgbd, f in zip(images, frames):
        volume.integrate(rgbd, intrinsic, np.linalg.inv(f["pose"]))
    fused = time.perf_counter()
    mesh, counts = finish(volume.extract_triangle_mesh())
    extracted = time.perf_counter()
    write(mesh, path)
    return {"fuse_ms": 1000 * (fused - start), "extract_ms": 1000 * (extracted - fused), "voxels": resolution ** 3, **counts, "peak_mib": peak_mib()}


def fuse_blocks(frames, k, voxel, trunc, max_depth, low, high, path):
    """The sparse grid of blocks of 16³ voxels, each frame activating the blocks its returns
    fall in (the floor and the room too, to the depth range), on the CPU; its surface cut to
    the box (the floor and what else it fused beyond it: the part of our clean-up this needs),
    timed as "crop_ms"."""
    device = o3c.Device("CPU:0")
    K = o3c.Tensor(np.array([[k["fx"], 0, k["cx"]], [0, k["fy"], k["cy"]], [0, 0, 1]]), o3c.float64)
    grid = o3d.t.geometry.VoxelBlockGrid(attr_names=("tsdf", "weight"), attr_dtypes=(o3c.float32, o3c.float32), attr_channels=((1), (1)),
                                         voxel_size=voxel, block_resolution=16, block_count=50000, device=device)
    images = [(o3d.t.geometry.Image(np.asarray(f["depth"])).to(device), o3c.Tensor(np.linalg.inv(f["pose"]), o3c.float64)) for f in frames]
    multiplier = trunc / voxel
    start = time.perf_counter()
    for depth, extrinsic in images:
        blocks = grid.compute_unique_block_coordinates(depth, K, extrinsic, 1000.0, max_depth, trunc_voxel_multiplier=multiplier)
        grid.integrate(blocks, depth, K, extrinsic, 1000.0, max_depth, trunc_voxel_multiplier=multiplier)
    fused = time.perf_counter()
    mesh = grid.extract_triangle_mesh().to_legacy()
    extracted = time.perf_counter()
    mesh = mesh.crop(o3d.geometry.AxisAlignedBoundingBox(low, high))
    cropped = time.perf_counter()
    mesh, counts = finish(mesh)
    cleaned = time.perf_counter()
    write(mesh, path)
    return {"fuse_ms": 1000 * (fused - start), "extract_ms": 1000 * ((extracted - fused) + (cleaned - cropped)), "crop_ms": 1000 * (cropped - extracted),
            "voxels": int(grid.hashmap().size()) * 16 ** 3, **counts, "peak_mib": peak_mib()}


def refine_poses(frames, intrinsic, voxel, trunc, max_depth, low, high):
    """Open3D's multiway registration (its tutorial's): each frame's points in the box (the
    subject and the floor under it, which holds each view's tilt and height) thinned on a
    grid of two voxels, with normals; point-to-plane ICP from the calibrated poses between
    each frame and the same sensor's at the next turntable step (round the turntable) and the
    other sensor's at the same step; the pairs as edges of a pose graph, optimised with the
    first frame held. The steps along each sensor's round and the pair of sensors at the first
    step are its odometry (certain edges, which must join every frame); the steps that close
    the rounds and the other pairs of sensors, its loop closures (uncertain: the optimisation
    may prune them). Pairs further apart than the truncation are not the same surface."""
    reg = o3d.pipelines.registration
    box = o3d.geometry.AxisAlignedBoundingBox(low - np.array([0.0, 0.05, 0.0]), high)
    clouds = []
    start = time.perf_counter()
    for f in frames:
        cloud = o3d.geometry.PointCloud.create_from_depth_image(f["depth"], intrinsic, depth_scale=1000.0, depth_trunc=max_depth)
        cloud.transform(f["pose"])
        cloud = cloud.crop(box).voxel_down_sample(2.0 * voxel)
        cloud.transform(np.linalg.inv(f["pose"]))
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=5.0 * voxel, max_nn=30))
        cloud.orient_normals_towards_camera_location()
        clouds.append(cloud)
    sensors = sorted({f["sensor"] for f in frames})
    steps = len(frames) // len(sensors)
    index = {(i // len(sensors), frames[i]["sensor"]): i for i in range(len(frames))}
    pairs = []
    for s in sensors:
        for step in range(steps):
            pairs.append((index[(step, s)], index[((step + 1) % steps, s)], step + 1 < steps))
    for a, b in zip(sensors, sensors[1:]):
        for step in range(steps):
            pairs.append((index[(step, a)], index[(step, b)], step == 0))
    graph = reg.PoseGraph()
    for f in frames:
        graph.nodes.append(reg.PoseGraphNode(f["pose"]))
    rms = []
    for source, target, odometry in pairs:
        init = np.linalg.inv(frames[target]["pose"]) @ frames[source]["pose"]
        r = reg.registration_icp(clouds[source], clouds[target], trunc, init, reg.TransformationEstimationPointToPlane(),
                                 reg.ICPConvergenceCriteria(max_iteration=30))
        information = reg.get_information_matrix_from_point_clouds(clouds[source], clouds[target], trunc, r.transformation)
        graph.edges.append(reg.PoseGraphEdge(source, target, r.transformation, information, uncertain=not odometry))
        rms.append(r.inlier_rmse)
    paired = time.perf_counter()
    reg.global_optimization(graph, reg.GlobalOptimizationLevenbergMarquardt(), reg.GlobalOptimizationConvergenceCriteria(),
                            reg.GlobalOptimizationOption(max_correspondence_distance=trunc, edge_prune_threshold=0.25, reference_node=0))
    optimised = time.perf_counter()
    # How far the refined poses are from the true ones: the turn, and the shift of the box's
    # middle.
    middle = 0.5 * (low + high)
    angle, shift = 0.0, 0.0
    for node, f in zip(graph.nodes, frames):
        d = node.pose @ np.linalg.inv(f["pose"])
        angle = max(angle, float(np.degrees(np.arccos(np.clip((np.trace(d[:3, :3]) - 1) / 2, -1, 1)))))
        shift = max(shift, float(np.linalg.norm(d[:3, :3] @ middle + d[:3, 3] - middle)) * 1000.0)
    return {"icp_ms": 1000 * (paired - start), "pose_graph_ms": 1000 * (optimised - paired), "pairs": len(pairs),
            "icp_rms_mm": 1000.0 * float(np.median(rms)), "pose_angle_deg": angle, "pose_shift_mm": shift}


if __name__ == "__main__":
    main()
