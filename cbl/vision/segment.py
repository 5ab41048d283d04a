"""Foreground blobs by background subtraction (section 7.1.1, as on Dexter).

A pixel is foreground when its colour differs from the empty-scene image of the same camera
pose by more than a threshold in some channel. The blob (the "blobject") is the largest
8-connected foreground component; smaller specks are dropped. Connected components are found
on horizontal runs with a union-find, in plain numpy and Python (a few hundred runs per image).
"""

from __future__ import annotations

import numpy as np

DEFAULT_THRESHOLD = 12     # max per-channel |difference| [0-255] that counts as foreground
DEFAULT_MIN_AREA_PX = 30   # smaller blobs are noise, not an object


def foreground_mask(rgb: np.ndarray, background_rgb: np.ndarray,
                    threshold: int = DEFAULT_THRESHOLD) -> np.ndarray:
    """(H, W) bool: pixels whose colour differs from the background by more than ``threshold``."""
    if rgb.shape != background_rgb.shape:
        raise ValueError(f"image {rgb.shape} and background {background_rgb.shape} differ")
    diff = np.abs(rgb.astype(np.int16) - background_rgb.astype(np.int16))
    # the largest of the channels, pairwise: a reduction over a last axis of 3 is five times slower
    return np.maximum(np.maximum(diff[..., 0], diff[..., 1]), diff[..., 2]) > threshold


def _runs(mask: np.ndarray) -> list[tuple[int, int, int]]:
    """(row, start col, end col exclusive) of each horizontal run of True."""
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = mask
    edges = np.diff(padded, axis=1)
    rows_s, cols_s = np.nonzero(edges == 1)
    rows_e, cols_e = np.nonzero(edges == -1)
    return list(zip(rows_s.tolist(), cols_s.tolist(), cols_e.tolist()))


def largest_component(mask: np.ndarray) -> np.ndarray:
    """The largest 8-connected component of ``mask`` (all False if the mask is empty)."""
    runs = _runs(mask)
    out = np.zeros_like(mask, dtype=bool)
    if not runs:
        return out
    parent = list(range(len(runs)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    by_row: dict[int, list[int]] = {}
    for i, (r, _, _) in enumerate(runs):
        by_row.setdefault(r, []).append(i)
    for i, (r, s, e) in enumerate(runs):
        for j in by_row.get(r - 1, ()):
            _, s2, e2 = runs[j]
            if s2 <= e and s <= e2:  # overlap including diagonal neighbours (8-connected)
                a, b = find(i), find(j)
                if a != b:
                    parent[a] = b
    area: dict[int, int] = {}
    for i, (_, s, e) in enumerate(runs):
        root = find(i)
        area[root] = area.get(root, 0) + e - s
    best = max(area, key=area.get)
    for i, (r, s, e) in enumerate(runs):
        if find(i) == best:
            out[r, s:e] = True
    return out


def blob_mask(rgb: np.ndarray, background_rgb: np.ndarray, *,
              threshold: int = DEFAULT_THRESHOLD,
              min_area_px: int = DEFAULT_MIN_AREA_PX) -> np.ndarray | None:
    """The foreground blob of an image against its background, or None if there is none."""
    blob = largest_component(foreground_mask(rgb, background_rgb, threshold))
    if int(blob.sum()) < min_area_px:
        return None
    return blob
