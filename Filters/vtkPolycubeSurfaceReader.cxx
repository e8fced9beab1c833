#include "vtkPolycubeSurfaceReader.h"

#include "PolycubeVTKConversion.h"
#include "Mesh/SurfaceIO.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <fstream>

vtkStandardNewMacro(vtkPolycubeSurfaceReader);

vtkPolycubeSurfaceReader::vtkPolycubeSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkPolycubeSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

int vtkPolycubeSurfaceReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  std::string word;
  return (in >> word) && word == "OFF" ? 1 : 0;
}

int vtkPolycubeSurfaceReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("no FileName set");
    return 0;
  }
  try
  {
    PolycubeVTK::FromSurfaceMesh(polycube::ReadSurface(this->FileName), output);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
