// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef JointMeshDisplays_h
#define JointMeshDisplays_h

/// Called by ParaView when the plugin is loaded (paraview_add_plugin INITIALIZERS), in the GUI,
/// pvpython and pvbatch alike: watches the proxy manager of the active session (and of every
/// session made active later) for new displays, and draws the intersection lines (Joint
/// Particle Mesher's port 2 and Joint Splitter's port 1, both "Intersections") black (ambient
/// and diffuse colour), 3 px wide, rendered as tubes (a flat line inside the two faces it joins is
/// covered by them), with solid colour (no colour array). ParaView 5.11's XML hints
/// cannot set a display's colour or line width, and its settings would apply to the displays of
/// every dataset, not of one output port.
///
/// A display is changed only while it holds ParaView's defaults (white, 1 px, solid colour), so
/// a state file (.pvsm) or an undo that registers a display the user had styled keeps the
/// user's colour and width. Does nothing in a server process (no proxy manager).
void JointMeshWatchDisplays();

#endif
