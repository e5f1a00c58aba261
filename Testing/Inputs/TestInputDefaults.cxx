// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin/JointMeshInputs.xml and the C++ classes agree: every property's default_values equals
// the constructor's value (and the solver's default where there is one), every command is the
// class's setter of that name, every property is documented, the scalar clamps equal the XML
// ranges and enumerations.
#include "vtkJointNetworkReader.h"
#include "vtkJointNetworkSource.h"

#include "jointmesh/NetworkReaders.h"
#include "jointmesh/StochasticNetwork.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Values = std::vector<double>;

Values Numbers(const char* text) {
  Values v;
  std::istringstream in(text ? text : "");
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

template <typename T>
Values Of(const T* v, int n) {
  return Values(v, v + n);
}

vtkXMLDataElement* Proxy(vtkXMLDataElement* root, const std::string& name) {
  vtkXMLDataElement* group = root ? root->FindNestedElementWithName("ProxyGroup") : nullptr;
  for (int i = 0; group && i < group->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = group->GetNestedElement(i);
    if (e->GetAttribute("name") && name == e->GetAttribute("name")) return e;
  }
  return nullptr;
}

/// Every *VectorProperty of `proxy` is in `getters`, has the default the getter gives, the
/// command Set<name> and a Documentation; returns the properties by name.
std::map<std::string, vtkXMLDataElement*> CheckProperties(
    vtkXMLDataElement* proxy, const std::map<std::string, std::function<Values()>>& getters) {
  std::map<std::string, vtkXMLDataElement*> out;
  EXPECT_NE(proxy, nullptr);
  if (!proxy) return out;
  for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = proxy->GetNestedElement(i);
    const std::string tag = e->GetName();
    if (tag.find("VectorProperty") == std::string::npos) continue;
    const std::string name = e->GetAttribute("name");
    SCOPED_TRACE(name);
    out[name] = e;
    EXPECT_EQ(std::string(e->GetAttribute("command")), "Set" + name);
    EXPECT_NE(e->FindNestedElementWithName("Documentation"), nullptr) << "undocumented";
    if (tag == "StringVectorProperty") continue;
    if (!getters.count(name)) {
      ADD_FAILURE() << "a property without a test";
      continue;
    }
    EXPECT_EQ(Numbers(e->GetAttribute("default_values")), getters.at(name)())
        << "XML default differs from the constructor's";
    if (vtkXMLDataElement* range = e->FindNestedElementWithName(
            tag == "IntVectorProperty" ? "IntRangeDomain" : "DoubleRangeDomain")) {
      EXPECT_EQ(Numbers(range->GetAttribute("min")).size(), Numbers(e->GetAttribute("default_values")).size())
          << "one min per element";
    }
  }
  std::size_t numeric = 0;
  for (const auto& [name, e] : out) numeric += std::string(e->GetName()) != "StringVectorProperty";
  EXPECT_EQ(numeric, getters.size()) << "a tested property missing in the XML";
  return out;
}

struct Xml {
  vtkNew<vtkXMLDataParser> parser;
  vtkXMLDataElement* root = nullptr;
  Xml() {
    parser->SetFileName(JOINTMESH_INPUTS_XML);
    if (parser->Parse()) root = parser->GetRootElement();
  }
};

}  // namespace

TEST(InputDefaults, ReaderXmlCxxAndSolverAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr) << JOINTMESH_INPUTS_XML;
  vtkNew<vtkJointNetworkReader> r;
  const jointmesh::ReadOptions o;
  const auto props =
      CheckProperties(Proxy(xml.root, "JointNetworkReader"),
                      {{"Format", [&] { return Values{double(r->GetFormat())}; }},
                       {"DiskVertexCount", [&] { return Values{double(r->GetDiskVertexCount())}; }}});
  EXPECT_EQ(r->GetFormat(), static_cast<int>(o.format));
  EXPECT_EQ(r->GetDiskVertexCount(), o.diskVertexCount);
  // The enumeration lists 0..5 (jointmesh::NetworkFormat) and the setter clamps to it.
  vtkXMLDataElement* en = props.at("Format")->FindNestedElementWithName("EnumerationDomain");
  ASSERT_NE(en, nullptr);
  ASSERT_EQ(en->GetNumberOfNestedElements(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(Numbers(en->GetNestedElement(i)->GetAttribute("value")), Values{double(i)});
    r->SetFormat(i);
    EXPECT_EQ(r->GetFormat(), i);
  }
  r->SetFormat(6);
  EXPECT_EQ(r->GetFormat(), vtkJointNetworkReader::DFNWORKS_DAT);
  vtkXMLDataElement* range = props.at("DiskVertexCount")->FindNestedElementWithName("IntRangeDomain");
  ASSERT_NE(range, nullptr);
  r->SetDiskVertexCount(2);
  EXPECT_EQ(Values{double(r->GetDiskVertexCount())}, Numbers(range->GetAttribute("min")));
  r->SetDiskVertexCount(100000);
  EXPECT_EQ(Values{double(r->GetDiskVertexCount())}, Numbers(range->GetAttribute("max")));
}

TEST(InputDefaults, SourceXmlAndCxxAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr) << JOINTMESH_INPUTS_XML;
  vtkNew<vtkJointNetworkSource> s;
  vtkJointNetworkSource* p = s;
  CheckProperties(Proxy(xml.root, "JointNetworkSource"),
                  {
                      {"Count", [p] { return Of(p->GetCount(), 3); }},
                      {"P32", [p] { return Of(p->GetP32(), 3); }},
                      {"MeanDipDirection", [p] { return Of(p->GetMeanDipDirection(), 3); }},
                      {"MeanDip", [p] { return Of(p->GetMeanDip(), 3); }},
                      {"Spread", [p] { return Of(p->GetSpread(), 3); }},
                      {"Kappa", [p] { return Of(p->GetKappa(), 3); }},
                      {"SizeLaw", [p] { return Of(p->GetSizeLaw(), 3); }},
                      {"Size", [p] { return Of(p->GetSize(), 3); }},
                      {"SizeMin", [p] { return Of(p->GetSizeMin(), 3); }},
                      {"SizeMax", [p] { return Of(p->GetSizeMax(), 3); }},
                      {"SizeLogMean", [p] { return Of(p->GetSizeLogMean(), 3); }},
                      {"SizeLogStdDev", [p] { return Of(p->GetSizeLogStdDev(), 3); }},
                      {"SizeAlpha", [p] { return Of(p->GetSizeAlpha(), 3); }},
                      {"Shape", [p] { return Of(p->GetShape(), 3); }},
                      {"VertexCount", [p] { return Of(p->GetVertexCount(), 3); }},
                      {"AspectRatio", [p] { return Of(p->GetAspectRatio(), 3); }},
                      {"DomainBounds", [p] { return Of(p->GetDomainBounds(), 6); }},
                      {"RandomSeed", [p] { return Values{double(p->GetRandomSeed())}; }},
                      {"MaximumJointsPerSet", [p] { return Values{double(p->GetMaximumJointsPerSet())}; }},
                  });
  // The enumerations of the class are the solver's.
  EXPECT_EQ(vtkJointNetworkSource::POWER_LAW,
            static_cast<int>(jointmesh::SizeDistribution::TruncatedPowerLaw));
  EXPECT_EQ(vtkJointNetworkSource::LOG_NORMAL, static_cast<int>(jointmesh::SizeDistribution::LogNormal));
  EXPECT_EQ(vtkJointNetworkSource::RECTANGLE, static_cast<int>(jointmesh::JointShape::Rectangle));
  // The defaults not set from the paper's example are the solver's.
  const jointmesh::JointSetSpec set;
  EXPECT_EQ(p->GetVertexCount()[0], set.vertexCount);
  EXPECT_EQ(p->GetAspectRatio()[2], set.aspectRatio);
  EXPECT_EQ(p->GetSizeLogStdDev()[1], set.size.logStdDev);
  EXPECT_EQ(p->GetSizeAlpha()[0], set.size.alpha);
}
