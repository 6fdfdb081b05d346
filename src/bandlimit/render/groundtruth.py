"""Ground-truth images: the original shader with many Gaussian samples per pixel (by default
`defaults.GROUND_TRUTH_SPP`, 2048), cached on disk; with a shutter, time-supersampled too.

A cache entry is one view's image, keyed by everything that changes its pixels: the shader
text, the view, the sampling (kind, spp, seed, σ), the resolution, user uniforms and textures,
and the file format version. The view's key names its geometry (`View.key`), so an object's
truth — four channels, alpha its coverage — never answers for the plane's or another
object's. Entries live in `$BANDLIMIT_CACHE` (default
`~/.cache/bandlimit`) as `gt-<key hash>.bin`: a magic line, a JSON header (key, shape, SHA-256
of the payload) and the raw float32 pixels. Writes are atomic (temporary file, fsync,
rename); a file that is truncated, garbled or written for another key fails its checks and is
rendered again and replaced, never used.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bandlimit.defaults import GROUND_TRUTH_SEED, GROUND_TRUTH_SPP, SIGMA
from bandlimit.diagnostics import BandlimitError
from bandlimit.files import write_atomic
from bandlimit.render.quad import UniformValue
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import View
from bandlimit.sources import SCREEN_RESOLUTION, screen_space

FORMAT_VERSION = 1
_MAGIC = b"BANDLIMIT-GT\n"
_WARNED: set[Path] = set()  # cache directories already warned about in this process


def cache_dir(override: str | os.PathLike[str] | None = None) -> Path:
    """`override`, else `$BANDLIMIT_CACHE`, else `~/.cache/bandlimit`."""
    if override is not None:
        return Path(override)
    env = os.environ.get("BANDLIMIT_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "bandlimit"


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _uniform_text(value: UniformValue) -> object:
    if isinstance(value, np.ndarray):
        return [value.dtype.str, list(value.shape), _digest(np.ascontiguousarray(value).tobytes())]
    return list(value) if isinstance(value, tuple) else value


@dataclass(frozen=True)
class CacheKey:
    text: str  # canonical JSON of everything the pixels depend on

    @property
    def name(self) -> str:
        return f"gt-{_digest(self.text.encode())[:32]}.bin"


def cache_key(source: str, view: View, sampling: Sampling, resolution: tuple[int, int],
              uniforms: Mapping[str, UniformValue] | None = None,
              textures: Mapping[str, np.ndarray] | None = None) -> CacheKey:
    fields = {
        "format": FORMAT_VERSION,
        "shader": _digest(source.encode()),
        "view": view.key(),
        "sampling": sampling.key(),
        "resolution": list(resolution),
        "uniforms": {k: _uniform_text(v) for k, v in sorted((uniforms or {}).items())},
        "textures": {k: _uniform_text(np.asarray(v)) for k, v in sorted((textures or {}).items())},
    }
    if screen_space(source):  # the plane mapping changes its pixels (other keys unchanged)
        fields["screen"] = SCREEN_RESOLUTION
    return CacheKey(json.dumps(fields, sort_keys=True))


def encode(key: CacheKey, image: np.ndarray) -> bytes:
    payload = np.ascontiguousarray(image, dtype=np.float32).tobytes()
    header = {"key": key.text, "shape": list(image.shape), "sha256": _digest(payload)}
    return _MAGIC + json.dumps(header).encode() + b"\n" + payload


def decode(key: CacheKey, data: bytes) -> np.ndarray | None:
    """The cached image, or None when the file is not a complete, intact entry for `key`."""
    if not data.startswith(_MAGIC):
        return None
    head, sep, payload = data[len(_MAGIC):].partition(b"\n")
    if not sep:
        return None
    try:
        header = json.loads(head)
        shape = tuple(int(n) for n in header["shape"])
        ok = header["key"] == key.text and header["sha256"] == _digest(payload)
    except (ValueError, KeyError, TypeError):
        return None
    if not ok or len(payload) != 4 * int(np.prod(shape)):
        return None
    return np.frombuffer(payload, dtype=np.float32).reshape(shape).copy()


class GroundTruthCache:
    """Load-or-render of cached images in one directory; counts hits and misses."""

    def __init__(self, directory: str | os.PathLike[str] | None = None) -> None:
        self.directory = cache_dir(directory)
        self.hits = 0
        self.misses = 0

    def path(self, key: CacheKey) -> Path:
        return self.directory / key.name

    def load(self, key: CacheKey) -> np.ndarray | None:
        path = self.path(key)
        try:
            if not stat.S_ISREG(path.stat().st_mode):  # a FIFO would block the read
                return None
            data = path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as exc:  # unreadable entry or directory: render instead
            self._warn(exc)
            return None
        return decode(key, data)

    def store(self, key: CacheKey, image: np.ndarray) -> None:
        """Write one entry; a cache that cannot be written (read-only, full, not a
        directory) is warned about once and the run goes on without it."""
        try:
            write_atomic(self.path(key), encode(key, image))
        except (OSError, BandlimitError) as exc:
            self._warn(exc)

    def _warn(self, exc: Exception) -> None:
        if self.directory in _WARNED:
            return
        _WARNED.add(self.directory)
        what = exc.diagnostics[0].message if isinstance(exc, BandlimitError) and \
            exc.diagnostics else getattr(exc, "strerror", None) or str(exc)
        print(f"warning: the ground-truth cache {self.directory} cannot be used ({what}); "
              "going on without it (set BANDLIMIT_CACHE to a writable directory)",
              file=sys.stderr)

    def get(self, key: CacheKey, render: Callable[[], np.ndarray]) -> tuple[np.ndarray, bool]:
        """The cached image and True, or `render()`'s, stored, and False."""
        image = self.load(key)
        if image is not None:
            self.hits += 1
            return image, True
        self.misses += 1
        image = np.ascontiguousarray(render(), dtype=np.float32)
        self.store(key, image)
        return image, False


def ground_truth(renderer: Renderer, view: View, spp: int = GROUND_TRUTH_SPP,
                 seed: int = GROUND_TRUTH_SEED,
                 sigma: float = SIGMA, cache: GroundTruthCache | None = None,
                 on_chunk: Callable[[int], None] | None = None,
                 shutter: float = 0.0) -> np.ndarray:
    """One view of `renderer`'s shader with `spp` Gaussian samples per pixel, from the cache
    when it holds it. `on_chunk(samples)` reports progress (all `spp` at once on a hit).
    `shutter` T > 0: each sample also at its own time in [t0 − T/2, t0 + T/2] of the shader's
    time uniform (stratified; `sampling.py`), the motion-blurred truth (its key says so)."""
    sampling = Sampling("gaussian", spp, seed, sigma, shutter)
    key = cache_key(renderer.source, view, sampling, (renderer.width, renderer.height),
                    renderer.uniforms, renderer.textures)
    cache = cache or GroundTruthCache()
    image, hit = cache.get(key, lambda: renderer.render(view, sampling, on_chunk))
    if hit and on_chunk:
        on_chunk(spp)
    return image
