"""The Python binding end to end on a small generated volume (run by CTest)."""
import multiprocessing
import sys

import numpy as np

import dscseg


def _child_labels(image, spacing):
    return dscseg.segment(image, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), threads=2)["labelmap"]


def main():
    n = 32
    k, j, i = np.mgrid[0:n, 0:n, 0:n]
    truth = np.zeros((n, n, n), np.uint8)
    truth[((i - 14) ** 2 + (j - 16) ** 2 + (k - 15) ** 2) < 8 ** 2] = 2
    truth[(i > 20) & (j > 6) & (j < 26) & (k > 4) & (k < 28) & (truth == 0)] = 1
    rng = np.random.default_rng(3)
    image = truth.astype(np.float32) / 2 + rng.normal(0, 0.1, truth.shape).astype(np.float32)
    spacing = (0.9, 1.0, 1.2)
    out = dscseg.segment(image, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0))
    correct = float(np.mean(out["labelmap"] == truth))
    assert out["labelmap"].shape == image.shape, out["labelmap"].shape
    assert correct > 0.97, f"correct voxels {correct:.4f}"
    p, t = out["points"], out["tetrahedra"]
    e = p[t[:, 1:]] - p[t[:, [0]]]
    det = np.einsum("ij,ij->i", e[:, 0], np.cross(e[:, 1], e[:, 2]))
    assert np.all(det > 0), "every tetrahedron positively oriented"
    lo, hi = p.min(axis=0), p.max(axis=0)
    box = np.array([n * s for s in spacing])
    assert np.allclose(hi - lo, box), (lo, hi)
    assert np.allclose(lo, np.array([5.0, -2.0, 1.0]) - 0.5 * np.array(spacing))
    assert abs(det.sum() / 6 - box.prod()) < 1e-6 * box.prod(), "the mesh tiles the box"
    assert len(out["labels"]) == len(t) and set(np.unique(out["labels"])) == {0, 1, 2}
    assert out["means"][0] < out["means"][1] < out["means"][2]
    # fairing=False keeps the interface vertices where the iterations left them.
    raw = dscseg.segment(image, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), fairing=False)
    assert float(np.mean(raw["labelmap"] == truth)) > 0.97
    assert raw["points"].shape != p.shape or not np.array_equal(raw["points"], p), "fairing moved nothing"
    # A sharp image of low noise: sampled at the nearest voxel, 2-voxel edges; forced otherwise.
    voxel = float(np.prod(spacing)) ** (1.0 / 3.0)
    assert out["sampling"] == "nearest" and abs(out["edge_length_used"] - 2 * voxel) < 1e-9, (out["sampling"], out["edge_length_used"])
    lin = dscseg.segment(image, phases=3, spacing=spacing, sampling="linear", edge_length=3.0)
    assert lin["sampling"] == "linear" and abs(lin["edge_length_used"] - 3.0) < 1e-9
    assert float(np.mean(lin["labelmap"] == truth)) > 0.97
    # The same mesh for any thread count.
    one = dscseg.segment(image, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), threads=1)
    two = dscseg.segment(image, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), threads=2)
    assert np.array_equal(one["points"], two["points"]) and np.array_equal(one["tetrahedra"], two["tetrahedra"])
    assert np.array_equal(one["labels"], two["labels"]) and np.array_equal(one["labelmap"], two["labelmap"])
    # A process forked after a run (multiprocessing's default on Linux) has none of the
    # parent's worker threads: its runs go on one thread, with the same result.
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(1) as pool:
        child = pool.apply_async(_child_labels, (image, spacing)).get(timeout=120)
    assert np.array_equal(child, two["labelmap"]), "a forked child segments as the parent does"
    try:
        dscseg.segment(image, threads=-1)
        raise AssertionError("a negative thread count must be refused")
    except ValueError:
        pass
    try:
        dscseg.segment(image, sampling="cubic")
        raise AssertionError("an unknown sampling must be refused")
    except ValueError:
        pass
    try:
        dscseg.segment(np.zeros((4, 4), np.float32))
        raise AssertionError("a 2-D array must be refused")
    except ValueError:
        pass
    try:
        dscseg.segment(image, phases=1)
        raise AssertionError("one phase must be refused")
    except ValueError:
        pass
    # The CLI's input checks: no NaN or infinity, some contrast, [0, 1] without rescaling.
    for bad, kwargs in [(np.zeros((10, 10, 10), np.float32), {}),
                        (np.full((10, 10, 10), np.nan, np.float32), {}),
                        (np.full((10, 10, 10), np.inf, np.float32), {}),
                        (np.full((10, 10, 10), 0.5, np.float32), {"rescale": False}),
                        (image * 100.0, {"rescale": False})]:
        try:
            dscseg.segment(bad, **kwargs)
            raise AssertionError(f"a bad image must be refused ({kwargs})")
        except ValueError:
            pass
    # --phases auto: the three phases of this image.
    auto = dscseg.segment(image, phases=0, spacing=spacing)
    assert auto["phases"] == 3, auto["phases"]
    assert auto["warnings"] == [], auto["warnings"]
    print(f"python binding: {len(t)} tetrahedra, {correct * 100:.2f} % correct voxels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
