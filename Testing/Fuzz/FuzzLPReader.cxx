// libFuzzer harness: the LP reader (polycube-solve's input, and what users attach to bug reports). A model
// it accepts must write back to LP text that reads again into the same model (written again, the
// text is identical); the solver then runs on small models with a tight node limit.
// polycube::InputError is the documented answer to bad input; anything else is a finding.
#include "Common/Error.h"
#include "Solver/Search/IntegerQP.h"
#include "Solver/Format/LPFormat.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  polycube::qp::Model model;
  try
  {
    model = polycube::qp::ParseLP(text, "fuzz.lp");
  }
  catch (const polycube::InputError&)
  {
    return 0;
  }
  // Round trip: what we write, we read.
  const std::string written = polycube::qp::WriteLP(model, "fuzz");
  polycube::qp::Model again;
  try
  {
    again = polycube::qp::ParseLP(written, "fuzz-roundtrip.lp");
  }
  catch (const polycube::InputError&)
  {
    std::abort(); // the writer produced text the reader rejects
  }
  if (polycube::qp::WriteLP(again, "fuzz") != written)
    std::abort(); // reading our own output changed the model
  if (model.variables.size() > 40 || model.rows.size() > 200)
    return 0; // the solver's own tests cover large models; here: quick solves only
  try
  {
    polycube::qp::Options options;
    options.maxNodes = 50;
    options.timeLimitSeconds = 1.0;
    polycube::qp::Solve(model, options);
  }
  catch (const polycube::InputError&)
  {
    // e.g. bounds too wide for the solver: reported, not a crash
  }
  return 0;
}
