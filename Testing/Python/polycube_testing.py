"""Shared helpers of the Python tests: paths from the environment ctest sets, and error capture."""
import os

DATA_DIR = os.environ["POLYCUBE_DATA_DIR"]
MESH_DIR = os.environ.get("POLYCUBE_MESH_DIR", "")
PLUGIN_FILE = os.environ.get("POLYCUBE_PLUGIN_FILE", "")
BASELINE_DIR = os.environ.get("POLYCUBE_BASELINE_DIR", "")
OUTPUT_DIR = os.environ.get("POLYCUBE_TEST_OUTPUT_DIR", ".")

# Corners, edges, faces, loops, genus of the hand-made Data polycubes (worked out by hand; Data/README.md).
HANDMADE = {
    "cube.obj": (8, 12, 6, 6, 0),
    "l_prism.obj": (12, 18, 8, 8, 0),
    "two_block_tower.obj": (16, 24, 11, 12, 0),
    "ring.obj": (16, 24, 10, 12, 1),
}


def data(name):
    return os.path.join(DATA_DIR, name)


class ErrorCatcher:
    """Collects the error messages a VTK object emits (instead of printing them)."""

    def __init__(self, vtk_object):
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING
        self.messages = []

        @calldata_type(VTK_STRING)  # VTK then passes the message text
        def on_error(caller, event, message):
            self.messages.append(message or "")

        self._observer = on_error
        vtk_object.AddObserver("ErrorEvent", on_error)
        if hasattr(vtk_object, "GetExecutive"):  # the executive reports the failed request too
            vtk_object.GetExecutive().AddObserver("ErrorEvent", on_error)





def paraview_chain(source):
    """PolycubeExtract -> VoronoiAdjacency -> DummyEdges -> AlignmentSolve -> QuadGrid on `source`, as
    paraview.simple proxies with default properties (the plugin must be loaded); returns them in order."""
    from paraview import simple
    simple._add_functions(simple.__dict__)  # LoadPlugin added the proxy functions to its caller only
    chain = [simple.PolycubeExtract(Input=source)]
    for make in (simple.VoronoiAdjacency, simple.DummyEdges, simple.AlignmentSolve, simple.QuadGrid):
        chain.append(make(Input=chain[-1]))
    chain[-1].UpdatePipeline()
    return chain


def delete_proxies(proxies):
    """Deletes paraview.simple proxies, downstream ones first."""
    from paraview import simple
    for proxy in reversed(proxies):
        simple.Delete(proxy)
