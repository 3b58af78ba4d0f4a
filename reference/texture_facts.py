#!/usr/bin/env python3
"""Measure the Mitsuba 3.9.1 texture and uv facts listed in reference/FACTS.md (textures).

Run from the repository root with a python that has mitsuba and numpy:
    python3 reference/texture_facts.py
Writes nothing; prints the measurements.
"""
import os
import tempfile

import mitsuba as mi
import drjit as dr
import numpy as np

mi.set_variant("scalar_spectral")
T = mi.ScalarTransform4f
tmp = tempfile.mkdtemp()


def si_at(u, v):
    si = dr.zeros(mi.SurfaceInteraction3f)
    si.wavelengths = [500, 550, 600, 650]
    si.uv = mi.Point2f(u, v)
    return si


# 1) checkerboard: eval vs eval_1 at the four quarter cells
cb = mi.load_dict({"type": "checkerboard", "color0": 0.4, "color1": 0.2})
for uv in [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)]:
    print("checkerboard", uv, "eval", cb.eval(si_at(*uv))[0], "eval_1", cb.eval_1(si_at(*uv)))

# 2) to_uv from a 4x4 transform
print(mi.load_dict({"type": "checkerboard", "to_uv": T().translate([0.5, 0, 0]).scale([2, 1, 1])}))

# 3) bitmap filtering / wrapping on 3x2 raw texels (rows from the top: 0 .1 .2 / .5 .7 1)
data = np.array([[0.0, 0.1, 0.2], [0.5, 0.7, 1.0]], dtype=np.float32)[:, :, None]
exr = os.path.join(tmp, "t32.exr")
mi.Bitmap(data).write(exr)
uvs = [(0.1, 0.1), (0.5, 0.25), (0.9, 0.9), (-0.2, 0.3), (1.3, -0.4), (2.7, 1.6), (-1.1, -0.7)]
for wrap in ["repeat", "mirror", "clamp"]:
    for filt in ["bilinear", "nearest"]:
        t = mi.load_dict({"type": "bitmap", "filename": exr, "wrap_mode": wrap,
                          "filter_type": filt, "raw": True})
        print("bitmap", wrap, filt, [round(float(t.eval_1(si_at(*uv))), 5) for uv in uvs])

# 4) 8/16-bit PNG and JPEG are sRGB-decoded unless raw
mi.set_variant("scalar_rgb")
for ext, ct in [("png", mi.Struct.Type.UInt16), ("png", mi.Struct.Type.UInt8), ("jpg", mi.Struct.Type.UInt8)]:
    b = mi.Bitmap(np.full((2, 2, 1), 0.5, dtype=np.float32), mi.Bitmap.PixelFormat.Y)
    fn = os.path.join(tmp, f"g{ct}.{ext}".replace(" ", ""))
    b.convert(mi.Bitmap.PixelFormat.Y, ct, True).write(fn)
    for raw in [False, True]:
        t = mi.load_dict({"type": "bitmap", "filename": fn, "raw": raw})
        s = dr.zeros(mi.SurfaceInteraction3f)
        s.uv = mi.Point2f(0.5, 0.5)
        print("encoded 0.5 as", ext, ct, "raw", raw, "->", t.eval_1(s))
mi.set_variant("scalar_spectral")

# 5) uv and dp/du, dp/dv of the shapes (and the shading frame's s)
obj = os.path.join(tmp, "tri.obj")
with open(obj, "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.1 0.2\nvt 0.9 0.2\nvt 0.1 0.7\nf 1/1 2/2 3/3\n")
for name, shape, o, d in [
    ("sphere", {"type": "sphere"}, [0.3, -3, 0.4], [0, 1, 0]),
    ("rectangle", {"type": "rectangle", "to_world": T().scale([2, 3, 1])}, [0.3, 0.4, 3], [0, 0, -1]),
    ("disk", {"type": "disk"}, [0.3, 0.4, 3], [0, 0, -1]),
    ("obj", {"type": "obj", "filename": obj}, [0.2, 0.3, 3], [0, 0, -1]),
    ("obj flip_tex_coords=false", {"type": "obj", "filename": obj, "flip_tex_coords": False}, [0.2, 0.3, 3], [0, 0, -1]),
]:
    si = mi.load_dict({"type": "scene", "s": shape}).ray_intersect(mi.Ray3f(o, d))
    print(name, "uv", si.uv, "dp_du", si.dp_du, "dp_dv", si.dp_dv, "sh_frame.s", si.sh_frame.s)
cube = mi.load_dict({"type": "scene", "s": {"type": "cube"}})
for o, d in [([0.2, 0.3, 3], [0, 0, -1]), ([0.2, 0.3, -3], [0, 0, 1]), ([3, 0.2, 0.3], [-1, 0, 0]),
             ([-3, 0.2, 0.3], [1, 0, 0]), ([0.2, 3, 0.3], [0, -1, 0]), ([0.2, -3, 0.3], [0, 1, 0])]:
    si = cube.ray_intersect(mi.Ray3f(o, d))
    print("cube", "p", si.p, "uv", si.uv)

# 6) alpha of camera rays through a mask
d = {"type": "scene", "integrator": {"type": "path"},
     "sensor": {"type": "perspective", "fov": 20, "to_world": T().look_at(origin=[0, 0, 5], target=[0, 0, 0], up=[0, 1, 0]),
                "film": {"type": "hdrfilm", "width": 4, "height": 4, "pixel_format": "rgba", "rfilter": {"type": "box"}},
                "sampler": {"type": "independent", "sample_count": 256}},
     "mask": {"type": "rectangle", "to_world": T().scale(3),
              "bsdf": {"type": "mask", "opacity": 0.3, "b": {"type": "diffuse"}}},
     "light": {"type": "point", "position": [0, 0, 3], "intensity": 1.0}}
print("alpha through a 0.3 mask:", np.array(mi.render(mi.load_dict(d)))[..., 3].mean())

# 7) rawconstant with three values must be a <vector>
try:
    mi.load_string('<scene version="3.0.0"><texture type="rawconstant" id="t"><rgb name="value" value="1,0,0"/></texture></scene>')
    print("rawconstant accepts <rgb>")
except Exception as e:
    print("rawconstant <rgb>:", str(e).splitlines()[-1])
