"""Run inside the real ParaView GUI (paraview --script=...) by test_gui_smoke.py: the plugin is auto-loaded
from PV_PLUGIN_PATH, as for an installed plugin; the macro builds the pipeline on the active source; the
script saves a screenshot of the GUI's render view and the layout's counts, then ends the application."""
import json
import os
import sys
import traceback

status = 1
report = {}
try:
    from paraview import servermanager, simple
    simple._add_functions(simple.__dict__)
    report = {"plugin_loaded": hasattr(simple, "PolycubeExtract")}
    source = simple.OpenDataFile(os.environ["POLYCUBE_GUI_INPUT"])
    simple.SetActiveSource(source)
    macro = {"__name__": "__main__", "__file__": os.environ["POLYCUBE_GUI_MACRO"]}
    with open(macro["__file__"]) as f:
        exec(compile(f.read(), macro["__file__"], "exec"), macro)
    layout = simple.GetActiveSource()
    report["active_source"] = simple.GetSources().get(("QuadGrid", layout.GetGlobalIDAsString())) is not None
    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.CameraPosition = [1.0, -1.6, 1.1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    simple.ResetCamera(view)
    simple.Render(view)
    simple.SaveScreenshot(os.environ["POLYCUBE_GUI_SCREENSHOT"], view, ImageResolution=[800, 600])
    quads = servermanager.Fetch(layout, idx=0)
    field = quads.GetFieldData()
    report["patches"] = int(field.GetArray("NumberOfPatches").GetValue(0))
    report["non_rectangular"] = int(field.GetArray("NonRectangularPatches").GetValue(0))
    report["quads"] = quads.GetNumberOfCells()
    status = 0
except BaseException:
    report["error"] = traceback.format_exc()
finally:
    try:
        with open(os.environ["POLYCUBE_GUI_RESULT"], "w") as f:
            json.dump(report, f)
    except BaseException:
        traceback.print_exc()
    sys.stdout.flush()
    sys.stderr.flush()
    # The GUI's Python has no handle on the Qt application; ending the process is how a --script run ends
    # (also on error, so that a failing script never leaves the GUI waiting).
    os._exit(status)
