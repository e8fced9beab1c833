#include "vtkPolycubeOBJWriter.h"

#include "PolycubeVTKConversion.h"
#include "Mesh/SurfaceIO.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPolycubeOBJWriter);

void vtkPolycubeOBJWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GroupArray: " << this->GroupArray << "\n";
  os << indent << "GroupPrefix: " << this->GroupPrefix << "\n";
}

int vtkPolycubeOBJWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkPolycubeOBJWriter::WriteData()
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (!input || this->FileName.empty())
  {
    vtkErrorMacro(<< (input ? "no FileName set" : "no polydata input"));
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try
  {
    const polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(input, nullptr);
    std::vector<int> groups;
    vtkDataArray* values =
      this->GroupArray.empty() ? nullptr : input->GetCellData()->GetArray(this->GroupArray.c_str());
    if (values && input->GetNumberOfStrips() == 0)
    {
      // Cell ids count vertices and lines before polygons.
      const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
      for (size_t c = 0; c < mesh.polygons.size(); ++c)
        groups.push_back(static_cast<int>(values->GetComponent(first + static_cast<vtkIdType>(c), 0)));
    }
    polycube::WriteOBJ(this->FileName, mesh, groups.empty() ? nullptr : &groups, this->GroupPrefix);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}
