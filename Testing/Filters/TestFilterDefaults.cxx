// SPDX-License-Identifier: GPL-3.0-or-later
// The ParaView XML, the filters' C++ defaults and the solver's options agree: one default per
// property, the XML range domains equal the setters' clamps, every property documented and in a
// property group.
#include "vtkJointConnectivity.h"
#include "vtkJointMeshToUnstructuredGrid.h"
#include "vtkJointParticleMesher.h"
#include "vtkJointSplitter.h"

#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/JointConnectivity.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/paper/SplitPaper.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Xml {
  vtkNew<vtkXMLDataParser> parser;
  vtkXMLDataElement* root = nullptr;
  Xml() {
    parser->SetFileName(JOINTMESH_PLUGIN_XML);
    if (parser->Parse()) root = parser->GetRootElement();
  }
};

vtkXMLDataElement* Find(vtkXMLDataElement* e, const std::string& tag, const std::string& name) {
  if (!e) return nullptr;
  if (tag == e->GetName() && e->GetAttribute("name") && name == e->GetAttribute("name")) return e;
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
    if (vtkXMLDataElement* f = Find(e->GetNestedElement(i), tag, name)) return f;
  }
  return nullptr;
}

vtkXMLDataElement* Child(vtkXMLDataElement* e, const std::string& tag) {
  for (int i = 0; e && i < e->GetNumberOfNestedElements(); ++i) {
    if (tag == e->GetNestedElement(i)->GetName()) return e->GetNestedElement(i);
  }
  return nullptr;
}

/// The *VectorProperty elements of a proxy, by name.
std::map<std::string, vtkXMLDataElement*> Properties(vtkXMLDataElement* proxy) {
  std::map<std::string, vtkXMLDataElement*> out;
  for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = proxy->GetNestedElement(i);
    const std::string tag = e->GetName();
    if (tag.size() > 14 && tag.compare(tag.size() - 14, 14, "VectorProperty") == 0)
      out[e->GetAttribute("name")] = e;
  }
  return out;
}

std::vector<double> Numbers(const char* text) {
  std::vector<double> v;
  std::istringstream in(text ? text : "");
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

/// One scalar property: how to set and get it on the filter, and the solver's default.
struct Knob {
  std::function<void(double)> set;
  std::function<double()> get;
  double solverDefault;
  /// A value below the XML min is kept by the setter (not clamped to a value that means something
  /// else), so that RequestData refuses it with an error.
  bool keptBelowMin = false;
  /// The setter's upper clamp when the XML range has no max (ParaView 5.11 draws a slider for a
  /// range with min and max, a plain entry box for min only): the XML documentation must say
  /// "at most" it. 0: no upper clamp at all.
  double maxInDocumentation = 0;
};

/// Checks default, range and enumeration of every scalar knob against the XML, and that the
/// XML has no property the table does not know.
void CheckProxy(vtkXMLDataElement* proxy, const std::map<std::string, Knob>& knobs,
                const std::set<std::string>& others) {
  ASSERT_NE(proxy, nullptr);
  const auto props = Properties(proxy);
  for (const auto& [name, e] : props) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(knobs.count(name) || others.count(name)) << "property without a test";
  }
  for (const auto& [name, knob] : knobs) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(props.count(name)) << "missing in the XML";
    vtkXMLDataElement* e = props.at(name);
    const std::vector<double> xmlDefault = Numbers(e->GetAttribute("default_values"));
    ASSERT_EQ(xmlDefault.size(), 1u);
    EXPECT_EQ(xmlDefault[0], knob.get()) << "XML default differs from the C++ initialiser";
    EXPECT_EQ(knob.solverDefault, knob.get()) << "C++ initialiser differs from the solver's default";

    vtkXMLDataElement* range = Child(e, "IntRangeDomain");
    if (!range) range = Child(e, "DoubleRangeDomain");
    if (range) {
      // The clamp of the setter must be the XML range: just below min clamps to min, max is kept
      // and just above max clamps to max.
      const std::vector<double> lo = Numbers(range->GetAttribute("min"));
      ASSERT_EQ(lo.size(), 1u) << "a range domain without min";
      knob.set(lo[0] - 1);
      EXPECT_EQ(knob.get(), knob.keptBelowMin ? lo[0] - 1 : lo[0]);
      const std::vector<double> hi = Numbers(range->GetAttribute("max"));
      EXPECT_FALSE(!hi.empty() && knob.maxInDocumentation > 0) << "a documented max but a slider";
      if (!hi.empty()) {
        knob.set(hi[0]);
        EXPECT_EQ(knob.get(), hi[0]);
        if (hi[0] < std::numeric_limits<int>::max()) {
          knob.set(hi[0] + 1);
          EXPECT_EQ(knob.get(), hi[0]);
        }
      } else if (knob.maxInDocumentation > 0) {
        // A plain entry box: the clamp is the documented one.
        knob.set(knob.maxInDocumentation);
        EXPECT_EQ(knob.get(), knob.maxInDocumentation);
        knob.set(knob.maxInDocumentation + 1);
        EXPECT_EQ(knob.get(), knob.maxInDocumentation);
        std::ostringstream atMost;
        atMost << "at most " << knob.maxInDocumentation;
        vtkXMLDataElement* doc = Child(e, "Documentation");
        std::istringstream words(doc && doc->GetCharacterData() ? doc->GetCharacterData() : "");
        std::string text, word;  // the documentation's words, one space apart
        while (words >> word) text += (text.empty() ? "" : " ") + word;
        EXPECT_NE(text.find(atMost.str()), std::string::npos)
            << "the documentation must say " << atMost.str();
      } else {
        knob.set(1e9);  // no hidden clamp below the XML's open range
        EXPECT_EQ(knob.get(), 1e9);
      }
    }
    if (vtkXMLDataElement* en = Child(e, "EnumerationDomain")) {
      double largest = -1;
      for (int i = 0; i < en->GetNumberOfNestedElements(); ++i) {
        const double v = Numbers(en->GetNestedElement(i)->GetAttribute("value")).at(0);
        knob.set(v);
        EXPECT_EQ(knob.get(), v);
        largest = std::max(largest, v);
      }
      // Kept, not clamped to a value the user did not choose: RequestData refuses it, naming the
      // property (Testing/BadInput: Method 7, Format 9, TransmissivityModel 4).
      knob.set(largest + 1);
      EXPECT_EQ(knob.get(), largest + 1) << "the setter must keep a value the XML does not list";
    }
    if (Child(e, "BooleanDomain")) {
      knob.set(1);
      EXPECT_EQ(knob.get(), 1);
    }
    knob.set(xmlDefault[0]);
  }
}

std::vector<double> DomainDefault(const std::optional<jointmesh::Box>& box) {
  if (!box) return {0, -1, 0, -1, 0, -1};  // "unset": a min above its max
  return {box->lo.x(), box->hi.x(), box->lo.y(), box->hi.y(), box->lo.z(), box->hi.z()};
}

}  // namespace

TEST(FilterDefaults, MesherXmlCxxAndSolverAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr) << JOINTMESH_PLUGIN_XML;
  const jointmesh::MeshOptions o;
  auto f = vtkSmartPointer<vtkJointParticleMesher>::New();
  vtkJointParticleMesher* m = f;
  const std::map<std::string, Knob> knobs = {
      {"Method",
       {[m](double v) { m->SetMethod(static_cast<int>(v)); }, [m] { return double(m->GetMethod()); },
        double(static_cast<int>(o.method))}},
      {"ParticleRadius",
       {[m](double v) { m->SetParticleRadius(v); }, [m] { return m->GetParticleRadius(); }, o.particleRadius,
        /*keptBelowMin=*/true}},
      {"RandomSeed",
       {[m](double v) { m->SetRandomSeed(static_cast<int>(v)); }, [m] { return double(m->GetRandomSeed()); },
        double(o.randomSeed)}},
      {"MaximumNumberOfSteps",
       {[m](double v) { m->SetMaximumNumberOfSteps(static_cast<int>(v)); },
        [m] { return double(m->GetMaximumNumberOfSteps()); }, double(o.maximumNumberOfSteps)}},
      {"StallSteps",
       {[m](double v) { m->SetStallSteps(static_cast<int>(v)); }, [m] { return double(m->GetStallSteps()); },
        double(o.paper.stallSteps)}},
      {"ConvergenceOverlap",
       {[m](double v) { m->SetConvergenceOverlap(v); }, [m] { return m->GetConvergenceOverlap(); },
        o.convergenceOverlap}},
      {"TractionFactor",
       {[m](double v) { m->SetTractionFactor(v); }, [m] { return m->GetTractionFactor(); },
        o.paper.tractionFactor}},
      {"NumberOfThreads",
       {[m](double v) { m->SetNumberOfThreads(static_cast<int>(v)); },
        [m] { return double(m->GetNumberOfThreads()); }, double(o.numberOfThreads), false,
        /*maxInDocumentation=*/1024}},
      {"MaximumNumberOfNodes",
       {[m](double v) { m->SetMaximumNumberOfNodes(v); }, [m] { return m->GetMaximumNumberOfNodes(); },
        o.maximumNumberOfNodes}},
      {"ClipToDomain",
       {[m](double v) { m->SetClipToDomain(v != 0); }, [m] { return double(m->GetClipToDomain()); },
        double(o.geometry.clipToDomain)}},
      {"RemoveSmallFaces",
       {[m](double v) { m->SetRemoveSmallFaces(v != 0); }, [m] { return double(m->GetRemoveSmallFaces()); },
        double(o.paper.removeSmallFaces)}},
      {"FaithfulPaper",
       {[m](double v) { m->SetFaithfulPaper(v != 0); }, [m] { return double(m->GetFaithfulPaper()); },
        double(o.paper.faithfulPaper)}},
      {"SkipBadJoints",
       {[m](double v) { m->SetSkipBadJoints(v != 0); }, [m] { return double(m->GetSkipBadJoints()); },
        double(o.geometry.skipBadJoints)}},
      {"PlanarityTolerance",
       {[m](double v) { m->SetPlanarityTolerance(v); }, [m] { return m->GetPlanarityTolerance(); },
        o.geometry.validation.planarityTolerance, false, /*maxInDocumentation=*/1}},
      // The size field (issue 12): values below the XML min are kept, and RequestData refuses
      // them by name (Testing/BadInput/properties.tsv).
      {"SizeFieldMode",
       {[m](double v) { m->SetSizeFieldMode(static_cast<int>(v)); },
        [m] { return double(m->GetSizeFieldMode()); }, double(static_cast<int>(o.sizeField.mode))}},
      {"ElementsAcross",
       {[m](double v) { m->SetElementsAcross(v); }, [m] { return m->GetElementsAcross(); },
        o.sizeField.elementsAcross, /*keptBelowMin=*/true}},
      {"MinimumSize",
       {[m](double v) { m->SetMinimumSize(v); }, [m] { return m->GetMinimumSize(); }, o.sizeField.minimumSize,
        /*keptBelowMin=*/true}},
      {"MaximumSize",
       {[m](double v) { m->SetMaximumSize(v); }, [m] { return m->GetMaximumSize(); }, o.sizeField.maximumSize,
        /*keptBelowMin=*/true}},
      {"IntersectionRefinement",
       {[m](double v) { m->SetIntersectionRefinement(v); }, [m] { return m->GetIntersectionRefinement(); },
        o.sizeField.intersectionRefinement, /*keptBelowMin=*/true}},
      {"SizeGradation",
       {[m](double v) { m->SetSizeGradation(v); }, [m] { return m->GetSizeGradation(); },
        o.sizeField.gradation,
        /*keptBelowMin=*/true}},
  };
  CheckProxy(Find(xml.root, "SourceProxy", "JointParticleMesher"), knobs,
             {"Input", "DomainBounds", "ParticleRadiusUsed", "SizeArrayName"});
  // The size array: a cell-array selector, empty by default, the solver's vector empty too.
  vtkXMLDataElement* sizeArray = Find(xml.root, "StringVectorProperty", "SizeArrayName");
  ASSERT_NE(sizeArray, nullptr);
  const char* sizeArrayDefault = sizeArray->GetAttribute("default_values");  // NULL when empty
  EXPECT_EQ(std::string(sizeArrayDefault ? sizeArrayDefault : ""), "");
  EXPECT_STREQ(m->GetSizeArrayName(), "");
  EXPECT_TRUE(o.sizeField.jointSizes.empty());
  vtkXMLDataElement* arrays = Child(sizeArray, "ArrayListDomain");
  ASSERT_NE(arrays, nullptr);
  EXPECT_STREQ(arrays->GetAttribute("attribute_type"), "cell");

  // The XML range (which CheckProxy ties to the setter's clamp) is the range the solver accepts.
  vtkXMLDataElement* overlap = Find(xml.root, "DoubleVectorProperty", "ConvergenceOverlap");
  ASSERT_NE(overlap, nullptr);
  vtkXMLDataElement* overlapRange = Child(overlap, "DoubleRangeDomain");
  ASSERT_NE(overlapRange, nullptr);
  EXPECT_EQ(Numbers(overlapRange->GetAttribute("min")),
            std::vector<double>{jointmesh::kMinConvergenceOverlap});
  EXPECT_EQ(Numbers(overlapRange->GetAttribute("max")),
            std::vector<double>{jointmesh::kMaxConvergenceOverlap});

  vtkXMLDataElement* traction = Find(xml.root, "DoubleVectorProperty", "TractionFactor");
  ASSERT_NE(traction, nullptr);
  vtkXMLDataElement* tractionRange = Child(traction, "DoubleRangeDomain");
  ASSERT_NE(tractionRange, nullptr);
  EXPECT_EQ(Numbers(tractionRange->GetAttribute("min")), std::vector<double>{jointmesh::kMinTractionFactor});
  EXPECT_EQ(Numbers(tractionRange->GetAttribute("max")), std::vector<double>{jointmesh::kMaxTractionFactor});

  vtkXMLDataElement* bounds = Find(xml.root, "DoubleVectorProperty", "DomainBounds");
  ASSERT_NE(bounds, nullptr);
  const std::vector<double> xmlBounds = Numbers(bounds->GetAttribute("default_values"));
  const double* cxxBounds = m->GetDomainBounds();
  EXPECT_EQ(xmlBounds, std::vector<double>(cxxBounds, cxxBounds + 6));
  EXPECT_EQ(xmlBounds, DomainDefault(o.geometry.domain));
}

TEST(FilterDefaults, SplitterXmlCxxAndSolverAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr);
  const jointmesh::GeometryOptions g;
  const jointmesh::SplitOptions s;
  auto f = vtkSmartPointer<vtkJointSplitter>::New();
  vtkJointSplitter* p = f;
  const std::map<std::string, Knob> knobs = {
      {"SmallFaceEdgeLength",
       {[p](double v) { p->SetSmallFaceEdgeLength(v); }, [p] { return p->GetSmallFaceEdgeLength(); },
        s.smallFaceEdge}},
      {"ClipToDomain",
       {[p](double v) { p->SetClipToDomain(v != 0); }, [p] { return double(p->GetClipToDomain()); },
        double(g.clipToDomain)}},
      {"SkipBadJoints",
       {[p](double v) { p->SetSkipBadJoints(v != 0); }, [p] { return double(p->GetSkipBadJoints()); },
        double(g.skipBadJoints)}},
      {"PlanarityTolerance",
       {[p](double v) { p->SetPlanarityTolerance(v); }, [p] { return p->GetPlanarityTolerance(); },
        g.validation.planarityTolerance, false, /*maxInDocumentation=*/1}},
  };
  vtkXMLDataElement* proxy = Find(xml.root, "SourceProxy", "JointSplitter");
  CheckProxy(proxy, knobs, {"Input", "DomainBounds"});
  const auto props = Properties(proxy);
  const std::vector<double> xmlBounds = Numbers(props.at("DomainBounds")->GetAttribute("default_values"));
  EXPECT_EQ(xmlBounds, std::vector<double>(p->GetDomainBounds(), p->GetDomainBounds() + 6));
  EXPECT_EQ(xmlBounds, DomainDefault(g.domain));
}

TEST(FilterDefaults, EveryPropertyDocumentedGroupedAndInTheMenu) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr);
  const std::map<std::string, std::vector<std::string>> ports = {
      {"JointParticleMesher", {"Mesh", "Nodes", "Intersections"}},
      {"JointSplitter", {"Faces", "Intersections"}},
      {"JointConnectivity", {"Joints", "Edges"}},
      {"JointMeshToUnstructuredGrid", {"UnstructuredGrid"}}};
  for (const auto& [proxyName, portNames] : ports) {
    SCOPED_TRACE(proxyName);
    vtkXMLDataElement* proxy = Find(xml.root, "SourceProxy", proxyName);
    ASSERT_NE(proxy, nullptr);
    std::map<std::string, int> grouped;
    std::vector<std::string> outputPorts;
    for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i) {
      vtkXMLDataElement* e = proxy->GetNestedElement(i);
      if (std::string(e->GetName()) == "PropertyGroup") {
        for (int k = 0; k < e->GetNumberOfNestedElements(); ++k)
          ++grouped[e->GetNestedElement(k)->GetAttribute("name")];
      } else if (std::string(e->GetName()) == "OutputPort") {
        outputPorts.push_back(e->GetAttribute("name"));
      }
    }
    EXPECT_EQ(outputPorts, portNames);
    const auto props = Properties(proxy);
    for (const auto& [name, e] : props) {
      SCOPED_TRACE(name);
      vtkXMLDataElement* doc = Child(e, "Documentation");
      ASSERT_NE(doc, nullptr);
      EXPECT_GT(std::string(doc->GetCharacterData() ? doc->GetCharacterData() : "").size(), 20u);
      EXPECT_EQ(grouped[name], 1) << "every property in exactly one group";
    }
    vtkXMLDataElement* input = Find(proxy, "InputProperty", "Input");
    ASSERT_NE(input, nullptr);
    EXPECT_NE(Child(input, "Documentation"), nullptr);
    vtkXMLDataElement* menu = Child(Child(proxy, "Hints"), "ShowInMenu");
    ASSERT_NE(menu, nullptr);
    EXPECT_STREQ(menu->GetAttribute("category"), "Joint Network");
  }
  // The mesher's groups are the three of the issue.
  std::vector<std::string> labels;
  vtkXMLDataElement* mesher = Find(xml.root, "SourceProxy", "JointParticleMesher");
  for (int i = 0; i < mesher->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = mesher->GetNestedElement(i);
    if (std::string(e->GetName()) == "PropertyGroup") labels.push_back(e->GetAttribute("label"));
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"Meshing", "SizeField", "Relaxation", "Advanced"}));
}

TEST(FilterDefaults, ConnectivityXmlCxxAndSolverAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr);
  const jointmesh::GeometryOptions g;
  const jointmesh::ConnectivityOptions o;
  auto f = vtkSmartPointer<vtkJointConnectivity>::New();
  vtkJointConnectivity* p = f;
  auto flag = [p](auto set, auto get, double solverDefault) {
    return Knob{[p, set](double v) { (p->*set)(v != 0); }, [p, get] { return double((p->*get)()); },
                solverDefault};
  };
  auto face = [&o](unsigned bit) { return double((o.boundaryFaces & bit) != 0); };
  using C = vtkJointConnectivity;
  const std::map<std::string, Knob> knobs = {
      {"BoundaryXMin", flag(&C::SetBoundaryXMin, &C::GetBoundaryXMin, face(jointmesh::kXMin))},
      {"BoundaryXMax", flag(&C::SetBoundaryXMax, &C::GetBoundaryXMax, face(jointmesh::kXMax))},
      {"BoundaryYMin", flag(&C::SetBoundaryYMin, &C::GetBoundaryYMin, face(jointmesh::kYMin))},
      {"BoundaryYMax", flag(&C::SetBoundaryYMax, &C::GetBoundaryYMax, face(jointmesh::kYMax))},
      {"BoundaryZMin", flag(&C::SetBoundaryZMin, &C::GetBoundaryZMin, face(jointmesh::kZMin))},
      {"BoundaryZMax", flag(&C::SetBoundaryZMax, &C::GetBoundaryZMax, face(jointmesh::kZMax))},
      {"PointContactsConnect",
       flag(&C::SetPointContactsConnect, &C::GetPointContactsConnect, double(o.pointContactsConnect))},
      // The selection is the filter's own (the solver computes, it does not remove): off.
      {"KeepLargestCluster", flag(&C::SetKeepLargestCluster, &C::GetKeepLargestCluster, 0)},
      {"KeepBoundaryConnected", flag(&C::SetKeepBoundaryConnected, &C::GetKeepBoundaryConnected, 0)},
      {"RemoveIsolated", flag(&C::SetRemoveIsolated, &C::GetRemoveIsolated, 0)},
      {"FaceTolerance",
       {[p](double v) { p->SetFaceTolerance(v); }, [p] { return p->GetFaceTolerance(); }, o.faceTolerance}},
      {"ClipToDomain", flag(&C::SetClipToDomain, &C::GetClipToDomain, double(g.clipToDomain))},
      {"SkipBadJoints", flag(&C::SetSkipBadJoints, &C::GetSkipBadJoints, double(g.skipBadJoints))},
      {"PlanarityTolerance",
       {[p](double v) { p->SetPlanarityTolerance(v); }, [p] { return p->GetPlanarityTolerance(); },
        g.validation.planarityTolerance}},
  };
  vtkXMLDataElement* proxy = Find(xml.root, "SourceProxy", "JointConnectivity");
  CheckProxy(proxy, knobs, {"Input", "DomainBounds"});
  const auto props = Properties(proxy);
  const std::vector<double> xmlBounds = Numbers(props.at("DomainBounds")->GetAttribute("default_values"));
  EXPECT_EQ(xmlBounds, std::vector<double>(p->GetDomainBounds(), p->GetDomainBounds() + 6));
  EXPECT_EQ(xmlBounds, DomainDefault(o.domain));
}

// The panel shows what applies: the Paper method's properties only when Method is Paper (a
// visibility decorator on Method's Paper entry), the radius actually used as an information
// property, and plain entry boxes (a range with min only) for the tolerance and the threads.
TEST(FilterDefaults, MesherPanelShowsWhatApplies) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr);
  vtkXMLDataElement* mesher = Find(xml.root, "SourceProxy", "JointParticleMesher");
  ASSERT_NE(mesher, nullptr);
  const auto props = Properties(mesher);
  std::string paper;
  vtkXMLDataElement* methods = Child(props.at("Method"), "EnumerationDomain");
  ASSERT_NE(methods, nullptr);
  for (int i = 0; i < methods->GetNumberOfNestedElements(); ++i) {
    if (std::string(methods->GetNestedElement(i)->GetAttribute("text")) == "Paper")
      paper = methods->GetNestedElement(i)->GetAttribute("value");
  }
  ASSERT_EQ(paper, std::to_string(vtkJointParticleMesher::PAPER));
  const std::set<std::string> paperOnly = {"RemoveSmallFaces", "FaithfulPaper", "StallSteps",
                                           "TractionFactor"};
  for (const auto& [name, e] : props) {
    SCOPED_TRACE(name);
    vtkXMLDataElement* decorator = Child(Child(e, "Hints"), "PropertyWidgetDecorator");
    const bool onMethod = decorator && decorator->GetAttribute("property") &&
                          std::string(decorator->GetAttribute("property")) == "Method";
    EXPECT_EQ(onMethod, paperOnly.count(name) == 1) << "shown for Paper only iff Paper only";
    if (onMethod) {
      EXPECT_STREQ(decorator->GetAttribute("type"), "GenericDecorator");
      EXPECT_STREQ(decorator->GetAttribute("mode"), "visibility");
      EXPECT_EQ(std::string(decorator->GetAttribute("value")), paper);
    }
  }
  vtkXMLDataElement* used = props.at("ParticleRadiusUsed");
  EXPECT_STREQ(used->GetAttribute("information_only"), "1");
  EXPECT_STREQ(used->GetAttribute("command"), "GetParticleRadiusUsed");
  EXPECT_NE(Child(used, "SimpleDoubleInformationHelper"), nullptr);
  auto f = vtkSmartPointer<vtkJointParticleMesher>::New();
  EXPECT_EQ(f->GetParticleRadiusUsed(), 0.0) << "0 before the first run";
  for (const char* name : {"PlanarityTolerance", "NumberOfThreads"}) {
    SCOPED_TRACE(name);
    vtkXMLDataElement* range = Child(props.at(name), "DoubleRangeDomain");
    if (!range) range = Child(props.at(name), "IntRangeDomain");
    ASSERT_NE(range, nullptr);
    EXPECT_NE(range->GetAttribute("min"), nullptr);
    EXPECT_EQ(range->GetAttribute("max"), nullptr) << "a max makes ParaView draw a slider";
  }
}

// The conversion filter's two knobs: XML defaults and enumeration = the C++ ones (no solver
// option behind them: the defaults are the filter's, SetId and no bars).
TEST(FilterDefaults, MeshToUnstructuredGridXmlAndCxxAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr);
  auto f = vtkSmartPointer<vtkJointMeshToUnstructuredGrid>::New();
  vtkJointMeshToUnstructuredGrid* p = f;
  const std::map<std::string, Knob> knobs = {
      {"MaterialIDsFrom",
       {[p](double v) { p->SetMaterialIDsFrom(static_cast<int>(v)); },
        [p] { return double(p->GetMaterialIDsFrom()); }, double(vtkJointMeshToUnstructuredGrid::SET_ID)}},
      {"IntersectionBars",
       {[p](double v) { p->SetIntersectionBars(static_cast<int>(v)); },
        [p] { return double(p->GetIntersectionBars()); }, 0}},
  };
  CheckProxy(Find(xml.root, "SourceProxy", "JointMeshToUnstructuredGrid"), knobs, {"Input"});
}
