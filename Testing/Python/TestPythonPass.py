#!/usr/bin/env python3
"""The Python face of the product: every parameter round-trips and clamps, wrong types and
values give an error (never a crash), and a rendered image matches its baseline (VTK's Python
testing harness, and the per-pixel verdict on top). Run: TestPythonPass.py -B <baseline dir> -T <temporary dir>."""
import os
import sys

from vtkmodules.test import Testing
from vtkmodules.test.ErrorObserver import vtkErrorObserver
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer

from prefilteredscattering import (vtkMinMaxScatteringPass, vtkPrefilterSettings,
                                   vtkPrefilteredScatteringPass,
                                   vtkRayMarchedScatteringPass, vtkRectifiedMapSettings,
                                   vtkScatteringCapturePass, vtkScatteringImageIO,
                                   vtkScatteringImageMetrics)

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Examples", "Python"))
from god_rays import add_god_rays, build_scene  # noqa: E402


class TestPythonPass(Testing.vtkTest):
    def test_parameters_round_trip_and_clamp(self):
        p = vtkPrefilteredScatteringPass()
        m = p.GetMedium()
        # Defaults, as documented.
        self.assertEqual((m.GetExtinction(), m.GetAlbedo(), m.GetAnisotropy()), (0.05, 1.0, 0.0))
        self.assertEqual((p.GetMaxDistance(), p.GetScatteringScale()), (0.0, 2.0))
        self.assertEqual((m.GetExtinctionMode(), m.GetOpticalDepth()), (m.EXTINCTION_RELATIVE, 1.0))
        self.assertEqual((m.GetVolumeShadowMode(), m.GetVolumeShadowThreshold()),
                         (m.VOLUME_SHADOWS_GRADED, 0.5))
        self.assertEqual(p.GetQuality(), p.QUALITY_ADAPTIVE)
        s = vtkPrefilterSettings()
        p.GetSettings(s)
        self.assertEqual((s.GetNumberOfCoefficients(), s.GetStoragePrecision()), (16, 16))
        self.assertEqual((s.GetNumberOfRegions(), s.GetRingingSuppression()), (1, False))
        self.assertEqual((s.GetLanczosSigma(), s.GetDepthOffset(), s.GetMaximumPieces()),
                         (True, 0.375, 8))
        self.assertEqual((s.GetEpipoleDiscRadius(), s.GetEpipoleDiscSteps()), (4.0, 64))
        self.assertEqual(s.GetShadowMapSize(), (0, 0))
        self.assertEqual(s.GetRectification(), s.RECTIFICATION_AUTO)
        # Round trips.
        for name, value in (("Extinction", 0.2), ("Albedo", 0.5), ("Anisotropy", -0.4),
                            ("VolumeShadowMode", m.VOLUME_SHADOWS_OFF),
                            ("VolumeShadowThreshold", 0.25)):
            getattr(m, "Set" + name)(value)
            self.assertEqual(getattr(m, "Get" + name)(), value, name)
        for name, value in (("MaxDistance", 12.5), ("ScatteringScale", 3.0),
                            ("OutputMode", p.OUTPUT_IN_SCATTERING), ("Timing", True),
                            ("Quality", p.QUALITY_ACCURATE)):
            getattr(p, "Set" + name)(value)
            self.assertEqual(getattr(p, "Get" + name)(), value, name)
        for name, value in (("NumberOfCoefficients", 64), ("StoragePrecision", 8),
                            ("NumberOfRegions", 2), ("RingingSuppression", True),
                            ("LanczosSigma", False), ("DepthOffset", 0.5), ("MaximumPieces", 3),
                            ("EpipoleDiscRadius", 6.0), ("EpipoleDiscSteps", 32),
                            ("Rectification", s.RECTIFICATION_REPROJECTION)):
            getattr(s, "Set" + name)(value)
            self.assertEqual(getattr(s, "Get" + name)(), value, name)
        s.SetShadowMapSize(512, 256)
        self.assertEqual(s.GetShadowMapSize(), (512, 256))
        s.SetRectificationToLinear()
        self.assertEqual(s.GetRectification(), s.RECTIFICATION_LINEAR)
        # The pass takes them as a whole, as Custom quality.
        p.SetSettings(s)
        self.assertEqual(p.GetQuality(), p.QUALITY_CUSTOM)
        t = vtkPrefilterSettings()
        p.GetSettings(t)
        self.assertEqual((t.GetNumberOfCoefficients(), t.GetShadowMapSize(), t.GetDepthOffset(),
                          t.GetRectification()), (64, (512, 256), 0.5, s.RECTIFICATION_LINEAR))
        # Clamping to the documented ranges.
        for name, value, clamped in (("Extinction", -1.0, 0.0), ("Albedo", 2.0, 1.0),
                                     ("Anisotropy", 1.0, 0.99), ("VolumeShadowThreshold", 0.0, 0.001),
                                     ("VolumeShadowMode", 5, m.VOLUME_SHADOWS_OFF)):
            getattr(m, "Set" + name)(value)
            self.assertEqual(getattr(m, "Get" + name)(), clamped, name)
        p.SetQuality(9)
        self.assertEqual(p.GetQuality(), p.QUALITY_CUSTOM)
        for name, value, clamped in (("NumberOfRegions", 9, 3), ("MaximumPieces", 40, 16),
                                     ("EpipoleDiscRadius", 45.0, 20.0),
                                     ("Rectification", 7, s.RECTIFICATION_REPROJECTION)):
            getattr(s, "Set" + name)(value)
            self.assertEqual(getattr(s, "Get" + name)(), clamped, name)
        # Presets set the tuning knobs together (docs/performance.md, "Presets").
        p.SetQualityToFast()
        p.GetSettings(t)
        self.assertEqual((t.GetNumberOfCoefficients(), t.GetStoragePrecision(),
                          t.GetShadowMapSize()), (8, 8, (256, 256)))
        p.SetQualityToAccurate()
        p.GetSettings(t)
        self.assertEqual((t.GetNumberOfCoefficients(), t.GetRingingSuppression(),
                          t.GetRectification()), (32, False, t.RECTIFICATION_REPROJECTION))
        p.SetQualityToBalanced()
        p.GetSettings(t)
        self.assertEqual((t.GetNumberOfCoefficients(), t.GetStoragePrecision(),
                          t.GetShadowMapSize(), t.GetRingingSuppression(), t.GetLanczosSigma(),
                          t.GetRectification()), (16, 16, (0, 0), False, True, t.RECTIFICATION_AUTO))
        r = vtkRayMarchedScatteringPass()
        self.assertEqual(r.GetStepCount(), 256)
        r.SetStepCount(0)
        self.assertEqual(r.GetStepCount(), 1)

    def test_min_max_has_the_map_settings_only(self):
        """The min-max pass's knobs are the rectified map's (vtkRectifiedMapSettings); a
        vtkPrefilterSettings is one too, and gives it its map part."""
        m = vtkMinMaxScatteringPass()
        s = vtkRectifiedMapSettings()
        self.assertFalse(hasattr(s, "SetNumberOfCoefficients"))
        s.SetShadowMapSize(512, 256)
        s.SetRectificationToLinear()
        s.SetEpipoleDiscSteps(5000)  # clamped to 1024
        self.assertEqual(s.GetEpipoleDiscSteps(), 1024)
        m.SetSettings(s)
        back = vtkRectifiedMapSettings()
        m.GetSettings(back)
        self.assertEqual(back.GetShadowMapSize(), (512, 256))
        self.assertEqual(back.GetRectification(), back.RECTIFICATION_LINEAR)
        self.assertEqual(back.GetEpipoleDiscSteps(), 1024)
        full = vtkPrefilterSettings()
        full.SetEpipoleDiscRadius(8)
        full.SetNumberOfCoefficients(32)
        m.SetSettings(full)
        m.GetSettings(back)
        self.assertEqual((back.GetEpipoleDiscRadius(), back.GetShadowMapSize()), (8, (0, 0)))
        # Reading the min-max pass's into a full settings object changes its map part only.
        full.SetShadowMapSize(64, 64)
        m.GetSettings(full)
        self.assertEqual((full.GetShadowMapSize(), full.GetNumberOfCoefficients()), ((0, 0), 32))
        errors = vtkErrorObserver()
        m.AddObserver("ErrorEvent", errors)
        m.SetSettings(None)
        errors.check_error("no settings given")

    def test_plugin_defaults_are_the_passes(self):
        """The ParaView view's XML states the passes' defaults (one parameter, one place)."""
        import xml.etree.ElementTree as ElementTree
        xml = os.path.join(os.path.dirname(__file__), "..", "..", "Plugin", "LightScattering",
                           "Views", "LightScatteringView.xml")
        prefiltered, raymarched = vtkPrefilteredScatteringPass(), vtkRayMarchedScatteringPass()
        settings = vtkPrefilterSettings()
        checked = 0
        for prop in ElementTree.parse(xml).getroot().iter():
            name, defaults = prop.get("name"), prop.get("default_values")
            if defaults is None or name is None:
                continue
            for p in (prefiltered, raymarched, settings):
                getter = getattr(p, "Get" + name, None)
                if getter is None:
                    continue
                value = getter()
                value = list(value) if isinstance(value, tuple) else [value]
                self.assertEqual([float(v) for v in value], [float(d) for d in defaults.split()],
                                 name)
                checked += 1
        self.assertGreaterEqual(checked, 12)

    def test_wrong_type_and_value_are_errors(self):
        p = vtkPrefilteredScatteringPass()
        with self.assertRaises(TypeError):
            p.GetMedium().SetExtinction("thick")
        s = vtkPrefilterSettings()
        with self.assertRaises(TypeError):
            s.SetNumberOfCoefficients(16.5)
        with self.assertRaises(TypeError):
            p.SetSettings(p)
        errors = vtkErrorObserver()
        s.AddObserver("ErrorEvent", errors)
        s.SetNumberOfCoefficients(7)
        errors.check_error("must be 8, 16, 32 or 64")
        self.assertEqual(s.GetNumberOfCoefficients(), 16)
        s.SetStoragePrecision(12)
        errors.check_error("must be 8, 16 or 32")
        self.assertEqual(s.GetStoragePrecision(), 16)
        p.AddObserver("ErrorEvent", errors)
        p.SetSettings(None)
        errors.check_error("no settings given")
        io = vtkScatteringImageIO()
        io.AddObserver("ErrorEvent", errors)
        self.assertFalse(io.Write(None, "x.png"))
        errors.check_error("needs an image")

    def test_image_against_baseline(self):
        renderer = vtkOpenGLRenderer()
        renderer.SetBackground(0.02, 0.02, 0.03)
        build_scene(renderer)
        scattering = add_god_rays(renderer)
        window = vtkRenderWindow()
        window.SetSize(400, 225)
        window.SetOffScreenRendering(True)
        window.AddRenderer(renderer)
        window.Render()
        self.assertTrue(scattering.GetLastFrame().GetScattered())
        # VTK's own verdict (vtkmodules.test.Testing, vtkImageDifference at its default
        # threshold), then the stricter one of the C++ regression tests
        # (Testing/VTK/pssTestBaseline.h): per pixel, in 8-bit levels; VTK's thresholded image
        # error alone let very different images pass.
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(Testing.VTK_TEMP_DIR, "TestPythonPass.png"))
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        Testing.compareImageWithSavedImage(grab, Testing.getAbsImagePath("TestPythonPass.png"))
        reader = vtkPNGReader()
        reader.SetFileName(Testing.getAbsImagePath("TestPythonPass.png"))
        reader.Update()
        metrics = vtkScatteringImageMetrics()
        metrics.SetFailThreshold(16.0)
        self.assertTrue(metrics.Compare(grab.GetOutput(), reader.GetOutput()))
        self.assertLessEqual(metrics.GetMeanError(), 0.5)
        self.assertLessEqual(metrics.GetFailFraction(), 0.002)

    def test_float_capture_and_metrics(self):
        renderer = vtkOpenGLRenderer()
        build_scene(renderer)
        scattering = add_god_rays(renderer)
        scattering.SetScatteringScale(1.0)
        scattering.SetOutputModeToInScattering()
        capture = vtkScatteringCapturePass()
        capture.SetDelegatePass(scattering)
        renderer.SetPass(capture)
        window = vtkRenderWindow()
        window.SetSize(64, 36)
        window.SetOffScreenRendering(True)
        window.AddRenderer(renderer)
        window.Render()
        from vtkmodules.vtkCommonDataModel import vtkImageData
        image = vtkImageData()
        self.assertTrue(capture.GetColorImage(image, 3))
        metrics = vtkScatteringImageMetrics()
        self.assertTrue(metrics.Compare(image, image))
        self.assertEqual(metrics.GetRMSError(), 0.0)
        # In-scattered light of a white light, albedo 1: at most 1/(4 pi) of E, and some.
        self.assertGreater(metrics.GetReferenceRMS(), 1e-3)
        self.assertLess(metrics.GetReferenceRMS(), 1.0 / (4 * 3.14159265))


if __name__ == "__main__":
    Testing.main([(TestPythonPass, "test")])
