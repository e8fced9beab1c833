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


# The VTK messages collector of the package, under the tests' name.
from polycubelayout.messages import VTKMessages as ErrorCatcher  # noqa: E402,F401


def paraview_chain(source):
    """The chain on `source` as paraview.simple proxies with default properties (the plugin must be loaded;
    the wiring is the plugin's own polycube_chain module); updated, returned in chain order."""
    import polycube_chain
    chain = polycube_chain.connect_proxies(source)
    chain[-1].UpdatePipeline()
    return chain


def delete_proxies(proxies):
    """Deletes paraview.simple proxies, downstream ones first."""
    from paraview import simple
    for proxy in reversed(proxies):
        simple.Delete(proxy)
