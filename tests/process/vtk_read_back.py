#!/usr/bin/python3
# ParaView files read back by an independent reader, meshio (Debian's python3-meshio; run with
# /usr/bin/python3, which has it): `dambreak run --vtk DIR` on a short Martin & Moyce run, then
# every frame's points and fields against the result JSON, the .pvd's times, and the walls file.
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import meshio
import numpy as np

dambreak = sys.argv[1]
with tempfile.TemporaryDirectory() as work:
    out, vtk = os.path.join(work, "result.json"), os.path.join(work, "vtk")
    subprocess.run([dambreak, "run", "--preset", "martin-moyce", "--set", "time.end=0.1",
                    "--set", 'outputs.frames={"times": [0.0, 0.05, 0.1]}', "--out", out, "--vtk", vtk, "--quiet"], check=True)
    result = json.load(open(out))
    sets = ET.parse(os.path.join(vtk, "frames.pvd")).getroot().findall("./Collection/DataSet")
    assert len(sets) == len(result["frames"]) == 3, (len(sets), len(result["frames"]))
    values = 0
    for ds, frame in zip(sets, result["frames"]):
        assert float(ds.get("timestep")) == frame["t"], (ds.get("timestep"), frame["t"])
        mesh = meshio.read(os.path.join(vtk, ds.get("file")))
        fields = frame["fields"]
        n = len(fields["x"])
        assert mesh.points.shape == (n, 3), mesh.points.shape
        assert np.array_equal(mesh.points[:, 0], np.array(fields["x"]))
        assert np.array_equal(mesh.points[:, 1], np.array(fields["y"]))
        assert not mesh.points[:, 2].any()
        for name in ("vx", "vy", "p", "rho"):
            assert np.array_equal(mesh.point_data[name], np.array(fields[name])), name
        assert mesh.cells[0].type == "vertex" and len(mesh.cells[0].data) == n
        values += n * 6
    walls = meshio.read(os.path.join(vtk, "walls.vtu"))
    assert walls.points.shape[0] == result["stats"]["wall_particles"], walls.points.shape
    # The scene's outlines: a bed with a sill and a triangle standing in the pool, as line segments.
    shaped_out, shaped_vtk = os.path.join(work, "shaped.json"), os.path.join(work, "shaped")
    wedge = [[33.0, 0.0], [34.0, 0.0], [33.5, 0.3]]
    subprocess.run([dambreak, "run", "--preset", "triangular-sill", "--set", "resolution.dx=0.1", "--set", "time.end=0.02",
                    "--set", "validation=null", "--set", "outputs=null", "--set", 'obstacles=[{"polygon": %s}]' % json.dumps(wedge),
                    "--out", shaped_out, "--vtk", shaped_vtk, "--quiet"], check=True)
    geometry = meshio.read(os.path.join(shaped_vtk, "geometry.vtu"))
    bed = [[0, 0], [25.5, 0], [28.5, 0.4], [31.5, 0], [38, 0]]
    tank = [[0, 1.2]] + bed + [[38, 1.2]]
    assert geometry.cells[0].type == "line", geometry.cells[0].type
    segments = geometry.cells[0].data
    assert len(segments) == len(tank) - 1 + len(wedge), len(segments)
    ends = {tuple(np.round(geometry.points[i, :2], 12)) for seg in segments for i in seg}
    assert ends == {tuple(map(float, p)) for p in tank + wedge}, ends
    part = geometry.point_data["outline"]
    assert sorted(set(part.tolist())) == [0.0, 1.0], set(part.tolist())
    # A 3D run: its frames' and walls' points carry z, the frame's other fields stay point data.
    box_case = {"dimension": 3, "tank": {"length": 0.4, "height": 0.3, "width": 0.12},
                "water": [{"x_min": 0.0, "x_max": 0.12, "depth": 0.12}], "resolution": {"dx": 0.02}, "time": {"end": 0.02},
                "outputs": {"frames": {"times": [0.02], "fields": ["x", "y", "z", "vz", "p"]}}}
    box_file, box_out, box_vtk = os.path.join(work, "box.json"), os.path.join(work, "box_result.json"), os.path.join(work, "box")
    json.dump(box_case, open(box_file, "w"))
    subprocess.run([dambreak, "run", box_file, "--out", box_out, "--vtk", box_vtk, "--quiet"], check=True)
    box = json.load(open(box_out))
    fields = box["frames"][0]["fields"]
    mesh = meshio.read(os.path.join(box_vtk, "frame_0000.vtu"))
    assert len(fields["x"]) == 6 * 6 * 6, len(fields["x"])
    for axis, name in enumerate(("x", "y", "z")):
        assert np.array_equal(mesh.points[:, axis], np.array(fields[name])), name
    assert sorted(mesh.point_data) == ["p", "vz"], sorted(mesh.point_data)
    box_walls = meshio.read(os.path.join(box_vtk, "walls.vtu"))
    assert box_walls.points.shape[0] == box["stats"]["wall_particles"], box_walls.points.shape
    assert box_walls.points[:, 2].min() < 0 < 0.12 < box_walls.points[:, 2].max(), "the side walls lie beyond z = 0 and z = width"
    print(f"meshio {meshio.__version__} read {len(sets)} frames ({values} values, all equal to the JSON) and "
          f"{walls.points.shape[0]} wall particles, and a shaped scene's {len(segments)} outline segments, "
          f"and a 3D frame of {len(fields['x'])} points with its {box_walls.points.shape[0]} wall particles")
