// SPDX-License-Identifier: GPL-3.0-or-later
#include "JointMeshDisplays.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkNew.h>
#include <vtkSMInputProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkWeakPointer.h>

#include <cstring>
#include <vector>

namespace {
// The output ports that hold intersection lines (Plugin/JointMesh.xml).
struct LinePort {
  const char* proxy;
  unsigned int port;
};
constexpr LinePort kLinePorts[] = {{"JointParticleMesher", 2}, {"JointSplitter", 1}};
constexpr double kLineWidth = 3.0;

bool ShowsIntersections(vtkSMProxy* display) {
  auto* input = vtkSMInputProperty::SafeDownCast(display->GetProperty("Input"));
  if (input == nullptr || input->GetNumberOfProxies() != 1 || input->GetProxy(0) == nullptr) {
    return false;
  }
  const char* name = input->GetProxy(0)->GetXMLName();
  const unsigned int port = input->GetOutputPortForConnection(0);
  for (const LinePort& p : kLinePorts) {
    if (name != nullptr && std::strcmp(name, p.proxy) == 0 && port == p.port) {
      return true;
    }
  }
  return false;
}

bool IsWhite(vtkSMProxy* display, const char* property) {
  vtkSMPropertyHelper colour(display, property);
  return colour.GetNumberOfElements() == 3 && colour.GetAsDouble(0) == 1.0 && colour.GetAsDouble(1) == 1.0 &&
         colour.GetAsDouble(2) == 1.0;
}

// ParaView's defaults for a new display: white, 1 px, no colour array.
bool HasDefaultLook(vtkSMProxy* display) {
  const char* array = vtkSMPropertyHelper(display, "ColorArrayName").GetInputArrayNameToProcess();
  return IsWhite(display, "AmbientColor") && IsWhite(display, "DiffuseColor") &&
         vtkSMPropertyHelper(display, "LineWidth").GetAsDouble() == 1.0 &&
         (array == nullptr || array[0] == '\0');
}

void DrawBlackAndThick(vtkSMProxy* display) {
  const double black[3] = {0.0, 0.0, 0.0};
  vtkSMPropertyHelper(display, "AmbientColor").Set(black, 3);
  vtkSMPropertyHelper(display, "DiffuseColor").Set(black, 3);
  vtkSMPropertyHelper(display, "LineWidth").Set(kLineWidth);
  vtkSMPropertyHelper(display, "ColorArrayName").SetInputArrayToProcess(vtkDataObject::POINT, "");
  // A plain line lies in the two joints it joins, and the faces on either side cover its width
  // (ParaView pulls lines forward by 4 depth units only, far less than an oblique face's depth
  // across 3 px): drawn as tubes, its centre stands out in front of both faces.
  if (display->GetProperty("RenderLinesAsTubes") != nullptr) {
    vtkSMPropertyHelper(display, "RenderLinesAsTubes").Set(1);
  }
  display->UpdateVTKObjects();
}

// RegisterEvent of a session proxy manager: a display is registered once its input is set
// (vtkSMParaViewPipelineControllerWithRendering::Show), before the view first renders it.
void OnRegister(vtkObject*, unsigned long, void*, void* callData) {
  const auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
  if (info == nullptr || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
      info->Proxy == nullptr || info->GroupName == nullptr ||
      std::strcmp(info->GroupName, "representations") != 0) {
    return;
  }
  vtkSMProxy* display = info->Proxy;
  if (display->GetProperty("Input") == nullptr || display->GetProperty("LineWidth") == nullptr ||
      display->GetProperty("DiffuseColor") == nullptr || display->GetProperty("AmbientColor") == nullptr ||
      display->GetProperty("ColorArrayName") == nullptr) {
    return;  // not a geometry display (e.g. a spreadsheet's)
  }
  if (ShowsIntersections(display) && HasDefaultLook(display)) {
    DrawBlackAndThick(display);
  }
}

vtkCallbackCommand* RegisterObserver() {
  static vtkNew<vtkCallbackCommand> command;
  command->SetCallback(OnRegister);
  return command;
}

// Observe the active session's proxy manager, once per proxy manager.
void WatchActiveSession(vtkObject*, unsigned long, void*, void*) {
  static std::vector<vtkWeakPointer<vtkSMSessionProxyManager>> watched;
  vtkSMSessionProxyManager* pxm = vtkSMProxyManager::GetProxyManager()->GetActiveSessionProxyManager();
  if (pxm == nullptr) {
    return;
  }
  for (const auto& w : watched) {
    if (w == pxm) {
      return;
    }
  }
  pxm->AddObserver(vtkCommand::RegisterEvent, RegisterObserver());
  watched.emplace_back(pxm);
}
}  // namespace

void JointMeshWatchDisplays() {
  if (!vtkSMProxyManager::IsInitialized()) {
    return;
  }
  WatchActiveSession(nullptr, 0, nullptr, nullptr);
  static vtkNew<vtkCallbackCommand> onSessionChange;
  onSessionChange->SetCallback(WatchActiveSession);
  vtkSMProxyManager::GetProxyManager()->AddObserver(vtkSMProxyManager::ActiveSessionChanged, onSessionChange);
}
