# Run by the ParaView GUI for the README's screenshot (docs/tools/gui_screenshot.sh): a new
# user's pipeline (Wavelet, Contour at 150, a Plane under it as a floor) in Render View (Light
# Scattering) with every property at its default, the camera above the floor, the view active
# so that the Properties panel shows its Light Scattering group.
from paraview.simple import *  # noqa: F401,F403

layout = GetLayout()
old = GetActiveView()
view = CreateView("LightScatteringRenderView")
if old is not None:
    Delete(old)
AssignViewToLayout(view=view, layout=layout, hint=0)
wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-40, -12, -40], Point1=[40, -12, -40], Point2=[-40, -12, 40])
Show(plane, view)
Show(contour, view)
SetActiveSource(None)  # the Properties panel then shows the view: its Light Scattering group
SetActiveView(view)
view.CameraPosition = [0, 25, 70]
view.CameraFocalPoint = [0, -4, 0]
view.CameraViewUp = [0, 1, 0]
Render(view)
