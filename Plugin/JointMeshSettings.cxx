// SPDX-License-Identifier: GPL-3.0-or-later
#include "JointMeshSettings.h"

#include <vtkSMSettings.h>

namespace {
// The lookup table ParaView creates for an array named SetId (settings key
// array_lookup_tables.SetId.PVLookupTable, read by vtkSMTransferFunctionManager): categorical
// (IndexedLookup), the sets 0..19 annotated "Set N", colours Tableau 10 from set 1 (the readers'
// first set): blue, orange, green, red, ...; set N has colour (N - 1) mod 10, one RGB triple per
// annotation below. On Apply ParaView keeps the annotations of the values present
// (ActiveAnnotatedValues), and the legend shows those only (ShowIndexedColorActiveValues).
const char* const kSettings = R"json({ "array_lookup_tables": { "SetId": { "PVLookupTable": {
  "IndexedLookup": 1,
  "ShowIndexedColorActiveValues": 1,
  "Annotations": [
    "0", "Set 0", "1", "Set 1", "2", "Set 2", "3", "Set 3", "4", "Set 4",
    "5", "Set 5", "6", "Set 6", "7", "Set 7", "8", "Set 8", "9", "Set 9",
    "10", "Set 10", "11", "Set 11", "12", "Set 12", "13", "Set 13", "14", "Set 14",
    "15", "Set 15", "16", "Set 16", "17", "Set 17", "18", "Set 18", "19", "Set 19"
  ],
  "IndexedColors": [
    0.0902, 0.7451, 0.8118,
    0.1216, 0.4667, 0.7059,
    1, 0.498, 0.0549,
    0.1725, 0.6275, 0.1725,
    0.8392, 0.1529, 0.1569,
    0.5804, 0.4039, 0.7412,
    0.549, 0.3373, 0.2941,
    0.8902, 0.4667, 0.7608,
    0.498, 0.498, 0.498,
    0.7373, 0.7412, 0.1333,
    0.0902, 0.7451, 0.8118,
    0.1216, 0.4667, 0.7059,
    1, 0.498, 0.0549,
    0.1725, 0.6275, 0.1725,
    0.8392, 0.1529, 0.1569,
    0.5804, 0.4039, 0.7412,
    0.549, 0.3373, 0.2941,
    0.8902, 0.4667, 0.7608,
    0.498, 0.498, 0.498,
    0.7373, 0.7412, 0.1333
  ]
} } } })json";
}  // namespace

void JointMeshRegisterSettings() { vtkSMSettings::GetInstance()->AddCollectionFromString(kSettings, 0.0); }
