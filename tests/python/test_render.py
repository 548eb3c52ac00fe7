# biped9.render_frame and biped9.render: a run's frame is the pixels of biped9 render's PNG of
# the run's CSV at that time (decoded here), its animation the bytes of biped9 render's WebP.
import struct
import zlib

import numpy as np
import pytest

import biped9
from conftest import cli

WIDTH, HEIGHT, FPS = 160, 90, 5  # small frames: pixels, pixels, frames per second


def read_png(path):
    """An 8-bit RGB PNG (what biped9 writes) as an array height × width × 3."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            assert (depth, color) == (8, 2)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(height, 1 + 3 * width)
    return unfilter(raw).reshape(height, width, 3)


def unfilter(raw):
    """The PNG rows without their filter bytes, each filter (0 to 4) undone."""
    out = np.zeros((raw.shape[0], raw.shape[1] - 1), np.int32)
    for y, (kind, row) in enumerate(zip(raw[:, 0], raw[:, 1:].astype(np.int32))):
        up = out[y - 1] if y else np.zeros_like(row)
        line = out[y]
        for x in range(len(row)):
            left = line[x - 3] if x >= 3 else 0
            corner = up[x - 3] if x >= 3 else 0
            if kind == 0:
                predictor = 0
            elif kind == 1:
                predictor = left
            elif kind == 2:
                predictor = up[x]
            elif kind == 3:
                predictor = (left + up[x]) // 2
            else:
                p = left + up[x] - corner
                pa, pb, pc = abs(p - left), abs(p - up[x]), abs(p - corner)
                predictor = left if pa <= pb and pa <= pc else (up[x] if pb <= pc else corner)
            line[x] = (row[x] + predictor) & 0xFF
    return out.astype(np.uint8)


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    folder = tmp_path_factory.mktemp("render")
    cli("simulate", "--scenario", "walk", "--csv", str(folder / "walk.csv"), "--quiet")
    return biped9.simulate("walk"), folder


def test_a_frame_is_biped9_renders_png(walk):
    run, folder = walk
    cli("render", "--csv", str(folder / "walk.csv"), "--scenario", "walk", "--out",
        str(folder / "frames"), "--width", str(WIDTH), "--height", str(HEIGHT), "--fps", str(FPS))
    t0 = run.columns["t"][0]
    for k in [0, 7, 20]:
        image = biped9.render_frame(run, t0 + k / FPS, width=WIDTH, height=HEIGHT)
        assert image.shape == (HEIGHT, WIDTH, 3) and image.dtype == np.uint8
        np.testing.assert_array_equal(image, read_png(folder / "frames" / f"frame_{k:05d}.png"))
    assert not np.array_equal(biped9.render_frame(run, t0, WIDTH, HEIGHT),
                              biped9.render_frame(run, t0 + 1, WIDTH, HEIGHT))


def test_an_animation_is_biped9_renders_webp(walk):
    run, folder = walk
    done = cli("render", "--csv", str(folder / "walk.csv"), "--scenario", "walk", "--out",
               str(folder / "cli.webp"), "--width", str(WIDTH), "--height", str(HEIGHT), "--fps",
               str(FPS))
    frames = biped9.render(run, folder / "py.webp", width=WIDTH, height=HEIGHT, fps=FPS)
    assert done.stdout.startswith(f"wrote {frames} frames ")
    assert (folder / "py.webp").read_bytes() == (folder / "cli.webp").read_bytes()


def test_bad_input_names_the_argument(walk, tmp_path):
    run, _ = walk
    with pytest.raises(biped9.InputError, match="^width: must be a whole number from 1 to 8192$"):
        biped9.render_frame(run, width=0)
    with pytest.raises(biped9.InputError, match="^t: must be within the run's"):
        biped9.render_frame(run, t=-1)
    with pytest.raises(biped9.InputError, match="does not end in .webp"):
        biped9.render(run, tmp_path / "x.png")
    with pytest.raises(biped9.InputError, match="^fps: must be above 0"):
        biped9.render(run, tmp_path / "x.webp", fps=0)
    assert list(tmp_path.iterdir()) == []
