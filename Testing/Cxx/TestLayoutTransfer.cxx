// Carrying a layout back through the polycube map: the output-to-input polycube map (identity when nothing
// moved, corners to corners, one value on both faces of an edge), point location on faces, placement on
// the model.
#include "Alignment/PlaneMerge.h"
#include "Common/Error.h"
#include "Layout/LayoutTransfer.h"
#include "Layout/QuadMesh.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/PolycubeSurface.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace polycube;

namespace
{

double Distance(const Vec3& a, const Vec3& b)
{
  return Norm(a - b);
}

// Each quad-mesh point with the face of its first quad.
std::vector<int> PointFaces(const QuadMesh& mesh)
{
  std::vector<int> face(mesh.points.size(), -1);
  for (size_t q = 0; q < mesh.quads.size(); ++q)
    for (int p : mesh.quads[q])
      if (face[static_cast<size_t>(p)] < 0)
        face[static_cast<size_t>(p)] = mesh.quadFace[q];
  return face;
}

std::vector<int> FaceAxes(const Polycube& pc)
{
  std::vector<int> axes;
  for (const auto& f : pc.faces)
    axes.push_back(LabelAxis(f.label));
  return axes;
}

} // namespace

TEST(LayoutTransfer, TheMapOfAnUnmovedPolycubeIsTheIdentity)
{
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("two_block_tower.obj", 0.5);
  const PolycubeDeformationMap map(pc, pc);
  const QuadMesh mesh = BuildQuadMesh(pc, GridMode::UnitGrid);
  const std::vector<int> face = PointFaces(mesh);
  for (size_t p = 0; p < mesh.points.size(); ++p)
    ASSERT_LT(Distance(map.ToInput(face[p], mesh.points[p]), mesh.points[p]), 1e-12);
  EXPECT_EQ(map.Unlocated(), 0);
}

// A merged polycube (the tower's steps aligned): corners go to their input corners, and a point on a
// polycube edge goes to the same place through either face of the edge.
TEST(LayoutTransfer, CornersToCornersAndEdgesAgreeFromBothFaces)
{
  const Polycube input = polycube::testing::DataPolycubeOnGrid("tower_misaligned.obj", 0.0, 32);
  PlaneMergeOptions options;
  options.maxDistance = 0.05 * PolycubeDiagonal(input);
  const AlignmentResult merged = MergePlanes(input, nullptr, nullptr, options);
  ASSERT_LT(merged.outputPatches, merged.inputPatches);
  const Polycube& output = merged.polycube;
  const PolycubeDeformationMap map(output, input);
  for (size_t f = 0; f < output.faces.size(); ++f)
    for (int c : output.faces[f].loops[0])
      ASSERT_LT(Distance(map.ToInput(static_cast<int>(f), output.corners[c].position), input.corners[c].position), 1e-12);
  for (const PolycubeEdge& e : output.edges)
  {
    const Vec3 a = output.corners[e.corners[0]].position, b = output.corners[e.corners[1]].position;
    for (double t : { 0.25, 0.5, 0.9 })
    {
      const Vec3 p = a + t * (b - a);
      const Vec3 viaFirst = map.ToInput(e.faces[0], p), viaSecond = map.ToInput(e.faces[1], p);
      ASSERT_LT(Distance(viaFirst, viaSecond), 1e-12);
      // Linear along the edge: the same fraction of the input edge.
      const Vec3 ia = input.corners[e.corners[0]].position, ib = input.corners[e.corners[1]].position;
      ASSERT_LT(Distance(viaFirst, ia + t * (ib - ia)), 1e-12);
    }
  }
  EXPECT_EQ(map.Unlocated(), 0);
  EXPECT_THROW(PolycubeDeformationMap(output, polycube::testing::DataPolycubeOnGrid("cube.obj", 1.0)), InputError);
}

// Placing the dense surface's own points on a "model" equal to it gives them back; on a model moved by a
// translation, they move by it; a point off its face is placed at the nearest triangle and counted.
TEST(LayoutTransfer, PlacementOnTheModel)
{
  const ExtractionResult e = ExtractPolycube(polycube::testing::UnitCube(), ExtractionOptions());
  const SurfaceMesh& dense = e.surface;
  std::vector<int> identity(dense.points.size());
  for (size_t i = 0; i < identity.size(); ++i)
    identity[i] = static_cast<int>(i);
  std::vector<Vec3> points;
  std::vector<int> faces;
  for (size_t c = 0; c < dense.polygons.size(); ++c)
  {
    Vec3 centre{ 0, 0, 0 };
    for (int p : dense.polygons[c])
      centre = centre + (1.0 / dense.polygons[c].size()) * dense.points[static_cast<size_t>(p)];
    points.push_back(centre);
    faces.push_back(e.cellFace[c]);
  }
  const std::vector<int> axes = FaceAxes(e.polycube);
  const ModelPlacement same = PlaceOnModel(points, faces, dense, e.cellFace, axes, identity, dense.points);
  for (size_t i = 0; i < points.size(); ++i)
    EXPECT_LT(Distance(same.points[i], points[i]), 1e-12);
  std::vector<Vec3> moved = dense.points;
  for (auto& p : moved)
    p = p + Vec3{ 10, -2, 3 };
  const ModelPlacement shifted = PlaceOnModel(points, faces, dense, e.cellFace, axes, identity, moved);
  for (size_t i = 0; i < points.size(); ++i)
    EXPECT_LT(Distance(shifted.points[i], points[i] + Vec3{ 10, -2, 3 }), 1e-12);
  EXPECT_EQ(shifted.unlocated, 0);
  // Off the face (beyond the cube's side): the nearest point of the face, counted.
  std::vector<Vec3> outside{ points[0] + Vec3{ 0, 0, 0 } };
  const int axis = axes[static_cast<size_t>(faces[0])];
  outside[0][(axis + 1) % 3] += 5.0;
  const ModelPlacement off = PlaceOnModel(outside, { faces[0] }, dense, e.cellFace, axes, identity, dense.points);
  EXPECT_EQ(off.unlocated, 1);
  EXPECT_GT(off.largestDistance, 3.0);
}
