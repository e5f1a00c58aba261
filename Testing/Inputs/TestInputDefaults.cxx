// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin/JointMeshInputs.xml and the C++ classes agree: every property's default_values equals
// the constructor's value (and the solver's default where there is one), every command is the
// class's setter of that name, every property is documented, the scalar clamps equal the XML
// ranges and enumerations.
#include "vtkJointNetworkReader.h"
#include "vtkJointNetworkSource.h"

#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/inputs/StochasticNetwork.h"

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
/// command Set<name> (or the one `commands` gives) and a Documentation; returns the properties
/// by name.
std::map<std::string, vtkXMLDataElement*> CheckProperties(
    vtkXMLDataElement* proxy, const std::map<std::string, std::function<Values()>>& getters,
    const std::map<std::string, std::string>& commands = {}) {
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
    EXPECT_EQ(std::string(e->GetAttribute("command")),
              commands.count(name) ? commands.at(name) : "Set" + name);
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
  // The enumeration lists 0..5 (jointmesh::NetworkFormat); the setter keeps another value, which
  // RequestData refuses naming Format (Testing/BadInput).
  vtkXMLDataElement* en = props.at("Format")->FindNestedElementWithName("EnumerationDomain");
  ASSERT_NE(en, nullptr);
  ASSERT_EQ(en->GetNumberOfNestedElements(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(Numbers(en->GetNestedElement(i)->GetAttribute("value")), Values{double(i)});
    r->SetFormat(i);
    EXPECT_EQ(r->GetFormat(), i);
  }
  r->SetFormat(6);
  EXPECT_EQ(r->GetFormat(), 6);
  r->SetFormat(0);
  vtkXMLDataElement* range = props.at("DiskVertexCount")->FindNestedElementWithName("IntRangeDomain");
  ASSERT_NE(range, nullptr);
  r->SetDiskVertexCount(2);
  EXPECT_EQ(Values{double(r->GetDiskVertexCount())}, Numbers(range->GetAttribute("min")));
  r->SetDiskVertexCount(100000);
  EXPECT_EQ(Values{double(r->GetDiskVertexCount())}, Numbers(range->GetAttribute("max")));
}

/// The set table of `s`, row by row.
Values Table(vtkJointNetworkSource* s) {
  Values v;
  for (int k = 0; k < s->GetNumberOfSets(); ++k)
    for (int j = 0; j < vtkJointNetworkSource::NUMBER_OF_SET_PARAMETERS; ++j)
      v.push_back(s->GetSetParameter(k, j));
  return v;
}

TEST(InputDefaults, SourceXmlAndCxxAgree) {
  Xml xml;
  ASSERT_NE(xml.root, nullptr) << JOINTMESH_INPUTS_XML;
  vtkNew<vtkJointNetworkSource> s;
  vtkJointNetworkSource* p = s;
  const auto props = CheckProperties(
      Proxy(xml.root, "JointNetworkSource"),
      {
          {"Sets", [p] { return Table(p); }},
          {"DomainBounds", [p] { return Of(p->GetDomainBounds(), 6); }},
          {"RandomSeed", [p] { return Values{double(p->GetRandomSeed())}; }},
          {"MaximumJointsPerSet", [p] { return Values{double(p->GetMaximumJointsPerSet())}; }},
          {"TransmissivityModel", [p] { return Values{double(p->GetTransmissivityModel())}; }},
          {"Transmissivity", [p] { return Values{p->GetTransmissivity()}; }},
          {"TransmissivityLogMean", [p] { return Values{p->GetTransmissivityLogMean()}; }},
          {"TransmissivityLogStdDev", [p] { return Values{p->GetTransmissivityLogStdDev()}; }},
          {"TransmissivityCoefficient", [p] { return Values{p->GetTransmissivityCoefficient()}; }},
          {"TransmissivityExponent", [p] { return Values{p->GetTransmissivityExponent()}; }},
          {"FluidDensity", [p] { return Values{p->GetFluidDensity()}; }},
          {"FluidViscosity", [p] { return Values{p->GetFluidViscosity()}; }},
          {"Gravity", [p] { return Values{p->GetGravity()}; }},
          {"SetHydraulics", [p] { return Values(p->GetNumberOfSetHydraulics(), 0.0); }},
      },
      {{"Sets", "AddSet"}, {"SetHydraulics", "AddSetHydraulics"}});
  EXPECT_EQ(p->GetNumberOfSetHydraulics(), 0) << "no per-set hydraulic rows by default";
  // The defaults are dfn128's three sets: counts, means, uniform sizes in [1, 2], spread 10.
  ASSERT_EQ(p->GetNumberOfSets(), 3);
  using S = vtkJointNetworkSource;
  const double counts[3] = {43, 43, 42}, ddirs[3] = {0, 120, 240}, dips[3] = {30, 60, 80};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p->GetSetParameter(k, S::COUNT), counts[k]);
    EXPECT_EQ(p->GetSetParameter(k, S::MEAN_DIP_DIRECTION), ddirs[k]);
    EXPECT_EQ(p->GetSetParameter(k, S::MEAN_DIP), dips[k]);
    EXPECT_EQ(p->GetSetParameter(k, S::SPREAD), 10);
    EXPECT_EQ(p->GetSetParameter(k, S::SIZE_LAW), S::UNIFORM);
    EXPECT_EQ(p->GetSetParameter(k, S::SIZE_LOWER), 1);
    EXPECT_EQ(p->GetSetParameter(k, S::SIZE_UPPER), 2);
  }
  // The table is a repeatable property: ParaView calls RemoveAllSets, then AddSet once per row
  // of NUMBER_OF_SET_PARAMETERS values; the GUI labels the columns in AddSet's order.
  vtkXMLDataElement* sets = props.at("Sets");
  EXPECT_STREQ(sets->GetAttribute("clean_command"), "RemoveAllSets");
  EXPECT_STREQ(sets->GetAttribute("repeat_command"), "1");
  EXPECT_EQ(Numbers(sets->GetAttribute("number_of_elements_per_command")),
            Values{double(S::NUMBER_OF_SET_PARAMETERS)});
  EXPECT_EQ(Numbers(sets->GetAttribute("number_of_elements")), Values{3.0 * S::NUMBER_OF_SET_PARAMETERS});
  vtkXMLDataElement* hints = sets->FindNestedElementWithName("Hints");
  vtkXMLDataElement* labels = hints ? hints->FindNestedElementWithName("ShowComponentLabels") : nullptr;
  ASSERT_NE(labels, nullptr);
  const char* names[S::NUMBER_OF_SET_PARAMETERS] = {
      "Count",     "P32",   "MeanDipDirection", "MeanDip",    "Spread",      "Kappa",
      "SizeLaw",   "Size",  "SizeMin",          "SizeMax",    "SizeLogMean", "SizeLogStdDev",
      "SizeAlpha", "Shape", "VertexCount",      "AspectRatio"};
  ASSERT_EQ(labels->GetNumberOfNestedElements(), S::NUMBER_OF_SET_PARAMETERS);
  // The enumerations' columns spell their values in words in the column header (ParaView 5.11's
  // table widget shows numbers only), with the class's values.
  const std::string sizeLaw = "SizeLaw (" + std::to_string(S::CONSTANT) + " constant, " +
                              std::to_string(S::UNIFORM) + " uniform, " + std::to_string(S::LOG_NORMAL) +
                              " log-normal, " + std::to_string(S::POWER_LAW) + " power law)";
  const std::string shape =
      "Shape (" + std::to_string(S::DISK) + " disk, " + std::to_string(S::RECTANGLE) + " rectangle)";
  for (int j = 0; j < S::NUMBER_OF_SET_PARAMETERS; ++j) {
    EXPECT_EQ(Numbers(labels->GetNestedElement(j)->GetAttribute("component")), Values{double(j)});
    const std::string label = j == S::SIZE_LAW ? sizeLaw : j == S::SHAPE ? shape : names[j];
    EXPECT_EQ(labels->GetNestedElement(j)->GetAttribute("label"), label);
  }
  // The enumerations of the class are the solver's.
  EXPECT_EQ(vtkJointNetworkSource::POWER_LAW,
            static_cast<int>(jointmesh::SizeDistribution::TruncatedPowerLaw));
  EXPECT_EQ(vtkJointNetworkSource::LOG_NORMAL, static_cast<int>(jointmesh::SizeDistribution::LogNormal));
  EXPECT_EQ(vtkJointNetworkSource::RECTANGLE, static_cast<int>(jointmesh::JointShape::Rectangle));
  // The hydraulic defaults are the solver's; the enumeration lists 0..3 and the setter clamps.
  const jointmesh::HydraulicSpec h;
  const jointmesh::FluidSpec fluid;
  EXPECT_EQ(p->GetTransmissivityModel(), static_cast<int>(h.model));
  EXPECT_EQ(p->GetTransmissivity(), h.value);
  EXPECT_EQ(p->GetTransmissivityLogMean(), h.logMean);
  EXPECT_EQ(p->GetTransmissivityLogStdDev(), h.logStdDev);
  EXPECT_EQ(p->GetTransmissivityCoefficient(), h.a);
  EXPECT_EQ(p->GetTransmissivityExponent(), h.b);
  EXPECT_EQ(p->GetFluidDensity(), fluid.density);
  EXPECT_EQ(p->GetFluidViscosity(), fluid.viscosity);
  EXPECT_EQ(p->GetGravity(), fluid.gravity);
  vtkXMLDataElement* model = props.at("TransmissivityModel")->FindNestedElementWithName("EnumerationDomain");
  ASSERT_NE(model, nullptr);
  ASSERT_EQ(model->GetNumberOfNestedElements(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(Numbers(model->GetNestedElement(i)->GetAttribute("value")), Values{double(i)});
  }
  s->SetTransmissivityModel(7);  // kept; RequestData refuses it naming TransmissivityModel
  EXPECT_EQ(s->GetTransmissivityModel(), 7);
  s->SetTransmissivityModel(0);
  // The defaults not set from the paper's example are the solver's.
  const jointmesh::JointSetSpec set;
  EXPECT_EQ(p->GetSetParameter(0, S::VERTEX_COUNT), set.vertexCount);
  EXPECT_EQ(p->GetSetParameter(2, S::ASPECT_RATIO), set.aspectRatio);
  EXPECT_EQ(p->GetSetParameter(1, S::SIZE_LOG_STD_DEV), set.size.logStdDev);
  EXPECT_EQ(p->GetSetParameter(0, S::SIZE_ALPHA), set.size.alpha);
}

TEST(InputDefaults, SourceSetTableEdits) {
  vtkNew<vtkJointNetworkSource> s;
  const Values dfn128 = Table(s);
  // Growing keeps the rows and appends unused ones (Count 0, DefaultSet otherwise).
  s->SetNumberOfSets(5);
  ASSERT_EQ(s->GetNumberOfSets(), 5);
  const Values grown = Table(s);
  EXPECT_EQ(Values(grown.begin(), grown.begin() + static_cast<long>(dfn128.size())), dfn128);
  const auto row = vtkJointNetworkSource::DefaultSet();
  for (int k = 3; k < 5; ++k)
    for (int j = 0; j < vtkJointNetworkSource::NUMBER_OF_SET_PARAMETERS; ++j)
      EXPECT_EQ(s->GetSetParameter(k, j), row[static_cast<std::size_t>(j)]) << k << " " << j;
  EXPECT_EQ(row[vtkJointNetworkSource::COUNT], 0);
  // One cell; the modification time moves only when the value changes.
  s->SetSetParameter(4, vtkJointNetworkSource::COUNT, 7);
  EXPECT_EQ(s->GetSetParameter(4, vtkJointNetworkSource::COUNT), 7);
  const vtkMTimeType t = s->GetMTime();
  s->SetSetParameter(4, vtkJointNetworkSource::COUNT, 7);
  EXPECT_EQ(s->GetMTime(), t);
  // Shrinking keeps the first rows; RemoveAllSets then AddSet is what ParaView does.
  s->SetNumberOfSets(1);
  EXPECT_EQ(Table(s),
            Values(dfn128.begin(), dfn128.begin() + vtkJointNetworkSource::NUMBER_OF_SET_PARAMETERS));
  s->RemoveAllSets();
  EXPECT_EQ(s->GetNumberOfSets(), 0);
  s->AddSet(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
  Values expected;
  for (int j = 1; j <= 16; ++j) expected.push_back(j);
  EXPECT_EQ(Table(s), expected);
  EXPECT_GT(s->GetMTime(), t);
}
