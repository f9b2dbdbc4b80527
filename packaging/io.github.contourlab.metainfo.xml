<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.contourlab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>ContourLab</name>
  <summary>Desktop lab for CNC contouring control</summary>
  <description>
    <p>
      ContourLab simulates how far a CNC machine's tool leaves the programmed path. Load or draw a
      toolpath (lines, arcs, splines, NURBS, G-code, DXF), pick the axis dynamics, a contour-error
      model and a controller, tune the gains live and watch the contour error in magnified XY plots,
      ballbar-style polar plots and error-versus-time plots.
    </p>
    <p>
      Results export as PNG, PDF and SVG figures, CSV traces and JSON, CSV or Markdown metrics. The
      same engine runs headless as contourlab-cli.
    </p>
  </description>
  <launchable type="desktop-id">contourlab.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>contourlab</binary>
    <binary>contourlab-cli</binary>
  </provides>
</component>
