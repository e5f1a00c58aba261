// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef JointMeshSettings_h
#define JointMeshSettings_h

/// Called by ParaView when the plugin is loaded (paraview_add_plugin INITIALIZERS): registers
/// the plugin's display defaults with vtkSMSettings at priority 0, below the user's and the
/// site's settings, as ParaView itself registers the categorical map of vtkBlockColors
/// (vtkInitializationHelper). Today: the lookup table of the array SetId is categorical
/// (values 0..19 annotated "Set N", 10 colours repeating), so the Mesh, coloured by SetId on
/// Apply, shows one colour per joint set and a legend of the sets present.
void JointMeshRegisterSettings();

#endif
