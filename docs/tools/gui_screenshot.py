# Run by the ParaView GUI for the README's screenshot (docs/tools/gui_screenshot.sh): a new
# user's pipeline (Wavelet, Contour at 150, a Plane behind it) in Render View (Light
# Scattering) with every property at its default, the view active so that the Properties
# panel shows its Light Scattering group.
from paraview.simple import *  # noqa: F401,F403

layout = GetLayout()
old = GetActiveView()
view = CreateView("LightScatteringRenderView")
if old is not None:
    Delete(old)
AssignViewToLayout(view=view, layout=layout, hint=0)
wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-30, -30, -12], Point1=[30, -30, -12], Point2=[-30, 30, -12])
Show(plane, view)
Show(contour, view)
SetActiveSource(None)  # the Properties panel then shows the view: its Light Scattering group
SetActiveView(view)
view.ResetCamera()
Render(view)
