"""One source of defaults and ranges: the library's option structs. The filters take their defaults and
ranges from them (Get<Name>(), Get<Name>MinValue/MaxValue()); this test holds the plugin's XML, the Python
pipeline's Parameters and the command line's defaults against the filters."""
import os
import unittest
import xml.etree.ElementTree as ElementTree

from polycubelayout import PolycubeLayoutFilters, chain, cli, pipeline

PLUGIN_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Plugin")


def xml_properties():
    """(xml file, proxy class, property element) of every numeric property of the plugin."""
    for name in sorted(os.listdir(PLUGIN_DIR)):
        if not name.endswith(".xml"):
            continue
        for proxy in ElementTree.parse(os.path.join(PLUGIN_DIR, name)).getroot().iter():
            if proxy.get("class", "").startswith("vtk"):
                for prop in proxy:
                    if prop.tag in ("IntVectorProperty", "DoubleVectorProperty"):
                        yield name, proxy.get("class"), prop


def number(text):
    return float(text)


class XMLAgreesWithTheFilters(unittest.TestCase):
    def test_defaults(self):
        checked = 0
        for xml, class_name, prop in xml_properties():
            default = prop.get("default_values")
            if default is None:
                continue
            instance = getattr(PolycubeLayoutFilters, class_name)()
            getter = getattr(instance, "Get" + prop.get("name"), None)
            self.assertIsNotNone(getter, (xml, prop.get("name")))
            self.assertEqual(number(default), float(getter()), "%s %s: XML default %s, filter %s" % (
                xml, prop.get("name"), default, getter()))
            checked += 1
        self.assertGreaterEqual(checked, 20)

    def test_ranges(self):
        checked = 0
        for xml, class_name, prop in xml_properties():
            domain = prop.find("DoubleRangeDomain")
            if domain is None:
                domain = prop.find("IntRangeDomain")
            if domain is None:
                continue
            cls = getattr(PolycubeLayoutFilters, class_name)
            name = prop.get("name")
            low, high = getattr(cls, "Get%sMinValue" % name)(), getattr(cls, "Get%sMaxValue" % name)()
            self.assertEqual(number(domain.get("min")), low, (xml, name))
            if domain.get("max") is None:
                self.assertEqual(high, float("inf"), "%s %s: the library bounds it by %g" % (xml, name, high))
            else:
                self.assertEqual(number(domain.get("max")), high, (xml, name))
            checked += 1
        self.assertGreaterEqual(checked, 14)


class PythonAgreesWithTheFilters(unittest.TestCase):
    def test_pipeline_parameters_and_command_line(self):
        defaults = pipeline.Parameters()
        args = cli.parse_arguments(["input.obj"])
        for stage, class_name, props in chain.STAGES:
            instance = getattr(PolycubeLayoutFilters, class_name)()
            for prop, parameter in props:
                filter_default = getattr(instance, "Get" + prop)()
                if parameter == "candidate_mode":  # None: the method's own, which is the filter's default
                    self.assertIsNone(defaults.candidate_mode)
                    self.assertIsNone(cli.parameters_of(args).candidate_mode)
                    self.assertEqual(PolycubeLayoutFilters.vtkAlignmentSolve.CandidateModeForMethod(defaults.method),
                                     filter_default)
                    continue
                self.assertEqual(getattr(defaults, parameter), filter_default, (stage, prop))
                self.assertEqual(getattr(cli.parameters_of(args), parameter), filter_default, (stage, prop))

    def test_the_candidates_follow_the_method(self):
        # One rule (the library's CandidateModeForMethod), applied by the chain unless a mode is given.
        solve, voronoi = PolycubeLayoutFilters.vtkAlignmentSolve, PolycubeLayoutFilters.vtkVoronoiAdjacency
        self.assertEqual(solve.CandidateModeForMethod(solve.Thesis), voronoi.Voronoi)
        self.assertEqual(solve.CandidateModeForMethod(solve.PlaneMerge), voronoi.PlaneOrder)
        source = PolycubeLayoutFilters.vtkBoxUnionSource()
        for method, mode in ((solve.Thesis, voronoi.Voronoi), (solve.PlaneMerge, voronoi.PlaneOrder)):
            stages = chain.connect_algorithms(source.GetOutputPort(), PolycubeLayoutFilters,
                                              pipeline.Parameters(method=method))
            self.assertEqual(stages["VoronoiAdjacency"].GetCandidateMode(), mode)
            self.assertEqual(stages["AlignmentSolve"].GetMethodCandidateMode(), mode)
        stages = chain.connect_algorithms(source.GetOutputPort(), PolycubeLayoutFilters,
                                          pipeline.Parameters(method=solve.Thesis, candidate_mode=voronoi.PlaneOrder))
        self.assertEqual(stages["VoronoiAdjacency"].GetCandidateMode(), voronoi.PlaneOrder)  # given: kept

    def test_out_of_range_is_an_error_not_a_clamp(self):
        from polycube_testing import ErrorCatcher, data
        from vtkmodules.vtkIOGeometry import vtkOBJReader
        reader = vtkOBJReader()
        reader.SetFileName(data("cube.obj"))
        voronoi_input = PolycubeLayoutFilters.vtkPolycubeExtract()
        voronoi_input.SetInputConnection(reader.GetOutputPort())
        voronoi = PolycubeLayoutFilters.vtkVoronoiAdjacency()
        voronoi.SetInputConnection(voronoi_input.GetOutputPort())
        voronoi.SetBoxPadding(11.0)
        self.assertEqual(voronoi.GetBoxPadding(), 11.0)  # kept as given, refused with a reason
        errors = ErrorCatcher(voronoi)
        voronoi.Update()
        self.assertTrue(any("BoxPadding must be in [0, 10]" in m for m in errors.messages), errors.messages)

    def test_enumeration_out_of_range_is_an_error_not_a_clamp(self):
        from polycube_testing import ErrorCatcher, data
        from vtkmodules.vtkIOGeometry import vtkOBJReader
        reader = vtkOBJReader()
        reader.SetFileName(data("cube.obj"))
        extract = PolycubeLayoutFilters.vtkPolycubeExtract()
        extract.SetInputConnection(reader.GetOutputPort())
        cases = [  # (filter, its input, property, the choices the error lists)
            ("vtkVoronoiAdjacency", extract, "CandidateMode", "0 (Voronoi) or 1 (PlaneOrder)"),
            ("vtkQuadGrid", extract, "GridMode", "0 (UnitGrid), 1 (CornerPlanes) or 2 (Graded)"),
            ("vtkHexGrid", extract, "GridMode", "0 (UnitGrid), 1 (CornerPlanes) or 2 (Graded)"),
            ("vtkVoxelPolycube", reader, "Lattice", "0 (Uniform) or 1 (Quantiles)"),
            ("vtkAlignmentSolve", None, "Method", "0 (Thesis) or 1 (PlaneMerge)"),
            ("vtkAlignmentSolve", None, "MaxDistanceUnit", "0 (World) or 1 (PercentOfDiagonal)"),
        ]
        for class_name, upstream, prop, choices in cases:
            for value in (-1, 7):
                with self.subTest(prop=prop, value=value):
                    if upstream is None:
                        upstream = PolycubeLayoutFilters.vtkDummyEdges()
                        upstream.SetInputConnection(extract.GetOutputPort(0))
                    instance = getattr(PolycubeLayoutFilters, class_name)()
                    instance.SetInputConnection(upstream.GetOutputPort(0))
                    getattr(instance, "Set" + prop)(value)
                    self.assertEqual(getattr(instance, "Get" + prop)(), value)  # kept as given, refused
                    errors = ErrorCatcher(instance)
                    instance.Update()
                    expected = "%s must be %s; got %d" % (prop, choices, value)
                    self.assertTrue(any(expected in m for m in errors.messages), (expected, errors.messages))
                    self.assertEqual(instance.GetOutputDataObject(0).GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main()
