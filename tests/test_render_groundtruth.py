"""The ground-truth cache: miss, hit, keys, and corrupt files rebuilt rather than used."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bandlimit.render.groundtruth import (
    GroundTruthCache, cache_dir, cache_key, decode, encode, ground_truth,
)
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE
from bandlimit.shaders import builtin_path

CHECKER = builtin_path("checker2").read_text()  # type: ignore[union-attr]
VIEW = SCENE.train[1]
N, SPP = 32, 32


def _truth(cache: GroundTruthCache, seed: int = 1) -> np.ndarray:
    return ground_truth(Renderer(CHECKER, N), VIEW, SPP, seed, cache=cache)


def test_miss_then_hit_returns_the_identical_image(tmp_path: Path) -> None:
    cache = GroundTruthCache(tmp_path)
    first = _truth(cache)
    assert (cache.hits, cache.misses) == (0, 1)
    files = list(tmp_path.iterdir())
    assert len(files) == 1 and files[0].name.startswith("gt-")  # no temporary file left
    again = _truth(cache)
    assert (cache.hits, cache.misses) == (1, 1)
    assert again.tobytes() == first.tobytes()
    direct = Renderer(CHECKER, N).render(VIEW, Sampling("gaussian", SPP, 1))
    assert direct.tobytes() == first.tobytes()


def test_the_key_holds_everything_that_changes_pixels() -> None:
    base = dict(source=CHECKER, view=VIEW, sampling=Sampling("gaussian", SPP, 1), resolution=(N, N))
    variants = [
        dict(base, source=CHECKER + "\n"), dict(base, view=SCENE.train[2]),
        dict(base, sampling=Sampling("gaussian", SPP, 2)),
        dict(base, sampling=Sampling("gaussian", 2 * SPP, 1)),
        dict(base, sampling=Sampling("gaussian", SPP, 1, sigma=0.5)),
        dict(base, sampling=Sampling("stratified", 36, 1)), dict(base, resolution=(N, 2 * N)),
    ]
    names = {cache_key(**v).name for v in variants} | {cache_key(**base).name}  # type: ignore[arg-type]
    assert len(names) == len(variants) + 1
    assert cache_key(**base).name == cache_key(**base).name  # type: ignore[arg-type]
    with_uniform = cache_key(**base, uniforms={"gain": 0.5}).name  # type: ignore[arg-type]
    texture = np.zeros((2, 2, 4), np.uint8)
    with_texture = cache_key(**base, textures={"t": texture}).name  # type: ignore[arg-type]
    texture[0, 0, 0] = 1
    assert len({with_uniform, with_texture, cache_key(**base, textures={"t": texture}).name,  # type: ignore[arg-type]
                cache_key(**base).name}) == 4  # type: ignore[arg-type]


@pytest.mark.parametrize("damage", ["truncate", "garble_payload", "garble_header", "empty",
                                    "other_key"])
def test_a_damaged_file_is_rebuilt_not_used(tmp_path: Path, damage: str) -> None:
    cache = GroundTruthCache(tmp_path)
    good = _truth(cache)
    (path,) = tmp_path.iterdir()
    data = bytearray(path.read_bytes())
    if damage == "truncate":
        data = data[: len(data) - 100]
    elif damage == "garble_payload":
        data[-7] ^= 0x40
    elif damage == "garble_header":
        data[20] ^= 0x01
    elif damage == "empty":
        data = bytearray()
    else:  # a valid entry, but for another image
        key = cache_key(CHECKER, SCENE.train[0], Sampling("gaussian", SPP, 1), (N, N))
        data = bytearray(encode(key, good + 0.25))
    path.write_bytes(bytes(data))
    rebuilt = _truth(cache)
    assert (cache.hits, cache.misses) == (0, 2)
    assert rebuilt.tobytes() == good.tobytes()
    assert _truth(cache).tobytes() == good.tobytes() and cache.hits == 1  # the repaired file


def test_decode_checks_shape_against_payload() -> None:
    key = cache_key(CHECKER, VIEW, Sampling("gaussian", SPP, 1), (N, N))
    blob = encode(key, np.zeros((4, 4, 3), np.float32))
    assert decode(key, blob) is not None
    magic, header, payload = blob.split(b"\n", 2)
    meta = json.loads(header)
    meta["shape"] = [4, 4, 4]  # a header that lies about the shape (checksum still right)
    assert decode(key, magic + b"\n" + json.dumps(meta).encode() + b"\n" + payload) is None


def test_cache_dir_follows_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("BANDLIMIT_CACHE", str(tmp_path / "c"))
    assert cache_dir() == tmp_path / "c"
    assert cache_dir(tmp_path / "x") == tmp_path / "x"
    monkeypatch.delenv("BANDLIMIT_CACHE")
    assert cache_dir() == Path.home() / ".cache" / "bandlimit"
    _truth(GroundTruthCache(tmp_path / "c2"))
    assert any((tmp_path / "c2").iterdir())
