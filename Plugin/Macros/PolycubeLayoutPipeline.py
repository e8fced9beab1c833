"""ParaView macro: builds the whole PolycubeLayout pipeline on the active source, with the thesis's colours.

Load it from the GUI (Macros > Import new macro..., or paste into View > Python Shell) after loading the
plugin; select a polycube surface (or a VoxelPolycube output), or an ordinary closed triangle mesh, and run
it: a mesh is mapped to a polycube first (PolycubeMap) and the layout is carried back onto it. To see the layout on the model the
polycube was made from (a polycube map: same vertices and cells), select the polycube, Ctrl-click the model,
then run it: LayoutTransfer carries the layout to the model, and HexTransfer ("HexOnModel", made when you
click its eye) the hex mesh into it. Works in pvpython/pvbatch too:
    from paraview.simple import *; exec(open("Plugin/Macros/PolycubeLayoutPipeline.py").read())
"""
from paraview import simple
from paraview.simple import ColorBy, GetActiveSource, GetActiveViewOrCreate, Hide, Render, ResetCamera, SetActiveSource, Show


def build_polycube_layout_pipeline(source=None, max_distance=None, max_distance_unit=None, method=None, alpha=None,
                                   beta=None, show=True, original=None):
    """Returns the QuadGrid proxy; `show` displays the layout by patch with its separatrices, and adds the
    hex blocks (HexGrid's third output, each block shrunk, hidden: click its eye to see them). Every parameter
    defaults to the filters' own: method "PlaneMerge" (or "Thesis") within max_distance (max_distance_unit
    "PercentOfDiagonal" or "World"); alpha and beta weigh the thesis's steps. `original` (default: the second
    of two selected sources) is the model the polycube was made from: the layout is also carried to it."""
    try:
        import polycube_chain  # the plugin's own module: the chain is wired there, once
    except ImportError:
        raise RuntimeError("the PolycubeLayout plugin is not loaded (Tools > Manage Plugins)")
    selected = selected_sources()
    if source is None and original is None and len(selected) == 2:
        source, original = selected
    source = source or GetActiveSource()
    if source is None:
        raise RuntimeError("select a polycube surface first (the active source)")
    # VoronoiAdjacency's candidates follow the method (the chain asks AlignmentSolve which it takes).
    parameters = {"max_distance": max_distance, "max_distance_unit": max_distance_unit, "method": method,
                  "alpha": alpha, "beta": beta}
    # PolycubeMap in front: a polycube passes through it unchanged, a mesh becomes its polycube map, whose
    # second port (the mesh after the map's splits) is the model the layout goes back to.
    mapping = simple.PolycubeMap(registrationName="PolycubeMap", Input=source)
    mapping.UpdatePipeline()
    from paraview import servermanager
    passed = servermanager.Fetch(mapping).GetFieldData().GetArray("InputWasPolycube")
    if passed is None:
        raise RuntimeError("PolycubeMap failed on the active source (the output messages say why)")
    shown_model = original  # what the layout on the model replaces on screen
    if passed.GetValue(0) == 0 and original is None:
        original, shown_model = OutputPort(mapping, 1), mapping
    chain = polycube_chain.connect_proxies(mapping, simple, parameters, registration_names=True)
    extract, voronoi, dummies, solve, layout = chain
    hexes = polycube_chain.connect_branch_proxies(chain, simple, parameters, registration_names=True)["HexGrid"]
    transfer = None
    if original is not None:
        transfer = simple.LayoutTransfer(registrationName="LayoutOnModel", Input=layout, Model=original,
                                         PolycubeSurface=OutputPort(extract, 1))
        # The hex mesh of the model: in the pipeline browser, not shown (it takes seconds to minutes; click
        # its eye to make it).
        simple.HexTransfer(registrationName="HexOnModel", Input=hexes, Model=original,
                           PolycubeSurface=OutputPort(extract, 1))
    SetActiveSource(layout)
    if not show:
        return layout
    view = GetActiveViewOrCreate("RenderView")
    Hide(source, view)
    # Each filter makes the array to colour by its active cell scalars: pairs and dummies in the thesis's
    # colours (direct RGB), quads by a patch colouring in which neighbouring patches differ.
    pairs = Show(OutputPort(dummies, 0), view)
    ColorBy(pairs, ("CELLS", active_cell_scalars(dummies)))
    pairs.MapScalars = 0
    pairs.Visibility = 0
    shown = Show(OutputPort(layout, 0), view)
    patch_colors = active_cell_scalars(layout)
    ColorBy(shown, ("CELLS", patch_colors))
    show_colors_as_categories(layout, patch_colors)
    separatrices = Show(OutputPort(layout, 1), view)
    separatrices.AmbientColor = separatrices.DiffuseColor = [0.05, 0.05, 0.05]
    separatrices.LineWidth = 2.0
    # The hex layout: every block of the volume apart, coloured so that neighbouring blocks differ.
    blocks = simple.Shrink(registrationName="HexBlocks", Input=OutputPort(hexes, 2), ShrinkFactor=0.8)
    shown_blocks = Show(blocks, view)
    ColorBy(shown_blocks, ("CELLS", active_cell_scalars(hexes, 2)))
    shown_blocks.Visibility = 0
    if transfer is not None:  # the layout on the model, in place of the polycube's (one click brings it back)
        Hide(shown_model, view)
        shown.Visibility = separatrices.Visibility = 0
        on_model = Show(OutputPort(transfer, 0), view)
        ColorBy(on_model, ("CELLS", active_cell_scalars(transfer)))
        model_lines = Show(OutputPort(transfer, 1), view)
        model_lines.AmbientColor = model_lines.DiffuseColor = [0.05, 0.05, 0.05]
        model_lines.LineWidth = 2.0
    SetActiveSource(layout)
    ResetCamera(view)
    Render(view)
    return layout


def active_cell_scalars(proxy, port=0):
    """The name of the active cell scalars of a proxy's output."""
    from paraview import servermanager
    from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSetAttributes
    info = servermanager.OutputPort(proxy, port).GetDataInformation().DataInformation
    attribute = info.GetAttributeInformation(vtkDataObject.CELL).GetAttributeInformation(vtkDataSetAttributes.SCALARS)
    if attribute is None:
        raise RuntimeError("%s's output has no active cell scalars" % proxy.GetXMLLabel())
    return attribute.GetName()


def show_colors_as_categories(layout, array):
    """The patch colouring is greedy (neighbours differ), so a categorical map shows every patch apart."""
    from paraview.simple import GetColorTransferFunction
    from paraview import servermanager
    color_range = servermanager.OutputPort(layout, 0).GetCellDataInformation().GetArray(array).GetRange()
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset("Brewer Qualitative Set3", True)
    lut.InterpretValuesAsCategories = 1
    values = [str(v) for v in range(int(color_range[0]), int(color_range[1]) + 1)]
    lut.Annotations = [item for v in values for item in (v, v)]


def selected_sources():
    """The sources selected in the pipeline browser, in the order they were selected."""
    from paraview import servermanager
    model = servermanager.ActiveConnection.Session.GetSessionProxyManager().GetSelectionModel("ActiveSources")
    if model is None:
        return []
    return [servermanager._getPyProxy(model.GetSelectedProxy(i)) for i in range(model.GetNumberOfSelectedProxies())]


def OutputPort(proxy, index):
    from paraview import servermanager
    return servermanager.OutputPort(proxy, index)


if __name__ == "__main__":  # ParaView runs a macro as __main__
    try:
        build_polycube_layout_pipeline(show=globals().get("POLYCUBE_MACRO_SHOW", True))
    except RuntimeError as error:
        print("PolycubeLayout:", error)
