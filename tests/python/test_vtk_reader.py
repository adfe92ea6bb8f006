"""Reads the VTK files of VtkSampleWriter with VTK's own XML reader and checks every field."""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import vtk


def vtk_to_numpy(array):
    """The array as a list: scalars as numbers, vectors as lists (no numpy on the test machine)."""
    n = array.GetNumberOfComponents()
    if n == 1:
        return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]
    return [list(array.GetTuple(i)) for i in range(array.GetNumberOfTuples())]


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, "VTK reads " + path)
    return reader.GetOutput()


def check_collection(folder):
    pvd = ET.parse(os.path.join(folder, "vbox.pvd")).getroot()
    check(pvd.get("type") == "Collection", "pvd is a Collection")
    sets = pvd.find("Collection").findall("DataSet")
    check(len(sets) == 6, "3 frames x 2 parts, found %d" % len(sets))
    times = sorted({float(d.get("timestep")) for d in sets})
    check(times == [0.0, 50.0, 100.0], "simulated times %s" % times)
    for d in sets:
        k = int(round(float(d.get("timestep")) / 50.0))
        path = os.path.join(folder, d.get("file"))
        check(os.path.exists(path), "file " + path)
        grid = read_vtu(path)
        fields = grid.GetFieldData()
        check(abs(fields.GetArray("TIME").GetValue(0) - 50.0 * k) < 1e-12, "TIME field")
        check(fields.GetArray("STEP").GetValue(0) == 1000 * k, "STEP field")
        if d.get("part") == "0":
            check_particles(grid, k)
        else:
            check_walls(grid, k)


def check_particles(grid, k):
    check(grid.GetNumberOfPoints() == 5, "5 particles, found %d" % grid.GetNumberOfPoints())
    check(grid.GetNumberOfCells() == 8, "5 vertices + 3 bond lines")
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    pd = grid.GetPointData()
    radius = vtk_to_numpy(pd.GetArray("radius"))
    vel = vtk_to_numpy(pd.GetArray("velocity"))
    force = vtk_to_numpy(pd.GetArray("force"))
    ids = vtk_to_numpy(pd.GetArray("id"))
    colour = vtk_to_numpy(pd.GetArray("colour"))
    group = vtk_to_numpy(pd.GetArray("group"))
    fixed = vtk_to_numpy(pd.GetArray("fixed"))
    spin = vtk_to_numpy(pd.GetArray("spin"))
    for i in range(5):
        check(pts[i][0] == 120.0 * i + k and pts[i][1] == 60.0 + 0.5 * k and pts[i][2] == 0.0, "position %d" % i)
        check(radius[i] == 60.0 + i, "radius %d" % i)
        check(vel[i][0] == 0.1 * i and vel[i][1] == -0.2 * k, "velocity %d" % i)
        check(force[i][0] == 1e6 * i and force[i][1] == -9.8 * (i + 1), "force %d" % i)
        check(ids[i] == 100 + i and colour[i] == i and group[i] == i % 2, "id/colour/group %d" % i)
        check(spin[i] == 0.01 * i * k, "spin %d" % i)
    check(list(fixed) == [7, 0, 0, 0, 0], "fixed bits %s" % list(fixed))
    cd = grid.GetCellData()
    kind = list(vtk_to_numpy(cd.GetArray("cell_kind")))
    intact = list(vtk_to_numpy(cd.GetArray("bond_intact")))
    fn = list(vtk_to_numpy(cd.GetArray("bond_normal_force")))
    check(kind == [0] * 5 + [1] * 3, "cell kinds")
    check(intact[5:] == [1, 1, 0], "bond states")
    check(fn[5:] == [2.5e5, -1.5e5, 0.0], "bond forces")
    for c, (a, b) in zip(range(5, 8), [(0, 1), (1, 2), (3, 4)]):
        cell = grid.GetCell(c)
        check(cell.GetCellType() == vtk.VTK_LINE, "bond cell is a line")
        check((cell.GetPointId(0), cell.GetPointId(1)) == (a, b), "bond ends")
    check(grid.GetCell(0).GetCellType() == vtk.VTK_VERTEX, "particle cell is a vertex")


def check_walls(grid, k):
    check(grid.GetNumberOfPoints() == 4 and grid.GetNumberOfCells() == 2, "2 walls")
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    x = 10.0 + 2.0 * 50.0 * k
    check(list(pts[2]) == [x, 10000.0, 0.0] and list(pts[3]) == [x, 10.0, 0.0], "moving wall at %g" % x)
    cd = grid.GetCellData()
    check(list(vtk_to_numpy(cd.GetArray("wall_id"))) == [0, 1], "wall ids")
    check(list(vtk_to_numpy(cd.GetArray("colour"))) == [5, 7], "wall colours")
    check(vtk_to_numpy(cd.GetArray("velocity"))[1][0] == 2.0, "wall velocity")


def main():
    writer = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([writer, tmp], check=True)
        for sub in ("raw", "zlib"):
            check_collection(os.path.join(tmp, sub))
        raw = os.path.getsize(os.path.join(tmp, "raw", "particles_0000002000.vtu"))
        check(raw > 0, "raw file written")
    print("VTK reader: raw and zlib collections read back exactly")


if __name__ == "__main__":
    main()
