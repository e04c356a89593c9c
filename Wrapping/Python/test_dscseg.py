"""The Python binding end to end on a small generated volume (run by CTest)."""
import multiprocessing
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import xml.etree.ElementTree as ET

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
    # thin_layers=True refines around a sheet one voxel thick, and the stats count its voxels.
    sheet = np.zeros((n, n, n), np.uint8)
    sheet[:, :, 17:] = 2
    sheet[:, :, 16] = 1
    noisy = sheet.astype(np.float32) / 2 + rng.normal(0, 0.05, sheet.shape).astype(np.float32)
    plain = dscseg.segment(noisy, phases=3)
    refined = dscseg.segment(noisy, phases=3, thin_layers=True)
    assert plain["stats"]["thin_layer_voxels"] == 0
    assert refined["stats"]["thin_layer_voxels"] > 0, refined["stats"]["thin_layer_voxels"]
    kept = [float(np.mean(r["labelmap"][sheet == 1] == 1)) for r in (plain, refined)]
    assert kept[1] > kept[0] + 0.15, kept  # 0.38 without, 0.74 with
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
    # The CLI's rescalings: the same image in Hounsfield-like units through a fixed window
    # gives the min-max run's mesh; percentiles clamp outliers.
    hu = image * 2000.0 - 1000.0
    lo, hi = float(hu.min()), float(hu.max())
    windowed = dscseg.segment(hu, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), rescale="window", window=(lo, hi))
    minmax = dscseg.segment(hu, phases=3, spacing=spacing, origin=(5.0, -2.0, 1.0), rescale="minmax")
    assert np.array_equal(windowed["labelmap"], minmax["labelmap"])
    spiked = image.copy()
    spiked[0, 0, 0] = 50.0  # one hot pixel
    robust = dscseg.segment(spiked, phases=3, spacing=spacing, rescale="percentile", percentiles=(0.5, 99.5))
    assert float(np.mean(robust["labelmap"] == truth)) > 0.97
    for kwargs in [{"rescale": "cubic"}, {"rescale": "window"}, {"rescale": "minmax", "window": (0, 1)},
                   {"rescale": 3}, {"rescale": "percentile", "percentiles": (60, 40)}]:
        try:
            dscseg.segment(image, **kwargs)
            raise AssertionError(f"a bad rescaling must be refused ({kwargs})")
        except ValueError:
            pass
    # --phases auto: the three phases of this image.
    auto = dscseg.segment(image, phases=0, spacing=spacing)
    assert auto["phases"] == 3, auto["phases"]
    assert auto["warnings"] == [], auto["warnings"]
    check_measurements_and_exports(out, box)
    check_probability_maps(truth, spacing)
    check_initial_labels(image, truth, spacing)
    check_blur()
    check_orientation_maps()
    check_progress_and_interrupt(image, spacing)
    check_defaults_agree_with_the_command_line()
    print(f"python binding: {len(t)} tetrahedra, {correct * 100:.2f} % correct voxels")
    return 0


def check_measurements_and_exports(out, box):
    m = out["measurements"]
    assert abs(sum(m["volumes"]) - box.prod()) < 1e-6 * box.prod(), "the phases' volumes fill the box"
    assert all(area > 0 for _, _, area in m["interface_areas"]), m["interface_areas"]
    assert {(a, b) for a, b, _ in m["interface_areas"]} >= {(0, 2), (0, 1)}, m["interface_areas"]
    assert abs(sum(length for _, length in m["junction_lengths"]) - m["junction_length"]) < 1e-9
    assert m["components"][2] == 1, m["components"]
    assert out["stats"]["iterations"] == out["iterations"] and out["stats"]["phases"] == 3
    assert out["stats"]["memory_estimate_mb"] > 0, out["stats"]
    mesh = dscseg.to_meshio(out)
    assert len(mesh.cells[0].data) == len(out["tetrahedra"]) and mesh.cells[0].type == "tetra"
    assert list(mesh.cell_data["labels"][0]) == list(out["labels"])
    import meshio
    with tempfile.TemporaryDirectory() as d:
        dscseg.write(out, os.path.join(d, "m.vtu"), phase_names=["air", "tissue", "bone"])
        # .vtu as Slicer and ParaView read it (VTK's reader; meshio 5 cannot read appended raw data).
        import vtk
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(d, "m.vtu"))
        reader.Update()
        grid = reader.GetOutput()
        assert grid.GetNumberOfCells() == len(out["tetrahedra"]), grid.GetNumberOfCells()
        assert grid.GetCellData().GetArray("labels").GetRange() == (0.0, 2.0)
        # Named phases keep the palette's colours, one per label, as the command line's.
        colours = grid.GetCellData().GetArray("colors")
        cell_labels = grid.GetCellData().GetArray("labels")
        by_label = {int(cell_labels.GetTuple1(t)): colours.GetTuple4(t) for t in range(grid.GetNumberOfCells())}
        assert len(set(by_label.values())) == 3, by_label
        dscseg.write(out, os.path.join(d, "m.msh"))
        back = meshio.read(os.path.join(d, "m.msh"))
        assert len(back.cells_dict["tetra"]) == len(out["tetrahedra"])
        for bad in [os.path.join(d, "m.xyz"), os.path.join(d, "no", "such", "dir", "m.vtu")]:
            try:
                dscseg.write(out, bad)
                raise AssertionError(f"{bad} must be refused")
            except (ValueError, OSError):
                pass
        assert sorted(os.listdir(d)) == ["m.msh", "m.vtu"], os.listdir(d)


def check_probability_maps(truth, spacing):
    maps = [np.where(truth == k, 0.8, 0.1).astype(np.float32) for k in range(3)]
    out = dscseg.segment(maps, spacing=spacing)
    assert out["phases"] == 3
    assert float(np.mean(out["labelmap"] == truth)) > 0.97
    for bad in [[maps[0]], [maps[0], maps[1][:-1]], [maps[0], np.full_like(maps[1], np.nan)],
                [np.zeros_like(maps[0]), np.zeros_like(maps[1])], [maps[0] * 2, maps[1]]]:
        try:
            dscseg.segment(bad, spacing=spacing)
            raise AssertionError("bad probability maps must be refused")
        except ValueError:
            pass


def check_initial_labels(image, truth, spacing):
    start = ((truth.astype(np.int64) + 1) % 3).astype(np.int32)  # the truth, labels out of mean order
    out = dscseg.segment(image, spacing=spacing, initial_labels=start)
    assert out["phases"] == 3
    assert float(np.mean(out["labelmap"] == truth)) > 0.97, "started from the truth, back in mean order"
    for bad in [start.astype(np.float32), start[:-1], start * 0 + 300, np.zeros_like(start)]:
        try:
            dscseg.segment(image, spacing=spacing, initial_labels=bad)
            raise AssertionError("bad initial labels must be refused")
        except ValueError:
            pass
    for kwargs in [{"phases": 4}, {"init": "otsu"}]:
        try:
            dscseg.segment(image, spacing=spacing, initial_labels=start, **kwargs)
            raise AssertionError(f"initial labels with {kwargs} must be refused")
        except ValueError:
            pass


def check_orientation_maps():
    """Two fibre bundles of one grey value, along i and along j: their maps, then the phases."""
    n = 40
    k, j, i = np.mgrid[0:n, 0:n, 0:n]
    along_i = ((j % 5 - 2) ** 2 + (k % 5 - 2) ** 2) <= 2  # fibres along the first axis
    along_j = ((i % 5 - 2) ** 2 + (k % 5 - 2) ** 2) <= 2
    truth = (k >= n // 2).astype(np.uint8)  # bundle 0 below, bundle 1 above
    rng = np.random.default_rng(5)
    image = (np.where(truth == 0, along_i, along_j) * 0.6 + 0.2 + rng.normal(0, 0.05, truth.shape)).astype(np.float32)
    found = dscseg.orientation_maps(image, classes=2, threads=2)
    assert len(found["maps"]) == 2 and found["matrix_map"] == -1
    assert np.allclose(sum(found["maps"]), 1.0, atol=1e-5), "the maps partition 1"
    axes = sorted(int(np.argmax(np.abs(d))) for d in found["directions"])
    assert axes == [0, 1], found["directions"]
    given = dscseg.orientation_maps(image, angles=[0, 90], threads=1)
    assert given["averaging"] == 4.0 and given["rho"] == 3.0, (given["rho"], given["averaging"])
    own = dscseg.orientation_maps(image, angles=[0, 90], averaging=0.0)
    assert own["averaging"] == 0.0 and not np.array_equal(own["maps"][0], given["maps"][0]), "averaging 0 turns it off"
    assert own["plane"] is None, own["plane"]
    normal, along, across = given["plane"]  # the two directions' plane, normal to the stacking axis
    assert abs(abs(normal[2]) - 1.0) < 1e-9 and along == 12.0 and across == 2.0, given["plane"]
    flat = dscseg.orientation_maps(image, angles=[0, 90], plane=(0.0, 0.0))
    assert flat["plane"] is None and not np.array_equal(flat["maps"][0], given["maps"][0]), "plane 0: isotropic"
    assert np.array_equal(dscseg.orientation_maps(image, angles=[0, 90], threads=2)["maps"][1], given["maps"][1])
    out = dscseg.segment(given["maps"])
    assert out["phases"] == 2
    correct = float(np.mean(out["labelmap"] == truth))
    assert correct > 0.9, f"bundles: {correct:.3f} correct"
    for kwargs in [{"classes": 0}, {"classes": 10}, {"angles": [0, 0.5]}, {"classes": 2, "angles": [0, 90]},
                   {"classes": 2, "matrix": "resin"}, {"classes": 2, "sigma": -1.0},
                   {"classes": 2, "averaging": -0.5}, {"classes": 2, "plane": (3.0, 4.0)},
                   {"classes": 2, "plane": (-0.5, 2.0)}, {"classes": 2, "rho": 65.0}]:
        try:
            dscseg.orientation_maps(image, **kwargs)
            raise AssertionError(f"bad orientation parameters must be refused ({kwargs})")
        except ValueError:
            pass
    try:
        dscseg.orientation_maps(np.full((12, 12, 12), 0.5, np.float32), classes=2)
        raise AssertionError("a constant image has no orientation")
    except ValueError:
        pass
    seen = []
    dscseg.orientation_maps(image, classes=2, progress=seen.append)
    assert len(seen) >= 10 and seen == sorted(seen) and seen[-1] == 1.0, seen
    try:
        dscseg.orientation_maps(image, classes=2, progress=lambda f: f < 0.3)
        raise AssertionError("a progress callback returning False stops the maps")
    except dscseg.Cancelled:
        pass


def check_progress_and_interrupt(image, spacing):
    seen = []
    dscseg.segment(image, spacing=spacing, progress=lambda f, it: seen.append(f))
    assert seen and seen == sorted(seen) and 0.0 <= seen[0] and seen[-1] <= 1.0, seen[:5]
    try:
        dscseg.segment(image, spacing=spacing, progress=lambda f, it: it < 2)
        raise AssertionError("a callback returning False stops the run")
    except dscseg.Cancelled:
        pass
    # Ctrl-C in a notebook or a terminal: SIGINT during a run raises KeyboardInterrupt.
    big = np.tile(image, (2, 2, 2))
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        dscseg.segment(big, max_iterations=100000)
        raise AssertionError("SIGINT must stop the run")
    except KeyboardInterrupt:
        pass
    finally:
        timer.cancel()


def check_blur():
    """A bright slab two voxels thick, blurred by 0.7 voxel: its own mean with blur=0.7."""
    image = np.full((32, 32, 32), 0.3, np.float32)
    image[14:16] = 0.8
    radius = 3
    kernel = np.exp(-0.5 * (np.arange(-radius, radius + 1) / 0.7) ** 2)
    kernel /= kernel.sum()
    for axis in range(3):  # the library's blur: edge voxels replicated
        padded = np.pad(image, [(radius, radius) if a == axis else (0, 0) for a in range(3)], mode="edge")
        image = np.apply_along_axis(lambda v: np.convolve(v, kernel, "valid"), axis, padded).astype(np.float32)
    image += np.random.default_rng(3).normal(0.0, 0.05, image.shape).astype(np.float32)
    image = np.clip(image, 0.0, 1.0)  # taken as it is (rescale=False), so the means are in its units
    blurred = dscseg.segment(image, phases=2, blur=0.7, rescale=False)
    plain = dscseg.segment(image, phases=2, rescale=False)
    assert abs(blurred["means"][1] - 0.8) < 0.03, blurred["means"]
    assert plain["means"][1] < 0.72, plain["means"]
    assert abs(int(np.sum(blurred["labelmap"] == 1)) / 32**2 - 2.0) < 0.2
    for kwargs in [{"blur": -1.0}, {"blur": float("nan")}, {"blur": 100.0}]:
        try:
            dscseg.segment(image, phases=2, rescale=False, **kwargs)
            raise AssertionError(f"blur {kwargs} must be refused")
        except ValueError:
            pass
    try:
        dscseg.segment([image, 1.0 - image], blur=0.7)
        raise AssertionError("a blur with probability maps must be refused")
    except ValueError:
        pass


def check_defaults_agree_with_the_command_line():
    """The Python signature, dscseg.defaults(), the CLI and its Slicer XML: one set of defaults."""
    signature = dscseg.segment.__doc__.splitlines()[0]
    declared = dict(re.findall(r"(\w+): \w+ = ([^,)]+)", signature))
    defaults = dscseg.defaults()
    for name, value in defaults.items():
        assert name in declared, (name, signature)
        assert str(value) == declared[name], (name, value, declared[name])
    binary = os.environ.get("DSCSEG_BIN")
    if not binary:
        return
    version = subprocess.run([os.path.join(binary, "DSCSegmentation"), "--version"], check=True,
                             capture_output=True, text=True).stdout
    assert version == f"DSCSegmentation version {dscseg.__version__}\n", (version, dscseg.__version__)
    xml = ET.fromstring(subprocess.run([os.path.join(binary, "DSCSegmentation"), "--xml"], check=True,
                                       capture_output=True, text=True).stdout)
    assert xml.findtext("version") == dscseg.__version__, xml.findtext("version")
    flags = {e.findtext("longflag"): e for e in xml.iter() if e.findtext("longflag")}
    ranges = dscseg.ranges()
    for py_name, flag in [("phases", "phases"), ("alpha", "alpha"), ("blur", "blur"), ("max_iterations", "max_iterations"),
                          ("threads", "threads"), ("memory_limit_mb", "memory_limit")]:
        e = flags[flag]
        assert float(e.findtext("default")) == float(defaults[py_name]), (flag, e.findtext("default"))
        assert float(e.findtext("constraints/maximum")) == ranges[py_name]["maximum"], flag


if __name__ == "__main__":
    sys.exit(main())
