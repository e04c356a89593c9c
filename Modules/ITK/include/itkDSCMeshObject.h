// The output of itk::DSCSegmentationImageFilter: a labelled tetrahedral mesh in the
// input's physical (LPS) space, with what the segmentation measured on the way.
#pragma once

#include <itkDataObject.h>
#include <itkObjectFactory.h>

#include "dsc/TetMesh.h"
#include "dsc/mesh/Measures.h"
#include "dsc/segmentation/Segmentation.h"

namespace itk {

// Measurements of the final mesh (the engine's Measures, in mm: the direction matrix
// is orthonormal, so volumes, areas and angles do not change on the way to LPS).
struct DSCMeshMeasures {
  std::vector<double> volumes;                    // per label
  std::vector<dsc::InterfacePatch> interfaceAreas;  // per label pair
  std::vector<int> components;                    // per label
  double junctionLength = 0.0;
  std::vector<dsc::JunctionLine> junctionLines;   // per set of phases meeting (sums to junctionLength)
  long interfaceTriangles = 0;
  dsc::QualityStats quality;
};

class DSCMeshObject : public DataObject {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(DSCMeshObject);
  using Self = DSCMeshObject;
  using Superclass = DataObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  itkNewMacro(Self)
  itkTypeMacro(DSCMeshObject, DataObject);

  const dsc::TetMesh& GetMesh() const { return m_Mesh; }
  dsc::TetMesh& GetMesh() { return m_Mesh; }
  const dsc::SegmentationStats& GetStats() const { return m_Stats; }
  void SetStats(const dsc::SegmentationStats& s) { m_Stats = s; }
  // Phase means in label order (intensity model), empty for probability input.
  const std::vector<double>& GetPhaseMeans() const { return m_PhaseMeans; }
  const DSCMeshMeasures& GetMeasures() const { return m_Measures; }
  void SetMeasures(const DSCMeshMeasures& m) { m_Measures = m; }
  void SetPhaseMeans(const std::vector<double>& m) { m_PhaseMeans = m; }

  void Initialize() override {
    Superclass::Initialize();
    m_Mesh = dsc::TetMesh();
    m_Stats = dsc::SegmentationStats();
    m_PhaseMeans.clear();
    m_Measures = DSCMeshMeasures();
  }

 protected:
  DSCMeshObject() = default;
  ~DSCMeshObject() override = default;
  void PrintSelf(std::ostream& os, Indent indent) const override {
    Superclass::PrintSelf(os, indent);
    os << indent << "Points: " << m_Mesh.points.size() << "\n"
       << indent << "Tetrahedra: " << m_Mesh.tets.size() << "\n";
  }

 private:
  dsc::TetMesh m_Mesh;
  dsc::SegmentationStats m_Stats;
  std::vector<double> m_PhaseMeans;
  DSCMeshMeasures m_Measures;
};

}  // namespace itk
