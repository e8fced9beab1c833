"""The errors and warnings a VTK algorithm emits, collected instead of printed (for the command line, the
pipeline and the tests alike)."""
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

# The executive's own follow-up to a failed RequestData: it repeats that the filter failed, without saying why.
_EXECUTIVE_FAILURE = "returned failure for request"


def clean(message):
    """ "ERROR: In file, line N\\nvtkClass (0x...): text" -> "text" (VTK passes None for undecodable text)."""
    if not message:
        return "(an error whose message could not be decoded)"
    text = message.strip().splitlines()[-1] if message.strip() else message
    return text.split("): ", 1)[1] if "): " in text else text


class VTKMessages:
    """Observes `vtk_object` (and its executive, which reports the failed request): `messages` are the raw
    error texts, `errors` the cleaned ones; warnings go to `on_warning(text)` when given, else are kept in
    `warnings`."""

    def __init__(self, vtk_object, on_warning=None):
        self.messages, self.errors, self.warnings = [], [], []

        @calldata_type(VTK_STRING)  # VTK then passes the message text
        def on_error(caller, event, message):
            self.messages.append(message or "")
            self.errors.append(clean(message))

        @calldata_type(VTK_STRING)
        def on_warn(caller, event, message):
            (on_warning or self.warnings.append)(clean(message))

        self._observers = (on_error, on_warn)  # the callbacks must outlive this call
        targets = [vtk_object]
        if hasattr(vtk_object, "GetExecutive"):
            targets.append(vtk_object.GetExecutive())
        for target in targets:
            target.AddObserver("ErrorEvent", on_error)
            target.AddObserver("WarningEvent", on_warn)

    def first_error(self):
        """The filter's own message (not the executive's repetition), or None."""
        own = [m for m in self.errors if _EXECUTIVE_FAILURE not in m]
        return (own or self.errors or [None])[0]
