#include "vtkPolycubeMeditWriter.h"

#include "Common/Error.h"
#include "Mesh/MeditFile.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkPolycubeMeditWriter);

void vtkPolycubeMeditWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ReferenceArray: " << this->ReferenceArray << "\n";
}

int vtkPolycubeMeditWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkPolycubeMeditWriter::WriteData()
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  if (!input || this->FileName.empty())
  {
    vtkErrorMacro(<< (input ? "no FileName set" : "no unstructured grid input"));
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try
  {
    polycube::HexahedralMesh mesh;
    mesh.points.resize(static_cast<size_t>(input->GetNumberOfPoints()));
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
      input->GetPoint(p, mesh.points[static_cast<size_t>(p)].data());
    vtkDataArray* references =
      this->ReferenceArray.empty() ? nullptr : input->GetCellData()->GetArray(this->ReferenceArray.c_str());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (input->GetCellType(c) != VTK_HEXAHEDRON)
        throw polycube::InputError(polycube::Message("cell ", c, " is not a hexahedron (VTK cell type ",
          input->GetCellType(c), "): MEDIT Hexahedra only"));
      input->GetCellPoints(c, ids);
      std::array<int, 8> hex;
      for (int k = 0; k < 8; ++k)
        hex[k] = static_cast<int>(ids->GetId(k));
      mesh.hexahedra.push_back(hex);
      mesh.references.push_back(references ? static_cast<int>(references->GetComponent(c, 0)) + 1 : 1);
    }
    polycube::WriteMedit(this->FileName, mesh);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}
