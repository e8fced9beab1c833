#include "vtkBoxUnionSource.h"

#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeVTKConversion.h"
#include "Polycube/BoxUnion.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkBoxUnionSource);

vtkBoxUnionSource::vtkBoxUnionSource()
{
  this->SetNumberOfInputPorts(0);
  const polycube::BoxUnionOptions defaults;
  this->Cells = defaults.cells;
  this->Boxes = defaults.boxes;
  this->Genus = defaults.genus;
  this->ThinSlabs = defaults.thinSlabs;
  this->PlaneJitter = defaults.planeJitter;
  this->Triangulate = defaults.triangulate;
  this->RandomSeed = static_cast<int>(defaults.seed);
}

polycubeDefineRangeMacro(vtkBoxUnionSource, Cells, polycube::BoxUnionRange::cells);
polycubeDefineRangeMacro(vtkBoxUnionSource, Boxes, polycube::BoxUnionRange::boxes);
polycubeDefineRangeMacro(vtkBoxUnionSource, Genus, polycube::BoxUnionRange::genus);
polycubeDefineRangeMacro(vtkBoxUnionSource, ThinSlabs, polycube::BoxUnionRange::thinSlabs);
polycubeDefineRangeMacro(vtkBoxUnionSource, PlaneJitter, polycube::BoxUnionRange::planeJitter);

void vtkBoxUnionSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cells: " << this->Cells << "\n";
  os << indent << "Boxes: " << this->Boxes << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "ThinSlabs: " << this->ThinSlabs << "\n";
  os << indent << "PlaneJitter: " << this->PlaneJitter << "\n";
  os << indent << "Triangulate: " << this->Triangulate << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
}

std::string vtkBoxUnionSource::FailurePrefix(bool) const
{
  return "box union failed";
}

void vtkBoxUnionSource::Execute(vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  polycube::BoxUnionOptions options;
  options.cells = this->Cells;
  options.boxes = this->Boxes;
  options.genus = this->Genus;
  options.thinSlabs = this->ThinSlabs;
  options.planeJitter = this->PlaneJitter;
  options.triangulate = this->Triangulate;
  options.seed = static_cast<uint64_t>(static_cast<uint32_t>(this->RandomSeed));
  polycube::BoxUnionReport report;
  PolycubeVTK::FromSurfaceMesh(polycube::MakeBoxUnion(options, &report), output);
  PolycubeVTK::AddFieldInts(output->GetFieldData(), PolycubeArrays::Genus, { report.genus });
  PolycubeVTK::AddFieldInts(output->GetFieldData(), PolycubeArrays::RandomSeed, { static_cast<int>(report.seed) });
}
