/**
 * @class   vtkPolycubeAlgorithm
 * @brief   The skeleton every PolycubeLayout filter shares: one error path, one progress path.
 *
 * A subclass implements Execute(), which reads its inputs and writes its outputs and throws on failure
 * (polycube::InputError for a bad input or parameter, with a message naming what is wrong and where).
 * RequestData clears every output, runs Execute, and on an exception clears the outputs again (never a
 * half-valid result), reports vtkErrorMacro with the filter's failure prefix and returns 0.
 * Input ports take vtkPolyData (vtkPolyDataAlgorithm's default).
 */
#ifndef vtkPolycubeAlgorithm_h
#define vtkPolycubeAlgorithm_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkPolycubeAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkPolycubeAlgorithm() = default;
  ~vtkPolycubeAlgorithm() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) final;

  // The filter's own work; throws on failure.
  virtual void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) = 0;
  // Starts the error message: "alignment failed", ...; `badInput` when the failure is an input error.
  virtual std::string FailurePrefix(bool badInput) const = 0;

  // Progress with a one-line description (shown by ParaView, printed by the command line).
  void ReportProgress(double fraction, const std::string& text);

  // An enumeration property (set with vtkSetMacro, so a wrong value is not silently clamped) must be one of
  // `choices`, its names in value order (0, 1, ...), defined once per property; throws InputError
  // "GridMode must be 0 (UnitGrid), 1 (CornerPlanes) or ...; got 7".
  static void CheckChoice(const char* name, int value, const std::vector<const char*>& choices);
  // The name of `value` among `choices` (PrintSelf), or "(invalid)".
  static const char* ChoiceName(int value, const std::vector<const char*>& choices);

private:
  vtkPolycubeAlgorithm(const vtkPolycubeAlgorithm&) = delete;
  void operator=(const vtkPolycubeAlgorithm&) = delete;
};

#endif
