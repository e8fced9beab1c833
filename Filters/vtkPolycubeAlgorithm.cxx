#include "vtkPolycubeAlgorithm.h"

#include "Common/Error.h"

#include <vtkDataObject.h>
#include <vtkInformationVector.h>

#include <exception>

void vtkPolycubeAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

namespace
{
void ClearOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
      output->Initialize();
}
}

int vtkPolycubeAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ClearOutputs(outputVector);
  try
  {
    this->Execute(inputVector, outputVector);
  }
  catch (const polycube::InputError& e)
  {
    ClearOutputs(outputVector);
    vtkErrorMacro(<< this->FailurePrefix(true) << ": " << e.what());
    return 0;
  }
  catch (const std::exception& e)
  {
    ClearOutputs(outputVector);
    vtkErrorMacro(<< this->FailurePrefix(false) << ": " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

const char* vtkPolycubeAlgorithm::ChoiceName(int value, const std::vector<const char*>& choices)
{
  return value >= 0 && value < static_cast<int>(choices.size()) ? choices[value] : "(invalid)";
}

void vtkPolycubeAlgorithm::CheckChoice(const char* name, int value, const std::vector<const char*>& choices)
{
  if (value >= 0 && value < static_cast<int>(choices.size()))
    return;
  std::string list;
  int i = 0;
  for (const char* choice : choices)
  {
    if (i > 0)
      list += i + 1 == static_cast<int>(choices.size()) ? " or " : ", ";
    list += std::to_string(i++) + " (" + choice + ")";
  }
  throw polycube::InputError(std::string(name) + " must be " + list + "; got " + std::to_string(value));
}

void vtkPolycubeAlgorithm::ReportProgress(double fraction, const std::string& text)
{
  this->SetProgressText(text.c_str());
  this->UpdateProgress(fraction);
}
