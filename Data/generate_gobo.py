#!/usr/bin/env python3
"""Writes Testing/Data/gobo-window.png: a 128 x 128 light pattern (a gobo) for the tests and
the README, a window of 4 x 4 panes, warm and cool in a checker, between dark bars, so that a
light projecting it shows both colours and the bars' shadows in the medium.
Usage: python3 Data/generate_gobo.py [OUTPUT]  (needs VTK's Python module)."""
import sys

from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

SIZE = 128
PANE = SIZE // 4
BAR = 8


def pixel(i, j):
    if i % PANE < BAR // 2 or i % PANE >= PANE - BAR // 2 or j % PANE < BAR // 2 or j % PANE >= PANE - BAR // 2:
        return (0, 0, 0)  # the bars
    return (255, 200, 120) if (i // PANE + j // PANE) % 2 else (140, 190, 255)


image = vtkImageData()
image.SetDimensions(SIZE, SIZE, 1)
rgb = vtkUnsignedCharArray()
rgb.SetNumberOfComponents(3)
rgb.SetNumberOfTuples(SIZE * SIZE)
for j in range(SIZE):
    for i in range(SIZE):
        rgb.SetTuple3(j * SIZE + i, *pixel(i, j))
image.GetPointData().SetScalars(rgb)
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[1] if len(sys.argv) > 1 else "Testing/Data/gobo-window.png")
writer.SetInputData(image)
writer.Write()
