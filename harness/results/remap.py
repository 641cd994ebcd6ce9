"""Conservative remapping of cell fields between uniform rectilinear grids of one slot, so
that two cases on different meshes can be compared cell by cell on a common grid.

A field is indexed [iy, ix] (as in metrics.py). Each target cell takes the overlap-weighted
mean of the source cells it covers: exact for equal grids, and it keeps the field's
integral (sum times cell area) for any pair of grids.
"""

from __future__ import annotations

import numpy as np


def overlap_weights(n_from: int, n_to: int) -> np.ndarray:
    """W[i_to, i_from] = length of cell i_to overlapping cell i_from / length of cell i_to,
    for n_from and n_to uniform cells over the same interval. Each row sums to 1."""
    if n_from < 1 or n_to < 1:
        raise ValueError(f"cell counts must be at least 1, got {n_from} and {n_to}")
    # In units of 1 / (n_from n_to) of the interval every edge is a whole number, so the
    # overlaps are exact integers and equal grids give the identity exactly.
    i_from = np.arange(n_from, dtype=np.int64)[None, :]
    i_to = np.arange(n_to, dtype=np.int64)[:, None]
    low = np.maximum(i_from * n_to, i_to * n_from)
    high = np.minimum((i_from + 1) * n_to, (i_to + 1) * n_from)
    return np.clip(high - low, 0, None) / n_from  # a target cell is n_from units long


def remap(field: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The (ny, nx) field on a (ny', nx') grid over the same slot."""
    field = np.asarray(field, dtype=float)
    if field.ndim != 2:
        raise ValueError(f"a field to remap is 2-D [iy, ix], got shape {field.shape}")
    if field.shape == tuple(shape):
        return field.copy()
    wy = overlap_weights(field.shape[0], shape[0])
    wx = overlap_weights(field.shape[1], shape[1])
    return wy @ field @ wx.T


def common_shape(a: tuple[int, ...], b: tuple[int, ...]) -> tuple[int, int]:
    """The coarser of two grids in each direction: where both fields are resolved."""
    return min(a[0], b[0]), min(a[1], b[1])


def on_common_grid(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Both fields remapped onto their common (coarser) grid."""
    shape = common_shape(np.shape(a), np.shape(b))
    return remap(a, shape), remap(b, shape)
