"""Reading and writing surfaces by file extension (OBJ, PLY, STL, VTP, VTK, OFF), with clear errors."""
import os

SURFACE_EXTENSIONS = (".obj", ".ply", ".stl", ".vtp", ".vtk", ".off")


class InputFileError(Exception):
    pass


def surface_reader(path):
    """A VTK reader algorithm for `path`, chosen by extension."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        from vtkmodules.vtkIOGeometry import vtkOBJReader as Reader
    elif ext == ".ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    elif ext == ".stl":
        from vtkmodules.vtkIOGeometry import vtkSTLReader as Reader
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader as Reader
    elif ext == ".off":
        from .PolycubeLayoutFilters import vtkPolycubeOFFReader as Reader
    else:
        raise InputFileError("%s: unsupported extension '%s' (use one of %s)"
                             % (path, ext, ", ".join(SURFACE_EXTENSIONS)))
    reader = Reader()
    reader.SetFileName(path)
    return reader


def write_vtp(polydata, path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise IOError("could not write %s" % path)


def write_obj(polydata, path, group_array=None, group_prefix="patch_"):
    """OBJ of the polygons of `polydata`; with `group_array` (an integer cell array), one `g` group per value
    so Blender/MeshLab keep the regions apart."""
    points = polydata.GetPoints()
    groups = {}
    values = polydata.GetCellData().GetArray(group_array) if group_array else None
    ids = polydata.GetPolys().GetData()
    k, cell = 0, polydata.GetNumberOfVerts() + polydata.GetNumberOfLines()
    while k < ids.GetNumberOfTuples():
        n = int(ids.GetValue(k))
        face = [int(ids.GetValue(k + 1 + j)) + 1 for j in range(n)]
        key = int(values.GetValue(cell)) if values is not None else 0
        groups.setdefault(key, []).append(face)
        k += n + 1
        cell += 1
    with open(path, "w") as out:
        out.write("# written by PolycubeLayout\n")
        for i in range(points.GetNumberOfPoints()):
            out.write("v %.17g %.17g %.17g\n" % points.GetPoint(i))
        for key in sorted(groups):
            if values is not None:
                out.write("g %s%d\n" % (group_prefix, key))
            for face in groups[key]:
                out.write("f " + " ".join(map(str, face)) + "\n")
