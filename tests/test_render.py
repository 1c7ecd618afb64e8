"""Tests of meshlap.render: what a reader of the figures would check, on EGL and on OSMesa.

PyOpenGL fixes its platform once per process, so each platform's frames are rendered by a small
script in a subprocess (``MESHLAP_GL`` set) that prints its measurements as JSON; the tests assert
on those. Colour checks fit a brightness scale first (``pixel ~ s * colour``), because the "soft"
light darkens each colour by a factor between 0.66 and 1 and never changes its hue.
"""

from __future__ import annotations

import ctypes.util
import json
import os
import shutil
import subprocess
import sys
import textwrap

import matplotlib
import numpy as np
import pytest
from meshlap.report import colors, figures
from meshlap.report import render as R

PLATFORMS = [
    pytest.param(
        "egl",
        marks=pytest.mark.skipif(ctypes.util.find_library("EGL") is None, reason="no libEGL"),
    ),
    pytest.param(
        "osmesa",
        marks=pytest.mark.skipif(
            ctypes.util.find_library("OSMesa") is None, reason="no libOSMesa (apt libosmesa6)"
        ),
    ),
]

# Renders every frame the tests look at and prints one JSON object of measurements.
MEASURE = textwrap.dedent(
    r"""
    import json, os, resource, sys
    import numpy as np
    import trimesh
    from PIL import Image
    from meshlap.report import colors, figures, gl
    from meshlap.report import render as R

    out = {"platform": gl.PLATFORM}
    S = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
    V, F = np.asarray(S.vertices, dtype=float), np.asarray(S.faces, dtype=np.int64)
    size = (200, 160)
    w, h = size

    def mask(img):
        return img[..., :3].min(axis=2) < 250

    def at(img, frac_x, frac_y):
        # mean colour of a 3x3 block at a position given as fractions of the mesh's pixel box
        m = mask(img)
        ys, xs = np.nonzero(m)
        y = int(round(ys.min() + frac_y * (ys.max() - ys.min())))
        x = int(round(xs.min() + frac_x * (xs.max() - xs.min())))
        return (img[y - 1:y + 2, x - 1:x + 2, :3].reshape(-1, 3).mean(axis=0) / 255).tolist()

    grey = R.render(V, F, size=size)
    out["shape"] = list(grey.shape)
    out["dtype"] = str(grey.dtype)
    out["corners"] = [grey[0, 0].tolist(), grey[0, -1].tolist(), grey[-1, 0].tolist(),
                      grey[-1, -1].tolist()]
    out["cover_white"] = float(mask(grey).mean())
    clear = R.render(V, F, size=size, background="transparent")
    out["cover_alpha"] = float((clear[..., 3] >= 128).mean())
    out["alpha_corners"] = [int(clear[0, 0, 3]), int(clear[-1, -1, 3])]
    out["alpha_center"] = int(clear[h // 2, w // 2, 3])

    hgt = R.render(V, F, colors=V[:, 1], size=size)
    # a frame drawn again comes from the kept frames: equal, and a copy of its own
    again = R.render(V.copy(), F.copy(), colors=V[:, 1].copy(), size=size)
    again[:] = 0
    out["memo_equal"] = bool(np.array_equal(R.render(V, F, colors=V[:, 1], size=size), hgt))
    out["memo_other_field"] = bool(np.array_equal(R.render(V, F, colors=-V[:, 1], size=size),
                                                  hgt))
    out["height_top"] = at(hgt, 0.5, 0.04)
    out["height_bottom"] = at(hgt, 0.5, 0.96)
    x = V[:, 0]
    out["x_front_right"] = at(R.render(V, F, colors=x, size=size, view="front"), 0.96, 0.5)
    out["x_back_right"] = at(R.render(V, F, colors=x, size=size, view="back"), 0.96, 0.5)
    out["z_top_bottom"] = at(R.render(V, F, colors=V[:, 2], size=size, view="top"), 0.5, 0.96)
    out["x_angles_right"] = at(R.render(V, F, colors=x, size=size, view=(90, 0)), 0.5, 0.5)
    iso = R.render(V, F, colors=V[:, 1], size=size, view="iso")
    out["iso_vs_front"] = float(np.abs(iso.astype(float) - hgt).mean())

    face_y = V[F].mean(axis=1)[:, 1]
    fac = R.render(V, F, colors=face_y, size=size)
    out["face_top"] = at(fac, 0.5, 0.04)

    field = V[:, 1].copy()
    field[V[:, 1] > 0.2] = np.nan
    nan_img = R.render(V, F, colors=field, size=size)
    out["nan_top"] = at(nan_img, 0.5, 0.15)
    out["nan_bottom"] = at(nan_img, 0.5, 0.9)

    coarse = trimesh.creation.icosphere(subdivisions=1)
    CV, CF = np.asarray(coarse.vertices), np.asarray(coarse.faces)
    smooth = R.render(CV, CF, size=size).astype(float)
    flat = R.render(CV, CF, size=size, shading="flat").astype(float)
    wire = R.render(CV, CF, size=size, wireframe=True).astype(float)
    m = mask(smooth.astype(np.uint8))
    out["flat_vs_smooth"] = float(np.abs(flat - smooth)[m].mean())
    out["wire_darker"] = float(smooth[m].mean() - wire[m].mean())

    # an open mesh seen from its back: two-sided lighting keeps it lit
    grid = np.stack(np.meshgrid(np.linspace(-1, 1, 11), np.linspace(-1, 1, 11)), -1).reshape(-1, 2)
    PV = np.column_stack([grid, np.zeros(len(grid))])
    i = np.arange(10)[:, None] * 11 + np.arange(10)[None, :]
    i = i.ravel()
    PF = np.concatenate([np.column_stack([i, i + 1, i + 12]), np.column_stack([i, i + 12, i + 11])])
    plane_back = R.render(PV, PF, size=size, view="back")
    plane_front = R.render(PV, PF, size=size, view="front")
    out["plane_back_mean"] = float(plane_back[mask(plane_back)][:, :3].mean())
    out["plane_front_mean"] = float(plane_front[mask(plane_front)][:, :3].mean())

    try:
        R.render(np.zeros((3, 3)), np.array([[0, 1, 2]]), size=size)
        out["degenerate"] = "no error"
    except gl.RenderError as err:
        out["degenerate"] = str(err)

    def rss_mb():
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024

    B = trimesh.creation.icosphere(subdivisions=4)
    BV, BF = np.asarray(B.vertices), np.asarray(B.faces)
    rss = []
    for k in range(30):
        R.render(BV, BF, colors=BV[:, 0] + k, size=(160, 160))
        if k in (0, 14, 29):
            rss.append(rss_mb())
    out["rss_mb"] = rss

    path = os.path.join(sys.argv[1], "panel.png")
    fig = figures.panel(
        [(V, F), (V, F, V[:, 1], dict(view="iso")), hgt],
        titles=["grey", "height", "image"],
        suptitle="spheres",
        colorbar=dict(cmap="viridis", clip=(-1, 1), label="y"),
        size=(160, 160), path=path, dpi=100,
    )
    png = np.asarray(Image.open(path).convert("RGB"))
    out["panel_png"] = list(png.shape)
    out["panel_fig_px"] = (fig.get_size_inches() * 100).round().astype(int).tolist()[::-1]
    out["panel_nonwhite"] = float((png.min(axis=2) < 250).mean())
    out["panel_leftovers"] = sorted(os.listdir(sys.argv[1]))
    gl.close()
    out["cache_after_close"] = len(gl._renderers)
    print(json.dumps(out))
    """
)

# Hides the platform's library from PyOpenGL's loader (or from ctypes.util) before the first
# frame, and prints the error render() raised.
MISSING = textwrap.dedent(
    r"""
    import ctypes.util, json, sys
    import numpy as np
    from meshlap.report import colors, figures, gl
    from meshlap.report import render as R

    lib = {"egl": "EGL", "osmesa": "OSMesa"}[gl.PLATFORM]
    if sys.argv[1] == "find_library":  # the library is not installed at all
        real = ctypes.util.find_library
        ctypes.util.find_library = lambda name: None if name == lib else real(name)
    else:  # it is found, but loading it fails (broken or foreign install)
        real_init = ctypes.CDLL.__init__

        def refuse(self, name, *args, **kwargs):
            if name and f"lib{lib}" in str(name):
                raise OSError(f"{name}: cannot open shared object file (simulated)")
            real_init(self, name, *args, **kwargs)

        ctypes.CDLL.__init__ = refuse
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    try:
        R.render(V, np.array([[0, 1, 2]]), size=(32, 32))
        print(json.dumps({"error": None}))
    except gl.RenderError as err:
        print(json.dumps({"error": str(err), "suppressed": err.__suppress_context__,
                          "cause": repr(err.__cause__)}))
    """
)


def _run(script, platform, *args):
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    env["MESHLAP_GL"] = platform
    proc = subprocess.run(
        [sys.executable, "-c", script, *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


_measured = {}


@pytest.fixture
def m(request, tmp_path_factory):
    platform = request.param
    if platform not in _measured:
        _measured[platform] = _run(MEASURE, platform, str(tmp_path_factory.mktemp(platform)))
    return _measured[platform]


def _fit(pixel, color):
    """Brightness scale s and residual of pixel ~ s * color (RGB in [0, 1])."""
    p, c = np.asarray(pixel), np.asarray(color)[:3]
    s = float(p @ c / (c @ c))
    return s, float(np.linalg.norm(p - s * c))


def _where_in(pixel, cmap="viridis"):
    """Position t in [0, 1] of the colormap colour the pixel shows, and the fit's residual."""
    ts = np.linspace(0, 1, 256)
    fits = [_fit(pixel, c) for c in matplotlib.colormaps[cmap](ts)]
    ok = [(res, t) for t, (s, res) in zip(ts, fits, strict=True) if 0.6 <= s <= 1.03]
    res, t = min(ok) if ok else (np.inf, np.nan)
    return t, res


def _end(pixel):
    """0 or 1 if the pixel shows the colormap's low or high end (within 0.12 of it), else None."""
    t, res = _where_in(pixel)
    assert res < 0.05, f"{pixel} is not a shaded viridis colour (residual {res:.3f})"
    return 0 if t < 0.12 else 1 if t > 0.88 else None


VIRIDIS = matplotlib.colormaps["viridis"]
on_platforms = pytest.mark.parametrize("m", PLATFORMS, indirect=True)


@on_platforms
def test_white_background_and_image_format(m):
    assert m["platform"] in ("egl", "osmesa")
    assert m["shape"] == [160, 200, 4] and m["dtype"] == "uint8"
    assert all(c == [255, 255, 255, 255] for c in m["corners"])


@on_platforms
def test_sphere_covers_the_framed_disc(m):
    # framing: the unit sphere's silhouette spans fill = 85 % of the shorter side (160 px)
    r_px = 0.85 * 160 / 2
    expected = np.pi * r_px**2 / (200 * 160)
    assert m["cover_white"] == pytest.approx(expected, rel=0.03)
    assert m["cover_alpha"] == pytest.approx(expected, rel=0.03)


@on_platforms
def test_a_frame_drawn_again_is_reused_as_a_copy(m):
    assert m["memo_equal"] and not m["memo_other_field"]


@on_platforms
def test_transparent_background(m):
    assert m["alpha_corners"] == [0, 0]
    assert m["alpha_center"] == 255


@on_platforms
def test_height_field_shows_the_colormap_ends(m):
    assert _end(m["height_top"]) == 1
    assert _end(m["height_bottom"]) == 0
    assert _end(m["face_top"]) == 1  # a per-face field, the same picture


@on_platforms
def test_views_point_where_documented(m):
    # front: camera on +z, so +x is on the right; back flips it; top: +z at the image bottom
    assert _end(m["x_front_right"]) == 1
    assert _end(m["x_back_right"]) == 0
    assert _end(m["z_top_bottom"]) == 1
    # (azimuth 90, elevation 0) is the camera on +x: the centre shows the largest x
    assert _end(m["x_angles_right"]) == 1
    assert m["iso_vs_front"] > 10


@on_platforms
def test_nan_values_render_grey(m):
    r, g, b = m["nan_top"]
    assert max(r, g, b) - min(r, g, b) < 0.02 and 0.3 < r < 0.6
    r, g, b = m["nan_bottom"]
    assert max(r, g, b) - min(r, g, b) > 0.1  # still coloured where the field is finite


@on_platforms
def test_shading_options_change_the_picture(m):
    assert m["flat_vs_smooth"] > 1.0
    assert m["wire_darker"] > 3.0
    # an open plane seen from behind is lit like its front, not black
    assert m["plane_back_mean"] > 0.8 * m["plane_front_mean"] > 100


@on_platforms
def test_degenerate_mesh_is_an_error_not_a_blank_image(m):
    assert "rendered nothing" in m["degenerate"]


@on_platforms
def test_many_frames_do_not_grow_memory(m):
    first, middle, last = m["rss_mb"]
    assert last - first < 60  # MB over 30 frames of a 5k-face sphere
    assert last - middle < 15  # and no growth once OSMesa's context has been recycled
    assert m["cache_after_close"] == 0


@on_platforms
def test_panel_writes_a_print_png(m):
    h, w, _ = m["panel_png"]
    assert [h, w] == m["panel_fig_px"]
    assert w >= 3 * 160 and h >= 160
    assert m["panel_nonwhite"] > 0.1
    assert m["panel_leftovers"] == ["panel.png"]  # the temporary file was renamed away


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("mode", ["find_library", "loader"])
def test_missing_platform_is_one_line(platform, mode):
    got = _run(MISSING, platform, mode)
    msg = got["error"]
    assert msg is not None and "\n" not in msg
    assert got["suppressed"] and got["cause"] == "None"
    assert repr(platform) in msg
    if platform == "egl":
        assert "libegl1 libegl-mesa0 libgl1-mesa-dri libgl1" in msg and "MESHLAP_GL=osmesa" in msg
    else:
        assert "libosmesa6" in msg


# ------------------------------------------------------------------ no OpenGL needed below


def test_colorize_clips_then_normalises():
    rgba = colors.colorize([-10.0, -3.0, 0.0, 3.0, 10.0], cmap="viridis", clip=(-3, 3))
    assert rgba.shape == (5, 4)
    np.testing.assert_allclose(rgba[0], VIRIDIS(0.0))
    np.testing.assert_allclose(rgba[1], VIRIDIS(0.0))
    np.testing.assert_allclose(rgba[2], VIRIDIS(0.5))
    np.testing.assert_allclose(rgba[4], VIRIDIS(1.0))


def test_colorize_defaults_nan_and_constant():
    rgba = colors.colorize([2.0, np.nan, 4.0, np.inf])
    np.testing.assert_allclose(rgba[0], VIRIDIS(0.0))
    np.testing.assert_allclose(rgba[2], VIRIDIS(1.0))
    np.testing.assert_allclose(rgba[3], VIRIDIS(1.0))  # inf clips to the top
    np.testing.assert_allclose(rgba[1], [0.55, 0.55, 0.55, 1.0])
    np.testing.assert_allclose(colors.colorize([5.0, 5.0]), [VIRIDIS(0.5)] * 2)
    assert np.all(np.isfinite(colors.colorize([np.nan, np.nan])))
    with pytest.raises(ValueError, match="clip"):
        colors.colorize([1.0], clip=(1, 0))


def test_render_rejects_bad_input_before_any_opengl():
    from meshlap.errors import MeshError

    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(MeshError, match="^F: face index 3"):
        R.render(V, np.array([[0, 1, 3]]))
    with pytest.raises(MeshError, match="^V: 3 vertices with NaN"):
        R.render(V * np.nan, np.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="colors"):
        R.render(V, np.array([[0, 1, 2]]), colors=np.zeros(7))
    with pytest.raises(ValueError, match="view"):
        R.render(V, np.array([[0, 1, 2]]), view="sideways")
    with pytest.raises(MeshError, match="^F: no faces"):
        R.render(V, np.zeros((0, 3), dtype=np.int64))


def test_panel_of_images_layout_and_colorbar(tmp_path):
    img = np.full((120, 100, 4), 255, np.uint8)
    img[30:90, 20:80, :3] = (200, 30, 30)
    img[:10, :, 3] = 0  # transparent pixels show the white page
    path = tmp_path / "sub" / "fig.png"
    fig = figures.panel(
        [img] * 5,
        ncols=3,
        titles=list("abcde"),
        suptitle="five",
        colorbar=dict(cmap="magma", clip=(-3, 3), label="H"),
        size=(100, 120),
        path=path,
        dpi=100,
    )
    from PIL import Image

    png = np.asarray(Image.open(path).convert("RGB"))
    W, H = (fig.get_size_inches() * 100).round().astype(int)
    assert png.shape[:2] == (H, W)
    assert W > 3 * 100 and H > 2 * 120
    bar = fig.axes[-1]
    labels = [t.get_text() for t in bar.get_yticklabels()]
    assert labels == ["\u22123.0", "\u22121.5", "0.0", "1.5", "3.0"]
    assert bar.get_ylabel() == "H"
    # the colour bar's labels lie inside the figure
    fig.canvas.draw()
    assert bar.get_tightbbox(fig.canvas.get_renderer()).x1 <= W
    with pytest.raises(ValueError, match="titles"):
        figures.panel([img, img], titles=["one"])


def test_save_png_is_atomic_and_checks_type(tmp_path):
    from PIL import Image

    img = np.zeros((4, 5, 4), np.uint8)
    img[..., 3] = 255
    p = figures.save_png(tmp_path / "a.png", img)
    assert np.asarray(Image.open(p)).shape == (4, 5, 4)
    assert sorted(os.listdir(tmp_path)) == ["a.png"]
    with pytest.raises(ValueError, match="uint8"):
        figures.save_png(tmp_path / "b.png", img.astype(float))


# ---------------------------------------------------------------------------------------------
# show: inline frames in a notebook, pyrender's viewer in a process of its own


def test_show_displays_the_views_side_by_side_and_opens_no_window_headless(monkeypatch):
    from meshlap import shapes

    V, F = shapes.sphere(radius=1.0, subdivisions=2)
    shown, opened = [], []
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(R, "_display_inline", lambda img: shown.append(img) or True)
    monkeypatch.setattr(R, "_open_viewer", lambda *a: opened.append(a))
    assert R.show(V, F, colors=V[:, 1], views=("front", "top", "iso"), size=(120, 100)) is None
    (strip,) = shown
    assert strip.shape == (100, 360, 4) and strip.dtype == np.uint8
    frames = np.split(strip, 3, axis=1)
    for frame in frames:  # each third is a drawn frame: mesh in the middle, white corners
        assert (frame[0, 0] == 255).all() and (frame[50, 60, :3] < 250).any()
    assert not np.array_equal(frames[0], frames[1])  # front and top differ
    assert opened == []
    with pytest.raises(R.RenderError, match="no display for pyrender's viewer"):
        R.show(V, F, viewer=True)
    with pytest.raises(ValueError, match="viewer: 'yes'"):
        R.show(V, F, viewer="yes")


def test_show_opens_the_viewer_when_a_display_is_present(monkeypatch, tmp_path):
    from meshlap import shapes

    V, F = shapes.sphere(radius=1.0, subdivisions=1)
    calls = []

    class FakePopen:
        def __init__(self, cmd, env, **kw):
            calls.append((cmd, env))

    monkeypatch.setenv("DISPLAY", ":99")
    monkeypatch.setenv("PYOPENGL_PLATFORM", "egl")
    monkeypatch.setattr(R, "_display_inline", lambda img: True)
    monkeypatch.setattr(R.subprocess, "Popen", FakePopen)
    R.show(V, F, colors=V[:, 0], views=["front"], size=(64, 64))
    ((cmd, env),) = calls
    assert cmd[:2] == [sys.executable, "-c"] and "pyrender.Viewer(" in cmd[2]
    assert "PYOPENGL_PLATFORM" not in env  # the window needs the window system's GL
    data = np.load(cmd[3])
    np.testing.assert_array_equal(data["V"], V)
    np.testing.assert_array_equal(data["F"], F)
    expected = colors.colorize(V[:, 0])[:, :3]
    np.testing.assert_array_equal(data["rgb"], expected)
    assert str(data["per"]) == "vertex" and list(data["size"]) == [64, 64]
    os.unlink(cmd[3])


def test_show_outside_a_notebook_without_display_says_so(monkeypatch):
    from meshlap import shapes

    V, F = shapes.sphere(radius=1.0, subdivisions=1)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.warns(UserWarning, match="not in a notebook and no display"):
        R.show(V, F, views=["front"], size=(32, 32))


SHOW_IN_KERNEL = """
import sys, nbclient, nbformat
nb = nbformat.v4.new_notebook()
nb.cells = [nbformat.v4.new_code_cell(
    "from meshlap import shapes\\nfrom meshlap.report.render import show\\n"
    "V, F = shapes.sphere(radius=1.0, subdivisions=2)\\n"
    "show(V, F, colors=V[:, 2], views=['front', 'iso'], size=(200, 150))")]
nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
nbclient.NotebookClient(nb, timeout=120, kernel_name="python3").execute()
nbformat.write(nb, sys.argv[1])
"""


def test_show_in_a_jupyter_kernel_puts_one_png_in_the_cell_output(tmp_path):
    import base64
    import io

    import nbformat
    from PIL import Image

    # the kernel runs from a process of its own: finding it imports ipykernel, which would make
    # this test process look like a notebook to code that checks
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    path = tmp_path / "show.ipynb"
    proc = subprocess.run([sys.executable, "-c", SHOW_IN_KERNEL, str(path)], env=env,
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stderr[-2000:]
    (out,) = nbformat.read(path, as_version=4).cells[0].outputs
    assert out.output_type == "display_data"
    img = Image.open(io.BytesIO(base64.b64decode(out["data"]["image/png"])))
    assert img.size == (400, 150)
    assert np.asarray(img.convert("RGB")).std() > 10  # drawn, not blank


VIEWER_SCRIPT = """
import sys, time
from meshlap import shapes
from meshlap.report import render as R
V, F = shapes.torus()
procs = []
start = R._open_viewer
R._open_viewer = lambda *a: procs.append(start(*a))
R.show(V, F, colors=V[:, 2], views=["front"], size=(320, 240), viewer=True)
time.sleep(6)
print("alive" if procs[0].poll() is None else f"exited {procs[0].returncode}")
procs[0].terminate()
procs[0].wait()
"""


@pytest.mark.skipif(not (shutil.which("xvfb-run") and shutil.which("Xvfb")),
                    reason="no Xvfb (apt-get install xvfb) to give pyrender's viewer a display")
def test_show_opens_pyrenders_viewer_on_a_display():
    proc = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 640x480x24", sys.executable, "-c",
                           VIEWER_SCRIPT], capture_output=True, text=True, timeout=120)
    assert proc.stdout.strip() == "alive", proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
