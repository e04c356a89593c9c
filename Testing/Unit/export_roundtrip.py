#!/usr/bin/python3
"""Reads a mesh file the way a third-party program would (meshio; FEBio .feb with the
XML parser; .vtp with VTK's reader) and prints what the C++ round-trip tests compare, one fact per line:

    points N
    tets T
    mindet D           smallest det[p1-p0, p2-p0, p3-p0] (> 0: positively oriented)
    coordsum X Y Z
    tet LABEL x0 y0 z0 x1 y1 z1 x2 y2 z2 x3 y3 z3     (vertex order as read)
    triangles N        for surfaces (.stl, .obj, .vtp)
    surfvolume V       sum of p0 . (p1 x p2) / 6 over the triangles
    group G COUNT VOLUME   per OBJ group / VTP phase

LABEL is the integer the format stores (gmsh:physical, medit:ref, tetgen:ref, labels)
or, for Abaqus, the name of the ELSET the element is in; for FEBio the Elements name.
usage: export_roundtrip.py FILE
"""
import sys
import xml.etree.ElementTree as ET

import numpy as np


def tet_lines(points, tets, labels):
    p = points[tets]
    e1, e2, e3 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]
    det = np.einsum("ij,ij->i", e1, np.cross(e2, e3))
    out = [f"points {len(points)}", f"tets {len(tets)}", f"mindet {det.min()!r}",
           "coordsum " + " ".join(repr(float(x)) for x in points.sum(axis=0))]
    for lab, q in zip(labels, p):
        out.append(f"tet {lab} " + " ".join(repr(float(x)) for x in q.reshape(-1)))
    return out


def surface_lines(points, tris, groups):
    p = points[tris]
    vol = np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])) / 6.0
    out = [f"triangles {len(tris)}", f"surfvolume {vol.sum()!r}"]
    if groups is not None:
        for g in np.unique(groups):
            sel = groups == g
            out.append(f"group {int(g)} {int(sel.sum())} {vol[sel].sum()!r}")
    return out


def read_feb(path):
    root = ET.parse(path).getroot()
    mesh = root.find("Mesh")
    ids, pts = [], []
    for node in mesh.find("Nodes"):
        ids.append(int(node.get("id")))
        pts.append([float(x) for x in node.text.split(",")])
    index = {i: k for k, i in enumerate(ids)}
    tets, labels = [], []
    for block in mesh.findall("Elements"):
        assert block.get("type") == "tet4"
        for e in block:
            tets.append([index[int(x)] for x in e.text.split(",")])
            labels.append(block.get("name"))
    domains = [d.get("name") for d in root.find("MeshDomains")]
    materials = [m.get("name") for m in root.find("Material")]
    assert sorted(domains) == sorted({*labels}), (domains, labels)
    assert all(d.get("mat") in materials for d in root.find("MeshDomains"))
    return np.array(pts), np.array(tets), labels


def main():
    path = sys.argv[1]
    if path.endswith(".feb"):
        points, tets, labels = read_feb(path)
        print("\n".join(tet_lines(points, tets, labels)))
        return
    if path.endswith(".vtp"):
        # meshio 5 has no .vtp reader: VTK's own, as ParaView and Slicer use.
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        poly = r.GetOutput()
        points = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
        tris = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        groups = vtk_to_numpy(poly.GetCellData().GetArray("phase"))
        print("\n".join(surface_lines(points, tris, groups)))
        return
    if path.endswith(".xdmf"):
        try:
            import h5py  # noqa: F401
        except ImportError:
            # meshio 5's XDMF reader imports h5py even for inline (Format="XML") data,
            # and Debian's python3-h5py may be absent; inline data never touches it.
            import types
            sys.modules["h5py"] = types.ModuleType("h5py")
    import meshio
    m = meshio.read(path)
    points = np.asarray(m.points, dtype=float)
    kinds = {c.type for c in m.cells}
    if kinds <= {"triangle"}:
        tris = np.concatenate([c.data for c in m.cells])
        groups = None
        for key in ("obj:group_ids",):
            if key in m.cell_data:
                groups = np.concatenate([np.asarray(d).reshape(-1) for d in m.cell_data[key]])
        print("\n".join(surface_lines(points, tris, groups)))
        return
    if kinds != {"tetra"}:
        sys.exit(f"unexpected cell types {sorted(kinds)}")
    tets = np.concatenate([c.data for c in m.cells])
    labels = None
    for key in ("gmsh:physical", "medit:ref", "tetgen:ref", "labels"):
        if key in m.cell_data:
            labels = [int(x) for d in m.cell_data[key] for x in np.asarray(d).reshape(-1)]
            break
    if labels is None and m.cell_sets:
        labels = []
        for i, block in enumerate(m.cells):
            names = [""] * len(block.data)
            for name, per_block in m.cell_sets.items():
                for k in per_block[i]:
                    names[k] = name
            labels += names
    if labels is None:
        sys.exit("no labels found")
    print("\n".join(tet_lines(points, tets, labels)))


if __name__ == "__main__":
    main()
