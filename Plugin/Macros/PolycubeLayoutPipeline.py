"""ParaView macro: builds the whole PolycubeLayout pipeline on the active source, with the thesis's colours.

Load it from the GUI (Macros > Import new macro..., or paste into View > Python Shell) after loading the
plugin; select a polycube surface (or a VoxelPolycube output) and run it. Works in pvpython/pvbatch too:
    from paraview.simple import *; exec(open("Plugin/Macros/PolycubeLayoutPipeline.py").read())
"""
from paraview import simple
from paraview.simple import ColorBy, GetActiveSource, GetActiveViewOrCreate, Hide, Render, ResetCamera, SetActiveSource, Show

# The plugin's filters as paraview.simple functions (LoadPlugin adds them only to its caller's namespace).
simple._add_functions(simple.__dict__)
for _name in ("PolycubeExtract", "VoronoiAdjacency", "DummyEdges", "AlignmentSolve", "QuadGrid"):
    if not hasattr(simple, _name):
        raise RuntimeError("the PolycubeLayout plugin is not loaded (Tools > Manage Plugins)")
PolycubeExtract, VoronoiAdjacency, DummyEdges = simple.PolycubeExtract, simple.VoronoiAdjacency, simple.DummyEdges
AlignmentSolve, QuadGrid = simple.AlignmentSolve, simple.QuadGrid


def build_polycube_layout_pipeline(source=None, alpha=0.1, beta=1.0, show=True):
    """Returns the QuadGrid proxy; `show` displays the layout by patch with its separatrices."""
    source = source or GetActiveSource()
    if source is None:
        raise RuntimeError("select a polycube surface first (the active source)")
    extract = PolycubeExtract(registrationName="PolycubeExtract", Input=source)
    voronoi = VoronoiAdjacency(registrationName="VoronoiAdjacency", Input=extract)
    dummies = DummyEdges(registrationName="DummyEdges", Input=voronoi)
    solve = AlignmentSolve(registrationName="AlignmentSolve", Input=dummies, Alpha=alpha, Beta=beta)
    layout = QuadGrid(registrationName="QuadGrid", Input=solve)
    SetActiveSource(layout)
    if not show:
        return layout
    view = GetActiveViewOrCreate("RenderView")
    Hide(source, view)
    # pairs and dummies in the thesis's colours (ThesisColor holds direct RGB)
    pairs = Show(OutputPort(dummies, 0), view)
    ColorBy(pairs, ("CELLS", "ThesisColor"))
    pairs.MapScalars = 0
    pairs.Visibility = 0
    shown = Show(OutputPort(layout, 0), view)
    ColorBy(shown, ("CELLS", "PatchColor"))
    show_patch_colors_as_categories(layout)
    separatrices = Show(OutputPort(layout, 1), view)
    separatrices.AmbientColor = separatrices.DiffuseColor = [0.05, 0.05, 0.05]
    separatrices.LineWidth = 2.0
    SetActiveSource(layout)
    ResetCamera(view)
    Render(view)
    return layout


def show_patch_colors_as_categories(layout):
    """PatchColor is a greedy colouring (neighbours differ), so a categorical map shows every patch apart."""
    from paraview.simple import GetColorTransferFunction
    from paraview import servermanager
    color_range = servermanager.OutputPort(layout, 0).GetCellDataInformation().GetArray("PatchColor").GetRange()
    lut = GetColorTransferFunction("PatchColor")
    lut.ApplyPreset("Brewer Qualitative Set3", True)
    lut.InterpretValuesAsCategories = 1
    values = [str(v) for v in range(int(color_range[0]), int(color_range[1]) + 1)]
    lut.Annotations = [item for v in values for item in (v, v)]


def OutputPort(proxy, index):
    from paraview import servermanager
    return servermanager.OutputPort(proxy, index)


if __name__ == "__main__":  # ParaView runs a macro as __main__
    try:
        build_polycube_layout_pipeline(show=globals().get("POLYCUBE_MACRO_SHOW", True))
    except RuntimeError as error:
        print("PolycubeLayout:", error)
