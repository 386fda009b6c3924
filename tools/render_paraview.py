#!/usr/bin/env pvbatch
"""A picture of a result rendered by ParaView itself, offscreen (docs/observables.md, Opening a
result in ParaView): the slab at one stored growth, gray and white matter in their conventional
colours with a legend, axes in cm.

  xvfb-run -a pvbatch tools/render_paraview.py RESULT.xdmf -o PICTURE.png [--theta T] [--depth D]

--theta: the stored growth nearest T (default the last); --depth: show the top D cm of the slab
(default: the cortex and as much white matter again as the folds are deep). xvfb-run gives pvbatch
the X server it needs on a machine without a display (tools/install-deps.sh installs both).
"""
import argparse
import os
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from ._require import require  # noqa: E402

servermanager, simple, numpy_support = require("paraview.servermanager", "paraview.simple", "vtk.util.numpy_support")
from .plot_run import GRAY_MATTER, WHITE_MATTER  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("xdmf")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--theta", type=float)
    ap.add_argument("--depth", type=float)
    args = ap.parse_args()
    reader = simple.OpenDataFile(os.path.abspath(args.xdmf))  # a relative path crashes the reader
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    t = times[-1] if args.theta is None else min(times, key=lambda v: abs(v - args.theta))
    reader.UpdatePipeline(t)
    grid = servermanager.Fetch(reader)
    x0, x1, y0, y1 = grid.GetBounds()[:4]
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData())
    region = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("region"))
    conn = numpy_support.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    gray_y = points[conn[region == 1]][..., 1]
    depth = args.depth or 2.0 * (gray_y.max() - gray_y.min()) + 0.2
    bottom = max(y0, y1 - depth)

    view = simple.CreateRenderView()
    view.ViewSize = [1200, 520]
    view.ViewTime = t
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    shown = simple.Show(reader, view)
    simple.ColorBy(shown, ("CELLS", "region"))
    shown.Ambient, shown.Diffuse = 1.0, 0.0  # flat colours, no shading of a flat slab
    lut = simple.GetColorTransferFunction("region")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "white matter", "1", "gray matter"]
    lut.IndexedColors = list(WHITE_MATTER) + list(GRAY_MATTER)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = ""
    bar.ComponentTitle = ""
    bar.LabelColor = bar.TitleColor = [0.0, 0.0, 0.0]
    bar.WindowLocation = "Upper Right Corner"
    shown.SetScalarBarVisibility(view, True)
    grid_axes = view.AxesGrid
    grid_axes.Visibility = 1
    grid_axes.XTitle, grid_axes.YTitle = "x [cm]", "y [cm]"
    for name in ("XTitleColor", "YTitleColor", "XLabelColor", "YLabelColor", "GridColor"):
        setattr(grid_axes, name, [0.0, 0.0, 0.0])
    version = f"{servermanager.vtkSMProxyManager.GetVersionMajor()}.{servermanager.vtkSMProxyManager.GetVersionMinor()}"
    label = simple.Text(Text=f"theta = {t:.2f}   {args.xdmf.rsplit('/', 1)[-1]}, ParaView {version}, "
                             f"{reader.GetXMLName()}")
    text = simple.Show(label, view)
    text.Color = [0.0, 0.0, 0.0]
    text.WindowLocation = "Upper Left Corner"
    text.FontSize = 14
    cx, cy = 0.5 * (x0 + x1), 0.5 * (bottom + y1)
    view.CameraPosition = [cx, cy, 10.0]
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.5 * max(y1 - bottom, (x1 - x0) * view.ViewSize[1] / view.ViewSize[0]) * 1.15
    simple.SaveScreenshot(args.output, view)
    print(f"{args.output}: theta = {t:.4g}, x {x0:.3f} .. {x1:.3f}, y {bottom:.3f} .. {y1:.3f} cm")


if __name__ == "__main__":
    main()
