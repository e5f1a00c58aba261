// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointMeshOutput.h"

#include "vtkJointMeshArrayNames.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace jointmesh_vtk {

namespace names = vtkJointMeshArrayNames;

namespace {

// The std::vectors whose buffers VTK arrays hold, by buffer address. VTK frees an array's
// buffer with a plain function pointer (vtkAbstractArray::SetArrayFreeFunction), so the vector
// that owns the buffer waits here until that function is called with its address. Written by
// hand: VTK 9.2 has no way to adopt a std::vector's buffer. Never destroyed (a VTK array may
// outlive the static objects at exit).
struct HeldBuffers {
  std::mutex mutex;
  std::unordered_map<void*, std::shared_ptr<void>> owners;
};

HeldBuffers& Held() {
  static auto* held = new HeldBuffers;
  return *held;
}

void ReleaseHeldBuffer(void* buffer) {
  HeldBuffers& held = Held();
  std::shared_ptr<void> owner;  // destroyed after the lock is released
  {
    const std::lock_guard<std::mutex> lock(held.mutex);
    const auto it = held.owners.find(buffer);
    if (it == held.owners.end()) return;
    owner = std::move(it->second);
    held.owners.erase(it);
  }
}

// `array` takes the buffer of `values` without a copy; `values` is left empty. An element of
// `values` is PerElement values of the array's type (Vec3: 3 doubles, a triangle: 3 ints, char: 1
// unsigned char); the array has `components` values a tuple.
template <int PerElement, class Array, class T>
void Adopt(Array* array, std::vector<T>& values, int components = PerElement) {
  using Value = typename Array::ValueType;
  static_assert(sizeof(T) == PerElement * sizeof(Value), "an element must be PerElement values");
  array->SetNumberOfComponents(components);
  if (values.empty()) {
    array->SetNumberOfTuples(0);
    return;
  }
  auto owner = std::make_shared<std::vector<T>>(std::move(values));
  values = std::vector<T>();
  void* buffer = owner->data();
  const auto size = static_cast<vtkIdType>(owner->size()) * PerElement;
  {
    HeldBuffers& held = Held();
    const std::lock_guard<std::mutex> lock(held.mutex);
    held.owners.emplace(buffer, std::move(owner));
  }
  array->SetArray(static_cast<Value*>(buffer), size, 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(&ReleaseHeldBuffer);
}

template <class Array, class T>
vtkSmartPointer<Array> Adopted(const char* name, std::vector<T>& values) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  Adopt<1>(a.Get(), values);
  return a;
}

// A 0/1 flag a node (Boundary, OnIntersection), all 0 when the solver gives none.
vtkSmartPointer<vtkUnsignedCharArray> Flags(const char* name, std::vector<char>& flags, std::size_t n) {
  if (flags.size() != n) flags.assign(n, 0);
  for (char& f : flags) f = f ? 1 : 0;
  return Adopted<vtkUnsignedCharArray>(name, flags);
}

// `n` cells of `size` points each, point ids from `connectivity` (or 0, 1, ... when it is null),
// in 32 bits.
template <class T>
vtkSmartPointer<vtkCellArray> Cells32(vtkIdType n, int size, std::vector<T>* connectivity) {
  vtkNew<vtkTypeInt32Array> offsets, ids;
  offsets->SetNumberOfValues(n + 1);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, static_cast<vtkTypeInt32>(size * i));
  if (connectivity) {
    Adopt<sizeof(T) / sizeof(int)>(ids.Get(), *connectivity, 1);
  } else {
    ids->SetNumberOfValues(n);
    std::iota(ids->GetPointer(0), ids->GetPointer(0) + n, 0);
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, ids);
  return cells;
}

bool Fits32(std::size_t cells, int size) {
  return cells * static_cast<std::size_t>(size) <=
         static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max());
}

vtkSmartPointer<vtkCellArray> Triangles(std::vector<std::array<int, 3>>& triangles) {
  const auto n = static_cast<vtkIdType>(triangles.size());
  if (Fits32(triangles.size(), 3)) return Cells32(n, 3, &triangles);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(n, 3 * n);
  for (const auto& t : triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  std::vector<std::array<int, 3>>().swap(triangles);
  return polys;
}

vtkSmartPointer<vtkCellArray> Vertices(vtkIdType n) {
  if (Fits32(static_cast<std::size_t>(n), 1)) return Cells32<int>(n, 1, nullptr);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
  return verts;
}

vtkSmartPointer<vtkIntArray> IntArray(const char* name, const std::vector<int>& values) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

// Intersections: one polyline per intersection line, through the mesh's points.
void FillIntersections(const jointmesh::MeshResult& r, vtkPoints* points, vtkPolyData* out) {
  out->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  std::vector<int> jointA, jointB;
  std::vector<vtkIdType> ids;
  for (const jointmesh::IntersectionLine& line : r.intersections) {
    if (line.nodes.size() < 2) continue;
    ids.assign(line.nodes.begin(), line.nodes.end());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    jointA.push_back(line.jointIdA);
    jointB.push_back(line.jointIdB);
  }
  out->SetLines(lines);
  out->GetCellData()->AddArray(IntArray(names::JointA, jointA));
  out->GetCellData()->AddArray(IntArray(names::JointB, jointB));
}

}  // namespace

void MoveResultToOutputs(jointmesh::MeshResult& r, const GlobalIdArrays& ids, const MeshOutputs& out) {
  const std::size_t n = r.nodes.size();
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName("Points");  // as vtkPoints names its own array
  Adopt<3>(coordinates.Get(), r.nodes);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);

  // Mesh.
  out.mesh->SetPoints(points);
  out.mesh->SetPolys(Triangles(r.triangles));
  vtkCellData* cd = out.mesh->GetCellData();
  cd->AddArray(Adopted<vtkIntArray>(names::JointId, r.triangleJointId));
  // SetId is the active scalars: ParaView colours a new display by them (5.11 has no XML hint
  // for the colour array), one colour per joint set.
  cd->SetScalars(Adopted<vtkIntArray>(names::SetId, r.triangleSetId));
  cd->AddArray(Adopted<vtkIntArray>(names::FaceId, r.triangleFace));
  cd->AddArray(Adopted<vtkDoubleArray>(names::Quality, r.triangleQuality));
  const vtkSmartPointer<vtkUnsignedCharArray> onIntersection =
      Flags(names::OnIntersection, r.nodeOnIntersection, n);
  out.mesh->GetPointData()->AddArray(onIntersection);
  if (r.nodeSize.size() != n) r.nodeSize.assign(n, 0.0);
  out.mesh->GetPointData()->AddArray(Adopted<vtkDoubleArray>(names::NodeSize, r.nodeSize));

  // Nodes.
  out.nodes->SetPoints(points);
  out.nodes->SetVerts(Vertices(static_cast<vtkIdType>(n)));
  vtkPointData* pd = out.nodes->GetPointData();
  pd->AddArray(Adopted<vtkIntArray>(names::JointId, r.nodeJointId));
  pd->AddArray(Adopted<vtkIntArray>(names::FaceId, r.nodeFace));
  pd->AddArray(Flags(names::Boundary, r.nodeBoundary, n));
  pd->AddArray(onIntersection);

  FillIntersections(r, points, out.intersections);
  AttachGlobalIds(ids, out.mesh, out.nodes);
}

}  // namespace jointmesh_vtk
