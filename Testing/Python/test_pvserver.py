"""ParaView's client-server engine (run by pvpython): a `pvserver` on a free local port, the plugin loaded on
both sides (it is REQUIRED_ON_SERVER), the whole chain run on the server, and its counts fetched back to
the client match Testing/Data/counts.json. A filter error on the server reaches the client as an empty
output, not a dead server."""
import json
import os
import socket
import subprocess
import time
import unittest

from polycube_testing import PLUGIN_FILE, data, delete_proxies, paraview_chain

from paraview import servermanager, simple

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
MODEL = "stairs.obj"
SERVER_START_TIMEOUT_S = 60


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class PvServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port = free_port()
        # --timeout: the server gives up by itself should this test die before it disconnects.
        cls.server = subprocess.Popen([os.environ.get("POLYCUBE_PVSERVER", "pvserver"), "--server-port=%d" % cls.port,
                                       "--timeout=10", "--force-offscreen-rendering"],
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        deadline = time.time() + SERVER_START_TIMEOUT_S
        banner = []
        for line in cls.server.stdout:  # pvserver prints this when it listens
            banner.append(line)
            if "Accepting connection" in line or time.time() > deadline:
                break
        if cls.server.poll() is not None:
            raise RuntimeError("pvserver did not start:\n" + "".join(banner))
        cls.connection = simple.Connect("localhost", cls.port)
        if cls.connection is None:
            raise RuntimeError("could not connect to pvserver on port %d:\n%s" % (cls.port, "".join(banner)))
        simple.LoadPlugin(PLUGIN_FILE, remote=True, ns=globals())
        simple.LoadPlugin(PLUGIN_FILE, remote=False, ns=globals())

    @classmethod
    def tearDownClass(cls):
        simple.Disconnect()
        # pvserver 5.11 keeps running after pvpython's Disconnect() (its socket stays open until the client
        # process ends), so the test ends the server itself.
        cls.server.terminate()
        try:
            cls.server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            cls.server.kill()
            cls.server.wait()

    def test_the_client_talks_to_a_separate_server(self):
        self.assertTrue(servermanager.ActiveConnection.IsRemote())

    def test_whole_chain_runs_on_the_server(self):
        reader = simple.OpenDataFile(data(MODEL))  # a path on the server (here the same machine)
        chain = paraview_chain(reader)
        extract, solve, layout = chain[0], chain[3], chain[4]
        with open(os.path.join(SOURCE_DIR, "Testing", "Data", "counts.json")) as f:
            expected = json.load(f)["planes"][MODEL]  # the default chain
        structure = servermanager.Fetch(extract, idx=0)
        self.assertEqual(structure.GetNumberOfPoints(), expected["corners"])
        optimized = servermanager.Fetch(solve, idx=0).GetFieldData()
        self.assertEqual(optimized.GetArray("TotalAlignments").GetValue(0), expected["planes_merged"])
        self.assertEqual(optimized.GetArray("InputPatches").GetValue(0), expected["input_patches"])
        self.assertLessEqual(optimized.GetArray("HausdorffDistance").GetValue(0), optimized.GetArray("MaxDistance").GetValue(0))
        mesh = servermanager.Fetch(layout, idx=0).GetFieldData()
        self.assertEqual(mesh.GetArray("NumberOfPatches").GetValue(0), expected["output_patches"])
        self.assertEqual(mesh.GetArray("NonRectangularPatches").GetValue(0), 0)
        delete_proxies([reader] + chain)

    def test_an_error_on_the_server_leaves_it_running(self):
        sphere = simple.Sphere(ThetaResolution=16, PhiResolution=16)  # closed, not axis-aligned
        extract = PolycubeExtract(Input=sphere)
        extract.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(extract, idx=0).GetNumberOfPoints(), 0)
        self.assertIsNone(self.server.poll(), "pvserver died")
        cube = simple.OpenDataFile(data("cube.obj"))
        extract_cube = PolycubeExtract(Input=cube)
        extract_cube.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(extract_cube, idx=0).GetNumberOfPoints(), 8)
        for proxy in (extract_cube, cube, extract, sphere):
            simple.Delete(proxy)


if __name__ == "__main__":
    unittest.main(verbosity=2)
