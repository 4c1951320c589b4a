# Run by the ParaView GUI (paraview --dr --script=... --exit): the plugin was loaded from
# PV_PLUGIN_PATH at startup; the view must be creatable from it.
from paraview.simple import *  # noqa: F401,F403

view = CreateView("LightScatteringRenderView")
Show(Sphere(), view)
Render(view)
print("LightScatteringRenderView created in the GUI: %s" % view.GetXMLLabel())
