"""Reading and writing surfaces by file extension (OBJ, PLY, STL, VTP, VTK, OFF), with clear errors."""
import os

from . import arraynames as names

SURFACE_EXTENSIONS = (".obj", ".ply", ".stl", ".vtp", ".vtk", ".off")


class InputFileError(Exception):
    pass


def surface_reader(path):
    """A VTK reader algorithm for `path`, chosen by extension."""
    ext = os.path.splitext(path)[1].lower()
    if ext in (".obj", ".off"):  # the library's parsers: errors name the file, the line and what is wrong
        from .PolycubeLayoutFilters import vtkPolycubeSurfaceReader as Reader
    elif ext == ".ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    elif ext == ".stl":
        from vtkmodules.vtkIOGeometry import vtkSTLReader as Reader
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader as Reader
    else:
        raise InputFileError("%s: unsupported extension '%s' (use one of %s)"
                             % (path, ext, ", ".join(SURFACE_EXTENSIONS)))
    reader = Reader()
    reader.SetFileName(path)
    return reader


def _write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if hasattr(writer, "SetDataModeToBinary"):
        writer.SetDataModeToBinary()
    if not writer.Write():
        raise IOError("could not write %s" % path)


def write_vtp(polydata, path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    _write(vtkXMLPolyDataWriter(), polydata, path)


def write_vtu(grid, path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    _write(vtkXMLUnstructuredGridWriter(), grid, path)


def write_medit(grid, path, reference_array=names.BlockId):
    """MEDIT .mesh of a hexahedral grid, each hexahedron's reference its `reference_array` value + 1 (see
    vtkPolycubeMeditWriter)."""
    from .PolycubeLayoutFilters import vtkPolycubeMeditWriter
    writer = vtkPolycubeMeditWriter()
    writer.SetReferenceArray(reference_array or "")
    _write(writer, grid, path)


def write_obj(polydata, path, group_array=names.PatchId, group_prefix="patch_"):
    """OBJ of the polygons, one `g` group per value of `group_array` (see vtkPolycubeOBJWriter)."""
    from .PolycubeLayoutFilters import vtkPolycubeOBJWriter
    writer = vtkPolycubeOBJWriter()
    writer.SetGroupArray(group_array or "")
    writer.SetGroupPrefix(group_prefix)
    _write(writer, polydata, path)
