"""Deterministic offscreen pictures of PolycubeLayout outputs (pure VTK: works in python3, pvpython, pvbatch).

The camera depends only on the bounds given, so a before/after pair rendered with the same bounds is seen
from the same place. Regions (faces, patches) are coloured by a categorical palette indexed by an integer
cell array such as FaceColor (a greedy colouring, so neighbours differ).
"""
import os

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkFeatureEdges
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back end)

# 12 light, well-separated colours (Paul Tol's "light" scheme and a few more), RGB in [0, 1].
PALETTE = [
    (0.467, 0.667, 0.867), (0.933, 0.533, 0.400), (0.933, 0.867, 0.533), (1.000, 0.667, 0.733),
    (0.600, 0.867, 1.000), (0.267, 0.733, 0.600), (0.733, 0.800, 0.200), (0.867, 0.867, 0.867),
    (0.800, 0.600, 0.933), (0.667, 0.667, 0.000), (0.533, 0.800, 0.933), (0.933, 0.700, 0.300),
]
# The thesis's colours for axes (x red, y blue, z green) and ignored/aligned pairs (orange).
AXIS_COLORS = {0: (0.85, 0.1, 0.1), 1: (0.1, 0.25, 0.9), 2: (0.1, 0.7, 0.2), -1: (1.0, 0.55, 0.0)}


def categorical_lut(count=len(PALETTE)):
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(count)
    for i in range(count):
        lut.SetTableValue(i, *PALETTE[i % len(PALETTE)], 1.0)
    lut.SetTableRange(0, count - 1)
    lut.Build()
    return lut


def camera_for(bounds, renderer):
    """A three-quarter view of `bounds`, the same for any data rendered with the same bounds."""
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    diagonal = sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)) ** 0.5 or 1.0
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*center)
    direction = (1.0, -1.6, 1.1)
    norm = sum(d * d for d in direction) ** 0.5
    camera.SetPosition(*[center[a] + 1.8 * diagonal * direction[a] / norm for a in range(3)])
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(30)
    renderer.ResetCameraClippingRange()


def select_cells(polydata, array, values):
    """The cells of `polydata` whose integer cell array `array` is one of `values`, as polydata."""
    from vtkmodules.vtkFiltersCore import vtkThreshold
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    append = vtkAppendPolyData()
    for value in values:
        threshold = vtkThreshold()
        threshold.SetInputData(polydata)
        threshold.SetInputArrayToProcess(0, 0, 0, 1, array)  # 1: cell data
        threshold.SetLowerThreshold(value - 0.5)
        threshold.SetUpperThreshold(value + 0.5)
        threshold.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
        geometry = vtkGeometryFilter()
        geometry.SetInputConnection(threshold.GetOutputPort())
        geometry.Update()
        append.AddInputData(geometry.GetOutput())
    append.Update()
    return append.GetOutput()


def render_regions(surface, color_array, png_path, bounds=None, size=(800, 600), edges=None, lines=None,
                   opacity=1.0, flat_color=None):
    """Writes a PNG of `surface` coloured by the integer cell array `color_array` (mod the palette), or in
    `flat_color` (rgb) when color_array is None.

    edges: draw the surface's feature edges (region outlines) in dark grey when True.
    lines: optional list of (polydata, colour, width) drawn on top (separatrices, pairs, dummy edges); colour is
        an rgb tuple, or the name of a uchar[3] cell array of direct colours (e.g. "ThesisColor").
    opacity: of the surface (below 1 to show what is inside, such as pairs).
    """
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(color_array)
    mapper.SetLookupTable(categorical_lut())
    mapper.UseLookupTableScalarRangeOn()
    mapper.SetColorModeToMapScalars()
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetAmbient(0.35)
    actor.GetProperty().SetDiffuse(0.7)
    actor.GetProperty().SetOpacity(opacity)
    if color_array is None:
        mapper.ScalarVisibilityOff()
        actor.GetProperty().SetColor(*(flat_color or (0.85, 0.85, 0.85)))
    lut = mapper.GetLookupTable()
    # Categorical: map colour index c to table entry c mod 12.
    values = surface.GetCellData().GetArray(color_array) if color_array else None
    if values is not None:
        lut.SetIndexedLookup(False)
        array = values.NewInstance()
        array.DeepCopy(values)
        for i in range(array.GetNumberOfTuples()):
            array.SetValue(i, int(values.GetValue(i)) % len(PALETTE))
        array.SetName("_region_color")
        shown = surface.NewInstance()
        shown.ShallowCopy(surface)
        shown.GetCellData().AddArray(array)
        mapper.SetInputData(shown)
        mapper.SelectColorArray("_region_color")
    renderer.AddActor(actor)
    if edges:
        fe = vtkFeatureEdges()
        fe.SetInputData(surface)
        fe.BoundaryEdgesOff()
        fe.NonManifoldEdgesOff()
        fe.ManifoldEdgesOff()
        fe.FeatureEdgesOn()
        fe.SetFeatureAngle(30)
        fe.ColoringOff()
        lines = [(fe, (0.15, 0.15, 0.15), 2.0)] + list(lines or [])
    for data, rgb, width in lines or []:
        m = vtkPolyDataMapper()
        if hasattr(data, "GetOutputPort"):
            m.SetInputConnection(data.GetOutputPort())
        else:
            m.SetInputData(data)
        a = vtkActor()
        a.SetMapper(m)
        if isinstance(rgb, str):
            m.SetScalarModeToUseCellFieldData()
            m.SelectColorArray(rgb)
            m.SetColorModeToDirectScalars()
            m.ScalarVisibilityOn()
        else:
            m.ScalarVisibilityOff()
            a.GetProperty().SetColor(*rgb)
        a.GetProperty().SetLineWidth(width)
        a.GetProperty().SetLighting(False)
        renderer.AddActor(a)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera_for(bounds or surface.GetBounds(), renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(png_path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    window.Finalize()
    return png_path


def image_difference(png_a, png_b, tolerance=24):
    """Fraction of pixels whose colour differs by more than `tolerance` (0-255, any channel), or 1.0 when
    the sizes differ."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def load(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        dims = image.GetDimensions()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)
        return dims, pixels[:, :3]

    dims_a, a = load(png_a)
    dims_b, b = load(png_b)
    if dims_a != dims_b:
        return 1.0
    differing = (abs(a - b).max(axis=1) > tolerance).sum()
    return differing / float(len(a))


def shrunk_cells(dataset, factor):
    """Every cell of `dataset` shrunk to `factor` about its centre, as polydata (its surface): blocks apart."""
    from vtkmodules.vtkFiltersGeneral import vtkShrinkFilter
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    shrink = vtkShrinkFilter()
    shrink.SetInputData(dataset)
    shrink.SetShrinkFactor(factor)
    geometry = vtkGeometryFilter()
    geometry.SetInputConnection(shrink.GetOutputPort())
    geometry.Update()
    return geometry.GetOutput()


def render_vtp_in_subprocess(vtp_path, color_array, png_path, bounds=None, lines_vtp=None, shrink=None, timeout=300):
    """Renders a .vtp (or .vtu: its cells, shrunk by `shrink` when given) in a child process, so a failing
    OpenGL context (no X server, broken driver) is a reported error instead of an abort of the caller.
    Raises RuntimeError with the child's message."""
    import json
    import subprocess
    import sys
    spec = {"vtp": vtp_path, "array": color_array, "png": png_path, "bounds": bounds, "lines": lines_vtp,
            "shrink": shrink}
    child = subprocess.run([sys.executable, "-m", "polycubelayout.rendering", json.dumps(spec)],
                           capture_output=True, text=True, timeout=timeout)
    if child.returncode != 0 or not os.path.exists(png_path):
        detail = (child.stderr or child.stdout).strip().splitlines()
        raise RuntimeError("rendering %s failed: %s" % (os.path.basename(png_path),
                                                        detail[-1] if detail else "exit %d" % child.returncode))


def _main(argv):
    import json
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
    spec = json.loads(argv[1])

    def load(path):
        reader = vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    lines = [(load(spec["lines"]), (0.05, 0.05, 0.05), 2.0)] if spec.get("lines") else None
    data = load(spec["vtp"])
    if spec.get("shrink"):
        data = shrunk_cells(data, spec["shrink"])
    elif not data.IsA("vtkPolyData"):
        geometry = vtkGeometryFilter()
        geometry.SetInputData(data)
        geometry.Update()
        data = geometry.GetOutput()
    render_regions(data, spec["array"], spec["png"], bounds=spec.get("bounds"), lines=lines)


if __name__ == "__main__":
    import sys
    _main(sys.argv)
