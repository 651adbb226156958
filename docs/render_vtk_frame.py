#!/usr/bin/python3
"""Renders one VTK frame of a run the way the ParaView recipe of docs/scene_reference.md ("VTK output")
shows it: discs as filled circles of their radius (coloured by cluster), force chains as tubes whose
radius and colour follow |F|, the walls and the periodic cell. VTK's own pipeline (python3-vtk9), so
the picture is what the recipe's filters give, drawn without ParaView.

    xvfb-run -a /usr/bin/python3 docs/render_vtk_frame.py RUN_FOLDER STEP OUT.png

(VTK 9.1 in Debian renders through X: xvfb-run gives it a display.) The picture in docs/images/ was made
from examples/shear_cell at its last frame:
    build/bin/dem2d run examples/shear_cell/scene.toml --out /tmp/sc
    xvfb-run -a /usr/bin/python3 docs/render_vtk_frame.py /tmp/sc 300000 docs/images/vtk_frame_shear_cell.png
"""
import sys

import vtk


def reader(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r


def actor(mapper):
    a = vtk.vtkActor()
    a.SetMapper(mapper)
    return a


def main(folder, step, out):
    k = f"{int(step):09d}"
    discs, forces, walls = (reader(f"{folder}/vtk/{name}_{k}.vtp") for name in ("discs", "forces", "walls"))

    # discs: a filled circle per vertex, scaled by its radius (ParaView: Glyph, 2D Glyph Circle, Scale Array radius)
    circle = vtk.vtkRegularPolygonSource()
    circle.SetNumberOfSides(24)
    circle.SetRadius(1.0)
    data = discs.GetOutput()
    data.GetPointData().SetActiveScalars("radius")
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(data)
    glyph.SetSourceConnection(circle.GetOutputPort())
    glyph.SetScaleModeToScaleByScalar()
    glyph.SetColorModeToColorByScalar()
    glyph.OrientOff()
    glyph.Update()
    disc_map = vtk.vtkPolyDataMapper()
    disc_map.SetInputConnection(glyph.GetOutputPort())
    disc_map.ScalarVisibilityOff()
    disc_actor = actor(disc_map)
    disc_actor.GetProperty().SetColor(0.82, 0.82, 0.82)

    # force chains: tubes whose radius and colour follow |F| (ParaView: Tube, Vary Radius By Scalar)
    fdata = forces.GetOutput()
    to_points = vtk.vtkCellDataToPointData()
    to_points.SetInputData(fdata)
    to_points.Update()
    pts = to_points.GetOutput()
    pts.GetPointData().SetActiveScalars("force")
    fmax = max(pts.GetPointData().GetArray("force").GetRange()[1], 1e-300)
    rmin = data.GetPointData().GetArray("radius").GetRange()[0]
    tube = vtk.vtkTubeFilter()
    tube.SetInputData(pts)
    tube.SetVaryRadiusToVaryRadiusByScalar()
    tube.SetRadius(0.04 * rmin)
    tube.SetRadiusFactor(8.0)
    tube.SetNumberOfSides(8)
    force_map = vtk.vtkPolyDataMapper()
    force_map.SetInputConnection(tube.GetOutputPort())
    force_map.SetScalarRange(0.0, fmax)
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.6, 0.0)
    lut.Build()
    force_map.SetLookupTable(lut)
    force_actor = actor(force_map)

    wall_map = vtk.vtkPolyDataMapper()
    wall_map.SetInputData(walls.GetOutput())
    wall_map.ScalarVisibilityOff()
    wall_actor = actor(wall_map)
    wall_actor.GetProperty().SetColor(0.1, 0.1, 0.1)
    wall_actor.GetProperty().SetLineWidth(2.0)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("|F| [N]")
    bar.SetNumberOfLabels(4)
    bar.SetPosition(0.88, 0.15)  # right of the cell, off the discs
    bar.SetWidth(0.1)
    bar.SetHeight(0.7)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    for a in (disc_actor, force_actor, wall_actor):
        ren.AddActor(a)
    ren.AddActor2D(bar)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(1000, 760)
    win.AddRenderer(ren)
    ren.ResetCamera()
    ren.GetActiveCamera().Zoom(0.95)
    ren.GetActiveCamera().Dolly(1.0)
    cam = ren.GetActiveCamera()  # shift the cell left, so the colour bar stands beside it
    fx, fy, fz = cam.GetFocalPoint()
    px, py, pz = cam.GetPosition()
    b = discs.GetOutput().GetBounds()
    dx = 0.12 * (b[1] - b[0])
    cam.SetFocalPoint(fx + dx, fy, fz)
    cam.SetPosition(px + dx, py, pz)
    win.Render()
    shot = vtk.vtkWindowToImageFilter()
    shot.SetInput(win)
    shot.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(out)
    png.SetInputConnection(shot.GetOutputPort())
    png.Write()
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
