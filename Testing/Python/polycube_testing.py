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


# Image regression: at most this fraction of pixels may differ from a baseline (offscreen rendering noise).
MAX_DIFFERENT_PIXELS = 0.005


def assert_matches_baseline(test, produced, name):
    """Compares the PNG `produced` with Testing/Data/Baseline/`name`; POLYCUBE_UPDATE_BASELINES=1 rewrites the
    baseline first (review the new picture before committing it)."""
    import shutil
    from polycubelayout.rendering import image_difference
    baseline = os.path.join(BASELINE_DIR, name)
    if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
        shutil.copyfile(produced, baseline)
        print("baseline updated:", baseline)
    test.assertTrue(os.path.exists(baseline), "no baseline %s; produced %s" % (baseline, produced))
    diff = image_difference(produced, baseline)
    test.assertLessEqual(diff, MAX_DIFFERENT_PIXELS,
                         "%.2f%% of pixels differ from %s (see %s)" % (100 * diff, baseline, produced))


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
