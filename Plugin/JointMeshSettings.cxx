// SPDX-License-Identifier: GPL-3.0-or-later
#include "JointMeshSettings.h"

#include <vtkSMSettings.h>

#include <sstream>
#include <string>

namespace {
// The lookup table ParaView creates for an array named SetId (settings key
// array_lookup_tables.SetId.PVLookupTable, read by vtkSMTransferFunctionManager): categorical
// (IndexedLookup), the sets 0..19 annotated "Set N", colours Tableau 10 from set 1 (the readers'
// first set): blue, orange, green, red, ...; set N has colour (N - 1) mod 10. On Apply ParaView
// keeps the annotations of the values present (ActiveAnnotatedValues), and the legend shows those
// only (ShowIndexedColorActiveValues).
constexpr int kAnnotatedSets = 20;
constexpr double kTableau10[10][3] = {
    {0.1216, 0.4667, 0.7059}, {1, 0.498, 0.0549},      {0.1725, 0.6275, 0.1725}, {0.8392, 0.1529, 0.1569},
    {0.5804, 0.4039, 0.7412}, {0.549, 0.3373, 0.2941}, {0.8902, 0.4667, 0.7608}, {0.498, 0.498, 0.498},
    {0.7373, 0.7412, 0.1333}, {0.0902, 0.7451, 0.8118}};

std::string SetIdLookupTableSettings() {
  std::ostringstream annotations, colours;
  for (int set = 0; set < kAnnotatedSets; ++set) {
    const double* rgb = kTableau10[(set + 9) % 10];  // set 1 gets the first colour
    annotations << (set ? ", " : "") << '"' << set << "\", \"Set " << set << '"';
    colours << (set ? ", " : "") << rgb[0] << ", " << rgb[1] << ", " << rgb[2];
  }
  return R"({ "array_lookup_tables": { "SetId": { "PVLookupTable": { "IndexedLookup": 1, )"
         R"("ShowIndexedColorActiveValues": 1, "Annotations": [)" +
         annotations.str() + R"(], "IndexedColors": [)" + colours.str() + "] } } } }";
}
}  // namespace

void JointMeshRegisterSettings() {
  vtkSMSettings::GetInstance()->AddCollectionFromString(SetIdLookupTableSettings(), 0.0);
}
